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

    static WindDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int)
    {
        r.allowKeys(v, path, {"type", "w", "k"});
        WindDef d;
        d.w = codec::vector2(r, r.require(v, "w", path), codec::join(path, "w"));
        r.require(v, "k", path);
        d.k = effects::nonNegative(r, v, "k", path, d.k);
        return d;
    }

    static void write(const WindDef &d, codec::OJson &j)
    {
        j["w"] = d.w;
        j["k"] = d.k;
    }

    static WindDef build(const WindDef &d, int effect, int)
    {
        const std::string where = "effects[" + std::to_string(effect) + "]";
        if (!std::isfinite(d.k) || d.k < 0)
            throw std::invalid_argument(where + ".k: must be a finite number, not negative");
        if (!std::isfinite(d.w[0]) || !std::isfinite(d.w[1]))
            throw std::invalid_argument(where + ".w: must be a finite vector");
        return d;
    }

    static void addForce(const WindDef &d, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        for (int i = 0; i < s.count; ++i) {
            F[2 * i] -= d.k * (s.v[2 * i] - d.w[0]);
            F[2 * i + 1] -= d.k * (s.v[2 * i + 1] - d.w[1]);
        }
    }

    /// ∂F/∂v = −k I, as drag's.
    static std::array<std::size_t, 2> jacobianEntries(const WindDef &, int particleCount)
    {
        return effects::velocityDampingEntries(particleCount);
    }

    static void addJacobian(const WindDef &d, const ParticleState &s, Triplets &, Triplets &dFdv)
    {
        effects::addVelocityDamping(d.k, s, dFdv);
    }
};

} // namespace fieldlab
