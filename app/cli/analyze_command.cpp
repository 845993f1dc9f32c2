// fieldlab-cli analyze: the phase plane of a field — equilibria, nullclines, closed orbits.

#include "commands.h"
#include "json_text.h"
#include "problem_options.h"

#include "fieldlab/closed_orbit.h"
#include "fieldlab/equilibria.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/nullclines.h"
#include "fieldlab/presets.h"
#include "fieldlab/scene_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <new>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace fieldlab::cli {

namespace {

/// What is analysed: a field, its drawn plane and view, the seeds, the time.
struct Subject {
    std::unique_ptr<System> system;
    std::string description;
    std::array<int, 2> axes{0, 1};
    std::array<double, 4> view{-4, 4, -4, 4}; ///< xMin, xMax, yMin, yMax
    std::vector<Vector> seeds;
    Vector held; ///< the components not drawn are held at these values
    double t0 = 0;
};

std::vector<OptionSpec> analyzeSpecs()
{
    std::vector<OptionSpec> specs = {{"scene", "FILE", "analyse a scene file: its field, view, axes, seeds and t0"}};
    for (OptionSpec &s : problemOptionSpecs())
        if (s.name == "preset" || s.name == "field" || s.name == "vars" || s.name == "param" || s.name == "t0")
            specs.push_back(std::move(s));
    specs.push_back({"x0", "\"V1,V2,...\"",
                     "a seed of the closed-orbit search (repeatable; default: the preset's initial state)", true});
    specs.push_back({"view", "XMIN:XMAX:YMIN:YMAX", "the part of the plane analysed (default -4:4:-4:4)"});
    specs.push_back({"axes", "I,J", "the drawn components (default 0,1); the others are held at the first seed"});
    specs.push_back({"grid", "N", "nullcline grid: N × N cells over the view (default 200, 2 to 2000)"});
    specs.push_back({"orbit-time", "T", "|t| integrated per seed and direction in search of a closed orbit (default 500)"});
    specs.push_back({"format", "table|json", "output format (default table)"});
    specs.push_back({"help", "", "this help"});
    return specs;
}

const char *kHelp =
    "usage: fieldlab-cli analyze --scene FILE [--grid N] [--orbit-time T] [--format table|json]\n"
    "       fieldlab-cli analyze (--preset NAME | --field \"RHS1, RHS2, ...\" [--vars x,y]) [--param NAME=VALUE]...\n"
    "    [--x0 \"V1,V2,...\"]... [--t0 T0] [--view XMIN:XMAX:YMIN:YMAX] [--axes I,J] [--grid N]\n"
    "    [--orbit-time T] [--format table|json]\n\n"
    "The phase plane of a field in a view: its equilibria with their kind and eigenvalues, the branches\n"
    "of the nullclines f_I = 0 and f_J = 0, and the closed orbit each seed's trajectory settles on (its\n"
    "period, and whether it attracts or repels: a cycle found only backward in time repels).\n"
    "A scene gives the field, the view, the axes, the seeds and t0; with --preset or --field the view\n"
    "defaults to -4:4:-4:4, the seeds to the preset's initial state (a typed field has none unless --x0\n"
    "is given), and the components not drawn are held at the first seed's values (else 0).\n"
    "JSON: {\"equilibria\": [{\"x\", \"kind\", \"evidence\", \"lyapunov_coefficient\", \"eigenvalues\": [[re, im], ...],\n"
    "                      \"jacobian\": [[...], ...], \"jacobian_components\", \"trace\", \"determinant\"}],\n"
    "       \"equilibrium_curves\": [{\"points\": [[x, y], ...], \"closed\", \"length\"}],\n"
    "       \"jacobian_method\": \"analytic\" | \"symbolic\" | \"finite differences: WHY\",\n"
    "       \"jacobian_symbolic\": [[\"d f1/d x1\", ...], ...] (a typed field),\n"
    "       \"nullclines\": [{\"component\": 0 (f_I) | 1 (f_J), \"variable\", \"index\", \"branches\", \"closed\",\n"
    "                       \"lengths\"}],\n"
    "       \"orbits\": [{\"seed\", \"period\", \"stable\", \"stability\", \"multiplier\", \"log_multiplier\",\n"
    "                   \"characteristic_exponent\", \"multiplier_method\", \"backward\", \"point\"}],\n"
    "       \"no_orbit\": [{\"seed\", \"message\"}], \"equilibria_continuum\", ...}; \"stable\" is true for an\n"
    "attracting cycle; equilibria_continuum: f_I = f_J = 0 along curves (equilibrium_curves) or on the\n"
    "whole view (equilibria_whole_view) or a part of it (equilibria_area); \"equilibria\" holds the\n"
    "isolated ones only. Kinds: saddle,\n"
    "stable/unstable node, star node (J = λI), degenerate node (Jordan block), focus, weak focus (λ = ±iω,\n"
    "spiralling by the first Lyapunov coefficient or the return map), centre (the return map closes),\n"
    "linear centre: undecided, saddle-node, non-isolated, degenerate: zero eigenvalue, higher order,\n"
    "degenerate: double zero eigenvalue; \"evidence\" says how a kind the eigenvalues leave open was decided.\n"
    "A cycle's multiplier m is the derivative of its return map: in the plane m = exp(log_multiplier),\n"
    "log_multiplier = the integral of div f over one period (\"divergence integral\"), in more\n"
    "dimensions a difference of returns along one direction of the section (\"finite difference\");\n"
    "characteristic_exponent = log_multiplier / period.\n"
    "A field of more than 4096 state components (a particle scene of over 1024 particles) is refused:\n"
    "the analysis works on the dense n × n Jacobian.\n"
    "Exit status: 0 analysed (finding nothing is an answer); 2 bad input.\n\n";

std::array<double, 4> parseView(const std::string &text)
{
    std::array<double, 4> v{};
    std::stringstream stream(text);
    std::string item;
    int k = 0;
    while (std::getline(stream, item, ':')) {
        if (k == 4)
            throw UsageError("--view: expected XMIN:XMAX:YMIN:YMAX, got '" + text + "'");
        v[std::size_t(k++)] = parseNumber("view", item);
    }
    if (k != 4)
        throw UsageError("--view: expected XMIN:XMAX:YMIN:YMAX, got '" + text + "'");
    if (!(v[0] < v[1]))
        throw UsageError("--view: XMIN must be below XMAX in '" + text + "'");
    if (!(v[2] < v[3]))
        throw UsageError("--view: YMIN must be below YMAX in '" + text + "'");
    return v;
}

Subject sceneSubject(const Arguments &args, std::ostream &err)
{
    for (const char *option : {"preset", "field", "vars", "param", "x0", "t0", "view", "axes"})
        if (args.has(option))
            throw UsageError("--" + std::string(option) + ": not with --scene (the scene sets it)");
    Scene scene;
    try {
        scene = loadSceneNoting(args.value("scene"), err);
    } catch (const SceneError &e) {
        throw UsageError("--scene: " + std::string(e.what()));
    }
    Subject s;
    std::vector<std::vector<double>> states;
    try {
        s.system = buildSystem(scene.field);
        states = initialStates(scene);
    } catch (const std::bad_alloc &) {
        throw; // not a fault of the input: the command reports it (cli.cpp)
    } catch (const std::exception &e) {
        throw UsageError("--scene: field: " + std::string(e.what()));
    }
    s.description = "scene " + scene.title;
    s.axes = scene.view.axes;
    s.view = {scene.view.x[0], scene.view.x[1], scene.view.y[0], scene.view.y[1]};
    s.t0 = scene.time.t0;
    // A particle scene's one state holds the plane; only seeds are searched for orbits.
    for (const std::vector<double> &seed : scene.seeds)
        s.seeds.push_back(Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size())));
    if (!states.empty())
        s.held = Eigen::Map<const Vector>(states.front().data(), Eigen::Index(states.front().size()));
    return s;
}

Subject optionSubject(const Arguments &args)
{
    Subject s;
    Problem field = parseField(args);
    s.system = std::move(field.system);
    s.description = field.description;
    const int n = s.system->dimension();
    s.t0 = args.number("t0", 0.0);
    if (args.has("view"))
        s.view = parseView(args.value("view"));
    if (args.has("axes")) {
        const std::vector<double> axes = args.numbers("axes");
        if (axes.size() != 2)
            throw UsageError("--axes: expected two component indices I,J, got '" + args.value("axes") + "'");
        for (int k = 0; k < 2; ++k) {
            if (axes[std::size_t(k)] != std::floor(axes[std::size_t(k)]) || axes[std::size_t(k)] < 0 ||
                axes[std::size_t(k)] >= n)
                throw UsageError("--axes: '" + args.value("axes") + "': each must be a component from 0 to " +
                                 std::to_string(n - 1));
            s.axes[std::size_t(k)] = int(axes[std::size_t(k)]);
        }
        if (s.axes[0] == s.axes[1])
            throw UsageError("--axes: the two components must differ, got '" + args.value("axes") + "'");
    }
    const std::vector<std::string> &given = args.values("x0");
    for (std::size_t k = 0; k < given.size(); ++k) {
        const std::vector<double> x0 = parseNumberList("x0", given[k]);
        if (int(x0.size()) != n)
            throw UsageError("--x0: seed " + std::to_string(k) + " '" + given[k] + "' has " + std::to_string(x0.size()) +
                             " components, the field has " + std::to_string(n));
        s.seeds.push_back(Eigen::Map<const Vector>(x0.data(), n));
    }
    if (given.empty() && args.has("preset")) {
        const std::vector<double> &x0 = findPreset(args.value("preset"))->x0;
        s.seeds.push_back(Eigen::Map<const Vector>(x0.data(), n));
    }
    if (!s.seeds.empty())
        s.held = s.seeds.front();
    return s;
}

/// The drawn plane of the subject in a definition of the core (equilibria, nullclines).
template <class Def> Def planeDef(const Subject &s)
{
    Def def;
    def.xIndex = s.axes[0];
    def.yIndex = s.axes[1];
    def.xMin = s.view[0];
    def.xMax = s.view[1];
    def.yMin = s.view[2];
    def.yMax = s.view[3];
    def.held = s.held;
    def.t = s.t0;
    return def;
}

nlohmann::json numberJson(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json stateJson(const Vector &x)
{
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index k = 0; k < x.size(); ++k)
        a.push_back(numberJson(x[k]));
    return a;
}

std::string formatNumber(double v, int digits = 6)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

std::string formatState(const Vector &x)
{
    std::string text = "(";
    for (Eigen::Index k = 0; k < x.size(); ++k)
        text += (k ? ", " : "") + formatNumber(x[k]);
    return text + ")";
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int runAnalyze(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = analyzeSpecs();
    const Arguments args("analyze", specs, argList);
    if (args.has("help")) {
        out << kHelp << optionsHelp(specs);
        return kExitOk;
    }
    if (!args.positional().empty())
        throw UsageError("analyze: unexpected argument '" + args.positional().front() + "'");
    const std::string format = args.value("format", "table");
    if (format != "table" && format != "json")
        throw UsageError("--format: expected 'table' or 'json', got '" + format + "'");
    const int grid = int(args.integer("grid", 200, 2, 2000));
    const double orbitTime = args.number("orbit-time", 500);
    if (!(orbitTime > 0))
        throw UsageError("--orbit-time: must be a positive number, got " + args.value("orbit-time"));

    const Subject s = args.has("scene") ? sceneSubject(args, err) : optionSubject(args);
    const System &system = *s.system;
    const int n = system.dimension();
    if (n < 2)
        throw UsageError("the field has 1 component: a phase plane needs 2 or more");
    if (s.axes[0] >= n || s.axes[1] >= n)
        throw UsageError("view axes " + std::to_string(s.axes[0]) + "," + std::to_string(s.axes[1]) +
                         ": the field has " + std::to_string(n) + " components");
    if (n > kMaxDenseDimension)
        // Its Newton steps and eigenvalues work on the whole n×n Jacobian, dense.
        throw UsageError("analyze: " + std::to_string(n) + " state components; phase-plane analysis needs a 2-D "
                         "field (or at most " + std::to_string(kMaxDenseDimension) + " components: its dense " +
                         std::to_string(n) + " × " + std::to_string(n) + " Jacobian would take " +
                         denseMatrixSize(n) + ")");
    const std::vector<std::string> names = system.variableNames();
    // A view whose width overflows a double (±1.7e308) has no grid to search or draw: refused by name.
    if (!std::isfinite(s.view[1] - s.view[0]) || !std::isfinite(s.view[3] - s.view[2]) ||
        !std::isfinite(std::hypot(s.view[1] - s.view[0], s.view[3] - s.view[2])))
        throw UsageError(std::string(args.has("scene") ? "--scene: view" : "--view") + " " + formatNumber(s.view[0]) + ":" +
                         formatNumber(s.view[1]) + ":" + formatNumber(s.view[2]) + ":" + formatNumber(s.view[3]) +
                         ": its width or diagonal overflows a double (above 1.8e308); narrow it");

    auto clock = std::chrono::steady_clock::now();
    const EquilibriumSearchDef eq = planeDef<EquilibriumSearchDef>(s);
    // f_i = f_j = 0 on the whole view (a particle scene's drawn positions have velocities for f, held
    // at rest) or along curves: those are reported as such, not as isolated points.
    const EquilibriumSet set = findEquilibriumSet(system, eq);
    const std::vector<Equilibrium> &equilibria = set.isolated;
    const bool continuum = set.continuum();
    const double equilibriaSeconds = secondsSince(clock);

    clock = std::chrono::steady_clock::now();
    NullclineDef nd = planeDef<NullclineDef>(s);
    nd.gridX = nd.gridY = grid;
    const std::array<Nullcline, 2> nullclines = findNullclines(system, nd);
    const double nullclineSeconds = secondsSince(clock);

    clock = std::chrono::steady_clock::now();
    ClosedOrbitDef od;
    od.t0 = s.t0;
    od.maxTime = orbitTime;
    // Crossings of the section beyond the view's size belong to other sheets of the trajectory.
    od.sectionRadius = std::hypot(s.view[1] - s.view[0], s.view[3] - s.view[2]);
    std::vector<ClosedOrbit> orbits;
    for (const Vector &seed : s.seeds)
        orbits.push_back(findClosedOrbit(system, seed, od));
    const double orbitSeconds = secondsSince(clock);

    if (format == "json") {
        nlohmann::json doc;
        doc["problem"] = s.description;
        doc["variables"] = names;
        doc["axes"] = s.axes;
        doc["view"] = s.view;
        nlohmann::json eqs = nlohmann::json::array();
        for (const Equilibrium &e : equilibria) {
            nlohmann::json lambda = nlohmann::json::array();
            for (Eigen::Index k = 0; k < e.eigenvalues.size(); ++k)
                lambda.push_back({numberJson(e.eigenvalues[k].real()), numberJson(e.eigenvalues[k].imag())});
            nlohmann::json rows = nlohmann::json::array();
            for (Eigen::Index r = 0; r < e.linearisation.rows(); ++r) {
                nlohmann::json row = nlohmann::json::array();
                for (Eigen::Index c = 0; c < e.linearisation.cols(); ++c)
                    row.push_back(numberJson(e.linearisation(r, c)));
                rows.push_back(std::move(row));
            }
            eqs.push_back({{"x", stateJson(e.x)},
                           {"kind", equilibriumKindName(e.kind)},
                           {"evidence", e.evidence},
                           {"lyapunov_coefficient", numberJson(e.lyapunovCoefficient)},
                           {"eigenvalues", lambda},
                           {"jacobian", std::move(rows)},
                           {"jacobian_components", e.linearisationComponents},
                           {"trace", numberJson(e.linearisation.trace())},
                           {"determinant", numberJson(e.linearisation.determinant())}});
        }
        doc["equilibria"] = std::move(eqs);
        doc["jacobian_method"] = jacobianSource(system);
        if (const auto *typed = dynamic_cast<const ExpressionSystem *>(&system); typed && typed->symbolicJacobian()) {
            nlohmann::json symbolic = nlohmann::json::array();
            const SymbolicJacobian &sj = *typed->symbolicJacobian();
            for (int r = 0; r < sj.n; ++r) {
                nlohmann::json row = nlohmann::json::array();
                for (int c = 0; c < sj.n; ++c)
                    row.push_back(sj.entries[std::size_t(r * sj.n + c)]);
                symbolic.push_back(std::move(row));
            }
            doc["jacobian_symbolic"] = std::move(symbolic);
        }
        doc["equilibria_continuum"] = continuum;
        doc["equilibria_whole_view"] = set.wholeView;
        doc["equilibria_area"] = set.area;
        nlohmann::json curves = nlohmann::json::array();
        for (const Polyline &c : set.curves) {
            nlohmann::json points = nlohmann::json::array();
            for (const auto &q : c.points)
                points.push_back({q[0], q[1]});
            curves.push_back({{"points", std::move(points)}, {"closed", c.closed}, {"length", c.length()}});
        }
        doc["equilibrium_curves"] = std::move(curves);
        nlohmann::json ncs = nlohmann::json::array();
        for (std::size_t k = 0; k < nullclines.size(); ++k) {
            const Nullcline &nc = nullclines[k];
            nlohmann::json lengths = nlohmann::json::array();
            int closed = 0;
            for (const Polyline &b : nc.branches) {
                lengths.push_back(b.length());
                closed += b.closed;
            }
            ncs.push_back({{"component", k},
                           {"variable", names[std::size_t(nc.component)]},
                           {"index", nc.component},
                           {"branches", nc.branches.size()},
                           {"closed", closed},
                           {"lengths", lengths},
                           {"jumps", nc.jumps}});
        }
        doc["nullclines"] = std::move(ncs);
        nlohmann::json found = nlohmann::json::array(), none = nlohmann::json::array();
        for (std::size_t j = 0; j < orbits.size(); ++j) {
            const ClosedOrbit &o = orbits[j];
            if (!o.found) {
                none.push_back({{"seed", j}, {"message", o.message}});
                continue;
            }
            found.push_back({{"seed", j},
                             {"period", o.period},
                             {"stable", o.stability == OrbitStability::Attracting},
                             {"stability", orbitStabilityName(o.stability)},
                             {"multiplier", numberJson(o.multiplier)},
                             {"log_multiplier", numberJson(o.logMultiplier)},
                             {"characteristic_exponent", numberJson(o.logMultiplier / o.period)},
                             {"multiplier_method", o.multiplierMethod},
                             {"backward", o.foundBackward},
                             {"point", stateJson(o.point)},
                             {"returns", o.returns}});
        }
        doc["orbits"] = std::move(found);
        doc["no_orbit"] = std::move(none);
        doc["wall_seconds"] = {{"equilibria", equilibriaSeconds},
                               {"nullclines", nullclineSeconds},
                               {"orbits", orbitSeconds}};
        out << jsonText(doc) << "\n";
        return kExitOk;
    }

    out << s.description << ": " << names[std::size_t(s.axes[0])] << " in [" << formatNumber(s.view[0]) << ", "
        << formatNumber(s.view[1]) << "], " << names[std::size_t(s.axes[1])] << " in [" << formatNumber(s.view[2])
        << ", " << formatNumber(s.view[3]) << "]\n\n";
    out << "Jacobian: " << jacobianSource(system) << "\n";
    out << "equilibria: " << equilibria.size()
        << (set.wholeView ? " isolated (f vanishes on the whole view in the drawn components)"
            : set.area    ? " isolated (f vanishes on a part of the view in the drawn components)"
                          : "")
        << "\n";
    for (const Equilibrium &e : equilibria) {
        out << "  " << formatState(e.x) << "  " << equilibriumKindName(e.kind) << "  eigenvalues";
        for (Eigen::Index k = 0; k < e.eigenvalues.size(); ++k) {
            const auto l = e.eigenvalues[k];
            out << (k ? ", " : " ") << formatNumber(l.real());
            if (l.imag() != 0)
                out << (l.imag() < 0 ? " - " : " + ") << formatNumber(std::abs(l.imag())) << "i";
        }
        out << "  trace " << formatNumber(e.linearisation.trace()) << ", det "
            << formatNumber(e.linearisation.determinant()) << "\n";
        if (!e.evidence.empty())
            out << "    " << e.evidence << "\n";
    }
    if (!set.curves.empty()) {
        out << "curves of equilibria: " << set.curves.size() << ", lengths";
        for (std::size_t k = 0; k < set.curves.size(); ++k)
            out << (k ? ", " : " ") << formatNumber(set.curves[k].length()) << (set.curves[k].closed ? " (closed)" : "");
        out << "\n";
    }
    out << "\nnullclines:\n";
    for (const Nullcline &nc : nullclines) {
        out << "  d" << names[std::size_t(nc.component)] << "/dt = 0: " << nc.branches.size()
            << (nc.branches.size() == 1 ? " branch" : " branches");
        for (std::size_t k = 0; k < nc.branches.size(); ++k)
            out << (k ? ", " : ", lengths ") << formatNumber(nc.branches[k].length())
                << (nc.branches[k].closed ? " (closed)" : "");
        if (nc.jumps > 0)
            out << "; " << nc.jumps << " sign changes refused as jumps";
        out << "\n";
    }
    out << "\nclosed orbits:\n";
    if (orbits.empty())
        out << "  no seeds\n";
    for (std::size_t j = 0; j < orbits.size(); ++j) {
        const ClosedOrbit &o = orbits[j];
        out << "  seed " << j << " " << formatState(s.seeds[j]) << ": ";
        if (o.found)
            out << "period " << formatNumber(o.period, 12) << ", " << orbitStabilityName(o.stability)
                << " (multiplier " << formatNumber(o.multiplier) << ", ln m = " << formatNumber(o.logMultiplier) << ", by "
                << o.multiplierMethod << ")" << (o.foundBackward ? ", found backward" : "")
                << "\n";
        else
            out << "none: " << o.message << "\n";
    }
    return kExitOk;
}

} // namespace fieldlab::cli
