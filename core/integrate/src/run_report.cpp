#include "run_report.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/methods.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

namespace fieldlab::detail {

namespace {

/// "(1, -2.5)": the first six components, then how many there are.
std::string formatState(const Vector &x)
{
    std::string text = "(";
    const Eigen::Index shown = std::min<Eigen::Index>(x.size(), 6);
    for (Eigen::Index i = 0; i < shown; ++i)
        text += (i > 0 ? ", " : "") + formatNumber(x[i]);
    if (x.size() > shown)
        text += ", … of " + std::to_string(x.size()) + " components";
    return text + ")";
}

/// "f[2] = nan" for the first component of fx that is not finite (NaN only, when nanOnly).
std::optional<std::string> nonFiniteComponent(const Vector &fx, bool nanOnly = false)
{
    for (Eigen::Index i = 0; i < fx.size(); ++i)
        if (nanOnly ? std::isnan(fx[i]) : !std::isfinite(fx[i]))
            return "f[" + std::to_string(i) + "] = " + formatNumber(fx[i]);
    return std::nullopt;
}

/// Whether |x| grows faster than any exponential at (t, x), in the direction of the run: |x| is at
/// least 100 × max(1, |x0|), moving outward, and its e-folding time |x| / |d|x|/dt| is below 1 % of
/// the time elapsed since t0 (an exponential keeps its e-folding time; a blow-up x' ~ x^p, p > 1,
/// shrinks it like |x|^{1−p}).
bool blowsUp(const Vector &x, const Vector &fx, double elapsed, double x0Size, double direction)
{
    const double size = x.stableNorm();
    if (!(std::isfinite(size) && size >= 100 * std::max(1.0, x0Size)))
        return false;
    const double radialSpeed = direction * (x / size).dot(fx); // d|x|/d|t|, +∞ when f overflowed outward
    return radialSpeed > 0 && size / radialSpeed <= 0.01 * elapsed;
}

} // namespace

std::string formatNumber(double v)
{
    if (std::isnan(v))
        return "nan"; // not "-nan": the sign of a NaN (sqrt(−1) sets it) means nothing to a reader
    // printf's %.6g, which to_chars' general format with a precision is defined to give, without
    // the locale and the format parsing.
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6).ptr;
    return std::string(buffer, end);
}

RunStatus statusOf(StepCode code)
{
    switch (code) {
    case StepCode::Ok: return RunStatus::Ok;
    case StepCode::NonFinite: return RunStatus::NonFinite;
    case StepCode::NewtonFailure: return RunStatus::NewtonFailure;
    case StepCode::SingularMatrix: return RunStatus::SingularMatrix;
    }
    return RunStatus::NonFinite;
}

/// What a method whose error test works to a tighter tolerance than the user's (an exponent above
/// 1: rosenbrock23 3/2, bdf 4/3) says when it runs out of steps: the internal tolerance is why it
/// needs more of them (rosenbrock23 on vdpol-testset at 1e-8: 1.7 million, past the default
/// max-steps), and what to do. Empty for the others, and for a fixed step.
std::string tighterWork(const SolverDef &def)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    if (entry == nullptr || !isAdaptive(def, *entry) || !(entry->toleranceExponent > 1))
        return {};
    const bool mixed = def.tolerance.mode == ToleranceMode::Mixed && def.tolerance.rtol > 0;
    // The tolerance that is scaled: rtol, else a Mixed atol with rtol = 0, else the Absolute tol.
    const auto scaledPart = [&](const Tolerance &t) {
        return mixed ? t.rtol : t.mode == ToleranceMode::Mixed ? t.atol : t.tol;
    };
    const double asked = scaledPart(def.tolerance), works = scaledPart(entry->internalTolerance(def.tolerance));
    if (!(works < asked))
        return {};
    return "; " + def.method + " works to " + (mixed ? "rtol' = " : "tol' = ") + formatNumber(works) + " for " +
           formatNumber(asked) + " asked (so that its global error follows the tolerance), which takes more steps at " +
           "order " + std::to_string(entry->info.order) + ": raise max-steps or loosen the tolerance" +
           (entry->info.order <= 2 ? ", or take a higher-order method (rodas4)" : "");
}

std::string describe(RunStatus status, double t, double h, const SolverDef &def, std::int64_t steps)
{
    if (status == RunStatus::Ok) // short enough for the string's own storage: a warm stepper's run allocates nothing
        return "reached t1";
    const std::string at = " at t = " + formatNumber(t);
    switch (status) {
    case RunStatus::Ok: break;
    case RunStatus::NonFinite: return "diverged (non-finite)" + at;
    case RunStatus::StepUnderflow:
        return "step size fell to hmin = " + formatNumber(def.hmin) + at +
               ": the error estimate stays above the tolerance; the field may be discontinuous or stiff there";
    case RunStatus::MaxSteps: return "stopped after " + std::to_string(steps) + " steps (max-steps)" + at + tighterWork(def);
    case RunStatus::NewtonFailure:
        return "Newton iteration did not converge" + at + " (h = " + formatNumber(std::abs(h)) + ")";
    case RunStatus::SingularMatrix: return "singular iteration matrix I − hJ" + at + " (h = " + formatNumber(std::abs(h)) + ")";
    case RunStatus::Cancelled: return "cancelled" + at;
    case RunStatus::InvalidInput: return "invalid input";
    }
    return {};
}

std::string zenoMessage(double t)
{
    return "bounces accumulate at t = " + formatNumber(t) +
           " (the body comes to rest: resting contact is beyond an impact model)";
}

std::pair<RunStatus, std::string> diagnose(const System &system, RunStats &stats, const SolverDef &def,
                                           const InitialValueProblem &ivp, const Stop &stop, std::int64_t attempts)
{
    const bool fails = stop.status == RunStatus::StepUnderflow || stop.status == RunStatus::NonFinite ||
                       stop.status == RunStatus::NewtonFailure || stop.status == RunStatus::SingularMatrix;
    if (!fails)
        return {stop.status, describe(stop.status, stop.t, stop.h, def, attempts)};
    const double direction = ivp.t1 > ivp.t0 ? 1.0 : -1.0;
    if (stop.collapse == Collapse::TimeResolution) {
        std::string text = "time too large for this step: t = " + formatNumber(stop.t) + " has a resolution of " +
                           formatNumber(timeResolution(stop.t, direction)) + ", the step is " + formatNumber(std::abs(stop.h));
        if (stop.shrinking)
            text += " (the steps shrank to it after rejected attempts: the field may be discontinuous or stiff there)";
        return {RunStatus::StepUnderflow, text};
    }
    if (stop.collapse == Collapse::LeftOrthant) {
        Eigen::Index i = 0;
        const double lowest = stop.trial.minCoeff(&i);
        const std::vector<std::string> names = system.variableNames();
        const std::string name = std::size_t(i) < names.size() ? names[std::size_t(i)] : "x[" + std::to_string(i) + "]";
        return {RunStatus::StepUnderflow,
                "the solution left x ≥ 0, which this field keeps (every fᵢ ≥ 0 where xᵢ = 0): " + name +
                    " = " + formatNumber(lowest) + " near t = " + formatNumber(stop.t) +
                    ", where no solution from x0 ≥ 0 can be; the absolute tolerance lets components this small "
                    "change sign: lower atol"};
    }
    const int n = int(stop.x.size());
    Vector fx(n);
    auto field = [&](double t, const Vector &x, Vector &out) {
        ++stats.outputEvals;
        system.evaluate(t, x, out);
    };
    auto notFiniteAt = [](double t, const Vector &x, const std::string &component) {
        return "the field is not finite at t = " + formatNumber(t) + ", x = " + formatState(x) + ": " + component;
    };
    field(stop.t, stop.x, fx);
    const double size = stop.x.stableNorm();
    if (blowsUp(stop.x, fx, std::abs(stop.t - ivp.t0), ivp.x0.stableNorm(), direction))
        return {stop.status == RunStatus::NonFinite ? RunStatus::NonFinite : RunStatus::StepUnderflow,
                "the solution blows up near t = " + formatNumber(stop.t) + " (|x| = " + formatNumber(size) + ")"};
    // Past 1e150 products of components overflow: an infinite or NaN f there is the size of the
    // state (an unstable method's growth), not a point where the field is undefined.
    if (!fx.allFinite() && !(size <= 1e150))
        return {RunStatus::NonFinite, "diverged (non-finite) at t = " + formatNumber(stop.t) + ": f overflows at |x| = " +
                                          formatNumber(size) + " (" + *nonFiniteComponent(fx) + ")"};
    if (auto bad = nonFiniteComponent(fx))
        return {RunStatus::NonFinite, notFiniteAt(stop.t, stop.x, *bad)};
    // f is finite at the state; a finite error estimate means every stage was, too. Otherwise
    // look where the attempt went: its end, the Euler step from the state, and (an implicit
    // method without an analytic Jacobian, up to 64 components) the points of the Evaluator's
    // forward differences x + δⱼeⱼ (Evaluator::differenceIncrement).
    if (stop.status != RunStatus::StepUnderflow || !std::isfinite(stop.errorNorm)) {
        Vector probe(n), fp(n);
        const double tp = stop.t + stop.h;
        const std::string inStep = ", within the step of h = " + formatNumber(std::abs(stop.h)) + " from t = " + formatNumber(stop.t);
        for (int k = 0; k < 2; ++k) {
            probe = k == 0 ? stop.trial : Vector(stop.x + stop.h * fx);
            // Past 1e150 an overflow of f is the probe's size, as at the state (abm4's prediction
            // from a state near 1e303 on stiff decay).
            if (probe.size() != n || !probe.allFinite() || !(probe.stableNorm() <= 1e150))
                continue;
            field(tp, probe, fp);
            if (auto bad = nonFiniteComponent(fp))
                return {RunStatus::NonFinite, notFiniteAt(tp, probe, *bad) + inStep};
        }
        const MethodInfo *info = findMethod(def.method);
        const double floor = isAdaptive(def) ? differenceFloor(def.tolerance) : 0.0;
        if (info != nullptr && info->implicit && !system.hasJacobian() && n <= 64)
            for (int j = 0; j < n; ++j) {
                probe = stop.x;
                probe[j] += Evaluator::differenceIncrement(stop.x[j], floor);
                field(stop.t, probe, fp);
                if (auto bad = nonFiniteComponent(fp))
                    return {RunStatus::NonFinite, notFiniteAt(stop.t, probe, *bad) +
                                                      " (a finite difference of the Jacobian evaluates it there)"};
            }
        if (stop.status == RunStatus::StepUnderflow)
            return {RunStatus::NonFinite, "the field is not finite within h = " + formatNumber(std::abs(stop.h)) +
                                              " of t = " + formatNumber(stop.t) + ", x = " + formatState(stop.x) +
                                              " (a stage of the step evaluated it there)"};
    }
    if (stop.status == RunStatus::NonFinite)
        return {stop.status, "diverged (non-finite) at t = " + formatNumber(stop.t) + ": the step of h = " +
                                 formatNumber(std::abs(stop.h)) + " from |x| = " + formatNumber(size) + " gave a non-finite state"};
    if (stop.status != RunStatus::StepUnderflow)
        return {stop.status, describe(stop.status, stop.t, stop.h, def, attempts)};
    // Round-off bounds every error estimate below by about ε|xᵢ|: a tolerance under 100 ε|xᵢ| is
    // never met. (A relative part rtol ≥ 100 ε keeps the mixed norm clear of this; rtol = 0 or
    // the absolute norm does not.)
    const Tolerance &tol = def.tolerance;
    const double eps = std::numeric_limits<double>::epsilon();
    for (int i = 0; i < n; ++i) {
        const double scale = tol.mode == ToleranceMode::Absolute ? tol.tol : tol.atol + tol.rtol * std::abs(stop.x[i]);
        if (scale < 100 * eps * std::abs(stop.x[i]))
            return {stop.status, "step size fell to hmin = " + formatNumber(def.hmin) + " at t = " + formatNumber(stop.t) +
                                     ": the tolerance " + formatNumber(scale) + " of x[" + std::to_string(i) + "] = " +
                                     formatNumber(stop.x[i]) + " is below its round-off (100 ε |x| = " +
                                     formatNumber(100 * eps * std::abs(stop.x[i])) + "), no step can meet it"};
    }
    return {stop.status, "step size fell to hmin = " + formatNumber(def.hmin) + " at t = " + formatNumber(stop.t) +
                             ": the error estimate stays above the tolerance (" + formatNumber(stop.errorNorm) +
                             " times it at h = hmin); the field may be discontinuous or stiff there"};
}

} // namespace fieldlab::detail
