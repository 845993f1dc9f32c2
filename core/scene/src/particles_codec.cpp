// "kind": "particles" in a scene file: each particle's read/write pair, and the effects', which
// come from their registrations (effects/).

#include "scene_codec.h"

#include "effects/effect_list.h"

#include <string>

namespace fieldlab::codec {

namespace {

ParticleDef readParticle(const Reader &r, const Json &v, const std::string &path, int dimension)
{
    r.requireObject(v, path);
    r.allowKeys(v, path, {"x", "v", "mass", "fixed"});
    ParticleDef p;
    p.x = spaceVector(r, r.require(v, "x", path), join(path, "x"), dimension);
    if (const Json *vel = r.find(v, "v"))
        p.v = spaceVector(r, *vel, join(path, "v"), dimension);
    if (const Json *mass = r.find(v, "mass"))
        p.mass = r.positive(*mass, join(path, "mass"));
    if (const Json *fixed = r.find(v, "fixed"))
        p.fixed = r.boolean(*fixed, join(path, "fixed"));
    return p;
}

OJson writeParticle(const ParticleDef &p, int dimension)
{
    return OJson{{"x", writeSpaceVector(p.x, dimension)},
                 {"v", writeSpaceVector(p.v, dimension)},
                 {"mass", p.mass},
                 {"fixed", p.fixed}};
}

/// "gravity, drag, … or wind", the names of every effect type.
std::string effectNameList()
{
    std::string list;
    for (std::size_t k = 0; k < effects::kTypeCount; ++k)
        list += (k == 0 ? "" : k + 1 == effects::kTypeCount ? " or " : ", ") + std::string(effects::kNames[k]);
    return list;
}

EffectDef readEffect(const Reader &r, const Json &v, const std::string &path, int particleCount, int dimension)
{
    r.requireObject(v, path);
    const std::string type = r.string(r.require(v, "type", path), join(path, "type"), 32);
    std::optional<EffectDef> effect;
    effects::forEachType([&]<class Def>(std::size_t) {
        if (!effect && type == EffectTraits<Def>::name)
            effect = EffectTraits<Def>::read(r, v, path, particleCount, dimension);
    });
    if (!effect)
        throw SceneError(join(path, "type"), "unknown effect '" + type + "' (" + effectNameList() + ")");
    return *effect;
}

OJson writeEffect(const EffectDef &effect, int dimension)
{
    OJson j = OJson::object();
    j["type"] = effectTypeName(effect);
    std::visit([&j, dimension](const auto &def) { EffectTraits<std::decay_t<decltype(def)>>::write(def, j, dimension); },
               effect);
    return j;
}

} // namespace

ParticlesDef readParticles(const Reader &r, const Json &v, const std::string &path)
{
    ParticlesDef def;
    if (const Json *dimension = r.find(v, "dimension")) {
        const double d = r.number(*dimension, join(path, "dimension"));
        if (d != 2 && d != 3)
            throw SceneError(join(path, "dimension"), "must be 2 or 3 (the plane or space)");
        def.dimension = int(d);
    }
    const std::string listPath = join(path, "particles");
    const Json &list = r.array(r.require(v, "particles", path), listPath, r.limits().particles, "particles");
    if (list.empty())
        throw SceneError(listPath, "needs at least one particle");
    for (std::size_t i = 0; i < list.size(); ++i)
        def.particles.push_back(readParticle(r, list[i], index(listPath, i), def.dimension));
    if (const Json *effects = r.find(v, "effects")) {
        const std::string ep = join(path, "effects");
        const Json &items = r.array(*effects, ep, r.limits().effects, "effects");
        for (std::size_t i = 0; i < items.size(); ++i)
            def.effects.push_back(readEffect(r, items[i], index(ep, i), int(def.particles.size()), def.dimension));
    }
    // A ground is one-sided: a scene that puts a free particle below one is refused, not resolved.
    if (const auto below = firstBelowGround(def, [&def](int i) { return def.particles[std::size_t(i)].x; }))
        throw SceneError(index(listPath, std::size_t(below->particle)), below->reason);
    return def;
}

OJson writeParticles(const ParticlesDef &def)
{
    OJson j = OJson::object();
    j["kind"] = "particles";
    if (def.dimension != 2) // a 2-D scene is written as before the key existed
        j["dimension"] = def.dimension;
    OJson list = OJson::array();
    for (const ParticleDef &p : def.particles)
        list.push_back(writeParticle(p, def.dimension));
    j["particles"] = std::move(list);
    OJson effects = OJson::array();
    for (const EffectDef &e : def.effects)
        effects.push_back(writeEffect(e, def.dimension));
    j["effects"] = std::move(effects);
    return j;
}

} // namespace fieldlab::codec
