#pragma once
// What a run cost: the counts the course uses to compare methods (METHODS.md §2: "the cost is the
// evaluations of f").

#include <cstdint>

namespace fieldlab {

struct RunStats {
    std::int64_t accepted = 0;          ///< accepted steps
    std::int64_t rejected = 0;          ///< rejected step attempts (adaptive methods, Newton failures)
    std::int64_t fEvals = 0;            ///< evaluations of f, including finite-difference Jacobians
    /// Evaluations of f for the output alone (a Hermite frame's end derivatives, the interpolant an
    /// event is located on, the diagnosis of an early stop): not the method's cost, so not in
    /// fEvals, but f ran.
    std::int64_t outputEvals = 0;
    std::int64_t jacobianEvals = 0;     ///< Jacobian evaluations (analytic or finite differences)
    std::int64_t luDecompositions = 0;  ///< LU factorisations of Newton iteration matrices
    std::int64_t newtonIterations = 0;  ///< Newton iterations, summed over all steps
    /// Steps a multistep method took with its RK4 starter (at the start, after each event and each
    /// change of h such as a clamped frame): included in accepted, 4 evaluations each.
    std::int64_t starterSteps = 0;
    /// Order changes of a variable-order method (bdf, adams), the drops after repeated rejections included.
    std::int64_t orderChanges = 0;
    /// Starts of a variable-order method's history at order 1: the run's start, one after
    /// each event and one after each clamped frame (AdaptiveStepper::restartAtClippedEnd).
    std::int64_t restarts = 0;
    double wallSeconds = 0.0;           ///< wall time of the whole run, s

    /// The cost of two runs as one (a seed integrated backward and forward in time).
    RunStats &operator+=(const RunStats &o)
    {
        accepted += o.accepted;
        rejected += o.rejected;
        fEvals += o.fEvals;
        outputEvals += o.outputEvals;
        jacobianEvals += o.jacobianEvals;
        luDecompositions += o.luDecompositions;
        newtonIterations += o.newtonIterations;
        starterSteps += o.starterSteps;
        orderChanges += o.orderChanges;
        restarts += o.restarts;
        wallSeconds += o.wallSeconds;
        return *this;
    }
};

} // namespace fieldlab
