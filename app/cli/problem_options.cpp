#include "problem_options.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include <cmath>
#include <sstream>

namespace fieldlab::cli {

std::vector<OptionSpec> problemOptionSpecs()
{
    return {
        {"preset", "NAME", "a compiled field (see 'fieldlab-cli presets')"},
        {"field", "\"RHS1, RHS2, ...\"", "a typed field, one right-hand side per variable"},
        {"vars", "x,y", "variable names of --field (default x,y; x; x,y,z; x1,x2,…)"},
        {"param", "NAME=VALUE", "a parameter of the preset or the field (repeatable)", true},
        {"x0", "\"V1,V2,...\"", "the initial state"},
        {"t0", "T0", "start time (default 0)"},
        {"t1", "T1", "end time; below t0 integrates backward"},
    };
}

std::vector<OptionSpec> solverOptionSpecs()
{
    return {
        {"method", "NAME", "integrator (see 'fieldlab-cli methods')"},
        {"h", "H", "fixed step; first step of an adaptive run (default automatic)"},
        {"adaptive", "", "step-size control (step doubling for fixed-step methods)"},
        {"fixed", "", "run bs23, dopri5 or dop853 at the fixed step --h"},
        {"tol", "TOL", "absolute tolerance, norm ‖e‖₂ ≤ TOL"},
        {"atol", "A", "absolute part of the mixed tolerance (scaled RMS norm)"},
        {"rtol", "R", "relative part of the mixed tolerance (default atol = rtol = 1e-6)"},
        {"hmin", "H", "smallest adaptive step (default 1e-12)"},
        {"hmax", "H", "largest adaptive step (default: the span)"},
        {"newton", "full|linearized", "implicit equations: Newton to convergence, or the course's single step"},
        {"max-steps", "N", "bound on step attempts (default 1000000)"},
    };
}

namespace {

std::vector<std::string> splitList(const std::string &text)
{
    std::vector<std::string> items;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
        const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
        items.push_back(a == std::string::npos ? std::string() : item.substr(a, b - a + 1));
    }
    return items;
}

std::vector<std::string> defaultVariables(std::size_t count)
{
    if (count == 1)
        return {"x"};
    if (count == 2)
        return {"x", "y"};
    if (count == 3)
        return {"x", "y", "z"};
    std::vector<std::string> names;
    for (std::size_t i = 0; i < count; ++i)
        names.push_back("x" + std::to_string(i + 1));
    return names;
}

ParameterValues parseParameters(const Arguments &args)
{
    ParameterValues values;
    for (const std::string &item : args.values("param")) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("--param: expected NAME=VALUE, got '" + item + "'");
        const std::string name = item.substr(0, eq);
        if (values.count(name) != 0)
            throw UsageError("--param: '" + name + "' is given twice");
        values[name] = parseNumber("param " + name, item.substr(eq + 1));
    }
    return values;
}

} // namespace

Problem parseField(const Arguments &args)
{
    Problem problem;
    const bool preset = args.has("preset"), field = args.has("field");
    if (preset == field)
        throw UsageError(preset ? "--preset and --field: give one of them, not both"
                                : "--preset or --field: one of them is needed");
    const ParameterValues parameters = parseParameters(args);
    if (preset) {
        if (args.has("vars"))
            throw UsageError("--vars: only with --field (a preset names its own variables)");
        try {
            problem.system = makePreset(args.value("preset"), parameters);
        } catch (const std::invalid_argument &e) {
            throw UsageError(std::string(args.has("param") && findPreset(args.value("preset")) ? "--param: " : "--preset: ") + e.what());
        }
        problem.description = "preset " + args.value("preset");
    } else {
        ExpressionDef def;
        def.rhs = splitComponents(args.value("field"));
        def.variables = args.has("vars") ? splitList(args.value("vars")) : defaultVariables(def.rhs.size());
        def.parameters = parameters;
        try {
            problem.system = std::make_unique<ExpressionSystem>(def);
        } catch (const ExpressionError &e) {
            std::string where = "--field";
            if (e.component() >= 0) {
                // Quote the component, but not a whole over-long one back at the user.
                const std::string &text = def.rhs[std::size_t(e.component())];
                std::size_t cut = text.size() > 60 ? 57 : text.size();
                while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
                    --cut; // not inside a UTF-8 sequence
                where += " component " + std::to_string(e.component() + 1) + " '" + text.substr(0, cut) +
                         (cut < text.size() ? "...'" : "'");
            }
            throw UsageError(where + ": " + e.reason() +
                             (e.position() >= 0 ? " at " + std::to_string(e.position()) : std::string()));
        }
        problem.description = "field " + args.value("field");
    }
    return problem;
}

Problem parseProblem(const Arguments &args)
{
    Problem problem = parseField(args);
    if (!args.has("x0"))
        throw UsageError("--x0: the initial state is needed");
    const std::vector<double> x0 = args.numbers("x0");
    const int n = problem.system->dimension();
    if (int(x0.size()) != n)
        throw UsageError("--x0: has " + std::to_string(x0.size()) + " components, the field has " + std::to_string(n));
    problem.ivp.x0 = Eigen::Map<const Vector>(x0.data(), n);
    problem.ivp.t0 = args.number("t0", 0.0);
    if (!args.has("t1"))
        throw UsageError("--t1: the end time is needed");
    problem.ivp.t1 = args.number("t1", 0.0);
    if (problem.ivp.t1 == problem.ivp.t0)
        throw UsageError("--t1: must differ from t0 (" + args.value("t1") + ")");
    // What integrate() would refuse, refused here with the same words (a span that overflows).
    if (auto refused = validateTimeSpan(problem.ivp.t0, problem.ivp.t1))
        throw UsageError("--" + *refused);
    return problem;
}

SolverDef parseSolver(const Arguments &args)
{
    SolverDef def = defaultSolverDef();
    if (!args.has("method"))
        throw UsageError("--method: a method is needed (see 'fieldlab-cli methods')");
    def.method = args.value("method");
    const MethodInfo *info = findMethod(def.method);
    if (info == nullptr)
        throw UsageError("--method: unknown method '" + def.method + "' (see 'fieldlab-cli methods')");
    if (args.has("fixed") && args.has("adaptive"))
        throw UsageError("--fixed and --adaptive: give one of them");
    // The scene files' rule (adaptiveByDefault): embedded pairs and radau5 adaptive unless --fixed.
    StepSettings given;
    if (args.has("fixed") || args.has("adaptive"))
        given.adaptive = args.has("adaptive");
    given.step = args.has("h");
    given.tolerance = args.has("tol") || args.has("atol") || args.has("rtol");
    const StepChoice choice = chooseStepControl(*info, given);
    if (choice.problem != StepProblem::None) {
        const std::string option = choice.problem == StepProblem::NoFixedMode      ? "--fixed"
                                   : choice.problem == StepProblem::NoAdaptiveMode ? "--adaptive"
                                   : choice.problem != StepProblem::ToleranceWithoutStep ? "--h"
                                   : args.has("tol")                                     ? "--tol"
                                   : args.has("atol")                                    ? "--atol"
                                                                                         : "--rtol";
        throw UsageError(option + ": " + stepProblemText(choice.problem, def.method, {"--h", "--adaptive", "--fixed"}));
    }
    def.adaptive = choice.adaptive;
    if (args.has("h")) {
        def.h = args.number("h", 0);
        if (!(def.h > 0))
            throw UsageError("--h: must be a positive number, got " + args.value("h"));
    } else {
        def.h = 0;
    }
    const bool mixed = args.has("atol") || args.has("rtol");
    if (args.has("tol") && mixed)
        throw UsageError("--tol: an absolute tolerance; do not combine it with --atol/--rtol");
    if (args.has("tol")) {
        const double tol = args.number("tol", 0);
        if (!(tol > 0))
            throw UsageError("--tol: must be a positive number, got " + args.value("tol"));
        def.tolerance = Tolerance::absolute(tol);
    } else if (mixed) {
        if (args.has("atol") != args.has("rtol"))
            throw UsageError(std::string(args.has("atol") ? "--rtol" : "--atol") + ": give --atol and --rtol together");
        const double atol = args.number("atol", 0), rtol = args.number("rtol", 0);
        if (atol < 0)
            throw UsageError("--atol: must not be negative, got " + args.value("atol"));
        if (rtol < 0)
            throw UsageError("--rtol: must not be negative, got " + args.value("rtol"));
        if (atol == 0 && rtol == 0)
            throw UsageError("--atol, --rtol: at least one must be positive");
        def.tolerance = Tolerance::mixed(atol, rtol);
    } else {
        def.tolerance = Tolerance::mixed(1e-6, 1e-6);
    }
    def.hmin = args.number("hmin", def.hmin);
    if (!(def.hmin > 0))
        throw UsageError("--hmin: must be a positive number, got " + args.value("hmin"));
    if (args.has("hmax")) {
        def.hmax = args.number("hmax", 0);
        if (!(def.hmax > 0))
            throw UsageError("--hmax: must be a positive number, got " + args.value("hmax"));
    }
    if (def.hmin > def.hmax)
        throw UsageError("--hmin: " + args.value("hmin", "1e-12") + " exceeds --hmax " + args.value("hmax"));
    if (args.has("newton")) {
        if (!info->implicit)
            throw UsageError("--newton: " + def.method + " is explicit and solves no equations");
        if (info->linearlyImplicit)
            throw UsageError("--newton: " + def.method +
                             " is linearly implicit: one linear solve a stage, no Newton iteration");
        if (!parseNewtonMode(args.value("newton"), def.newton.mode))
            throw UsageError("--newton: expected 'full' or 'linearized', got '" + args.value("newton") + "'");
    }
    def.maxSteps = args.integer("max-steps", def.maxSteps, 1, 1'000'000'000);
    // The rules beyond a sign (rtol below 100 ε): the core's, named as the options are.
    if (auto refused = validateSolverDef(def))
        throw UsageError("--" + *refused);
    return def;
}

} // namespace fieldlab::cli
