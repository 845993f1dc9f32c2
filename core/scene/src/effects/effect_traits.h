#pragma once
// What one particle effect registers, once, in its own file core/scene/src/effects/<name>.h: a
// specialisation of EffectTraits<Def> for its definition struct (particles.h). The particle system
// (forces, Jacobians, energy, counters), the scene-file codec (reader, writer, the "type" name),
// effectTypeName() and the renderer's shapes all come from it; effect_list.h includes every file.

#include "../scene_codec.h"

#include "fieldlab/particles.h"
#include "fieldlab/sparse_assembly.h"
#include "fieldlab/types.h"

#include <Eigen/Sparse>

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace fieldlab {

/// What an effect's force reads: positions x and velocities v (dN each, particle i at d i … d i + d − 1,
/// d = dim, 2 or 3), the mass of each coordinate (kg), the pinned particles, at time t.
struct ParticleState {
    double t;
    Eigen::Ref<const Vector> x, v;
    const Vector &masses;
    const std::vector<bool> &fixed;
    int count;
    int dim; ///< the scene's dimension d
};

/// Specialised once per effect. Required:
///   static constexpr const char *name = "wind";       the scene file's "type", the counters' key
///   static Def read(const codec::Reader &, const codec::Json &, const std::string &path, int particleCount,
///                   int dimension)                  dimension: the scene's, 2 or 3
///   static void write(const Def &, codec::OJson &, int dimension);  the keys after "type", in the documented order
/// Optional (absent: the effect has no such part):
///   using Model; static Model build(const Def &, int effect, int particleCount, int dimension);
///       the evaluation state, validated (default: a copy of the definition; effect = its index)
///   static void addForce(const Model &, const ParticleState &, Eigen::Ref<Vector> F);   adds F, N
///   static void addJacobian(const Model &, const ParticleState &, Triplets &dFdx, Triplets &dFdv);
///   static std::array<std::size_t, 2> jacobianEntries(const Model &, int particleCount, int dimension);
///       how many entries addJacobian adds to dFdx and dFdv at most (reserved once per assembly)
///   static double energy(const Model &, const ParticleState &);                 potential energy, J
///   static void shape(const Def &, EffectShape &);                            what the picture draws
///   static constexpr bool symmetricJacobian = false;                  if ∂F/∂x is not symmetric
template <class Def>
struct EffectTraits;

namespace effects {

template <class Def>
struct ModelType {
    using type = Def;
};
template <class Def>
    requires requires { typename EffectTraits<Def>::Model; }
struct ModelType<Def> {
    using type = typename EffectTraits<Def>::Model;
};
/// What the particle system keeps of one effect.
template <class Def>
using Model = typename ModelType<Def>::type;

template <class Def>
Model<Def> build(const Def &def, int effect, int particleCount, int dimension)
{
    if constexpr (requires { EffectTraits<Def>::build(def, effect, particleCount, dimension); })
        return EffectTraits<Def>::build(def, effect, particleCount, dimension);
    else
        return def;
}

template <class Def>
concept HasForce = requires(const Model<Def> &m, const ParticleState &s, Eigen::Ref<Vector> F) {
    EffectTraits<Def>::addForce(m, s, F);
};
template <class Def>
concept HasJacobian = requires(const Model<Def> &m, const ParticleState &s, Triplets &t) {
    EffectTraits<Def>::addJacobian(m, s, t, t);
};
template <class Def>
std::array<std::size_t, 2> jacobianEntries(const Model<Def> &m, int particleCount, int dimension)
{
    if constexpr (requires { EffectTraits<Def>::jacobianEntries(m, particleCount, dimension); })
        return EffectTraits<Def>::jacobianEntries(m, particleCount, dimension);
    else
        return {0, 0};
}

template <class Def>
concept HasEnergy = requires(const Model<Def> &m, const ParticleState &s) { EffectTraits<Def>::energy(m, s); };
template <class Def>
concept HasShape = requires(const Def &d, EffectShape &shape) { EffectTraits<Def>::shape(d, shape); };

template <class Def>
constexpr bool symmetricJacobian()
{
    if constexpr (requires { EffectTraits<Def>::symmetricJacobian; })
        return EffectTraits<Def>::symmetricJacobian;
    else
        return true;
}

/// The entries of addVelocityDamping: none in dFdx, dN in dFdv.
inline std::array<std::size_t, 2> velocityDampingEntries(int particleCount, int dimension)
{
    return {0, std::size_t(dimension) * std::size_t(particleCount)};
}

/// ∂F/∂v += −k I over every velocity component (drag, wind).
inline void addVelocityDamping(double k, const ParticleState &s, Triplets &dFdv)
{
    for (int i = 0; i < s.dim * s.count; ++i)
        dFdv.emplace_back(i, i, -k);
}

/// Calls f.template operator()<D>() with D = dimension, 2 or 3: an effect's body written once for
/// fixed-size vectors of either dimension.
template <class F>
void byDimension(int dimension, F &&f)
{
    if (dimension == 3)
        f.template operator()<3>();
    else
        f.template operator()<2>();
}

/// The non-negative number at key of v, or fallback when absent ("must not be negative").
inline double nonNegative(const codec::Reader &r, const codec::Json &v, const char *key, const std::string &path,
                          double fallback)
{
    const codec::Json *value = r.find(v, key);
    if (value == nullptr)
        return fallback;
    const double d = r.number(*value, codec::join(path, key));
    if (d < 0)
        throw SceneError(codec::join(path, key), "must not be negative");
    return d;
}

} // namespace effects
} // namespace fieldlab
