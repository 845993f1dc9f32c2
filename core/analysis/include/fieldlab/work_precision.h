#pragma once
// Work–precision runs: one problem, several methods, each swept over h or the tolerance; every
// point records its error against one reference and what it cost (METHODS.md §2: "the cost is the
// evaluations of f").

#include "fieldlab/integrator.h"
#include "fieldlab/system.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fieldlab {

/// A geometric range of h (fixed-step methods) or of the tolerance (adaptive ones).
struct SweepDef {
    double from = 0;  ///< first value (0: the default range of the method's kind)
    double to = 0;    ///< last value
    int count = 0;    ///< number of points, from and to included (0: the default, 6 or 7)
};

/// One method of a work–precision run: the template and its sweep.
struct WorkPrecisionMethod {
    SolverDef solver; ///< h (fixed) or the tolerance (adaptive) is replaced by the sweep's value
    SweepDef sweep;   ///< empty: h from span/20 down ×32 in 6 points, or tol 1e-3 … 1e-9 in 7
    /// Continue the sweep past its last value, at its own ratio, until the method's order shows
    /// (an asymptotic stretch, order_fit.h) or the budget of WorkPrecisionDef is spent.
    bool extend = true;
};

/// What a work–precision run does.
struct WorkPrecisionDef {
    std::vector<WorkPrecisionMethod> methods;
    double frameInterval = 0; ///< spacing of the frames errors are sampled at (0: span/100)
    int repeats = 1;          ///< timed runs after the warm-up; the wall time is their median
    /// Work one method's sweep may spend in all, extension included, counted as pointWork (a
    /// count, not a time: the same sweep on every machine). A point is not started when its
    /// expected work (the last one's times the step ratio) would pass it.
    double workBudget = 1.6e7;
    int maxPoints = 16;       ///< points of one method, extension included
};

/// One run of the sweep.
struct WorkPrecisionPoint {
    int methodIndex = 0;       ///< index into WorkPrecisionDef::methods
    std::string method;        ///< method name
    bool adaptive = false;     ///< the parameter is a tolerance, not h
    double parameter = 0;      ///< h, or the tolerance
    double finalError = 0;     ///< ‖x(t1) − ref(t1)‖∞ (+∞ when the run failed)
    double maxError = 0;       ///< max over the frames of ‖x − ref‖∞ (+∞ when the run failed)
    std::int64_t fEvals = 0;
    std::int64_t jacobianEvals = 0;
    std::int64_t luDecompositions = 0;
    std::int64_t accepted = 0;
    std::int64_t rejected = 0;
    double wallSeconds = 0;    ///< median of the timed repeats, s
    RunStatus status = RunStatus::Ok;
    std::string message;       ///< the run's message ("" when it reached t1)
    bool ok() const { return status == RunStatus::Ok; }
};

/// All the points of a run, failed ones included, with what they were measured against.
struct WorkPrecisionResult {
    std::string reference;     ///< "exact" or "<method> at <tol>"
    bool referenceOk = false;  ///< false when the reference solve itself failed
    int referenceSolves = 0;   ///< reference solves made (each level: the reference and its check)
    double referenceTolerance = 0;  ///< of the reference the errors are measured against (0: exact)
    double referenceFinalError = 0; ///< its own estimated error at t1, ‖·‖∞ (0: exact)
    double referenceMaxError = 0;   ///< its own estimated largest error over the frames, ‖·‖∞
    double solutionScale = 0;       ///< max over the reference's frames of ‖x‖∞
    std::vector<WorkPrecisionPoint> points; ///< each method's sweep in order, extension after it
};

/// The work of a point in state components computed, from its counts on a state of dimension n:
/// n a component per f evaluation, n² per Jacobian, n³/3 per LU factorisation. Arenstorf's rk4 down
/// to h = 4e-5 (n = 4, 3.5e6 f evaluations) is 1.4e7.
double pointWork(const WorkPrecisionPoint &point, int dimension);

/// The solver of one point: base with h (fixed-step) or the tolerance (atol = rtol, or tol) set to value.
SolverDef pointSolver(const SolverDef &base, double value);

/// The values a sweep visits: count points geometric between from and to.
std::vector<double> sweepValues(const SweepDef &sweep);

/// The sweep used for a method when its own is empty, for an interval of the given span.
SweepDef defaultSweep(const SolverDef &solver, double span);

/// The setting v a solver runs at: h (fixed step), or the tolerance (adaptive): tol of an absolute
/// one, rtol of a mixed one (atol when rtol is 0).
double currentSetting(const SolverDef &solver);

/// A sweep through the solver's own setting v = currentSetting(solver), so that its curve shows
/// where it stands: h from 4v to v/8 by halves (6 points, v the third), or seven decades of
/// tolerance from 10⁶·t down to t = max(10⁻³·v, 10⁻⁹) (7 points; no tighter than 10⁻⁹, since the
/// reference solve runs at 10⁻¹⁰). Empty (count 0) when v is not positive.
SweepDef sweepAround(const SolverDef &solver);

/// Runs every method over its sweep on (system, ivp), against one reference with its own error
/// estimated (estimatedReference, first at kReferenceTolerance). A method that extends continues
/// its sweep toward small h or tight tolerances until fitOrder finds its asymptotic stretch, within
/// def's budget; when its finest points are at the reference's accuracy, the reference is tightened
/// (÷10, down to kTightestReferenceTolerance) and every point measured again.
WorkPrecisionResult runWorkPrecision(const System &system, const InitialValueProblem &ivp,
                                     const WorkPrecisionDef &def);

} // namespace fieldlab
