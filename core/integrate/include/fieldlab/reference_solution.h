#pragma once
// The solution errors are measured against: the closed form where the system has one, otherwise a
// tight reference solve — computed only when something on screen (an exact curve, an error) asks.

#include "fieldlab/integrator.h"

#include <string>

namespace fieldlab {

struct ReferenceSolution {
    Trajectory trajectory; ///< samples at the requested times
    std::string source;    ///< "exact", or the method and tolerance of the reference solve
    bool ok = false;       ///< false when the reference solve itself failed (then trajectory is partial)
};

/// X at t0, t0 + Δ, …, t1 (and t1): the exact solution, or dopri5 at rtol = atol = 1e-10 with its
/// dense output, or — when that cannot finish (stiff: it runs into its step bound) — radau5 at 1e-10.
/// control (optional) cancels the solve: then ok is false.
ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, double interval,
                                    RunControl *control = nullptr);

} // namespace fieldlab
