#pragma once
// A scene solved for display: its field, every run, the exact curves and the phase-plane layers,
// all a picture of it needs (fieldlab-cli render draws it with renderInput(), render_input.h).

#include "fieldlab/phase_portrait.h"
#include "fieldlab/scene_solver.h"

#include <memory>
#include <vector>

namespace fieldlab {

struct SceneSolution {
    std::unique_ptr<System> field;
    std::vector<SceneRun> runs;
    std::vector<Trajectory> exact; ///< per seed; empty trajectories where there is no exact solution
    PhasePortrait phase;           ///< the phase-plane layers the scene shows (ShowDef)
};

/// The exact solution from seed sampled densely enough to draw (at least 400 points); without a
/// closed form, the reference solve of referenceSolution(); empty when that fails. For particles the
/// closed form of ballisticFlight() where it applies (gravity and one floor, one way), else empty.
/// control (optional) cancels it: the curve is then empty.
Trajectory exactCurve(const System &field, const Scene &scene, const std::vector<double> &seed,
                      RunControl *control = nullptr);

/// Solves every integrator on every seed (every accepted step, step records kept when the scene
/// shows steps), the exact curves and the phase-plane layers the scene shows.
SceneSolution solveForDisplay(const Scene &scene);

} // namespace fieldlab
