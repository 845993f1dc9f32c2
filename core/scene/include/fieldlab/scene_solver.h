#pragma once
// Runs a scene headless: every enabled integrator on every seed.

#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fieldlab {

/// One trajectory of a scene.
struct SceneRun {
    std::size_t integrator = 0; ///< index into Scene::integrators
    std::size_t seed = 0;       ///< index into Scene::seeds
    RunResult result;
    Trajectory trajectory;
    /// Particle scenes: force evaluations per effect type during this run ("spring": 0 when the
    /// scene has no spring: effects a scene does not name are never built).
    std::map<std::string, std::int64_t> effectEvaluations;
};

/// Solves every enabled integrator on every initial state (initialStates) over the scene's time
/// span, integrator-major.
/// The field is built once and shared (runs are sequential). Throws like buildSystem. Each run's
/// step bound is keptSolver's.
std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control = nullptr);

/// The same, with the output policy chosen per integrator.
std::vector<SceneRun> solveScene(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                                 RunControl *control = nullptr);

/// Every enabled integrator on every initial state, integrator-major, as solveScene, without
/// keeping the samples: each run's go to the observer `begin(integrator, seed)` returns, as they
/// come, and its outcome (a SceneRun with an empty trajectory) to `end`. fieldlab-cli solve streams
/// through it; solveScene keeps them.
void forEachSceneRun(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                     const std::function<Observer &(std::size_t integrator, std::size_t seed)> &begin,
                     const std::function<void(SceneRun &&run)> &end, RunControl *control = nullptr);

/// One seed's run over the scene's span in its direction (TimeDef::direction): t0 → t1; the span
/// reversed, t0 → t0 − (t1 − t0); or both ways, joined into one trajectory in increasing t through
/// the seed, covering [t0 − |t1 − t0|, t0 + |t1 − t0|] (step records of both runs kept). Both ways
/// reports the first failure (backward, then forward) and the sum of both runs' costs.
RunResult integrateInDirection(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                               const OutputDef &output, Trajectory &trajectory, RunControl *control = nullptr);

/// The same, the samples given to observer as they come, in increasing t for both ways: the
/// backward half is held until its run ends, then given reversed (its seed once). The method is
/// built once for both halves; settings it cannot be built from end as integrate() ends them.
RunResult integrateInDirection(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                               const OutputDef &output, Observer &observer, RunControl *control = nullptr);

/// solver's method built for system, or nothing for settings no method is built from (integrate()
/// then ends each run with its own message). One serves every run of its solver on system.
std::optional<ControlledStepper> buildMethod(const SolverDef &solver, const System &system);

/// The same with a method already built for system (one per integrator serves all its seeds and
/// both halves): bit for bit the run of integrateInDirection(system, scene, stepper.def(), …).
RunResult integrateInDirection(const System &system, const Scene &scene, ControlledStepper &stepper, const Vector &x0,
                               const OutputDef &output, Observer &observer, RunControl *control = nullptr);

/// The most numbers the runs of one scene may keep in memory together (the samples a picture or
/// the window holds): 2e8 doubles, 1.6 GB.
inline constexpr double kMaxKeptNumbers = 2e8;

/// What the runs of a scene would keep, counted before they run: every enabled integrator on every
/// initial state, each sample its time and state (and a step record of 4 numbers when the steps
/// are shown), frames over the whole span (both ways: twice), fixed steps counted exactly.
/// Adaptive steps are not known in advance: keptSolver bounds them.
struct KeptEstimate {
    std::size_t runs = 0;        ///< integrators × initial states
    std::size_t adaptiveRuns = 0; ///< those of an adaptive method
    double samplesPerRun = 0;    ///< the largest: frames + fixed steps
    double numbersPerSample = 0; ///< n + 1
    double numbers = 0;          ///< the whole scene's
};
KeptEstimate estimateKeptNumbers(const Scene &scene);

/// Why the scene's runs cannot be kept within kMaxKeptNumbers, with the estimate, or nothing.
/// The scene loader refuses such a scene (check, solve, render and the window alike).
std::optional<std::string> checkKeptNumbers(const Scene &scene);

/// integrator.solver, with an adaptive method's step bound cut to its share of what the estimate
/// leaves of kMaxKeptNumbers, for runs that keep their samples (solveScene, the window): however
/// many steps an adaptive method takes, the scene stays within its memory budget. A fixed-step
/// solver is returned as it is (its steps are in the estimate).
SolverDef keptSolver(const Scene &scene, const IntegratorDef &integrator);

/// keptSolver of every integrator of the scene, in its order, the estimate made once (each
/// keptSolver call makes it: for a particle scene, the particles' system is built each time); a
/// disabled integrator's solver as it is (it runs nothing). Throws like estimateKeptNumbers.
std::vector<SolverDef> keptSolvers(const Scene &scene);

/// Says in result's message when kept's step bound (keptSolver's of the solver asked for), not
/// asked's own max_steps, ended the run.
void explainKeptBound(const SolverDef &asked, const SolverDef &kept, RunResult &result);

/// The time span of one run: from t0 to t1.
struct RunSpan {
    double t0, t1;
};

/// The runs the scene's direction makes, as integrateInDirection makes them: t0 → t1; the span
/// reversed, t0 → t0 − (t1 − t0); or both ways, t0 → t0 − |t1 − t0| and t0 → t0 + |t1 − t0|.
std::vector<RunSpan> directionSpans(const TimeDef &time);

/// A refused setting of a scene: its JSON path ("time.frame") and why.
struct SceneProblem {
    std::string path, reason;
};

/// Why the scene's time cannot run in its direction: each run of directionSpans checked by
/// validateTimeSpan (an end that overflows a double, a span that rounds to nothing) and its frames
/// by validateFrames (geometric frames: one way forward from t0 ≥ 0, t0 < first_frame < t1); or
/// nothing. The scene loader refuses with it, so `check` and every command
/// that runs a scene refuse the same files with the same message.
std::optional<SceneProblem> validateSceneTime(const TimeDef &time);

/// The most geometric frames a scene may ask for (time.frame_count): 10⁵, 6000 a decade over
/// Robertson's 17.
inline constexpr double kMaxGeometricFrames = 1e5;

/// The scene's frames as an output (kind Frames): every time.frame, or geometric (time.frames).
/// Its frame times on a run are frameTimes(sceneFrames(time), span.t0, span.t1).
OutputDef sceneFrames(const TimeDef &time);

/// The frames of the scene's runs over one of its directions (directionSpans), t0 and t1 included.
double framesPerRun(const TimeDef &time);

/// Where the animation starts and ends: the runs' span in the scene's direction of time (both
/// ways: t0 − |t1 − t0| to t0 + |t1 − t0|).
std::pair<double, double> animatedSpan(const TimeDef &time);

/// The frames the animation steps through over animatedSpan (the window's frame keys and time
/// slider, render --frame): frameTimes of sceneFrames, the runs' own frame times where the span
/// is one run's.
FrameTimes animationFrames(const TimeDef &time);

/// What a picture needs of a run: every step end, plus the frames inside longer steps —
/// interpolated linearly for fixed-step methods (their picture is their polyline), by the
/// method's dense output or cubic Hermite for adaptive ones.
OutputDef displayOutput(const Scene &scene, const IntegratorDef &integrator);

} // namespace fieldlab
