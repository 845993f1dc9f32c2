#include "commands.h"
#include "json_text.h"
#include "problem_options.h"

#include "fieldlab/integrator.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <new>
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
    specs.push_back({"frames", "DT|scene",
                     "output at regular frame times t0 + k·DT instead of every step; with --scene, 'scene': "
                     "at the scene's own frames (time.frame, or geometric ones)"});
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
    nlohmann::json j = {{"accepted", stats.accepted},
                        {"rejected", stats.rejected},
                        {"f_evals", stats.fEvals},
                        {"jacobian_evals", stats.jacobianEvals},
                        {"lu_decompositions", stats.luDecompositions},
                        {"newton_iterations", stats.newtonIterations},
                        {"wall_seconds", stats.wallSeconds}};
    if (stats.starterSteps > 0) // a multistep method: the steps its RK4 starter took (of accepted)
        j["starter_steps"] = stats.starterSteps;
    if (stats.restarts > 0) { // a variable-order method (bdf, adams): its order changes and restarts at order 1
        j["order_changes"] = stats.orderChanges;
        j["restarts"] = stats.restarts;
    }
    return j;
}

/// What stderr says of frames the hull rule changed (StepInterpolant).
std::string limitedFramesNote(std::int64_t frames)
{
    return std::to_string(frames) + (frames == 1 ? " frame" : " frames") +
           " kept between the two steps around them (monotone slopes, where the cubic through the steps "
           "overshoots): the steps are too long for the curve there";
}

/// A run's samples written as they come (solve keeps none in memory): CSV rows after a prefix,
/// or the items of a JSON "samples" array. `header` is written before the first sample only, so
/// that a run refused before its first step prints nothing.
class SampleWriter final : public Observer {
public:
    SampleWriter(std::ostream &out, bool json, int dimension) : m_out(out), m_json(json), m_n(dimension) {}

    void start(std::string header, std::string csvPrefix = {})
    {
        m_header = std::move(header);
        m_prefix = std::move(csvPrefix);
        m_count = 0;
    }
    /// Writes the header if no sample did; returns the number of samples written.
    std::size_t finish()
    {
        writeHeader();
        return m_count;
    }
    /// Times of the samples, kept only when asked (the exact solution of solve's JSON).
    std::vector<double> *keptTimes = nullptr;

    void onSample(double t, const Vector &x) override
    {
        writeHeader();
        if (keptTimes != nullptr)
            keptTimes->push_back(t);
        if (m_json) {
            m_out << (m_count > 0 ? ",{\"t\":" : "{\"t\":") << jsonText(t) << ",\"x\":" << jsonText(vectorJson(x.data(), m_n))
                  << "}";
        } else {
            m_out << m_prefix << formatNumber(t);
            for (int j = 0; j < m_n; ++j)
                m_out << "," << formatNumber(x[j]);
            m_out << "\n";
        }
        ++m_count;
    }

private:
    void writeHeader()
    {
        if (!m_header.empty()) {
            m_out << m_header;
            m_header.clear();
        }
    }

    std::ostream &m_out;
    bool m_json;
    int m_n;
    std::string m_header, m_prefix;
    std::size_t m_count = 0;
};

/// `"key":value` members of a JSON object, without the braces, for text written in pieces.
std::string jsonMembers(const nlohmann::json &object)
{
    const std::string text = jsonText(object);
    return text.size() > 2 ? text.substr(1, text.size() - 2) : std::string();
}

/// --frames DT, or --frames scene: the frames of sceneTime (solve --scene), uniform or geometric.
OutputDef parseOutput(const Arguments &args, const TimeDef *sceneTime = nullptr)
{
    OutputDef output;
    if (args.has("frame-mode") && !args.has("frames"))
        throw UsageError("--frame-mode: only with --frames");
    if (args.has("frames") && args.value("frames") == "scene") {
        if (sceneTime == nullptr)
            throw UsageError("--frames scene: only with --scene (the scene's own frames)");
        output = sceneFrames(*sceneTime);
    } else if (args.has("frames")) {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = args.number("frames", 0);
        if (!(output.frameInterval > 0))
            throw UsageError("--frames: must be a positive number, got " + args.value("frames"));
    }
    if (output.kind == OutputDef::Kind::Frames) {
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
        scene = loadSceneNoting(args.value("scene"), err);
    } catch (const SceneError &e) {
        throw UsageError("--scene: " + std::string(e.what()));
    }
    const OutputDef output = parseOutput(args, &scene.time);
    for (const RunSpan &span : directionSpans(scene.time))
        if (auto refused = validateFrames(span.t0, span.t1, output))
            throw UsageError("--" + *refused);
    const auto system = buildSystem(scene.field);
    const int n = system->dimension();
    // What integrate() would refuse before a first step is bad input, said before any output.
    const std::vector<std::vector<double>> starts = initialStates(scene);
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        if (!scene.integrators[i].enabled)
            continue;
        for (std::size_t j = 0; j < starts.size(); ++j) {
            const Vector x0 = Eigen::Map<const Vector>(starts[j].data(), Eigen::Index(starts[j].size()));
            for (const RunSpan &span : directionSpans(scene.time))
                if (auto refused = validateRun(*system, scene.integrators[i].solver, {span.t0, span.t1, x0}, output))
                    throw UsageError("--scene: integrator " + std::to_string(i) + ", seed " + std::to_string(j) + ": " +
                                     *refused);
        }
        if (auto note = methodNote(scene.integrators[i].solver, *system))
            err << "fieldlab-cli solve: integrator " << i << ": note: " << *note << "\n";
    }
    const bool json = format == "json";
    // The samples go out as each run makes them: memory does not grow with the output.
    if (json) {
        out << "{" << jsonMembers({{"scene", scene.title}, {"variables", system->variableNames()}}) << ",\"runs\":[";
    } else {
        out << "integrator,method,seed,t";
        for (const std::string &name : system->variableNames())
            out << "," << name;
        out << "\n";
    }
    SampleWriter writer(out, json, n);
    bool allOk = true, refused = false, first = true;
    forEachSceneRun(
        scene, [&output](const IntegratorDef &) { return output; },
        [&](std::size_t integrator, std::size_t seed) -> Observer & {
            const std::string &method = scene.integrators[integrator].solver.method;
            if (json)
                writer.start(std::string(first ? "" : ",") + "{" +
                             jsonMembers({{"integrator", integrator},
                                          {"method", method},
                                          {"seed", seed},
                                          {"expected", scene.integrators[integrator].expect}}) +
                             ",\"samples\":[");
            else
                writer.start({}, std::to_string(integrator) + "," + method + "," + std::to_string(seed) + ",");
            first = false;
            return writer;
        },
        [&](SceneRun &&run) {
            writer.finish();
            if (json) {
                nlohmann::json stats = statsJson(run.result.stats);
                if (!run.effectEvaluations.empty())
                    stats["effects"] = run.effectEvaluations;
                out << "]," << jsonMembers({{"status", runStatusName(run.result.status)},
                                            {"message", run.result.message},
                                            {"t_end", run.result.tEnd},
                                            {"limited_frames", run.result.limitedFrames},
                                            {"stats", std::move(stats)}})
                    << "}";
            }
            if (run.result.limitedFrames > 0)
                err << "fieldlab-cli solve: integrator " << run.integrator << " ("
                    << scene.integrators[run.integrator].solver.method << "), seed " << run.seed << ": "
                    << limitedFramesNote(run.result.limitedFrames) << "\n";
            if (run.result.status != RunStatus::Ok) {
                allOk = false;
                refused = refused || run.result.status == RunStatus::InvalidInput;
                err << "fieldlab-cli solve: integrator " << run.integrator << " ("
                    << scene.integrators[run.integrator].solver.method << "), seed " << run.seed << ": "
                    << runStatusName(run.result.status) << ": " << run.result.message << "\n";
            }
        });
    if (json)
        out << "]}\n";
    return refused ? kExitUsage : allOk ? kExitOk : kExitStoppedEarly;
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
        const Scene scene = loadSceneNoting(file, err);
        buildSystem(scene.field); // the field must build, too
        out << file << ": ok: \"" << scene.title << "\", " << scene.seeds.size() << " seeds, "
            << scene.integrators.size() << " integrators\n";
        return kExitOk;
    } catch (const SceneError &e) {
        err << file << ": " << e.what() << "\n";
    } catch (const std::bad_alloc &) {
        throw; // not a fault of the input: the command reports it (cli.cpp)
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
        out << "usage: fieldlab-cli solve --scene FILE [--frames DT|scene] [--format csv|json]\n"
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

    const int n = problem.system->dimension();
    const std::vector<std::string> names = problem.system->variableNames();
    const bool json = format == "json";
    // Samples are written as they come; only their times are kept, for the exact solution.
    SampleWriter writer(out, json, n);
    std::vector<double> times;
    if (json) {
        writer.start("{" + jsonMembers({{"method", solver.method},
                                        {"adaptive", isAdaptive(solver)},
                                        {"problem", problem.description},
                                        {"variables", names}}) +
                     ",\"samples\":[");
        if (problem.system->hasExactSolution())
            writer.keptTimes = &times;
    } else {
        std::string header = "t";
        for (const std::string &name : names)
            header += "," + name;
        writer.start(header + "\n");
    }
    const RunResult result = integrate(*problem.system, solver, problem.ivp, output, writer);
    if (result.status == RunStatus::InvalidInput) {
        err << "fieldlab-cli solve: " << result.message << "\n";
        return kExitUsage;
    }
    if (auto note = methodNote(solver, *problem.system))
        err << "fieldlab-cli solve: note: " << *note << "\n";
    writer.finish();
    if (json) {
        nlohmann::json rest = {{"status", runStatusName(result.status)},
                               {"message", result.message},
                               {"t_end", result.tEnd},
                               {"limited_frames", result.limitedFrames},
                               {"stats", statsJson(result.stats)}};
        out << "]," << jsonMembers(rest);
        if (problem.system->hasExactSolution()) {
            out << ",\"exact\":[";
            Vector xe(n);
            for (std::size_t i = 0; i < times.size(); ++i) {
                problem.system->exactSolution(problem.ivp.t0, problem.ivp.x0, times[i], xe);
                out << (i > 0 ? ",{\"t\":" : "{\"t\":") << jsonText(times[i]) << ",\"x\":" << jsonText(vectorJson(xe.data(), n))
                    << "}";
            }
            out << "]";
        }
        out << "}\n";
    }
    if (result.limitedFrames > 0)
        err << "fieldlab-cli solve: " << solver.method << ": " << limitedFramesNote(result.limitedFrames) << "\n";
    if (result.status != RunStatus::Ok) {
        err << "fieldlab-cli solve: " << solver.method << ": " << runStatusName(result.status) << ": "
            << result.message << "\n";
        return kExitStoppedEarly;
    }
    return kExitOk;
}

} // namespace fieldlab::cli
