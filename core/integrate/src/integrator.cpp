#include "fieldlab/integrator.h"
#include "fieldlab/controlled_stepper.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/event_locator.h"
#include "fieldlab/output_policy.h"
#include "fieldlab/step_kernel.h"
#include "fieldlab/zeno_guard.h"
#include "initial_step.h"
#include "run_report.h"

#include <chrono>
#include <cmath>
#include <limits>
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

using namespace detail;
using Clock = std::chrono::steady_clock;

/// Fixed steps sit on a grid: step i starts at origin + i·h, computed rather than summed (a sum
/// of N steps is off by up to N·ε·|t|, and its last step carries all of it). The grid restarts
/// where a step is cut short (at t1, a clamped frame, an event), and after every adaptive step,
/// whose next step then ends at origin + 1·h = t + h.
class StepGrid {
public:
    StepGrid(double t0, bool kept) : m_origin(t0), m_kept(kept) {}
    /// The end of the next step of h.
    double next(double h) const { return m_origin + double(m_index + 1) * h; }
    /// The step to tNew is kept: a whole step moves along the grid, a cut one restarts it there.
    void advance(double tNew, bool cut)
    {
        if (cut || !m_kept)
            restartAt(tNew);
        else
            ++m_index;
    }
    void restartAt(double t)
    {
        m_origin = t;
        m_index = 0;
    }
    /// Where the grid restarted, and the steps made since: the current time is origin + index·h.
    double origin() const { return m_origin; }
    std::int64_t index() const { return m_index; }
    /// `count` whole steps of h made at once (gridSteps); returns the time they end at.
    double advanceWhole(std::int64_t count, double h)
    {
        m_index += count;
        return m_origin + double(m_index) * h;
    }

private:
    double m_origin;
    std::int64_t m_index = 0;
    bool m_kept;
};

/// Calls RunControl::progress each 1/64 of the span.
class Progress {
public:
    Progress(RunControl *control, double t0, double span)
        : m_control(control != nullptr && control->progress ? control : nullptr), m_t0(t0), m_span(span)
    {
    }
    void at(double t)
    {
        if (m_control == nullptr)
            return;
        const double done = std::abs(t - m_t0) / m_span;
        if (done >= m_next) {
            m_control->progress(std::min(done, 1.0));
            m_next = std::floor(done * 64 + 1) / 64;
        }
    }

private:
    RunControl *m_control;
    double m_t0, m_span;
    double m_next = 1.0 / 64;
};

/// A field that keeps the non-negative orthant, started in it and run forward with error control,
/// must stay within the tolerance of it (System::keepsNonNegative). Backward in time the orthant
/// is not invariant (x' = −x leaves it), and fixed steps have no tolerance to measure by.
class OrthantCheck {
public:
    /// below: the run's buffer for min(x, 0).
    OrthantCheck(const System &system, const SolverDef &def, const InitialValueProblem &ivp, bool fixedStep, Vector &below)
        : m_tolerance(def.tolerance),
          m_active(!fixedStep && ivp.t1 > ivp.t0 && system.keepsNonNegative() && ivp.x0.minCoeff() >= 0),
          m_below(below)
    {
    }
    /// Whether it checks the steps at all.
    bool active() const { return m_active; }
    /// Whether the step from `from` to `to` left the orthant by more than the tolerance.
    bool left(const Vector &from, const Vector &to)
    {
        if (!m_active)
            return false;
        m_below = to.cwiseMin(0.0);
        return m_tolerance.errorNorm(m_below, from, to) > 1;
    }

private:
    const Tolerance &m_tolerance;
    bool m_active;
    Vector &m_below;
};

/// The events of a run (bounces): g at the start of the current step, and the guard against Zeno
/// sequences (ZenoGuard), in the buffers of the run's stepper.
class Events {
public:
    Events(const System &system, double t, const Vector &x, double span, ControlledStepper::LoopBuffers &buffers)
        : m_system(system), m_count(system.eventCount()), m_gStart(buffers.gStart), m_gEnd(buffers.gEnd),
          m_xEvent(buffers.xEvent), m_search(buffers.eventSearch), m_zenoGuard(buffers.zenoGuard)
    {
        m_zenoGuard.restart(span);
        if (m_count == 0)
            return; // nothing to size without events
        m_gStart.resize(m_count);
        m_gEnd.resize(m_count);
        m_xEvent.resize(system.dimension());
        system.eventFunctions(t, x, m_gStart);
    }
    bool any() const { return m_count > 0; }
    bool zeno() const { return m_zeno; }

    /// The first crossing within span (an event function going from g ≥ 0 to g < 0), or −1.
    EventCrossing locate(const StepSpan &span)
    {
        m_system.eventFunctions(span.tB, span.xB, m_gEnd);
        return locateEvent(m_system, span, m_gStart, m_gEnd, m_xEvent, m_search);
    }

    /// Cuts span at crossing, gives the frames up to it, applies the jumps and restarts (t, x)
    /// there; false when the impacts accumulate (a Zeno sequence).
    bool cut(const StepSpan &span, const EventCrossing &crossing, OutputPolicy &samples, double &t, Vector &x)
    {
        const double tEvent = crossing.theta >= 1 ? span.tB : span.tA + crossing.theta * (span.tB - span.tA);
        const auto &dense = span.dense;
        StepSpan cut{span.tA, tEvent, span.xA, m_xEvent, {}, span.derivative};
        if (dense)
            cut.dense = [&dense, theta = crossing.theta](double th, Vector &out) { dense(th * theta, out); };
        samples.framesUpTo(cut);
        // Every crossing up to tEvent jumps, not only the first found: of two balls landing
        // together, the one left below the ground would never be seen to cross again.
        m_system.eventFunctions(tEvent, m_xEvent, m_gEnd);
        for (int i = 0; i < m_count; ++i)
            if (i == crossing.event || (m_gStart[i] >= 0 && m_gEnd[i] < 0)) {
                m_system.applyEvent(i, tEvent, m_xEvent);
                m_zeno = m_zenoGuard.onEvent(i, tEvent) || m_zeno;
            }
        samples.afterJump(tEvent, m_xEvent); // after the jump: the new velocity
        t = tEvent;
        x = m_xEvent;
        m_system.eventFunctions(t, x, m_gStart);
        return !m_zeno;
    }

    /// A whole step without a crossing: its end is the next step's start.
    void wholeStep()
    {
        if (m_count == 0)
            return;
        m_gStart = m_gEnd;
        m_zenoGuard.wholeStep(); // a whole step between two events is progress
    }

private:
    const System &m_system;
    int m_count;
    Vector &m_gStart, &m_gEnd, &m_xEvent;
    EventScratch &m_search;
    ZenoGuard &m_zenoGuard;
    bool m_zeno = false;
};

/// The next attempt from t with the run's step h: cut to land exactly on t1 (never leaving a
/// sliver of less than 1 % of a step) and, when frames clamp the steps, on the next frame.
struct Attempt {
    double hTry;
    double tNew;
    bool clipped;
};
Attempt nextAttempt(double t, double h, double t1, double direction, const StepGrid &grid,
                    const OutputPolicy &samples)
{
    Attempt a{h, grid.next(h), false};
    if (attemptReaches(std::abs(a.hTry), t, t1, direction))
        a = {direction * (direction * (t1 - t)), t1, true};
    if (samples.clampsToFrames()) {
        const double tf = samples.nextFrame();
        if (direction * (a.tNew - tf) > 0 || std::abs(tf - a.tNew) <= 0.01 * std::abs(a.hTry))
            a = {tf - t, tf, true};
    }
    return a;
}

/// At most this many steps go to the method in one call, between two looks at cancel and progress.
constexpr std::int64_t kGridChunk = 1 << 14;

/// How many whole steps of h from t the loop can hand to the method at once (gridSteps): steps
/// nothing needs to see one by one — the output keeps no step ends, no event can cut them — that
/// end two steps short of t1 and of the next frame, where nextAttempt may clip and a frame wants
/// its step's interpolant.
std::int64_t wholeGridSteps(double t, double h, double t1, double direction, const OutputPolicy &samples,
                            std::int64_t stepsLeft)
{
    double limit = direction * (t1 - t);
    if (samples.hasFrames())
        limit = std::min(limit, direction * (samples.nextFrame() - t));
    const double room = limit / std::abs(h);
    if (!(room > 3))
        return 0;
    return std::min({std::int64_t(std::min(room, double(kGridChunk) + 2)) - 2, stepsLeft, kGridChunk});
}

/// What became of an accepted step given to the output.
enum class StepEnd {
    Whole,  ///< its end is the next step's start
    Jumped, ///< an event cut it: (t, x) is the state after the jump
    Zeno,   ///< as Jumped, and the impacts accumulate (ZenoGuard)
};

/// The interpolants of a step, built once for the run (a std::function per step cost more than a
/// 2-D RK4 step's arithmetic) and handed to a StepSpan only when it is used.
struct Interpolants {
    std::function<void(double, Vector &)> dense;
    std::function<void(double, const Vector &, Vector &)> derivative;
};

/// Gives the accepted step from (t, x) to (tNew, x1) to the output, cut at the first event inside
/// it. A step with no event function and no frame inside it needs no interpolant: its end is its
/// whole output (FrameSampler::onStep would find nothing due either).
StepEnd giveStep(Events &events, OutputPolicy &samples, const Interpolants &interpolants, double direction,
                 double &t, double tNew, Vector &x, const Vector &x1)
{
    if (!events.any() && !samples.frameDue(t, tNew, direction)) {
        samples.stepEnd(tNew, x1);
        return StepEnd::Whole;
    }
    const StepSpan span{t, tNew, x, x1, interpolants.dense, interpolants.derivative};
    // An event inside the step cuts it at the crossing, applies the jump, and restarts there.
    if (const EventCrossing crossing = events.any() ? events.locate(span) : EventCrossing{}; crossing.event >= 0)
        return events.cut(span, crossing, samples, t, x) ? StepEnd::Jumped : StepEnd::Zeno;
    samples.step(span);
    events.wholeStep();
    return StepEnd::Whole;
}

/// The loop of a run with a validated definition and a built method.
RunResult run(const System &system, ControlledStepper &stepper, const SolverDef &def, const InitialValueProblem &ivp,
              const OutputDef &output, Observer &observer, RunControl *control, Clock::time_point clockStart)
{
    RunResult result;
    result.tEnd = ivp.t0;
    // Events are one-sided (System::eventCount): a start on the forbidden side (a particle below
    // a ground) would never be seen to cross, and passing through is no answer, so it is refused.
    if (system.eventCount() > 0) {
        if (std::string side = system.forbiddenSide(ivp.t0, ivp.x0); !side.empty()) {
            result.status = RunStatus::InvalidInput;
            result.message = std::move(side);
            return result;
        }
    }
    const int n = system.dimension();
    Evaluator f(system, result.stats);
    if (!stepper.fixedStep())
        f.setDifferenceFloor(differenceFloor(def.tolerance));
    const double t0 = ivp.t0, t1 = ivp.t1;
    const double direction = t1 > t0 ? 1.0 : -1.0;
    const double span = std::abs(t1 - t0);
    const double hmin = def.hmin;
    const double hmax = std::min(def.hmax, span);
    stepper.startRun(n, hmin, hmax);

    OutputPolicy samples(output, t0, t1, observer, stepper.loopBuffers().frames);
    samples.start(t0, ivp.x0);
    Interpolants interpolants;
    if (stepper.hasDenseOutput())
        interpolants.dense = [&stepper](double theta, Vector &out) { stepper.denseOutput(theta, out); };
    // The end derivatives a Hermite frame needs are the output's cost, not the method's: they
    // are not counted, so that f_evals is the same whatever the frames (METHODS.md §2).
    interpolants.derivative = [&system, &result](double tt, const Vector &xx, Vector &d) {
        ++result.stats.outputEvals;
        system.evaluate(tt, xx, d);
    };

    const FirstStep first = firstStep(stepper, f, def, ivp, hmax);
    double t = t0, h = first.h;
    Vector &x = stepper.loopBuffers().x, &x1 = stepper.loopBuffers().x1;
    x = ivp.x0;
    x1.setZero(n);
    OrthantCheck orthant(system, def, ivp, stepper.fixedStep(), stepper.loopBuffers().belowOrthant);
    bool leftOrthantLast = false; // the last attempt was rejected for leaving it
    Events events(system, t, x, span, stepper.loopBuffers());
    StepGrid grid(t0, stepper.fixedStep());
    Progress progress(control, t0, span);

    std::int64_t attempts = 0;
    // Fixed steps that nothing watches one by one go to the method in runs (Stepper::gridSteps),
    // the same steps on the same grid: a field's compiled steps then make one call per run of them.
    const bool unwatched = !events.any() && !output.recordSteps && !samples.keepsStepEnds();
    bool wholeSteps = stepper.fixedStep() && unwatched;
    // Adaptive steps likewise (AdaptiveStepper::adaptiveSteps): the attempt, its error norm and the
    // controller of each in one call for many (dopri5 on a compiled field), when no orthant is
    // checked either. They stop short of t1 and of the next frame, and before the last attempt
    // max-steps allows: the loop makes those, and every step where a run can end, itself. A
    // method that makes none where it could (no compiled steps) is not asked again.
    bool adaptiveRuns = !stepper.fixedStep() && unwatched && !orthant.active();
    RunStatus status = first.notFiniteAtStart ? RunStatus::NonFinite : RunStatus::Ok;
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
        if (adaptiveRuns) {
            AdaptiveSteps steps;
            const bool frameFirst = samples.hasFrames() && direction * (samples.nextFrame() - t1) < 0;
            steps.end = frameFirst ? samples.nextFrame() : t1;
            steps.direction = direction;
            steps.maxAttempts = std::min(def.maxSteps - attempts - 1, kGridChunk);
            steps.t = t;
            steps.h = h;
            stepper.adaptiveSteps(f, steps, x);
            if (steps.attempts() > 0) {
                t = steps.t;
                h = steps.h;
                hTry = steps.lastH;
                errorNorm = steps.lastErrorNorm;
                shrinking = steps.lastRejected;
                attempts += steps.attempts();
                result.stats.accepted += steps.accepted;
                result.stats.rejected += steps.rejected;
                grid.restartAt(t);
                progress.at(t);
                continue;
            }
            if (steps.maxAttempts > 0 && !steps.leftToTheLoop())
                adaptiveRuns = false;
        }
        if (wholeSteps) {
            const std::int64_t count = wholeGridSteps(t, h, t1, direction, samples, def.maxSteps - attempts);
            const std::int64_t done = count > 0 ? stepper.gridSteps(f, grid.origin(), h, grid.index(), count, x) : 0;
            if (done > 0) {
                t = grid.advanceWhole(done, h);
                attempts += done;
                result.stats.accepted += done;
                progress.at(t);
            }
            if (count > 0 && done == count)
                continue;
            // count = 0: t1 or a frame is near, this step goes one by one (runs resume past the
            // frame). done < count: the method cannot make runs, or a step ahead is not finite,
            // which the step-by-step path finds and reports.
            if (count > 0)
                wholeSteps = false;
        }
        const Attempt next = nextAttempt(t, h, t1, direction, grid, samples);
        hTry = next.hTry;
        const double tNew = next.tNew;
        if (tNew == t || t + hTry == t) {
            status = RunStatus::StepUnderflow;
            collapse = leftOrthantLast ? Collapse::LeftOrthant : Collapse::TimeResolution;
            break;
        }
        ++attempts;
        const StepAttempt a = stepper.tryStep(f, t, x, h, hTry, next.clipped, x1);
        errorNorm = a.errorNorm;
        if (a.code != StepCode::Ok) {
            status = statusOf(a.code);
            break;
        }
        // Out of an invariant orthant by more than the tolerance: the exact solution cannot be
        // there, so the step is wrong whatever its error estimate says (rejected, retried at half
        // the step). Nothing is projected back: a projection would also stabilise an explicit
        // method on a stiff component that decays to 0, and hide the lesson of its step limit.
        const bool leftOrthant = a.accepted && orthant.left(x, x1);
        const bool accepted = a.accepted && !leftOrthant;
        leftOrthantLast = leftOrthant;
        if (output.recordSteps)
            observer.onStep({t, hTry, accepted, a.errorNorm});
        if (!accepted) {
            ++result.stats.rejected;
            if (stepAtMinimum(std::abs(hTry), hmin)) {
                status = RunStatus::StepUnderflow;
                collapse = leftOrthant ? Collapse::LeftOrthant : Collapse::ErrorAtHmin;
                break;
            }
            h = leftOrthant ? direction * std::clamp(std::abs(hTry) / 2, hmin, hmax) : a.hNext;
            shrinking = true;
            continue;
        }
        shrinking = false;
        h = a.hNext;
        if (!x1.allFinite()) {
            status = RunStatus::NonFinite;
            break;
        }
        ++result.stats.accepted;

        const StepEnd end = giveStep(events, samples, interpolants, direction, t, tNew, x, x1);
        if (end == StepEnd::Whole) {
            grid.advance(tNew, next.clipped);
            t = tNew;
            x.swap(x1);
        } else {
            grid.restartAt(t);
            // The state jumped: FSAL derivatives, Jacobians and extrapolations are no longer valid.
            stepper.reset(n);
            if (end == StepEnd::Zeno) { // impacts accumulating at t∞ (a ball coming to rest): see ZenoGuard
                status = RunStatus::StepUnderflow;
                break;
            }
        }
        progress.at(t);
    }

    result.status = status;
    result.tEnd = t;
    result.limitedFrames = samples.limitedFrames();
    result.message = events.zeno() ? zenoMessage(t) : describe(status, t, hTry, def, attempts);
    if (!events.zeno() && status != RunStatus::Ok)
        std::tie(result.status, result.message) =
            diagnose(system, result.stats, def, ivp, {status, collapse, t, x, hTry, x1, errorNorm, shrinking}, attempts);
    result.stats.wallSeconds = std::chrono::duration<double>(Clock::now() - clockStart).count();
    return result;
}

RunResult refused(const InitialValueProblem &ivp, std::string message)
{
    RunResult result;
    result.tEnd = ivp.t0;
    result.status = RunStatus::InvalidInput;
    result.message = std::move(message);
    return result;
}

} // namespace

RunResult integrate(const System &system, ControlledStepper &stepper, const InitialValueProblem &ivp,
                    const OutputDef &output, Observer &observer, RunControl *control)
{
    const auto clockStart = Clock::now();
    if (!stepper.builtFor(system))
        return refused(ivp, "method: " + stepper.def().method + " was built for another system");
    if (stepper.refusal())
        return refused(ivp, *stepper.refusal());
    if (auto problem = validateProblem(system, ivp, output))
        return refused(ivp, *problem);
    return run(system, stepper, stepper.def(), ivp, output, observer, control, clockStart);
}

RunResult integrate(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                    const OutputDef &output, Observer &observer, RunControl *control)
{
    const auto clockStart = Clock::now();
    // The method is looked up once and its definition checked once: the fixed cost of a call.
    const MethodEntry *entry = findMethodEntry(def.method);
    if (entry == nullptr)
        return refused(ivp, *validateSolverDef(def));
    if (auto problem = validateMethodFor(system, def, *entry))
        return refused(ivp, *problem);
    if (auto problem = validateProblem(system, ivp, output))
        return refused(ivp, *problem);
    ControlledStepper stepper(def, system, *entry); // the factory, out of the loop
    return run(system, stepper, def, ivp, output, observer, control, clockStart);
}

} // namespace fieldlab
