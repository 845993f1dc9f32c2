#pragma once
// "ground": a floor y = height, met from above as an event that reflects the normal velocity times
// the restitution (particles.h, GroundDef). It adds no force: the particle system's events
// (eventFunctions, applyEvent) and firstBelowGround act on it.

#include "effect_traits.h"

namespace fieldlab {

template <>
struct EffectTraits<GroundDef> {
    static constexpr const char *name = "ground";

    static GroundDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int)
    {
        r.allowKeys(v, path, {"type", "y", "restitution"});
        GroundDef g;
        if (const codec::Json *y = r.find(v, "y"))
            g.y = r.number(*y, codec::join(path, "y"));
        if (const codec::Json *e = r.find(v, "restitution")) {
            g.restitution = r.number(*e, codec::join(path, "restitution"));
            if (g.restitution < 0 || g.restitution > 1)
                throw SceneError(codec::join(path, "restitution"), "must be between 0 and 1");
        }
        return g;
    }

    static void write(const GroundDef &g, codec::OJson &j)
    {
        j["y"] = g.y;
        j["restitution"] = g.restitution;
    }

    static void shape(const GroundDef &g, EffectShape &shape) { shape.floors.push_back(g.y); }
};

} // namespace fieldlab
