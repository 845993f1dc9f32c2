#include "fieldlab/gauss_legendre.h"

#include "newton_progress.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

const double kSqrt3 = std::sqrt(3.0);
const double kC1 = 0.5 - kSqrt3 / 6, kC2 = 0.5 + kSqrt3 / 6;
const double kA11 = 0.25, kA12 = 0.25 - kSqrt3 / 6, kA21 = 0.25 + kSqrt3 / 6, kA22 = 0.25;

/// max |δᵢ| / (1 + |zᵢ|) over both stages: the Newton increment relative to the state's scale.
double relativeSize(const Vector &delta, const Vector &x)
{
    const int n = int(x.size());
    const auto scale = 1.0 + x.array().abs();
    return std::max((delta.head(n).array().abs() / scale).maxCoeff(), (delta.tail(n).array().abs() / scale).maxCoeff());
}

} // namespace

void GaussLegendre4::reset(int n)
{
    m_n = n;
    m_J.resize(n, n);
    m_z.resize(2 * n);
    m_delta.resize(2 * n);
    m_solved.resize(2 * n);
    m_stage.resize(n);
    m_f1.resize(n);
    m_f2.resize(n);
    m_luValid = false;
    m_haveJacobian = false;
    m_jacobianStale = true;
}

GaussLegendre4::Attempt GaussLegendre4::iterate(Evaluator &f, double t, const Vector &x, double h, bool freshJacobian)
{
    const int n = m_n;
    if (freshJacobian) {
        f.jacobian(t + 0.5 * h, x, m_J);
        m_haveJacobian = true;
        m_jacobianStale = false;
        m_luValid = false;
        if (!m_J.allFinite())
            return Attempt::NonFinite;
    }
    if (!m_luValid || m_luH != h) {
        // M = I − h A ⊗ J, block by block.
        m_M.resize(2 * n, 2 * n);
        m_M.topLeftCorner(n, n) = -(h * kA11) * m_J;
        m_M.topRightCorner(n, n) = -(h * kA12) * m_J;
        m_M.bottomLeftCorner(n, n) = -(h * kA21) * m_J;
        m_M.bottomRightCorner(n, n) = -(h * kA22) * m_J;
        m_M.diagonal().array() += 1.0;
        ++f.stats().luDecompositions;
        m_lu.compute(m_M);
        m_luH = h;
        m_luValid = pivotsRegular(m_lu.matrixLU().diagonal());
        if (!m_luValid)
            return Attempt::Singular;
    }
    const bool linearized = m_newton.mode == NewtonMode::Linearized;
    const int maxIterations = linearized ? 1 : std::max(1, m_newton.maxIterations);
    m_z.setZero();
    double previous = 0;
    const double refreshRate = detail::jacobianRefreshRate(2 * n); // M is 2n × 2n
    for (int k = 0; k < maxIterations; ++k) {
        ++f.stats().newtonIterations;
        m_stage = x + m_z.head(n);
        f.f(t + kC1 * h, m_stage, m_f1);
        m_stage = x + m_z.tail(n);
        f.f(t + kC2 * h, m_stage, m_f2);
        // −G(Z) = h (A ⊗ I) F − Z;  δ = M⁻¹ (−G).
        m_delta.head(n) = (h * kA11) * m_f1 + (h * kA12) * m_f2 - m_z.head(n);
        m_delta.tail(n) = (h * kA21) * m_f1 + (h * kA22) * m_f2 - m_z.tail(n);
        if (!m_delta.allFinite())
            return Attempt::NonFinite;
        m_solved.noalias() = m_lu.solve(m_delta);
        m_delta.swap(m_solved);
        m_z += m_delta;
        if (!m_z.allFinite())
            return Attempt::NonFinite;
        if (linearized)
            return Attempt::Converged;
        const double size = relativeSize(m_delta, x);
        if (auto verdict = detail::judgeIteration(m_newton, k, size, previous, refreshRate, m_jacobianStale))
            return *verdict;
        previous = size;
    }
    return Attempt::Diverged;
}

StepCode GaussLegendre4::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    const bool linearized = m_newton.mode == NewtonMode::Linearized;
    const bool fresh = linearized || !m_haveJacobian || m_jacobianStale;
    Attempt attempt = iterate(f, t, x, h, fresh);
    if ((attempt == Attempt::Diverged || attempt == Attempt::Singular) && !fresh)
        attempt = iterate(f, t, x, h, true); // a stale J may be the cause: one more try
    if (attempt == Attempt::Converged) {
        // d = bᵀA⁻¹ = (−√3, √3).
        x1 = x + kSqrt3 * (m_z.tail(m_n) - m_z.head(m_n));
        if (!x1.allFinite())
            return StepCode::NonFinite;
    }
    return detail::stepCodeOf(attempt, m_jacobianStale);
}

} // namespace fieldlab
