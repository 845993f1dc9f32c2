#include "fieldlab/scene_solver.h"

namespace fieldlab {

std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control)
{
    const std::unique_ptr<System> system = buildSystem(scene.field);
    std::vector<SceneRun> runs;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        const IntegratorDef &integrator = scene.integrators[i];
        if (!integrator.enabled)
            continue;
        for (std::size_t j = 0; j < scene.seeds.size(); ++j) {
            SceneRun run;
            run.integrator = i;
            run.seed = j;
            const std::vector<double> &seed = scene.seeds[j];
            InitialValueProblem ivp{scene.time.t0, scene.time.t1,
                                    Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()))};
            run.result = integrate(*system, integrator.solver, ivp, output, run.trajectory, control);
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace fieldlab
