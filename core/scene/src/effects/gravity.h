#pragma once
// "gravity": F = m g on every free particle (particles.h, GravityDef).

#include "effect_traits.h"

namespace fieldlab {

template <>
struct EffectTraits<GravityDef> {
    static constexpr const char *name = "gravity";

    static GravityDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int)
    {
        r.allowKeys(v, path, {"type", "g"});
        GravityDef g;
        if (const codec::Json *a = r.find(v, "g"))
            g.g = codec::vector2(r, *a, codec::join(path, "g"));
        return g;
    }

    static void write(const GravityDef &g, codec::OJson &j) { j["g"] = g.g; }

    static void addForce(const GravityDef &g, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        for (int i = 0; i < s.count; ++i) {
            F[2 * i] += s.masses[2 * i] * g.g[0];
            F[2 * i + 1] += s.masses[2 * i] * g.g[1];
        }
    }

    /// −m g·x summed over the free particles, J.
    static double energy(const GravityDef &g, const ParticleState &s)
    {
        double e = 0;
        for (int i = 0; i < s.count; ++i)
            if (!s.fixed[std::size_t(i)])
                e -= s.masses[2 * i] * (g.g[0] * s.x[2 * i] + g.g[1] * s.x[2 * i + 1]);
        return e;
    }
};

} // namespace fieldlab
