#pragma once
// The solution errors are measured against: the closed form where the system has one, otherwise a
// tight reference solve — computed only when something on screen (an exact curve, an error) asks.

#include "fieldlab/integrator.h"

#include <string>

namespace fieldlab {

/// The tolerance of the default reference solve (rtol = atol).
constexpr double kReferenceTolerance = 1e-10;
/// The tightest tolerance a reference is tightened to: a little above kSmallestRtol (100 ε), where
/// round-off alone is as large as the tolerance.
constexpr double kTightestReferenceTolerance = 1e-13;

struct ReferenceSolution {
    Trajectory trajectory; ///< samples at the requested times
    std::string source;    ///< "exact", or the method and tolerance of the reference solve
    bool ok = false;       ///< false when the reference solve itself failed (then trajectory is partial)
    double tolerance = 0;  ///< rtol = atol of the solve (0: the closed form)
    /// Estimated ‖ref(t1) − x(t1)‖∞ of the reference itself (0: the closed form, or not estimated).
    double finalError = 0;
    /// Estimated max over the samples of ‖ref − x‖∞ of the reference itself (0: as finalError).
    double maxError = 0;
};

/// X at t0, t0 + Δ, …, t1 (and t1): the exact solution, or dopri5 at rtol = atol = tolerance with
/// its dense output, or — when that cannot finish (stiff: it runs into its step bound) — radau5 at
/// the same tolerance. control (optional) cancels the solve: then ok is false.
ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, double interval,
                                    RunControl *control = nullptr, double tolerance = kReferenceTolerance);

/// The reference at tolerance with its own error estimated: a second solve by the same method at
/// 10 × tolerance, and, since the methods' global errors are about proportional to the tolerance,
/// error(ref) ≈ ‖ref₁₀ − ref‖∞ / 10 (at t1, and the largest over the samples), never below
/// ε·max‖ref‖∞. The closed form has no error (0). check (optional) is that looser solve when the
/// caller has it already (the reference of the previous, looser, level).
ReferenceSolution estimatedReference(const System &system, const InitialValueProblem &ivp, double interval,
                                     double tolerance, const ReferenceSolution *check = nullptr,
                                     RunControl *control = nullptr);

/// ‖a(t) − b(t)‖∞ at each common sample time (matched within 10⁻⁶ of interval): the largest and
/// the one at t1 (+∞ where the sizes differ or a value is not finite; finalError +∞ when either
/// does not reach the other's end).
struct SampleDifference {
    double finalError = 0;
    double maxError = 0;
};
SampleDifference sampleDifference(const Trajectory &run, const Trajectory &reference, double interval);

/// The largest ‖x‖∞ over a trajectory's samples (0 when it is empty or not finite).
double largestNorm(const Trajectory &trajectory);

} // namespace fieldlab
