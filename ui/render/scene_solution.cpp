#include "render/scene_solution.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

RenderInput SceneSolution::renderInput(const Scene &scene, double time) const
{
    RenderInput input;
    input.scene = &scene;
    input.field = field.get();
    input.time = time;
    for (const SceneRun &run : runs)
        input.runs.push_back({run.integrator, run.seed, &run.trajectory, run.result.status});
    for (const Trajectory &e : exact)
        input.exact.push_back(e.size() > 0 ? &e : nullptr);
    return input;
}

Trajectory exactCurve(const System &field, const Scene &scene, const std::vector<double> &seed)
{
    Trajectory curve;
    if (!field.hasExactSolution() || int(seed.size()) != field.dimension())
        return curve;
    const double t0 = scene.time.t0, t1 = scene.time.t1;
    const auto samples = std::size_t(std::clamp(std::abs(t1 - t0) / scene.time.frame, 400.0, 4000.0));
    const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
    Vector x(x0.size());
    for (std::size_t i = 0; i <= samples; ++i) {
        const double t = t0 + (t1 - t0) * double(i) / double(samples);
        field.exactSolution(t0, x0, t, x);
        curve.onSample(t, x);
    }
    return curve;
}

SceneSolution solveForDisplay(const Scene &scene)
{
    SceneSolution solution;
    solution.field = buildSystem(scene.field);
    solution.runs = solveScene(scene, [&scene](const IntegratorDef &i) { return displayOutput(scene, i); });
    if (scene.show.exact)
        for (const auto &seed : scene.seeds)
            solution.exact.push_back(exactCurve(*solution.field, scene, seed));
    return solution;
}

} // namespace fieldlab
