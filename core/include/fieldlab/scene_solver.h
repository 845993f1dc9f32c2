#pragma once
// Runs a scene headless: every enabled integrator on every seed.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"

#include <vector>

namespace fieldlab {

/// One trajectory of a scene.
struct SceneRun {
    std::size_t integrator = 0; ///< index into Scene::integrators
    std::size_t seed = 0;       ///< index into Scene::seeds
    RunResult result;
    Trajectory trajectory;
};

/// Solves every enabled integrator on every seed over the scene's time span, integrator-major.
/// The field is built once and shared (runs are sequential). Throws like buildSystem.
std::vector<SceneRun> solveScene(const Scene &scene, const OutputDef &output, RunControl *control = nullptr);

} // namespace fieldlab
