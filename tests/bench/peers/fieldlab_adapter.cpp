// FieldLab's side: the problem's compiled preset (the field the application and the CLI run, its f
// checked against the shared one by checkPresets()), solved through integrate() as they do, and for
// RK4 also through the bare stepper loop (what a step costs without integrate()'s output and
// bookkeeping). The shared f behind a thin System wrapper (one virtual call per evaluation, no
// compiled steps) is measured beside them for the explicit methods: what a field without
// System::stepKernel costs; and so is the preset's formula typed as expressions (a user's field).
// The short runs and a row of dopri5 go through a method built once and kept (the window's way).

#include "contestants.h"

#include "fieldlab/controlled_stepper.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include <map>
#include <memory>
#include <utility>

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

/// Keeps the last sample: y(t1), of the run's two frames at t0 and t1.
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

/// The problem's compiled preset, built once.
template <class P>
const System &presetOf()
{
    static const std::unique_ptr<System> preset = makePreset(P::info().name, P::info().presetValues);
    return *preset;
}

/// The shared f behind a wrapper, built once.
template <class P>
const System &wrapperOf()
{
    static const SharedSystem<P> system;
    return system;
}

/// The problem's field typed as expressions (the preset's formula, expressionOfPreset), built once:
/// what a user's own field costs, evaluated by FieldLab's program of muparser's bytecode.
template <class P>
const System &typedOf()
{
    static const ExpressionSystem system(expressionOfPreset(P::info().name, P::info().presetValues));
    return system;
}

template <class P>
SolverDef defOf(const std::string &method, const Setting &s)
{
    SolverDef def;
    def.method = method;
    if (s.steps > 0) {
        def.h = P::info().t1 / s.steps;
    } else {
        def.adaptive = true;
        def.h = 0; // integrate() picks the first step (Hairer's HINIT, or RADAU5's 1e-6)
        def.tolerance = Tolerance::mixed(s.atol, s.rtol);
    }
    def.maxSteps = 10'000'000;
    return def;
}

template <class P>
InitialValueProblem problemOf()
{
    InitialValueProblem ivp;
    ivp.t1 = P::info().t1;
    ivp.x0 = Eigen::Map<const Vector>(P::info().y0.data(), P::n);
    return ivp;
}

/// y(t1) only, as Boost's integrate_n_steps and integrate_adaptive without an observer give it:
/// frames at t0 and t1 (a frame on a step end is that end, not an interpolation).
template <class P>
OutputDef endsOnly()
{
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = P::info().t1;
    return output;
}

template <class P>
Outcome solveIntegrate(const System &system, const std::string &method, const Setting &s)
{
    LastSample observer;
    const RunResult result = integrate(system, defOf<P>(method, s), problemOf<P>(), endsOnly<P>(), observer);
    return outcomeOf(result, observer.last);
}

/// The same run through a method built once per setting and kept, as the window keeps one per
/// integrator for all its seeds' runs (integrate(system, stepper, …)); its observer is kept too.
template <class P>
Outcome solveReused(const System &system, const std::string &method, const Setting &s)
{
    struct Kept {
        Kept(const SolverDef &def, const System &system) : stepper(def, system) {}
        ControlledStepper stepper;
        LastSample observer;
    };
    static std::map<std::pair<int, double>, std::unique_ptr<Kept>> kept;
    std::unique_ptr<Kept> &k = kept[{s.steps, s.rtol}];
    if (!k)
        k = std::make_unique<Kept>(defOf<P>(method, s), system);
    static const InitialValueProblem ivp = problemOf<P>();
    static const OutputDef output = endsOnly<P>();
    const RunResult result = integrate(system, k->stepper, ivp, output, k->observer);
    return outcomeOf(result, k->observer.last);
}

/// RK4 without integrate(): makeStepper, an Evaluator and step()/accept() over the same steps.
template <class P>
Outcome solveRk4Loop(const System &system, const Setting &s)
{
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
        add("rk4", "integrate()", RunKind::FixedStep, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "rk4", s); });
        add("rk4", "stepper loop", RunKind::FixedStep, [](const Setting &s) { return solveRk4Loop<P>(presetOf<P>(), s); });
        add("rk4", "integrate(), no kernel", RunKind::FixedStep,
            [](const Setting &s) { return solveIntegrate<P>(wrapperOf<P>(), "rk4", s); });
        add("rk4", "integrate(), typed field", RunKind::FixedStep,
            [](const Setting &s) { return solveIntegrate<P>(typedOf<P>(), "rk4", s); });
        if (!info.shortStepCounts.empty()) {
            add("rk4", "integrate(), reused stepper", RunKind::ShortRun,
                [](const Setting &s) { return solveReused<P>(presetOf<P>(), "rk4", s); });
            add("rk4", "integrate()", RunKind::ShortRun, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "rk4", s); });
        }
        add("dopri5", "integrate()", RunKind::Adaptive, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "dopri5", s); });
        add("dopri5", "integrate(), no kernel", RunKind::Adaptive,
            [](const Setting &s) { return solveIntegrate<P>(wrapperOf<P>(), "dopri5", s); });
        add("dopri5", "integrate(), typed field", RunKind::Adaptive,
            [](const Setting &s) { return solveIntegrate<P>(typedOf<P>(), "dopri5", s); });
        add("dopri5", "integrate(), reused stepper", RunKind::Adaptive,
            [](const Setting &s) { return solveReused<P>(presetOf<P>(), "dopri5", s); });
        if (info.id == ProblemId::Arenstorf)
            add("dop853", "integrate()", RunKind::Adaptive,
                [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "dop853", s); });
        // Variable-order Adams (fixed-point corrector) against CVODE's Adams.
        add("adams", "integrate()", RunKind::Adaptive, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "adams", s); });
    } else {
        add("radau5", "integrate()", RunKind::Stiff, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "radau5", s); });
        add("rodas4", "integrate()", RunKind::Stiff, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "rodas4", s); });
        add("rosenbrock23", "integrate()", RunKind::Stiff,
            [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "rosenbrock23", s); });
        // Variable-order BDF (Newton, analytic J) against CVODE's BDF and GSL's msbdf.
        add("bdf", "integrate()", RunKind::Stiff, [](const Setting &s) { return solveIntegrate<P>(presetOf<P>(), "bdf", s); });
    }
    return list;
}

} // namespace

std::vector<Contestant> fieldlabContestants(const ProblemInfo &problem)
{
    return visitProblem(problem.id, [](auto p) { return contestantsFor<decltype(p)>(); });
}

} // namespace fieldlab::bench
