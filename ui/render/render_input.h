#pragma once
// What the renderer draws: the scene, its field and the trajectories computed for it.
// The renderer only reads; it never integrates a trajectory.

#include "render/camera3d.h"

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"
#include "fieldlab/phase_portrait.h"
#include "fieldlab/scene_solution.h"
#include "fieldlab/tracer_flow.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace fieldlab {

/// One computed trajectory: integrator i on seed j.
struct RenderRun {
    std::size_t integrator = 0;
    std::size_t seed = 0;
    const Trajectory *trajectory = nullptr; ///< every accepted step (and step records if kept)
    RunStatus status = RunStatus::Ok;
    /// Names the trajectory's contents for caches (LayerCache, CoincidenceCache): two runs of one id
    /// are the same curve, whatever their addresses. 0: unknown, never taken from a cache.
    std::uint64_t id = 0;
};

struct RenderInput {
    const Scene *scene = nullptr;
    const System *field = nullptr;          ///< for the arrows and streamlines; may be null
    std::vector<RenderRun> runs;
    std::vector<const Trajectory *> exact;  ///< per seed, the exact or reference solution (may be null)
    std::vector<std::uint64_t> exactIds;    ///< per seed, the id of exact's curve as RenderRun::id (empty: unknown)
    /// The animation time: curves up to it and a head at it. NaN draws whole trajectories.
    double time = std::numeric_limits<double>::quiet_NaN();
    int highlightedSeed = -1;               ///< drawn larger (the seed under the mouse)
    /// Nullclines, equilibria, manifolds and periods, drawn where the scene shows them (may be null).
    const PhasePortrait *phase = nullptr;
    /// Flow mode's tracers (show.flow), drawn under the trajectories at their own state (the
    /// caller advances them to `time`); empty without a flow.
    std::vector<const TracerFlow *> flows;
    /// The 3-D view's box over the runs (SceneRenderer::scanBox3d), worked out once when the runs
    /// arrive (ComputeEngine::renderInput, renderInput below) so that a paint, a mouse move or a
    /// click does not scan every sample again; empty: the renderer scans (SceneRenderer::box3d).
    std::optional<Box3d> box3d;

    /// Whether the exact curves are closed forms (the field's exact solution, a particle scene's
    /// ballistic flight) rather than tight reference solves: "exact" or "reference" in the legend.
    bool exactIsClosedForm() const;
    /// The number of runs the picture is drawn for: the scene's own (its starts × its enabled
    /// integrators), or the runs given where they are more. While a recompute delivers its runs the
    /// curves' width, the exact curves' pen and the coincidence marks (SceneRenderer::kDenseRuns)
    /// are those of the finished picture, not of the runs in so far.
    std::size_t shownRunCount() const;
    /// More runs shown than SceneRenderer::kDenseRuns: curves 1 px wide, the exact curves' pen
    /// thinner, no depth-cue widening in 3-D.
    bool denseRuns() const;
};

/// The scale of presentation mode (fieldlab-cli render --presentation): 13 px labels become 23 px,
/// 2 px curves 3.6 px, legible from the back of a lecture room on a 1080p projector.
constexpr double kPresentationScale = 1.8;

/// Sizes in device-independent pixels, multiplied by scale (1 on a desk, kPresentationScale on a projector).
struct RenderStyle {
    double scale = 1.0;
    double lineWidth = 2.0;
    double fontPixels = 13.0;
    double headRadius = 5.5;
    bool legend = true;
    bool title = true;
    /// The 3-D view's curves aliased: what the canvas draws while a drag turns the camera.
    bool draft = false;
};

/// The renderer's view of a solved scene at time t (NaN: whole trajectories); solution must
/// have been solved for scene, and both must outlive the result (it points into them).
RenderInput renderInput(const SceneSolution &solution, const Scene &scene, double time);

} // namespace fieldlab
