#pragma once
// How a run ended, in words (METHODS.md §9): the status of a step code, the message of a status,
// and the diagnosis of an early stop. Internal to fieldlab_core (integrator.cpp, run_validation.cpp).

#include "fieldlab/integrator.h"
#include "fieldlab/stepper.h"

#include <cstdint>
#include <string>
#include <utility>

namespace fieldlab::detail {

/// v in "%.6g", and "nan" for every NaN.
std::string formatNumber(double v);

/// The run status a failed step ends a run with.
RunStatus statusOf(StepCode code);

/// The plain message of a status at t ("reached t1", "diverged (non-finite) at t = 3.21").
std::string describe(RunStatus status, double t, double h, const SolverDef &def, std::int64_t steps);

/// The message of a run stopped by a Zeno sequence of events at t (ZenoGuard).
std::string zenoMessage(double t);

/// How the loop saw the steps collapse; diagnose() looks closer.
enum class Collapse {
    None,
    TimeResolution, ///< t + h == t: the step is below the spacing of the doubles at t
    ErrorAtHmin,    ///< an attempt of |h| = hmin was rejected
    LeftOrthant,    ///< an attempt of |h| = hmin left the non-negative orthant the field keeps
};

/// Where and how a run stopped early, as the loop left it.
struct Stop {
    RunStatus status;
    Collapse collapse;
    double t;              ///< the last accepted time
    const Vector &x;       ///< the last accepted state
    double h;              ///< signed size of the attempt that failed
    const Vector &trial;   ///< that attempt's end, whatever the method left there
    double errorNorm;      ///< its scaled error (adaptive methods), NaN where there is none
    bool shrinking;        ///< the attempts before it were rejected
};

/// Names the cause of an early stop (METHODS.md §9): a field that is not finite (where, and the
/// component), a solution that blows up, a time too large for the step, a tolerance below the
/// round-off of the state; what remains is the error estimate staying above the tolerance. The
/// evaluations of f it makes are counted as output evaluations, not as the method's cost.
std::pair<RunStatus, std::string> diagnose(const System &system, RunStats &stats, const SolverDef &def,
                                           const InitialValueProblem &ivp, const Stop &stop, std::int64_t attempts);

} // namespace fieldlab::detail
