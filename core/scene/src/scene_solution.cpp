#include "fieldlab/scene_solution.h"

#include "fieldlab/ballistic_flight.h"
#include "fieldlab/both_directions.h"
#include "fieldlab/reference_solution.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

Trajectory exactCurve(const System &field, const Scene &scene, const std::vector<double> &seed, RunControl *control)
{
    if (int(seed.size()) != field.dimension())
        return {};
    const double t0 = scene.time.t0, t1 = scene.time.t1;
    // At least 400 points, so that the dashed curve is smooth even for coarse frames.
    OutputDef frames = sceneFrames(scene.time);
    frames.frameInterval = std::min(scene.time.frame, std::abs(t1 - t0) / 400);
    frames.frameCount = std::max<std::int64_t>(scene.time.frameCount, 400);
    // Particles have an exact curve where their closed form is known (gravity and a floor), forward in time.
    if (const auto *particles = std::get_if<ParticlesDef>(&scene.field))
        return scene.time.direction == TimeDirection::OneWay
                   ? ballisticFlight(*particles, seed, t0, t1, frames.frameInterval)
                   : Trajectory{};
    const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
    // The reference follows the runs' direction of time (integrateInDirection).
    auto solve = [&](double end) {
        ReferenceSolution reference = referenceSolution(field, {t0, end, x0}, frames, control);
        return reference.ok ? std::move(reference.trajectory) : Trajectory{};
    };
    switch (scene.time.direction) {
    case TimeDirection::OneWay:
        break;
    case TimeDirection::Backward:
        return solve(t0 - (t1 - t0));
    case TimeDirection::Both: {
        BothDirections both;
        both.backward = solve(t0 - std::abs(t1 - t0));
        both.forward = solve(t0 + std::abs(t1 - t0));
        return both.backward.size() > 0 && both.forward.size() > 0 ? both.joined() : Trajectory{};
    }
    }
    return solve(t1);
}

SceneSolution solveForDisplay(const Scene &scene)
{
    SceneSolution solution;
    solution.field = buildSystem(scene.field);
    solution.runs = solveScene(scene, [&scene](const IntegratorDef &i) { return displayOutput(scene, i); });
    if (scene.show.exact)
        for (const auto &seed : initialStates(scene))
            solution.exact.push_back(exactCurve(*solution.field, scene, seed));
    solution.phase = computePhasePortrait(*solution.field, scene, PhaseRequest::shownBy(scene.show));
    return solution;
}

} // namespace fieldlab
