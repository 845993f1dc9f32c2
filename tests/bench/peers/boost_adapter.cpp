// Boost.Odeint's side: runge_kutta4 through integrate_n_steps, the controlled runge_kutta_dopri5,
// runge_kutta_fehlberg78 (Arenstorf) and rosenbrock4 (with its own controller) through the loop of integrate_adaptive written out, so
// that rejected attempts can be counted. The problem's f is called from a functor, which Boost's
// templates inline, as they would in a user's program.

#include "contestants.h"

#include <boost/numeric/odeint.hpp>
#include <boost/version.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace fieldlab::bench {

namespace odeint = boost::numeric::odeint;

namespace {

/// A controlled step is retried at most this often before the run is declared failed (integrate_adaptive's
/// default fail checker allows 500).
constexpr int kMaxTrials = 500;

template <class P>
using State = std::array<double, P::n>;

template <class P>
struct CountedRhs {
    std::int64_t *count;
    void operator()(const State<P> &x, State<P> &dx, double t) const
    {
        ++*count;
        P::rhs(t, x.data(), dx.data());
    }
};

using UVector = boost::numeric::ublas::vector<double>;
using UMatrix = boost::numeric::ublas::matrix<double>;

template <class P>
struct CountedRhsUblas {
    std::int64_t *count;
    void operator()(const UVector &x, UVector &dx, double t) const
    {
        ++*count;
        P::rhs(t, &x[0], &dx[0]);
    }
};

template <class P>
struct CountedJacobianUblas {
    std::int64_t *count;
    void operator()(const UVector &x, UMatrix &J, const double &t, UVector &dfdt) const
    {
        ++*count;
        P::jacobian(t, &x[0], JacobianView{&J.data()[0], P::n, 1}); // ublas::matrix is row-major
        for (int i = 0; i < P::n; ++i)
            dfdt[i] = 0; // autonomous problems
    }
};

template <class Container>
void finish(Outcome &o, const Container &x)
{
    o.y.assign(x.begin(), x.end());
    o.ok = true;
    for (double v : o.y)
        if (!std::isfinite(v)) {
            o.ok = false;
            o.message = "non-finite state";
        }
}

// odeint's steppers of one state type (their other parameters defaulted).
template <class S>
using Dopri5 = odeint::runge_kutta_dopri5<S>;
template <class S>
using Fehlberg78 = odeint::runge_kutta_fehlberg78<S>;

template <class P>
State<P> initialState()
{
    State<P> x;
    std::copy(P::info().y0.begin(), P::info().y0.end(), x.begin());
    return x;
}

template <class P>
Outcome solveRk4(const Setting &s)
{
    Outcome o;
    const ProblemInfo &info = P::info();
    State<P> x = initialState<P>();
    odeint::runge_kutta4<State<P>> stepper;
    odeint::integrate_n_steps(stepper, CountedRhs<P>{&o.fEvals}, x, 0.0, info.t1 / s.steps, std::size_t(s.steps));
    o.accepted = s.steps;
    finish(o, x);
    return o;
}

/// integrate_adaptive's loop for a controlled stepper (Boost 1.74, integrate/detail/integrate_adaptive.hpp),
/// minus the observer, plus the count of rejected tries.
template <class Stepper, class System, class StateType>
bool adaptiveLoop(Stepper &stepper, System system, StateType &x, const ProblemInfo &info, Outcome &o)
{
    // Boost.Odeint has no automatic first step: the problem's (ProblemInfo::firstStep).
    const double t1 = info.t1;
    double t = 0, dt = info.firstStep;
    while (t1 - t > std::numeric_limits<double>::epsilon()) { // less_with_sign(t, t1, dt)
        if (t + dt - t1 > std::numeric_limits<double>::epsilon())
            dt = t1 - t;
        int trials = 0;
        while (stepper.try_step(system, x, t, dt) == odeint::fail) {
            ++o.rejected;
            if (++trials >= kMaxTrials) {
                o.message = "step size adjustment failed " + std::to_string(kMaxTrials) + " times at t = " +
                            std::to_string(t);
                return false;
            }
        }
        ++o.accepted;
    }
    return true;
}

/// An explicit pair under Boost's controlled stepper: runge_kutta_dopri5, or runge_kutta_fehlberg78
/// (13 stages, order 8 with a 7th-order estimate, no FSAL), the peer of FieldLab's dop853.
template <class P, template <class> class Method>
Outcome solveControlled(const Setting &s)
{
    Outcome o;
    State<P> x = initialState<P>();
    auto stepper = odeint::make_controlled(s.atol, s.rtol, Method<State<P>>());
    const bool reached = adaptiveLoop(stepper, CountedRhs<P>{&o.fEvals}, x, P::info(), o);
    finish(o, x);
    o.ok = o.ok && reached;
    return o;
}

template <class P>
Outcome solveRosenbrock4(const Setting &s)
{
    Outcome o;
    const ProblemInfo &info = P::info();
    UVector x(P::n);
    std::copy(info.y0.begin(), info.y0.end(), x.begin());
    auto stepper = odeint::make_controlled<odeint::rosenbrock4<double>>(s.atol, s.rtol);
    const bool reached = adaptiveLoop(
        stepper, std::make_pair(CountedRhsUblas<P>{&o.fEvals}, CountedJacobianUblas<P>{&o.jacobianEvals}), x,
        info, o);
    o.factorizations = o.jacobianEvals; // rosenbrock4 factors I/(γh) − J once per attempt, with its J
    finish(o, x);
    o.ok = o.ok && reached;
    return o;
}

template <class P>
std::vector<Contestant> contestantsFor()
{
    std::vector<Contestant> list;
    if (!P::info().stiff) {
        list.push_back({"Boost.Odeint", "runge_kutta4", "integrate_n_steps", RunKind::FixedStep, false, solveRk4<P>});
        if (!P::info().shortStepCounts.empty())
            list.push_back({"Boost.Odeint", "runge_kutta4", "integrate_n_steps", RunKind::ShortRun, false, solveRk4<P>});
        list.push_back({"Boost.Odeint", "runge_kutta_dopri5", "controlled, try_step loop", RunKind::Adaptive, false,
                        solveControlled<P, Dopri5>});
        if (P::info().id == ProblemId::Arenstorf)
            list.push_back({"Boost.Odeint", "runge_kutta_fehlberg78", "controlled, try_step loop", RunKind::Adaptive,
                            false, solveControlled<P, Fehlberg78>});
    } else {
        list.push_back({"Boost.Odeint", "rosenbrock4", "controlled, try_step loop", RunKind::Stiff, false,
                        solveRosenbrock4<P>});
    }
    return list;
}

} // namespace

std::string boostVersion()
{
    return "Boost.Odeint (Boost " + std::to_string(BOOST_VERSION / 100000) + "." +
           std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100) + ")";
}

std::vector<Contestant> boostContestants(const ProblemInfo &problem)
{
    return visitProblem(problem.id, [](auto p) { return contestantsFor<decltype(p)>(); });
}

} // namespace fieldlab::bench
