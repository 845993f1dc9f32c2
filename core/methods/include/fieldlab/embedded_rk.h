#pragma once
// Embedded Runge–Kutta pairs: the error estimate comes for free from shared stages (METHODS.md §3).

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/step_kernel.h"
#include "fieldlab/explicit_rk.h"
#include "fieldlab/step_controller.h"
#include "fieldlab/stepper.h"
#include "fieldlab/tolerance.h"

#include <array>
#include <initializer_list>
#include <memory>
#include <vector>

namespace fieldlab {

/// The coefficients of an embedded FSAL pair: an explicit tableau whose last step stage is the
/// first stage of the next step (its row of A is b, its node 1, its weight 0), the error weights,
/// and the dense output, whose extra stages (DOP853's 3) come after the step's.
struct EmbeddedTableau {
    /// The step's s stages, the FSAL one last, then the stages only the dense output evaluates;
    /// c the published nodes, b zero past the step's stages.
    ButcherTableau method;
    int pairStages = 0;    ///< s: the step's stages with the FSAL one
    Vector e;              ///< error weights e = b − b̂: x1 − x̂1 = h Σ eᵢ kᵢ
    /// The weights of a second, lower-order estimate h Σ ẽᵢ kᵢ (DOP853's b − b̂₃), combined with
    /// the first as Hairer's err = ‖e‖² / √(‖e‖² + 0.01‖ẽ‖²) (combinedErrorNorm); empty: err = ‖e‖.
    Vector e3;
    /// Rows of the continuous extension's last terms h Σ dᵢ kᵢ: Hairer's DOPRI5 D1…D7 (one row,
    /// order 4), his DOP853 D4xx…D7xx (four rows over its 16 stages, order 7). No rows: the cubic
    /// Hermite from the step's end derivatives, O(h³).
    Matrix d;
    /// The attempt a field's compiled steps make of this very pair (StepKernel::dopri5Step), or
    /// null: the stages through the Evaluator only.
    CompiledPairStep compiled = nullptr;
    /// The adaptive steps a field's compiled steps make of this pair (StepKernel::dopri5Steps,
    /// dop853Steps), or null.
    CompiledPairSteps compiledSteps = nullptr;

    int stages() const { return pairStages; }
    /// The stages the dense output evaluates when a step is interpolated (none: it needs only the step's).
    int denseStages() const { return method.stages() - pairStages; }
    bool empty() const { return method.empty(); }
    /// The s − 1 stages the solution is made of (the FSAL stage carries no weight), c the row sums
    /// of A: the tableau of the stability function R(z) and of the real-axis limit.
    ButcherTableau advancing() const;
};

/// The pair of rows a (the FSAL stage's last: b = its weights), published nodes c, error weights
/// e and dense-output weights d (empty: cubic Hermite); each list may be shorter than s (the rest is 0).
EmbeddedTableau embeddedTableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> c,
                                std::initializer_list<double> e, std::initializer_list<double> d = {});

/// The same from a table of S stages, the step's first s (DormandPrince54: all 7; DormandPrince853:
/// 13 of 16), R rows of dense-output weights, with the compiled attempt of that pair.
template <std::size_t S, std::size_t R>
EmbeddedTableau embeddedTableau(const std::array<std::array<double, S>, S> &a, const std::array<double, S> &c, int s,
                                const std::array<double, S> &e, const std::array<std::array<double, S>, R> &d,
                                CompiledPairStep compiled)
{
    EmbeddedTableau t;
    const int all = int(S);
    t.pairStages = s;
    t.method.a = Matrix::Zero(all, all);
    t.method.c = Vector::Zero(all);
    t.e = Vector::Zero(all);
    t.d = Matrix::Zero(int(R), all);
    for (int i = 0; i < all; ++i) {
        for (int j = 0; j < all; ++j)
            t.method.a(i, j) = a[std::size_t(i)][std::size_t(j)];
        t.method.c[i] = c[std::size_t(i)];
        t.e[i] = e[std::size_t(i)];
        for (std::size_t r = 0; r < R; ++r)
            t.d(int(r), i) = d[r][std::size_t(i)];
    }
    t.method.b = Vector::Zero(all);
    t.method.b.head(s) = t.method.a.row(s - 1).head(s).transpose(); // the FSAL stage is evaluated at X1 itself
    t.compiled = compiled;
    return t;
}

/// An embedded pair's combinations, prepared once per method (MethodEntry::pairRows) and shared
/// by its steppers: the tableau's rows (RungeKuttaRows::of), then e, ẽ and the dense-output rows.
struct EmbeddedRows {
    RungeKuttaRows rows;
    int error = -1;         ///< the index of e
    int error3 = -1;        ///< the index of ẽ; −1: none
    std::vector<int> dense; ///< the indices of d's rows; none: cubic Hermite

    static EmbeddedRows of(const EmbeddedTableau &tableau);
};

/// Hairer's DOP853 error of a step from the norms of its two estimates: e5² / √(e5² + 0.01 e3²)
/// (0 when both are 0); +∞ when either is not finite, so that the step is rejected.
double combinedErrorNorm(double e5, double e3);

/// An embedded FSAL pair given by its tableau (Bogacki–Shampine 3(2), Dormand–Prince 5(4) as in
/// Hairer's DOPRI5, Dormand–Prince 8(5,3) as in his DOP853): X1 = X0 + h Σ bᵢ kᵢ with
/// ExplicitRungeKutta's stages and combinations (its small-state path too), err = h Σ eᵢ kᵢ (and
/// h Σ ẽᵢ kᵢ), and kₛ = f(X1, t + h) taken as the next step's k₁: s − 1 new evaluations per step;
/// a retry from the same point reuses k₁ as well; a pair whose estimates do not use kₛ makes it
/// on acceptance only. The dense output's extra stages are evaluated
/// on the first interpolation of a step, as DOP853 makes them only when dense output is asked for.
class EmbeddedRungeKutta final : public ExplicitRungeKutta {
public:
    /// info, tableau and its rows (EmbeddedRows::of(tableau)) outlive the stepper (the registry's
    /// entries are static).
    EmbeddedRungeKutta(const MethodInfo &info, const EmbeddedTableau &tableau, const EmbeddedRows &rows);

    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override;
    bool hasDenseOutput() const override { return true; }
    /// Hairer's continuous extension r1 + θ(r2 + (1 − θ)(r3 + θ(r4 + (1 − θ)(r5 + …)))) with
    /// r5, r6, … = h Σ dᵢ kᵢ (DOPRI5: r5 only; DOP853: r5 … r8), or without d the cubic Hermite
    /// on (x0, f0, x1, f1).
    void denseOutput(double theta, Vector &out) const override;
    /// The second estimate h Σ ẽᵢ kᵢ of the last step (EmbeddedTableau::e3), or null without one.
    const Vector *secondEstimate() const { return m_error3 >= 0 ? &m_err3 : nullptr; }
    /// Adaptive steps by the field's compiled steps (EmbeddedTableau::compiledSteps), run's norm and
    /// controller filled (AdaptiveStepper::adaptiveSteps); none when the field or the pair has none.
    void compiledSteps(Evaluator &f, AdaptiveSteps &run, Vector &x);

private:
    /// stage(0) = f(t, x), evaluated unless the last accepted step left it there (FSAL).
    void firstStageAt(Evaluator &f, double t, const Vector &x);
    /// The continuous extension's coefficients of the last accepted step, its stages as step()
    /// left them (k₁ in stage 0), the extra ones evaluated.
    void fillDense();
    /// On the first interpolation of a step that needs them: the extra stages, then fillDense().
    void completeDense();

    CompiledPairStep m_compiled; ///< the tableau's compiled attempt, or null
    CompiledPairSteps m_compiledSteps; ///< the tableau's compiled adaptive steps, or null
    int m_fsal;           ///< s − 1: the stage f(X1, t + h)
    int m_stagesAll;      ///< the step's and the dense output's stages
    int m_error;          ///< combine()'s index of e
    int m_error3;         ///< combine()'s index of ẽ; −1: none
    /// The estimates do not use f(X1, t + h) (DOP853): it is evaluated for an accepted step only,
    /// in accept(), as Hairer's code does (11 evaluations a rejected attempt, 12 an accepted one).
    bool m_fsalOnAccept;
    const std::vector<int> &m_dense; ///< combine()'s indices of d's rows; none: cubic Hermite
    Vector m_x0, m_x1, m_err3;
    /// Coefficients of the continuous extension of the last accepted step (with d): x0, x1 − x0,
    /// h f0 − (x1 − x0), (x1 − x0) − h f1 − r₃, then h Σ dᵢ kᵢ for each row of d.
    std::vector<Vector> m_r;
    Evaluator *m_f = nullptr;  ///< the last step's evaluator: the dense output's extra stages use it
    bool m_denseReady = false; ///< m_r holds the last accepted step's extension
    double m_h = 0, m_tStep = 0;
    double m_tFsal = 0;   // stage(0) = f at (m_tFsal, the state the next step starts from)
    bool m_haveFsal = false;
};

/// An embedded pair driven by a StepController: one attempt, accepted or rejected.
class EmbeddedAdaptive final : public AdaptiveStepper {
public:
    EmbeddedAdaptive(std::unique_ptr<Stepper> pair, const Tolerance &tolerance,
                     const StepControllerDef &controller);

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    void startRun(int n) override
    {
        reset(n);
        m_controller.startRun();
    }
    TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) override;
    /// By the pair's compiled steps (EmbeddedRungeKutta::compiledSteps) under the mixed norm.
    void adaptiveSteps(Evaluator &f, AdaptiveSteps &run, Vector &x) override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override { m_pair->seedDerivative(t, x, fx); }
    bool hasDenseOutput() const override { return m_pair->hasDenseOutput(); }
    void denseOutput(double theta, Vector &out) const override { m_pair->denseOutput(theta, out); }

private:
    std::unique_ptr<Stepper> m_pair;
    EmbeddedRungeKutta *m_embedded; ///< m_pair as an embedded pair, or null (a Rosenbrock method)
    Tolerance m_tolerance;
    StepController m_controller;
    MethodInfo m_info;
    Vector m_err;
};

} // namespace fieldlab
