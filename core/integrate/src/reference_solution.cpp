#include "fieldlab/reference_solution.h"

#include <cmath>

namespace fieldlab {

ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, double interval,
                                    RunControl *control)
{
    ReferenceSolution reference;
    const double span = ivp.t1 - ivp.t0;
    const double step = std::abs(interval) > 0 ? std::abs(interval) : std::abs(span) / 400;
    if (system.hasExactSolution()) {
        const auto count = std::size_t(std::floor(std::abs(span) / step + 1e-9));
        Vector x(system.dimension());
        for (std::size_t i = 0; i <= count; ++i) {
            const double t = ivp.t0 + std::copysign(double(i) * step, span);
            system.exactSolution(ivp.t0, ivp.x0, t, x);
            reference.trajectory.onSample(t, x);
        }
        if (reference.trajectory.times.back() != ivp.t1) {
            system.exactSolution(ivp.t0, ivp.x0, ivp.t1, x);
            reference.trajectory.onSample(ivp.t1, x);
        }
        reference.source = "exact";
        reference.ok = true;
        return reference;
    }
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = step;
    output.frameMode = FrameMode::Hermite;
    for (const char *method : {"dopri5", "radau5"}) {
        SolverDef def;
        def.method = method;
        def.adaptive = true;
        def.h = 0;
        def.tolerance = Tolerance::mixed(1e-10, 1e-10);
        // The explicit try is bounded so that a stiff problem falls through to radau5 quickly.
        def.maxSteps = def.method == "dopri5" ? 200000 : 1000000;
        Trajectory trajectory;
        const RunResult result = integrate(system, def, ivp, output, trajectory, control);
        reference.trajectory = std::move(trajectory);
        reference.source = std::string(method) + " at 1e-10";
        reference.ok = result.status == RunStatus::Ok;
        if (reference.ok || result.status == RunStatus::Cancelled)
            break;
    }
    return reference;
}

} // namespace fieldlab
