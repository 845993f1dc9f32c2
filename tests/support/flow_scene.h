#pragma once
// A scene with show.flow for the suites of animated exports: Euler's and RK4's flows on the
// rotation (the guide's flow scene, with 300 tracers a method and a short lifetime, so that the
// tracers respawn within a short animation), one seed, no arrows.

namespace fieldlab::testing {

inline constexpr const char *kFlowSceneJson = R"({
  "fieldlab": 1,
  "title": "Euler's and RK4's flows on the rotation",
  "field": {"kind": "preset", "name": "rotation"},
  "view": {"x": [-2, 2], "y": [-2, 2]},
  "seeds": [[1, 0]],
  "time": {"t0": 0, "t1": 3, "frame": 0.04},
  "integrators": [{"method": "euler", "h": 0.2}, {"method": "rk4", "h": 0.2}],
  "show": {"arrows": false, "exact": false,
           "flow": {"tracers": 300, "method": ["euler", "rk4"], "lifetime": 1.3, "seed": 1}}
})";

} // namespace fieldlab::testing
