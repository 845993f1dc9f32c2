#include "fieldlab/both_directions.h"

#include <cmath>

namespace fieldlab {

Trajectory BothDirections::joined() const
{
    Trajectory all;
    all.dimension = forward.dimension != 0 ? forward.dimension : backward.dimension;
    const std::size_t n = std::size_t(all.dimension);
    // Both runs start with the seed; the forward run keeps it.
    const std::size_t skip = forward.size() > 0 ? 1 : 0;
    for (std::size_t k = backward.size(); k-- > skip;) {
        all.times.push_back(backward.times[k]);
        all.states.insert(all.states.end(), backward.states.begin() + std::ptrdiff_t(k * n),
                          backward.states.begin() + std::ptrdiff_t((k + 1) * n));
    }
    all.times.insert(all.times.end(), forward.times.begin(), forward.times.end());
    all.states.insert(all.states.end(), forward.states.begin(), forward.states.end());
    return all;
}

BothDirections integrateBothDirections(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                                       const OutputDef &output, RunControl *control)
{
    BothDirections runs;
    // A zero, infinite or NaN span is refused by integrate() itself, with its message, in both runs.
    const double reach = std::abs(ivp.t1 - ivp.t0);
    runs.backwardResult = integrate(system, def, {ivp.t0, ivp.t0 - reach, ivp.x0}, output, runs.backward, control);
    runs.forwardResult = integrate(system, def, {ivp.t0, ivp.t0 + reach, ivp.x0}, output, runs.forward, control);
    return runs;
}

} // namespace fieldlab
