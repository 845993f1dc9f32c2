#include "fieldlab/scene.h"
#include "fieldlab/plane_field.h"
#include "fieldlab/presets.h"
#include "fieldlab/particle_system.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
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

std::size_t initialStateCount(const Scene &scene)
{
    return std::holds_alternative<ParticlesDef>(scene.field) ? 1 : scene.seeds.size();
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

namespace {

/// Whether component c of a plane field advances as t does: its rate, as typed, is the constant 1.
bool isClock(const FieldDef &field, int c)
{
    const std::vector<std::string> *rhs = nullptr;
    if (const auto *preset = std::get_if<PresetFieldDef>(&field)) {
        if (const PresetInfo *info = findPreset(preset->name))
            rhs = &info->formula;
    } else if (const auto *expression = std::get_if<ExpressionDef>(&field)) {
        rhs = &expression->rhs;
    }
    if (rhs == nullptr || c < 0 || std::size_t(c) >= rhs->size())
        return false;
    const std::string &text = (*rhs)[std::size_t(c)];
    const std::size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
    if (first == std::string::npos)
        return false;
    const std::string trimmed = text.substr(first, last - first + 1);
    return trimmed == "1" || trimmed == "1.0";
}

} // namespace

bool equalScales(const Scene &scene)
{
    if (std::holds_alternative<ParticlesDef>(scene.field))
        return true;
    const ViewDef &v = scene.view;
    if (v.logScale[0] || v.logScale[1])
        return false;
    if (v.aspect != ViewAspect::Auto)
        return v.aspect == ViewAspect::Equal;
    return v.axes[0] != v.axes[1] && !isClock(scene.field, v.axes[0]) && !isClock(scene.field, v.axes[1]);
}

namespace {
std::string shortText(double v)
{
    std::ostringstream out;
    out << v;
    return out.str();
}
} // namespace

std::optional<std::string> cameraProblem(double yaw, double pitch, double distance)
{
    if (!std::isfinite(yaw) || !std::isfinite(pitch) || !std::isfinite(distance))
        return "yaw, pitch and distance must be finite numbers";
    if (std::abs(yaw) > 360)
        return "yaw " + shortText(yaw) + " is outside [-360, 360] degrees";
    if (std::abs(pitch) > 90)
        return "pitch " + shortText(pitch) + " is outside [-90, 90] degrees";
    if (!(distance > 1) || distance > 100)
        return "distance " + shortText(distance) +
               " is outside (1, 100] half-diagonals of the box (the eye must be outside its sphere)";
    return std::nullopt;
}

bool view3dActive(const Scene &scene)
{
    if (!scene.view.view3d)
        return false;
    if (const auto *particles = std::get_if<ParticlesDef>(&scene.field)) {
        // The axes are position components: x, y, z of every particle.
        const auto &a = scene.view.view3d->axes;
        return particles->dimension == 3 && std::all_of(a.begin(), a.end(), [](int i) { return i >= 0 && i < 3; });
    }
    try {
        const int n = fieldDimension(scene.field);
        const auto &a = scene.view.view3d->axes;
        return n >= 3 && std::all_of(a.begin(), a.end(), [n](int i) { return i >= 0 && i < n; });
    } catch (const std::exception &) {
        return false; // a field that cannot be built is drawn as the plane reports it
    }
}

std::optional<std::string> aspectProblem(const Scene &scene, ViewAspect aspect)
{
    const bool particles = std::holds_alternative<ParticlesDef>(scene.field);
    if (aspect == ViewAspect::Free && particles)
        return "a particle scene is always drawn at equal scales (its axes are space)";
    if (aspect == ViewAspect::Equal && !particles && (scene.view.logScale[0] || scene.view.logScale[1]))
        return "equal scales need two linear axes (this view has a log axis)";
    return std::nullopt;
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
        return 2 * particles->dimension * int(particles->particles.size());
    return 2;
}

} // namespace fieldlab
