#include "fieldlab/controlled_stepper.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

ControlledStepper::ControlledStepper(const SolverDef &def, const System &system)
    : m_def(def),
      m_system(&system),
      m_method(makeMethod(def, &system)),
      m_fixed(m_method.fixed.get()),
      m_adaptive(m_method.adaptive.get())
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

StepAttempt ControlledStepper::tryAdaptive(Evaluator &f, double t, const Vector &x, double h, double hTry,
                                           bool clipped, Vector &x1)
{
    const TryResult r = m_adaptive->tryStep(f, t, x, hTry, x1);
    if (r.code != StepCode::Ok)
        return {r.code, r.accepted, r.errorNorm, h}; // the run ends here
    const double direction = h < 0 ? -1.0 : 1.0;
    const double proposed = std::clamp(std::abs(r.hNext), m_hmin, m_hmax);
    // A step shortened to meet t1 or a frame says nothing against the longer one.
    const double next = r.accepted && clipped ? std::max(proposed, std::min(std::abs(h), m_hmax)) : proposed;
    return {r.code, r.accepted, r.errorNorm, direction * next};
}

} // namespace fieldlab
