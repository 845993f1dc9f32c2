// Writing a scene as an XPPAUT .ode file: the equations, parameters, first seed, invariant and
// first integrator in XPPAUT's words; everything else in one `# fieldlab-scene:` comment, which
// XPPAUT skips and importXpp reads back, so that scene → .ode → scene is exact.

#include "scene_codec.h"
#include "xpp_expression.h"

#include "fieldlab/xpp_file.h"

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

namespace fieldlab {

namespace xpp {
namespace {

using codec::Json;

/// FieldLab's methods that are XPPAUT's: the reverse of the import's table, each reading back as
/// itself (rodas4 as XPPAUT's stiff Rosenbrock, bdf as its Gear); the others, radau5 among them,
/// go to the scene comment.
const char *xppMethod(const std::string &method, bool adaptive)
{
    if (method == "rk4")
        return adaptive ? "qualrk" : "rungekutta";
    static const std::map<std::string, const char *> names = {
        {"euler", "euler"}, {"trapezoid", "modeuler"}, {"abm4", "adams"},  {"implicit-euler", "backeul"},
        {"dopri5", "5dp"},  {"dop853", "83dp"},         {"rodas4", "stiff"},   {"bdf", "gear"},
        {"rosenbrock23", "2rb"},
    };
    const auto it = names.find(method);
    return it == names.end() ? nullptr : it->second;
}

/// The field as a typed one: a preset by its formulas and all its parameters.
ExpressionDef typedField(const FieldDef &field)
{
    if (const auto *e = std::get_if<ExpressionDef>(&field))
        return *e;
    if (const auto *p = std::get_if<PresetFieldDef>(&field)) {
        const PresetInfo *info = findPreset(p->name);
        if (info == nullptr || info->formula.size() != info->variables.size())
            throw std::invalid_argument("field: the preset " + p->name + " has no formula to write");
        ExpressionDef def;
        def.variables = info->variables;
        def.rhs = info->formula;
        def.parameters = presetParameters(p->name, p->parameters);
        return def;
    }
    if (std::holds_alternative<DrawnFieldDef>(field))
        throw std::invalid_argument("field: a drawn field is strokes, not equations: an .ode file holds equations");
    throw std::invalid_argument("field: a particle scene is particles and effects, not equations: an .ode file "
                                "holds equations");
}

std::string formula(const std::string &text, const std::string &path)
{
    try {
        return toXpp(text);
    } catch (const std::invalid_argument &e) {
        throw std::invalid_argument(path + ": " + e.what());
    }
}

/// name=value pairs, a few a line under keyword.
void pairs(std::string &out, const char *keyword, const std::vector<std::pair<std::string, std::string>> &items)
{
    for (std::size_t i = 0; i < items.size(); i += 6) {
        out += keyword;
        for (std::size_t k = i; k < std::min(items.size(), i + 6); ++k)
            out += (k == i ? " " : ", ") + items[k].first + "=" + items[k].second;
        out += "\n";
    }
}

/// Whether text imports to the scene whose JSON is json.
bool importsTo(const std::string &text, const std::string &json)
{
    try {
        return serializeScene(importXpp(text).scene) == json;
    } catch (const XppError &) {
        return false;
    }
}

/// The comment's keys less those the .ode lines already say (a default, or what @ gives), found
/// by leaving each out in turn and keeping it out where the scene still comes back the same: the
/// file then carries what XPPAUT cannot say and no more. The title always stays (an import would
/// name the scene after its file).
std::string fewestKeys(Json keys, const std::function<std::string(const Json &)> &text, const std::string &json)
{
    if (!importsTo(text(keys), json))
        return text(keys); // not expected: the full comment is exact; written as it is
    const auto prune = [&](Json &object, const std::function<Json &(Json &)> &at) {
        std::vector<std::string> names;
        for (const auto &item : object.items())
            names.push_back(item.key());
        for (const std::string &name : names) {
            if (&object == &keys && name == "title")
                continue;
            Json trial = keys;
            at(trial).erase(name);
            if (importsTo(text(trial), json))
                at(keys).erase(name);
        }
    };
    for (const char *nested : {"integrator", "time", "view", "field"})
        if (keys.contains(nested) && keys[nested].is_object())
            prune(keys[nested], [nested](Json &k) -> Json & { return k[nested]; });
    for (const char *nested : {"integrator", "time", "view", "field"})
        if (keys.contains(nested) && keys[nested].empty())
            keys.erase(nested);
    prune(keys, [](Json &k) -> Json & { return k; });
    return text(keys);
}

} // namespace
} // namespace xpp

std::string exportXpp(const Scene &scene)
{
    using xpp::Json;
    using codec::shortest;
    const ExpressionDef field = xpp::typedField(scene.field);
    std::set<std::string> names;
    const auto name = [&](const std::string &n, const std::string &path) {
        if (auto problem = xpp::nameProblem(n))
            throw std::invalid_argument(path + ": '" + n + "': " + *problem);
        if (!names.insert(xpp::lower(n)).second)
            throw std::invalid_argument(path + ": '" + n + "': XPPAUT's names ignore case, and another is the same");
    };
    for (std::size_t i = 0; i < field.variables.size(); ++i)
        name(field.variables[i], "field.variables[" + std::to_string(i) + "]");
    for (const auto &p : field.parameters)
        name(p.first, "field.parameters." + p.first);

    const Json doc = Json::parse(serializeScene(scene));
    Json extras = Json::object();
    for (const char *key : {"title", "description", "what_to_do", "what_to_look_for", "show", "marks"})
        if (doc.contains(key))
            extras[key] = doc[key];
    for (const char *key : {"log", "aspect"})
        if (doc["view"].contains(key))
            extras["view"][key] = doc["view"][key];
    if (std::holds_alternative<ExpressionDef>(scene.field))
        for (const char *key : {"ranges", "exact", "second_order"})
            if (doc["field"].contains(key))
                extras["field"][key] = doc["field"][key];
    if (scene.seeds.size() != 1)
        extras["seeds"] = doc["seeds"];

    std::string title = scene.title;
    for (char &c : title)
        if (static_cast<unsigned char>(c) < 0x20)
            c = ' '; // a comment is one line
    std::string out = "# " + title + "\n";
    std::string body;
    for (std::size_t i = 0; i < field.variables.size(); ++i)
        body += field.variables[i] + "'=" + xpp::formula(field.rhs[i], "field.rhs[" + std::to_string(i) + "]") + "\n";
    std::vector<std::pair<std::string, std::string>> items;
    for (const auto &p : field.parameters)
        items.emplace_back(p.first, shortest(p.second));
    xpp::pairs(body, "par", items);
    if (scene.seeds.size() == 1 && scene.seeds[0].size() == field.variables.size()) {
        items.clear();
        for (std::size_t i = 0; i < field.variables.size(); ++i)
            items.emplace_back(field.variables[i], shortest(scene.seeds[0][i]));
        xpp::pairs(body, "init", items);
    }
    if (!scene.invariant.empty()) {
        std::string aux = "invariant";
        for (int k = 1; names.count(aux) != 0; ++k)
            aux = "invariant" + std::to_string(k);
        try {
            body += "aux " + aux + "=" + xpp::toXpp(scene.invariant) + "\n";
        } catch (const std::invalid_argument &) {
            extras["invariant"] = scene.invariant; // FieldLab's words, where XPPAUT has none
        }
    }

    // The @ options: the time span, the view, the first integrator.
    const double span = scene.time.t1 - scene.time.t0;
    items = {{"total", shortest(std::abs(span))}, {"t0", shortest(scene.time.t0)}};
    double dt = 0.05; // XPPAUT's default, which the import takes when dt is not said
    if (scene.integrators.size() == 1) {
        const SolverDef &s = scene.integrators[0].solver;
        Json partial = doc["integrators"][0];
        if (const char *meth = xpp::xppMethod(s.method, isAdaptive(s))) {
            items.emplace_back("meth", meth);
            partial.erase("method");
        }
        if (s.h > 0) {
            dt = span < 0 ? -s.h : s.h;
            items.emplace_back("dt", shortest(dt));
            partial.erase("h");
        }
        items.emplace_back("maxstor", std::to_string(s.maxSteps));
        partial.erase("max_steps");
        items.emplace_back("dtmin", shortest(s.hmin));
        partial.erase("hmin");
        if (std::isfinite(s.hmax)) {
            items.emplace_back("dtmax", shortest(s.hmax));
            partial.erase("hmax");
        }
        if (s.tolerance.mode == ToleranceMode::Mixed && s.tolerance.rtol > 0 && s.tolerance.atol > 0) {
            items.emplace_back("tol", shortest(s.tolerance.rtol));
            items.emplace_back("atol", shortest(s.tolerance.atol));
            partial.erase("atol");
            partial.erase("rtol");
        }
        if (!partial.empty())
            extras["integrator"] = partial;
    } else {
        extras["integrators"] = doc["integrators"];
    }
    const Json &time = doc["time"];
    for (const char *key : {"direction", "frames", "first_frame", "frame_count"})
        if (time.contains(key))
            extras["time"][key] = time[key];
    if (scene.time.t0 + (dt < 0 ? -std::abs(span) : std::abs(span)) != scene.time.t1)
        extras["time"]["t1"] = time["t1"];
    if (time.contains("frame") && time["frame"].get<double>() != std::abs(dt))
        extras["time"]["frame"] = time["frame"];
    const int x = scene.view.axes[0], y = scene.view.axes[1];
    const auto axisName = [&](int i) {
        return i >= 0 && std::size_t(i) < field.variables.size() ? field.variables[std::size_t(i)] : std::string("t");
    };
    std::vector<std::pair<std::string, std::string>> view = {
        {"xlo", shortest(scene.view.x[0])}, {"xhi", shortest(scene.view.x[1])}, {"ylo", shortest(scene.view.y[0])},
        {"yhi", shortest(scene.view.y[1])}, {"xp", axisName(x)},                 {"yp", axisName(y)}};
    xpp::pairs(body, "@", items);
    xpp::pairs(body, "@", view);

    // One line: JSON escapes every control character, so the comment cannot end early.
    const auto text = [&](const Json &keys) {
        return out + "# fieldlab-scene: " + keys.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n" + body +
               "done\n";
    };
    Scene typed = scene; // what the file reads back as: a preset as its formulas
    typed.field = field;
    return xpp::fewestKeys(extras, text, serializeScene(typed));
}

} // namespace fieldlab
