#pragma once
// Rosenbrock methods (METHODS.md §10): linearly implicit Runge–Kutta methods with the exact
// Jacobian in the formulas, one LU of I − hγJ a step and one linear solve a stage, no Newton
// iteration. rosenbrock23 (MATLAB's ode23s) and rodas4 (Hairer & Wanner's RODAS).

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"

#include <vector>

namespace fieldlab {

/// An s-stage Rosenbrock method in Hairer & Wanner's transformed variables uᵢ = Σⱼ γᵢⱼ kⱼ
/// ("Solving ODEs II", §IV.7, (7.25)), with one diagonal γ for every stage:
///   (I/(hγ) − J) uᵢ = f(t + αᵢh, X0 + Σⱼ<ᵢ aᵢⱼ uⱼ) + Σⱼ<ᵢ (cᵢⱼ/h) uⱼ + γᵢ h ∂f/∂t,
///   X1 = X0 + Σ mᵢ uᵢ, error estimate Σ eᵢ uᵢ,
/// J and ∂f/∂t taken at (t, X0). In the method's own form (kᵢ with the matrices α, Γ and the weights
/// b): a = αΓ⁻¹, C = diag(1/γ) − Γ⁻¹, m = bᵀΓ⁻¹.
struct RosenbrockTableau {
    double gamma = 0; ///< γ = γᵢᵢ: the shift of the one LU a step
    Matrix a;         ///< s × s, strictly lower triangular
    Matrix c;         ///< s × s, strictly lower triangular
    Vector m;         ///< weights of the solution
    Vector e;         ///< weights of the error estimate (X1 − X̂1)
    Vector alpha;     ///< nodes αᵢ = Σⱼ αᵢⱼ: stage i evaluates f at t + αᵢh
    Vector gammaSum;  ///< γᵢ = Σⱼ γᵢⱼ: the weight of h·∂f/∂t in stage i
    /// The last stage evaluates f at (t + h, X1) (rosenbrock23): that value is the first stage
    /// of the next step (FSAL).
    bool lastStageAtSolution = false;

    int stages() const { return int(m.size()); }
};

/// The tableau of the method stated in its own form: α strictly lower triangular, Γ lower
/// triangular with one diagonal value, b the weights of X1, e the weights of the estimate, both
/// on the kᵢ.
RosenbrockTableau rosenbrockTableau(const Matrix &alpha, const Matrix &gammaMatrix, const Vector &b, const Vector &e,
                                    bool lastStageAtSolution);

/// The Butcher tableau with the same stability function: on x' = λx a Rosenbrock method is the
/// diagonally implicit Runge–Kutta method of A = α + Γ and weights b, so R(z) = 1 + z bᵀ(I − zA)⁻¹1.
ButcherTableau stabilityTableau(const RosenbrockTableau &tableau);

/// The L-stable Rosenbrock 2(3) of MATLAB's ode23s (Shampine & Reichelt 1997, "The MATLAB ODE
/// Suite", SIAM J. Sci. Comput. 18(1)): d = 1/(2 + √2), e32 = 6 + √2,
///   W = I − h d J, k1 = W⁻¹(f(t, X0) + h d T), k2 = W⁻¹(f(t + h/2, X0 + h k1/2) − k1) + k1,
///   X1 = X0 + h k2, k3 = W⁻¹(f(t + h, X1) − e32 (k2 − f1) − 2 (k1 − f0) + h d T),
///   error h/6 (k1 − 2 k2 + k3) from the third-order stage, T = ∂f/∂t. Order 2, estimate O(h³).
RosenbrockTableau rosenbrock23Tableau();

/// RODAS of Hairer & Wanner (order 4(3), 6 stages, L-stable, stiffly accurate): the coefficients
/// of ROCOEF, METH = 1, in their rodas.f (E. Hairer, G. Wanner, "Solving Ordinary Differential
/// Equations II", Springer 1996, §VI.4, Table 4.1's RODAS; http://www.unige.ch/~hairer/software.html).
/// The error estimate is the last stage u6, the solution X1 = X0 + Σ mᵢuᵢ of its own c = 1 stages.
RosenbrockTableau rodas4Tableau();

/// One step of a Rosenbrock method, with its error estimate when asked (the embedded pair of the
/// adaptive run). J comes from the Evaluator (analytic where the system has one, else forward
/// differences), ∂f/∂t from one difference in t toward t + h, or 0 without one for an autonomous
/// field (System::isAutonomous). A step retried from the same (t, X0) after a
/// rejection keeps J, ∂f/∂t and f(t, X0) and factors I − hγJ again for the new h only.
class Rosenbrock final : public Stepper {
public:
    /// info and tableau outlive the stepper (the registry's entries are static).
    Rosenbrock(const MethodInfo &info, const RosenbrockTableau &tableau) : m_info(info), m_tableau(tableau) {}

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override;

private:
    /// J, ∂f/∂t and f at (t, x) unless they are already those of this point (the difference in t
    /// toward t + h); false when not finite.
    bool takeDerivatives(Evaluator &f, double t, const Vector &x, double h);

    const MethodInfo &m_info;
    const RosenbrockTableau &m_tableau;
    int m_n = 0;
    Matrix m_J;
    IterationMatrix m_matrix{true}; // I − hγJ, small_lu.h's for small n
    std::vector<Vector> m_u;
    std::vector<double> m_cOverH; // cᵢⱼ/h of the stage being formed
    Vector m_f0, m_dfdt, m_stage, m_fStage, m_fLast;
    double m_pointT = 0;
    Vector m_pointX;          // the (t, X0) that m_J, m_dfdt and m_f0 belong to
    bool m_haveDerivatives = false, m_haveF0 = false, m_haveLast = false;
    bool m_dfdtZero = false;  // m_dfdt ≡ 0 (autonomous): its terms are skipped
    double m_lastT = 0;       // the end of the last step when the last stage is at its solution
};

} // namespace fieldlab
