#include "fieldlab/integrator.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/methods.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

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
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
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
               " — the field is probably discontinuous or too stiff there";
    case RunStatus::MaxSteps: return "stopped after " + std::to_string(steps) + " steps (max-steps)" + at;
    case RunStatus::NewtonFailure:
        return "Newton iteration did not converge" + at + " (h = " + format(std::abs(h)) + ")";
    case RunStatus::SingularMatrix: return "singular iteration matrix I − hJ" + at + " (h = " + format(std::abs(h)) + ")";
    case RunStatus::Cancelled: return "cancelled" + at;
    case RunStatus::InvalidInput: return "invalid input";
    }
    return {};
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

std::optional<std::string> validateRun(const System &system, const SolverDef &def,
                                       const InitialValueProblem &ivp, const OutputDef &output)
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
    if (!std::isfinite(ivp.t0))
        return std::string("t0: must be a finite number");
    if (!std::isfinite(ivp.t1))
        return std::string("t1: must be a finite number");
    if (ivp.t1 == ivp.t0)
        return std::string("t1: must differ from t0");
    if (output.kind != OutputDef::Kind::EveryStep) {
        if (!(std::isfinite(output.frameInterval) && output.frameInterval > 0))
            return std::string("frames: the frame interval must be a positive number");
        if (std::abs(ivp.t1 - ivp.t0) / output.frameInterval > kMaxFrames)
            return "frames: " + format(std::abs(ivp.t1 - ivp.t0) / output.frameInterval) +
                   " frames is too many (at most " + format(kMaxFrames) + ")";
    }
    return std::nullopt;
}

} // namespace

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
    if (method.fixed)
        method.fixed->reset(n);
    else
        method.adaptive->reset(n);
    const MethodInfo &info = method.fixed ? method.fixed->info() : method.adaptive->info();
    const bool hasDense = method.fixed ? method.fixed->hasDenseOutput() : method.adaptive->hasDenseOutput();

    const double t0 = ivp.t0, t1 = ivp.t1;
    const double direction = t1 > t0 ? 1.0 : -1.0;
    const double span = std::abs(t1 - t0);
    const double hmin = def.hmin;
    const double hmax = std::min(def.hmax, span);

    std::unique_ptr<FrameSampler> sampler;
    const bool frames = output.kind != OutputDef::Kind::EveryStep;
    const bool steps = output.kind != OutputDef::Kind::Frames;
    const bool clampToFrames = frames && output.frameMode == FrameMode::Clamp;
    double lastEmitted = std::numeric_limits<double>::quiet_NaN();
    auto emit = [&observer, &lastEmitted](double t, const Vector &x) {
        observer.onSample(t, x);
        lastEmitted = t;
    };
    if (frames) {
        sampler = std::make_unique<FrameSampler>(t0, t1, output.frameInterval, output.frameMode, emit);
        sampler->start(ivp.x0);
    } else {
        emit(t0, ivp.x0);
    }
    // A step's output: its frames, then its end unless a frame fell exactly on it.
    auto emitStep = [&](const StepSpan &span) {
        if (frames)
            sampler->onStep(span);
        if (steps && lastEmitted != span.tB)
            emit(span.tB, span.xB);
    };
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
    Vector x = ivp.x0, x1(n);
    double h;
    if (method.fixed)
        h = direction * def.h;
    else if (def.h > 0)
        h = direction * std::min(def.h, hmax);
    else if (info.implicit)
        h = direction * std::min({1e-6, hmax, span}); // RADAU5's default first step
    else {
        Vector f0;
        h = direction * initialStep(f, def.tolerance, t0, x, direction, hmax, span, info.order, f0);
        method.adaptive->seedDerivative(t0, x, f0);
    }
    // hmin is the smallest |h| of an adaptive run, the first attempt included (asked for, or
    // RADAU5's 1e-6); hmax (already cut to the span) wins over hmin when the span is shorter.
    if (!method.fixed)
        h = direction * std::min(std::max(std::abs(h), hmin), hmax);

    // Events (bounces): g at the start of the current step, and a guard against Zeno sequences.
    const int eventCount = system.eventCount();
    Vector gStart(eventCount), gEnd(eventCount), xEvent(n);
    if (eventCount > 0)
        system.eventFunctions(t, x, gStart);
    int eventsWithoutProgress = 0;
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
    RunStatus status = RunStatus::Ok;
    double hTry = h;

    while (direction * (t1 - t) > 0) {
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
        if (clampToFrames) {
            const double tf = sampler->nextFrame();
            if (direction * (tNew - tf) > 0 || std::abs(tf - tNew) <= 0.01 * std::abs(hTry)) {
                hTry = tf - t;
                tNew = tf;
                clipped = true;
            }
        }
        if (tNew == t || t + hTry == t) {
            status = RunStatus::StepUnderflow;
            break;
        }
        ++attempts;
        double errorNorm = 0;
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
            if (output.recordSteps)
                observer.onStep({t, hTry, r.accepted, r.errorNorm});
            if (!r.accepted) {
                ++result.stats.rejected;
                if (std::abs(hTry) <= hmin * (1 + 1e-9)) {
                    status = RunStatus::StepUnderflow;
                    break;
                }
                h = direction * std::clamp(std::abs(r.hNext), hmin, hmax);
                continue;
            }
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
        const bool frameDue = frames && direction * (sampler->nextFrame() - tNew) <= 1e-12 * std::abs(tNew - t);
        if (eventCount == 0 && !frameDue) {
            if (steps && lastEmitted != tNew)
                emit(tNew, x1);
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
            StepInterpolant interpolant(stepSpan);
            Vector g(eventCount);
            for (int i = 0; i < eventCount; ++i) {
                if (!(gStart[i] >= 0 && gEnd[i] < 0))
                    continue;
                // Bisection on the step's interpolant: 60 halvings reach the round-off of θ.
                double lo = 0, hi = 1;
                for (int k = 0; k < 60 && hi - lo > 1e-15; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    interpolant.smooth(mid, xEvent);
                    system.eventFunctions(t + mid * (tNew - t), xEvent, g);
                    (g[i] >= 0 ? lo : hi) = mid;
                }
                if (hi < thetaEvent) {
                    thetaEvent = hi;
                    event = i;
                }
            }
            if (event >= 0)
                interpolant.smooth(thetaEvent, xEvent);
        }

        if (event >= 0) {
            const double tEvent = thetaEvent >= 1 ? tNew : t + thetaEvent * (tNew - t);
            const auto dense = stepSpan.dense;
            StepSpan cut{t, tEvent, x, xEvent, {}, stepSpan.derivative};
            if (dense)
                cut.dense = [&dense, thetaEvent](double theta, Vector &out) { dense(theta * thetaEvent, out); };
            if (frames)
                sampler->onStep(cut);
            // Every crossing up to tEvent jumps, not only the first found: of two balls landing
            // together, the one left below the ground would never be seen to cross again.
            system.eventFunctions(tEvent, xEvent, gEnd);
            for (int i = 0; i < eventCount; ++i)
                if (i == event || (gStart[i] >= 0 && gEnd[i] < 0))
                    system.applyEvent(i, tEvent, xEvent);
            eventsWithoutProgress = std::abs(tEvent - t) <= 1e-12 * span ? eventsWithoutProgress + 1 : 0;
            if (steps)
                emit(tEvent, xEvent); // after the jump: the new velocity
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
            if (eventsWithoutProgress >= 3) {
                zeno = true; // bounces accumulating at one instant (a ball coming to rest)
                status = RunStatus::StepUnderflow;
                break;
            }
        } else {
            emitStep(stepSpan);
            advance(tNew, clipped);
            if (eventCount > 0)
                gStart = gEnd;
            eventsWithoutProgress = 0; // a whole step between two events is progress
        }

        if (control != nullptr && control->progress)
            reportProgress();
    }

    result.status = status;
    result.tEnd = t;
    result.message = zeno ? "bounces accumulate at t = " + format(t) +
                                " (the body comes to rest: resting contact is beyond an impact model)"
                          : describe(status, t, hTry, def, attempts);
    result.stats.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
    return result;
}

} // namespace fieldlab
