#pragma once
// The integration loop: from t0 to t1 with a method, an output policy and bounds.

#include "fieldlab/frame_sampler.h"
#include "fieldlab/run_stats.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/system.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

class ControlledStepper;

/// How a run ended. Never a silent `ok`: every early stop has its own status.
enum class RunStatus {
    Ok,             ///< reached t1
    NonFinite,      ///< the state or the error estimate became NaN or infinite
    StepUnderflow,  ///< |h| pinned at hmin while the error exceeds the tolerance (or t + h == t)
    MaxSteps,       ///< the step bound was reached before t1
    NewtonFailure,  ///< the implicit equations did not converge
    SingularMatrix, ///< the Newton iteration matrix is singular
    Cancelled,      ///< stopped from outside (RunControl::cancel)
    InvalidInput,   ///< the settings or the initial state were refused before the first step
};

const char *runStatusName(RunStatus status);

/// What is kept of a run (the observer decides, METHODS.md §4).
struct OutputDef {
    enum class Kind {
        EveryStep,      ///< the end of every accepted step
        Frames,         ///< regular frame times only
        StepsAndFrames, ///< both, in time order: step ends, and frames inside long steps (for drawing)
    };
    Kind kind = Kind::EveryStep;
    double frameInterval = 0.04;       ///< Δf of uniform frames, in units of t
    FrameMode frameMode = FrameMode::Hermite;
    bool recordSteps = false;          ///< also report each attempt to Observer::onStep
    // After the older members, so that {kind, interval, mode, steps} initialisers keep their meaning.
    FrameSpacing frameSpacing = FrameSpacing::Uniform;
    double firstFrame = 0;             ///< t_first of geometric frames (the one after t0), in units of t
    std::int64_t frameCount = 0;       ///< geometric frames t_first·r^k from t_first to t1 (t0 not counted)
};

/// One step attempt, for step-size plots and step markers.
struct StepRecord {
    double t;       ///< start of the attempt
    double h;       ///< signed size tried
    bool accepted;
    double errorNorm; ///< scaled error (0 for fixed-step methods)
};

/// Receives the samples of a run.
class Observer {
public:
    virtual ~Observer() = default;
    virtual void onSample(double t, const Vector &x) = 0;
    virtual void onStep(const StepRecord &) {}
};

/// Samples stored flat: x of sample i is states[i·dimension … (i+1)·dimension).
struct Trajectory final : Observer {
    int dimension = 0;
    std::vector<double> times;
    std::vector<double> states;
    std::vector<StepRecord> steps;

    void onSample(double t, const Vector &x) override;
    void onStep(const StepRecord &step) override { steps.push_back(step); }
    std::size_t size() const { return times.size(); }
    Vector state(std::size_t i) const;
};

/// Controls a run from another thread: cancellation and progress.
struct RunControl {
    std::atomic<bool> cancel{false};
    /// Called from the integrating thread with the fraction of [t0, t1] done, at most every 1/64.
    std::function<void(double fraction)> progress;
};

struct RunResult {
    RunStatus status = RunStatus::Ok;
    std::string message;  ///< in words: "diverged (non-finite) at t = 3.21"
    double tEnd = 0;      ///< where the run stopped
    RunStats stats;
    /// Hermite frames that left the hull of their step's ends and were kept to it (StepInterpolant):
    /// the steps there are too long for the curve; 0 on a run that resolves it.
    std::int64_t limitedFrames = 0;
};

/// The time span and the initial state of an initial value problem.
struct InitialValueProblem {
    double t0 = 0;
    double t1 = 1;        ///< may be below t0: integrates backward
    Vector x0;
};

/// The spacing of doubles at t: |nextafter(t, ±∞) − t| in the direction of travel (16 at 1e17).
double timeResolution(double t, double direction = 1.0);

/// Why a run from t0 to t1 cannot be made ("t0: must be a finite number", "t1: the span t1 − t0
/// overflows a double …"), or nothing. Shared by integrate(), the CLI options and the scene loader.
std::optional<std::string> validateTimeSpan(double t0, double t1);

/// Why output's frames cannot cover [t0, t1] ("frames: …": not positive, more than 10⁷ frames, or
/// shorter than 4 × the resolution of t, where consecutive frame times would round together;
/// geometric frames: 0 ≤ t0 < t_first < t1, from 2 to 10⁷ frames, r − 1 ≥ 1e-9).
std::optional<std::string> validateFrames(double t0, double t1, const OutputDef &output);

/// The frame times of output's frames from t0 to t1 (FrameTimes::uniform or ::geometric).
FrameTimes frameTimes(const OutputDef &output, double t0, double t1);

/// Why def's method cannot run on system: the solver settings (validateSolverDef), a dense-output
/// or second-order structure the method needs and the field lacks. A built ControlledStepper has
/// answered it once for all its runs.
std::optional<std::string> validateMethodFor(const System &system, const SolverDef &def);

/// Why this problem cannot be run on system whatever the method: x0, the span and the frames.
std::optional<std::string> validateProblem(const System &system, const InitialValueProblem &ivp, const OutputDef &output);

/// Everything integrate() refuses as InvalidInput before the first step, with the same message:
/// validateMethodFor, then validateProblem.
std::optional<std::string> validateRun(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                                       const OutputDef &output);

/// Integrates system from ivp.t0 to ivp.t1 with the method def describes, giving the samples to
/// observer. Never throws for bad settings: they end as InvalidInput with the message. Builds the
/// method (ControlledStepper) and runs the overload's loop.
RunResult integrate(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                    const OutputDef &output, Observer &observer, RunControl *control = nullptr);

/// The same run with a method already built for system (a scene keeps one per integrator for all
/// its runs, forEachSceneRun): the result is bit for bit integrate(system, stepper.def(), …)'s.
/// A stepper built for another system is refused as InvalidInput.
RunResult integrate(const System &system, ControlledStepper &stepper, const InitialValueProblem &ivp,
                    const OutputDef &output, Observer &observer, RunControl *control = nullptr);

} // namespace fieldlab
