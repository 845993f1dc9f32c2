#pragma once
// One trajectory alone in the picture, in a colour nothing else draws: the suites that measure
// what the renderer makes of a curve (its extent at equal scales, its projection in 3-D) look for
// that colour's pixels.

#include "fieldlab/scene.h"

namespace fieldlab::testing {

/// Magenta: neither the axes, the legend's text nor the seeds use it (the 3-D fog mixes it with
/// white, which keeps green below red and blue).
inline constexpr const char *kLoneCurveColour = "#ff00ff";

/// scene with one integrator, RK4 at step h in kLoneCurveColour, and nothing shown but its curves
/// (no arrows, no exact curve, no phase-plane layer).
inline void showOneCurveAlone(Scene &scene, double h)
{
    IntegratorDef rk4;
    rk4.solver.method = "rk4";
    rk4.solver.h = h;
    rk4.color = kLoneCurveColour;
    scene.integrators = {rk4};
    scene.show = {};
    scene.show.arrows = false;
    scene.show.exact = false;
}

} // namespace fieldlab::testing
