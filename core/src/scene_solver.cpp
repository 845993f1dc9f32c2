#include "fieldlab/scene_solver.h"
#include "fieldlab/both_directions.h"
#include "fieldlab/particle_system.h"

#include <cmath>
#include <cstdio>

namespace fieldlab {

std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control)
{
    return solveScene(scene, [&output](const IntegratorDef &) { return output; }, control);
}

OutputDef displayOutput(const Scene &scene, const IntegratorDef &integrator)
{
    OutputDef output;
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.frameInterval = scene.time.frame;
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

std::optional<SceneProblem> validateSceneTime(const TimeDef &time)
{
    // The span as written first: its message names t0 or t1.
    if (auto problem = validateTimeSpan(time.t0, time.t1)) {
        const auto colon = problem->find(": ");
        return SceneProblem{"time." + problem->substr(0, colon), problem->substr(colon + 2)};
    }
    const char *name = time.direction == TimeDirection::Both ? "both ways" : "backward";
    const char *formula = time.direction == TimeDirection::Both ? "t0 ± |t1 − t0|" : "t0 − (t1 − t0)";
    auto number = [](double v) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.6g", v);
        return std::string(buffer);
    };
    OutputDef frames;
    frames.kind = OutputDef::Kind::Frames;
    frames.frameInterval = time.frame;
    const std::vector<RunSpan> spans = directionSpans(time);
    for (const RunSpan &span : spans)
        if (!std::isfinite(span.t1) || span.t1 == span.t0)
            return SceneProblem{"time", std::string("the run ") + name + " from t0 = " + number(time.t0) + " ends at " +
                                            formula + " = " + number(span.t1) + ", " +
                                            (std::isfinite(span.t1) ? "which rounds to t0" : "which overflows a double")};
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
    const double t0 = scene.time.t0, t1 = scene.time.t1;
    switch (scene.time.direction) {
    case TimeDirection::OneWay:
        break;
    case TimeDirection::Backward: {
        const RunSpan span = directionSpans(scene.time).front();
        return integrate(system, solver, {span.t0, span.t1, x0}, output, trajectory, control);
    }
    case TimeDirection::Both: {
        const BothDirections runs = integrateBothDirections(system, solver, {t0, t1, x0}, output, control);
        trajectory = runs.joined();
        trajectory.steps = runs.backward.steps;
        trajectory.steps.insert(trajectory.steps.end(), runs.forward.steps.begin(), runs.forward.steps.end());
        RunResult result = runs.backwardResult.status != RunStatus::Ok ? runs.backwardResult : runs.forwardResult;
        const RunStats &b = runs.backwardResult.stats, &f = runs.forwardResult.stats;
        result.stats.accepted = b.accepted + f.accepted;
        result.stats.rejected = b.rejected + f.rejected;
        result.stats.fEvals = b.fEvals + f.fEvals;
        result.stats.jacobianEvals = b.jacobianEvals + f.jacobianEvals;
        result.stats.luDecompositions = b.luDecompositions + f.luDecompositions;
        result.stats.newtonIterations = b.newtonIterations + f.newtonIterations;
        result.stats.wallSeconds = b.wallSeconds + f.wallSeconds;
        return result;
    }
    }
    return integrate(system, solver, {t0, t1, x0}, output, trajectory, control);
}

std::vector<SceneRun> solveScene(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                                 RunControl *control)
{
    const std::unique_ptr<System> system = buildSystem(scene.field);
    const std::vector<std::vector<double>> starts = initialStates(scene);
    std::vector<SceneRun> runs;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        const IntegratorDef &integrator = scene.integrators[i];
        if (!integrator.enabled)
            continue;
        for (std::size_t j = 0; j < starts.size(); ++j) {
            SceneRun run;
            run.integrator = i;
            run.seed = j;
            const std::vector<double> &seed = starts[j];
            const auto *particles = dynamic_cast<const ParticleSystem *>(system.get());
            const auto before = particles ? particles->effectEvaluations() : std::map<std::string, std::int64_t>{};
            const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
            run.result = integrateInDirection(*system, scene, integrator.solver, x0, output(integrator), run.trajectory,
                                              control);
            if (particles != nullptr)
                for (const auto &[type, count] : particles->effectEvaluations())
                    run.effectEvaluations[type] = count - before.at(type);
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace fieldlab
