#include "fieldlab/step_controller.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

StepControllerDef defaultStepControllerDef() { return StepControllerDef{}; }

StepController::StepController(const StepControllerDef &def, int errorOrder)
    : m_def(def), m_alpha((def.exponent > 0 ? def.exponent : 1.0 / double(errorOrder + 1)) - def.betaWeight * def.beta)
{
}

} // namespace fieldlab
