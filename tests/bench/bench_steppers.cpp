// fieldlab-bench-steppers: the cost of one step of every method of the catalogue.
//
// For each method (fixed step; implicit ones in both Newton modes; the adaptive variants at one
// tolerance) on two 2-D fields (the linear "rotation" and the nonlinear "van-der-pol", μ = 1),
// each as a compiled preset and as the same field typed as expressions (parsed by muparser,
// evaluated by FieldLab's program of muparser's bytecode), it measures
//   (a) raw:       makeMethod + Evaluator + step()/accept() (tryStep() for adaptive methods) in a
//                  tight loop over the run, no output;
//   (b) integrate: the full integrate() path, OutputDef every step, into an Observer that only counts.
// Each measurement: one checked run, a warm-up that also calibrates how many runs make one repeat
// (≥ --min-ms), then --repeats timed repeats; the median ns per accepted step is reported.
//
// This is a measuring tool, not a test: nothing here asserts a timing. The exit status is non-zero
// only when a run itself fails (a status other than ok) or the options are wrong.

#include "alloc_counter.h"
#include "bench_arguments.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"
#include "fieldlab/stepper.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#ifndef FIELDLAB_BENCH_BUILD_TYPE
#define FIELDLAB_BENCH_BUILD_TYPE "unknown"
#endif

using fieldlab::bench::BenchArguments;

namespace {

using namespace fieldlab;
using Clock = std::chrono::steady_clock;

// ---- Keeping the optimiser honest ---------------------------------------------------------------

volatile double g_sink = 0;

void consume(double v) { g_sink = g_sink + v; }

double nsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

// ---- Settings -----------------------------------------------------------------------------------

struct Settings {
    int repeats = 7;
    double minMs = 50;   ///< each timed repeat lasts at least this long
    double warmMs = 20;  ///< warm-up (and calibration) time per measurement
    bool csv = false;
    bool quick = false;
    std::string filter;  ///< only method labels containing this
};

constexpr double kStep = 0.01;  ///< h of every fixed-step run, and the first try of adaptive ones
constexpr double kTolerance = 1e-6;

// ---- What is measured ---------------------------------------------------------------------------

struct FieldCase {
    std::string name;   ///< as shown: "rotation", "van-der-pol mu=1"
    std::unique_ptr<System> compiled;
    std::unique_ptr<System> expression;
    Vector x0;
    double t1;
};

struct MethodCase {
    std::string label;
    SolverDef def;
};

std::vector<FieldCase> makeFields()
{
    std::vector<FieldCase> fields;
    {
        FieldCase c;
        c.name = "rotation";
        c.compiled = makePreset("rotation");
        c.expression = std::make_unique<ExpressionSystem>(expressionOfPreset("rotation"));
        c.x0 = Vector(2);
        c.x0 << 1, 0;
        c.t1 = 20 * std::numbers::pi; // ten turns
        fields.push_back(std::move(c));
    }
    {
        FieldCase c;
        c.name = "van-der-pol mu=1";
        c.compiled = makePreset("van-der-pol", {{"mu", 1.0}});
        c.expression = std::make_unique<ExpressionSystem>(expressionOfPreset("van-der-pol", {{"mu", 1.0}}));
        c.x0 = Vector(2);
        c.x0 << 2, 0;
        c.t1 = 20; // about three cycles of the limit cycle
        fields.push_back(std::move(c));
    }
    return fields;
}

/// Every fixed-step method of the catalogue (implicit ones in both Newton modes), then the adaptive
/// variants: rk4 by step doubling, every embedded pair, every adaptive-only method.
std::vector<MethodCase> makeMethods()
{
    std::vector<MethodCase> methods;
    auto base = [](const std::string &name) {
        SolverDef def = defaultSolverDef();
        def.method = name;
        def.h = kStep;
        def.tolerance = Tolerance::mixed(kTolerance, kTolerance);
        def.maxSteps = 100'000'000;
        return def;
    };
    for (const MethodInfo &info : methodCatalog()) {
        if (info.adaptiveOnly)
            continue;
        if (info.solvesByNewton()) {
            for (NewtonMode mode : {NewtonMode::Full, NewtonMode::Linearized}) {
                SolverDef def = base(info.name);
                def.newton.mode = mode;
                methods.push_back({info.name + " (" + newtonModeName(mode) + ")", def});
            }
        } else {
            methods.push_back({info.name, base(info.name)});
        }
    }
    {
        SolverDef def = base("rk4");
        def.adaptive = true;
        methods.push_back({"rk4 adaptive (doubling)", def});
    }
    for (const MethodInfo &info : methodCatalog()) {
        if (info.adaptiveOnly || info.errorOrder <= 0)
            continue;
        SolverDef def = base(info.name);
        def.adaptive = true;
        methods.push_back({info.name + " adaptive", def});
    }
    for (const MethodInfo &info : methodCatalog()) {
        if (!info.adaptiveOnly)
            continue;
        SolverDef def = base(info.name);
        def.adaptive = true;
        methods.push_back({info.name + " adaptive", def});
    }
    return methods;
}

// ---- Runners: one run of the initial value problem each -----------------------------------------

struct RunCounts {
    bool ok = true;
    std::string error;
    std::int64_t accepted = 0;  ///< accepted steps ("steps" of the tables)
    std::int64_t attempts = 0;  ///< accepted + rejected
    std::int64_t fEvals = 0;
    std::int64_t newtonIterations = 0, jacobianEvals = 0, luDecompositions = 0;
    double check = 0;           ///< sum of the final state's components

    void take(const RunStats &stats)
    {
        fEvals = stats.fEvals;
        newtonIterations = stats.newtonIterations;
        jacobianEvals = stats.jacobianEvals;
        luDecompositions = stats.luDecompositions;
    }
};

/// (a) The stepper driven directly: the integration loop's step-size logic, nothing else.
class RawRunner {
public:
    RawRunner(const System &system, const SolverDef &def, const Vector &x0, double t1)
        : m_system(system), m_def(def), m_x0(x0), m_t1(t1), m_method(makeMethod(def, &system)),
          m_n(system.dimension()), m_x(m_n), m_x1(m_n)
    {
    }

    RunCounts run()
    {
        RunCounts counts;
        RunStats stats;
        Evaluator f(m_system, stats);
        Stepper *fixed = m_method.fixed.get();
        AdaptiveStepper *adaptive = m_method.adaptive.get();
        if (fixed != nullptr)
            fixed->reset(m_n);
        else
            adaptive->reset(m_n);

        const double t1 = m_t1;
        const double hmin = m_def.hmin, hmax = std::min(m_def.hmax, t1);
        double t = 0;
        double h = fixed != nullptr ? m_def.h : std::min(m_def.h, hmax);
        m_x = m_x0;
        std::int64_t index = 0; // fixed steps at t = index·h, as integrate() puts them
        while (t1 - t > 0) {
            if (counts.attempts >= m_def.maxSteps) {
                counts.ok = false;
                counts.error = "max-steps";
                break;
            }
            // Land exactly on t1, as integrate() does.
            const double remaining = t1 - t;
            double hTry = h, tNew = fixed != nullptr ? double(index + 1) * h : t + hTry;
            bool clipped = false;
            if (hTry * 1.01 >= remaining) {
                hTry = remaining;
                tNew = t1;
                clipped = true;
            }
            ++counts.attempts;
            if (fixed != nullptr) {
                if (fixed->step(f, t, m_x, hTry, m_x1, nullptr) != StepCode::Ok) {
                    counts.ok = false;
                    counts.error = "step failed";
                    break;
                }
                fixed->accept();
            } else {
                const TryResult r = adaptive->tryStep(f, t, m_x, hTry, m_x1);
                if (r.code != StepCode::Ok) {
                    counts.ok = false;
                    counts.error = "step failed";
                    break;
                }
                const double proposed = std::clamp(std::abs(r.hNext), hmin, hmax);
                if (!r.accepted) {
                    h = proposed;
                    continue;
                }
                h = clipped ? std::max(proposed, std::min(std::abs(h), hmax)) : proposed;
            }
            ++counts.accepted;
            ++index;
            t = tNew;
            m_x.swap(m_x1);
        }
        counts.take(stats);
        counts.check = m_x.sum();
        consume(counts.check);
        return counts;
    }

private:
    const System &m_system;
    SolverDef m_def;
    Vector m_x0;
    double m_t1;
    MethodInstance m_method;
    int m_n;
    Vector m_x, m_x1;
};

/// An Observer that keeps nothing: counts the samples and remembers a digest of the last one.
struct CountingObserver final : Observer {
    std::int64_t samples = 0;
    double last = 0;
    void onSample(double, const Vector &x) override
    {
        ++samples;
        last = x.sum();
    }
};

/// (b) The whole integrate() path with every-step output.
class IntegrateRunner {
public:
    /// reuse: every run goes through one ControlledStepper built here (integrate(system, stepper,
    /// …), as a scene's runs do), instead of building the method in each call.
    IntegrateRunner(const System &system, const SolverDef &def, const Vector &x0, double t1, bool reuse = false)
        : m_system(system), m_def(def), m_stepper(reuse ? std::make_unique<ControlledStepper>(def, system) : nullptr)
    {
        m_ivp.t0 = 0;
        m_ivp.t1 = t1;
        m_ivp.x0 = x0;
        m_output.kind = OutputDef::Kind::EveryStep;
        m_output.recordSteps = false;
    }

    RunCounts run()
    {
        CountingObserver observer;
        const RunResult result = m_stepper ? integrate(m_system, *m_stepper, m_ivp, m_output, observer)
                                           : integrate(m_system, m_def, m_ivp, m_output, observer);
        RunCounts counts;
        counts.ok = result.status == RunStatus::Ok;
        if (!counts.ok)
            counts.error = result.message;
        counts.accepted = result.stats.accepted;
        counts.attempts = result.stats.accepted + result.stats.rejected;
        counts.take(result.stats);
        counts.check = observer.last;
        consume(observer.last + double(observer.samples));
        return counts;
    }

private:
    const System &m_system;
    SolverDef m_def;
    std::unique_ptr<ControlledStepper> m_stepper;
    InitialValueProblem m_ivp;
    OutputDef m_output;
};

/// f alone, through the Evaluator as the steppers call it: a "run" is 1000 evaluations.
class EvaluationRunner {
public:
    explicit EvaluationRunner(const System &system, const Vector &x0)
        : m_system(system), m_x(x0), m_d(x0.size())
    {
    }

    RunCounts run()
    {
        RunStats stats;
        Evaluator f(m_system, stats);
        double acc = 0;
        for (int i = 0; i < kEvaluations; ++i) {
            f.f(1e-3 * i, m_x, m_d);
            acc += m_d[0];
        }
        consume(acc);
        RunCounts counts;
        counts.accepted = counts.attempts = kEvaluations;
        counts.take(stats);
        counts.check = acc;
        return counts;
    }

private:
    static constexpr int kEvaluations = 1000;
    const System &m_system;
    Vector m_x, m_d;
};

// ---- Measuring ----------------------------------------------------------------------------------

struct Timing {
    bool ok = false;
    std::string error;
    double nsPerStep = 0;  ///< median over the repeats
    double nsMin = 0, nsMax = 0;
    std::int64_t stepsPerRun = 0, attemptsPerRun = 0, fEvalsPerRun = 0;
    std::int64_t newtonPerRun = 0, jacobiansPerRun = 0, lusPerRun = 0;
    double allocsPerRun = 0;  ///< −1: not counted on this platform
    std::int64_t runsPerRepeat = 0;
    int repeats = 0;
    double check = 0;

    double perStep(std::int64_t perRun) const { return stepsPerRun > 0 ? double(perRun) / double(stepsPerRun) : 0; }
    /// The repeats spread by more than 15 % of the median: something else ran meanwhile.
    bool noisy() const { return ok && nsPerStep > 0 && (nsMax - nsMin) > 0.15 * nsPerStep; }
    double fPerStep() const { return stepsPerRun > 0 ? double(fEvalsPerRun) / double(stepsPerRun) : 0; }
    double nsPerF() const { return fEvalsPerRun > 0 ? nsPerStep * double(stepsPerRun) / double(fEvalsPerRun) : 0; }
    double mstepsPerSecond() const { return nsPerStep > 0 ? 1e3 / nsPerStep : 0; }
    double allocsPerStep() const { return allocsPerRun < 0 || stepsPerRun == 0 ? -1 : allocsPerRun / double(stepsPerRun); }
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

template <class Runner>
Timing measure(Runner &runner, const Settings &settings)
{
    Timing timing;
    // A first run checks that the method gets through and gives the counts (a run is deterministic).
    const RunCounts first = runner.run();
    if (!first.ok || first.accepted <= 0) {
        timing.error = first.error.empty() ? "no step taken" : first.error;
        return timing;
    }
    timing.stepsPerRun = first.accepted;
    timing.attemptsPerRun = first.attempts;
    timing.fEvalsPerRun = first.fEvals;
    timing.newtonPerRun = first.newtonIterations;
    timing.jacobiansPerRun = first.jacobianEvals;
    timing.lusPerRun = first.luDecompositions;
    timing.check = first.check;

    // Allocations of one run once the runner's buffers exist (not timed).
    const unsigned long long before = bench::allocationCount();
    runner.run();
    const unsigned long long after = bench::allocationCount();
    timing.allocsPerRun = bench::allocationCountAvailable() ? double(after - before) : -1.0;

    // Warm-up, which also tells how many runs make a repeat of at least minMs.
    std::int64_t warmRuns = 0;
    const auto warmStart = Clock::now();
    double warmNs = 0;
    do {
        runner.run();
        ++warmRuns;
        warmNs = nsSince(warmStart);
    } while (warmNs < settings.warmMs * 1e6);
    const double perRun = warmNs / double(warmRuns);
    timing.runsPerRepeat = std::max<std::int64_t>(1, std::int64_t(std::ceil(settings.minMs * 1e6 / perRun)));

    std::vector<double> samples;
    samples.reserve(std::size_t(settings.repeats));
    for (int r = 0; r < settings.repeats; ++r) {
        const auto start = Clock::now();
        for (std::int64_t k = 0; k < timing.runsPerRepeat; ++k)
            runner.run();
        const double ns = nsSince(start);
        samples.push_back(ns / double(timing.runsPerRepeat * timing.stepsPerRun));
    }
    timing.repeats = settings.repeats;
    timing.nsPerStep = median(samples);
    timing.nsMin = *std::min_element(samples.begin(), samples.end());
    timing.nsMax = *std::max_element(samples.begin(), samples.end());
    timing.ok = true;
    return timing;
}

// ---- Output -------------------------------------------------------------------------------------

/// One figure when compiled and expression agree, "compiled / expression" when they differ.
std::string bothOrEach(const std::string &a, const std::string &b) { return a == b ? a : a + " / " + b; }

std::string fmt(const char *format, double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

/// ns with about three significant digits.
std::string fmtNs(double ns)
{
    if (ns < 10)
        return fmt("%.2f", ns);
    if (ns < 100)
        return fmt("%.1f", ns);
    return fmt("%.0f", ns);
}

std::string fmtRate(double msteps)
{
    if (msteps < 1)
        return fmt("%.3f", msteps);
    if (msteps < 10)
        return fmt("%.2f", msteps);
    return fmt("%.1f", msteps);
}

std::string fmtAllocs(double perStep)
{
    if (perStep < 0)
        return "n/a";
    if (perStep == 0)
        return "0";
    if (perStep < 0.01)
        return fmt("%.4f", perStep);
    return fmt("%.2f", perStep);
}

/// Prints rows as a Markdown table with padded columns; right-aligns numeric columns.
void printTable(const std::vector<std::string> &header, const std::vector<std::vector<std::string>> &rows,
                std::size_t leftColumns)
{
    std::vector<std::size_t> width(header.size());
    auto utf8Length = [](const std::string &s) {
        std::size_t n = 0;
        for (unsigned char c : s)
            n += (c & 0xC0) != 0x80;
        return n;
    };
    for (std::size_t c = 0; c < header.size(); ++c) {
        width[c] = std::max<std::size_t>(3, utf8Length(header[c]));
        for (const auto &row : rows)
            width[c] = std::max(width[c], utf8Length(row[c]));
    }
    auto line = [&](const std::vector<std::string> &cells) {
        std::string out = "|";
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const std::string pad(width[c] - utf8Length(cells[c]), ' ');
            out += " " + (c < leftColumns ? cells[c] + pad : pad + cells[c]) + " |";
        }
        std::cout << out << '\n';
    };
    line(header);
    std::string rule = "|";
    for (std::size_t c = 0; c < header.size(); ++c)
        rule += (c < leftColumns ? ":" + std::string(width[c] + 1, '-') : std::string(width[c] + 1, '-') + ":") + "|";
    std::cout << rule << '\n';
    for (const auto &row : rows)
        line(row);
    std::cout << '\n';
}

std::string cpuName()
{
    std::ifstream in("/proc/cpuinfo");
    std::string text;
    while (std::getline(in, text))
        if (text.rfind("model name", 0) == 0) {
            const std::size_t colon = text.find(':');
            return colon == std::string::npos ? text : text.substr(colon + 2);
        }
    return "unknown CPU";
}

void csvRow(const std::string &path, const std::string &method, const std::string &field,
            const std::string &system, const Timing &t)
{
    auto q = [](const std::string &s) { return "\"" + s + "\""; };
    std::cout << path << ',' << q(method) << ',' << q(field) << ',' << system << ',';
    if (!t.ok) {
        std::cout << ",,,,,,,,,,,,,,," << q("failed: " + t.error) << '\n';
        return;
    }
    std::printf("%.3f,%.3f,%.3f,%.4f,%.3f,%.4f,%.4f,%.4f,%.4f,%lld,%lld,%.0f,%.5f,%lld,%d,ok\n", t.nsPerStep,
                t.nsMin, t.nsMax, t.mstepsPerSecond(), t.nsPerF(), t.fPerStep(), t.perStep(t.newtonPerRun),
                t.perStep(t.jacobiansPerRun), t.perStep(t.lusPerRun), (long long)t.stepsPerRun,
                (long long)t.attemptsPerRun, t.allocsPerRun, t.allocsPerStep(), (long long)t.runsPerRepeat,
                t.repeats);
    std::fflush(stdout);
}

// ---- Main ---------------------------------------------------------------------------------------

void usage(std::ostream &out)
{
    out << "usage: fieldlab-bench-steppers [--quick] [--format table|csv] [--repeats N] [--min-ms MS]\n"
           "                               [--filter TEXT]\n"
           "  --quick         few short repeats (a smoke run: the figures are rough)\n"
           "  --format        table: Markdown tables (default); csv: one row per measurement\n"
           "  --repeats N     timed repeats per measurement, the median is reported (default 7)\n"
           "  --min-ms MS     least duration of one repeat (default 50)\n"
           "  --filter TEXT   only the methods whose label contains TEXT (e.g. implicit, adaptive)\n";
}

bool parseArgs(int argc, char **argv, Settings &s)
{
    bool repeatsGiven = false, minGiven = false;
    BenchArguments args("fieldlab-bench-steppers", argc, argv);
    while (args.next()) {
        std::string v;
        if (args.is("--quick")) {
            s.quick = true;
        } else if (args.is("--format")) {
            if (!args.choice(v, {"table", "csv"}))
                return false;
            s.csv = v == "csv";
        } else if (args.is("--repeats")) {
            if (!args.integer(s.repeats, 1, 1000))
                return false;
            repeatsGiven = true;
        } else if (args.is("--min-ms")) {
            if (!args.number(s.minMs, 0, 60'000))
                return false;
            minGiven = true;
        } else if (args.is("--filter")) {
            if (!args.value(s.filter))
                return false;
        } else if (args.isHelp()) {
            usage(std::cout);
            std::exit(0);
        } else {
            return args.unknown(usage);
        }
    }
    if (s.quick) {
        if (!repeatsGiven)
            s.repeats = 3;
        if (!minGiven)
            s.minMs = 2;
        s.warmMs = 1;
    } else {
        s.warmMs = std::min(20.0, std::max(1.0, 0.4 * s.minMs));
    }
    return true;
}

struct Key {
    std::string path, method, field, system;
    bool operator<(const Key &o) const
    {
        return std::tie(path, method, field, system) < std::tie(o.path, o.method, o.field, o.system);
    }
};

} // namespace

int main(int argc, char **argv)
{
    Settings settings;
    if (!parseArgs(argc, argv, settings))
        return 2;

    const std::vector<FieldCase> fields = makeFields();
    std::vector<MethodCase> methods;
    for (MethodCase &m : makeMethods())
        if (settings.filter.empty() || m.label.find(settings.filter) != std::string::npos)
            methods.push_back(std::move(m));
    if (methods.empty()) {
        std::cerr << "fieldlab-bench-steppers: no method label contains '" << settings.filter << "'\n";
        return 2;
    }

    const auto wallStart = Clock::now();
    const bool progress = !settings.csv && isatty(STDERR_FILENO) != 0;
    const char *paths[] = {"raw", "integrate"};
    const char *systems[] = {"compiled", "expression"};
    const std::size_t total = 2 * methods.size() * fields.size() * 2;
    std::size_t done = 0;
    int failures = 0;

    if (settings.csv)
        std::cout << "path,method,field,system,ns_per_step,ns_per_step_min,ns_per_step_max,msteps_per_s,"
                     "ns_per_f,f_per_step,newton_per_step,jacobians_per_step,lu_per_step,steps_per_run,attempts_per_run,allocs_per_run,allocs_per_step,"
                     "runs_per_repeat,repeats,status\n";

    // f alone, the floor under every step.
    std::map<std::string, Timing> evaluation;
    for (const FieldCase &field : fields)
        for (const char *system : systems) {
            EvaluationRunner runner(std::string(system) == "compiled" ? *field.compiled : *field.expression, field.x0);
            const Timing t = measure(runner, settings);
            evaluation[field.name + "/" + system] = t;
            if (settings.csv)
                csvRow("f-alone", "f", field.name, system, t);
        }

    // The fixed cost of one integrate() call: rk4 over a single step of the compiled rotation.
    Timing callCost, callCostReused, callCostRaw;
    {
        SolverDef def = defaultSolverDef();
        def.method = "rk4";
        def.h = kStep;
        IntegrateRunner runner(*fields[0].compiled, def, fields[0].x0, kStep);
        callCost = measure(runner, settings);
        IntegrateRunner reused(*fields[0].compiled, def, fields[0].x0, kStep, true);
        callCostReused = measure(reused, settings);
        RawRunner raw(*fields[0].compiled, def, fields[0].x0, kStep);
        callCostRaw = measure(raw, settings);
        if (settings.csv) {
            csvRow("integrate-call", "rk4 one-step run", fields[0].name, "compiled", callCost);
            csvRow("integrate-reused-call", "rk4 one-step run", fields[0].name, "compiled", callCostReused);
            csvRow("raw-call", "rk4 one-step run", fields[0].name, "compiled", callCostRaw);
        }
    }

    std::map<Key, Timing> results;
    for (const char *path : paths)
        for (const MethodCase &method : methods)
            for (const FieldCase &field : fields)
                for (const char *system : systems) {
                    const System &sys = std::string(system) == "compiled" ? *field.compiled : *field.expression;
                    // verlet and symplectic-euler step X = (x, v): van-der-pol is, the rotation is not.
                    if (secondOrderProblem(method.def, sys))
                        continue;
                    Timing t;
                    if (std::string(path) == "raw") {
                        RawRunner runner(sys, method.def, field.x0, field.t1);
                        t = measure(runner, settings);
                    } else {
                        IntegrateRunner runner(sys, method.def, field.x0, field.t1);
                        t = measure(runner, settings);
                    }
                    if (!t.ok) {
                        ++failures;
                        std::cerr << "fieldlab-bench-steppers: " << path << " " << method.label << " on "
                                  << field.name << " (" << system << ") failed: " << t.error << '\n';
                    }
                    results[{path, method.label, field.name, system}] = t;
                    if (settings.csv)
                        csvRow(path, method.label, field.name, system, t);
                    if (progress)
                        std::cerr << "\rmeasuring " << ++done << "/" << total << std::flush;
                }
    if (progress)
        std::cerr << "\r" << std::string(40, ' ') << "\r";
    const double wallSeconds = nsSince(wallStart) * 1e-9;

    // Self-checks of the measurement: the raw loop must take exactly integrate()'s steps, and the
    // typed field must follow the compiled one.
    int mismatches = 0;
    for (const MethodCase &method : methods)
        for (const FieldCase &field : fields) {
            for (const char *system : systems) {
                const Timing &raw = results[{"raw", method.label, field.name, system}];
                const Timing &full = results[{"integrate", method.label, field.name, system}];
                if (raw.ok && full.ok &&
                    (raw.stepsPerRun != full.stepsPerRun || raw.fEvalsPerRun != full.fEvalsPerRun ||
                     std::abs(raw.check - full.check) > 1e-12 * (1 + std::abs(raw.check)))) {
                    ++mismatches;
                    std::cerr << "check: raw and integrate() differ for " << method.label << " on " << field.name
                              << " (" << system << "): steps " << raw.stepsPerRun << " vs " << full.stepsPerRun
                              << ", f " << raw.fEvalsPerRun << " vs " << full.fEvalsPerRun << '\n';
                }
            }
            const Timing &c = results[{"raw", method.label, field.name, "compiled"}];
            const Timing &e = results[{"raw", method.label, field.name, "expression"}];
            if (c.ok && e.ok && std::abs(c.check - e.check) > 1e-6 * (1 + std::abs(c.check))) {
                ++mismatches;
                std::cerr << "check: compiled and expression end states differ for " << method.label << " on "
                          << field.name << ": " << c.check << " vs " << e.check << '\n';
            }
        }

    if (settings.csv)
        return failures > 0 ? 1 : 0;

    std::cout << "# fieldlab-bench-steppers\n\n";
    std::cout << "- machine: " << cpuName() << "; build " << FIELDLAB_BENCH_BUILD_TYPE << ", "
#ifdef __clang__
              << "clang "
#else
              << "g++ "
#endif
              << __VERSION__ << "\n";
    std::cout << "- " << settings.repeats << " repeats of ≥ " << settings.minMs
              << " ms after a warm-up, median reported" << (settings.quick ? " (--quick: rough figures)" : "")
              << "; total " << fmt("%.1f", wallSeconds) << " s\n";
    std::cout << "- fixed step h = " << kStep << "; adaptive: mixed tolerance atol = rtol = " << kTolerance
              << ", first try h = " << kStep << "; rotation over t ∈ [0, 20π] from (1, 0), van-der-pol (μ = 1) over "
                 "[0, 20] from (2, 0)\n";
    std::cout << "- compiled = makePreset(); expression = ExpressionSystem of the preset's formula (parsed by "
                 "muparser, evaluated by FieldLab's program of its bytecode), its Jacobian differentiated "
                 "symbolically and evaluated the same way\n";
    std::cout << "- a step is an accepted step; adaptive rows include the rejected attempts' cost; f/step counts "
                 "finite-difference Jacobian evaluations; ns/f = ns/step ÷ f/step\n";
    std::cout << "- allocs/step: heap allocations per accepted step, the run's fixed ones spread over it"
              << (bench::allocationCountAvailable() ? "" : " (not counted on this platform)") << "\n\n";

    std::cout << "## f alone (Evaluator::f)\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const FieldCase &field : fields) {
            const Timing &c = evaluation[field.name + "/compiled"];
            const Timing &e = evaluation[field.name + "/expression"];
            rows.push_back({field.name, fmtNs(c.nsPerStep), fmtNs(e.nsPerStep),
                            fmt("%.1f", e.nsPerStep / c.nsPerStep)});
        }
        printTable({"field", "compiled ns/f", "expression ns/f", "ratio"}, rows, 1);
    }

    std::cout << "## integrate() fixed cost per call\n\n";
    std::cout << "rk4, one-step run of the compiled rotation: integrate() " << fmtNs(callCost.nsPerStep)
              << " ns and " << fmt("%.0f", callCost.allocsPerRun) << " allocations per call; with a reused stepper "
              << fmtNs(callCostReused.nsPerStep) << " ns and " << fmt("%.0f", callCostReused.allocsPerRun)
              << " allocations; raw loop "
              << fmtNs(callCostRaw.nsPerStep) << " ns and " << fmt("%.0f", callCostRaw.allocsPerRun)
              << " allocations (a warm stepper, reset only).\n\n";

    const char *titles[] = {"## (a) raw stepper loop (makeMethod + Evaluator + step/accept or tryStep, no output)",
                            "## (b) integrate(), OutputDef every step, counting Observer"};
    for (int p = 0; p < 2; ++p) {
        std::cout << titles[p] << "\n\n";
        std::vector<std::vector<std::string>> rows;
        for (const MethodCase &method : methods)
            for (const FieldCase &field : fields) {
                const Timing &c = results[{paths[p], method.label, field.name, "compiled"}];
                const Timing &e = results[{paths[p], method.label, field.name, "expression"}];
                auto ns = [](const Timing &t) {
                    if (!t.ok)
                        return std::string("FAILED");
                    return fmtNs(t.nsPerStep) + (t.noisy() ? " ~" : "");
                };
                auto rate = [](const Timing &t) { return t.ok ? fmtRate(t.mstepsPerSecond()) : std::string("-"); };
                auto perF = [](const Timing &t) { return t.ok ? fmtNs(t.nsPerF()) : std::string("-"); };
                const std::string fPerStep = bothOrEach(c.ok ? fmt("%.2f", c.fPerStep()) : "-", e.ok ? fmt("%.2f", e.fPerStep()) : "-");
                const std::string steps = bothOrEach(std::to_string(c.stepsPerRun), std::to_string(e.stepsPerRun));
                const std::string allocs = bothOrEach(c.ok ? fmtAllocs(c.allocsPerStep()) : "-", e.ok ? fmtAllocs(e.allocsPerStep()) : "-");
                const std::string ratio = c.ok && e.ok ? fmt("%.2f", e.nsPerStep / c.nsPerStep) : "-";
                rows.push_back({method.label, field.name, ns(c), ns(e), ratio, rate(c), rate(e), fPerStep, perF(c),
                                perF(e), steps, allocs});
            }
        printTable({"method", "field", "compiled ns/step", "expression ns/step", "ratio", "compiled Msteps/s",
                    "expression Msteps/s", "f evals/step", "compiled ns/f", "expression ns/f", "steps/run",
                    "allocs/step"},
                   rows, 2);
    }

    // Where the implicit methods' time goes.
    {
        std::vector<std::vector<std::string>> rows;
        for (const MethodCase &method : methods) {
            const MethodInfo *info = findMethod(method.def.method);
            if (info == nullptr || !info->implicit)
                continue;
            for (const FieldCase &field : fields) {
                const Timing &c = results[{"raw", method.label, field.name, "compiled"}];
                const Timing &e = results[{"raw", method.label, field.name, "expression"}];
                if (!c.ok || !e.ok)
                    continue;
                auto per = [&](std::int64_t Timing::*member) {
                    return bothOrEach(fmt("%.2f", c.perStep(c.*member)), fmt("%.2f", e.perStep(e.*member)));
                };
                rows.push_back({method.label, field.name, per(&Timing::newtonPerRun), per(&Timing::jacobiansPerRun),
                                per(&Timing::lusPerRun), per(&Timing::fEvalsPerRun),
                                bothOrEach(std::to_string(c.attemptsPerRun - c.stepsPerRun),
                                     std::to_string(e.attemptsPerRun - e.stepsPerRun)),
                                bothOrEach(fmtAllocs(c.allocsPerStep()), fmtAllocs(e.allocsPerStep()))});
            }
        }
        if (!rows.empty()) {
            std::cout << "## Newton work per accepted step (raw loop; compiled / expression where they differ)\n\n";
            printTable({"method", "field", "Newton it/step", "J/step", "LU/step", "f evals/step", "rejected/run",
                        "allocs/step"},
                       rows, 2);
        }
    }

    {
        // The stiff cases of the typed-fields issue: radau5 through integrate(), typed ÷ preset.
        struct StiffCase {
            const char *preset;
            double t1, atol, rtol;
        };
        std::vector<std::vector<std::string>> rows;
        for (const StiffCase &k : {StiffCase{"vdpol-testset", 2, 1e-6, 1e-6}, StiffCase{"robertson", 1e11, 1e-10, 1e-6}}) {
            const auto compiled = makePreset(k.preset);
            const ExpressionSystem typed(expressionOfPreset(k.preset));
            SolverDef def = defaultSolverDef();
            def.method = "radau5";
            def.adaptive = true;
            def.h = 0;
            def.tolerance = Tolerance::mixed(k.atol, k.rtol);
            Vector x0(Eigen::Index(findPreset(k.preset)->x0.size()));
            for (Eigen::Index i = 0; i < x0.size(); ++i)
                x0[i] = findPreset(k.preset)->x0[std::size_t(i)];
            IntegrateRunner c(*compiled, def, x0, k.t1), e(typed, def, x0, k.t1);
            const Timing tc = measure(c, settings), te = measure(e, settings);
            if (!tc.ok || !te.ok) {
                std::cerr << "stiff " << k.preset << ": " << (tc.ok ? te.error : tc.error) << "\n";
                ++failures;
                continue;
            }
            const double runC = tc.nsPerStep * double(tc.stepsPerRun), runE = te.nsPerStep * double(te.stepsPerRun);
            rows.push_back({k.preset, bothOrEach(std::to_string(tc.stepsPerRun), std::to_string(te.stepsPerRun)),
                            fmt("%.1f", runC / 1e3) + (tc.noisy() ? " ~" : ""), fmt("%.1f", runE / 1e3) + (te.noisy() ? " ~" : ""),
                            fmt("%.2f", runE / runC)});
        }
        std::cout << "## Stiff: radau5 through integrate(), typed ÷ preset (symbolic J against hand-written J)\n\n";
        printTable({"field", "steps", "preset µs/run", "typed µs/run", "ratio"}, rows, 1);
    }

    std::cout << "Ratio = expression ns/step ÷ compiled ns/step. Where compiled and expression differ in f "
                 "evals/step, steps/run or allocs/step, both are shown as compiled / expression. A ~ marks a median whose repeats spread by more "
                 "than 15 % (the machine was busy meanwhile).\n";
    if (mismatches > 0)
        std::cout << "\n**" << mismatches << " self-check mismatch(es), see stderr.**\n";
    if (failures > 0)
        std::cout << "\n**" << failures << " measurement(s) failed, see stderr.**\n";
    return failures > 0 ? 1 : 0;
}
