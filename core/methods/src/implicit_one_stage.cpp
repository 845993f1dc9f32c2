#include "fieldlab/implicit_one_stage.h"

#include "newton_progress.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// Whether every xᵢ is finite.
bool allFinite(const double *x, int n)
{
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(x[i]))
            return false;
    return true;
}

} // namespace

void OneStageImplicit::reset(int n)
{
    m_J.resize(n, n);
    m_f0.resize(n);
    m_stage.resize(n);
    m_fStage.resize(n);
    m_residual.resize(n);
    m_haveJacobian = false;
    m_jacobianStale = true;
    m_matrix.invalidate();
}

bool OneStageImplicit::refreshJacobian(Evaluator &f, double tStage, const Vector &at)
{
    f.jacobian(tStage, at, m_J);
    m_haveJacobian = true;
    m_jacobianStale = false;
    m_matrix.invalidate();
    return m_J.allFinite();
}

OneStageImplicit::Attempt OneStageImplicit::iterate(Evaluator &f, double t, const Vector &x, double h,
                                                    Vector &x1, bool freshJacobian)
{
    const double tStage = t + m_c * h;
    const double gamma = h * m_b * m_c;
    if (freshJacobian && !refreshJacobian(f, tStage, x))
        return Attempt::NonFinite;
    if (!m_matrix.valid() || m_matrix.gamma() != gamma) {
        ++f.stats().luDecompositions;
        if (!m_matrix.factor(m_J, gamma))
            return Attempt::Singular;
    }

    // The iteration for the lessons' n of 2 to 4 with n known to the compiler: its loops unrolled,
    // the same arithmetic.
    switch (x.size()) {
    case 2:
        return newton<2>(f, tStage, x, h, x1);
    case 3:
        return newton<3>(f, tStage, x, h, x1);
    case 4:
        return newton<4>(f, tStage, x, h, x1);
    default:
        return newton<0>(f, tStage, x, h, x1);
    }
}

template <int N>
OneStageImplicit::Attempt OneStageImplicit::newton(Evaluator &f, double tStage, const Vector &x, double h, Vector &x1)
{
    const bool linearized = m_newton.mode == NewtonMode::Linearized;
    const int maxIterations = linearized ? 1 : std::max(1, m_newton.maxIterations);
    const double explicitWeight = h * (1.0 - m_b);
    x1 = x;
    // The iteration on raw arrays, one loop per line of the formula: on the plane's n = 2 Eigen's
    // expressions cost more in their set-up than in their arithmetic. Each component is the
    // arithmetic the expressions did, in their order.
    const int n = N > 0 ? N : int(x.size());
    const double *x0 = x.data(), *fStage = m_fStage.data(), *f0 = m_f0.data();
    double *stage = m_stage.data(), *residual = m_residual.data(), *xNew = x1.data();
    const double implicitWeight = h * m_b;
    double previous = 0;
    const double refreshRate = detail::jacobianRefreshRate(n);
    for (int k = 0; k < maxIterations; ++k) {
        ++f.stats().newtonIterations;
        // G(X1) = X1 − X0 − h(1 − b) f0 − h b f(X0 + c(X1 − X0), t0 + c h);  δ = −M⁻¹ G.
        for (int i = 0; i < n; ++i)
            stage[i] = x0[i] + m_c * (xNew[i] - x0[i]);
        f.f(tStage, m_stage, m_fStage);
        for (int i = 0; i < n; ++i)
            residual[i] = x0[i] - xNew[i] + implicitWeight * fStage[i];
        if (explicitWeight != 0.0)
            for (int i = 0; i < n; ++i)
                residual[i] += explicitWeight * f0[i];
        if (!allFinite(residual, n))
            return Attempt::NonFinite;
        m_matrix.solve(m_residual);
        residual = m_residual.data(); // Eigen's solve, above kSmallLuMaxDimension, swaps in its scratch vector
        for (int i = 0; i < n; ++i)
            xNew[i] += residual[i];
        if (!allFinite(xNew, n))
            return Attempt::NonFinite;
        if (linearized)
            return Attempt::Converged;
        // max |δᵢ| / (1 + |xᵢ|): the Newton increment relative to the state.
        double size = 0;
        for (int i = 0; i < n; ++i)
            size = std::max(size, std::abs(residual[i]) / (1.0 + std::abs(xNew[i])));
        if (auto verdict = detail::judgeIteration(m_newton, k, size, previous, refreshRate, m_jacobianStale))
            return *verdict;
        previous = size;
    }
    return Attempt::Diverged;
}

StepCode OneStageImplicit::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    if (m_b != 1.0)
        f.f(t, x, m_f0);
    const bool linearized = m_newton.mode == NewtonMode::Linearized;
    // The course's linearised formulas use J(X0) of this very step; full Newton may reuse it.
    const bool fresh = linearized || !m_haveJacobian || m_jacobianStale;
    Attempt attempt = iterate(f, t, x, h, x1, fresh);
    if ((attempt == Attempt::Diverged || attempt == Attempt::Singular) && !fresh)
        attempt = iterate(f, t, x, h, x1, true); // a stale J may be the cause: one more try
    return detail::stepCodeOf(attempt, m_jacobianStale);
}

} // namespace fieldlab
