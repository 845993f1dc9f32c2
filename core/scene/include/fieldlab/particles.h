#pragma once
// Particle scenes: point masses in the plane and the effects (forces, contacts) that act on them.
// Only the effects a scene lists are built and evaluated. Each effect's behaviour (scene-file
// name, reader and writer, force, Jacobian, what the picture draws) is registered once, in its file
// core/scene/src/effects/<name>.h.

#include "fieldlab/field_def.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fieldlab {

struct ParticleDef {
    std::array<double, 2> x{0, 0}; ///< position, m
    std::array<double, 2> v{0, 0}; ///< velocity, m/s
    double mass = 1;               ///< kg, > 0
    bool fixed = false;            ///< pinned: never moves, takes no force
};

/// F = m g on every free particle. Typical g = (0, −9.81) m/s².
struct GravityDef {
    std::array<double, 2> g{0, -9.81};
};

/// Viscous drag F = −k v, k in kg/s (typical 0.1).
struct DragDef {
    double k = 0.1;
};

/// Drag relative to a uniform air velocity w: F = −k (v − w), k in kg/s as drag's (w = 0 is drag).
/// A particle of mass m under wind alone tends to w: v(t) = w + (v0 − w) e^{−k t / m}.
struct WindDef {
    std::array<double, 2> w{0, 0}; ///< air velocity, m/s
    double k = 0.1;                ///< kg/s, ≥ 0
};

/// Damped Hooke spring between particles a and b:
/// F_a = −[k (|d| − rest) + damping (Δv · d̂)] d̂ with d = x_a − x_b; F_b = −F_a.
struct SpringDef {
    int a = 0, b = 1;
    double k = 100;      ///< stiffness, N/m
    double rest = 1;     ///< rest length, m
    double damping = 0;  ///< along the spring, N·s/m
};

/// A 2-D vector field used as a force: F = scale · f(x, t).
struct FieldForceDef {
    PlaneFieldDef field;
    double scale = 1;
};

/// A floor y = height: a particle crossing it downward bounces, its normal velocity reflected and
/// scaled by restitution (0: stops, 1: elastic). The course's rigid impact (METHODS.md §7).
/// A ground is one-sided: the half-space below it is forbidden to every free particle (a state
/// that starts there is refused; one on the floor itself is in contact and allowed).
struct GroundDef {
    double y = 0;
    double restitution = 0.9;
};

/// Every effect, in the order their forces are summed (wind right after drag, so that wind at
/// w = 0 gives drag's f bit for bit). Each has its file core/scene/src/effects/<name>.h.
using EffectDef = std::variant<GravityDef, DragDef, WindDef, SpringDef, FieldForceDef, GroundDef>;

/// The type name of an effect, as in scene files: "gravity", "drag", "wind", "spring", "field-force", "ground".
const char *effectTypeName(const EffectDef &effect);

/// What a picture of the effects shows: lines between particles (springs) and floors (grounds).
/// Forces without a shape (gravity, drag, wind, field forces) add nothing.
struct EffectShape {
    std::vector<std::array<int, 2>> links; ///< particle index pairs
    std::vector<double> floors;            ///< heights y, m
};

struct ParticlesDef {
    std::vector<ParticleDef> particles;
    std::vector<EffectDef> effects;
};

/// The shapes of all the effects of def, in their order. O(effects).
EffectShape effectShapes(const ParticlesDef &def);

/// A free particle below a ground: which particle, and why ("starts below the ground effects[k]
/// (y = -1 < 0)", k the effect's index in the definition).
struct BelowGround {
    int particle = 0;
    std::string reason;
};

/// The first free particle (by index) whose height heightOf(i), m, lies below the highest ground
/// of def (below any ground is below the highest), or nullopt. O(particles + effects).
std::optional<BelowGround> firstBelowGround(const ParticlesDef &def, const std::function<double(int)> &heightOf);

} // namespace fieldlab
