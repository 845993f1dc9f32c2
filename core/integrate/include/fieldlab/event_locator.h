#pragma once
// Where in a step an event function first crosses from g ≥ 0 to g < 0 (a bounce, METHODS.md §7):
// by bisection on the step's interpolant.

#include "fieldlab/frame_sampler.h"
#include "fieldlab/system.h"

namespace fieldlab {

/// The first crossing inside one step.
struct EventCrossing {
    int event = -1;   ///< the event function that crosses first; −1: none
    double theta = 1; ///< where, as a fraction of the step (the upper end of its bisection)
};

/// The buffers of a search, kept by the run from step to step so that a search allocates nothing
/// once they have their sizes: g inside the step, and the Hermite end derivatives.
struct EventScratch {
    Vector g, fA, fB;
};

/// The earliest event i with gStart[i] ≥ 0 > gEnd[i] (g at both ends of span), each located by
/// bisection on the step's interpolant: 60 halvings reach the round-off of θ. When one is found,
/// xEvent holds the interpolated state at its θ.
EventCrossing locateEvent(const System &system, const StepSpan &span, const Vector &gStart, const Vector &gEnd,
                          Vector &xEvent, EventScratch &scratch);

} // namespace fieldlab
