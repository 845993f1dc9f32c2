// The scene document: bounded parsing, the document's own keys (view, time, show, texts) as
// read/write pairs, and the files. Each definition family has its codec beside it: fields in
// field_codec.cpp, particles in particles_codec.cpp (effects in effects/), integrators in
// integrator_codec.cpp.

#include "scene_codec.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/invariant.h"
#include "fieldlab/output_file.h"
#include "fieldlab/tracer_flow.h"
#include "fieldlab/xpp_file.h"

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

using codec::index;
using codec::join;
using codec::Json;
using codec::OJson;
using codec::Reader;

SceneError::SceneError(const std::string &path, const std::string &message)
    : std::runtime_error(path.empty() ? message : path + ": " + message), m_path(path), m_reason(message)
{
}

namespace {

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

/// "view.3d": {"axes": [i, j, k], "camera": [yaw, pitch, distance], "projection": "perspective" |
/// "orthographic"}, angles in degrees. particles: the scene's particle dimension (0 for a field),
/// whose axes are then the positions' components x, y, z.
View3dDef readView3d(const Reader &r, const Json &v, int dimension, int particles)
{
    const std::string path = "view.3d";
    r.requireObject(v, path);
    r.allowKeys(v, path, {"axes", "camera", "projection"});
    if (particles == 2)
        throw SceneError(path, "needs a 3-D particle scene (\"dimension\": 3): this one is drawn in its plane");
    if (particles == 3)
        dimension = 3; // position components x, y, z
    if (dimension < 3)
        throw SceneError(path, "needs a field of three or more components (this one has " + std::to_string(dimension) + ")");
    View3dDef def;
    if (const Json *axes = r.find(v, "axes")) {
        const std::vector<double> a = r.numbers(*axes, path + ".axes", 3);
        if (a.size() != 3)
            throw SceneError(path + ".axes", "must be three component indices [i, j, k]");
        for (std::size_t k = 0; k < 3; ++k) {
            if (a[k] != std::floor(a[k]) || a[k] < 0 || a[k] >= dimension)
                throw SceneError(index(path + ".axes", k),
                                 "must be a component index from 0 to " + std::to_string(dimension - 1));
            def.axes[k] = int(a[k]);
            for (std::size_t earlier = 0; earlier < k; ++earlier)
                if (def.axes[earlier] == def.axes[k])
                    throw SceneError(index(path + ".axes", k), "repeats component " + std::to_string(def.axes[k]) +
                                                                   ": the three axes must be different");
        }
    }
    if (const Json *camera = r.find(v, "camera")) {
        const std::vector<double> c = r.numbers(*camera, path + ".camera", 3);
        if (c.size() != 3)
            throw SceneError(path + ".camera", "must be [yaw, pitch, distance] (degrees, degrees, half-diagonals)");
        if (auto problem = cameraProblem(c[0], c[1], c[2]))
            throw SceneError(path + ".camera", *problem);
        def.yaw = c[0];
        def.pitch = c[1];
        def.distance = c[2];
    }
    if (const Json *projection = r.find(v, "projection")) {
        const std::string p = r.string(*projection, path + ".projection", 16);
        if (p != "perspective" && p != "orthographic")
            throw SceneError(path + ".projection", "must be 'perspective' or 'orthographic'");
        def.projection = p == "orthographic" ? View3dDef::Projection::Orthographic : View3dDef::Projection::Perspective;
    }
    return def;
}

/// "view": reads into view, whose axes default to what the field's dimension allows; particles:
/// the particle dimension of a particle scene, 0 for a field.
void readView(const Reader &r, const Json &v, int dimension, int particles, ViewDef &view)
{
    r.requireObject(v, "view");
    r.allowKeys(v, "view", {"x", "y", "axes", "log", "aspect", "3d"});
    if (const Json *x = r.find(v, "x"))
        view.x = r.range(*x, "view.x");
    if (const Json *y = r.find(v, "y"))
        view.y = r.range(*y, "view.y");
    if (const Json *axes = r.find(v, "axes")) {
        const std::vector<double> a = r.numbers(*axes, "view.axes", 2);
        if (a.size() != 2)
            throw SceneError("view.axes", "must be two component indices [i, j]");
        for (int k = 0; k < 2; ++k) {
            if (a[std::size_t(k)] != std::floor(a[std::size_t(k)]) || a[std::size_t(k)] < 0 ||
                a[std::size_t(k)] >= dimension)
                throw SceneError(index("view.axes", std::size_t(k)),
                                 "must be a component index from 0 to " + std::to_string(dimension - 1));
            view.axes[std::size_t(k)] = int(a[std::size_t(k)]);
        }
    }
    // A width that overflows a double has no scale to draw or search at (every point maps to the
    // corner): refused here, where the window, render and analyze all read a scene.
    if (!std::isfinite(view.x[1] - view.x[0]))
        throw SceneError("view.x", "is wider than a double holds (max − min overflows): narrow it");
    if (!std::isfinite(view.y[1] - view.y[0]))
        throw SceneError("view.y", "is wider than a double holds (max − min overflows): narrow it");
    if (!std::isfinite(std::hypot(view.x[1] - view.x[0], view.y[1] - view.y[0])))
        throw SceneError("view", "its diagonal overflows a double: narrow view.x or view.y");
    if (const Json *log = r.find(v, "log")) {
        const Json &l = r.array(*log, "view.log", 2, "flags");
        if (l.size() != 2)
            throw SceneError("view.log", "must be two flags [x, y]");
        view.logScale = {r.boolean(l[0], "view.log[0]"), r.boolean(l[1], "view.log[1]")};
        if (view.logScale[0] && view.x[0] <= 0)
            throw SceneError("view.x", "a log axis needs a positive range");
        if (view.logScale[1] && view.y[0] <= 0)
            throw SceneError("view.y", "a log axis needs a positive range");
    }
    if (const Json *aspect = r.find(v, "aspect")) {
        const std::string a = r.string(*aspect, "view.aspect", 16);
        if (a != "equal" && a != "free")
            throw SceneError("view.aspect", "must be 'equal' or 'free'");
        view.aspect = a == "equal" ? ViewAspect::Equal : ViewAspect::Free;
    }
    if (const Json *v3 = r.find(v, "3d"))
        view.view3d = readView3d(r, *v3, dimension, particles);
}

OJson writeView(const ViewDef &view)
{
    OJson j = {{"x", view.x}, {"y", view.y}, {"axes", view.axes}, {"log", view.logScale}};
    // Written only when said, so that a scene without it is written as before.
    if (view.aspect != ViewAspect::Auto)
        j["aspect"] = view.aspect == ViewAspect::Equal ? "equal" : "free";
    if (view.view3d)
        j["3d"] = {{"axes", view.view3d->axes},
                   {"camera", {view.view3d->yaw, view.view3d->pitch, view.view3d->distance}}};
    if (view.view3d && view.view3d->projection)
        j["3d"]["projection"] = view.view3d->orthographic() ? "orthographic" : "perspective";
    return j;
}

/// "frames" of "time", and the keys that go with it: "frame" (uniform) or "first_frame" and
/// "frame_count" (geometric).
void readFrames(const Reader &r, const Json &v, TimeDef &time)
{
    if (const Json *frames = r.find(v, "frames")) {
        const std::string f = r.string(*frames, "time.frames", 16);
        if (f != "uniform" && f != "geometric")
            throw SceneError("time.frames", "must be 'uniform' or 'geometric'");
        time.frames = f == "geometric" ? FrameSpacing::Geometric : FrameSpacing::Uniform;
    }
    if (time.frames == FrameSpacing::Uniform) {
        for (const char *key : {"first_frame", "frame_count"})
            if (r.find(v, key) != nullptr)
                throw SceneError(join("time", key), "only with \"frames\": \"geometric\" (uniform frames take time.frame)");
        if (const Json *frame = r.find(v, "frame"))
            time.frame = r.positive(*frame, "time.frame");
        return;
    }
    if (r.find(v, "frame") != nullptr)
        throw SceneError("time.frame", "not with geometric frames: they take time.first_frame and time.frame_count");
    time.firstFrame = r.positive(r.require(v, "first_frame", "time"), "time.first_frame");
    const Json &count = r.require(v, "frame_count", "time");
    const double n = count.is_number() ? count.get<double>() : NAN;
    if (!(n >= 2 && n <= kMaxGeometricFrames) || n != std::floor(n))
        throw SceneError("time.frame_count", "must be a whole number from 2 to " +
                                                 std::to_string(std::int64_t(kMaxGeometricFrames)));
    time.frameCount = std::int64_t(n);
}

TimeDef readTime(const Reader &r, const Json &v)
{
    TimeDef time;
    r.requireObject(v, "time");
    r.allowKeys(v, "time", {"t0", "t1", "frame", "direction", "frames", "first_frame", "frame_count"});
    if (const Json *t0 = r.find(v, "t0"))
        time.t0 = r.number(*t0, "time.t0");
    if (const Json *t1 = r.find(v, "t1"))
        time.t1 = r.number(*t1, "time.t1");
    readFrames(r, v, time);
    if (const Json *direction = r.find(v, "direction")) {
        const std::string d = r.string(*direction, "time.direction", 16);
        if (d != "one-way" && d != "both" && d != "backward")
            throw SceneError("time.direction", "must be 'one-way', 'both' or 'backward'");
        time.direction = d == "both"       ? TimeDirection::Both
                         : d == "backward" ? TimeDirection::Backward
                                           : TimeDirection::OneWay;
    }
    // Every run the direction makes, checked as integrate() checks it: no command refuses later.
    if (auto problem = validateSceneTime(time))
        throw SceneError(problem->path, problem->reason);
    return time;
}

OJson writeTime(const TimeDef &time)
{
    OJson j = {{"t0", time.t0}, {"t1", time.t1}};
    // Geometric frames only when said, so that a uniform scene is written as before.
    if (time.frames == FrameSpacing::Geometric) {
        j["frames"] = "geometric";
        j["first_frame"] = time.firstFrame;
        j["frame_count"] = time.frameCount;
    } else {
        j["frame"] = time.frame;
    }
    // Written only when it is not the default, so a one-way scene stays readable by older builds.
    if (time.direction == TimeDirection::Both)
        j["direction"] = "both";
    else if (time.direction == TimeDirection::Backward)
        j["direction"] = "backward";
    return j;
}

/// The flags of "show" with their keys, in the file's order. The phase-plane layers (optional)
/// are written only when on, so that older builds still read the scene.
struct ShowFlag {
    const char *key;
    bool ShowDef::*flag;
    bool optional;
};
constexpr ShowFlag kShowFlags[] = {
    {"arrows", &ShowDef::arrows, false},        {"streamlines", &ShowDef::streamlines, false},
    {"exact", &ShowDef::exact, false},          {"steps", &ShowDef::steps, false},
    {"error", &ShowDef::error, false},          {"nullclines", &ShowDef::nullclines, true},
    {"equilibria", &ShowDef::equilibria, true}, {"manifolds", &ShowDef::manifolds, true},
    {"periods", &ShowDef::periods, true},
};

/// "show.flow": {"tracers": N, "method": "rk4" | ["euler", "rk4"], "h": …, "lifetime": …, "seed": …},
/// every key optional (FlowDef's defaults), checked by flowProblem.
FlowDef readFlow(const Reader &r, const Json &v)
{
    const std::string path = "show.flow";
    r.requireObject(v, path);
    r.allowKeys(v, path, {"tracers", "method", "h", "lifetime", "seed"});
    FlowDef flow;
    const auto whole = [&](const char *key, double lo, double hi) -> std::optional<double> {
        const Json *value = r.find(v, key);
        if (value == nullptr)
            return std::nullopt;
        const double d = r.number(*value, join(path, key));
        if (d != std::floor(d) || d < lo || d > hi)
            throw SceneError(join(path, key), "must be a whole number from " + std::to_string(std::int64_t(lo)) + " to " +
                                                  std::to_string(std::int64_t(hi)) + ", not " + value->dump());
        return d;
    };
    if (auto tracers = whole("tracers", 1, kMaxFlowTracers))
        flow.tracers = int(*tracers);
    if (const Json *method = r.find(v, "method")) {
        if (method->is_array()) {
            flow.methods = codec::strings(r, *method, join(path, "method"), kMaxFlowMethods);
            flow.methodList = true;
        } else {
            flow.methods = {r.string(*method, join(path, "method"), 64)};
        }
    }
    if (const Json *h = r.find(v, "h"))
        flow.h = r.positive(*h, join(path, "h"));
    if (const Json *lifetime = r.find(v, "lifetime"))
        flow.lifetime = r.positive(*lifetime, join(path, "lifetime"));
    // Up to 2⁵³: a seed that JSON's doubles keep exactly.
    if (auto seed = whole("seed", 0, 9007199254740992.0))
        flow.seed = std::uint64_t(*seed);
    if (auto problem = flowProblem(flow)) {
        const auto colon = problem->find(':');
        throw SceneError(join(path, problem->substr(0, colon)), problem->substr(colon + 2));
    }
    return flow;
}

OJson writeFlow(const FlowDef &flow)
{
    OJson j = OJson::object();
    j["tracers"] = flow.tracers;
    if (flow.methodList || flow.methods.size() != 1)
        j["method"] = flow.methods;
    else
        j["method"] = flow.methods.front();
    if (flow.h > 0)
        j["h"] = flow.h;
    j["lifetime"] = flow.lifetime;
    j["seed"] = flow.seed;
    return j;
}

void readShow(const Reader &r, const Json &v, ShowDef &show)
{
    r.requireObject(v, "show");
    r.allowKeys(v, "show",
                {"arrows", "streamlines", "exact", "steps", "error", "nullclines", "equilibria", "manifolds", "periods",
                 "flow"});
    for (const ShowFlag &f : kShowFlags)
        if (const Json *value = r.find(v, f.key))
            show.*f.flag = r.boolean(*value, join("show", f.key));
    if (const Json *flow = r.find(v, "flow"))
        show.flow = readFlow(r, *flow);
}

OJson writeShow(const ShowDef &show)
{
    OJson j = OJson::object();
    for (const ShowFlag &f : kShowFlags)
        if (!f.optional || show.*f.flag)
            j[f.key] = show.*f.flag;
    // Written only when on, so that a scene without a flow is written as before.
    if (show.flow)
        j["flow"] = writeFlow(*show.flow);
    return j;
}

/// "marks": each an object {"at": [x, y], "label": text}; the label may be left out.
std::vector<MarkDef> readMarks(const Reader &r, const Json &v)
{
    const Json &list = r.array(v, "marks", kMaxMarks, "marks");
    std::vector<MarkDef> marks;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = index("marks", i);
        if (!list[i].is_object())
            throw SceneError(path, "must be an object {\"at\": [x, y], \"label\": \"…\"}");
        r.allowKeys(list[i], path, {"at", "label"});
        MarkDef mark;
        const std::vector<double> at = r.numbers(r.require(list[i], "at", path), join(path, "at"), 2);
        if (at.size() != 2)
            throw SceneError(join(path, "at"), "must be a point [x, y] of the drawn axes");
        mark.at = {at[0], at[1]};
        if (const Json *label = r.find(list[i], "label"))
            mark.label = r.string(*label, join(path, "label"), kMaxMarkLabel);
        marks.push_back(std::move(mark));
    }
    return marks;
}

OJson writeMarks(const std::vector<MarkDef> &marks)
{
    OJson list = OJson::array();
    for (const MarkDef &mark : marks) {
        OJson j = {{"at", mark.at}};
        if (!mark.label.empty())
            j["label"] = mark.label;
        list.push_back(std::move(j));
    }
    return list;
}

} // namespace

Scene parseScene(const std::string &text, const SceneLimits &limits)
{
    const Json doc = parseBounded(text, limits);
    const Reader r(limits);
    r.requireObject(doc, "");
    r.allowKeys(doc, "", {"fieldlab", "title", "description", "what_to_do", "what_to_look_for", "field", "view", "seeds",
                        "time", "integrators", "show", "marks", "invariant"});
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

    scene.field = codec::readField(r, r.require(doc, "field", ""), "field");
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
    if (const Json *view = r.find(doc, "view"))
        readView(r, *view, dimension,
                 std::holds_alternative<ParticlesDef>(scene.field) ? std::get<ParticlesDef>(scene.field).dimension : 0,
                 scene.view);
    if (auto problem = aspectProblem(scene, scene.view.aspect))
        throw SceneError("view.aspect", *problem);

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

    if (const Json *time = r.find(doc, "time"))
        scene.time = readTime(r, *time);

    if (const Json *integrators = r.find(doc, "integrators")) {
        const Json &list = r.array(*integrators, "integrators", limits.integrators, "integrators");
        for (std::size_t i = 0; i < list.size(); ++i) {
            scene.integrators.push_back(codec::readIntegrator(r, list[i], index("integrators", i)));
        }
    }

    if (const Json *show = r.find(doc, "show"))
        readShow(r, *show, scene.show);
    if (scene.show.flow && dimension != 2)
        throw SceneError("show.flow", "needs a plane field of 2 components (this field has " + std::to_string(dimension) +
                                          "): the tracers move in the drawn plane");
    if (const Json *marks = r.find(doc, "marks"))
        scene.marks = readMarks(r, *marks);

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
    doc["field"] = codec::writeField(scene.field);
    doc["view"] = writeView(scene.view);
    doc["seeds"] = scene.seeds;
    doc["time"] = writeTime(scene.time);
    nlohmann::ordered_json integrators = nlohmann::ordered_json::array();
    for (const IntegratorDef &def : scene.integrators)
        integrators.push_back(codec::writeIntegrator(def));
    doc["integrators"] = std::move(integrators);
    doc["show"] = writeShow(scene.show);
    // Written only when there are some, so that a scene without them is written as before.
    if (!scene.marks.empty())
        doc["marks"] = writeMarks(scene.marks);
    if (!scene.invariant.empty())
        doc["invariant"] = scene.invariant;
    return doc.dump(2) + "\n";
}

std::string readInputFile(const std::string &fileName, std::size_t maxBytes)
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
    if (!ec && size > maxBytes)
        throw SceneError("", "'" + fileName + "' is " + std::to_string(size) + " bytes (at most " +
                                 std::to_string(maxBytes) + ")");
    std::ifstream in(fileName, std::ios::binary);
    if (!in)
        throw SceneError("", "cannot read '" + fileName + "': permission denied or unreadable");
    std::string text;
    text.resize(maxBytes + 1);
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad())
        throw SceneError("", "cannot read '" + fileName + "'");
    return text;
}

Scene loadSceneFile(const std::string &fileName, const SceneLimits &limits, std::vector<std::string> *notes)
{
    if (isXppFileName(fileName)) {
        // The caller's bounds, as for a JSON scene: its file size (refused with the same message,
        // readInputFile's) and what the scene may hold.
        XppLimits xppLimits;
        xppLimits.fileBytes = limits.fileBytes;
        xppLimits.scene = limits;
        try {
            XppImport imported = loadXppFile(fileName, xppLimits);
            if (notes != nullptr)
                notes->insert(notes->end(), imported.notes.begin(), imported.notes.end());
            return std::move(imported.scene);
        } catch (const XppError &e) {
            throw SceneError("", e.what());
        }
    }
    return parseScene(readInputFile(fileName, limits.fileBytes), limits);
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
