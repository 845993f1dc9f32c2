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

namespace fieldlab {

/// The coefficients of an embedded FSAL pair: an explicit tableau whose last stage is the first
/// stage of the next step (its row of A is b, its node 1, its weight 0), the error weights, and
/// the dense output.
struct EmbeddedTableau {
    ButcherTableau method; ///< s stages, the FSAL one last; c the published nodes
    Vector e;              ///< s error weights e = b − b̂: x1 − x̂1 = h Σ eᵢ kᵢ
    /// s weights of the order-4 continuous extension's last term h Σ dᵢ kᵢ (Hairer's DOPRI5 D1…D7);
    /// empty: the cubic Hermite from the step's end derivatives, O(h³).
    Vector d;
    /// The attempt a field's compiled steps make of this very pair (StepKernel::dopri5Step), or
    /// null: the stages through the Evaluator only.
    CompiledPairStep compiled = nullptr;

    int stages() const { return method.stages(); }
    bool empty() const { return method.empty(); }
    /// The s − 1 stages the solution is made of (the FSAL stage carries no weight), c the row sums
    /// of A: the tableau of the stability function R(z) and of the real-axis limit.
    ButcherTableau advancing() const;
};

/// The pair of rows a (the FSAL stage's last: b = its weights), published nodes c, error weights
/// e and dense-output weights d (empty: cubic Hermite); each list may be shorter than s (the rest is 0).
EmbeddedTableau embeddedTableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> c,
                                std::initializer_list<double> e, std::initializer_list<double> d = {});

/// The same from a table of S stages (DormandPrince54), with the compiled attempt of that pair.
template <std::size_t S>
EmbeddedTableau embeddedTableau(const std::array<std::array<double, S>, S> &a, const std::array<double, S> &c,
                                const std::array<double, S> &e, const std::array<double, S> &d,
                                CompiledPairStep compiled)
{
    EmbeddedTableau t;
    const int s = int(S);
    t.method.a = Matrix::Zero(s, s);
    t.method.c = Vector::Zero(s);
    t.e = Vector::Zero(s);
    t.d = Vector::Zero(s);
    for (int i = 0; i < s; ++i) {
        for (int j = 0; j < s; ++j)
            t.method.a(i, j) = a[std::size_t(i)][std::size_t(j)];
        t.method.c[i] = c[std::size_t(i)];
        t.e[i] = e[std::size_t(i)];
        t.d[i] = d[std::size_t(i)];
    }
    t.method.b = t.method.a.row(s - 1).transpose(); // the FSAL stage is evaluated at X1 itself
    t.compiled = compiled;
    return t;
}

/// An embedded FSAL pair given by its tableau (Bogacki–Shampine 3(2), Dormand–Prince 5(4) as in
/// Hairer's DOPRI5): X1 = X0 + h Σ bᵢ kᵢ with ExplicitRungeKutta's stages and combinations (its
/// small-state path too), err = h Σ eᵢ kᵢ, and kₛ = f(X1, t + h) taken as the next step's k₁: s − 1
/// new evaluations per step; a retry from the same point reuses k₁ as well.
class EmbeddedRungeKutta final : public ExplicitRungeKutta {
public:
    /// info and tableau outlive the stepper (the registry's entries are static).
    EmbeddedRungeKutta(const MethodInfo &info, const EmbeddedTableau &tableau);

    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override;
    bool hasDenseOutput() const override { return true; }
    /// Hairer's continuous extension x0 + θ(r2 + (1 − θ)(r3 + θ(r4 + (1 − θ) r5))) with
    /// r5 = h Σ dᵢ kᵢ, or without d the cubic Hermite on (x0, f0, x1, f1).
    void denseOutput(double theta, Vector &out) const override;

private:
    CompiledPairStep m_compiled; ///< the tableau's compiled attempt, or null
    int m_fsal;           ///< s − 1: the stage f(X1, t + h)
    int m_error;          ///< combine()'s index of e
    int m_dense = -1;     ///< combine()'s index of d; −1: cubic Hermite
    Vector m_x0, m_x1;
    // Coefficients of the continuous extension of the last accepted step (with d).
    Vector m_r1, m_r2, m_r3, m_r4, m_r5;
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
    void seedDerivative(double t, const Vector &x, const Vector &fx) override { m_pair->seedDerivative(t, x, fx); }
    bool hasDenseOutput() const override { return m_pair->hasDenseOutput(); }
    void denseOutput(double theta, Vector &out) const override { m_pair->denseOutput(theta, out); }

private:
    std::unique_ptr<Stepper> m_pair;
    Tolerance m_tolerance;
    StepController m_controller;
    MethodInfo m_info;
    Vector m_err;
};

} // namespace fieldlab
