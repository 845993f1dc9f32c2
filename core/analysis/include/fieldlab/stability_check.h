#pragma once
// Whether the steps a run took were stable, step by step: at the start (tₙ, xₙ) of each accepted
// step the eigenvalues λ of J = ∂f/∂X and the step h actually taken give z = hλ, and one step
// multiplies a perturbation along λ by |R(z)| (METHODS.md §2, §5) while the exact flow multiplies
// it by e^{Re z}. The check tells three things apart:
//   - the method's instability: |R(z)| > 1 where the exact solution does not grow as fast
//     (log|R(z)| > 2·max(0, Re z); for Re z ≤ 0 simply |R(z)| > 1, Euler's |1 + hλ| > 1);
//   - the problem's own growth: |R(z)| > 1 with Re z > 0 and log|R(z)| ≤ 2 Re z — the exact
//     solution grows there too (Arenstorf's craft beside the Moon), nothing to warn about;
//   - an adaptive run held at its stability limit: the error control lets steps sit a little
//     outside the region (the perturbation grows, the estimate sees it, h shrinks), so one step
//     outside is normal. An adaptive run is flagged only when the amplification accumulated over
//     its steps — Σ log|R| over runs of steps, floored at 0 by the damping steps inside — exceeds
//     kAdaptiveGrowthBound (10³): the error control then failed to keep the mode bounded.
// Implicit methods use their own R (stabilityFunction, from the tableau), step doubling R(z/2)²
// (it keeps two half steps). Cost: one Jacobian (analytic, else forward differences) and one dense
// eigenproblem per checked step; a run checks at most checkedStepBudget(n) steps, spread evenly
// over its steps, and a system of more than kMaxCheckedDimension components is not checked.

#include "fieldlab/integrator.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/stability_function.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fieldlab {

/// Components beyond which the per-step eigenproblem (≈ 10 n³ flops) is not solved: 64.
inline constexpr int kMaxCheckedDimension = 64;
/// The factor of accumulated growth beyond which an adaptive run's steps outside count as the
/// method's instability: 10³. The control lets a mode grow from far below the tolerance until its
/// estimate reaches the tolerance, then shrinks h; dopri5 at 1e-6 on Stiff drift overshoots its
/// limit after the transient (|R| = 2.84 at t = 0.0074, where y ≈ 6e-9) and its mode grows 22-fold
/// while y stays within 1.22e-6 (1.2 atol) of the exact solution (test_stability_check).
inline constexpr double kAdaptiveGrowthBound = 1e3;

/// The most steps of one run checked for a system of n components: min(20000, 10⁸ / (10 n³)),
/// at least 1 (≈ 0.1 s of eigenproblems whatever n).
std::int64_t checkedStepBudget(int n);

/// What one step with z = hλ does, by the rule above.
enum class StepStability {
    Inside,         ///< |R(z)| ≤ 1
    ProblemGrows,   ///< |R(z)| > 1, and the exact solution grows about as fast
    MethodUnstable, ///< |R(z)| > 1 beyond the problem's own growth
};

/// The amplification |R| of one step of solver's method at z = hλ: |R(z)|, |R(z/2)|² for step doubling.
double stepAmplification(const SolverDef &solver, Complex z);
/// The verdict of one step at z = hλ.
StepStability classifyStep(const SolverDef &solver, Complex z);
/// Where the stability view places z = hλ on the method's region: z/2 for step doubling (two half
/// steps of the method), z otherwise.
Complex regionPoint(const SolverDef &solver, Complex z);

/// One checked step; its eigenvalues are StabilityReport::lambdas(step).
struct StabilityStep {
    double t = 0;           ///< start of the step
    double h = 0;           ///< signed step taken
    std::size_t first = 0;  ///< where its eigenvalues start in StabilityReport::eigenvalues
    std::size_t count = 0;  ///< how many (n, the system's dimension)
};

/// Where a finding first held.
struct StabilityFinding {
    double t = 0;              ///< start of the step
    double h = 0;              ///< the step taken
    Complex lambda;            ///< the eigenvalue
    double amplification = 0;  ///< |R(hλ)| of that step
    double flowGrowth = 0;     ///< e^{Re hλ}: what the exact solution does over the step
};

struct StabilityReport {
    bool checked = false;
    std::string notChecked;                  ///< why nothing was checked (empty when checked)
    bool adaptive = false;
    std::optional<StabilityFinding> unstable; ///< the method's instability (the ⚠): where it first held
    std::optional<StabilityFinding> grows;    ///< where the problem's own growth first made |R| > 1
    /// Adaptive runs: the first step outside the region (MethodUnstable by classifyStep) and the largest
    /// accumulated growth, when it stayed below kAdaptiveGrowthBound.
    std::optional<StabilityFinding> heldAtLimit;
    double peakGrowth = 1;           ///< largest accumulated factor of the adaptive rule (1: none)
    std::int64_t steps = 0;          ///< accepted steps of the run
    std::int64_t checkedSteps = 0;   ///< those checked
    std::int64_t outsideSteps = 0;   ///< checked steps with a MethodUnstable λ
    std::int64_t stride = 1;         ///< every stride-th accepted step was checked
    std::vector<StabilityStep> history; ///< the checked steps, in the run's order
    /// The eigenvalues of J at every checked step, side by side (one allocation, not one a step:
    /// a window's recompute checks hundreds of thousands of steps and frees them all at the next).
    std::vector<Complex> eigenvalues;

    /// The eigenvalues of J at the start of step, a step of history.
    std::span<const Complex> lambdas(const StabilityStep &step) const
    {
        return std::span<const Complex>(eigenvalues).subspan(step.first, step.count);
    }

    /// The checked step whose span [t, t + h] holds time, else the checked step nearest it; null
    /// when none was checked.
    const StabilityStep *stepAt(double time) const;
};

/// Checks the accepted steps of run, as solver took them on system. run must carry its step
/// records (OutputDef::recordSteps) and the state at each step's start among its samples (step
/// ends are: EveryStep or StepsAndFrames); a step whose start is not a sample, or whose J is not
/// finite, is skipped. Both ways (backward steps, then forward ones, samples in increasing t) is
/// read as well. Never throws: what cannot be checked is said in notChecked.
StabilityReport checkStability(const System &system, const SolverDef &solver, const Trajectory &run);

} // namespace fieldlab
