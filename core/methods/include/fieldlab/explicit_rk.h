#pragma once
// Explicit Runge–Kutta methods (METHODS.md §2): one stepper for every tableau, and classical RK4's
// own small-state path as a specialisation.

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/stepper.h"

#include <vector>

namespace fieldlab {

/// The non-zero weights of one combination x + h Σⱼ wⱼ kⱼ (a row of A, or b).
struct RungeKuttaCombination {
    std::vector<int> stage;
    std::vector<double> weight;
};

/// A tableau's combinations, prepared once per method and shared by all its steppers (the registry
/// entry holds them, MethodEntry::rows): a stepper built per call would otherwise rebuild them,
/// at a cost that rivals a short run's steps.
struct RungeKuttaRows {
    /// Stage i ≥ 1 at rows[i − 1]; b at s − 1; then those add() appended (an embedded pair's e,
    /// ẽ and dense-output rows).
    std::vector<RungeKuttaCombination> rows;

    /// The rows of A's stages 1 … s − 1 and of b, zero coefficients left out.
    static RungeKuttaRows of(const ButcherTableau &tableau);
    /// Appends the combination Σⱼ wⱼ kⱼ of the first min(|w|, s) weights (zeros left out); its index.
    int add(const Vector &w, int stages);
};

/// An explicit Runge–Kutta method given by its tableau: kᵢ = f(t + cᵢh, X0 + h Σⱼ<ᵢ aᵢⱼ kⱼ),
/// X1 = X0 + h Σ bᵢ kᵢ; s evaluations a step. Zero coefficients are skipped (an infinite k times
/// a zero weight would make a NaN the method never computes). States of at most 4 components take
/// a path of their own with the same arithmetic. Its stages and combinations are the building
/// blocks of the embedded pairs too (EmbeddedRungeKutta, embedded_rk.h).
class ExplicitRungeKutta : public Stepper {
public:
    /// info, tableau and its prepared rows (RungeKuttaRows::of(tableau), with any rows a derived
    /// method combines) outlive the stepper (the registry's entries are static).
    ExplicitRungeKutta(const MethodInfo &info, const ButcherTableau &tableau, const RungeKuttaRows &rows);

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

protected:
    const ButcherTableau &tableau() const { return m_tableau; }
    /// kᵢ, i < s (made and sized by reset()).
    Vector &stage(int i) { return m_k[std::size_t(i)]; }
    const Vector &stage(int i) const { return m_k[std::size_t(i)]; }
    /// kᵢ = f(t + cᵢh, x + h Σⱼ<ᵢ aᵢⱼ kⱼ) for i = first … last − 1, the earlier ones (k₀ at least)
    /// being in their stages already.
    void evaluateStages(Evaluator &f, double t, const Vector &x, double h, int last, int first = 1);
    /// combine()'s index of the solution's weights b.
    int solutionIndex() const { return m_tableau.stages() - 1; }
    /// out = x + h Σⱼ wⱼ kⱼ over the combination `index`; without x (nullptr), out = h Σⱼ wⱼ kⱼ.
    void combine(const Vector *x, double h, int index, Vector &out);
    /// to = from; component by component on small states (a stage the field wrote one by one).
    void copyState(const Vector &from, Vector &to) const;
    /// Whether every component of v is finite (loaded one by one on small states).
    bool finiteState(const Vector &v) const;

private:
    using Combination = RungeKuttaCombination;
    /// out = x + h Σⱼ wⱼ kⱼ (x null: h Σⱼ wⱼ kⱼ) as ((x + (h w₀) k₀) + (h w₁) k₁) + …, left to
    /// right (combineTerms, step_kernel.h: the newest stage one product and one sum from the
    /// result). N = 0: any n, by Eigen; N = 1 … 4: the same operation for operation, loaded one
    /// by one and stored as RK4's small path does (explicit_rk.cpp: store-forwarding stalls).
    template <int N>
    void combineN(const Vector *x, double h, const Combination &terms, Vector &out);
    template <int N, bool WithX>
    void combineSmall(const double *x, double h, const Combination &terms, double *out) const;
    template <int N>
    void stagesN(Evaluator &f, double t, const Vector &x, double h, int first, int last);
    template <int N>
    StepCode stepN(Evaluator &f, double t, const Vector &x, double h, Vector &x1);

    const MethodInfo &m_info;
    const ButcherTableau &m_tableau;
    const std::vector<Combination> &m_rows; ///< the prepared rows (RungeKuttaRows::rows)
    std::vector<Vector> m_k;
    Vector m_stage;
};

/// Classical Runge–Kutta, X1 = X0 + h/6 k1 + h/3 k2 + h/3 k3 + h/6 k4: its tableau's steps written out,
/// with a path for states of at most 4 components that avoids store-forwarding stalls (the
/// explorer's 2-D fields; explicit_rk.cpp).
class RungeKutta4 final : public ExplicitRungeKutta {
public:
    using ExplicitRungeKutta::ExplicitRungeKutta;
    /// Sizes nothing: a field's compiled steps need no stage buffer, and the others are sized on
    /// the first step that needs them (a fresh stepper per call allocates no stages it never uses).
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    /// By the field's compiled steps when it has them (StepKernel::rk4Steps), else none.
    std::int64_t gridSteps(Evaluator &f, double origin, double h, std::int64_t first, std::int64_t count,
                           Vector &x) override;

private:
    /// The stage buffers sized n (once: a warm stepper allocates nothing).
    void sizeStages(Eigen::Index n);

    Vector m_k1, m_k2, m_k3, m_k4, m_stage;
};

/// Whether every component of v is finite.
inline bool allFinite(const Vector &v) { return v.allFinite(); }

} // namespace fieldlab
