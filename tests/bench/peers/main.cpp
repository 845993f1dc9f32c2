// fieldlab-bench-peers: FieldLab against Boost.Odeint, GSL odeiv2 and SUNDIALS CVODE on the same
// problems with the same right-hand side code, side by side in one run (issue 5, "Against the
// peers"). A measuring program: it asserts nothing about timings. The exit status is non-zero only
// for a wrong option or when FieldLab's preset and the shared formula disagree.

#include "contestants.h"
#include "measure.h"
#include "report.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/utsname.h>

#ifndef FIELDLAB_BENCH_BUILD_TYPE
#define FIELDLAB_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using namespace fieldlab::bench;

struct Options {
    MeasureOptions measure;
    bool quick = false;
    bool checkTargets = false; ///< issue 18's solver targets only, the exit status says whether all are met
    std::vector<std::string> problems; ///< empty: all
};

void usage(std::ostream &out)
{
    out << "usage: fieldlab-bench-peers [--quick] [--check-targets] [--repeats N] [--min-ms MS] [--problem NAME]...\n"
           "  --quick         every other point of each sweep, 3 rounds of ≥ 1 ms (rough figures)\n"
           "  --check-targets measure only what issue 18's solver targets read (rotation and Arenstorf unless\n"
           "                  --problem says otherwise), print each target with its ratio and verdict; exit 1\n"
           "                  when one is missed\n"
           "  --repeats N     timed rounds per point, the median is reported (default 7)\n"
           "  --min-ms MS     least duration of one timed batch of solves (default 5)\n"
           "  --problem NAME  only this problem (rotation, arenstorf, vdpol-testset, robertson); repeatable\n";
}

bool parse(int argc, char **argv, Options &o)
{
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> const char * { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "--quick") {
            o.quick = true;
            o.measure.rounds = 3;
            o.measure.minBatchSeconds = 1e-3;
        } else if (arg == "--check-targets") {
            o.checkTargets = true;
        } else if (arg == "--repeats") {
            const char *v = value();
            const int n = v ? std::atoi(v) : 0;
            if (n < 1 || n > 1000) {
                std::cerr << "fieldlab-bench-peers: --repeats must be between 1 and 1000\n";
                return false;
            }
            o.measure.rounds = n;
        } else if (arg == "--min-ms") {
            const char *v = value();
            const double ms = v ? std::atof(v) : -1;
            if (!(ms >= 0 && ms <= 60000)) {
                std::cerr << "fieldlab-bench-peers: --min-ms must be between 0 and 60000\n";
                return false;
            }
            o.measure.minBatchSeconds = ms * 1e-3;
        } else if (arg == "--problem") {
            const char *v = value();
            bool known = false;
            for (const ProblemInfo *p : allProblems())
                known = known || (v && p->name == v);
            if (!known) {
                std::cerr << "fieldlab-bench-peers: --problem must be one of rotation, arenstorf, vdpol-testset, robertson\n";
                return false;
            }
            o.problems.emplace_back(v);
        } else if (arg == "--help" || arg == "-h") {
            usage(std::cout);
            std::exit(0);
        } else {
            std::cerr << "fieldlab-bench-peers: unknown option '" << arg << "'\n";
            usage(std::cerr);
            return false;
        }
    }
    return true;
}

std::string cpuModel()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

std::string loadAverage()
{
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

std::string utcNow()
{
    const std::time_t now = std::time(nullptr);
    char buffer[64];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return buffer;
}

/// The settings of one kind of run on a problem: its step counts or its tolerances.
std::vector<Setting> sweep(const ProblemInfo &p, RunKind kind, bool quick)
{
    std::vector<Setting> list;
    if (kind == RunKind::FixedStep || kind == RunKind::ShortRun) {
        for (int n : kind == RunKind::FixedStep ? p.stepCounts : p.shortStepCounts)
            list.push_back({n, 0, 0});
    } else {
        for (double rtol : p.tolerances)
            list.push_back({0, rtol, rtol * p.atolOverRtol});
    }
    if (quick) {
        std::vector<Setting> every;
        for (std::size_t i = 0; i < list.size(); i += 2)
            every.push_back(list[i]);
        // Keep the last point too: the longest run, where the per-step figures are read.
        if (!list.empty() && (list.size() - 1) % 2 != 0)
            every.push_back(list.back());
        list = every;
    }
    return list;
}

} // namespace

int main(int argc, char **argv)
{
    Options options;
    if (!parse(argc, argv, options))
        return 2;

    if (options.checkTargets && options.problems.empty())
        options.problems = {"rotation", "arenstorf"}; // the problems of the solver targets
    const std::string loadAtStart = loadAverage();
    const auto started = std::chrono::steady_clock::now();
    const std::vector<std::string> checks = checkPresets();
    bool presetsAgree = true;
    for (const std::string &c : checks)
        presetsAgree = presetsAgree && c.find("DIFFERS") == std::string::npos;

    // Contestants live here for the whole run: the measurements point at them.
    std::vector<std::vector<Contestant>> contestants;
    std::vector<ProblemResults> results;
    for (const ProblemInfo *p : allProblems()) {
        if (!options.problems.empty() &&
            std::find(options.problems.begin(), options.problems.end(), p->name) == options.problems.end())
            continue;
        std::vector<Contestant> list;
        for (auto make : {fieldlabContestants, boostContestants, gslContestants, cvodeContestants})
            for (Contestant &c : make(*p))
                if (!options.checkTargets || issue18Contestant(c))
                    list.push_back(std::move(c));
        contestants.push_back(std::move(list));
        results.push_back({p, {}});
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
        ProblemResults &r = results[i];
        for (RunKind kind : kRunKinds) {
            std::vector<const Contestant *> who;
            for (const Contestant &c : contestants[i])
                if (c.kind == kind)
                    who.push_back(&c);
            if (who.empty())
                continue;
            for (const Setting &s : sweep(*r.problem, kind, options.quick)) {
                char what[64];
                std::snprintf(what, sizeof what, s.steps > 0 ? "N = %.0f" : "rtol %.1e", s.steps > 0 ? double(s.steps) : s.rtol);
                std::cerr << "  " << r.problem->name << ", " << runKindName(kind) << ", " << what << "\n";
                for (Measurement &m : measureSideBySide(*r.problem, who, s, options.measure))
                    r.measurements.push_back(std::move(m));
            }
        }
    }
    const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60;

    std::ostream &out = std::cout;
    utsname host{};
    uname(&host);
    out << "# FieldLab against the peers\n\n"
        << "`fieldlab-bench-peers" << (options.quick ? " --quick" : "") << (options.checkTargets ? " --check-targets" : "")
        << "`, " << utcNow() << ", " << host.machine << ", " << cpuModel() << ", " << FIELDLAB_BENCH_BUILD_TYPE
        << " build, " << __VERSION__ << ".\n"
        << "Load average at the start: " << loadAtStart << "; at the end: " << loadAverage() << "; the run took "
        << std::fixed;
    out.precision(1);
    out << minutes << " min.\n";
    out.unsetf(std::ios::floatfield);
    if (options.checkTargets) {
        for (const std::string &c : checks)
            out << "- " << c << "\n";
        out << "\n## Issue 18's solver targets\n";
        const bool met = printIssue18Targets(out, results);
        out << "\n" << (met ? "Every target met." : "A target is missed.") << "\n";
        return met && presetsAgree ? 0 : 1;
    }
    out << "Peers: " << boostVersion() << ", " << gslVersion() << ", " << cvodeVersion() << ".\n"
        << "Timing: per point, every solver solves once (checked), once more (warm-up and calibration), then "
        << options.measure.rounds << " rounds in which each solver in turn runs a batch of ≥ "
        << options.measure.minBatchSeconds * 1e3 << " ms; wall time is the median per solve. Every timed solve must"
        << " give the checked solve's state and counts.\n\n"
        << "Right-hand sides: one inline function per problem (tests/bench/peers/problems.h) called by every"
        << " library; FieldLab through a thin System wrapper. Against FieldLab's presets:\n\n";
    for (const std::string &c : checks)
        out << "- " << c << "\n";
    out << "\nProblems and references:\n\n";
    for (const ProblemResults &r : results)
        out << "- **" << r.problem->name << "**: " << r.problem->description << ". Error: " << r.problem->errorName
            << ". Reference: " << r.problem->referenceSource << ".\n";

    out << "\n## Issue 18's solver targets\n";
    printIssue18Targets(out, results);
    out << "\n## Issue 5's targets\n";
    printTargets(out, results);
    out << "\n## FieldLab ÷ peer at matched accuracy, all pairs\n";
    printSummary(out, results);
    out << "\n## Per problem\n";
    for (const ProblemResults &r : results)
        for (RunKind kind : kRunKinds) {
            printMatched(out, r, kind);
            printRawRows(out, r, kind);
        }
    return presetsAgree ? 0 : 1;
}
