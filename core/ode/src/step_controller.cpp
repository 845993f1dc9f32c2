#include "fieldlab/step_controller.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

StepControllerDef defaultStepControllerDef() { return StepControllerDef{}; }

StepController::StepController(const StepControllerDef &def, int errorOrder)
    : m_def(def), m_alpha((def.exponent > 0 ? def.exponent : 1.0 / double(errorOrder + 1)) - def.betaWeight * def.beta)
{
}

double StepController::limit(double h) const
{
    const double magnitude = std::clamp(std::abs(h), m_def.hmin, m_def.hmax);
    return h < 0 ? -magnitude : magnitude;
}

StepController::Decision StepController::decide(double errorNorm, double h)
{
    const double absH = std::abs(h);
    if (!std::isfinite(errorNorm)) {
        // A NaN or infinite estimate is never a good step: shrink as hard as allowed.
        m_lastRejected = true;
        const bool pinned = absH <= m_def.hmin;
        return {false, limit(h * m_def.minFactor), pinned};
    }
    if (errorNorm <= 1.0) {
        double factor;
        if (errorNorm == 0.0) {
            factor = m_def.maxFactor;
        } else {
            factor = m_def.safety * std::pow(errorNorm, -m_alpha);
            if (m_def.beta > 0)
                factor *= std::pow(m_previousError, m_def.beta);
            factor = std::clamp(factor, m_def.minFactor, m_def.maxFactor);
        }
        // After a rejection, do not grow straight back into the failure (Hairer's rule).
        if (m_lastRejected)
            factor = std::min(factor, 1.0);
        m_previousError = std::max(errorNorm, 1e-4);
        m_lastRejected = false;
        return {true, limit(h * factor), false};
    }
    const double factor = std::clamp(m_def.safety * std::pow(errorNorm, -m_alpha), m_def.minFactor, 1.0);
    m_lastRejected = true;
    const bool pinned = absH <= m_def.hmin;
    return {false, limit(h * factor), pinned};
}

} // namespace fieldlab
