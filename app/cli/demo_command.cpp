#include "arguments.h"
#include "commands.h"

#include "fieldlab/integrator.h"
#include "fieldlab/presets.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace fieldlab::cli {

namespace {

struct Row {
    RunResult result;
    Vector end;
};

Row solve(const System &system, const SolverDef &def, const InitialValueProblem &ivp)
{
    Trajectory trajectory;
    Row row{integrate(system, def, ivp, OutputDef{}, trajectory), {}};
    row.end = trajectory.state(trajectory.size() - 1);
    return row;
}

} // namespace

int runDemo(const std::vector<std::string> &argList, std::ostream &out, std::ostream &)
{
    const std::vector<OptionSpec> specs = {{"help", "", "this help"}};
    const Arguments args("demo", specs, argList);
    if (args.has("help")) {
        out << "usage: fieldlab-cli demo\n\nThe course's first lessons, as tables.\n";
        return kExitOk;
    }
    char line[256];

    // 1. Euler's spiral: one turn of the rotation field from (1, 0) at h = 0.1.
    const auto rotation = makePreset("rotation");
    InitialValueProblem turn{0, 2 * M_PI, Vector::Unit(2, 0)};
    out << "1. Rotation field (-y, x), one turn from (1, 0), h = 0.1. Exact: the unit circle.\n\n";
    std::snprintf(line, sizeof line, "   %-20s %14s %14s %8s\n", "method", "radius - 1", "end error", "f evals");
    out << line;
    for (const char *method : {"euler", "midpoint", "trapezoid", "rk4", "bs23", "dopri5", "implicit-euler",
                               "implicit-trapezoid", "implicit-midpoint"}) {
        SolverDef def;
        def.method = method;
        def.h = 0.1;
        const Row row = solve(*rotation, def, turn);
        std::snprintf(line, sizeof line, "   %-20s %+14.3e %14.3e %8lld\n", method, row.end.norm() - 1.0,
                      (row.end - turn.x0).norm(), static_cast<long long>(row.result.stats.fEvals));
        out << line;
    }
    out << "\n   Euler spirals out, implicit Euler spirals in, implicit midpoint keeps the radius.\n\n";

    // 2. The stability limits of Euler on decay x' = -kx, k = 1.
    const auto decay = makePreset("decay", {{"k", 1.0}});
    InitialValueProblem decaySpan{0, 7.5, Vector::Ones(1)};
    out << "2. Decay x' = -x from x = 1 to t = 7.5. Exact: 5.53e-04.\n\n";
    std::snprintf(line, sizeof line, "   %-16s %6s %14s   %s\n", "method", "h", "x(7.5)", "behaviour");
    out << line;
    for (const auto &[method, h] : std::vector<std::pair<const char *, double>>{
             {"euler", 0.5}, {"euler", 1.5}, {"euler", 2.5}, {"implicit-euler", 2.5}}) {
        SolverDef def;
        def.method = method;
        def.h = h;
        Trajectory trajectory;
        integrate(*decay, def, decaySpan, OutputDef{}, trajectory);
        bool signFlips = false, grows = false;
        for (std::size_t i = 1; i < trajectory.size(); ++i) {
            signFlips |= trajectory.states[i] * trajectory.states[i - 1] < 0;
            grows |= std::abs(trajectory.states[i]) > std::abs(trajectory.states[i - 1]);
        }
        const char *behaviour = grows ? "diverges (h > 2/k)" : signFlips ? "oscillates (1/k < h < 2/k)"
                                                                         : "monotone";
        std::snprintf(line, sizeof line, "   %-16s %6.2f %+14.4e   %s\n", method, h, trajectory.states.back(), behaviour);
        out << line;
    }

    // 3. Stiffness: (1, -ky), k = 1e4, nothing moves in y.
    const auto stiff = makePreset("stiff-drift", {{"k", 1e4}});
    InitialValueProblem drift{0, 10, Vector(2)};
    drift.x0 << 0, 1e-5;
    out << "\n3. Stiff drift (1, -ky), k = 1e4, from (0, 1e-5) to t = 10, tolerance 1e-6.\n\n";
    std::snprintf(line, sizeof line, "   %-26s %8s %8s %8s   %s\n", "method", "steps", "rejected", "f evals", "status");
    out << line;
    for (const char *method : {"dopri5", "rk4", "implicit-euler", "radau5"}) {
        SolverDef def;
        def.method = method;
        def.adaptive = true;
        def.h = 0;
        def.tolerance = Tolerance::mixed(1e-6, 1e-6);
        const Row row = solve(*stiff, def, drift);
        std::snprintf(line, sizeof line, "   %-26s %8lld %8lld %8lld   %s\n",
                      (std::string(method) + " (adaptive)").c_str(), static_cast<long long>(row.result.stats.accepted),
                      static_cast<long long>(row.result.stats.rejected),
                      static_cast<long long>(row.result.stats.fEvals), runStatusName(row.result.status));
        out << line;
    }
    out << "\n   Explicit methods crawl at h < 2/k; the implicit ones stride.\n"
           "   Try: build/bin/fieldlab-cli solve --preset rotation --x0 1,0 --t1 6.283 --method euler --h 0.1\n";
    return kExitOk;
}

} // namespace fieldlab::cli
