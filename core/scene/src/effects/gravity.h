#pragma once
// "gravity": F = m g on every free particle (particles.h, GravityDef).

#include "effect_traits.h"

namespace fieldlab {

template <>
struct EffectTraits<GravityDef> {
    static constexpr const char *name = "gravity";

    static GravityDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int, int dimension)
    {
        r.allowKeys(v, path, {"type", "g"});
        GravityDef g;
        if (const codec::Json *a = r.find(v, "g"))
            g.g = codec::spaceVector(r, *a, codec::join(path, "g"), dimension);
        return g;
    }

    static void write(const GravityDef &g, codec::OJson &j, int dimension) { j["g"] = codec::writeSpaceVector(g.g, dimension); }

    static void addForce(const GravityDef &g, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        for (int i = 0; i < s.count; ++i)
            for (int c = 0; c < s.dim; ++c)
                F[s.dim * i + c] += s.masses[s.dim * i] * g.g[std::size_t(c)];
    }

    /// −m g·x summed over the free particles, J.
    static double energy(const GravityDef &g, const ParticleState &s)
    {
        double e = 0;
        for (int i = 0; i < s.count; ++i)
            if (!s.fixed[std::size_t(i)]) {
                double gx = 0; // g·x, summed in the order of the components
                for (int c = 0; c < s.dim; ++c)
                    gx += g.g[std::size_t(c)] * s.x[s.dim * i + c];
                e -= s.masses[s.dim * i] * gx;
            }
        return e;
    }
};

} // namespace fieldlab
