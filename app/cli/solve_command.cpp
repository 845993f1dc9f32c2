#include "commands.h"
#include "problem_options.h"

#include "fieldlab/integrator.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace fieldlab::cli {

namespace {

std::vector<OptionSpec> solveSpecs()
{
    std::vector<OptionSpec> specs = {{"scene", "FILE", "solve a scene file: every integrator on every seed"}};
    for (OptionSpec &s : problemOptionSpecs())
        specs.push_back(std::move(s));
    for (OptionSpec &s : solverOptionSpecs())
        specs.push_back(std::move(s));
    specs.push_back({"frames", "DT", "output at regular frame times t0 + k·DT instead of every step"});
    specs.push_back({"frame-mode", "clamp|linear|hermite", "how frames are found (default hermite)"});
    specs.push_back({"format", "csv|json", "output format (default csv)"});
    specs.push_back({"help", "", "this help"});
    return specs;
}

std::string formatNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

nlohmann::json vectorJson(const double *x, int n)
{
    nlohmann::json a = nlohmann::json::array();
    for (int i = 0; i < n; ++i)
        a.push_back(std::isfinite(x[i]) ? nlohmann::json(x[i]) : nlohmann::json(nullptr));
    return a;
}

nlohmann::json statsJson(const RunStats &stats)
{
    return {{"accepted", stats.accepted},
            {"rejected", stats.rejected},
            {"f_evals", stats.fEvals},
            {"jacobian_evals", stats.jacobianEvals},
            {"lu_decompositions", stats.luDecompositions},
            {"newton_iterations", stats.newtonIterations},
            {"wall_seconds", stats.wallSeconds}};
}

nlohmann::json samplesJson(const Trajectory &trajectory, int n)
{
    nlohmann::json samples = nlohmann::json::array();
    for (std::size_t i = 0; i < trajectory.size(); ++i)
        samples.push_back({{"t", trajectory.times[i]},
                           {"x", vectorJson(trajectory.states.data() + i * std::size_t(n), n)}});
    return samples;
}

void writeCsvRow(std::ostream &out, const std::string &prefix, const Trajectory &trajectory, std::size_t i, int n)
{
    out << prefix << formatNumber(trajectory.times[i]);
    for (int j = 0; j < n; ++j)
        out << "," << formatNumber(trajectory.states[i * std::size_t(n) + std::size_t(j)]);
    out << "\n";
}

OutputDef parseOutput(const Arguments &args, double defaultFrames = 0)
{
    OutputDef output;
    if (args.has("frame-mode") && !args.has("frames"))
        throw UsageError("--frame-mode: only with --frames");
    if (args.has("frames") || defaultFrames > 0) {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = args.number("frames", defaultFrames);
        if (!(output.frameInterval > 0))
            throw UsageError("--frames: must be a positive number, got " + args.value("frames"));
        if (args.has("frame-mode") && !parseFrameMode(args.value("frame-mode"), output.frameMode))
            throw UsageError("--frame-mode: expected clamp, linear or hermite, got '" + args.value("frame-mode") + "'");
    }
    return output;
}

/// solve --scene FILE: every enabled integrator on every seed of the scene.
int solveSceneFile(const Arguments &args, const std::string &format, std::ostream &out, std::ostream &err)
{
    for (const OptionSpec &spec : problemOptionSpecs())
        if (args.has(spec.name))
            throw UsageError("--" + spec.name + ": not with --scene (the scene sets the problem)");
    for (const OptionSpec &spec : solverOptionSpecs())
        if (args.has(spec.name))
            throw UsageError("--" + spec.name + ": not with --scene (the scene sets its integrators)");
    Scene scene;
    try {
        scene = loadSceneFile(args.value("scene"));
    } catch (const SceneError &e) {
        throw UsageError("--scene: " + std::string(e.what()));
    }
    const OutputDef output = parseOutput(args);
    for (const RunSpan &span : directionSpans(scene.time))
        if (auto refused = validateFrames(span.t0, span.t1, output))
            throw UsageError("--" + *refused);
    const std::vector<SceneRun> runs = solveScene(scene, output);
    for (const SceneRun &run : runs)
        if (run.result.status == RunStatus::InvalidInput) // refused before its first step: bad input
            throw UsageError("--scene: integrator " + std::to_string(run.integrator) + ", seed " +
                             std::to_string(run.seed) + ": " + run.result.message);
    const auto system = buildSystem(scene.field);
    const int n = system->dimension();
    bool allOk = true;
    for (const SceneRun &run : runs)
        if (run.result.status != RunStatus::Ok) {
            allOk = false;
            err << "fieldlab-cli solve: integrator " << run.integrator << " ("
                << scene.integrators[run.integrator].solver.method << "), seed " << run.seed << ": "
                << runStatusName(run.result.status) << ": " << run.result.message << "\n";
        }
    if (format == "json") {
        nlohmann::json doc;
        doc["scene"] = scene.title;
        doc["variables"] = system->variableNames();
        nlohmann::json list = nlohmann::json::array();
        for (const SceneRun &run : runs) {
            nlohmann::json stats = statsJson(run.result.stats);
            if (!run.effectEvaluations.empty())
                stats["effects"] = run.effectEvaluations;
            list.push_back({{"integrator", run.integrator},
                            {"method", scene.integrators[run.integrator].solver.method},
                            {"seed", run.seed},
                            {"status", runStatusName(run.result.status)},
                            {"expected", scene.integrators[run.integrator].expect},
                            {"message", run.result.message},
                            {"t_end", run.result.tEnd},
                            {"stats", std::move(stats)},
                            {"samples", samplesJson(run.trajectory, n)}});
        }
        doc["runs"] = std::move(list);
        out << doc.dump() << "\n";
    } else {
        out << "integrator,method,seed,t";
        for (const std::string &name : system->variableNames())
            out << "," << name;
        out << "\n";
        for (const SceneRun &run : runs) {
            const std::string prefix = std::to_string(run.integrator) + "," +
                                       scene.integrators[run.integrator].solver.method + "," +
                                       std::to_string(run.seed) + ",";
            for (std::size_t i = 0; i < run.trajectory.size(); ++i)
                writeCsvRow(out, prefix, run.trajectory, i, n);
        }
    }
    return allOk ? kExitOk : kExitStoppedEarly;
}

} // namespace

int runCheck(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = {{"help", "", "this help"}};
    const Arguments args("check", specs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli check FILE\n\nValidates a scene file: exit 0, or 2 with the message.\n";
        return kExitOk;
    }
    if (args.positional().size() != 1)
        throw UsageError("check: expected one scene file");
    const std::string &file = args.positional().front();
    try {
        const Scene scene = loadSceneFile(file);
        buildSystem(scene.field); // the field must build, too
        out << file << ": ok: \"" << scene.title << "\", " << scene.seeds.size() << " seeds, "
            << scene.integrators.size() << " integrators\n";
        return kExitOk;
    } catch (const SceneError &e) {
        err << file << ": " << e.what() << "\n";
    } catch (const std::exception &e) {
        err << file << ": field: " << e.what() << "\n";
    }
    return kExitUsage;
}

int runSolve(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = solveSpecs();
    const Arguments args("solve", specs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli solve --scene FILE [--frames DT] [--format csv|json]\n"
               "       fieldlab-cli solve (--preset NAME | --field \"RHS1, RHS2, ...\" [--vars x,y]) "
               "[--param NAME=VALUE]...\n"
               "    --x0 \"V1,V2,...\" [--t0 T0] --t1 T1 --method NAME [--h H] [--tol TOL | --atol A --rtol R]\n"
               "    [--hmin H] [--hmax H] [--adaptive] [--newton full|linearized]\n"
               "    [--frames DT [--frame-mode clamp|linear|hermite]] [--max-steps N] [--format csv|json]\n\n"
               "Integrates one initial value problem and prints its samples.\n"
               "Exit status: 0 reached t1; 3 stopped early (status and message say why); 2 bad input.\n\n"
            << optionsHelp(specs);
        return kExitOk;
    }
    if (!args.positional().empty())
        throw UsageError("solve: unexpected argument '" + args.positional().front() + "'");
    const std::string format = args.value("format", "csv");
    if (format != "csv" && format != "json")
        throw UsageError("--format: expected 'csv' or 'json', got '" + format + "'");
    if (args.has("scene"))
        return solveSceneFile(args, format, out, err);

    Problem problem = parseProblem(args);
    const SolverDef solver = parseSolver(args);
    // A fixed step longer than the whole span would silently be cut to the span: refuse it.
    if (const double span = std::abs(problem.ivp.t1 - problem.ivp.t0); span > 0 && !isAdaptive(solver) && solver.h > span) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", span);
        throw UsageError("--h: " + args.value("h") + " is longer than the time span |t1 - t0| = " + text);
    }
    const OutputDef output = parseOutput(args);
    if (auto refused = validateFrames(problem.ivp.t0, problem.ivp.t1, output))
        throw UsageError("--" + *refused);

    Trajectory trajectory;
    const RunResult result = integrate(*problem.system, solver, problem.ivp, output, trajectory);
    if (result.status == RunStatus::InvalidInput) {
        err << "fieldlab-cli solve: " << result.message << "\n";
        return kExitUsage;
    }
    const int n = problem.system->dimension();
    const std::vector<std::string> names = problem.system->variableNames();

    if (format == "json") {
        nlohmann::json doc;
        doc["method"] = solver.method;
        doc["adaptive"] = isAdaptive(solver);
        doc["problem"] = problem.description;
        doc["variables"] = names;
        doc["status"] = runStatusName(result.status);
        doc["message"] = result.message;
        doc["t_end"] = result.tEnd;
        doc["stats"] = statsJson(result.stats);
        doc["samples"] = samplesJson(trajectory, n);
        if (problem.system->hasExactSolution()) {
            nlohmann::json exact = nlohmann::json::array();
            Vector xe(n);
            for (std::size_t i = 0; i < trajectory.size(); ++i) {
                problem.system->exactSolution(problem.ivp.t0, problem.ivp.x0, trajectory.times[i], xe);
                exact.push_back({{"t", trajectory.times[i]}, {"x", vectorJson(xe.data(), n)}});
            }
            doc["exact"] = std::move(exact);
        }
        out << doc.dump() << "\n";
    } else {
        out << "t";
        for (const std::string &name : names)
            out << "," << name;
        out << "\n";
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            writeCsvRow(out, "", trajectory, i, n);
    }
    if (result.status != RunStatus::Ok) {
        err << "fieldlab-cli solve: " << solver.method << ": " << runStatusName(result.status) << ": "
            << result.message << "\n";
        return kExitStoppedEarly;
    }
    return kExitOk;
}

} // namespace fieldlab::cli
