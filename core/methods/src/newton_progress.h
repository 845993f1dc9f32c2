#pragma once
// The convergence test of a full Newton iteration and how an attempt ends, shared by the implicit
// methods that iterate on the dense system (OneStageImplicit, GaussLegendre4). Internal to
// fieldlab_methods.

#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"

#include <optional>

namespace fieldlab::detail {

/// How an attempt at a step's implicit equations ended.
enum class NewtonAttempt { Converged, Diverged, Singular, NonFinite };

/// The verdict on iteration k (from 0) whose increment has relative size `size`, previous the
/// size of iteration k − 1: converged at the tolerance or at round-off (stagnation), diverged
/// past maxContraction, or nullopt to iterate on; slow is set when the rate exceeds ½ (refresh J).
inline std::optional<NewtonAttempt> judgeIteration(const NewtonDef &def, int k, double size, double previous, bool &slow)
{
    if (size <= def.tolerance)
        return NewtonAttempt::Converged;
    if (k > 0) {
        const double rate = size / previous;
        // Stagnation at round-off is convergence; growth is divergence.
        if (rate >= 1.0 && size < 1e3 * def.tolerance)
            return NewtonAttempt::Converged;
        if (rate > def.maxContraction)
            return NewtonAttempt::Diverged;
        if (rate > 0.5)
            slow = true;
    }
    return std::nullopt;
}

/// The step code of an attempt; every failure marks the Jacobian stale.
inline StepCode stepCodeOf(NewtonAttempt attempt, bool &jacobianStale)
{
    if (attempt == NewtonAttempt::Converged)
        return StepCode::Ok;
    jacobianStale = true;
    switch (attempt) {
    case NewtonAttempt::Diverged:
        return StepCode::NewtonFailure;
    case NewtonAttempt::Singular:
        return StepCode::SingularMatrix;
    default:
        return StepCode::NonFinite;
    }
}

} // namespace fieldlab::detail
