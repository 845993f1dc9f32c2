#include "fieldlab/integrator.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/event_locator.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/methods.h"
#include "fieldlab/output_policy.h"
#include "fieldlab/zeno_guard.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace fieldlab {

const char *runStatusName(RunStatus status)
{
    switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::NonFinite: return "non-finite";
    case RunStatus::StepUnderflow: return "step-underflow";
    case RunStatus::MaxSteps: return "max-steps";
    case RunStatus::NewtonFailure: return "newton-failure";
    case RunStatus::SingularMatrix: return "singular-matrix";
    case RunStatus::Cancelled: return "cancelled";
    case RunStatus::InvalidInput: return "invalid-input";
    }
    return "invalid-input";
}

void Trajectory::onSample(double t, const Vector &x)
{
    if (dimension == 0)
        dimension = int(x.size());
    times.push_back(t);
    states.insert(states.end(), x.data(), x.data() + x.size());
}

Vector Trajectory::state(std::size_t i) const
{
    return Eigen::Map<const Vector>(states.data() + i * std::size_t(dimension), dimension);
}

namespace {

/// Largest number of frames a run may ask for (bounds memory: 10⁷ frames of a 2-D state ≈ 240 MB).
constexpr double kMaxFrames = 1e7;

std::string format(double v)
{
    if (std::isnan(v))
        return "nan"; // not "-nan": the sign of a NaN (sqrt(−1) sets it) means nothing to a reader
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

/// "(1, -2.5)": the first six components, then how many there are.
std::string formatState(const Vector &x)
{
    std::string text = "(";
    const Eigen::Index shown = std::min<Eigen::Index>(x.size(), 6);
    for (Eigen::Index i = 0; i < shown; ++i)
        text += (i > 0 ? ", " : "") + format(x[i]);
    if (x.size() > shown)
        text += ", … of " + std::to_string(x.size()) + " components";
    return text + ")";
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

std::string describe(RunStatus status, double t, double h, const SolverDef &def, std::int64_t steps)
{
    const std::string at = " at t = " + format(t);
    switch (status) {
    case RunStatus::Ok: return "reached t = " + format(t);
    case RunStatus::NonFinite: return "diverged (non-finite)" + at;
    case RunStatus::StepUnderflow:
        return "step size fell to hmin = " + format(def.hmin) + at +
               ": the error estimate stays above the tolerance; the field may be discontinuous or stiff there";
    case RunStatus::MaxSteps: return "stopped after " + std::to_string(steps) + " steps (max-steps)" + at;
    case RunStatus::NewtonFailure:
        return "Newton iteration did not converge" + at + " (h = " + format(std::abs(h)) + ")";
    case RunStatus::SingularMatrix: return "singular iteration matrix I − hJ" + at + " (h = " + format(std::abs(h)) + ")";
    case RunStatus::Cancelled: return "cancelled" + at;
    case RunStatus::InvalidInput: return "invalid input";
    }
    return {};
}

/// How the loop saw the steps collapse; diagnose() looks closer.
enum class Collapse {
    None,
    TimeResolution, ///< t + h == t: the step is below the spacing of the doubles at t
    ErrorAtHmin,    ///< an attempt of |h| = hmin was rejected
    LeftOrthant,    ///< an attempt of |h| = hmin left the non-negative orthant the field keeps
};

/// Where and how a run stopped early, as the loop left it.
struct Stop {
    RunStatus status;
    Collapse collapse;
    double t;              ///< the last accepted time
    const Vector &x;       ///< the last accepted state
    double h;              ///< signed size of the attempt that failed
    const Vector &trial;   ///< that attempt's end, whatever the method left there
    double errorNorm;      ///< its scaled error (adaptive methods), NaN where there is none
    bool shrinking;        ///< the attempts before it were rejected
};

/// "f[2] = nan" for the first component of fx that is not finite (NaN only, when nanOnly).
std::optional<std::string> nonFiniteComponent(const Vector &fx, bool nanOnly = false)
{
    for (Eigen::Index i = 0; i < fx.size(); ++i)
        if (nanOnly ? std::isnan(fx[i]) : !std::isfinite(fx[i]))
            return "f[" + std::to_string(i) + "] = " + format(fx[i]);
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

/// Names the cause of an early stop (METHODS.md §9): a field that is not finite (where, and the
/// component), a solution that blows up, a time too large for the step, a tolerance below the
/// round-off of the state; what remains is the error estimate staying above the tolerance. The
/// evaluations of f it makes are counted as output evaluations, not as the method's cost.
std::pair<RunStatus, std::string> diagnose(const System &system, RunStats &stats, const SolverDef &def,
                                           const InitialValueProblem &ivp, const Stop &stop, std::int64_t attempts)
{
    const bool fails = stop.status == RunStatus::StepUnderflow || stop.status == RunStatus::NonFinite ||
                       stop.status == RunStatus::NewtonFailure || stop.status == RunStatus::SingularMatrix;
    if (!fails)
        return {stop.status, describe(stop.status, stop.t, stop.h, def, attempts)};
    const double direction = ivp.t1 > ivp.t0 ? 1.0 : -1.0;
    if (stop.collapse == Collapse::TimeResolution) {
        std::string text = "time too large for this step: t = " + format(stop.t) + " has a resolution of " +
                           format(timeResolution(stop.t, direction)) + ", the step is " + format(std::abs(stop.h));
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
                    " = " + format(lowest) + " near t = " + format(stop.t) +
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
        return "the field is not finite at t = " + format(t) + ", x = " + formatState(x) + ": " + component;
    };
    field(stop.t, stop.x, fx);
    const double size = stop.x.stableNorm();
    if (blowsUp(stop.x, fx, std::abs(stop.t - ivp.t0), ivp.x0.stableNorm(), direction))
        return {stop.status == RunStatus::NonFinite ? RunStatus::NonFinite : RunStatus::StepUnderflow,
                "the solution blows up near t = " + format(stop.t) + " (|x| = " + format(size) + ")"};
    // Past 1e150 products of components overflow: an infinite or NaN f there is the size of the
    // state (an unstable method's growth), not a point where the field is undefined.
    if (!fx.allFinite() && !(size <= 1e150))
        return {RunStatus::NonFinite, "diverged (non-finite) at t = " + format(stop.t) + ": f overflows at |x| = " +
                                          format(size) + " (" + *nonFiniteComponent(fx) + ")"};
    if (auto bad = nonFiniteComponent(fx))
        return {RunStatus::NonFinite, notFiniteAt(stop.t, stop.x, *bad)};
    // f is finite at the state; a finite error estimate means every stage was, too. Otherwise
    // look where the attempt went: its end, the Euler step from the state, and (an implicit
    // method without an analytic Jacobian, up to 64 components) the points of the Evaluator's
    // forward differences x + δⱼeⱼ (Evaluator::differenceIncrement).
    if (stop.status != RunStatus::StepUnderflow || !std::isfinite(stop.errorNorm)) {
        Vector probe(n), fp(n);
        const double tp = stop.t + stop.h;
        const std::string inStep = ", within the step of h = " + format(std::abs(stop.h)) + " from t = " + format(stop.t);
        for (int k = 0; k < 2; ++k) {
            probe = k == 0 ? stop.trial : Vector(stop.x + stop.h * fx);
            if (probe.size() != n || !probe.allFinite())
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
            return {RunStatus::NonFinite, "the field is not finite within h = " + format(std::abs(stop.h)) +
                                              " of t = " + format(stop.t) + ", x = " + formatState(stop.x) +
                                              " (a stage of the step evaluated it there)"};
    }
    if (stop.status == RunStatus::NonFinite)
        return {stop.status, "diverged (non-finite) at t = " + format(stop.t) + ": the step of h = " +
                                 format(std::abs(stop.h)) + " from |x| = " + format(size) + " gave a non-finite state"};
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
            return {stop.status, "step size fell to hmin = " + format(def.hmin) + " at t = " + format(stop.t) +
                                     ": the tolerance " + format(scale) + " of x[" + std::to_string(i) + "] = " +
                                     format(stop.x[i]) + " is below its round-off (100 ε |x| = " +
                                     format(100 * eps * std::abs(stop.x[i])) + "), no step can meet it"};
    }
    return {stop.status, "step size fell to hmin = " + format(def.hmin) + " at t = " + format(stop.t) +
                             ": the error estimate stays above the tolerance (" + format(stop.errorNorm) +
                             " times it at h = hmin); the field may be discontinuous or stiff there"};
}

/// Hairer's starting step (HINIT of DOPRI5): h ≈ (0.01 / max(‖f'‖, ‖f‖))^{1/p}, with the
/// weighted Euclidean norms of the code; costs two evaluations, and leaves f0 = f(t0, x0) for
/// the method's first stage.
double initialStep(Evaluator &f, const Tolerance &tol, double t0, const Vector &x0, double direction,
                   double hmax, double span, int order, Vector &f0)
{
    const int n = int(x0.size());
    Vector f1(n), x1(n);
    f0.resize(n);
    f.f(t0, x0, f0);
    if (!f0.allFinite())
        return std::min(1e-6, span); // the run stops before its first step (the caller checks f0)
    auto sumOfSquares = [&](const Vector &v) {
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            const double r = v[i] * tol.weight(x0[i]);
            sum += r * r;
        }
        return sum;
    };
    const double dnf = sumOfSquares(f0), dny = sumOfSquares(x0);
    double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
    h = std::min({h, hmax, span});
    if (!std::isfinite(h) || h <= 0)
        return std::min(1e-6, span);
    x1 = x0 + (direction * h) * f0;
    f.f(t0 + direction * h, x1, f1);
    const double der2 = std::sqrt(sumOfSquares(f1 - f0)) / h;
    const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
    const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der12, 1.0 / order);
    h = std::min({100 * h, h1, hmax, span});
    return std::isfinite(h) && h > 0 ? h : std::min(1e-6, span);
}

} // namespace

double timeResolution(double t, double direction)
{
    return std::abs(std::nextafter(t, direction * std::numeric_limits<double>::infinity()) - t);
}

std::optional<std::string> validateTimeSpan(double t0, double t1)
{
    if (!std::isfinite(t0))
        return std::string("t0: must be a finite number");
    if (!std::isfinite(t1))
        return std::string("t1: must be a finite number");
    if (t1 == t0)
        return std::string("t1: must differ from t0");
    if (!std::isfinite(t1 - t0))
        return "t1: the span t1 − t0 overflows a double (t0 = " + format(t0) + ", t1 = " + format(t1) + ")";
    return std::nullopt;
}

std::optional<std::string> validateFrames(double t0, double t1, const OutputDef &output)
{
    if (output.kind == OutputDef::Kind::EveryStep)
        return std::nullopt;
    const double interval = output.frameInterval;
    if (!(std::isfinite(interval) && interval > 0))
        return std::string("frames: the frame interval must be a positive number");
    if (std::abs(t1 - t0) / interval > kMaxFrames)
        return "frames: " + format(std::abs(t1 - t0) / interval) + " frames is too many (at most " +
               format(kMaxFrames) + ")";
    // Frame times t0 + kΔ are rounded to the doubles near t: below a few of their spacings, two
    // frames would round to one time (or out of order).
    const double resolution = timeResolution(std::max(std::abs(t0), std::abs(t1)));
    if (interval < 4 * resolution)
        return "frames: the interval " + format(interval) + " is too short for times near " +
               format(std::max(std::abs(t0), std::abs(t1))) + ", whose resolution is " + format(resolution) +
               " (at least " + format(4 * resolution) + ")";
    return std::nullopt;
}

std::optional<std::string> validateRun(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                                       const OutputDef &output)
{
    if (auto problem = validateSolverDef(def))
        return problem;
    if (auto problem = denseMethodProblem(def, system))
        return problem;
    const int n = system.dimension();
    if (ivp.x0.size() != n)
        return "x0: has " + std::to_string(ivp.x0.size()) + " components, the field has " + std::to_string(n);
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(ivp.x0[i]))
            return "x0[" + std::to_string(i) + "]: must be a finite number";
    if (auto problem = validateTimeSpan(ivp.t0, ivp.t1))
        return problem;
    return validateFrames(ivp.t0, ivp.t1, output);
}

RunResult integrate(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                    const OutputDef &output, Observer &observer, RunControl *control)
{
    const auto clockStart = std::chrono::steady_clock::now();
    RunResult result;
    result.tEnd = ivp.t0;
    if (auto problem = validateRun(system, def, ivp, output)) {
        result.status = RunStatus::InvalidInput;
        result.message = *problem;
        return result;
    }

    MethodInstance method = makeMethod(def, &system);
    const int n = system.dimension();
    Evaluator f(system, result.stats);
    if (isAdaptive(def))
        f.setDifferenceFloor(differenceFloor(def.tolerance));
    if (method.fixed)
        method.fixed->reset(n);
    else
        method.adaptive->reset(n);
    const MethodInfo &info = method.fixed ? method.fixed->info() : method.adaptive->info();
    const bool hasDense = method.fixed ? method.fixed->hasDenseOutput() : method.adaptive->hasDenseOutput();

    // Events are one-sided (System::eventCount): a start on the forbidden side (a particle below
    // a ground) would never be seen to cross, and passing through is no answer, so it is refused.
    if (system.eventCount() > 0) {
        if (std::string side = system.forbiddenSide(ivp.t0, ivp.x0); !side.empty()) {
            result.status = RunStatus::InvalidInput;
            result.message = std::move(side);
            return result;
        }
    }

    const double t0 = ivp.t0, t1 = ivp.t1;
    const double direction = t1 > t0 ? 1.0 : -1.0;
    const double span = std::abs(t1 - t0);
    const double hmin = def.hmin;
    const double hmax = std::min(def.hmax, span);

    OutputPolicy samples(output, t0, t1, observer);
    samples.start(t0, ivp.x0);
    // The interpolants of a step, built once for the run (a std::function per step cost more
    // than a 2-D RK4 step's arithmetic) and handed to a StepSpan only when it is used.
    std::function<void(double, Vector &)> dense;
    if (hasDense && method.fixed)
        dense = [&method](double theta, Vector &out) { method.fixed->denseOutput(theta, out); };
    else if (hasDense)
        dense = [&method](double theta, Vector &out) { method.adaptive->denseOutput(theta, out); };
    // The end derivatives a Hermite frame needs are the output's cost, not the method's: they
    // are not counted, so that f_evals is the same whatever the frames (METHODS.md §2).
    const std::function<void(double, const Vector &, Vector &)> derivative =
        [&system, &result](double tt, const Vector &xx, Vector &d) {
            ++result.stats.outputEvals;
            system.evaluate(tt, xx, d);
        };

    double t = t0;
    Vector x = ivp.x0, x1 = Vector::Zero(n);
    double h;
    bool notFiniteAtStart = false;
    if (method.fixed)
        h = direction * def.h;
    else if (def.h > 0)
        h = direction * std::min(def.h, hmax);
    else if (const double first = findMethodEntry(def.method)->firstStep; first > 0)
        h = direction * std::min({first, hmax, span}); // the method's own first step (RADAU5's 1e-6)
    else {
        Vector f0;
        h = direction * initialStep(f, def.tolerance, t0, x, direction, hmax, span, info.order, f0);
        method.adaptive->seedDerivative(t0, x, f0);
        notFiniteAtStart = !f0.allFinite(); // every stage of an explicit method starts from f0
    }
    // An automatic first step is a guess: far from 0 it starts no shorter than 64 spacings of the
    // doubles at t0 (16 at 1e17), which t + h can resolve; the controller shrinks it if it must.
    if (!method.fixed && def.h == 0)
        h = direction * std::max(std::abs(h), std::min(64 * timeResolution(t0, direction), hmax));
    // hmin is the smallest |h| of an adaptive run, the first attempt included (asked for, or
    // RADAU5's 1e-6); hmax (already cut to the span) wins over hmin when the span is shorter.
    if (!method.fixed)
        h = direction * std::min(std::max(std::abs(h), hmin), hmax);

    // A field that keeps the non-negative orthant, started in it and run forward with error control,
    // must stay within the tolerance of it (System::keepsNonNegative). Backward in time the orthant
    // is not invariant (x' = −x leaves it), and fixed steps have no tolerance to measure by.
    const bool nonNegative = !method.fixed && direction > 0 && system.keepsNonNegative() && ivp.x0.minCoeff() >= 0;
    bool leftOrthantLast = false; // the last attempt was rejected for leaving it
    // How far x1 is out of the orthant, in the tolerance's norm (> 1: beyond it).
    Vector below(nonNegative ? n : 0); // no allocation for the runs that never measure it
    const auto orthantExcess = [&](const Vector &from, const Vector &to) {
        below = to.cwiseMin(0.0);
        return def.tolerance.errorNorm(below, from, to);
    };

    // Events (bounces): g at the start of the current step, and a guard against Zeno sequences.
    const int eventCount = system.eventCount();
    Vector gStart(eventCount), gEnd(eventCount), xEvent(n);
    if (eventCount > 0)
        system.eventFunctions(t, x, gStart);
    ZenoGuard zenoGuard(span);
    bool zeno = false;

    // Fixed steps sit on a grid: step i starts at tGrid + i·h, computed rather than summed (a sum
    // of N steps is off by up to N·ε·|t|, and its last step carries all of it). The grid restarts
    // where a step is cut short: at a clamped frame and at an event.
    double tGrid = t0;
    std::int64_t gridIndex = 0;

    std::int64_t attempts = 0;
    double nextProgress = 1.0 / 64;
    // The step to tNew is kept: a whole step moves along the grid, a cut one restarts it there.
    auto advance = [&](double tNew, bool cut) {
        if (cut) {
            tGrid = tNew;
            gridIndex = 0;
        } else {
            ++gridIndex;
        }
        t = tNew;
        x.swap(x1);
    };
    auto reportProgress = [&] {
        const double done = std::abs(t - t0) / span;
        if (done >= nextProgress) {
            control->progress(std::min(done, 1.0));
            nextProgress = std::floor(done * 64 + 1) / 64;
        }
    };
    RunStatus status = notFiniteAtStart ? RunStatus::NonFinite : RunStatus::Ok;
    double hTry = h;
    Collapse collapse = Collapse::None;
    double errorNorm = std::numeric_limits<double>::quiet_NaN();
    bool shrinking = false; // the last attempt was rejected

    while (status == RunStatus::Ok && direction * (t1 - t) > 0) {
        if (control != nullptr && control->cancel.load(std::memory_order_relaxed)) {
            status = RunStatus::Cancelled;
            break;
        }
        if (attempts >= def.maxSteps) {
            status = RunStatus::MaxSteps;
            break;
        }
        const double remaining = direction * (t1 - t);
        hTry = h;
        double tNew = method.fixed ? tGrid + double(gridIndex + 1) * h : t + hTry;
        bool clipped = false;
        // Land exactly on t1, and never leave a sliver of less than 1 % of a step.
        if (std::abs(hTry) * 1.01 >= remaining) {
            hTry = direction * remaining;
            tNew = t1;
            clipped = true;
        }
        if (samples.clampsToFrames()) {
            const double tf = samples.nextFrame();
            if (direction * (tNew - tf) > 0 || std::abs(tf - tNew) <= 0.01 * std::abs(hTry)) {
                hTry = tf - t;
                tNew = tf;
                clipped = true;
            }
        }
        if (tNew == t || t + hTry == t) {
            status = RunStatus::StepUnderflow;
            collapse = leftOrthantLast ? Collapse::LeftOrthant : Collapse::TimeResolution;
            break;
        }
        ++attempts;
        errorNorm = method.fixed ? 0.0 : std::numeric_limits<double>::quiet_NaN();
        if (method.fixed) {
            const StepCode code = method.fixed->step(f, t, x, hTry, x1, nullptr);
            if (code != StepCode::Ok) {
                status = statusOf(code);
                break;
            }
            method.fixed->accept();
        } else {
            const TryResult r = method.adaptive->tryStep(f, t, x, hTry, x1);
            errorNorm = r.errorNorm;
            if (r.code != StepCode::Ok) {
                status = statusOf(r.code);
                break;
            }
            // Out of an invariant orthant by more than the tolerance: the exact solution cannot be
            // there, so the step is wrong whatever its error estimate says (rejected, retried at half
            // the step). Nothing is projected back: a projection would also stabilise an explicit
            // method on a stiff component that decays to 0, and hide the lesson of its step limit.
            const bool leftOrthant = r.accepted && nonNegative && orthantExcess(x, x1) > 1;
            const bool accepted = r.accepted && !leftOrthant;
            leftOrthantLast = leftOrthant;
            if (output.recordSteps)
                observer.onStep({t, hTry, accepted, r.errorNorm});
            if (!accepted) {
                ++result.stats.rejected;
                if (std::abs(hTry) <= hmin * (1 + 1e-9)) {
                    status = RunStatus::StepUnderflow;
                    collapse = leftOrthant ? Collapse::LeftOrthant : Collapse::ErrorAtHmin;
                    break;
                }
                h = direction * std::clamp(leftOrthant ? std::abs(hTry) / 2 : std::abs(r.hNext), hmin, hmax);
                shrinking = true;
                continue;
            }
            shrinking = false;
            const double proposed = std::clamp(std::abs(r.hNext), hmin, hmax);
            // A step shortened to meet t1 or a frame says nothing against the longer one.
            h = direction * (clipped ? std::max(proposed, std::min(std::abs(h), hmax)) : proposed);
        }
        if (!x1.allFinite()) {
            status = RunStatus::NonFinite;
            break;
        }
        ++result.stats.accepted;
        if (method.fixed && output.recordSteps)
            observer.onStep({t, hTry, true, errorNorm});

        // A step with no event function and no frame inside it needs no interpolant: its end is
        // its whole output (FrameSampler::onStep would find nothing due either).
        if (eventCount == 0 && !samples.frameDue(t, tNew, direction)) {
            samples.stepEnd(tNew, x1);
            advance(tNew, clipped);
            if (control != nullptr && control->progress)
                reportProgress();
            continue;
        }
        StepSpan stepSpan{t, tNew, x, x1, dense, derivative};

        // An event inside the step cuts it at the crossing, applies the jump, and restarts there.
        int event = -1;
        double thetaEvent = 1;
        if (eventCount > 0) {
            system.eventFunctions(tNew, x1, gEnd);
            const EventCrossing crossing = locateEvent(system, stepSpan, gStart, gEnd, xEvent);
            event = crossing.event;
            thetaEvent = crossing.theta;
        }

        if (event >= 0) {
            const double tEvent = thetaEvent >= 1 ? tNew : t + thetaEvent * (tNew - t);
            const auto dense = stepSpan.dense;
            StepSpan cut{t, tEvent, x, xEvent, {}, stepSpan.derivative};
            if (dense)
                cut.dense = [&dense, thetaEvent](double theta, Vector &out) { dense(theta * thetaEvent, out); };
            samples.framesUpTo(cut);
            // Every crossing up to tEvent jumps, not only the first found: of two balls landing
            // together, the one left below the ground would never be seen to cross again.
            system.eventFunctions(tEvent, xEvent, gEnd);
            for (int i = 0; i < eventCount; ++i)
                if (i == event || (gStart[i] >= 0 && gEnd[i] < 0)) {
                    system.applyEvent(i, tEvent, xEvent);
                    zeno = zenoGuard.onEvent(i, tEvent) || zeno;
                }
            samples.afterJump(tEvent, xEvent); // after the jump: the new velocity
            t = tEvent;
            x = xEvent;
            tGrid = tEvent;
            gridIndex = 0;
            // The state jumped: FSAL derivatives, Jacobians and extrapolations are no longer valid.
            if (method.fixed)
                method.fixed->reset(n);
            else
                method.adaptive->reset(n);
            system.eventFunctions(t, x, gStart);
            if (zeno) { // impacts accumulating at t∞ (a ball coming to rest): see ZenoGuard
                status = RunStatus::StepUnderflow;
                break;
            }
        } else {
            samples.step(stepSpan);
            advance(tNew, clipped);
            if (eventCount > 0) {
                gStart = gEnd;
                zenoGuard.wholeStep(); // a whole step between two events is progress
            }
        }

        if (control != nullptr && control->progress)
            reportProgress();
    }

    result.status = status;
    result.tEnd = t;
    result.message = zeno ? "bounces accumulate at t = " + format(t) +
                                " (the body comes to rest: resting contact is beyond an impact model)"
                          : describe(status, t, hTry, def, attempts);
    if (!zeno && status != RunStatus::Ok)
        std::tie(result.status, result.message) =
            diagnose(system, result.stats, def, ivp, {status, collapse, t, x, hTry, x1, errorNorm, shrinking}, attempts);
    result.stats.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
    return result;
}

} // namespace fieldlab
