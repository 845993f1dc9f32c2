#include "render/render_input.h"

namespace fieldlab {

bool RenderInput::exactIsClosedForm() const
{
    // A particle scene's exact curve is its closed form (ballistic_flight.h), never a reference solve.
    const bool particles = scene != nullptr && std::holds_alternative<ParticlesDef>(scene->field);
    return particles || field == nullptr || field->hasExactSolution();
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
    return input;
}

} // namespace fieldlab
