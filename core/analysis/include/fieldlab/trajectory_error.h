#pragma once
// A run measured against a reference along the way: the error at the times both have, and which
// of the run's samples are the ends of its steps (an interpolated frame is not a state of the method).

#include "fieldlab/integrator.h"

#include <cstddef>
#include <vector>

namespace fieldlab {

/// ‖run(t) − reference(t)‖∞ at each time t of run that reference also has.
struct ErrorSeries {
    std::vector<double> t;     ///< s
    std::vector<double> error; ///< in the state's units
};

/// The error of run against reference at the times both have: the frames t0 + kΔ of both and t1,
/// two times matching within 10⁻⁶ Δ (interval = Δ, the frame interval, > 0). Both run the same way
/// from the same t0 (forward or backward); reference's times are in run's order.
ErrorSeries errorAlong(const Trajectory &run, const Trajectory &reference, double interval);

/// The samples of run that start or end an accepted step of its step records (sample 0 first),
/// not the frames between: where an invariant is measured on the method's own states.
std::vector<std::size_t> stepEnds(const Trajectory &run);

} // namespace fieldlab
