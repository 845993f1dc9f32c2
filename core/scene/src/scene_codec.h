#pragma once
// The scene-file codec's shared vocabulary (private to fieldlab_core): typed, path-aware reading of
// a parsed JSON document, and the read/write pair of each definition family, each in its own file
// (field_codec.cpp, particles_codec.cpp and effects/, integrator_codec.cpp; the document itself in
// scene_file.cpp).

#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"
#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fieldlab::codec {

using Json = nlohmann::json;
using OJson = nlohmann::ordered_json; // keys in the documented order when saving

inline std::string typeName(const Json &v)
{
    switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
    }
}

/// A number as the shortest text that reads back as it (1, 0.1, 1e-300).
inline std::string shortest(double value)
{
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

inline std::string join(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }
inline std::string index(const std::string &path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

/// Typed, path-aware access to a parsed document.
class Reader {
public:
    explicit Reader(const SceneLimits &limits) : m_limits(limits) {}

    const SceneLimits &limits() const { return m_limits; }

    void requireObject(const Json &v, const std::string &path) const
    {
        if (!v.is_object())
            throw SceneError(path.empty() ? "(document)" : path, "must be an object, not " + typeName(v));
    }

    /// Refuses keys the format does not know: a typo would otherwise be lost without a word.
    void allowKeys(const Json &object, const std::string &path, std::initializer_list<const char *> keys) const
    {
        const std::set<std::string> allowed(keys.begin(), keys.end());
        for (const auto &item : object.items())
            if (allowed.count(item.key()) == 0)
                throw SceneError(join(path, item.key()), "unknown key");
    }

    const Json *find(const Json &object, const char *key) const
    {
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    const Json &require(const Json &object, const char *key, const std::string &path) const
    {
        const Json *v = find(object, key);
        if (v == nullptr)
            throw SceneError(join(path, key), "is missing");
        return *v;
    }

    double number(const Json &v, const std::string &path) const
    {
        if (!v.is_number())
            throw SceneError(path, "must be a number, not " + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d))
            throw SceneError(path, "must be a finite number");
        return d;
    }

    double positive(const Json &v, const std::string &path) const
    {
        const double d = v.is_number() ? v.get<double>() : NAN;
        if (!v.is_number() || !(d > 0) || !std::isfinite(d))
            throw SceneError(path, "must be a positive number");
        return d;
    }

    bool boolean(const Json &v, const std::string &path) const
    {
        if (!v.is_boolean())
            throw SceneError(path, "must be true or false, not " + typeName(v));
        return v.get<bool>();
    }

    std::string string(const Json &v, const std::string &path, std::size_t maxLength) const
    {
        if (!v.is_string())
            throw SceneError(path, "must be a string, not " + typeName(v));
        const std::string s = v.get<std::string>();
        // Characters, not bytes: "é" is one (the parser has checked that the text is UTF-8, so
        // every byte but the continuation bytes 10xxxxxx starts a character).
        const auto characters = std::size_t(std::count_if(
            s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
        if (characters > maxLength)
            throw SceneError(path, "is " + std::to_string(characters) + " characters long (at most " +
                                       std::to_string(maxLength) + ")");
        return s;
    }

    const Json &array(const Json &v, const std::string &path, std::size_t maxCount, const char *what) const
    {
        if (!v.is_array())
            throw SceneError(path, "must be an array, not " + typeName(v));
        if (v.size() > maxCount)
            throw SceneError(path, "has " + std::to_string(v.size()) + " " + what + " (at most " +
                                       std::to_string(maxCount) + ")");
        return v;
    }

    std::vector<double> numbers(const Json &v, const std::string &path, std::size_t maxCount) const
    {
        const Json &a = array(v, path, maxCount, "numbers");
        std::vector<double> out;
        out.reserve(a.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            out.push_back(number(a[i], index(path, i)));
        return out;
    }

    std::array<double, 2> range(const Json &v, const std::string &path) const
    {
        const std::vector<double> r = numbers(v, path, 2);
        if (r.size() != 2)
            throw SceneError(path, "must be [min, max]");
        if (!(r[0] < r[1]))
            throw SceneError(path, "min must be below max");
        return {r[0], r[1]};
    }

    std::map<std::string, double> parameters(const Json &v, const std::string &path) const
    {
        requireObject(v, path);
        if (v.size() > 256)
            throw SceneError(path, "has more than 256 parameters");
        std::map<std::string, double> out;
        for (const auto &item : v.items())
            out[item.key()] = number(item.value(), join(path, item.key()));
        return out;
    }

private:
    SceneLimits m_limits;
};

inline std::vector<std::string> strings(const Reader &r, const Json &v, const std::string &path, std::size_t maxCount)
{
    const Json &a = r.array(v, path, maxCount, "items");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        out.push_back(r.string(a[i], index(path, i), kMaxExpressionLength));
    return out;
}

inline std::array<double, 2> vector2(const Reader &r, const Json &v, const std::string &path)
{
    const std::vector<double> p = r.numbers(v, path, 2);
    if (p.size() != 2)
        throw SceneError(path, "must be a vector [x, y]");
    return {p[0], p[1]};
}

/// A vector of a particle scene of dimension d (2 or 3): in 2-D vector2's, in 3-D three numbers;
/// the components past d are 0.
inline std::array<double, 3> spaceVector(const Reader &r, const Json &v, const std::string &path, int d)
{
    if (d == 2) {
        const std::array<double, 2> p = vector2(r, v, path);
        return {p[0], p[1], 0};
    }
    const std::vector<double> p = r.numbers(v, path, 64); // any length up to 64: the message names 3
    if (p.size() != 3)
        throw SceneError(path, "must be a vector [x, y, z] (the scene's dimension is 3)");
    return {p[0], p[1], p[2]};
}

/// The first d components of a, as a JSON array (a 2-D scene writes its vectors as before).
inline OJson writeSpaceVector(const std::array<double, 3> &a, int d)
{
    OJson j = OJson::array();
    for (int c = 0; c < d; ++c)
        j.push_back(a[std::size_t(c)]);
    return j;
}

/// A field of any kind ("kind": preset, expression, drawn or particles); allowParticles false for
/// the plane field of a field force. field_codec.cpp.
FieldDef readField(const Reader &r, const Json &v, const std::string &path, bool allowParticles = true);
OJson writeField(const FieldDef &field);
OJson writePlaneField(const PlaneFieldDef &field);

/// "kind": "particles": the particles and their effects. particles_codec.cpp.
ParticlesDef readParticles(const Reader &r, const Json &v, const std::string &path);
OJson writeParticles(const ParticlesDef &def);

/// One entry of "integrators". integrator_codec.cpp.
IntegratorDef readIntegrator(const Reader &r, const Json &v, const std::string &path);
OJson writeIntegrator(const IntegratorDef &def);

} // namespace fieldlab::codec
