#pragma once
// Runs a scene headless: every enabled integrator on every seed.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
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
/// The field is built once and shared (runs are sequential). Throws like buildSystem.
std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control = nullptr);

/// The same, with the output policy chosen per integrator.
std::vector<SceneRun> solveScene(const Scene &scene, const std::function<OutputDef(const IntegratorDef &)> &output,
                                 RunControl *control = nullptr);

/// One seed's run over the scene's span in its direction (TimeDef::direction): t0 → t1; the span
/// reversed, t0 → t0 − (t1 − t0); or both ways, joined into one trajectory in increasing t through
/// the seed, covering [t0 − |t1 − t0|, t0 + |t1 − t0|] (step records of both runs kept). Both ways
/// reports the first failure (backward, then forward) and the sum of both runs' costs.
RunResult integrateInDirection(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                               const OutputDef &output, Trajectory &trajectory, RunControl *control = nullptr);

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
/// by validateFrames; or nothing. The scene loader refuses with it, so `check` and every command
/// that runs a scene refuse the same files with the same message.
std::optional<SceneProblem> validateSceneTime(const TimeDef &time);

/// What a picture needs of a run: every step end, plus the frames inside longer steps —
/// interpolated linearly for fixed-step methods (their picture is their polyline), by the
/// method's dense output or cubic Hermite for adaptive ones.
OutputDef displayOutput(const Scene &scene, const IntegratorDef &integrator);

} // namespace fieldlab
