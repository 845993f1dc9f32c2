#include "arguments.h"
#include "commands.h"
#include "json_text.h"

#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>

namespace fieldlab::cli {

namespace {

const std::vector<OptionSpec> kCatalogSpecs = {
    {"format", "table|json", "output format (default table)"},
    {"help", "", "this help"},
};

/// A variable-order method's stability, order by order as computed in the registry: the A(α)
/// angles where some order is stiffly stable (bdf), the real-axis limits otherwise (adams).
std::string orderStability(const MethodInfo &m)
{
    const bool angles = m.orderAlphaDegrees().back() > 0; // every order stiffly stable
    std::string s = angles ? "A(α), α = " : "real axis hλ ≥ −";
    char buffer[32];
    for (std::size_t i = 0; i < m.orderAlphaDegrees().size(); ++i) {
        const double v = angles ? m.orderAlphaDegrees()[i] : m.orderRealLimits()[i];
        std::snprintf(buffer, sizeof buffer, angles ? "%.4g" : "%.3g", v);
        s += (i > 0 ? (angles ? ", " : ", −") : "") + std::string(std::isinf(v) ? "∞" : buffer);
    }
    return s + (angles ? "° (orders " : " (orders ") + std::to_string(m.minOrder) + "–" + std::to_string(m.order) +
           ")";
}

std::string stability(const MethodInfo &m)
{
    std::string s;
    if (m.lStable)
        s = "L-stable";
    else if (m.aStable)
        s = "A-stable";
    if (m.symplectic)
        s += s.empty() ? "symplectic" : ", symplectic";
    if (m.secondOrder)
        return "symplectic if a = a(x); oscillator hω < 2"; // no R(z): a method of x'' = a(x)
    if (m.minOrder > 0)
        return orderStability(m);
    if (!m.implicit) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "real axis hλ ≥ −%.4g", m.realStabilityLimit);
        s = buffer;
        if (m.multistepSteps > 0)
            s += ", " + std::to_string(m.multistepSteps) + "-step, RK4 start";
    }
    return s;
}

/// ∞ has no JSON spelling: null where the whole negative axis is stable.
nlohmann::json finiteOrNull(const std::vector<double> &values)
{
    nlohmann::json a = nlohmann::json::array();
    for (double v : values)
        a.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
    return a;
}

std::string pad(std::string s, std::size_t width)
{
    // Pads by displayed characters: UTF-8 continuation bytes take no column.
    std::size_t columns = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80)
            ++columns;
    if (columns < width)
        s.append(width - columns, ' ');
    return s;
}

/// The shared front of the catalogue commands: --help (returns nothing: help was printed) or the
/// output format.
std::optional<std::string> catalogFormat(const char *command, const char *what, const std::vector<std::string> &argList,
                                         std::ostream &out)
{
    const Arguments args(command, kCatalogSpecs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli " << command << " [--format table|json]\n\n" << what << "\n\n"
            << optionsHelp(kCatalogSpecs);
        return std::nullopt;
    }
    const std::string format = args.value("format", "table");
    if (format != "table" && format != "json")
        throw UsageError("--format: expected 'table' or 'json', got '" + format + "'");
    return format;
}

} // namespace

int runMethods(const std::vector<std::string> &argList, std::ostream &out, std::ostream &)
{
    const auto chosen = catalogFormat("methods", "Lists every integration method.", argList, out);
    if (!chosen)
        return kExitOk;
    const std::string &format = *chosen;
    if (format == "json") {
        nlohmann::json list = nlohmann::json::array();
        for (const MethodInfo &m : methodCatalog())
            list.push_back({{"name", m.name}, {"title", m.title}, {"order", m.order},
                            {"error_order", m.errorOrder}, {"stages", m.stages},
                            {"evals_per_step", m.evalsPerStep}, {"implicit", m.implicit},
                            {"a_stable", m.aStable}, {"l_stable", m.lStable}, {"symplectic", m.symplectic},
                            {"fsal", m.fsal}, {"dense_output", m.denseOutput},
                            {"adaptive_only", m.adaptiveOnly}, {"adaptive_by_default", adaptiveByDefault(m)},
                            {"fixed_only", m.fixedOnly}, {"second_order", m.secondOrder},
                            {"multistep_steps", m.multistepSteps},
                            {"min_order", m.minOrder},
                            {"order_alpha_degrees", m.orderAlphaDegrees()},
                            {"order_real_stability_limits", finiteOrNull(m.orderRealLimits())},
                            {"real_stability_limit", m.implicit || m.secondOrder ? nlohmann::json(nullptr)
                                                                                 : nlohmann::json(m.realStabilityLimit)},
                            {"stability", stability(m)}});
        out << jsonText(list, 2) << "\n";
        return kExitOk;
    }
    out << pad("method", 20) << pad("order", 7) << pad("estimate", 10) << pad("stages", 8) << pad("f/step", 8)
        << pad("kind", 10) << "stability\n";
    for (const MethodInfo &m : methodCatalog()) {
        const std::string order = m.minOrder > 0 ? std::to_string(m.minOrder) + "–" + std::to_string(m.order)
                                                 : std::to_string(m.order);
        const std::string estimate = m.minOrder > 0      ? "q, q ± 1"
                                     : m.errorOrder > 0 ? "order " + std::to_string(m.errorOrder)
                                     : m.fixedOnly      ? "none"
                                                        : "doubling";
        out << pad(m.name, 20) << pad(order, 7) << pad(estimate, 10) << pad(std::to_string(m.stages), 8)
            << pad(std::to_string(m.evalsPerStep) + (m.solvesByNewton() || m.minOrder > 0 ? "/it" : "") + (m.fsal ? " fsal" : ""), 8)
            << pad(m.implicit ? "implicit" : "explicit", 10) << stability(m) << "\n";
    }
    out << "\nbs23, dopri5 and radau5 control the step by their embedded estimate unless told --fixed (radau5\n"
           "has no fixed-step mode); the others run at a fixed --h unless told --adaptive (step doubling);\n"
           "ab4 and abm4 have no adaptive mode (their first 3 steps, and 3 after an event or a change of h,\n"
           "are RK4's). bdf and adams choose their step and order (Nordsieck history, order 1 at the start\n"
           "and after an event; bdf's Newton per iteration, adams' fixed-point corrector needs no Jacobian\n"
           "but converges only while h|λ| < l₁: its real-axis limits at orders 1–4 are that bound).\n"
           "symplectic-euler and verlet step X = (x, v): particle scenes, second-order presets,\n"
           "typed fields with \"second_order\": true. Scene files and the window follow the same rule.\n"
           "Implicit methods take --newton full|linearized; rosenbrock23 and rodas4 solve one linear\n"
           "system a stage (no Newton iteration) and control the step by their embedded estimate.\n"
           "dop853 is adaptive as dopri5 is; its order-7 dense output costs 3 f on a step that holds a frame.\n";
    return kExitOk;
}

int runPresets(const std::vector<std::string> &argList, std::ostream &out, std::ostream &)
{
    const auto chosen = catalogFormat("presets", "Lists the compiled fields.", argList, out);
    if (!chosen)
        return kExitOk;
    const std::string &format = *chosen;
    if (format == "json") {
        nlohmann::json list = nlohmann::json::array();
        for (const PresetInfo &p : presetCatalog()) {
            nlohmann::json params = nlohmann::json::array();
            for (const ParameterInfo &q : p.parameters)
                params.push_back({{"name", q.name}, {"value", q.value}, {"description", q.description}});
            list.push_back({{"name", p.name}, {"description", p.description}, {"variables", p.variables},
                            {"parameters", params}, {"x0", p.x0}, {"t1", p.t1}, {"exact", p.exact}});
        }
        out << jsonText(list, 2) << "\n";
        return kExitOk;
    }
    for (const PresetInfo &p : presetCatalog()) {
        std::string vars, params;
        for (const std::string &v : p.variables)
            vars += (vars.empty() ? "" : ",") + v;
        for (const ParameterInfo &q : p.parameters) {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%s=%g", q.name.c_str(), q.value);
            params += (params.empty() ? "" : " ") + std::string(buffer);
        }
        out << pad(p.name, 18) << pad("(" + vars + ")", 16) << pad(params, 40) << (p.exact ? "exact  " : "       ")
            << p.description << "\n";
    }
    return kExitOk;
}

} // namespace fieldlab::cli
