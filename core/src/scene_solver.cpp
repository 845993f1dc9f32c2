#include "fieldlab/scene_solver.h"
#include "fieldlab/particle_system.h"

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
            InitialValueProblem ivp{scene.time.t0, scene.time.t1,
                                    Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()))};
            const auto *particles = dynamic_cast<const ParticleSystem *>(system.get());
            const auto before = particles ? particles->effectEvaluations() : std::map<std::string, std::int64_t>{};
            run.result = integrate(*system, integrator.solver, ivp, output(integrator), run.trajectory, control);
            if (particles != nullptr)
                for (const auto &[type, count] : particles->effectEvaluations())
                    run.effectEvaluations[type] = count - before.at(type);
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace fieldlab
