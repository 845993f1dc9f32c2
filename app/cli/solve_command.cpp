#include "commands.h"
#include "problem_options.h"

#include "fieldlab/integrator.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <ostream>

namespace fieldlab::cli {

namespace {

std::vector<OptionSpec> solveSpecs()
{
    std::vector<OptionSpec> specs = problemOptionSpecs();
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

} // namespace

int runSolve(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = solveSpecs();
    const Arguments args("solve", specs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli solve (--preset NAME | --field \"RHS1, RHS2, ...\" [--vars x,y]) "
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

    Problem problem = parseProblem(args);
    const SolverDef solver = parseSolver(args);
    OutputDef output;
    if (args.has("frame-mode") && !args.has("frames"))
        throw UsageError("--frame-mode: only with --frames");
    if (args.has("frames")) {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = args.number("frames", 0);
        if (!(output.frameInterval > 0))
            throw UsageError("--frames: must be a positive number, got " + args.value("frames"));
        if (args.has("frame-mode") && !parseFrameMode(args.value("frame-mode"), output.frameMode))
            throw UsageError("--frame-mode: expected clamp, linear or hermite, got '" + args.value("frame-mode") + "'");
    }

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
        doc["stats"] = {{"accepted", result.stats.accepted},
                        {"rejected", result.stats.rejected},
                        {"f_evals", result.stats.fEvals},
                        {"jacobian_evals", result.stats.jacobianEvals},
                        {"lu_decompositions", result.stats.luDecompositions},
                        {"newton_iterations", result.stats.newtonIterations},
                        {"wall_seconds", result.stats.wallSeconds}};
        nlohmann::json samples = nlohmann::json::array();
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            samples.push_back({{"t", trajectory.times[i]},
                               {"x", vectorJson(trajectory.states.data() + i * std::size_t(n), n)}});
        doc["samples"] = std::move(samples);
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
        for (std::size_t i = 0; i < trajectory.size(); ++i) {
            out << formatNumber(trajectory.times[i]);
            for (int j = 0; j < n; ++j)
                out << "," << formatNumber(trajectory.states[i * std::size_t(n) + std::size_t(j)]);
            out << "\n";
        }
    }
    if (result.status != RunStatus::Ok) {
        err << "fieldlab-cli solve: " << solver.method << ": " << runStatusName(result.status) << ": "
            << result.message << "\n";
        return kExitStoppedEarly;
    }
    return kExitOk;
}

} // namespace fieldlab::cli
