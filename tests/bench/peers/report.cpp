#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

namespace fieldlab::bench {

namespace {

std::string printf1(const char *format, double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

/// 5.7e-6 rather than 5.7e-06.
std::string sci(double v)
{
    if (!std::isfinite(v))
        return v > 0 ? "inf" : "nan";
    if (v == 0)
        return "0";
    std::string s = printf1("%.1e", v);
    const std::size_t e = s.find('e');
    std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent = exponent.substr(1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    return mantissa + "e" + (negative ? "-" : "") + exponent;
}

/// Three significant digits, no exponent (wall times in µs, ratios).
std::string fixed3(double v)
{
    if (!std::isfinite(v))
        return "—";
    const double a = std::abs(v);
    return printf1(a >= 100 ? "%.0f" : a >= 10 ? "%.1f" : a >= 1 ? "%.2f" : "%.3f", v);
}

std::string count(std::int64_t v) { return v < 0 ? "n/a" : std::to_string(v); }

std::string micro(double seconds) { return fixed3(seconds * 1e6); }

std::string label(const Contestant &c)
{
    std::string s = c.library + " " + c.method;
    if (c.fieldlab && c.path != "integrate()")
        s += " (" + c.path + ")";
    return s;
}

std::string settingLabel(const Setting &s)
{
    if (s.steps > 0)
        return "N = " + std::to_string(s.steps);
    if (std::abs(s.atol - s.rtol) <= 1e-9 * s.rtol)
        return "tol " + sci(s.rtol);
    return "rtol " + sci(s.rtol) + ", atol " + sci(s.atol);
}

bool sameSetting(const Setting &a, const Setting &b)
{
    return a.steps == b.steps && std::abs(a.rtol - b.rtol) <= 1e-9 * std::abs(b.rtol);
}

std::vector<const Contestant *> contestantsOf(const ProblemResults &r, RunKind kind, std::optional<bool> fieldlab = {})
{
    std::vector<const Contestant *> list;
    for (const Measurement &m : r.measurements)
        if (m.who->kind == kind && (!fieldlab || m.who->fieldlab == *fieldlab) &&
            std::find(list.begin(), list.end(), m.who) == list.end())
            list.push_back(m.who);
    return list;
}

/// The points of one contestant usable for matching: its work–precision front (no other point of
/// its sweep reaches a lower error with no more f evaluations), errors in [kErrorFloor, 1), sorted
/// by error. Dominated points (a tighter tolerance that bought nothing) would make the
/// interpolation compare against a cost nobody needs to pay.
std::vector<const Measurement *> curveOf(const ProblemResults &r, const Contestant *who)
{
    std::vector<const Measurement *> points;
    for (const Measurement &m : r.measurements)
        if (m.who == who && m.outcome.ok && m.error >= kErrorFloor && m.error < kErrorCeiling)
            points.push_back(&m);
    std::vector<const Measurement *> front;
    for (const Measurement *m : points) {
        const bool dominated = std::any_of(points.begin(), points.end(), [m](const Measurement *o) {
            return o != m && o->outcome.fEvals <= m->outcome.fEvals && o->error < m->error;
        });
        if (!dominated)
            front.push_back(m);
    }
    std::sort(front.begin(), front.end(), [](auto *a, auto *b) { return a->error < b->error; });
    return front;
}

struct Cost {
    double fEvals;
    double wallSeconds;
    double cpuSeconds;
};

/// The peer's cost at the given error: log-log linear between its two points around it.
std::optional<Cost> costAt(const std::vector<const Measurement *> &curve, double error)
{
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
        const Measurement &a = *curve[i], &b = *curve[i + 1];
        if (error < a.error || error > b.error)
            continue;
        const double s = a.error == b.error ? 0 : std::log(error / a.error) / std::log(b.error / a.error);
        auto lerp = [s](double u, double v) { return std::exp((1 - s) * std::log(u) + s * std::log(v)); };
        return Cost{lerp(double(a.outcome.fEvals), double(b.outcome.fEvals)), lerp(a.wallSeconds, b.wallSeconds),
                    lerp(a.cpuSeconds, b.cpuSeconds)};
    }
    if (curve.size() == 1 && curve[0]->error == error)
        return Cost{double(curve[0]->outcome.fEvals), curve[0]->wallSeconds, curve[0]->cpuSeconds};
    return std::nullopt;
}

struct PairSummary {
    int matched = 0;
    double logF = 0, logT = 0, logC = 0;
    double errorLo = INFINITY, errorHi = 0;
};

PairSummary summarize(const ProblemResults &r, const Contestant *fieldlab, const Contestant *peer)
{
    PairSummary s;
    const auto peerCurve = curveOf(r, peer);
    for (const Measurement *m : curveOf(r, fieldlab)) {
        const auto c = costAt(peerCurve, m->error);
        if (!c)
            continue;
        ++s.matched;
        s.logF += std::log(double(m->outcome.fEvals) / c->fEvals);
        s.logT += std::log(m->wallSeconds / c->wallSeconds);
        s.logC += std::log(m->cpuSeconds / c->cpuSeconds);
        s.errorLo = std::min(s.errorLo, m->error);
        s.errorHi = std::max(s.errorHi, m->error);
    }
    return s;
}

const Measurement *find(const std::vector<ProblemResults> &all, const std::string &problem, const std::string &library,
                        const std::string &method, const std::string &path, const Setting &setting)
{
    for (const ProblemResults &r : all) {
        if (r.problem->name != problem)
            continue;
        for (const Measurement &m : r.measurements)
            if (m.who->library == library && m.who->method == method && (path.empty() || m.who->path == path) &&
                sameSetting(m.setting, setting))
                return &m;
    }
    return nullptr;
}

const char *verdict(bool met) { return met ? "**met**" : "**not met**"; }

bool measured(const std::vector<ProblemResults> &all, const std::string &problem)
{
    return std::any_of(all.begin(), all.end(),
                       [&](const ProblemResults &r) { return r.problem->name == problem && !r.measurements.empty(); });
}

} // namespace

const char *runKindName(RunKind kind)
{
    switch (kind) {
    case RunKind::FixedStep: return "fixed step";
    case RunKind::Adaptive: return "adaptive, explicit";
    case RunKind::Stiff: return "stiff, implicit";
    case RunKind::ShortRun: return "fixed step, short runs";
    }
    return "?";
}

void printRawRows(std::ostream &out, const ProblemResults &r, RunKind kind)
{
    const auto who = contestantsOf(r, kind);
    if (who.empty())
        return;
    out << "\n#### " << r.problem->name << ", " << runKindName(kind) << ": raw rows\n\n"
        << "Error: " << r.problem->errorName << ". Wall and CPU: median µs per solve; spread: (max − min)/median"
        << " of the rounds' wall times.\n\n"
        << "| setting | solver | error | steps | rejected | f evals | J evals | LU | wall µs | cpu µs | ns/step | spread | status |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const Measurement &m : r.measurements) {
        if (m.who->kind != kind)
            continue;
        const Outcome &o = m.outcome;
        std::string status = o.ok ? "ok" : o.message;
        if (o.ok && !m.repeatable)
            status += " (timed solves differed from the checked one)";
        out << "| " << settingLabel(m.setting) << " | " << label(*m.who) << " | " << (o.ok ? sci(m.error) : "—")
            << " | " << o.accepted << " | " << o.rejected << " | " << o.fEvals << " | " << o.jacobianEvals << " | "
            << count(o.factorizations) << " | " << (o.ok ? micro(m.wallSeconds) : "—") << " | "
            << (o.ok ? micro(m.cpuSeconds) : "—") << " | "
            << (o.ok && o.accepted > 0 ? fixed3(m.wallSeconds * 1e9 / double(o.accepted)) : "—") << " | "
            << (o.ok ? printf1("%.0f%%", 100 * m.spread) : "—") << " | " << status << " |\n";
    }
}

void printMatched(std::ostream &out, const ProblemResults &r, RunKind kind)
{
    const auto peers = contestantsOf(r, kind, false);
    for (const Contestant *f : contestantsOf(r, kind, true)) {
        out << "\n#### " << r.problem->name << ", " << runKindName(kind) << ": " << label(*f)
            << " against the peers at matched error\n\n"
            << "At each of FieldLab's points, each peer's cost at the same error (interpolated on the peer's sweep,"
            << " log–log); ratio = FieldLab ÷ peer, below 1 FieldLab is cheaper. —: the error is outside the peer's"
            << " range.\n\n| FieldLab | error | f evals | wall µs |";
        for (const Contestant *p : peers)
            out << " f ÷ " << label(*p) << " | time ÷ " << label(*p) << " |";
        out << "\n|---|---:|---:|---:|";
        for (std::size_t i = 0; i < peers.size(); ++i)
            out << "---:|---:|";
        out << "\n";
        std::vector<std::vector<const Measurement *>> curves;
        for (const Contestant *p : peers)
            curves.push_back(curveOf(r, p));
        for (const Measurement *m : curveOf(r, f)) {
            out << "| " << settingLabel(m->setting) << " | " << sci(m->error) << " | " << m->outcome.fEvals << " | "
                << micro(m->wallSeconds) << " |";
            for (const auto &curve : curves) {
                const auto c = costAt(curve, m->error);
                out << " " << (c ? fixed3(double(m->outcome.fEvals) / c->fEvals) : "—") << " | "
                    << (c ? fixed3(m->wallSeconds / c->wallSeconds) : "—") << " |";
            }
            out << "\n";
        }
    }
}

void printSummary(std::ostream &out, const std::vector<ProblemResults> &all)
{
    out << "\n| problem | kind | FieldLab | peer | matched points | FieldLab's errors | f evals ratio | wall time ratio |"
           " CPU time ratio |\n"
        << "|---|---|---|---|---:|---|---:|---:|---:|\n";
    for (const ProblemResults &r : all)
        for (RunKind kind : kRunKinds)
            for (const Contestant *f : contestantsOf(r, kind, true))
                for (const Contestant *p : contestantsOf(r, kind, false)) {
                    const PairSummary s = summarize(r, f, p);
                    out << "| " << r.problem->name << " | " << runKindName(kind) << " | " << label(*f) << " | "
                        << label(*p) << " | " << s.matched << " | ";
                    if (s.matched == 0) {
                        out << "no overlap | — | — | — |\n";
                        continue;
                    }
                    out << sci(s.errorLo) << " … " << sci(s.errorHi) << " | " << fixed3(std::exp(s.logF / s.matched))
                        << " | " << fixed3(std::exp(s.logT / s.matched)) << " | "
                        << fixed3(std::exp(s.logC / s.matched)) << " |\n";
                }
    out << "\nRatios are geometric means over the matched points, FieldLab ÷ peer: below 1 FieldLab is cheaper."
           " Matched points: FieldLab's work–precision front (errors in [" << sci(kErrorFloor) << ", " << sci(kErrorCeiling)
        << ")) inside the peer's; the peer's cost is interpolated log–log on its own front. On a shared machine the"
           " thread's CPU time is the steadier of the two clocks.\n";
}

void printTargets(std::ostream &out, const std::vector<ProblemResults> &all)
{
    auto line = [&out](const Measurement *m, const std::string &quoted) {
        if (m == nullptr) {
            out << "| (not measured) | | | | | | | |\n";
            return;
        }
        const Outcome &o = m->outcome;
        out << "| " << label(*m->who) << " | " << (o.ok ? sci(m->error) : o.message) << " | " << o.accepted << " | "
            << o.rejected << " | " << o.fEvals << " | " << micro(m->wallSeconds) << " | " << micro(m->cpuSeconds)
            << " | " << quoted << " |\n";
    };
    auto header = [&out] {
        out << "| solver | error | steps | rejected | f evals | wall µs | CPU µs | quoted in the issue |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---|\n";
    };
    auto ok = [](const Measurement *m) { return m != nullptr && m->outcome.ok; };

    // 1. RK4 on the rotation: ns per step on the longest run of the sweep.
    if (measured(all, "rotation")) {
        Setting s;
        s.steps = 0;
        for (const ProblemResults &r : all)
            if (r.problem->name == "rotation")
                for (const Measurement &m : r.measurements)
                    if (m.who->kind == RunKind::FixedStep)
                        s.steps = std::max(s.steps, m.setting.steps);
        out << "\n### 1. RK4, fixed step, rotation (" << settingLabel(s) << " over one period)\n\n"
            << "| solver | ns per step | CPU ns per step | f evals per step | error | quoted in the issue |\n"
            << "|---|---:|---:|---:|---:|---|\n";
        const Measurement *boost = find(all, "rotation", "Boost.Odeint", "runge_kutta4", "", s);
        const Measurement *flIntegrate = find(all, "rotation", "FieldLab", "rk4", "integrate()", s);
        const Measurement *flLoop = find(all, "rotation", "FieldLab", "rk4", "stepper loop", s);
        const Measurement *flNoKernel = find(all, "rotation", "FieldLab", "rk4", "integrate(), no kernel", s);
        const Measurement *gsl = find(all, "rotation", "GSL", "rk4", "", s);
        for (const Measurement *m : {boost, flIntegrate, flLoop, flNoKernel, gsl}) {
            if (!ok(m))
                continue;
            const double steps = double(m->outcome.accepted);
            out << "| " << label(*m->who) << " | " << fixed3(m->wallSeconds * 1e9 / steps) << " | "
                << fixed3(m->cpuSeconds * 1e9 / steps) << " | " << fixed3(double(m->outcome.fEvals) / steps) << " | " << sci(m->error) << " | "
                << (m == boost ? "about 10 ns a step" : "") << " |\n";
        }
        if (ok(boost) && ok(flIntegrate) && ok(flLoop)) {
            // CPU time: on a shared machine the wall clock counts the other processes' turns too.
            out << "\nFieldLab at or below Boost.Odeint in CPU time: through integrate() "
                << verdict(flIntegrate->cpuSeconds <= boost->cpuSeconds) << " ("
                << fixed3(flIntegrate->cpuSeconds / boost->cpuSeconds) << "× in CPU time, "
                << fixed3(flIntegrate->wallSeconds / boost->wallSeconds) << "× in wall time), the stepper loop "
                << verdict(flLoop->cpuSeconds <= boost->cpuSeconds) << " ("
                << fixed3(flLoop->cpuSeconds / boost->cpuSeconds) << "×, "
                << fixed3(flLoop->wallSeconds / boost->wallSeconds) << "×).\n";
        }
    }

    // 2. Arenstorf at atol = rtol = 1e-7.
    if (measured(all, "arenstorf")) {
        Setting s;
        s.rtol = s.atol = 1e-7;
        out << "\n### 2. Arenstorf, one period, atol = rtol = 1e-7\n\n";
        header();
        const Measurement *boost = find(all, "arenstorf", "Boost.Odeint", "runge_kutta_dopri5", "", s);
        const Measurement *fl = find(all, "arenstorf", "FieldLab", "dopri5", "", s);
        line(boost, "1717 f evals, closing error 5.7e-6");
        line(fl, "no more f evals than Hairer's DOPRI5 (1430) for no worse error");
        line(find(all, "arenstorf", "GSL", "rkf45", "", s), "");
        out << "| Hairer's DOPRI5 (quoted, not run here) | | | | 1430 | | | |\n";
        // Hairer's 1996 Fortran DOPRI5 compiled with gfortran and run on this problem outside this
        // program (RESULTS.md): FCN = 1442, 216 accepted steps, closing error 9.16e-6.
        out << "| Hairer's DOPRI5 (run once outside this program) | 9.16e-6 | 216 | 22 | 1442 | | | |\n";
        if (ok(boost) && ok(fl)) {
            const bool met = fl->outcome.fEvals <= 1430 && fl->error <= boost->error;
            out << "\nFieldLab's dopri5: " << fl->outcome.fEvals << " f evals (≤ 1430: "
                << (fl->outcome.fEvals <= 1430 ? "yes" : "no") << "), closing error " << sci(fl->error)
                << " against Boost's " << sci(boost->error) << " (no worse: " << (fl->error <= boost->error ? "yes" : "no")
                << "): " << verdict(met) << ".\n";
            const bool asHairer = fl->outcome.fEvals <= 1442 && fl->error <= 9.165e-6;
            out << "Against Hairer's code as run: " << fl->outcome.fEvals << " f evals (≤ 1442: "
                << (fl->outcome.fEvals <= 1442 ? "yes" : "no") << "), closing error " << sci(fl->error)
                << " (no worse than 9.16e-6: " << (fl->error <= 9.165e-6 ? "yes" : "no") << "): " << verdict(asHairer) << ".\n";
        }
    }

    // The 8th-order pair on Arenstorf, 1e-6 … 1e-12 (issue 19): fewer f evals than dopri5 at tight
    // tolerances, at or below Boost's runge_kutta_fehlberg78 in CPU time at matched error.
    const ProblemResults *arenstorf = nullptr;
    for (const ProblemResults &r : all)
        if (r.problem->name == "arenstorf" && !r.measurements.empty())
            arenstorf = &r;
    const auto contestants = arenstorf ? contestantsOf(*arenstorf, RunKind::Adaptive) : std::vector<const Contestant *>{};
    if (std::any_of(contestants.begin(), contestants.end(), [](const Contestant *c) { return c->method == "dop853"; })) {
        const Contestant *rkf78 = nullptr, *dopri5 = nullptr;
        for (const Contestant *c : contestants) {
            if (c->library == "Boost.Odeint" && c->method == "runge_kutta_fehlberg78")
                rkf78 = c;
            if (c->library == "FieldLab" && c->method == "dopri5" && c->path == "integrate()")
                dopri5 = c;
        }
        const auto rkf78Curve = rkf78 ? curveOf(*arenstorf, rkf78) : std::vector<const Measurement *>{};
        const auto dopri5Curve = dopri5 ? curveOf(*arenstorf, dopri5) : std::vector<const Measurement *>{};
        out << "\n### dop853 on Arenstorf, atol = rtol = 1e-6 … 1e-12\n\n"
            << "| tol | dop853 error | f evals | CPU µs | dopri5 error | f evals | rkf78 error | f evals | CPU µs |"
               " f ÷ dopri5 at its error | f ÷ rkf78 | CPU ÷ rkf78 |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        for (int e = 6; e <= 12; ++e) {
            Setting s;
            s.rtol = s.atol = std::pow(10.0, -e);
            const Measurement *d8 = find(all, "arenstorf", "FieldLab", "dop853", "", s);
            const Measurement *d5 = find(all, "arenstorf", "FieldLab", "dopri5", "integrate()", s);
            const Measurement *f78 = find(all, "arenstorf", "Boost.Odeint", "runge_kutta_fehlberg78", "", s);
            if (!ok(d8))
                continue;
            const auto atDopri5 = costAt(dopri5Curve, d8->error);
            const auto atRkf78 = costAt(rkf78Curve, d8->error);
            out << "| 1e-" << e << " | " << sci(d8->error) << " | " << d8->outcome.fEvals << " | " << micro(d8->cpuSeconds)
                << " | " << (ok(d5) ? sci(d5->error) : "—") << " | " << (ok(d5) ? std::to_string(d5->outcome.fEvals) : "—")
                << " | " << (ok(f78) ? sci(f78->error) : "—") << " | "
                << (ok(f78) ? std::to_string(f78->outcome.fEvals) : "—") << " | " << (ok(f78) ? micro(f78->cpuSeconds) : "—")
                << " | " << (atDopri5 ? fixed3(double(d8->outcome.fEvals) / atDopri5->fEvals) : "—") << " | "
                << (atRkf78 ? fixed3(double(d8->outcome.fEvals) / atRkf78->fEvals) : "—") << " | "
                << (atRkf78 ? fixed3(d8->cpuSeconds / atRkf78->cpuSeconds) : "—") << " |\n";
        }
        out << "\nRatios at matched error: the peer's cost interpolated log–log on its own front at dop853's error"
               " (—: outside the peer's range).\n";
    }

    // 3 and 4. The stiff problems at the issue's tolerances.
    struct Stiff {
        const char *title, *problem;
        double rtol, atol;
        const char *quoted;
    };
    const Stiff stiff[] = {
        {"### 3. vdpol-testset (ε = 1e-6, t = 2), rtol = atol = 1e-6", "vdpol-testset", 1e-6, 1e-6,
         "1060 steps, 6432 f evals, 4.4 ms, error 2e-7"},
        {"### 4. Robertson to t = 1e11, rtol = 1e-6, atol = 1e-10", "robertson", 1e-6, 1e-10,
         "326 steps, 1962 f evals, 0.14 ms, relative error of y1 6e-4"},
    };
    int number = 2;
    for (const Stiff &t : stiff) {
        ++number;
        if (!measured(all, t.problem))
            continue;
        Setting s;
        s.rtol = t.rtol;
        s.atol = t.atol;
        out << "\n" << t.title << "\n\n";
        header();
        const Measurement *boost = find(all, t.problem, "Boost.Odeint", "rosenbrock4", "", s);
        const Measurement *fl = find(all, t.problem, "FieldLab", "radau5", "", s);
        const Measurement *cvode = find(all, t.problem, "CVODE", "BDF", "", s);
        line(boost, t.quoted);
        line(fl, "fewer steps and less time than rosenbrock4 for no worse error");
        line(cvode, "the bar above that");
        line(find(all, t.problem, "GSL", "msbdf", "", s), "");
        auto against = [&](const Measurement *peer, const char *name) {
            if (!ok(fl) || !ok(peer))
                return;
            const bool fewer = fl->outcome.accepted < peer->outcome.accepted;
            const bool faster = fl->wallSeconds < peer->wallSeconds;
            const bool accurate = fl->error <= peer->error;
            out << "- against " << name << ": fewer steps " << (fewer ? "yes" : "no") << " (" << fl->outcome.accepted
                << " vs " << peer->outcome.accepted << "), less time " << (faster ? "yes" : "no") << " ("
                << fixed3(fl->wallSeconds / peer->wallSeconds) << "× in wall time, "
                << fixed3(fl->cpuSeconds / peer->cpuSeconds) << "× in CPU time), no worse error " << (accurate ? "yes" : "no")
                << " (" << sci(fl->error) << " vs " << sci(peer->error) << "): " << verdict(fewer && faster && accurate)
                << "\n";
        };
        out << "\nTarget " << number << ", FieldLab's radau5 at the same tolerance:\n\n";
        against(boost, "Boost.Odeint rosenbrock4");
        against(cvode, "CVODE BDF (the bar above)");
    }
}

namespace {

/// The contestant of kind so named (an empty path: any path).
const Contestant *contestantNamed(const ProblemResults &r, RunKind kind, const std::string &library,
                                  const std::string &method, const std::string &path)
{
    for (const Contestant *c : contestantsOf(r, kind))
        if (c->library == library && c->method == method && (path.empty() || c->path == path))
            return c;
    return nullptr;
}

/// Of who's successful runs, the one with the most accepted steps: where a per-step cost is read.
const Measurement *longestRun(const ProblemResults &r, const Contestant *who)
{
    const Measurement *longest = nullptr;
    for (const Measurement &m : r.measurements)
        if (m.who == who && m.outcome.ok && m.outcome.accepted > 0 &&
            (longest == nullptr || m.outcome.accepted > longest->outcome.accepted))
            longest = &m;
    return longest;
}

const Measurement *atSetting(const ProblemResults &r, const Contestant *who, const Setting &setting)
{
    for (const Measurement &m : r.measurements)
        if (m.who == who && sameSetting(m.setting, setting))
            return &m;
    return nullptr;
}

} // namespace

bool issue18Contestant(const Contestant &c)
{
    if (c.library == "Boost.Odeint")
        return c.method == "runge_kutta4" || c.method == "runge_kutta_dopri5";
    return c.fieldlab && (c.method == "rk4" || c.method == "dopri5") &&
           (c.path == "integrate()" || c.path == "integrate(), typed field" || c.path == "integrate(), reused stepper");
}

bool printIssue18Targets(std::ostream &out, const std::vector<ProblemResults> &all)
{
    out << "\n| target (issue 18) | problem | FieldLab | against | measured | ratio | bound | verdict |\n"
        << "|---|---|---|---|---|---:|---:|---|\n";
    bool allMet = true;
    const auto row = [&](const std::string &target, const std::string &problem, const std::string &who,
                         const std::string &against, const std::string &measured, double ratio, double bound) {
        const bool met = std::isfinite(ratio) && ratio <= bound;
        allMet = allMet && met;
        out << "| " << target << " | " << problem << " | " << who << " | " << against << " | " << measured << " | "
            << fixed3(ratio) << " | " << fixed3(bound) << " | " << (std::isfinite(ratio) ? verdict(met) : "**not measured**")
            << " |\n";
    };
    struct Matched {
        const char *target;
        RunKind kind;
        const char *method, *path, *peerMethod;
    };
    const Matched matched[] = {
        {"RK4 ≤ Boost's CPU at matched error", RunKind::FixedStep, "rk4", "integrate()", "runge_kutta4"},
        {"dopri5 ≤ Boost's CPU at matched error", RunKind::Adaptive, "dopri5", "integrate()", "runge_kutta_dopri5"},
        {"short runs (1 … 64 steps) ≤ Boost's CPU at matched error", RunKind::ShortRun, "rk4",
         "integrate(), reused stepper", "runge_kutta4"},
    };
    struct Typed {
        RunKind kind;
        const char *method;
    };
    const Typed typed[] = {{RunKind::FixedStep, "rk4"}, {RunKind::Adaptive, "dopri5"}};
    for (const char *problem : {"rotation", "arenstorf"}) {
        const ProblemResults *r = nullptr;
        for (const ProblemResults &p : all)
            if (p.problem->name == problem && !p.measurements.empty())
                r = &p;
        for (const Matched &t : matched) {
            if (t.kind == RunKind::ShortRun && (r == nullptr || r->problem->shortStepCounts.empty()))
                continue; // no short runs of this problem: a handful of steps cannot close an orbit
            const Contestant *f = r ? contestantNamed(*r, t.kind, "FieldLab", t.method, t.path) : nullptr;
            const Contestant *peer = r ? contestantNamed(*r, t.kind, "Boost.Odeint", t.peerMethod, "") : nullptr;
            const PairSummary s = f && peer ? summarize(*r, f, peer) : PairSummary{};
            std::string measured = "no matched point";
            if (s.matched > 0)
                measured = "geometric mean of " + std::to_string(s.matched) + " points, errors " + sci(s.errorLo) +
                           " … " + sci(s.errorHi);
            row(t.target, problem, "`" + std::string(t.method) + "`, " + t.path, "Boost.Odeint `" + std::string(t.peerMethod) + "`",
                measured, s.matched > 0 ? std::exp(s.logC / s.matched) : NAN, 1.0);
        }
        for (const Typed &t : typed) {
            const Contestant *typedField =
                r ? contestantNamed(*r, t.kind, "FieldLab", t.method, "integrate(), typed field") : nullptr;
            const Contestant *preset = r ? contestantNamed(*r, t.kind, "FieldLab", t.method, "integrate()") : nullptr;
            const Measurement *p = preset ? longestRun(*r, preset) : nullptr;
            const Measurement *e = p && typedField ? atSetting(*r, typedField, p->setting) : nullptr;
            double ratio = NAN;
            std::string measured = "not measured";
            if (p && e && e->outcome.ok && e->outcome.accepted > 0) {
                const double perStepTyped = e->cpuSeconds / double(e->outcome.accepted);
                const double perStepPreset = p->cpuSeconds / double(p->outcome.accepted);
                ratio = perStepTyped / perStepPreset;
                measured = settingLabel(p->setting) + ": " + fixed3(perStepTyped * 1e9) + " against " +
                           fixed3(perStepPreset * 1e9) + " CPU ns a step";
            }
            row("typed field ≤ 1.5× the compiled preset per step", problem,
                "`" + std::string(t.method) + "`, typed field", "the compiled preset", measured, ratio, 1.5);
        }
    }
    out << "\nRatios in CPU time, FieldLab ÷ the other, measured side by side in this run; at matched error the"
           " geometric mean over FieldLab's front (as in the summary of all pairs). Per step: the preset's longest run and"
           " the typed field's run at the same setting.\n";
    return allMet;
}

} // namespace fieldlab::bench
