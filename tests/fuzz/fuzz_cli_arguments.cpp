// libFuzzer target: fieldlab-cli's option parsing, as `solve` does it. The input is split into
// words at newlines (argv after the command name); they are parsed against solve's problem and
// solver options, the problem and the solver are built from them, and an accepted problem is
// integrated for a few steps. Every refusal must be a UsageError (the CLI's exit status 2); nothing
// may crash, leak or hang. Commands that read or write files are not reached: the scene loader has
// its own target, and the output writers take only what a parsed run gives them.

#include "arguments.h"
#include "problem_options.h"

#include "fieldlab/integrator.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

using namespace fieldlab;
using namespace fieldlab::cli;

namespace {

struct NullObserver final : Observer {
    void onSample(double, const Vector &) override {}
};

std::vector<OptionSpec> solveSpecs()
{
    std::vector<OptionSpec> specs = problemOptionSpecs();
    for (OptionSpec &s : solverOptionSpecs())
        specs.push_back(std::move(s));
    specs.push_back({"format", "FORMAT", "csv or json"});
    specs.push_back({"frames", "DT", "frame interval"});
    return specs;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size > 16384)
        return 0;
    const std::string text(reinterpret_cast<const char *>(data), size);
    std::vector<std::string> words;
    for (std::size_t start = 0; start <= text.size();) {
        const auto end = std::min(text.find('\n', start), text.size());
        words.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    static const std::vector<OptionSpec> specs = solveSpecs();
    try {
        (void)parseNumberList("x0", text);
    } catch (const UsageError &) {
    }
    try {
        const Arguments args("solve", specs, words);
        if (args.has("frames"))
            (void)args.number("frames", 0);
        (void)args.integer("max-steps", 100, 1, 1'000'000'000);
        Problem problem = parseProblem(args);
        SolverDef def = parseSolver(args);
        def.maxSteps = std::min<std::int64_t>(def.maxSteps, 100);
        NullObserver observer;
        const RunResult result = integrate(*problem.system, def, problem.ivp, {}, observer);
        if (result.status != RunStatus::Ok && result.message.empty())
            __builtin_trap(); // every early end says why
    } catch (const UsageError &) {
    }
    return 0;
}
