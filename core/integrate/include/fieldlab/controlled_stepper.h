#pragma once
// Fixed and adaptive methods behind one controlled step, as Boost.Odeint keeps its controlled
// steppers apart from the loop: a fixed step is a controller that always accepts. The loop
// (integrator.h) asks for attempts; the method and its controller answer.

#include "fieldlab/event_locator.h"
#include "fieldlab/frame_sampler.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/methods.h"
#include "fieldlab/step_kernel.h"
#include "fieldlab/zeno_guard.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace fieldlab {

/// One attempt of a controlled step.
struct StepAttempt {
    StepCode code = StepCode::Ok;
    bool accepted = true;
    double errorNorm = 0; ///< scaled error: ≤ 1 within tolerance; 0 for a fixed step
    double hNext = 0;     ///< signed step to try next; an adaptive one within [hmin, hmax]
};

/// A method built for a system (makeMethod) and the step-size control of a run. Built once, it
/// serves any number of runs of that system (integrate(system, stepper, …)): startRun() forgets
/// everything of the last run, so that each gives what a fresh build would.
class ControlledStepper {
public:
    /// Builds def's method for system; throws std::invalid_argument with the validation message.
    /// system must outlive it (a reduced implicit method refers to it).
    ControlledStepper(const SolverDef &def, const System &system);

    /// The same with def's method entry looked up and def accepted by validateSolverDef(def, entry)
    /// already (integrate(system, def, …) builds one a call: the method is looked up once).
    ControlledStepper(const SolverDef &def, const System &system, const MethodEntry &entry);

    /// The settings it was built from.
    const SolverDef &def() const { return m_def; }

    /// Whether it was built for this very system.
    bool builtFor(const System &system) const { return &system == m_system; }

    /// Why its method cannot run on the system it was built for (validateMethodFor, answered once
    /// at the build), or nothing: every run of it is refused with this message.
    const std::optional<std::string> &refusal() const { return m_refusal; }

    /// The integration loop's buffers, kept between runs so that a run of a warm stepper
    /// allocates nothing (their sizes follow the system's dimension and event count).
    struct LoopBuffers {
        Vector x, x1;            ///< the state and the trial state
        Vector f0, f1;           ///< the automatic first step's two derivatives (HINIT)
        Vector belowOrthant;     ///< min(x, 0) of a trial state, for the orthant check
        Vector gStart, gEnd, xEvent; ///< event functions at a step's ends, the state at a crossing
        EventScratch eventSearch;
        ZenoGuard zenoGuard{1.0};
        std::optional<FrameSampler> frames; ///< the frames output's sampler (OutputPolicy), once made
    };
    LoopBuffers &loopBuffers() { return m_loop; }

    const MethodInfo &info() const { return m_fixed ? m_fixed->info() : m_adaptive->info(); }

    /// The registry's entry of its method.
    const MethodEntry &entry() const { return *m_entry; }

    /// Whether every step is kept at the size asked for (a fixed-step method on a grid of h).
    bool fixedStep() const { return m_fixed != nullptr; }

    bool hasDenseOutput() const { return m_fixed ? m_fixed->hasDenseOutput() : m_adaptive->hasDenseOutput(); }

    /// X(t + θh) on the last accepted step (only when hasDenseOutput()).
    void denseOutput(double theta, Vector &out) const
    {
        if (m_fixed)
            m_fixed->denseOutput(theta, out);
        else
            m_adaptive->denseOutput(theta, out);
    }

    /// A new run of dimension n whose adaptive steps stay within hmin ≤ |h| ≤ hmax: every cache
    /// (FSAL derivatives, Jacobians, factorisations) and the controller's memory are forgotten.
    void startRun(int n, double hmin, double hmax);

    /// The state jumped (an event): its caches are no longer valid. The controller's memory is
    /// kept, as within a run (StepController).
    void reset(int n);

    /// As Stepper::seedDerivative: fx = f(t, x) at the state the next attempt starts from.
    void seedDerivative(double t, const Vector &x, const Vector &fx);

    /// Tries hTry from (t, x), x1 the new state. h is the run's step, of which hTry is h itself or
    /// a shorter one to land on t1 or a frame (clipped). A fixed step is accepted with h unchanged;
    /// an adaptive one proposes its next step, a clipped one no shorter than min(|h|, hmax).
    StepAttempt tryStep(Evaluator &f, double t, const Vector &x, double h, double hTry, bool clipped, Vector &x1)
    {
        if (m_fixed) {
            const StepCode code = m_fixed->step(f, t, x, hTry, x1, nullptr);
            if (code == StepCode::Ok)
                m_fixed->accept();
            return {code, true, 0.0, h};
        }
        return tryAdaptive(f, t, x, h, hTry, clipped, x1);
    }

    /// Whole fixed steps on the grid in one call (Stepper::gridSteps); 0 for an adaptive method,
    /// or a fixed one that cannot.
    std::int64_t gridSteps(Evaluator &f, double origin, double h, std::int64_t first, std::int64_t count, Vector &x)
    {
        return m_fixed ? m_fixed->gridSteps(f, origin, h, first, count, x) : 0;
    }

    /// Adaptive attempts in one call (AdaptiveStepper::adaptiveSteps) within the run's bounds of h;
    /// none for a fixed-step method, or an adaptive one that cannot.
    void adaptiveSteps(Evaluator &f, AdaptiveSteps &run, Vector &x)
    {
        if (m_adaptive == nullptr)
            return;
        run.runHmin = m_hmin;
        run.runHmax = m_hmax;
        m_adaptive->adaptiveSteps(f, run, x);
    }

private:
    StepAttempt tryAdaptive(Evaluator &f, double t, const Vector &x, double h, double hTry, bool clipped, Vector &x1)
    {
        const TryResult r = m_adaptive->tryStep(f, t, x, hTry, x1);
        if (r.code != StepCode::Ok)
            return {r.code, r.accepted, r.errorNorm, h}; // the run ends here
        const double proposed = std::clamp(std::abs(r.hNext), m_hmin, m_hmax);
        // A step shortened to meet t1 or a frame says nothing against the longer one, unless the
        // method restarts there (a multistep history, AdaptiveStepper::restartAtClippedEnd).
        double next = r.accepted && clipped ? std::max(proposed, std::min(std::abs(h), m_hmax)) : proposed;
        if (r.accepted && clipped)
            if (const double restart = m_adaptive->restartAtClippedEnd(); restart > 0)
                next = std::clamp(std::min(restart, next), m_hmin, m_hmax);
        return {r.code, r.accepted, r.errorNorm, h < 0 ? -next : next};
    }

    SolverDef m_def;
    const System *m_system;
    const MethodEntry *m_entry;
    MethodInstance m_method;
    Stepper *m_fixed = nullptr;
    AdaptiveStepper *m_adaptive = nullptr;
    double m_hmin = 0, m_hmax = 0;
    std::optional<std::string> m_refusal;
    LoopBuffers m_loop;
};

/// validateMethodFor(system, def) of def's method entry, without looking it up again.
std::optional<std::string> validateMethodFor(const System &system, const SolverDef &def, const MethodEntry &entry);

} // namespace fieldlab
