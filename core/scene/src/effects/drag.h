#pragma once
// "drag": viscous drag F = −k v, k in kg/s (particles.h, DragDef).

#include "effect_traits.h"

namespace fieldlab {

template <>
struct EffectTraits<DragDef> {
    static constexpr const char *name = "drag";

    static DragDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int, int)
    {
        r.allowKeys(v, path, {"type", "k"});
        DragDef d;
        d.k = effects::nonNegative(r, v, "k", path, d.k);
        return d;
    }

    static void write(const DragDef &d, codec::OJson &j, int) { j["k"] = d.k; }

    static void addForce(const DragDef &d, const ParticleState &s, Eigen::Ref<Vector> F) { F -= d.k * s.v; }

    /// ∂F/∂v = −k I.
    static std::array<std::size_t, 2> jacobianEntries(const DragDef &, int particleCount, int dimension)
    {
        return effects::velocityDampingEntries(particleCount, dimension);
    }

    static void addJacobian(const DragDef &d, const ParticleState &s, Triplets &, Triplets &dFdv)
    {
        effects::addVelocityDamping(d.k, s, dFdv);
    }
};

} // namespace fieldlab
