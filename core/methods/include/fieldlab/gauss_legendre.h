#pragma once
// The 2-stage Gauss–Legendre method (METHODS.md §10): order 4, A-stable, symplectic.

#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"

#include <Eigen/LU>

namespace fieldlab {

namespace detail {
enum class NewtonAttempt; // newton_progress.h
}

/// Gauss–Legendre, 2 stages: c = ½ ∓ √3/6, A = [[¼, ¼ − √3/6], [¼ + √3/6, ¼]], b = (½, ½).
///
/// The stage increments Zᵢ = Yᵢ − X0 solve Z = h (A ⊗ I) F(Z); Newton iterates with the
/// 2n×2n matrix I − h A ⊗ J, J at (X0, t0 + h/2), from Z = 0, as OneStageImplicit does (Full:
/// to convergence, J and its LU kept from step to step while they converge and h is unchanged;
/// Linearized: one iteration — a W-method, order 4 on a linear field but 2 on a nonlinear one).
/// X1 = X0 + dᵀZ with d = bᵀA⁻¹ = (−√3, √3), which is
/// X0 + h bᵀF at convergence without two more evaluations of f. Two evaluations per iteration.
class GaussLegendre4 final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static).
    explicit GaussLegendre4(const MethodInfo &info) : m_info(info) {}

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void setNewton(const NewtonDef &def) { m_newton = def; }

private:
    using Attempt = detail::NewtonAttempt;
    Attempt iterate(Evaluator &f, double t, const Vector &x, double h, bool freshJacobian);

    const MethodInfo &m_info;
    NewtonDef m_newton;
    int m_n = 0;
    Matrix m_J, m_M;
    Eigen::PartialPivLU<Matrix> m_lu;
    double m_luH = 0;
    bool m_luValid = false;
    bool m_haveJacobian = false;
    bool m_jacobianStale = true;
    Vector m_z, m_delta, m_solved, m_stage, m_f1, m_f2;
};

} // namespace fieldlab
