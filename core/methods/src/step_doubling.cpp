#include "fieldlab/step_doubling.h"

#include <limits>

namespace fieldlab {

StepDoubling::StepDoubling(std::unique_ptr<Stepper> inner, const Tolerance &tolerance,
                           const StepControllerDef &controller)
    : m_inner(std::move(inner)),
      m_tolerance(tolerance),
      m_controller(controller, m_inner->info().order),
      m_info(m_inner->info())
{
    m_info.errorOrder = m_info.order;
    m_info.evalsPerStep = 3 * m_inner->info().evalsPerStep;
    m_info.denseOutput = false;
}

void StepDoubling::reset(int n)
{
    m_inner->reset(n);
    m_whole.resize(n);
    m_half.resize(n);
    m_err.resize(n);
}

TryResult StepDoubling::tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    TryResult result;
    const double half = 0.5 * h;
    StepCode code = m_inner->step(f, t, x, h, m_whole, nullptr);
    if (code == StepCode::Ok)
        code = m_inner->step(f, t, x, half, m_half, nullptr);
    if (code == StepCode::Ok) {
        m_inner->accept();
        code = m_inner->step(f, t + half, m_half, h - half, x1, nullptr);
    }
    if (code != StepCode::Ok) {
        // Non-finite stages and Newton trouble both mean "too large a step": halve and retry.
        // The run only ends on them when h is pinned at hmin.
        const StepController::Decision d = m_controller.decide(std::numeric_limits<double>::infinity(), h);
        result.code = d.underflow ? code : StepCode::Ok;
        result.accepted = false;
        result.errorNorm = std::numeric_limits<double>::infinity();
        result.hNext = m_controller.limit(code == StepCode::NonFinite ? d.hNext : half);
        return result;
    }
    m_err = x1 - m_whole;
    result.errorNorm = m_tolerance.errorNorm(m_err, x, x1);
    const StepController::Decision decision = m_controller.decide(result.errorNorm, h);
    result.accepted = decision.accepted;
    result.hNext = decision.hNext;
    if (decision.accepted)
        m_inner->accept();
    return result;
}

} // namespace fieldlab
