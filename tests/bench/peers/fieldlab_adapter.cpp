// FieldLab's side: the problem's shared f and J behind a thin System wrapper (one virtual call per
// evaluation, as a compiled preset costs), solved through integrate() as the application and the
// CLI do, and for RK4 also through the bare stepper loop (what a step costs without integrate()'s
// output and bookkeeping).

#include "contestants.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"

#include <memory>

namespace fieldlab::bench {

namespace {

template <class P>
class SharedSystem final : public System {
public:
    int dimension() const override { return P::n; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { P::rhs(t, x.data(), dxdt.data()); }
    bool hasJacobian() const override { return true; }
    void jacobian(double t, const Vector &x, Matrix &J) const override
    {
        P::jacobian(t, x.data(), JacobianView{J.data(), 1, P::n}); // Eigen's default is column-major
    }
    std::unique_ptr<System> clone() const override { return std::make_unique<SharedSystem>(); }
};

/// Keeps the last sample only: what a caller that wants y(t1) needs from integrate().
struct LastSample final : Observer {
    Vector last;
    void onSample(double, const Vector &x) override { last = x; }
};

Outcome outcomeOf(const RunResult &result, const Vector &y)
{
    Outcome o;
    o.ok = result.status == RunStatus::Ok;
    o.message = o.ok ? "" : result.message;
    o.y.assign(y.data(), y.data() + y.size());
    o.accepted = result.stats.accepted;
    o.rejected = result.stats.rejected;
    o.fEvals = result.stats.fEvals;
    o.jacobianEvals = result.stats.jacobianEvals;
    o.factorizations = result.stats.luDecompositions;
    return o;
}

template <class P>
Outcome solveIntegrate(const std::string &method, const Setting &s)
{
    static const SharedSystem<P> system;
    const ProblemInfo &info = P::info();
    SolverDef def;
    def.method = method;
    if (s.steps > 0) {
        def.h = info.t1 / s.steps;
    } else {
        def.adaptive = true;
        def.h = 0; // integrate() picks the first step (Hairer's HINIT, or RADAU5's 1e-6)
        def.tolerance = Tolerance::mixed(s.atol, s.rtol);
    }
    def.maxSteps = 10'000'000;
    InitialValueProblem ivp;
    ivp.t1 = info.t1;
    ivp.x0 = Eigen::Map<const Vector>(info.y0.data(), P::n);
    OutputDef output;
    output.kind = OutputDef::Kind::EveryStep;
    LastSample observer;
    const RunResult result = integrate(system, def, ivp, output, observer);
    return outcomeOf(result, observer.last);
}

/// RK4 without integrate(): makeStepper, an Evaluator and step()/accept() over the same steps.
template <class P>
Outcome solveRk4Loop(const Setting &s)
{
    static const SharedSystem<P> system;
    const ProblemInfo &info = P::info();
    const std::unique_ptr<Stepper> stepper = makeStepper("rk4");
    RunResult result;
    Evaluator f(system, result.stats);
    stepper->reset(P::n);
    Vector x = Eigen::Map<const Vector>(info.y0.data(), P::n), x1(P::n);
    const double h = info.t1 / s.steps;
    for (int i = 0; i < s.steps; ++i) {
        // t = i·h, as Boost's integrate_n_steps computes it (no drift from repeated addition).
        if (stepper->step(f, i * h, x, h, x1, nullptr) != StepCode::Ok) {
            result.status = RunStatus::NonFinite;
            result.message = "non-finite";
            break;
        }
        stepper->accept();
        x.swap(x1);
        ++result.stats.accepted;
    }
    return outcomeOf(result, x);
}

template <class P>
std::vector<Contestant> contestantsFor()
{
    const ProblemInfo &info = P::info();
    std::vector<Contestant> list;
    auto add = [&list](std::string method, std::string path, RunKind kind, auto solve) {
        list.push_back({"FieldLab", std::move(method), std::move(path), kind, true, solve});
    };
    if (!info.stiff) {
        add("rk4", "integrate()", RunKind::FixedStep, [](const Setting &s) { return solveIntegrate<P>("rk4", s); });
        add("rk4", "stepper loop", RunKind::FixedStep, [](const Setting &s) { return solveRk4Loop<P>(s); });
        add("dopri5", "integrate()", RunKind::Adaptive, [](const Setting &s) { return solveIntegrate<P>("dopri5", s); });
    } else {
        add("radau5", "integrate()", RunKind::Stiff, [](const Setting &s) { return solveIntegrate<P>("radau5", s); });
    }
    return list;
}

} // namespace

std::vector<Contestant> fieldlabContestants(const ProblemInfo &problem)
{
    return visitProblem(problem.id, [](auto p) { return contestantsFor<decltype(p)>(); });
}

} // namespace fieldlab::bench
