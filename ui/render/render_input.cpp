#include "render/render_input.h"

#include "render/scene_renderer.h"

#include <algorithm>

namespace fieldlab {

bool RenderInput::exactIsClosedForm() const
{
    // A particle scene's exact curve is its closed form (ballistic_flight.h), never a reference solve.
    const bool particles = scene != nullptr && std::holds_alternative<ParticlesDef>(scene->field);
    return particles || field == nullptr || field->hasExactSolution();
}

std::size_t RenderInput::shownRunCount() const
{
    if (scene == nullptr)
        return runs.size();
    const std::size_t starts = initialStateCount(*scene);
    const auto enabled = std::size_t(std::count_if(scene->integrators.begin(), scene->integrators.end(),
                                                   [](const IntegratorDef &i) { return i.enabled; }));
    return std::max(runs.size(), starts * enabled);
}

bool RenderInput::denseRuns() const
{
    return shownRunCount() > SceneRenderer::kDenseRuns;
}

RenderInput renderInput(const SceneSolution &solution, const Scene &scene, double time)
{
    RenderInput input;
    input.scene = &scene;
    input.field = solution.field.get();
    input.time = time;
    for (const SceneRun &run : solution.runs)
        input.runs.push_back({run.integrator, run.seed, &run.trajectory, run.result.status});
    for (const Trajectory &e : solution.exact)
        input.exact.push_back(e.size() > 0 ? &e : nullptr);
    input.phase = &solution.phase;
    if (view3dActive(scene)) // once for every frame of an animation drawn from it
        input.box3d = SceneRenderer::scanBox3d(input);
    return input;
}

} // namespace fieldlab
