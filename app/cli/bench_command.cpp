// fieldlab-cli bench: the work–precision table of a problem or a scene (METHODS.md §2: "the cost
// is the evaluations of f"), as a table, CSV or JSON, and optionally the accuracy-vs-cost plot.

#include "arguments.h"
#include "commands.h"
#include "json_text.h"
#include "offscreen_application.h"
#include "problem_options.h"

#include "render/cost_plot.h"
#include "render/integrator_pen.h"
#include "render/scene_export.h"

#include "fieldlab/methods.h"
#include "fieldlab/order_fit.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/work_precision.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

namespace fieldlab::cli {

namespace {

std::vector<OptionSpec> benchSpecs()
{
    std::vector<OptionSpec> specs = {{"scene", "FILE", "bench a scene: its first seed (or --seed), its span and integrators"}};
    for (OptionSpec &s : problemOptionSpecs())
        specs.push_back(std::move(s));
    specs.push_back({"methods", "a,b,…", "the methods to sweep (default: the scene's integrators, or "
                                         "euler,midpoint,rk4,dopri5,radau5)"});
    specs.push_back({"seed", "N", "the scene's seed to start from, 0-based (default 0)"});
    specs.push_back({"sweep", "FROM:TO:COUNT", "h (fixed steps) or the tolerance (adaptive), COUNT points "
                                               "geometric from FROM to TO, for every method"});
    specs.push_back({"format", "table|csv|json", "output format (default table)"});
    specs.push_back({"plot", "OUT.png|OUT.svg", "also draw accuracy against cost (PNG, SVG or PDF, 1200x800)"});
    specs.push_back({"help", "", "this help"});
    return specs;
}

/// What is benched: the system, its problem and, per method, the template and how it is drawn.
struct Bench {
    std::unique_ptr<System> system;
    InitialValueProblem ivp;
    std::string problem;
    WorkPrecisionDef def;
    std::vector<CurveStyle> styles;
};

/// A method named on the command line, in its default mode: embedded pairs and radau5 adaptive.
SolverDef methodDefaults(const std::string &name)
{
    const MethodInfo *info = findMethod(name);
    if (info == nullptr)
        throw UsageError("--methods: unknown method '" + name + "' (see 'fieldlab-cli methods')");
    SolverDef def = defaultSolverDef();
    def.method = name;
    def.adaptive = adaptiveByDefault(*info);
    // As `solve` without --h: an adaptive run chooses its own first step, so that the same method
    // at the same tolerance costs the same f evaluations in both commands.
    if (def.adaptive)
        def.h = 0;
    return def;
}

std::vector<std::string> methodList(const std::string &text)
{
    std::vector<std::string> names;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty())
            names.push_back(item);
    if (names.empty())
        throw UsageError("--methods: expected a list of method names, e.g. euler,rk4,dopri5");
    return names;
}

SweepDef parseSweep(const std::string &text)
{
    const auto a = text.find(':'), b = text.rfind(':');
    if (a == std::string::npos || a == b)
        throw UsageError("--sweep: expected FROM:TO:COUNT, e.g. 0.1:0.001:6, got '" + text + "'");
    SweepDef sweep;
    sweep.from = parseNumber("sweep", text.substr(0, a));
    sweep.to = parseNumber("sweep", text.substr(a + 1, b - a - 1));
    const double count = parseNumber("sweep", text.substr(b + 1));
    if (!(sweep.from > 0) || !(sweep.to > 0))
        throw UsageError("--sweep: FROM and TO must be positive, got '" + text + "'");
    if (count != std::floor(count) || count < 2 || count > 100)
        throw UsageError("--sweep: COUNT must be a whole number from 2 to 100, got '" + text + "'");
    sweep.count = int(count);
    return sweep;
}

std::string formatSweepValue(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return buffer;
}

/// Adds one method to sweep, swept around current (its own h or tolerance) when that is given.
void addMethod(Bench &bench, const SolverDef &solver, const QColor &color, double current)
{
    bench.def.methods.push_back({solver, current > 0 ? sweepAround(solver) : SweepDef{}});
    bench.styles.push_back({QString(), color, current});
}

/// Each method once in the legend and the table ("rk4", "rk4 #2").
void nameSeries(Bench &bench)
{
    std::vector<std::string> methods;
    for (const WorkPrecisionMethod &m : bench.def.methods)
        methods.push_back(m.solver.method);
    const QStringList names = uniqueNames(methods);
    for (std::size_t i = 0; i < bench.styles.size(); ++i)
        bench.styles[i].name = names[int(i)];
}

Bench sceneBench(const Arguments &args, std::ostream &err)
{
    for (const OptionSpec &spec : problemOptionSpecs())
        if (args.has(spec.name))
            throw UsageError("--" + spec.name + ": not with --scene (the scene sets the problem)");
    Scene scene;
    try {
        scene = loadSceneNoting(args.value("scene"), err);
    } catch (const SceneError &e) {
        throw UsageError("--scene: " + std::string(e.what()));
    }
    const std::vector<std::vector<double>> states = initialStates(scene);
    const long long seed = args.integer("seed", 0, 0, 1000000);
    if (states.empty())
        throw UsageError("--scene: the scene has no seed to start from");
    if (seed >= (long long)states.size())
        throw UsageError("--seed: the scene has " + std::to_string(states.size()) + " seeds (0 to " +
                         std::to_string(states.size() - 1) + ")");
    Bench bench;
    bench.system = buildSystem(scene.field);
    const std::vector<double> &x0 = states[std::size_t(seed)];
    bench.ivp = {scene.time.t0, scene.time.t1, Eigen::Map<const Vector>(x0.data(), Eigen::Index(x0.size()))};
    bench.problem = scene.title;
    if (args.has("methods")) {
        for (const std::string &name : methodList(args.value("methods")))
            addMethod(bench, methodDefaults(name), methodQColor(name), 0);
    } else {
        for (std::size_t i = 0; i < scene.integrators.size(); ++i)
            if (scene.integrators[i].enabled)
                addMethod(bench, scene.integrators[i].solver, integratorColor(scene.integrators, i),
                          currentSetting(scene.integrators[i].solver));
    }
    return bench;
}

Bench problemBench(const Arguments &args)
{
    if (args.has("seed"))
        throw UsageError("--seed: only with --scene (give --x0 for a preset or a field)");
    Problem problem = parseProblem(args);
    Bench bench;
    bench.system = std::move(problem.system);
    bench.ivp = problem.ivp;
    bench.problem = problem.description;
    for (const std::string &name : methodList(args.value("methods", "euler,midpoint,rk4,dopri5,radau5")))
        addMethod(bench, methodDefaults(name), methodQColor(name), 0);
    return bench;
}

/// null where a number does not apply or is not finite (a diverged run's error).
nlohmann::json number(double v, bool applies = true)
{
    return applies && std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string cell(double v, bool applies = true)
{
    if (!applies)
        return "-";
    if (!std::isfinite(v))
        return std::isnan(v) ? "nan" : "inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return buffer;
}

std::string csvNumber(double v, bool applies = true)
{
    if (!applies || !std::isfinite(v))
        return "";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

void printJson(const Bench &bench, const WorkPrecisionResult &result, std::ostream &out)
{
    const std::vector<OrderFit> fits = fitOrders(result);
    nlohmann::ordered_json doc;
    doc["problem"] = bench.problem;
    doc["reference"] = result.reference;
    doc["reference_ok"] = result.referenceOk;
    doc["reference_tolerance"] = number(result.referenceTolerance, result.referenceTolerance > 0);
    doc["reference_error"] = number(result.referenceFinalError);
    doc["reference_max_error"] = number(result.referenceMaxError);
    doc["reference_solves"] = result.referenceSolves;
    doc["solution_scale"] = result.solutionScale;
    doc["t0"] = bench.ivp.t0;
    doc["t1"] = bench.ivp.t1;
    std::vector<std::string> verdicts(result.points.size());
    for (const OrderFit &fit : fits)
        for (std::size_t k = 0; k < fit.points.size(); ++k)
            verdicts[std::size_t(fit.points[k])] = fitVerdictText(fit.verdicts[k]);
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < result.points.size(); ++i) {
        const WorkPrecisionPoint &p = result.points[i];
        points.push_back({{"method", p.method},
                          {"h", number(p.parameter, !p.adaptive)},
                          {"tol", number(p.parameter, p.adaptive)},
                          {"error", number(p.finalError)},
                          {"max_error", number(p.maxError)},
                          {"f_evals", p.fEvals},
                          {"jacobian_evals", p.jacobianEvals},
                          {"lu_decompositions", p.luDecompositions},
                          {"wall_seconds", p.wallSeconds},
                          {"status", runStatusName(p.status)},
                          {"series", bench.styles[std::size_t(p.methodIndex)].name.toStdString()},
                          {"accepted", p.accepted},
                          {"rejected", p.rejected},
                          {"message", p.message},
                          {"fit", verdicts[i]}});
    }
    doc["points"] = std::move(points);
    nlohmann::ordered_json orders = nlohmann::ordered_json::array();
    for (const OrderFit &fit : fits) {
        const QString &series = bench.styles[std::size_t(fit.methodIndex)].name;
        nlohmann::ordered_json used = nlohmann::ordered_json::array(), left = nlohmann::ordered_json::array();
        for (std::size_t k = 0; k < fit.points.size(); ++k) {
            if (fit.verdicts[k] == FitVerdict::Used)
                used.push_back(fit.points[k]);
            else
                left.push_back({{"point", fit.points[k]}, {"reason", fitVerdictText(fit.verdicts[k])}});
        }
        orders.push_back({{"series", series.toStdString()},
                          {"method", fit.method},
                          {"nominal_order", fit.nominalOrder},
                          {"against", fit.adaptive ? "1/f_evals" : "h"},
                          {"asymptotic", fit.asymptotic},
                          {"fitted_order", number(fit.order, fit.asymptotic)},
                          {"label", fitLabel(series, fit).toStdString()},
                          {"points_used", std::move(used)},
                          {"left_out", std::move(left)}});
    }
    doc["orders"] = std::move(orders);
    out << jsonText(doc, 2) << "\n";
}

void printCsv(const WorkPrecisionResult &result, std::ostream &out)
{
    out << "method,h,tol,error,max_error,f_evals,jacobian_evals,lu_decompositions,wall_seconds,status\n";
    for (const WorkPrecisionPoint &p : result.points)
        out << p.method << "," << csvNumber(p.parameter, !p.adaptive) << "," << csvNumber(p.parameter, p.adaptive)
            << "," << csvNumber(p.finalError) << "," << csvNumber(p.maxError) << "," << p.fEvals << ","
            << p.jacobianEvals << "," << p.luDecompositions << "," << csvNumber(p.wallSeconds) << ","
            << runStatusName(p.status) << "\n";
}

void printTable(const Bench &bench, const WorkPrecisionResult &result, std::ostream &out)
{
    out << bench.problem << ", t from " << bench.ivp.t0 << " to " << bench.ivp.t1 << "; errors against "
        << result.reference << (result.referenceOk ? "" : " (the reference solve failed)");
    if (result.referenceOk && result.referenceTolerance > 0)
        out << ", its own error about " << cell(result.referenceFinalError) << " at t1";
    out << "\n\n";
    const std::vector<OrderFit> fits = fitOrders(result);
    std::vector<FitVerdict> verdicts(result.points.size(), FitVerdict::Used);
    for (const OrderFit &fit : fits)
        for (std::size_t k = 0; k < fit.points.size(); ++k)
            verdicts[std::size_t(fit.points[k])] = fit.verdicts[k];
    const int w = 11;
    out << std::left << std::setw(20) << "method" << std::right;
    for (const char *head : {"h", "tol", "error", "max error", "f evals", "jacobians", "LU", "wall s"})
        out << std::setw(w) << head;
    out << "  status, fit\n";
    for (std::size_t i = 0; i < result.points.size(); ++i) {
        const WorkPrecisionPoint &p = result.points[i];
        out << std::left << std::setw(20) << bench.styles[std::size_t(p.methodIndex)].name.toStdString() << std::right
            << std::setw(w) << cell(p.parameter, !p.adaptive) << std::setw(w) << cell(p.parameter, p.adaptive)
            << std::setw(w) << cell(p.finalError) << std::setw(w) << cell(p.maxError) << std::setw(w) << p.fEvals
            << std::setw(w) << p.jacobianEvals << std::setw(w) << p.luDecompositions << std::setw(w)
            << cell(p.wallSeconds) << "  " << runStatusName(p.status) << ", " << fitVerdictText(verdicts[i]) << "\n";
    }
    if (!fits.empty()) {
        out << "\nfitted order (slope of log error against log h, or against log 1/f evals when adaptive,"
               " over the asymptotic range only):\n";
        for (const OrderFit &fit : fits)
            out << "  " << fitLabel(bench.styles[std::size_t(fit.methodIndex)].name, fit).toStdString() << "\n";
    }
}

} // namespace

int runBench(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = benchSpecs();
    const Arguments args("bench", specs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli bench (--scene FILE | --preset NAME --x0 … --t1 …) [--methods a,b,…] [--seed N]\n"
               "                          [--sweep FROM:TO:COUNT] [--format table|csv|json] [--plot OUT.png|OUT.svg]\n\n"
               "Sweeps each method over h (fixed steps) or the tolerance (adaptive) and prints the error at t1,\n"
               "the max norm ||x(t1) - x_ref(t1)||_inf (the largest component), against one reference (the\n"
               "exact solution, or a dopri5 or radau5 solve at 1e-10 whose own error is estimated from solves\n"
               "at 1e-9 and 1e-8), with what each run cost. Without --sweep a scene's integrator is swept around\n"
               "its own setting (h from 4h to h/8, the tolerance from 1e3 to 1e-3 times its own), a named\n"
               "method over h from span/20 to span/640 or the tolerance from 1e-3 to 1e-9; then the sweep\n"
               "continues (h halved, the tolerance tightened) until the method's order shows, within 16 points\n"
               "and a work of 1.6e7 a method (n per f evaluation, n^2 per Jacobian, n^3/3 per LU, n the state's\n"
               "dimension), the reference tightened to 1e-13 where the errors reach it.\n"
               "The fitted order is the slope over the asymptotic range only (consecutive slopes within "
            << kSlopeAgreement << ",\n"
            << kMinimumStretch << " points at least), beside the method's order; points left out say why (diverged, at the\n"
               "reference's accuracy, at round-off, ...). Adaptive runs choose their first step, as solve does.\n"
               "Failed runs stay in the table with their status.\n\n"
            << optionsHelp(specs);
        return kExitOk;
    }
    if (!args.positional().empty())
        throw UsageError("bench: unexpected argument '" + args.positional().front() + "'");
    const std::string format = args.value("format", "table");
    if (format != "table" && format != "csv" && format != "json")
        throw UsageError("--format: expected table, csv or json, got '" + format + "'");
    const std::string plot = args.value("plot");
    if (args.has("plot")) {
        std::vector<std::string> inputs;
        if (args.has("scene"))
            inputs.push_back(args.value("scene"));
        if (auto problem = checkPictureFile(QString::fromStdString(plot), inputs))
            throw UsageError("--plot " + plot + ": " + problem->toStdString());
    }
    Bench bench = args.has("scene") ? sceneBench(args, err) : problemBench(args);
    if (bench.def.methods.empty())
        throw UsageError("--scene: the scene has no enabled integrator (give --methods)");
    nameSeries(bench);
    if (args.has("sweep")) {
        const SweepDef sweep = parseSweep(args.value("sweep"));
        for (WorkPrecisionMethod &m : bench.def.methods) {
            m.sweep = sweep;
            m.extend = false; // the sweep asked for, exactly
            // A point the core would refuse (rtol below 100 ε) is refused here, not run.
            for (double value : sweepValues(sweep))
                if (auto refused = validateSolverDef(pointSolver(m.solver, value)))
                    throw UsageError("--sweep: " + m.solver.method + " at " + formatSweepValue(value) + ": " + *refused);
        }
    }

    const WorkPrecisionResult result = runWorkPrecision(*bench.system, bench.ivp, bench.def);
    if (format == "json")
        printJson(bench, result, out);
    else if (format == "csv")
        printCsv(result, out);
    else
        printTable(bench, result, out);

    if (args.has("plot")) {
        const auto app = makeOffscreenApplication();
        const CostPlot picture(costCurves(result, bench.styles));
        QString error;
        if (!exportCostPlot(picture, QString::fromStdString(plot), CostPlot::defaultExportSize(), &error)) {
            err << "fieldlab-cli bench: --plot: " << error.toStdString() << "\n";
            return kExitFailure;
        }
    }
    if (!result.referenceOk) {
        err << "fieldlab-cli bench: the reference solve (" << result.reference
            << ") did not reach t1: the errors are not measured\n";
        return kExitStoppedEarly;
    }
    return kExitOk;
}

} // namespace fieldlab::cli
