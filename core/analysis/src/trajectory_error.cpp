#include "fieldlab/trajectory_error.h"

#include <cmath>

namespace fieldlab {

ErrorSeries errorAlong(const Trajectory &run, const Trajectory &reference, double interval)
{
    ErrorSeries series;
    if (run.size() == 0)
        return series;
    const double slack = 1e-6 * interval;
    const double t0 = run.times[0];
    std::size_t j = 0;
    for (std::size_t i = 0; i < run.size(); ++i) {
        while (j < reference.size() && std::abs(reference.times[j] - t0) < std::abs(run.times[i] - t0) - slack)
            ++j;
        if (j >= reference.size())
            break;
        if (std::abs(reference.times[j] - run.times[i]) <= slack) {
            series.t.push_back(run.times[i]);
            series.error.push_back((run.state(i) - reference.state(j)).cwiseAbs().maxCoeff());
        }
    }
    return series;
}

std::vector<std::size_t> stepEnds(const Trajectory &run)
{
    std::vector<std::size_t> list;
    if (run.size() == 0)
        return list;
    list.push_back(0);
    const double t0 = run.times[0];
    std::size_t i = 1;
    for (const StepRecord &s : run.steps) {
        if (!s.accepted)
            continue;
        const double end = std::abs(s.t + s.h - t0);
        while (i < run.size() && std::abs(run.times[i] - t0) < end * (1 - 1e-12))
            ++i;
        if (i < run.size() && std::abs(std::abs(run.times[i] - t0) - end) <= 1e-12 * end)
            list.push_back(i++);
    }
    return list;
}

} // namespace fieldlab
