#pragma once
// The variable-step, variable-order multistep methods (METHODS.md §10): BDF 1–5 with Newton on
// (I − γJ), for stiff problems, and Adams–Moulton 1–12 with a fixed-point corrector, for smooth
// ones; one Nordsieck machinery, two families of coefficients.

#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"
#include "fieldlab/tolerance.h"

#include <vector>

namespace fieldlab {

/// Which coefficients the Nordsieck machinery uses.
enum class MultistepFamily {
    Bdf,   ///< backward differentiation, orders 1–5, Newton corrector (stiff)
    Adams, ///< Adams–Moulton, orders 1–12, fixed-point (functional) corrector (non-stiff)
};

/// Settings beyond the tolerance; the defaults are CVODE's (Hindmarsh et al., cvode.c).
struct MultistepDef {
    double hmin = 1e-12;
    double hmax = 1e300;
    int maxCorrectorIterations = 3; ///< MAXCOR
    double correctorCoefficient = 0.1; ///< the iteration error allowed, in error-test units (NLSCOEF)
    int stepsPerLu = 20;       ///< refactor I − γJ at least every this many steps (MSBP)
    int stepsPerJacobian = 50; ///< evaluate J at least every this many steps (MSBJ)
    double gammaChange = 0.3;  ///< refactor when |γ/γ_LU − 1| exceeds this (DGMAX)
};

/// The order-q coefficients of one family, fixed-step (ξᵢ = i): the Nordsieck correction vector
/// l = (l₀ = 1, l₁, …, l_q) — the coefficients of Λ(x) = Πᵢ₌₁^q (1 + x/i) for BDF, of
/// Λ(x) = c ∫₋₁ˣ Πᵢ₌₁^{q−1} (u + i) du with Λ(0) = 1 for Adams — and the error constants.
struct NordsieckCoefficients {
    std::vector<double> l;
    /// The local truncation error of order q as a multiple of h^{q+1} y^{(q+1)}: β_q/(q + 1) for
    /// BDF (β_q = 1/Σᵢ 1/i), |γ*_q| for Adams–Moulton.
    double errorConstant = 0;
    /// The correction Δ = yₙ − yₙ⁽⁰⁾ as a multiple of h^{q+1} y^{(q+1)}: 1 for BDF (the predictor
    /// extrapolates q + 1 past values), γ_{q−1} (Adams–Bashforth's constant) for Adams.
    double correctionConstant = 1;
};

/// The coefficients of order q (1 ≤ q ≤ 5 for BDF, ≤ 12 for Adams).
NordsieckCoefficients nordsieckCoefficients(MultistepFamily family, int q);

/// Variable-step, variable-order BDF or Adams in Nordsieck form, after LSODE (Hindmarsh, "ODEPACK,
/// a systematized collection of ODE solvers", 1983) and Byrne & Hindmarsh (ACM TOMS 1, 1975):
/// the history is the Nordsieck array z = (y, hy', h²y''/2, …, h^q y^{(q)}/q!), predicted by the
/// Pascal matrix and corrected by Δ·l with the fixed-step coefficients; a change of h rescales z
/// (zⱼ ← rʲ zⱼ: the interpolatory, fixed-leading-coefficient-free form of LSODE, not CVODE's
/// variable-coefficient one). The corrector solves Δ = γ f(y⁽⁰⁾ + Δ) − z₁⁽⁰⁾/l₁, γ = h/l₁: by Newton on
/// (I − γJ) for BDF (J analytic or by differences, reused as CVODE reuses it), by fixed-point
/// iteration for Adams. Error test, order and step selection as CVODE: ‖LTE_q‖ = C_q/K_q ‖Δ‖ ≤ 1,
/// the estimates of orders q ± 1 from z_q and from Δ − Δ_prev every q + 1 steps, the step ratio
/// η = 1/((b·E)^{1/(order+1)} + 10⁻⁶) (b = 6, 6, 10 for q − 1, q, q + 1), h kept unless η ≥ 1.5.
///
/// It starts at order 1 from (t, x) and starts again — order 1, the history forgotten — after a
/// reset() (an event's jump), after a step clipped to a clamped frame (restartAtClippedEnd) and
/// whenever a step starts from a state that is not the end of its last accepted step; a step the
/// loop throws away after acceptance (an orthant check) is undone, its restart with it. The clipped
/// step itself is a change of h (z rescaled); the frame it ends on is a step end the method did not
/// choose, and the history restarts there as at a bounce: the step after each frame is order 1's,
/// which the step records show, and rescaling z by r = h_frame/h and back by 1/r at every frame
/// (the fixed-coefficient form's weak point, its error constants assuming a constant h) is avoided.
class NordsieckMultistep final : public AdaptiveStepper {
public:
    /// info outlives the method (the registry's entries are static); tolerance is the one its error
    /// test works to (MethodEntry::internalTolerance of the user's: bdf rtol^{4/3}, adams rtol).
    NordsieckMultistep(const MethodInfo &info, MultistepFamily family, const Tolerance &tolerance,
                       const MultistepDef &def = {});

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    void startRun(int n) override;
    TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) override;
    bool hasDenseOutput() const override { return true; }
    /// The Nordsieck polynomial of the last accepted step, Σ zⱼ (θ − 1)ʲ.
    void denseOutput(double theta, Vector &out) const override;
    /// The next attempt restarts at order 1; its |h| is what order 1 allows by the history's
    /// h²y''/2 (z₂) before it is forgotten, 0 when the history is already at order 1.
    double restartAtClippedEnd() override;

    /// The order of the next step (1 before the first).
    int order() const { return m_now.nextQ; }

private:
    /// What a step leaves behind: the Nordsieck array at its end and the bookkeeping of order choice.
    struct History {
        std::vector<Vector> z; // z[0..q]
        int q = 1;
        int nextQ = 1;         // the order chosen for the next step (applied when it starts)
        double t = 0, h = 0;   // the end of the last accepted step and the scale of z
        int qwait = 2;         // steps before the next look at q ± 1
        Vector delta;          // the last accepted correction Δ, at order q and step h
        double deltaH = 0;
        int deltaQ = 0;
    };

    void start(Evaluator &f, double t, const Vector &x, double h);
    void rescale(double h);
    /// The step ratio order q − 1 allows, its error estimated from z_q (q > 1).
    double lowerOrderRatio() const { return orderRatioFromHistory(m_now.q - 1); }
    /// The step ratio order k < q allows, its error estimated from z_{k+1} = h^{k+1}y^{(k+1)}/(k+1)!.
    double orderRatioFromHistory(int k) const;
    /// Solves the corrector from the prediction m_pred; false: not converged (or f not finite).
    /// singular: the iteration matrix could not be factored.
    bool correct(Evaluator &f, double t, double h, bool &singular);
    bool setUpMatrix(Evaluator &f, double t, double gamma, bool newJacobian);
    double norm(const Vector &v) const { return m_tolerance.errorNorm(v, m_now.z[0], m_now.z[0]); }
    /// The step ratio of an estimate E of order k: 1/((bias·E)^{1/(k+1)} + 10⁻⁶).
    static double ratio(double bias, double estimate, int k);

    const MethodInfo &m_info;
    MultistepFamily m_family;
    Tolerance m_tolerance; // the internal one its error test works to (MethodEntry::internalTolerance)
    MultistepDef m_def;
    int m_maxOrder;
    int m_n = 0;
    std::vector<NordsieckCoefficients> m_coefficients; // [q], q = 1 … m_maxOrder

    History m_now, m_before; // after the last accepted step, and before it (to undo it)
    bool m_started = false, m_canUndo = false, m_firstStep = true;
    bool m_restartPending = false; // the last accepted step ended on a clamped frame
    double m_etaMax = 1e4;   // the largest step ratio allowed next (1e4 on the first step, CVODE's ETAMX1)
    int m_failures = 0;      // consecutive rejections at this t
    std::int64_t m_accepted = 0; // steps accepted since the history started
    int m_singularCount = 0;
    double m_tLast = 0;      // the start of the last accepted step

    std::vector<Vector> m_pred; // the predicted array z⁽⁰⁾
    Vector m_delta, m_y, m_fy, m_residual, m_deltaLast;
    // The corrector's matrix (BDF): J, I − γJ factored, and when they were made.
    Matrix m_J;
    IterationMatrix m_matrix;
    bool m_haveJacobian = false, m_jacobianCurrent = false;
    std::int64_t m_stepsSinceJacobian = 0, m_stepsSinceLu = 0;
    double m_crate = 1; // the corrector's convergence rate estimate
};

} // namespace fieldlab
