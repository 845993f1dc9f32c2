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

/// The contraction rate ‖δₖ‖/‖δₖ₋₁‖ past which the next step evaluates J afresh, for an iteration
/// matrix of dimension m: small for a small system, whose Jacobian and factorisation cost less
/// than the iterations a stale J adds (RADAU5's THET, Hairer & Wanner 1996, is 10⁻³ by default,
/// about 0.1 advised where J is costly), ½ for a large one, whose factorisation dominates. Any
/// iteration past it marks J stale; the next step evaluates it again. Implicit Euler on van der
/// Pol from (2.8, −2.8) over [0, 20] at h = 0.05 takes 12.5 iterations a step with J refreshed
/// past ½, 9.2 past 10⁻¹, 6.5 past 10⁻² (a J every other step) and 6.1 past 10⁻³ (nearly every
/// step); 10⁻² cost the least there.
inline double jacobianRefreshRate(int m) { return m <= kSmallLuMaxDimension ? 1e-2 : 0.5; }

/// The verdict on iteration k (from 0) whose increment has relative size `size`, previous the
/// size of iteration k − 1: converged at the tolerance or at round-off (stagnation), diverged
/// past maxContraction, or nullopt to iterate on; slow is set when the rate exceeds refreshRate
/// (jacobianRefreshRate: the next step refreshes J).
inline std::optional<NewtonAttempt> judgeIteration(const NewtonDef &def, int k, double size, double previous,
                                                   double refreshRate, bool &slow)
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
        if (rate > refreshRate)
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
