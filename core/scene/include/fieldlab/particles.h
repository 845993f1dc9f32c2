#pragma once
// Particle scenes: point masses in the plane or in space (dimension 2 or 3) and the effects
// (forces, contacts) that act on them.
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

/// A point or vector of a particle scene: its first d components are used (d = 2 or 3), the
/// third stays 0 in a 2-D scene. One storage for both dimensions, so that one code path serves both.
using SpaceVector = std::array<double, 3>;

struct ParticleDef {
    SpaceVector x{0, 0, 0}; ///< position, m
    SpaceVector v{0, 0, 0}; ///< velocity, m/s
    double mass = 1;               ///< kg, > 0
    bool fixed = false;            ///< pinned: never moves, takes no force
};

/// F = m g on every free particle. Typical g = (0, −9.81) m/s² (in 3-D (0, −9.81, 0)).
struct GravityDef {
    SpaceVector g{0, -9.81, 0};
};

/// Viscous drag F = −k v, k in kg/s (typical 0.1).
struct DragDef {
    double k = 0.1;
};

/// Drag relative to a uniform air velocity w: F = −k (v − w), k in kg/s as drag's (w = 0 is drag).
/// A particle of mass m under wind alone tends to w: v(t) = w + (v0 − w) e^{−k t / m}.
struct WindDef {
    SpaceVector w{0, 0, 0}; ///< air velocity, m/s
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

/// A vector field of the scene's dimension used as a force: F = scale · f(x, t) (in 3-D a field
/// of three components in x, y, z, t).
struct FieldForceDef {
    PlaneFieldDef field;
    double scale = 1;
};

/// A floor n̂·x = y (in 2-D n̂ = (0, 1): the line y = height; in 3-D a plane of unit normal n̂,
/// file keys "normal" and "offset"): a particle crossing it toward −n̂ bounces, its normal velocity
/// reflected and scaled by restitution (0: stops, 1: elastic). The course's rigid impact
/// (METHODS.md §7, §11). A ground is one-sided: the half-space n̂·x < y is forbidden to every free
/// particle (a state that starts there is refused; one on the floor itself is in contact and allowed).
struct GroundDef {
    double y = 0;                  ///< the offset along n̂, m (in 2-D the floor's height)
    double restitution = 0.9;
    SpaceVector normal{0, 1, 0};   ///< unit normal n̂, toward the allowed side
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
    std::vector<double> floors;            ///< heights y, m (the grounds of normal (0, 1[, 0]))
};

struct ParticlesDef {
    std::vector<ParticleDef> particles;
    std::vector<EffectDef> effects;
    int dimension = 2; ///< 2 or 3, file key "dimension" (absent: 2, and not written)
};

/// The signed distance of point x above ground g along its normal, m: n̂·x − offset (in 2-D y − height).
double heightAbove(const GroundDef &g, const SpaceVector &x);

/// The shapes of all the effects of def, in their order. O(effects).
EffectShape effectShapes(const ParticlesDef &def);

/// A free particle below a ground: which particle, and why ("starts below the ground effects[k]
/// (y = -1 < 0)", in 3-D "(n·x = -1 < 0)", k the effect's index in the definition).
struct BelowGround {
    int particle = 0;
    std::string reason;
};

/// The first free particle (by index) whose position positionOf(i), m, lies below a ground of def,
/// naming the ground it is deepest below (in 2-D the highest ground), or nullopt.
/// O(particles × grounds).
std::optional<BelowGround> firstBelowGround(const ParticlesDef &def,
                                            const std::function<SpaceVector(int)> &positionOf);

} // namespace fieldlab
