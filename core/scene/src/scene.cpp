#include "fieldlab/scene.h"
#include "fieldlab/plane_field.h"
#include "fieldlab/presets.h"
#include "fieldlab/particle_system.h"

#include <stdexcept>

namespace fieldlab {

Scene defaultScene()
{
    Scene scene;
    scene.title = "Euler spirals out";
    scene.description = "The rotation field's trajectories are circles. Euler's steps leave every circle "
                        "outward, whatever h; RK4 stays on it.";
    scene.field = PresetFieldDef{"rotation", {}};
    scene.seeds = {{1.0, 0.0}};
    scene.time = {0, 6.283185307179586, 0.04};
    IntegratorDef euler;
    euler.solver.method = "euler";
    euler.solver.h = 0.1;
    IntegratorDef rk4;
    rk4.solver.method = "rk4";
    rk4.solver.h = 0.1;
    scene.integrators = {euler, rk4};
    return scene;
}

std::vector<std::vector<double>> initialStates(const Scene &scene)
{
    const auto *particles = std::get_if<ParticlesDef>(&scene.field);
    if (particles == nullptr)
        return scene.seeds;
    const ParticleSystem system(*particles);
    const Vector x0 = system.initialState();
    return {std::vector<double>(x0.data(), x0.data() + x0.size())};
}

std::unique_ptr<System> buildSystem(const FieldDef &field)
{
    if (const auto *particles = std::get_if<ParticlesDef>(&field))
        return std::make_unique<ParticleSystem>(*particles);
    return std::visit(
        [](const auto &def) -> std::unique_ptr<System> {
            if constexpr (std::is_same_v<std::decay_t<decltype(def)>, ParticlesDef>)
                return nullptr; // handled above
            else
                return buildPlaneField(def);
        },
        field);
}

int fieldDimension(const FieldDef &field)
{
    if (const auto *preset = std::get_if<PresetFieldDef>(&field)) {
        const PresetInfo *info = findPreset(preset->name);
        if (info == nullptr)
            throw std::invalid_argument("unknown preset '" + preset->name + "'");
        return int(info->variables.size());
    }
    if (const auto *expression = std::get_if<ExpressionDef>(&field))
        return int(expression->variables.size());
    if (const auto *particles = std::get_if<ParticlesDef>(&field))
        return 4 * int(particles->particles.size());
    return 2;
}

} // namespace fieldlab
