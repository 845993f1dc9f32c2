#include "fieldlab/scene_solver.h"
#include "fieldlab/particle_system.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace fieldlab {

std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control)
{
    return solveScene(scene, [&output](const IntegratorDef &) { return output; }, control);
}

OutputDef sceneFrames(const TimeDef &time)
{
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameSpacing = time.frames;
    output.frameInterval = time.frame;
    output.firstFrame = time.firstFrame;
    output.frameCount = time.frameCount;
    return output;
}

double framesPerRun(const TimeDef &time)
{
    if (time.frames == FrameSpacing::Geometric)
        return double(time.frameCount) + 1;
    return std::abs(time.t1 - time.t0) / time.frame + 1;
}

std::pair<double, double> animatedSpan(const TimeDef &time)
{
    const double span = time.t1 - time.t0;
    switch (time.direction) {
    case TimeDirection::OneWay:
        break;
    case TimeDirection::Backward:
        return {time.t0, time.t0 - span};
    case TimeDirection::Both:
        return {time.t0 - std::abs(span), time.t0 + std::abs(span)};
    }
    return {time.t0, time.t1};
}

FrameTimes animationFrames(const TimeDef &time)
{
    const auto [start, end] = animatedSpan(time);
    return frameTimes(sceneFrames(time), start, end);
}

OutputDef displayOutput(const Scene &scene, const IntegratorDef &integrator)
{
    OutputDef output = sceneFrames(scene.time);
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.frameMode = isAdaptive(integrator.solver) ? FrameMode::Hermite : FrameMode::Linear;
    output.recordSteps = scene.show.steps;
    return output;
}

std::vector<RunSpan> directionSpans(const TimeDef &time)
{
    const double t0 = time.t0, t1 = time.t1, reach = std::abs(t1 - t0);
    switch (time.direction) {
    case TimeDirection::OneWay: break;
    case TimeDirection::Backward: return {{t0, t0 - (t1 - t0)}};
    case TimeDirection::Both: return {{t0, t0 - reach}, {t0, t0 + reach}}; // as integrateBothDirections
    }
    return {{t0, t1}};
}

namespace {

std::string shortNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

/// Geometric frames t_first·r^k need a run forward from t0 ≥ 0 (log t is defined), with the
/// first frame inside the span; each refusal names the key to change.
std::optional<SceneProblem> validateGeometricTime(const TimeDef &time, const OutputDef &frames)
{
    if (time.direction != TimeDirection::OneWay)
        return SceneProblem{"time.frames", "geometric frames run one way, forward: not with time.direction"};
    if (time.t0 < 0)
        return SceneProblem{"time.t0", "geometric frames need t0 ≥ 0 (log t), got " + shortNumber(time.t0)};
    if (!(time.t1 > time.t0))
        return SceneProblem{"time.t1", "geometric frames run forward: t1 must exceed t0 = " + shortNumber(time.t0)};
    if (!(time.firstFrame > time.t0 && time.firstFrame < time.t1))
        return SceneProblem{"time.first_frame", "must lie between t0 = " + shortNumber(time.t0) + " and t1 = " +
                                                    shortNumber(time.t1) + ", got " + shortNumber(time.firstFrame)};
    if (time.firstFrame - time.t0 < 4 * timeResolution(time.firstFrame))
        return SceneProblem{"time.first_frame", "is too close to t0 = " + shortNumber(time.t0) + " to be a frame of its own"};
    if (!(time.frameCount >= 2 && double(time.frameCount) <= kMaxGeometricFrames))
        return SceneProblem{"time.frame_count", "must be a whole number from 2 to " +
                                                    std::to_string(std::int64_t(kMaxGeometricFrames))};
    // What is left to refuse is the ratio: so many frames that consecutive ones would round together.
    if (auto problem = validateFrames(time.t0, time.t1, frames))
        return SceneProblem{"time.frame_count", problem->substr(problem->find(": ") + 2)};
    return std::nullopt;
}

} // namespace

std::optional<SceneProblem> validateSceneTime(const TimeDef &time)
{
    // The span as written first: its message names t0 or t1.
    if (auto problem = validateTimeSpan(time.t0, time.t1)) {
        const auto colon = problem->find(": ");
        return SceneProblem{"time." + problem->substr(0, colon), problem->substr(colon + 2)};
    }
    const char *name = time.direction == TimeDirection::Both ? "both ways" : "backward";
    const char *formula = time.direction == TimeDirection::Both ? "t0 ± |t1 − t0|" : "t0 − (t1 − t0)";
    const OutputDef frames = sceneFrames(time);
    const std::vector<RunSpan> spans = directionSpans(time);
    for (const RunSpan &span : spans)
        if (!std::isfinite(span.t1) || span.t1 == span.t0)
            return SceneProblem{"time", std::string("the run ") + name + " from t0 = " + shortNumber(time.t0) + " ends at " +
                                            formula + " = " + shortNumber(span.t1) + ", " +
                                            (std::isfinite(span.t1) ? "which rounds to t0" : "which overflows a double")};
    if (time.frames == FrameSpacing::Geometric)
        return validateGeometricTime(time, frames);
    // A scene's own bound (its frames are kept for drawing), tighter than integrate()'s 10⁷.
    if (std::abs(time.t1 - time.t0) / time.frame > 1e6)
        return SceneProblem{"time.frame", "gives more than a million frames over the time span"};
    for (const RunSpan &span : spans)
        if (auto problem = validateFrames(span.t0, span.t1, frames))
            return SceneProblem{"time.frame", problem->substr(problem->find(": ") + 2)};
    return std::nullopt;
}

RunResult integrateInDirection(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                               const OutputDef &output, Trajectory &trajectory, RunControl *control)
{
    return integrateInDirection(system, scene, solver, x0, output, static_cast<Observer &>(trajectory), control);
}

std::optional<ControlledStepper> buildMethod(const SolverDef &solver, const System &system)
{
    std::optional<ControlledStepper> stepper;
    try {
        stepper.emplace(solver, system);
    } catch (const std::exception &) {
    }
    return stepper;
}

RunResult integrateInDirection(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                               const OutputDef &output, Observer &observer, RunControl *control)
{
    std::optional<ControlledStepper> stepper = buildMethod(solver, system);
    if (stepper)
        return integrateInDirection(system, scene, *stepper, x0, output, observer, control);
    const RunSpan span = directionSpans(scene.time).front();
    return integrate(system, solver, {span.t0, span.t1, x0}, output, observer, control);
}

RunResult integrateInDirection(const System &system, const Scene &scene, ControlledStepper &stepper, const Vector &x0,
                               const OutputDef &output, Observer &observer, RunControl *control)
{
    // The spans are the ones the loader validated: one run, or both ways from the seed.
    const std::vector<RunSpan> spans = directionSpans(scene.time);
    if (spans.size() == 1)
        return integrate(system, stepper, {spans[0].t0, spans[0].t1, x0}, output, observer, control);
    // The backward half is held to be reversed; the forward half goes out as it comes.
    Trajectory backward;
    const RunResult backwardResult = integrate(system, stepper, {spans[0].t0, spans[0].t1, x0}, output, backward, control);
    for (const StepRecord &step : backward.steps)
        observer.onStep(step);
    for (std::size_t k = backward.size(); k-- > 1;)
        observer.onSample(backward.times[k], backward.state(k));
    // The seed comes once, with the forward run; unless that run was refused before its first sample.
    struct SeedWatch final : Observer {
        Observer &next;
        bool any = false;
        explicit SeedWatch(Observer &o) : next(o) {}
        void onSample(double t, const Vector &x) override { any = true; next.onSample(t, x); }
        void onStep(const StepRecord &step) override { next.onStep(step); }
    } forward(observer);
    const RunResult forwardResult = integrate(system, stepper, {spans[1].t0, spans[1].t1, x0}, output, forward, control);
    if (!forward.any && backward.size() > 0)
        observer.onSample(backward.times[0], backward.state(0));
    RunResult result = backwardResult.status != RunStatus::Ok ? backwardResult : forwardResult;
    result.stats = backwardResult.stats;
    result.stats += forwardResult.stats;
    result.limitedFrames = backwardResult.limitedFrames + forwardResult.limitedFrames;
    return result;
}

void forEachSceneRun(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                     const std::function<Observer &(std::size_t integrator, std::size_t seed)> &begin,
                     const std::function<void(SceneRun &&run)> &end, RunControl *control)
{
    const std::unique_ptr<System> system = buildSystem(scene.field);
    const std::vector<std::vector<double>> starts = initialStates(scene);
    const auto *particles = dynamic_cast<const ParticleSystem *>(system.get());
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        const IntegratorDef &integrator = scene.integrators[i];
        if (!integrator.enabled)
            continue;
        // One method per integrator for all its seeds; settings it cannot be built from end each
        // run as integrate() ends it (InvalidInput, with the message).
        std::optional<ControlledStepper> stepper = buildMethod(integrator.solver, *system);
        for (std::size_t j = 0; j < starts.size(); ++j) {
            SceneRun run;
            run.integrator = i;
            run.seed = j;
            const std::vector<double> &seed = starts[j];
            const auto before = particles ? particles->effectEvaluations() : std::map<std::string, std::int64_t>{};
            const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
            run.result = stepper ? integrateInDirection(*system, scene, *stepper, x0, output(integrator), begin(i, j), control)
                                 : integrateInDirection(*system, scene, integrator.solver, x0, output(integrator),
                                                        begin(i, j), control);
            if (particles != nullptr)
                for (const auto &[type, count] : particles->effectEvaluations())
                    run.effectEvaluations[type] = count - before.at(type);
            end(std::move(run));
        }
    }
}

namespace {

std::string format(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return buffer;
}

double directions(const Scene &scene) { return scene.time.direction == TimeDirection::Both ? 2.0 : 1.0; }

/// The numbers one sample and one step of the run keep.
double numbersPerStep(const Scene &scene, int n) { return double(n + 1) + (scene.show.steps ? 4.0 : 0.0); }

std::size_t enabledIntegrators(const Scene &scene)
{
    return std::size_t(std::count_if(scene.integrators.begin(), scene.integrators.end(),
                                     [](const IntegratorDef &i) { return i.enabled; }));
}

} // namespace

KeptEstimate estimateKeptNumbers(const Scene &scene)
{
    KeptEstimate e;
    const int n = fieldDimension(scene.field);
    const double span = std::abs(scene.time.t1 - scene.time.t0);
    const double frames = directions(scene) * framesPerRun(scene.time);
    e.numbersPerSample = double(n + 1);
    const std::size_t seeds = initialStates(scene).size();
    e.runs = enabledIntegrators(scene) * seeds;
    for (const IntegratorDef &integrator : scene.integrators) {
        if (!integrator.enabled)
            continue;
        double steps = 0;
        if (!isAdaptive(integrator.solver) && integrator.solver.h > 0)
            steps = directions(scene) * std::min(std::ceil(span / integrator.solver.h), double(integrator.solver.maxSteps));
        else
            e.adaptiveRuns += seeds;
        e.samplesPerRun = std::max(e.samplesPerRun, frames + steps);
        e.numbers += double(seeds) * (frames * e.numbersPerSample + steps * numbersPerStep(scene, n));
    }
    return e;
}

std::optional<std::string> checkKeptNumbers(const Scene &scene)
{
    const KeptEstimate e = estimateKeptNumbers(scene);
    if (!(e.numbers > kMaxKeptNumbers))
        return std::nullopt;
    return "the runs would keep about " + format(e.numbers) + " numbers in memory (" + std::to_string(e.runs) +
           " runs of up to " + format(e.samplesPerRun) + " samples, " + format(e.numbersPerSample) +
           " numbers each); at most " + format(kMaxKeptNumbers) + " (" + format(kMaxKeptNumbers * 8 / 1e9) +
           " GB): use fewer seeds, integrators, frames or steps";
}

namespace {

SolverDef keptSolver(const Scene &scene, const IntegratorDef &integrator, const KeptEstimate &e)
{
    SolverDef solver = integrator.solver;
    const int n = fieldDimension(scene.field);
    double share = 0;
    if (e.numbers <= kMaxKeptNumbers) {
        // Fixed steps are counted in the estimate the loader checked; what it leaves is shared by
        // the adaptive runs alike.
        if (!isAdaptive(solver))
            return solver;
        share = (kMaxKeptNumbers - e.numbers) / double(std::max<std::size_t>(1, e.adaptiveRuns));
    } else {
        // A scene edited past the budget (seeds added in the window): every run its equal share.
        const double frames = directions(scene) * framesPerRun(scene.time);
        share = kMaxKeptNumbers / double(std::max<std::size_t>(1, e.runs)) - frames * e.numbersPerSample;
    }
    const double steps = share / numbersPerStep(scene, n) / directions(scene);
    if (steps < double(solver.maxSteps))
        solver.maxSteps = std::max<std::int64_t>(1, std::int64_t(steps));
    return solver;
}

} // namespace

SolverDef keptSolver(const Scene &scene, const IntegratorDef &integrator)
{
    return keptSolver(scene, integrator, estimateKeptNumbers(scene));
}

std::vector<SolverDef> keptSolvers(const Scene &scene)
{
    const KeptEstimate e = estimateKeptNumbers(scene);
    std::vector<SolverDef> solvers;
    solvers.reserve(scene.integrators.size());
    for (const IntegratorDef &integrator : scene.integrators)
        solvers.push_back(integrator.enabled ? keptSolver(scene, integrator, e) : integrator.solver);
    return solvers;
}

void explainKeptBound(const SolverDef &asked, const SolverDef &kept, RunResult &result)
{
    if (result.status == RunStatus::MaxSteps && kept.maxSteps < asked.maxSteps)
        result.message += ": the memory budget of the scene's runs (" + format(kMaxKeptNumbers) +
                          " numbers) allows this run " + std::to_string(kept.maxSteps) + " steps";
}

std::vector<SceneRun> solveScene(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                                 RunControl *control)
{
    // The runs are kept: each is bounded by its share of the memory budget.
    const std::vector<SolverDef> kept = keptSolvers(scene);
    Scene bounded = scene;
    for (std::size_t i = 0; i < kept.size(); ++i)
        bounded.integrators[i].solver = kept[i];
    std::vector<SceneRun> runs;
    Trajectory current;
    forEachSceneRun(
        bounded, output, [&current](std::size_t, std::size_t) -> Observer & { return current = Trajectory{}; },
        [&](SceneRun &&run) {
            run.trajectory = std::move(current);
            explainKeptBound(scene.integrators[run.integrator].solver, kept[run.integrator], run.result);
            runs.push_back(std::move(run));
        },
        control);
    return runs;
}

} // namespace fieldlab
