#pragma once
// The first attempt of a run (METHODS.md §3). Internal to fieldlab_core (integrator.cpp).

#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"

namespace fieldlab::detail {

/// The first attempt of a run.
struct FirstStep {
    double h = 0;                  ///< signed like t1 − t0
    bool notFiniteAtStart = false; ///< f(t0, x0) is not finite (seen by Hairer's estimate)
};

/// A fixed step is def.h. An adaptive one is def.h when given, else the method's own first step
/// (RADAU5's 1e-6), else Hairer's estimate, whose f(t0, x0) the method takes as its first stage;
/// an automatic one is at least 64 spacings of the doubles at t0; all lie within [hmin, hmax]
/// (hmax already cut to the span, and winning over hmin).
FirstStep firstStep(ControlledStepper &stepper, Evaluator &f, const SolverDef &def, const InitialValueProblem &ivp,
                    double hmax);

} // namespace fieldlab::detail
