#pragma once
// "wind": drag relative to a uniform air velocity, F = −k (v − w) (particles.h, WindDef). With
// w = 0 it is drag; a particle under wind alone tends to w: v(t) = w + (v0 − w) e^{−k t / m}.

#include "effect_traits.h"

#include <cmath>
#include <stdexcept>

namespace fieldlab {

template <>
struct EffectTraits<WindDef> {
    static constexpr const char *name = "wind";

    static WindDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int, int dimension)
    {
        r.allowKeys(v, path, {"type", "w", "k"});
        WindDef d;
        d.w = codec::spaceVector(r, r.require(v, "w", path), codec::join(path, "w"), dimension);
        r.require(v, "k", path);
        d.k = effects::nonNegative(r, v, "k", path, d.k);
        return d;
    }

    static void write(const WindDef &d, codec::OJson &j, int dimension)
    {
        j["w"] = codec::writeSpaceVector(d.w, dimension);
        j["k"] = d.k;
    }

    static WindDef build(const WindDef &d, int effect, int, int)
    {
        const std::string where = "effects[" + std::to_string(effect) + "]";
        if (!std::isfinite(d.k) || d.k < 0)
            throw std::invalid_argument(where + ".k: must be a finite number, not negative");
        if (!std::isfinite(d.w[0]) || !std::isfinite(d.w[1]) || !std::isfinite(d.w[2]))
            throw std::invalid_argument(where + ".w: must be a finite vector");
        return d;
    }

    static void addForce(const WindDef &d, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        for (int i = 0; i < s.count; ++i)
            for (int c = 0; c < s.dim; ++c)
                F[s.dim * i + c] -= d.k * (s.v[s.dim * i + c] - d.w[std::size_t(c)]);
    }

    /// ∂F/∂v = −k I, as drag's.
    static std::array<std::size_t, 2> jacobianEntries(const WindDef &, int particleCount, int dimension)
    {
        return effects::velocityDampingEntries(particleCount, dimension);
    }

    static void addJacobian(const WindDef &d, const ParticleState &s, Triplets &, Triplets &dFdv)
    {
        effects::addVelocityDamping(d.k, s, dFdv);
    }
};

} // namespace fieldlab
