#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/integrator.h"
#include "fieldlab/invariant.h"
#include "fieldlab/methods.h"
#include "fieldlab/output_file.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/scene_solver.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <set>
#include <sstream>
#include <system_error>

namespace fieldlab {

using Json = nlohmann::json;
using OJson = nlohmann::ordered_json; // keys in the documented order when saving

SceneError::SceneError(const std::string &path, const std::string &message)
    : std::runtime_error(path.empty() ? message : path + ": " + message), m_path(path), m_reason(message)
{
}

namespace {

std::string typeName(const Json &v)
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

std::string join(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string &path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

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

std::vector<std::string> strings(const Reader &r, const Json &v, const std::string &path, std::size_t maxCount)
{
    const Json &a = r.array(v, path, maxCount, "items");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        out.push_back(r.string(a[i], index(path, i), kMaxExpressionLength));
    return out;
}

ParticlesDef readParticles(const Reader &r, const Json &v, const std::string &path);

FieldDef readField(const Reader &r, const Json &v, const std::string &path, bool allowParticles = true)
{
    r.requireObject(v, path);
    const std::string kind = r.string(r.require(v, "kind", path), join(path, "kind"), 32);
    if (kind == "preset") {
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
    if (kind == "expression") {
        r.allowKeys(v, path, {"kind", "variables", "rhs", "parameters", "exact"});
        ExpressionDef def;
        const std::size_t maxDim = r.limits().dimension;
        def.variables = r.find(v, "variables") ? strings(r, v["variables"], join(path, "variables"), maxDim)
                                               : std::vector<std::string>{"x", "y"};
        def.rhs = strings(r, r.require(v, "rhs", path), join(path, "rhs"), maxDim);
        if (const Json *p = r.find(v, "parameters"))
            def.parameters = r.parameters(*p, join(path, "parameters"));
        if (const Json *e = r.find(v, "exact"))
            def.exact = strings(r, *e, join(path, "exact"), maxDim);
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
    if (kind == "drawn") {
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
    if (kind == "particles") {
        if (!allowParticles)
            throw SceneError(join(path, "kind"), "a field force takes a plane field, not particles");
        r.allowKeys(v, path, {"kind", "particles", "effects"});
        return readParticles(r, v, path);
    }
    throw SceneError(join(path, "kind"), "unknown field kind '" + kind + "' (preset, expression, drawn or particles)");
}

std::array<double, 2> vector2(const Reader &r, const Json &v, const std::string &path)
{
    const std::vector<double> p = r.numbers(v, path, 2);
    if (p.size() != 2)
        throw SceneError(path, "must be a vector [x, y]");
    return {p[0], p[1]};
}

EffectDef readEffect(const Reader &r, const Json &v, const std::string &path, int particleCount)
{
    r.requireObject(v, path);
    const std::string type = r.string(r.require(v, "type", path), join(path, "type"), 32);
    if (type == "gravity") {
        r.allowKeys(v, path, {"type", "g"});
        GravityDef g;
        if (const Json *a = r.find(v, "g"))
            g.g = vector2(r, *a, join(path, "g"));
        return g;
    }
    if (type == "drag") {
        r.allowKeys(v, path, {"type", "k"});
        DragDef d;
        if (const Json *k = r.find(v, "k")) {
            d.k = r.number(*k, join(path, "k"));
            if (d.k < 0)
                throw SceneError(join(path, "k"), "must not be negative");
        }
        return d;
    }
    if (type == "spring") {
        r.allowKeys(v, path, {"type", "a", "b", "k", "rest", "damping"});
        SpringDef s;
        auto particle = [&](const char *key) {
            const double i = r.number(r.require(v, key, path), join(path, key));
            if (i != std::floor(i) || i < 0 || i >= particleCount)
                throw SceneError(join(path, key), "must be a particle index from 0 to " + std::to_string(particleCount - 1));
            return int(i);
        };
        s.a = particle("a");
        s.b = particle("b");
        if (s.a == s.b)
            throw SceneError(join(path, "b"), "a spring joins two different particles");
        if (const Json *k = r.find(v, "k"))
            s.k = r.positive(*k, join(path, "k"));
        if (const Json *rest = r.find(v, "rest")) {
            s.rest = r.number(*rest, join(path, "rest"));
            if (s.rest < 0)
                throw SceneError(join(path, "rest"), "must not be negative");
        }
        if (const Json *c = r.find(v, "damping")) {
            s.damping = r.number(*c, join(path, "damping"));
            if (s.damping < 0)
                throw SceneError(join(path, "damping"), "must not be negative");
        }
        return s;
    }
    if (type == "field-force") {
        r.allowKeys(v, path, {"type", "field", "scale"});
        FieldForceDef f;
        const FieldDef field = readField(r, r.require(v, "field", path), join(path, "field"), false);
        std::visit(
            [&f](const auto &def) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(def)>, ParticlesDef>)
                    f.field = def;
            },
            field);
        if (fieldDimension(field) != 2)
            throw SceneError(join(path, "field"), "must be a 2-D field");
        if (const Json *scale = r.find(v, "scale"))
            f.scale = r.number(*scale, join(path, "scale"));
        return f;
    }
    if (type == "ground") {
        r.allowKeys(v, path, {"type", "y", "restitution"});
        GroundDef g;
        if (const Json *y = r.find(v, "y"))
            g.y = r.number(*y, join(path, "y"));
        if (const Json *e = r.find(v, "restitution")) {
            g.restitution = r.number(*e, join(path, "restitution"));
            if (g.restitution < 0 || g.restitution > 1)
                throw SceneError(join(path, "restitution"), "must be between 0 and 1");
        }
        return g;
    }
    throw SceneError(join(path, "type"), "unknown effect '" + type + "' (gravity, drag, spring, field-force or ground)");
}

ParticlesDef readParticles(const Reader &r, const Json &v, const std::string &path)
{
    ParticlesDef def;
    const std::string listPath = join(path, "particles");
    const Json &list = r.array(r.require(v, "particles", path), listPath, r.limits().particles, "particles");
    if (list.empty())
        throw SceneError(listPath, "needs at least one particle");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string pp = index(listPath, i);
        r.requireObject(list[i], pp);
        r.allowKeys(list[i], pp, {"x", "v", "mass", "fixed"});
        ParticleDef p;
        p.x = vector2(r, r.require(list[i], "x", pp), join(pp, "x"));
        if (const Json *vel = r.find(list[i], "v"))
            p.v = vector2(r, *vel, join(pp, "v"));
        if (const Json *mass = r.find(list[i], "mass"))
            p.mass = r.positive(*mass, join(pp, "mass"));
        if (const Json *fixed = r.find(list[i], "fixed"))
            p.fixed = r.boolean(*fixed, join(pp, "fixed"));
        def.particles.push_back(p);
    }
    if (const Json *effects = r.find(v, "effects")) {
        const std::string ep = join(path, "effects");
        const Json &items = r.array(*effects, ep, r.limits().effects, "effects");
        for (std::size_t i = 0; i < items.size(); ++i)
            def.effects.push_back(readEffect(r, items[i], index(ep, i), int(def.particles.size())));
    }
    // A ground is one-sided: a scene that puts a free particle below one is refused, not resolved.
    if (const auto below = firstBelowGround(def, [&def](int i) { return def.particles[std::size_t(i)].x[1]; }))
        throw SceneError(index(listPath, std::size_t(below->particle)), below->reason);
    return def;
}

IntegratorDef readIntegrator(const Reader &r, const Json &v, const std::string &path)
{
    r.requireObject(v, path);
    r.allowKeys(v, path, {"method", "h", "adaptive", "norm", "tol", "atol", "rtol", "hmin", "hmax", "newton",
                          "max_steps", "color", "enabled", "expect"});
    IntegratorDef def;
    SolverDef &s = def.solver;
    s.method = r.string(r.require(v, "method", path), join(path, "method"), 64);
    const MethodInfo *info = findMethod(s.method);
    if (info == nullptr)
        throw SceneError(join(path, "method"), "unknown method '" + s.method + "'");
    const Json *h = r.find(v, "h");
    const Json *tol = r.find(v, "tol"), *atol = r.find(v, "atol"), *rtol = r.find(v, "rtol");
    // One rule with the CLI and the window (adaptiveByDefault): files written by the window always
    // say "adaptive", so only hand-written ones take the default.
    StepSettings given;
    if (const Json *a = r.find(v, "adaptive"))
        given.adaptive = r.boolean(*a, join(path, "adaptive"));
    given.step = h != nullptr;
    given.tolerance = tol != nullptr || atol != nullptr || rtol != nullptr;
    const StepChoice choice = chooseStepControl(*info, given);
    if (choice.problem != StepProblem::None) {
        static const StepSettingNames names{R"("h")", R"("adaptive": true)", R"("adaptive": false)"};
        const std::string where = choice.problem == StepProblem::NoFixedMode            ? join(path, "adaptive")
                                  : choice.problem == StepProblem::ToleranceWithoutStep ? path
                                                                                        : join(path, "h");
        throw SceneError(where, stepProblemText(choice.problem, s.method, names));
    }
    s.adaptive = choice.adaptive;
    if (h != nullptr)
        s.h = s.adaptive && h->is_number() && h->get<double>() == 0 ? 0.0 : r.positive(*h, join(path, "h"));
    else
        s.h = 0;
    if (tol)
        s.tolerance.tol = r.positive(*tol, join(path, "tol"));
    if (atol) {
        s.tolerance.atol = r.number(*atol, join(path, "atol"));
        if (s.tolerance.atol < 0)
            throw SceneError(join(path, "atol"), "must not be negative");
    }
    if (rtol) {
        s.tolerance.rtol = r.number(*rtol, join(path, "rtol"));
        if (s.tolerance.rtol < 0)
            throw SceneError(join(path, "rtol"), "must not be negative");
    }
    s.tolerance.mode = (tol && !atol && !rtol) ? ToleranceMode::Absolute : ToleranceMode::Mixed;
    if (const Json *norm = r.find(v, "norm")) {
        const std::string n = r.string(*norm, join(path, "norm"), 16);
        if (n == "absolute")
            s.tolerance.mode = ToleranceMode::Absolute;
        else if (n == "mixed")
            s.tolerance.mode = ToleranceMode::Mixed;
        else
            throw SceneError(join(path, "norm"), "must be 'absolute' or 'mixed'");
    }
    if (s.tolerance.mode == ToleranceMode::Mixed && s.tolerance.atol == 0 && s.tolerance.rtol == 0)
        throw SceneError(join(path, "atol"), "atol and rtol cannot both be zero");
    if (const Json *hmin = r.find(v, "hmin"))
        s.hmin = r.positive(*hmin, join(path, "hmin"));
    if (const Json *hmax = r.find(v, "hmax"))
        s.hmax = r.positive(*hmax, join(path, "hmax"));
    if (s.hmin > s.hmax)
        throw SceneError(join(path, "hmin"), "must not exceed hmax");
    if (const Json *newton = r.find(v, "newton")) {
        const std::string n = r.string(*newton, join(path, "newton"), 16);
        if (!parseNewtonMode(n, s.newton.mode))
            throw SceneError(join(path, "newton"), "must be 'full' or 'linearized'");
    }
    if (const Json *maxSteps = r.find(v, "max_steps")) {
        const double m = r.positive(*maxSteps, join(path, "max_steps"));
        if (m != std::floor(m) || m > 1e9)
            throw SceneError(join(path, "max_steps"), "must be a whole number up to 1e9");
        s.maxSteps = std::int64_t(m);
    }
    if (const Json *color = r.find(v, "color")) {
        def.color = r.string(*color, join(path, "color"), 16);
        const bool valid = def.color.size() == 7 && def.color[0] == '#' &&
                           def.color.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
        if (!valid)
            throw SceneError(join(path, "color"), "must be a colour '#rrggbb'");
    }
    if (const Json *enabled = r.find(v, "enabled"))
        def.enabled = r.boolean(*enabled, join(path, "enabled"));
    if (const Json *expect = r.find(v, "expect")) {
        def.expect = r.string(*expect, join(path, "expect"), 32);
        bool known = false;
        for (RunStatus status : {RunStatus::Ok, RunStatus::NonFinite, RunStatus::StepUnderflow, RunStatus::MaxSteps,
                                 RunStatus::NewtonFailure, RunStatus::SingularMatrix})
            known |= def.expect == runStatusName(status);
        if (!known)
            throw SceneError(join(path, "expect"), "unknown run status '" + def.expect + "'");
    }
    if (auto problem = validateSolverDef(s)) {
        // "rtol: …" names a key of this integrator: integrators[i].rtol.
        const auto colon = problem->find(": ");
        const std::string key = problem->substr(0, colon);
        if (colon != std::string::npos && !key.empty() && key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos)
            throw SceneError(join(path, key), problem->substr(colon + 2));
        throw SceneError(path, *problem);
    }
    return def;
}

/// Stops the parser as soon as the nesting is deeper than the limit (deep nesting is an attack).
struct TooDeep {
};

/// Stops the parser at a key given twice in one object (JSON would keep the last silently).
struct DuplicateKey {
    std::string path;
};

/// Where the parser is, for the path of a duplicate key: one frame per open object or array.
class ParsePosition {
public:
    void open(bool array) { m_frames.push_back({array, 0, {}, {}}); }
    void close()
    {
        m_frames.pop_back();
        elementDone();
    }
    void elementDone()
    {
        if (!m_frames.empty() && m_frames.back().array)
            ++m_frames.back().index;
    }
    void key(const std::string &name)
    {
        Frame &f = m_frames.back();
        f.key = name;
        if (!f.keys.insert(name).second)
            throw DuplicateKey{path()};
    }

private:
    std::string path() const
    {
        std::string p;
        for (const Frame &f : m_frames) {
            if (f.array)
                p += "[" + std::to_string(f.index) + "]";
            else
                p += (p.empty() ? "" : ".") + f.key;
        }
        return p;
    }
    struct Frame {
        bool array;
        std::size_t index;
        std::string key;
        std::set<std::string> keys;
    };
    std::vector<Frame> m_frames;
};

Json parseBounded(const std::string &text, const SceneLimits &limits)
{
    if (text.size() > limits.fileBytes)
        throw SceneError("", "the file is " + std::to_string(text.size()) + " bytes (at most " +
                                 std::to_string(limits.fileBytes) + ")");
    const auto depthLimit = int(limits.nesting);
    ParsePosition position;
    try {
        return Json::parse(text, [depthLimit, &position](int depth, Json::parse_event_t event, Json &parsed) {
            // An array or object that starts at depth d is level d + 1 (the document is level 1):
            // checked when it opens, so that an empty one counts too.
            const bool opens = event == Json::parse_event_t::array_start || event == Json::parse_event_t::object_start;
            if (depth > depthLimit || (opens && depth >= depthLimit))
                throw TooDeep{};
            switch (event) {
            case Json::parse_event_t::object_start: position.open(false); break;
            case Json::parse_event_t::array_start: position.open(true); break;
            case Json::parse_event_t::object_end:
            case Json::parse_event_t::array_end: position.close(); break;
            case Json::parse_event_t::key: position.key(parsed.get<std::string>()); break;
            case Json::parse_event_t::value: position.elementDone(); break;
            }
            return true;
        });
    } catch (const TooDeep &) {
        throw SceneError("", "nesting deeper than " + std::to_string(limits.nesting) + " levels");
    } catch (const DuplicateKey &e) {
        throw SceneError(e.path, "is given twice: a key may appear once in an object");
    } catch (const Json::parse_error &e) {
        // Line and column of the byte where parsing stopped.
        const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < at; ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        std::string what = e.what();
        const std::size_t cut = what.find("syntax error");
        what = cut == std::string::npos ? "syntax error" : what.substr(cut);
        throw SceneError("", "not valid JSON, line " + std::to_string(line) + ", column " + std::to_string(column) +
                                 ": " + what);
    } catch (const Json::exception &e) {
        // Refused without a position: a number beyond the range of a double ("1e999").
        std::string what = e.what();
        const std::size_t cut = what.find("] ");
        throw SceneError("", "not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
    }
}

} // namespace

Scene parseScene(const std::string &text, const SceneLimits &limits)
{
    const Json doc = parseBounded(text, limits);
    const Reader r(limits);
    r.requireObject(doc, "");
    r.allowKeys(doc, "", {"fieldlab", "title", "description", "what_to_do", "what_to_look_for", "field", "view", "seeds",
                        "time", "integrators", "show", "invariant"});
    const Json *version = r.find(doc, "fieldlab");
    if (version == nullptr)
        throw SceneError("fieldlab", "is missing: not a FieldLab scene (expected \"fieldlab\": 1)");
    if (!version->is_number_integer())
        throw SceneError("fieldlab", "must be the format version, a whole number");
    if (*version != kSceneFormatVersion) // as written: 18446744073709551615 is not -1
        throw SceneError("fieldlab", "format version " + version->dump() +
                                         " is not supported (this FieldLab reads version " +
                                         std::to_string(kSceneFormatVersion) + ")");

    Scene scene;
    scene.title = r.find(doc, "title") ? r.string(doc["title"], "title", limits.textLength) : "Untitled";
    if (const Json *d = r.find(doc, "description"))
        scene.description = r.string(*d, "description", limits.textLength);
    if (const Json *d = r.find(doc, "what_to_do"))
        scene.whatToDo = r.string(*d, "what_to_do", limits.textLength);
    if (const Json *d = r.find(doc, "what_to_look_for"))
        scene.whatToLookFor = r.string(*d, "what_to_look_for", limits.textLength);

    scene.field = readField(r, r.require(doc, "field", ""), "field");
    int dimension = 0;
    try {
        dimension = fieldDimension(scene.field);
    } catch (const std::bad_alloc &) {
        throw; // not a fault of the input: the command reports it (cli.cpp)
    } catch (const std::exception &e) {
        throw SceneError("field", e.what());
    }

    // The default axes [0, 1] name a component a 1-D field does not have (the renderer read past
    // the end of each state, and the scene was written back with axes a reload refuses): x against
    // itself there, the only axes such a file may give.
    scene.view.axes = {0, std::max(0, std::min(1, dimension - 1))};
    if (const Json *view = r.find(doc, "view")) {
        r.requireObject(*view, "view");
        r.allowKeys(*view, "view", {"x", "y", "axes", "log"});
        if (const Json *x = r.find(*view, "x"))
            scene.view.x = r.range(*x, "view.x");
        if (const Json *y = r.find(*view, "y"))
            scene.view.y = r.range(*y, "view.y");
        if (const Json *axes = r.find(*view, "axes")) {
            const std::vector<double> a = r.numbers(*axes, "view.axes", 2);
            if (a.size() != 2)
                throw SceneError("view.axes", "must be two component indices [i, j]");
            for (int k = 0; k < 2; ++k) {
                if (a[std::size_t(k)] != std::floor(a[std::size_t(k)]) || a[std::size_t(k)] < 0 ||
                    a[std::size_t(k)] >= dimension)
                    throw SceneError(index("view.axes", std::size_t(k)),
                                     "must be a component index from 0 to " + std::to_string(dimension - 1));
                scene.view.axes[std::size_t(k)] = int(a[std::size_t(k)]);
            }
        }
        if (const Json *log = r.find(*view, "log")) {
            const Json &l = r.array(*log, "view.log", 2, "flags");
            if (l.size() != 2)
                throw SceneError("view.log", "must be two flags [x, y]");
            scene.view.logScale = {r.boolean(l[0], "view.log[0]"), r.boolean(l[1], "view.log[1]")};
            if (scene.view.logScale[0] && scene.view.x[0] <= 0)
                throw SceneError("view.x", "a log axis needs a positive range");
            if (scene.view.logScale[1] && scene.view.y[0] <= 0)
                throw SceneError("view.y", "a log axis needs a positive range");
        }
    }

    const bool particleScene = std::holds_alternative<ParticlesDef>(scene.field);
    if (const Json *seeds = r.find(doc, "seeds"); seeds != nullptr && particleScene) {
        if (!seeds->is_array() || !seeds->empty())
            throw SceneError("seeds", "a particle scene takes its initial state from its particles: leave seeds empty");
    } else if (seeds != nullptr) {
        const Json &list = r.array(*seeds, "seeds", limits.seeds, "seeds");
        for (std::size_t i = 0; i < list.size(); ++i) {
            std::vector<double> seed = r.numbers(list[i], index("seeds", i), limits.dimension);
            if (int(seed.size()) != dimension)
                throw SceneError(index("seeds", i), "has " + std::to_string(seed.size()) +
                                                        " components, the field has " + std::to_string(dimension));
            scene.seeds.push_back(std::move(seed));
        }
    }

    if (const Json *time = r.find(doc, "time")) {
        r.requireObject(*time, "time");
        r.allowKeys(*time, "time", {"t0", "t1", "frame", "direction"});
        if (const Json *t0 = r.find(*time, "t0"))
            scene.time.t0 = r.number(*t0, "time.t0");
        if (const Json *t1 = r.find(*time, "t1"))
            scene.time.t1 = r.number(*t1, "time.t1");
        if (const Json *frame = r.find(*time, "frame"))
            scene.time.frame = r.positive(*frame, "time.frame");
        if (const Json *direction = r.find(*time, "direction")) {
            const std::string d = r.string(*direction, "time.direction", 16);
            if (d != "one-way" && d != "both" && d != "backward")
                throw SceneError("time.direction", "must be 'one-way', 'both' or 'backward'");
            scene.time.direction = d == "both"       ? TimeDirection::Both
                                   : d == "backward" ? TimeDirection::Backward
                                                     : TimeDirection::OneWay;
        }
        // Every run the direction makes, checked as integrate() checks it: no command refuses later.
        if (auto problem = validateSceneTime(scene.time))
            throw SceneError(problem->path, problem->reason);
    }

    if (const Json *integrators = r.find(doc, "integrators")) {
        const Json &list = r.array(*integrators, "integrators", limits.integrators, "integrators");
        for (std::size_t i = 0; i < list.size(); ++i) {
            IntegratorDef def = readIntegrator(r, list[i], index("integrators", i));
            if (!r.find(list[i], "color"))
                def.color = integratorPalette()[i % integratorPalette().size()];
            scene.integrators.push_back(std::move(def));
        }
    }

    if (const Json *show = r.find(doc, "show")) {
        r.requireObject(*show, "show");
        r.allowKeys(*show, "show",
                    {"arrows", "streamlines", "exact", "steps", "error", "nullclines", "equilibria", "manifolds", "periods"});
        auto flag = [&](const char *key, bool &target) {
            if (const Json *v = r.find(*show, key))
                target = r.boolean(*v, join("show", key));
        };
        flag("arrows", scene.show.arrows);
        flag("streamlines", scene.show.streamlines);
        flag("exact", scene.show.exact);
        flag("steps", scene.show.steps);
        flag("error", scene.show.error);
        flag("nullclines", scene.show.nullclines);
        flag("equilibria", scene.show.equilibria);
        flag("manifolds", scene.show.manifolds);
        flag("periods", scene.show.periods);
    }

    if (const Json *invariant = r.find(doc, "invariant")) {
        scene.invariant = r.string(*invariant, "invariant", kMaxExpressionLength);
        try {
            sceneInvariant(scene);
        } catch (const ExpressionError &e) {
            throw SceneError("invariant", e.position() >= 0 ? e.reason() + " at " + std::to_string(e.position())
                                                            : e.reason());
        } catch (const std::invalid_argument &e) {
            throw SceneError("invariant", e.what());
        }
    }
    // Each limit alone is not enough: 100 seeds × 32 integrators × 1e6 frames are each allowed.
    if (auto problem = checkKeptNumbers(scene))
        throw SceneError("", *problem);
    return scene;
}

namespace {

OJson planeFieldJson(const PlaneFieldDef &field)
{
    return std::visit(
        [](const auto &def) -> OJson {
            using T = std::decay_t<decltype(def)>;
            OJson j = OJson::object();
            if constexpr (std::is_same_v<T, PresetFieldDef>) {
                j["kind"] = "preset";
                j["name"] = def.name;
                j["parameters"] = OJson(def.parameters);
            } else if constexpr (std::is_same_v<T, ExpressionDef>) {
                j["kind"] = "expression";
                j["variables"] = def.variables;
                j["rhs"] = def.rhs;
                j["parameters"] = OJson(def.parameters);
                if (!def.exact.empty())
                    j["exact"] = def.exact;
            } else {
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
            return j;
        },
        field);
}

OJson effectJson(const EffectDef &effect)
{
    OJson j = OJson::object();
    j["type"] = effectTypeName(effect);
    if (const auto *g = std::get_if<GravityDef>(&effect)) {
        j["g"] = g->g;
    } else if (const auto *d = std::get_if<DragDef>(&effect)) {
        j["k"] = d->k;
    } else if (const auto *s = std::get_if<SpringDef>(&effect)) {
        j["a"] = s->a;
        j["b"] = s->b;
        j["k"] = s->k;
        j["rest"] = s->rest;
        j["damping"] = s->damping;
    } else if (const auto *f = std::get_if<FieldForceDef>(&effect)) {
        j["field"] = planeFieldJson(f->field);
        j["scale"] = f->scale;
    } else if (const auto *ground = std::get_if<GroundDef>(&effect)) {
        j["y"] = ground->y;
        j["restitution"] = ground->restitution;
    }
    return j;
}

OJson fieldJson(const FieldDef &field)
{
    if (const auto *particles = std::get_if<ParticlesDef>(&field)) {
        OJson j = OJson::object();
        j["kind"] = "particles";
        OJson list = OJson::array();
        for (const ParticleDef &p : particles->particles)
            list.push_back(OJson{{"x", p.x}, {"v", p.v}, {"mass", p.mass}, {"fixed", p.fixed}});
        j["particles"] = std::move(list);
        OJson effects = OJson::array();
        for (const EffectDef &e : particles->effects)
            effects.push_back(effectJson(e));
        j["effects"] = std::move(effects);
        return j;
    }
    return std::visit(
        [](const auto &def) -> OJson {
            if constexpr (std::is_same_v<std::decay_t<decltype(def)>, ParticlesDef>)
                return {};
            else
                return planeFieldJson(def);
        },
        field);
}

OJson integratorJson(const IntegratorDef &def)
{
    const SolverDef &s = def.solver;
    OJson j = OJson::object();
    j["method"] = s.method;
    j["h"] = s.h;
    j["adaptive"] = s.adaptive;
    j["norm"] = s.tolerance.mode == ToleranceMode::Absolute ? "absolute" : "mixed";
    j["tol"] = s.tolerance.tol;
    j["atol"] = s.tolerance.atol;
    j["rtol"] = s.tolerance.rtol;
    j["hmin"] = s.hmin;
    if (std::isfinite(s.hmax))
        j["hmax"] = s.hmax;
    j["newton"] = newtonModeName(s.newton.mode);
    j["max_steps"] = s.maxSteps;
    j["color"] = def.color;
    j["enabled"] = def.enabled;
    j["expect"] = def.expect;
    return j;
}

} // namespace

std::string serializeScene(const Scene &scene)
{
    nlohmann::ordered_json doc;
    doc["fieldlab"] = kSceneFormatVersion;
    doc["title"] = scene.title;
    doc["description"] = scene.description;
    // The lesson texts are written only when set, so a scene without them stays readable by
    // builds that do not know the keys.
    if (!scene.whatToDo.empty())
        doc["what_to_do"] = scene.whatToDo;
    if (!scene.whatToLookFor.empty())
        doc["what_to_look_for"] = scene.whatToLookFor;
    doc["field"] = fieldJson(scene.field);
    doc["view"] = {{"x", scene.view.x}, {"y", scene.view.y}, {"axes", scene.view.axes},
                   {"log", scene.view.logScale}};
    doc["seeds"] = scene.seeds;
    doc["time"] = {{"t0", scene.time.t0}, {"t1", scene.time.t1}, {"frame", scene.time.frame}};
    // Written only when it is not the default, so a one-way scene stays readable by older builds.
    if (scene.time.direction == TimeDirection::Both)
        doc["time"]["direction"] = "both";
    else if (scene.time.direction == TimeDirection::Backward)
        doc["time"]["direction"] = "backward";
    nlohmann::ordered_json integrators = nlohmann::ordered_json::array();
    for (const IntegratorDef &def : scene.integrators)
        integrators.push_back(integratorJson(def));
    doc["integrators"] = std::move(integrators);
    doc["show"] = {{"arrows", scene.show.arrows}, {"streamlines", scene.show.streamlines},
                   {"exact", scene.show.exact}, {"steps", scene.show.steps}, {"error", scene.show.error}};
    // The phase-plane layers are written only when on, so older builds still read the scene.
    for (const auto &[key, on] : {std::pair{"nullclines", scene.show.nullclines}, std::pair{"equilibria", scene.show.equilibria},
                                  std::pair{"manifolds", scene.show.manifolds}, std::pair{"periods", scene.show.periods}})
        if (on)
            doc["show"][key] = true;
    if (!scene.invariant.empty())
        doc["invariant"] = scene.invariant;
    return doc.dump(2) + "\n";
}

Scene loadSceneFile(const std::string &fileName, const SceneLimits &limits)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(fileName, ec);
    if (ec && ec.value() != ENOENT)
        throw SceneError("", "cannot open '" + fileName + "': " + describeFileError(ec.value()));
    if (ec || !fs::exists(status))
        throw SceneError("", "cannot open '" + fileName + "': no such file");
    if (fs::is_directory(status))
        throw SceneError("", "cannot open '" + fileName + "': it is a directory");
    if (!fs::is_regular_file(status))
        throw SceneError("", "cannot open '" + fileName + "': not a regular file");
    const auto size = fs::file_size(fileName, ec);
    if (!ec && size > limits.fileBytes)
        throw SceneError("", "'" + fileName + "' is " + std::to_string(size) + " bytes (at most " +
                                 std::to_string(limits.fileBytes) + ")");
    std::ifstream in(fileName, std::ios::binary);
    if (!in)
        throw SceneError("", "cannot read '" + fileName + "': permission denied or unreadable");
    std::string text;
    text.resize(limits.fileBytes + 1);
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad())
        throw SceneError("", "cannot read '" + fileName + "'");
    return parseScene(text, limits);
}

void saveSceneFile(const std::string &fileName, const Scene &scene)
{
    namespace fs = std::filesystem;
    const std::string text = serializeScene(scene);
    const fs::path target(fileName);
    fs::path temporary = target;
    temporary += ".saving~";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            throw SceneError("", "cannot write '" + temporary.string() + "': the folder is missing or read-only");
        out.write(text.data(), std::streamsize(text.size()));
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw SceneError("", "cannot write '" + fileName + "': the disk may be full");
        }
    }
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw SceneError("", "cannot replace '" + fileName + "': " + ec.message());
    }
}

} // namespace fieldlab
