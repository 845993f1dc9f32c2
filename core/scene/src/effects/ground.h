#pragma once
// "ground": a floor n̂·x = offset (in 2-D the line y = height), met from the allowed side as an
// event that reflects the normal velocity times the restitution (particles.h, GroundDef). It adds
// no force: the particle system's events (eventFunctions, applyEvent) and firstBelowGround act on it.

#include "effect_traits.h"

#include <cmath>

namespace fieldlab {

template <>
struct EffectTraits<GroundDef> {
    static constexpr const char *name = "ground";

    static GroundDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int, int dimension)
    {
        GroundDef g;
        if (dimension == 2) {
            r.allowKeys(v, path, {"type", "y", "restitution"});
            if (const codec::Json *y = r.find(v, "y"))
                g.y = r.number(*y, codec::join(path, "y"));
        } else {
            // In 3-D a plane: its normal (normalised here, so that the offset is a distance) and offset.
            r.allowKeys(v, path, {"type", "normal", "offset", "restitution"});
            const std::string normalPath = codec::join(path, "normal");
            const SpaceVector n = codec::spaceVector(r, r.require(v, "normal", path), normalPath, dimension);
            const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!(length > 0) || !std::isfinite(length))
                throw SceneError(normalPath, "must be a non-zero vector (the plane's normal)");
            g.normal = {n[0] / length, n[1] / length, n[2] / length};
            if (const codec::Json *offset = r.find(v, "offset"))
                g.y = r.number(*offset, codec::join(path, "offset"));
        }
        if (const codec::Json *e = r.find(v, "restitution")) {
            g.restitution = r.number(*e, codec::join(path, "restitution"));
            if (g.restitution < 0 || g.restitution > 1)
                throw SceneError(codec::join(path, "restitution"), "must be between 0 and 1");
        }
        return g;
    }

    static void write(const GroundDef &g, codec::OJson &j, int dimension)
    {
        if (dimension == 2) {
            j["y"] = g.y;
        } else {
            j["normal"] = codec::writeSpaceVector(g.normal, dimension);
            j["offset"] = g.y;
        }
        j["restitution"] = g.restitution;
    }

    /// A horizontal ground (normal (0, 1[, 0])) is a floor line in the x–y picture; a tilted plane has
    /// no line there.
    static void shape(const GroundDef &g, EffectShape &shape)
    {
        if (g.normal[0] == 0 && g.normal[1] == 1 && g.normal[2] == 0)
            shape.floors.push_back(g.y);
    }
};

} // namespace fieldlab
