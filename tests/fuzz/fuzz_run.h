#pragma once
// What the fuzz targets of scenes do with an accepted one: a few steps of its first integrator
// from its first state, so that a field that loads is a field that runs.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fieldlab::fuzz {

struct NullObserver final : Observer {
    void onSample(double, const Vector &) override {}
};

/// At most 50 step attempts of scene.integrators.front() on system from x0 over the scene's span.
inline void runAFewSteps(const System &system, const Scene &scene, const std::vector<double> &x0)
{
    InitialValueProblem ivp;
    ivp.t0 = scene.time.t0;
    ivp.t1 = scene.time.t1;
    ivp.x0 = Eigen::Map<const Vector>(x0.data(), Eigen::Index(x0.size()));
    SolverDef def = scene.integrators.front().solver;
    def.maxSteps = std::min<std::int64_t>(def.maxSteps, 50);
    NullObserver observer;
    (void)integrate(system, def, ivp, {}, observer);
}

} // namespace fieldlab::fuzz
