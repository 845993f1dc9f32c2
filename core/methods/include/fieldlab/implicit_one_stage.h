#pragma once
// Implicit Euler, trapezoid and midpoint (METHODS.md §5), solved by Newton's method.

#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"

namespace fieldlab {

namespace detail {
enum class NewtonAttempt; // newton_progress.h
}

/// A one-stage implicit method X1 = X0 + h[(1 − b) f(X0, t0) + b f(X0 + c(X1 − X0), t0 + c h)]:
/// implicit Euler (b = 1, c = 1), trapezoid (b = ½, c = 1), midpoint (b = 1, c = ½).
///
/// Newton on G(X1) = 0 with iteration matrix I − h b c J, starting from X1 = X0 with J at
/// (X0, t0 + c h). The Linearized mode stops after that first iteration, which is exactly the
/// course's formulas: (I/h − J) ΔX = f(X0, t1), (2/h I − J) ΔX = f0 + f(X0, t1),
/// (I/h − J/2) ΔX = f(X0, t0 + h/2). The Full mode iterates to convergence and keeps J (and its
/// LU while h·b·c is unchanged) from step to step, refreshing it when convergence slows (past a
/// contraction rate of 10⁻² for n ≤ 8, ½ for a larger system: newton_progress.h).
///
/// Implicit Euler is b = c = 1 (L-stable; spirals inward on the rotation field), the trapezoid
/// (Crank–Nicolson) b = ½, c = 1 (A-stable, not L-stable: it rings on stiff decay, R(∞) = −1), the
/// implicit midpoint b = 1, c = ½ (A-stable, symplectic: keeps the rotation radius).
class OneStageImplicit final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static).
    OneStageImplicit(const MethodInfo &info, double b, double c) : m_info(info), m_b(b), m_c(c) {}

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void setNewton(const NewtonDef &def) { m_newton = def; }

private:
    using Attempt = detail::NewtonAttempt;
    Attempt iterate(Evaluator &f, double t, const Vector &x, double h, Vector &x1, bool freshJacobian);
    /// iterate's Newton iteration from X1 = X0, once J and the matrix are ready; N = n, or 0 for any n.
    template <int N>
    Attempt newton(Evaluator &f, double tStage, const Vector &x, double h, Vector &x1);
    bool refreshJacobian(Evaluator &f, double tStage, const Vector &at);

    const MethodInfo &m_info;
    double m_b, m_c;
    NewtonDef m_newton;
    Matrix m_J;
    bool m_haveJacobian = false;
    bool m_jacobianStale = true;
    IterationMatrix m_matrix{true}; // I − h b c J, small_lu.h's for small n
    Vector m_f0, m_stage, m_fStage, m_residual;
};

} // namespace fieldlab
