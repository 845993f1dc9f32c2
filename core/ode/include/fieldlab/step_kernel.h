#pragma once
// A compiled field's own steps: a method's arithmetic instantiated with the field's f inline, on a
// state of compile-time size. One indirect call a step instead of one per evaluation, and the
// stages stay in registers (the steppers reach it through System::stepKernel()).

#include "fieldlab/dormand_prince.h"
#include "fieldlab/step_controller.h"
#include "fieldlab/tolerance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace fieldlab {

/// Whether an attempt of |h| from t reaches end or within 1 % of a step of it, so that the loop
/// clips it to end rather than leave a sliver (true for a NaN |h|: never a step of its own).
inline bool attemptReaches(double absH, double t, double end, double direction)
{
    return !(absH * 1.01 < direction * (end - t));
}

/// Whether |h| is at the run's hmin, give or take its rounding: a rejection there is a step-size
/// underflow.
inline bool stepAtMinimum(double absH, double hmin) { return absH <= hmin * (1 + 1e-9); }

/// A run of whole adaptive steps that nothing watches one by one (StepKernel::dopri5Steps): the
/// loop's settings in, where the steps ended out. Each attempt is the step-by-step loop's own: the
/// pair's attempt, the mixed scaled RMS norm (Tolerance::mixedNorm, or mixedCombinedNorm of
/// DOP853's two estimates), StepController::decide, the run's clamp of the next step
/// (ControlledStepper), so that the steps are the same bit for bit.
struct AdaptiveSteps {
    const Tolerance *tolerance = nullptr;    ///< a Mixed one
    StepController *controller = nullptr;    ///< the stepper's, its memory carried on
    double runHmin = 0, runHmax = 0;         ///< the run's bounds of a proposed |h|
    /// The steps stay short of it: an attempt that reaches it (attemptReaches: the loop clips it
    /// to t1, or cuts it at a frame) or of |h| at hmin (stepAtMinimum: a rejection there ends the
    /// run) or with t + h = t is left to the loop, which then takes over.
    double end = 0;
    double direction = 1;
    std::int64_t maxAttempts = 0;
    double t = 0, h = 0;                     ///< in: where the steps start and the step to try; out: where they stopped
    std::int64_t accepted = 0, rejected = 0, evaluations = 0;
    double lastH = 0;                        ///< the last attempt's h
    double lastErrorNorm = 0;                ///< the last attempt's scaled error
    bool lastRejected = false;               ///< the last attempt was rejected

    std::int64_t attempts() const { return accepted + rejected; }
    /// Whether the loop would make an attempt of h from t itself (see end).
    bool leftToTheLoop() const
    {
        return attemptReaches(std::abs(h), t, end, direction) || stepAtMinimum(std::abs(h), runHmin) || t + h == t;
    }
};

/// Whole steps of the explicit methods on a field compiled into them. The results are bit for
/// bit those of the general steppers (explicit_rk.cpp): the same operations in the same order.
class StepKernel {
public:
    virtual ~StepKernel() = default;

    /// One classical RK4 step from (t, x) to x1, both n doubles (4 evaluations of f).
    virtual void rk4Step(double t, const double *x, double h, double *x1) const = 0;

    /// RK4 steps of h in place on x, step i from t = origin + (first + i)·h for i < count (the
    /// integration loop's grid, StepGrid): rk4Step's steps one after the other, the state kept in
    /// registers between them. Stops before a step whose end is not finite, x left at the last
    /// finite state; returns the steps made (4 evaluations each).
    virtual std::int64_t rk4Steps(double origin, double h, std::int64_t first, std::int64_t count, double *x) const = 0;

    /// One attempt of the Dormand–Prince 5(4) pair (DormandPrince54) from (t, x), k[0] = f(t, x)
    /// given (FSAL): the stages k[1] … k[5], x1 = x + h Σ bᵢkᵢ and, when x1 is finite, the FSAL stage
    /// k[6] = f(t + h, x1) and (err not null) err = h Σ eᵢkᵢ. Each k[i] is n doubles. Returns whether
    /// x1 is finite (5 evaluations if not, 6 if so).
    virtual bool dopri5Step(double t, const double *x, double h, double *const *k, double *x1, double *err) const = 0;

    /// One attempt of Dormand–Prince 8(5,3) (DormandPrince853) as dopri5Step, but for its FSAL
    /// stage: k[1] … k[11], x1 and err = h Σ e5ᵢkᵢ; f(t + h, x1) waits for the step's acceptance
    /// (11 evaluations), and its buffer k[12] meanwhile takes the second estimate h Σ e3ᵢkᵢ.
    virtual bool dop853Step(double t, const double *x, double h, double *const *k, double *x1, double *err) const = 0;

    /// Adaptive dopri5 steps in place on x from run.t, k1 = f(run.t, x) given and left as f at
    /// the end (FSAL), while run.attempts() < run.maxAttempts and run.leftToTheLoop() is false:
    /// each attempt dopri5Step's, its error norm, the controller and the clamp as AdaptiveSteps
    /// says, with the state, k1 and the stages in registers. Fills run's counts and where it stopped.
    virtual void dopri5Steps(AdaptiveSteps &run, double *x, double *k1) const = 0;

    /// Adaptive dop853 steps as dopri5Steps: each attempt dop853Step's, Hairer's combined norm of
    /// its two estimates (Tolerance::mixedCombinedNorm), and on acceptance f(t + h, x1) as the next
    /// k1 (12 evaluations an accepted step, 11 a rejected one).
    virtual void dop853Steps(AdaptiveSteps &run, double *x, double *k1) const = 0;
};

/// Adaptive steps of a pair by a field's compiled steps, as StepKernel::dopri5Steps.
using CompiledPairSteps = void (StepKernel::*)(AdaptiveSteps &run, double *x, double *k1) const;

/// An embedded pair's attempt by a field's compiled steps, as StepKernel::dopri5Step.
using CompiledPairStep = bool (StepKernel::*)(double t, const double *x, double h, double *const *k, double *x1,
                                              double *err) const;

/// The non-zero terms of the first `upTo` weights of a row: what a combination sums.
template <std::size_t S>
struct WeightTerms {
    int count = 0;
    std::array<int, S> stage{};
    std::array<double, S> weight{};
};

template <std::size_t S>
constexpr WeightTerms<S> nonZeroTerms(const std::array<double, S> &w, int upTo)
{
    WeightTerms<S> terms;
    for (int j = 0; j < upTo; ++j)
        if (w[std::size_t(j)] != 0) {
            terms.stage[std::size_t(terms.count)] = j;
            terms.weight[std::size_t(terms.count)] = w[std::size_t(j)];
            ++terms.count;
        }
    return terms;
}

/// out = x + h Σₘ wₘ kₘ over `count` terms (WithX false: without x), component by component as
/// the explicit methods round it: no term x (+ 0); else ((x + (h·w₀)·k₀) + (h·w₁)·k₁) + …, left
/// to right, as Boost.Odeint's scale_sum and RK4's own arithmetic. The newest stage, last, is then
/// one product and one sum from the result, where x + h·(Σ wₘkₘ) put two of each between them:
/// on a small field the stages are a chain of such sums, and its length is the step's cost.
/// weight(m) and stage(m) give term m's weight and stage; store(out, v) writes v(i) for i < N.
template <int N, bool WithX, class Weight, class Stage, class Store>
inline void combineTerms(const double *x, double h, int count, Weight &&weight, Stage &&stage, double *out,
                         Store &&store)
{
    if (count == 0) {
        store(out, [&](int i) {
            if constexpr (WithX)
                return x[i] + 0.0;
            else
                return 0.0;
        });
        return;
    }
    store(out, [&](int i) {
        double sum = (h * weight(0)) * stage(0)[i];
        if constexpr (WithX)
            sum = x[i] + sum;
        for (int m = 1; m < count; ++m)
            sum += (h * weight(m)) * stage(m)[i];
        return sum;
    });
}

/// Classical RK4 on N components: k₁ = f(t, x), k₂ = f(t + h/2, x + h/2·k₁), k₃ = f(t + h/2,
/// x + h/2·k₂), k₄ = f(t + h, x + h·k₃), x₁ = (((x + h/6·k₁) + h/3·k₂) + h/3·k₃) + h/6·k₄,
/// component by component in this order (RungeKutta4's Eigen expressions compute the same): all
/// of x₁ but its last term is summed while k₄ is evaluated. eval(i, t) writes
/// stage kᵢ₊₁ = f(t, input) where the input of stage 0 is x and of the others `stage`, which store(s, v)
/// fills with v(j) for j < N before each; store(x1, v) writes the result.
template <int N, class Eval, class Store>
inline void rk4Arithmetic(Eval &&eval, Store &&store, double t, const double *x, double h, double *x1,
                          const double *k1, const double *k2, const double *k3, const double *k4, double *stage)
{
    const double half = 0.5 * h, sixth = h / 6.0, third = h / 3.0;
    eval(0, t);
    store(stage, [&](int i) { return x[i] + half * k1[i]; });
    eval(1, t + half);
    store(stage, [&](int i) { return x[i] + half * k2[i]; });
    eval(2, t + half);
    store(stage, [&](int i) { return x[i] + h * k3[i]; });
    eval(3, t + h);
    store(x1, [&](int i) { return x[i] + sixth * k1[i] + third * k2[i] + third * k3[i] + sixth * k4[i]; });
}

/// The steps of a field f(t, const S &x, S &dxdt) with S = std::array<double, N>: what a compiled
/// preset inherits to offer them (f a generic lambda, equally callable on Vector).
template <int N, class F>
class CompiledSteps : public StepKernel {
public:
    using State = std::array<double, N>;

    explicit CompiledSteps(const F &f) : m_field(f) {}

    void rk4Step(double t, const double *x, double h, double *x1) const override
    {
        State in;
        for (int i = 0; i < N; ++i)
            in[std::size_t(i)] = x[i];
        State out = rk4(t, in, h);
        for (int i = 0; i < N; ++i)
            x1[i] = out[std::size_t(i)];
    }

    std::int64_t rk4Steps(double origin, double h, std::int64_t first, std::int64_t count, double *x) const override
    {
        State state;
        for (int i = 0; i < N; ++i)
            state[std::size_t(i)] = x[i];
        std::int64_t done = 0;
        for (; done < count; ++done) {
            const State next = rk4(origin + double(first + done) * h, state, h);
            bool finite = true;
            for (int i = 0; i < N; ++i)
                finite = finite && std::isfinite(next[std::size_t(i)]);
            if (!finite)
                break;
            state = next;
        }
        for (int i = 0; i < N; ++i)
            x[i] = state[std::size_t(i)];
        return done;
    }

    bool dopri5Step(double t, const double *x, double h, double *const *k, double *x1, double *err) const override
    {
        return pairStep<DormandPrince54, DormandPrince54::stages, &DormandPrince54::e, true>(t, x, h, k, x1, err);
    }

    bool dop853Step(double t, const double *x, double h, double *const *k, double *x1, double *err) const override
    {
        return pairStep<DormandPrince853, DormandPrince853::pairStages, &DormandPrince853::e5, false,
                        &DormandPrince853::e3, true>(t, x, h, k, x1, err);
    }

    void dopri5Steps(AdaptiveSteps &run, double *x, double *k1) const override
    {
        pairSteps<DormandPrince54, DormandPrince54::stages, &DormandPrince54::e, true>(run, x, k1);
    }

    void dop853Steps(AdaptiveSteps &run, double *x, double *k1) const override
    {
        pairSteps<DormandPrince853, DormandPrince853::pairStages, &DormandPrince853::e5, false,
                  &DormandPrince853::e3, true>(run, x, k1);
    }

private:
    /// One attempt of the pair P from its table on S stages ks (ks[0] = f(t, in) given): the
    /// step's stages (the FSAL one last), x1 into out, error weights *E into err; with fsal,
    /// f(t + h, x1) into ks[S − 1] once x1 is finite; without, and with second error weights E3
    /// (withE3), h Σ E3ᵢkᵢ into ks[S − 1] (with err). Returns whether x1 is finite. Flattened:
    /// GCC otherwise calls the field out of line for one stage of the attempt, and the stage
    /// sequence as a function apart, with the stages in memory between the two.
    template <class P, int S, const std::array<double, P::stages> *E, bool fsal,
              const std::array<double, P::stages> *E3, bool withE3>
    [[gnu::flatten]] bool pairAttempt(double t, const State &in, double h, State *ks, State &out, double *err) const
    {
        constexpr std::size_t all = std::size_t(P::stages);
        State stage{};
        // x + h Σ wₘ kₘ (or without x) over a row's non-zero terms, a constant of the type: the
        // loops unroll on the coefficients.
        const auto combineRow = [&](auto row, auto withX, double *to) {
            constexpr WeightTerms<all> terms = decltype(row)::value;
            const auto weight = [&](int m) { return terms.weight[std::size_t(m)]; };
            const auto from = [&](int m) { return ks[std::size_t(terms.stage[std::size_t(m)])].data(); };
            combineTerms<N, decltype(withX)::value>(in.data(), h, terms.count, weight, from, to, store);
        };
        using WithX = std::true_type;
        // Stages 1 … S − 2 from their rows of A.
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((combineRow(std::integral_constant<WeightTerms<all>, nonZeroTerms(P::a[I + 1], int(I) + 1)>{}, WithX{},
                         stage.data()),
              m_field(t + P::c[I + 1] * h, stage, ks[I + 1])),
             ...);
        }(std::make_index_sequence<std::size_t(S - 2)>{});
        // x1 by b, the FSAL stage's row.
        combineRow(std::integral_constant<WeightTerms<all>, nonZeroTerms(P::a[S - 1], S - 1)>{}, WithX{}, out.data());
        bool finite = true;
        for (int i = 0; i < N; ++i)
            finite = finite && std::isfinite(out[std::size_t(i)]);
        if (finite) {
            if constexpr (fsal)
                m_field(t + h, out, ks[S - 1]);
            if (err != nullptr)
                combineRow(std::integral_constant<WeightTerms<all>, nonZeroTerms(*E, S)>{}, std::false_type{}, err);
            if constexpr (!fsal && withE3) // a flag, not E3 != nullptr: GCC's -fsanitize=undefined does not fold that
                if (err != nullptr)
                    combineRow(std::integral_constant<WeightTerms<all>, nonZeroTerms(*E3, S)>{}, std::false_type{},
                               ks[S - 1].data());
        }
        return finite;
    }

    /// pairAttempt on stages given as n-double buffers k[0] … k[S − 1] (k[0] read, the others
    /// written as far as the attempt went).
    template <class P, int S, const std::array<double, P::stages> *E, bool fsal,
              const std::array<double, P::stages> *E3 = E, bool withE3 = false>
    bool pairStep(double t, const double *x, double h, double *const *k, double *x1, double *err) const
    {
        State in, ks[S]{}, out{};
        for (int i = 0; i < N; ++i) {
            in[std::size_t(i)] = x[i];
            ks[0][std::size_t(i)] = k[0][i];
        }
        const bool finite = pairAttempt<P, S, E, fsal, E3, withE3>(t, in, h, ks, out, err);
        // The second estimate stands in the last buffer only when err was asked for.
        const int written = finite && (fsal || (withE3 && err != nullptr)) ? S : S - 1;
        for (int i = 0; i < N; ++i) {
            x1[i] = out[std::size_t(i)];
            for (int j = 1; j < written; ++j)
                k[j][i] = ks[j][std::size_t(i)];
        }
        return finite;
    }

    /// Adaptive steps of the pair as AdaptiveSteps says (dopri5Steps, dop853Steps), the state, k1
    /// and the stages kept here from one attempt to the next.
    template <class P, int S, const std::array<double, P::stages> *E, bool fsal,
              const std::array<double, P::stages> *E3 = E, bool withE3 = false>
    void pairSteps(AdaptiveSteps &run, double *x, double *k1) const
    {
        State state, next{}, err{}, ks[S]{}; // zeroed once a call: no path reads one unwritten, and no compiler need prove it
        for (int i = 0; i < N; ++i) {
            state[std::size_t(i)] = x[i];
            ks[0][std::size_t(i)] = k1[i];
        }
        while (run.attempts() < run.maxAttempts && !run.leftToTheLoop()) {
            const double h = run.h;
            const bool finite = pairAttempt<P, S, E, fsal, E3, withE3>(run.t, state, h, ks, next, err.data());
            // As EmbeddedRungeKutta::step counts: a pair without FSAL evaluates f(t + h, x1) on acceptance.
            run.evaluations += finite && fsal ? S - 1 : S - 2;
            // An attempt whose end is not finite is a rejection (as EmbeddedAdaptive::tryStep's).
            double norm = std::numeric_limits<double>::infinity();
            if (finite) {
                if constexpr (withE3)
                    norm = run.tolerance->mixedCombinedNorm(err.data(), ks[S - 1].data(), state.data(), next.data(), N);
                else
                    norm = run.tolerance->mixedNorm(err.data(), state.data(), next.data(), N);
            }
            const StepDecision decision = run.controller->decide(norm, h);
            const double nextH = std::clamp(std::abs(decision.hNext), run.runHmin, run.runHmax);
            run.lastH = h;
            run.lastErrorNorm = norm;
            run.lastRejected = !decision.accepted;
            if (decision.accepted) {
                ++run.accepted;
                if constexpr (fsal) {
                    ks[0] = ks[S - 1]; // f(t + h, x1) starts the next step
                } else {
                    m_field(run.t + h, next, ks[0]); // EmbeddedRungeKutta::accept's evaluation
                    ++run.evaluations;
                }
                run.t += h;
                state = next;
            } else {
                ++run.rejected; // a retry from the same point keeps k1
            }
            run.h = h < 0 ? -nextH : nextH;
        }
        for (int i = 0; i < N; ++i) {
            x[i] = state[std::size_t(i)];
            k1[i] = ks[0][std::size_t(i)];
        }
    }

    /// Writes v(i), i < N, one by one: the kernels keep their stages in registers.
    static constexpr auto store = [](double *to, auto value) {
        for (int i = 0; i < N; ++i)
            to[i] = value(i);
    };

    State rk4(double t, const State &x, double h) const
    {
        State stage{}, k[4]{}, x1{}; // zeros the compiler drops: every entry is written before it is read
        const auto eval = [&](int i, double ti) { m_field(ti, i == 0 ? x : stage, k[i]); };
        rk4Arithmetic<N>(eval, store, t, x.data(), h, x1.data(), k[0].data(), k[1].data(), k[2].data(), k[3].data(),
                         stage.data());
        return x1;
    }

    F m_field;
};

} // namespace fieldlab
