#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"

#include <stdexcept>

namespace fieldlab {

namespace {

/// def's method entry; throws std::invalid_argument with the message of validateSolverDef(def).
const MethodEntry &checkedEntry(const SolverDef &def)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    const std::optional<std::string> problem = entry != nullptr ? validateSolverDef(def, *entry) : validateSolverDef(def);
    if (problem)
        throw std::invalid_argument(*problem);
    return *entry;
}

} // namespace

ControlledStepper::ControlledStepper(const SolverDef &def, const System &system)
    : ControlledStepper(def, system, checkedEntry(def))
{
}

ControlledStepper::ControlledStepper(const SolverDef &def, const System &system, const MethodEntry &entry)
    : m_def(def),
      m_system(&system),
      m_entry(&entry),
      m_method(makeMethod(def, entry, &system)),
      m_fixed(m_method.fixed.get()),
      m_adaptive(m_method.adaptive.get())
{
    // What validateMethodFor adds to validateSolverDef, which def has passed.
    m_refusal = denseMethodProblem(def, entry, system);
    if (!m_refusal)
        m_refusal = secondOrderProblem(def, entry, system);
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
