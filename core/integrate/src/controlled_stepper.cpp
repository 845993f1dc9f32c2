#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"

namespace fieldlab {

ControlledStepper::ControlledStepper(const SolverDef &def, const System &system)
    : m_def(def),
      m_system(&system),
      m_method(makeMethod(def, &system)),
      m_fixed(m_method.fixed.get()),
      m_adaptive(m_method.adaptive.get()),
      m_refusal(validateMethodFor(system, def))
{
}

void ControlledStepper::startRun(int n, double hmin, double hmax)
{
    m_hmin = hmin;
    m_hmax = hmax;
    if (m_fixed)
        m_fixed->reset(n);
    else
        m_adaptive->startRun(n);
}

void ControlledStepper::reset(int n)
{
    if (m_fixed)
        m_fixed->reset(n);
    else
        m_adaptive->reset(n);
}

void ControlledStepper::seedDerivative(double t, const Vector &x, const Vector &fx)
{
    if (m_fixed)
        m_fixed->seedDerivative(t, x, fx);
    else
        m_adaptive->seedDerivative(t, x, fx);
}

} // namespace fieldlab
