// GSL odeiv2's side: rk4 by gsl_odeiv2_step_apply at a fixed step, rkf45 and msbdf through a
// driver's evolve/control (the standard control of gsl_odeiv2_driver_alloc_y_new:
// D_i = atol + rtol·|y_i|, maximum norm), with the problem's f and J behind GSL's C callbacks.

#include "contestants.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_version.h>

#include <algorithm>
#include <cmath>

namespace fieldlab::bench {

namespace {

struct Counters {
    std::int64_t f = 0, jacobian = 0;
};

template <class P>
int rhs(double t, const double y[], double dy[], void *params)
{
    ++static_cast<Counters *>(params)->f;
    P::rhs(t, y, dy);
    return GSL_SUCCESS;
}

template <class P>
int jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    ++static_cast<Counters *>(params)->jacobian;
    P::jacobian(t, y, JacobianView{dfdy, P::n, 1}); // GSL's dfdy is row-major
    std::fill(dfdt, dfdt + P::n, 0.0);             // autonomous problems
    return GSL_SUCCESS;
}

void finish(Outcome &o, const Counters &counters, const double *y, int n)
{
    o.fEvals = counters.f;
    o.jacobianEvals = counters.jacobian;
    o.y.assign(y, y + n);
    if (o.ok && !std::all_of(o.y.begin(), o.y.end(), [](double v) { return std::isfinite(v); })) {
        o.ok = false;
        o.message = "non-finite state";
    }
}

/// rk4 estimates its error by step doubling whether or not anyone asks (one step of h and two of
/// h/2, 11 evaluations) and returns the two half steps: per step it is more accurate and about 2.75
/// times as costly as the classical method. Only a comparison at matched error is fair to it.
template <class P>
Outcome solveRk4(const Setting &s)
{
    Outcome o;
    Counters counters;
    gsl_odeiv2_system system{rhs<P>, jacobian<P>, std::size_t(P::n), &counters};
    gsl_odeiv2_step *step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, P::n);
    const ProblemInfo &info = P::info();
    double y[P::n], yerr[P::n];
    std::copy(info.y0.begin(), info.y0.end(), y);
    const double h = info.t1 / s.steps;
    o.ok = true;
    for (int i = 0; i < s.steps; ++i) {
        if (gsl_odeiv2_step_apply(step, i * h, h, y, yerr, nullptr, nullptr, &system) != GSL_SUCCESS) {
            o.ok = false;
            o.message = "gsl_odeiv2_step_apply failed";
            break;
        }
        ++o.accepted;
    }
    gsl_odeiv2_step_free(step);
    finish(o, counters, y, P::n);
    return o;
}

/// What gsl_odeiv2_driver_apply does, with each evolve_apply (one accepted step) counted.
template <class P>
Outcome solveDriven(const gsl_odeiv2_step_type *type, const Setting &s)
{
    Outcome o;
    Counters counters;
    gsl_odeiv2_system system{rhs<P>, jacobian<P>, std::size_t(P::n), &counters};
    const ProblemInfo &info = P::info();
    double h = info.firstStep; // GSL has no automatic first step either: the same as Boost.Odeint's
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&system, type, h, s.atol, s.rtol);
    double y[P::n];
    std::copy(info.y0.begin(), info.y0.end(), y);
    double t = 0;
    o.ok = true;
    while (t < info.t1) {
        const int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &system, &t, info.t1, &h, y);
        if (status != GSL_SUCCESS) {
            o.ok = false;
            o.message = std::string("evolve_apply: ") + gsl_strerror(status) + " at t = " + std::to_string(t);
            break;
        }
        ++o.accepted;
        if (o.accepted >= 10'000'000) {
            o.ok = false;
            o.message = "10^7 steps";
            break;
        }
    }
    o.rejected = std::int64_t(d->e->failed_steps);
    gsl_odeiv2_driver_free(d);
    finish(o, counters, y, P::n);
    if (type == gsl_odeiv2_step_msbdf)
        o.factorizations = -1; // msbdf does not report its LU decompositions
    return o;
}

template <class P>
std::vector<Contestant> contestantsFor()
{
    std::vector<Contestant> list;
    if (!P::info().stiff) {
        list.push_back({"GSL", "rk4", "step_apply loop (step doubling inside)", RunKind::FixedStep, false,
                        solveRk4<P>});
        list.push_back({"GSL", "rkf45", "driver's evolve_apply loop", RunKind::Adaptive, false,
                        [](const Setting &s) { return solveDriven<P>(gsl_odeiv2_step_rkf45, s); }});
    } else {
        list.push_back({"GSL", "msbdf", "driver's evolve_apply loop", RunKind::Stiff, false,
                        [](const Setting &s) { return solveDriven<P>(gsl_odeiv2_step_msbdf, s); }});
    }
    return list;
}

} // namespace

std::string gslVersion() { return std::string("GSL ") + GSL_VERSION + " (odeiv2)"; }

std::vector<Contestant> gslContestants(const ProblemInfo &problem)
{
    gsl_set_error_handler_off(); // failures come back as status codes, the run goes on
    return visitProblem(problem.id, [](auto p) { return contestantsFor<decltype(p)>(); });
}

} // namespace fieldlab::bench
