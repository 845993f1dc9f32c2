#include "fieldlab/reduced_implicit.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

bool ReducedMatrixAssembly::Pattern::matches(const SparseMatrix &J) const
{
    return J.isCompressed() && std::size_t(J.outerSize()) + 1 == outer.size() && std::size_t(J.nonZeros()) == inner.size() &&
           std::equal(outer.begin(), outer.end(), J.outerIndexPtr()) &&
           std::equal(inner.begin(), inner.end(), J.innerIndexPtr());
}

void ReducedMatrixAssembly::Pattern::record(const SparseMatrix &J)
{
    outer.assign(J.outerIndexPtr(), J.outerIndexPtr() + J.outerSize() + 1);
    inner.assign(J.innerIndexPtr(), J.innerIndexPtr() + J.nonZeros());
}

void ReducedMatrixAssembly::assemble(const SecondOrderSystem &system, const SparseMatrix &dFdx, const SparseMatrix &dFdv,
                                     double gamma, SparseMatrix &S)
{
    // Pinned coordinates get identity rows and columns (their Δv is zero); their entries stay in
    // the pattern as zeros, so that pinning never changes it.
    const int m = system.coordinates();
    m_fixed.resize(std::size_t(m));
    for (int i = 0; i < m; ++i)
        m_fixed[std::size_t(i)] = system.isFixed(i);
    // S is the caller's: it may have been given another pattern since (the slots would then land
    // in the wrong places), so its own pattern is compared too.
    if (m_slotsRecorded && S.rows() == m && S.cols() == m && m_assembler.hasPattern(S) && m_dFdvPattern.matches(dFdv) &&
        m_dFdxPattern.matches(dFdx)) {
        addInPlace(system, dFdx, dFdv, gamma, S);
        m_patternKept = true;
        return;
    }
    const Vector &mass = system.masses();
    m_entries.clear();
    auto addScaled = [&](const SparseMatrix &J, double scale) {
        for (int k = 0; k < J.outerSize(); ++k)
            for (SparseMatrix::InnerIterator it(J, k); it; ++it) {
                const int r = int(it.row()), c = int(it.col());
                m_entries.emplace_back(r, c, term(r, c, scale, it.value()));
            }
    };
    addScaled(dFdv, -gamma);
    addScaled(dFdx, -gamma * gamma);
    for (int i = 0; i < m; ++i)
        m_entries.emplace_back(i, i, diagonal(i, mass));
    m_assembler.assemble(m_entries, m, m, S);
    m_patternKept = m_assembler.patternKept();
    // Where each entry landed, for the next calls on the same patterns (compressed ones: an
    // uncompressed matrix's storage order is not its iteration order).
    m_slotsRecorded = dFdv.isCompressed() && dFdx.isCompressed();
    if (m_slotsRecorded) {
        m_dFdvPattern.record(dFdv);
        m_dFdxPattern.record(dFdx);
        m_slots = m_assembler.valueIndices();
    }
}

void ReducedMatrixAssembly::addInPlace(const SecondOrderSystem &system, const SparseMatrix &dFdx, const SparseMatrix &dFdv,
                                       double gamma, SparseMatrix &S) const
{
    // SparseAssembler's sums, term for term: the values start at zero and each entry is added in
    // the order of the triplets it replaces, so that S rounds as it did.
    double *values = S.valuePtr();
    std::fill(values, values + S.nonZeros(), 0.0);
    const int *slot = m_slots.data();
    auto addScaled = [&](const SparseMatrix &J, double scale) {
        const int *outer = J.outerIndexPtr(), *inner = J.innerIndexPtr();
        const double *v = J.valuePtr();
        for (int c = 0; c < J.outerSize(); ++c)
            for (int p = outer[c]; p < outer[c + 1]; ++p)
                values[*slot++] += term(inner[p], c, scale, v[p]);
    };
    addScaled(dFdv, -gamma);
    addScaled(dFdx, -gamma * gamma);
    const Vector &mass = system.masses();
    for (int i = 0, m = int(m_fixed.size()); i < m; ++i)
        values[*slot++] += diagonal(i, mass);
}

ReducedImplicit::ReducedImplicit(const SecondOrderSystem &system, const MethodInfo &info, double b, double c,
                                 const NewtonDef &newton)
    : m_system(system), m_info(info), m_b(b), m_c(c), m_newton(newton)
{
    m_info.title += " (reduced second-order form, sparse)";
}

void ReducedImplicit::reset(int n)
{
    m_m = n / 2;
    for (Vector *v : {&m_f0, &m_fStage, &m_stage})
        v->resize(n);
    for (Vector *v : {&m_dv, &m_rhs, &m_v0})
        v->resize(m_m);
    m_patternAnalysed = false;
}

bool ReducedImplicit::assemble(Evaluator &f, double t, const Vector &x, double gamma)
{
    ++f.stats().jacobianEvals;
    m_system.forceJacobians(t, x, m_dFdx, m_dFdv);
    m_sAssembly.assemble(m_system, m_dFdx, m_dFdv, gamma, m_S);
    // LDLᵀ's symbolic analysis holds only for the pattern it was made from (a spring whose ends
    // meet has no block, and the pattern changes then).
    const bool samePattern = m_patternAnalysed && m_sAssembly.patternKept();
    m_useLu = !m_system.symmetricJacobians();
    // Large symmetric systems: conjugate gradients, O(nnz) a solve, no fill-in, where LDLᵀ's
    // fill grows as N log N and its flops as N^1.5. S = M − γ∂F/∂v − γ²∂F/∂x has its condition
    // number bounded by the stiffness of one spring, not by the cloth's size, so CG's iterations
    // stay the same as the cloth grows. The first solve that does not converge falls back to the
    // factorisation (see solve()).
    m_useCg = !m_useLu && m_m >= kIterativeCoordinates;
    m_factored = false;
    if (m_useCg) {
        m_cg.setTolerance(kLinearizedSolveTolerance);
        m_cg.setMaxIterations(cgIterationCap(m_m));
        m_cg.compute(m_S);
        m_counter = &f.stats();
        return true;
    }
    return factorize(f.stats(), samePattern);
}

bool ReducedImplicit::factorize(RunStats &stats, bool samePattern)
{
    ++stats.luDecompositions;
    m_useCg = false;
    m_factored = true;
    if (!m_useLu) {
        if (!samePattern) {
            m_ldlt.analyzePattern(m_S);
            m_patternAnalysed = true;
        }
        m_ldlt.factorize(m_S);
        if (m_ldlt.info() == Eigen::Success && (m_ldlt.vectorD().array().abs() > 0).all())
            return true;
        m_useLu = true; // indefinite beyond LDLᵀ's reach: fall back to LU
    }
    m_lu.compute(m_S);
    return m_lu.info() == Eigen::Success;
}

bool ReducedImplicit::solve(Vector &rhs)
{
    if (m_useCg) {
        if (m_cg.solve(rhs, m_solution) && m_solution.allFinite()) {
            rhs.swap(m_solution);
            return true;
        }
        // Not converged (an indefinite S: springs compressed past their rest length): factorise.
        if (!factorize(*m_counter, false))
            return false;
    }
    rhs = m_useLu ? Vector(m_lu.solve(rhs)) : Vector(m_ldlt.solve(rhs));
    return rhs.allFinite();
}

double ReducedImplicit::inexactNewtonForcing(double previousForcing, double residual, double previousResidual)
{
    // Eisenstat & Walker (1996), choice 2 with γ = 0.9, α = 2: η = γ (‖Rₖ‖/‖Rₖ₋₁‖)², kept from
    // falling faster than γ ηₖ₋₁² while that is still large, within [kMinForcing, kMaxForcing].
    constexpr double gamma = 0.9;
    const double ratio = previousResidual > 0 ? residual / previousResidual : 0.0;
    double eta = gamma * ratio * ratio;
    const double floor = gamma * previousForcing * previousForcing;
    if (floor > 0.1)
        eta = std::max(eta, floor);
    return std::clamp(eta, kMinForcing, kMaxForcing);
}

void ReducedImplicit::stageState(const Vector &x, double h, const Vector &dv, Vector &stage) const
{
    // Stage point X0 + c ΔX with Δx = h v0 + γ Δv, Δv = dv.
    const double gamma = h * m_b * m_c;
    stage.head(m_m) = x.head(m_m) + m_c * (h * x.tail(m_m) + gamma * dv);
    stage.tail(m_m) = x.tail(m_m) + m_c * dv;
}

StepCode ReducedImplicit::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    const double gamma = h * m_b * m_c;
    const double tStage = t + m_c * h;
    const Vector &mass = m_system.masses();
    // f0 weighs h(1 − b); with b = 1 only the linearized step uses it, and at the stage time.
    const bool linearized = m_newton.mode == NewtonMode::Linearized;
    // f(x0) enters only through the (1 − b) part, and the linearized right-hand side.
    if (linearized || m_b != 1.0) {
        f.f(linearized && m_b == 1.0 ? tStage : t, x, m_f0);
        if (!m_f0.allFinite())
            return StepCode::NonFinite;
    } else {
        m_f0.setZero();
    }
    if (!assemble(f, tStage, x, gamma))
        return StepCode::SingularMatrix;

    const std::vector<char> &fixed = m_sAssembly.fixedCoordinates();
    auto masked = [&](Vector &r) {
        for (int i = 0; i < m_m; ++i)
            r[i] = fixed[std::size_t(i)] ? 0.0 : r[i] * mass[i];
    };

    m_dv.setZero();
    if (linearized) {
        ++f.stats().newtonIterations;
        // S Δv = M h [(1 − b) a(x0, t0) + b a(x0, t0 + ch) + b c h ∂a/∂x v0], as the dense step's
        // (I − γJ) ΔX = h [(1 − b) f(X0, t0) + b f(X0, t0 + ch)] with Δx eliminated.
        if (m_b == 1.0) {
            m_rhs = h * m_f0.tail(m_m);
        } else {
            f.f(tStage, x, m_fStage);
            if (!m_fStage.allFinite())
                return StepCode::NonFinite;
            m_rhs = (h * (1 - m_b)) * m_f0.tail(m_m) + (h * m_b) * m_fStage.tail(m_m);
        }
        masked(m_rhs);
        Vector coupling = (h * gamma) * (m_dFdx * x.tail(m_m));
        for (int i = 0; i < m_m; ++i)
            if (!fixed[std::size_t(i)])
                m_rhs[i] += coupling[i];
        if (!solve(m_rhs))
            return StepCode::NonFinite;
        m_dv = m_rhs;
    } else {
        double previous = 0;
        bool converged = false, fresh = false;
        for (int k = 0; k < m_newton.maxIterations; ++k) {
            ++f.stats().newtonIterations;
            stageState(x, h, m_dv, m_stage);
            f.f(tStage, m_stage, m_fStage);
            // −R = h(1 − b) a0 + h b a(stage) − Δv, weighted by M for the symmetric system.
            m_rhs = (h * (1 - m_b)) * m_f0.tail(m_m) + (h * m_b) * m_fStage.tail(m_m) - m_dv;
            if (!m_rhs.allFinite())
                return StepCode::NonFinite;
            masked(m_rhs);
            if (m_useCg) {
                // Inexact Newton: the correction only as exact as the residual's progress calls for.
                const double residual = m_rhs.norm();
                m_forcing = k == 0 ? kMaxForcing : inexactNewtonForcing(m_forcing, residual, m_previousResidual);
                m_previousResidual = residual;
                m_cg.setTolerance(m_forcing);
            }
            if (!solve(m_rhs))
                return StepCode::NonFinite;
            m_dv += m_rhs;
            const double size = (m_rhs.array().abs() / (1.0 + m_dv.array().abs() + x.tail(m_m).array().abs())).maxCoeff();
            if (size <= m_newton.tolerance) {
                converged = true;
                break;
            }
            const double rate = k > 0 ? size / previous : 0.0;
            if (k > 0 && rate >= 1.0 && size < 1e3 * m_newton.tolerance) {
                converged = true; // stagnation at round-off
                break;
            }
            // Diverging even with the Jacobian of the current iterate: give up.
            if (k > 0 && rate > m_newton.maxContraction && fresh)
                return StepCode::NewtonFailure;
            fresh = false;
            // Refactor only when the iteration would not converge within its cap at this rate: one
            // factorisation costs 15–30 solves, so a linear rate of 0.1–0.3 is cheaper to keep
            // (bench_cloth), while a stiff spring that turns (rate near 1) needs a fresh matrix.
            const int remaining = m_newton.maxIterations - 1 - k;
            if (k > 0 && size * std::pow(rate, remaining) > m_newton.tolerance) {
                // Slow: the Jacobian of x0 is too far from the solution's (a stiff spring that
                // turns). Re-linearise at the current stage point: full Newton.
                stageState(x, h, m_dv, m_stage);
                if (!assemble(f, tStage, m_stage, gamma))
                    return StepCode::SingularMatrix;
                fresh = true;
            }
            previous = size;
        }
        if (!converged)
            return StepCode::NewtonFailure;
    }
    x1.resize(2 * m_m);
    x1.head(m_m) = x.head(m_m) + h * x.tail(m_m) + gamma * m_dv;
    x1.tail(m_m) = x.tail(m_m) + m_dv;
    for (int i = 0; i < m_m; ++i)
        if (fixed[std::size_t(i)]) {
            x1[i] = x[i];
            x1[m_m + i] = x[m_m + i];
        }
    return x1.allFinite() ? StepCode::Ok : StepCode::NonFinite;
}

} // namespace fieldlab
