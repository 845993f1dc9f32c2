#pragma once
// Where a point is from the 3-D camera's planes facing it, for the suites that check what a click
// or a drag puts where (the camera's closed forms, the canvas's seeds).

#include "render/camera3d.h"

namespace fieldlab::testing {

/// z = (p − c)·e, a point's signed distance from the centre's plane toward the eye, from the
/// camera's own depth cue (z/R + 1)/2.
inline double offCentrePlane(const Camera3d &camera, const Point3 &p) { return (2 * camera.depth(p) - 1) * camera.radius(); }

} // namespace fieldlab::testing
