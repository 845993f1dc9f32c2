#pragma once
// One step of a method. The integration loop, the step-size control and the output policy live
// elsewhere (integrator.h, step_controller.h, frame_sampler.h).

#include "fieldlab/evaluator.h"
#include "fieldlab/method_info.h"

#include <cstdint>

namespace fieldlab {

struct AdaptiveSteps;

/// How a single step ended.
enum class StepCode {
    Ok,             ///< x1 is written
    NonFinite,      ///< a stage or the result is NaN or infinite
    NewtonFailure,  ///< the implicit equations did not converge within the iteration cap
    SingularMatrix, ///< the Newton iteration matrix is singular to working precision
};

/// A fixed-step method: advances (t, x) by h (negative h integrates backward).
///
/// A stepper owns scratch vectors and, for FSAL and implicit methods, caches tied to the last
/// accepted step; the loop tells it which steps were kept with accept(), and reset() starts over
/// (a new run, or a jump of the state such as a bounce).
class Stepper {
public:
    virtual ~Stepper() = default;

    virtual const MethodInfo &info() const = 0;

    /// Prepares for a run of dimension n; forgets every cache.
    virtual void reset(int n) = 0;

    /// x1 = Φ_h(t, x). When err is given and the method has an embedded pair, err is set to the
    /// local error estimate (x1 − x̂1); otherwise err is left untouched.
    virtual StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) = 0;

    /// The last step() is kept and the next one starts from its end.
    virtual void accept() {}

    /// Steps of h in place on x, step i from t = origin + (first + i)·h for i < count, each as
    /// step() and accept() would make it, when the method can make them in one call (a field's
    /// compiled steps: System::stepKernel); stops before a step whose end is not finite. Returns
    /// the steps made: 0 when it cannot, and the loop steps one by one.
    virtual std::int64_t gridSteps(Evaluator &f, double origin, double h, std::int64_t first, std::int64_t count,
                                   Vector &x)
    {
        (void)f;
        (void)origin;
        (void)h;
        (void)first;
        (void)count;
        (void)x;
        return 0;
    }

    /// fx = f(t, x) is already known, x being the state the next step starts from (the loop's
    /// initial-step estimate evaluated it): an FSAL method takes it as its first stage instead
    /// of evaluating it again, as Hairer's DOPRI5 shares it with HINIT. Others ignore it.
    virtual void seedDerivative(double t, const Vector &x, const Vector &fx)
    {
        (void)t;
        (void)x;
        (void)fx;
    }

    /// Whether denseOutput() interpolates the last accepted step with the method's own extension.
    virtual bool hasDenseOutput() const { return false; }

    /// X(t + θh) on the last accepted step, θ ∈ [0, 1]. Only when hasDenseOutput().
    virtual void denseOutput(double theta, Vector &out) const;
};

/// Result of one attempt of an adaptive method.
struct TryResult {
    StepCode code = StepCode::Ok;
    bool accepted = false;
    double errorNorm = 0;  ///< scaled error: ≤ 1 means within tolerance; +∞ when not finite
    double hNext = 0;      ///< step to try next (after acceptance: the next step; after rejection: the retry)
};

/// An adaptive method: tries a step, says accepted or rejected, proposes the next size.
class AdaptiveStepper {
public:
    virtual ~AdaptiveStepper() = default;

    virtual const MethodInfo &info() const = 0;

    /// Forgets the caches of the last step (a jump of the state); the controller's memory stays.
    virtual void reset(int n) = 0;

    /// Prepares for a new run of dimension n: reset(n), and the controller forgets the last run.
    virtual void startRun(int n) { reset(n); }

    /// Tries a step of size h from (t, x). On acceptance x1 holds the new state.
    virtual TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) = 0;

    /// Attempts from (run.t, x), x in place, each as tryStep would make it and the loop keep it,
    /// when the method can make them in one call (a field's compiled steps: StepKernel::dopri5Steps,
    /// step_kernel.h, which says what run holds); run's counts say how many it made: none (the
    /// default) and the loop tries them one by one. The loop fills run's bounds; the method its norm
    /// and controller.
    virtual void adaptiveSteps(Evaluator &f, AdaptiveSteps &run, Vector &x)
    {
        (void)f;
        (void)run;
        (void)x;
    }

    /// As Stepper::seedDerivative: fx = f(t, x) at the state the next attempt starts from.
    virtual void seedDerivative(double t, const Vector &x, const Vector &fx)
    {
        (void)t;
        (void)x;
        (void)fx;
    }

    /// The step just accepted was cut short to end on a clamped frame (FrameMode::Clamp) or on t1:
    /// its end is a step end the method did not choose. A multistep method restarts its history
    /// there, as after an event, and returns the |h| its restart should try; 0: no size to propose
    /// (a one-step method, which has nothing to restart, or a history at order 1, which restarts
    /// without the second derivative that would size it): the loop keeps its step.
    virtual double restartAtClippedEnd() { return 0; }

    virtual bool hasDenseOutput() const { return false; }
    virtual void denseOutput(double theta, Vector &out) const;
};

} // namespace fieldlab
