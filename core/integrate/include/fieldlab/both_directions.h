#pragma once
// Both directions of time from one seed: where its trajectory came from and where it goes.

#include "fieldlab/integrator.h"

namespace fieldlab {

/// The two runs from (t0, x0) over the same span |t1 − t0|, one each way.
struct BothDirections {
    Trajectory backward;      ///< t0 down to t0 − |t1 − t0| (samples in decreasing t)
    Trajectory forward;       ///< t0 up to t0 + |t1 − t0|
    RunResult backwardResult;
    RunResult forwardResult;

    /// One trajectory through the seed in increasing t, for drawing and export: the backward
    /// samples reversed, the seed once, then the forward ones.
    Trajectory joined() const;
};

/// Integrates ivp's span in both directions of time from ivp.x0 with the same method and output
/// policy. Like integrate(), never throws for bad settings: both results say InvalidInput.
BothDirections integrateBothDirections(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                                       const OutputDef &output, RunControl *control = nullptr);

} // namespace fieldlab
