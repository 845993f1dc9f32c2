// The fields of a scene file, one read/write pair per kind: preset, expression, drawn; particles in
// particles_codec.cpp.

#include "scene_codec.h"

#include "fieldlab/drawn_field.h"
#include "fieldlab/field_def.h"

#include <charconv>

namespace fieldlab::codec {

namespace {

PresetFieldDef readPreset(const Reader &r, const Json &v, const std::string &path)
{
    r.allowKeys(v, path, {"kind", "name", "parameters"});
    PresetFieldDef def;
    def.name = r.string(r.require(v, "name", path), join(path, "name"), 64);
    const PresetInfo *info = findPreset(def.name);
    if (info == nullptr)
        throw SceneError(join(path, "name"), "unknown preset '" + def.name + "'");
    if (const Json *p = r.find(v, "parameters")) {
        def.parameters = r.parameters(*p, join(path, "parameters"));
        for (const auto &[name, value] : def.parameters) {
            bool known = false;
            for (const ParameterInfo &q : info->parameters)
                known |= q.name == name;
            if (!known)
                throw SceneError(join(join(path, "parameters"), name),
                                 "is not a parameter of preset '" + def.name + "'");
        }
    }
    return def;
}

void writePreset(const PresetFieldDef &def, OJson &j)
{
    j["kind"] = "preset";
    j["name"] = def.name;
    j["parameters"] = OJson(def.parameters);
}

/// "ranges": {"k": [0, 10]}, the sliders of some parameters. Each must be a parameter's, finite,
/// min below max, and hold the parameter's value: a value outside is refused, not clamped, since
/// a file saying both is wrong in one of them and only its writer knows which.
std::map<std::string, std::array<double, 2>> readRanges(const Reader &r, const Json &v, const std::string &path,
                                                        const ParameterValues &parameters)
{
    r.requireObject(v, path);
    std::map<std::string, std::array<double, 2>> ranges;
    for (const auto &item : v.items()) {
        const std::string where = join(path, item.key());
        const auto parameter = parameters.find(item.key());
        if (parameter == parameters.end())
            throw SceneError(where, "is not a parameter of the field");
        const std::array<double, 2> range = r.range(item.value(), where);
        if (!(range[0] <= parameter->second && parameter->second <= range[1]))
            throw SceneError(where, "must hold the value of " + item.key() + ", " + shortest(parameter->second));
        ranges[item.key()] = range;
    }
    return ranges;
}

ExpressionDef readExpression(const Reader &r, const Json &v, const std::string &path)
{
    r.allowKeys(v, path, {"kind", "variables", "rhs", "parameters", "ranges", "exact", "second_order"});
    ExpressionDef def;
    const std::size_t maxDim = r.limits().dimension;
    def.variables = r.find(v, "variables") ? strings(r, v["variables"], join(path, "variables"), maxDim)
                                           : std::vector<std::string>{"x", "y"};
    def.rhs = strings(r, r.require(v, "rhs", path), join(path, "rhs"), maxDim);
    if (const Json *p = r.find(v, "parameters"))
        def.parameters = r.parameters(*p, join(path, "parameters"));
    if (const Json *ranges = r.find(v, "ranges"))
        def.ranges = readRanges(r, *ranges, join(path, "ranges"), def.parameters);
    if (const Json *e = r.find(v, "exact"))
        def.exact = strings(r, *e, join(path, "exact"), maxDim);
    if (const Json *second = r.find(v, "second_order"))
        def.secondOrder = r.boolean(*second, join(path, "second_order"));
    try {
        ExpressionSystem check(def);
    } catch (const ExpressionError &e) {
        const bool inExact = e.reason().rfind("exact solution: ", 0) == 0;
        std::string where = path;
        std::string reason = e.reason();
        if (inExact)
            reason = reason.substr(16);
        if (e.component() >= 0)
            where = index(join(path, inExact ? "exact" : "rhs"), std::size_t(e.component()));
        throw SceneError(where, e.position() >= 0 ? reason + " at " + std::to_string(e.position()) : reason);
    }
    return def;
}

void writeExpression(const ExpressionDef &def, OJson &j)
{
    j["kind"] = "expression";
    j["variables"] = def.variables;
    j["rhs"] = def.rhs;
    j["parameters"] = OJson(def.parameters);
    if (!def.ranges.empty()) // absent when none was chosen: such a file reads as before
        j["ranges"] = OJson(def.ranges);
    if (!def.exact.empty())
        j["exact"] = def.exact;
    if (def.secondOrder)
        j["second_order"] = true;
}

DrawnFieldDef readDrawn(const Reader &r, const Json &v, const std::string &path)
{
    r.allowKeys(v, path, {"kind", "strokes", "radius", "speed"});
    DrawnFieldDef def;
    const std::string strokesPath = join(path, "strokes");
    const Json &strokes = r.array(r.require(v, "strokes", path), strokesPath, r.limits().strokes, "strokes");
    std::size_t total = 0;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        const std::string sp = index(strokesPath, i);
        const Json &points = r.array(strokes[i], sp, r.limits().strokePoints, "points");
        total += points.size();
        if (total > r.limits().strokePoints)
            throw SceneError(strokesPath, "has more than " + std::to_string(r.limits().strokePoints) +
                                              " points in all");
        std::vector<DrawnFieldDef::Point> stroke;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const std::vector<double> p = r.numbers(points[k], index(sp, k), 2);
            if (p.size() != 2)
                throw SceneError(index(sp, k), "must be a point [x, y]");
            stroke.push_back({p[0], p[1]});
        }
        def.strokes.push_back(std::move(stroke));
    }
    if (const Json *radius = r.find(v, "radius"))
        def.radius = r.positive(*radius, join(path, "radius"));
    if (const Json *speed = r.find(v, "speed"))
        def.speed = r.number(*speed, join(path, "speed"));
    return def;
}

void writeDrawn(const DrawnFieldDef &def, OJson &j)
{
    j["kind"] = "drawn";
    OJson strokes = OJson::array();
    for (const auto &stroke : def.strokes) {
        OJson points = OJson::array();
        for (const auto &p : stroke)
            points.push_back({p[0], p[1]});
        strokes.push_back(std::move(points));
    }
    j["strokes"] = std::move(strokes);
    j["radius"] = def.radius;
    j["speed"] = def.speed;
}

} // namespace

FieldDef readField(const Reader &r, const Json &v, const std::string &path, bool allowParticles)
{
    r.requireObject(v, path);
    const std::string kind = r.string(r.require(v, "kind", path), join(path, "kind"), 32);
    if (kind == "preset")
        return readPreset(r, v, path);
    if (kind == "expression")
        return readExpression(r, v, path);
    if (kind == "drawn")
        return readDrawn(r, v, path);
    if (kind == "particles") {
        if (!allowParticles)
            throw SceneError(join(path, "kind"), "a field force takes a plane field, not particles");
        r.allowKeys(v, path, {"kind", "dimension", "particles", "effects"});
        return readParticles(r, v, path);
    }
    throw SceneError(join(path, "kind"), "unknown field kind '" + kind + "' (preset, expression, drawn or particles)");
}

OJson writePlaneField(const PlaneFieldDef &field)
{
    OJson j = OJson::object();
    std::visit(
        [&j](const auto &def) {
            using T = std::decay_t<decltype(def)>;
            if constexpr (std::is_same_v<T, PresetFieldDef>)
                writePreset(def, j);
            else if constexpr (std::is_same_v<T, ExpressionDef>)
                writeExpression(def, j);
            else
                writeDrawn(def, j);
        },
        field);
    return j;
}

OJson writeField(const FieldDef &field)
{
    if (const auto *particles = std::get_if<ParticlesDef>(&field))
        return writeParticles(*particles);
    return std::visit(
        [](const auto &def) -> OJson {
            if constexpr (std::is_same_v<std::decay_t<decltype(def)>, ParticlesDef>)
                return {};
            else
                return writePlaneField(def);
        },
        field);
}

} // namespace fieldlab::codec
