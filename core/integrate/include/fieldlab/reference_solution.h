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

/// The same at frames' frame times (frameTimes: uniform at frames.frameInterval, or geometric).
ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, const OutputDef &frames,
                                    RunControl *control = nullptr, double tolerance = kReferenceTolerance);

/// A reference with its own error estimated, and the two looser solves the estimate came from.
struct EstimatedReference {
    ReferenceSolution reference; ///< at the tolerance: what errors are measured against
    ReferenceSolution check;     ///< the same method at 10 × the tolerance
    ReferenceSolution looser;    ///< at 100 × the tolerance
};

/// The reference at tolerance with its own error estimated from the observed convergence of the
/// same method at 100, 10 and 1 × tolerance: with d₁ = ‖ref₁₀ − ref‖∞ and d₂ = ‖ref₁₀₀ − ref₁₀‖∞,
/// the errors fall by q = d₂/d₁ per decade of tolerance, so error(ref) ≈ d₁/(q − 1), q taken at
/// most 10 (no better than proportional to the tolerance); where q < 2 the solves do not converge
/// visibly and the estimate is d₁ itself. Never below ε·max‖ref‖∞; the closed form has none (0).
/// previous (optional): the level at 10 × tolerance, whose reference and check are reused.
EstimatedReference estimatedReference(const System &system, const InitialValueProblem &ivp, double interval,
                                      double tolerance, const EstimatedReference *previous = nullptr,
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
