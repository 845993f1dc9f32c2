#pragma once
// What every library's adapter offers the comparison: named solvers of a problem, each a function
// from a setting (a step count or a tolerance) to the final state and what it cost.

#include "problems.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fieldlab::bench {

/// The three kinds of runs compared with each other (never across kinds).
enum class RunKind {
    FixedStep,  ///< classical RK4 at h = t1 / steps
    Adaptive,   ///< explicit embedded pairs under their step control, over a tolerance sweep
    Stiff,      ///< implicit methods with the analytic Jacobian, over a tolerance sweep
    ShortRun,   ///< classical RK4 at h = t1 / steps over 1 … 64 steps: a call's fixed cost (issue 18)
};

/// Every kind, in the order of the report.
constexpr RunKind kRunKinds[] = {RunKind::FixedStep, RunKind::ShortRun, RunKind::Adaptive, RunKind::Stiff};

const char *runKindName(RunKind kind);

struct Setting {
    int steps = 0;      ///< FixedStep, ShortRun: h = t1 / steps
    double rtol = 0;    ///< Adaptive, Stiff
    double atol = 0;
};

/// One solve from y0 at t = 0 to t1.
struct Outcome {
    bool ok = false;
    std::string message;       ///< why it failed
    std::vector<double> y;     ///< the state at t1
    std::int64_t accepted = 0; ///< accepted steps
    std::int64_t rejected = 0; ///< rejected attempts (error test and convergence failures)
    std::int64_t fEvals = 0;   ///< evaluations of f, counted in the callback
    std::int64_t jacobianEvals = 0;
    std::int64_t factorizations = 0; ///< LU decompositions (where the library reports them)
};

struct Contestant {
    std::string library;  ///< "FieldLab", "Boost.Odeint", "GSL", "CVODE"
    std::string method;   ///< as the library names it: "rk4", "runge_kutta_dopri5", "msbdf", "BDF"
    std::string path;     ///< how it is driven, for the notes: "integrate()", "do_step loop", …
    RunKind kind;
    bool fieldlab = false;
    std::function<Outcome(const Setting &)> solve;
};

std::vector<Contestant> fieldlabContestants(const ProblemInfo &problem);
std::vector<Contestant> boostContestants(const ProblemInfo &problem);
std::vector<Contestant> gslContestants(const ProblemInfo &problem);
std::vector<Contestant> cvodeContestants(const ProblemInfo &problem);

/// The version each peer was built against, e.g. "Boost.Odeint (Boost 1.74)".
std::string boostVersion();
std::string gslVersion();
std::string cvodeVersion();

} // namespace fieldlab::bench
