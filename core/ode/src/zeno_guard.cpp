#include "fieldlab/zeno_guard.h"

#include <algorithm>

namespace fieldlab {

void ZenoGuard::restart(double span)
{
    m_resolution = 1e-12 * span;
    m_wholeSteps = 0;
    std::fill(m_histories.begin(), m_histories.end(), History{});
}

bool ZenoGuard::onEvent(int i, double t)
{
    if (std::size_t(i) >= m_histories.size())
        m_histories.resize(std::size_t(i) + 1);
    History &h = m_histories[std::size_t(i)];
    const bool noWholeStep = h.seen && h.wholeSteps == m_wholeSteps;
    h.wholeSteps = m_wholeSteps;
    if (!h.seen) {
        h.seen = true;
        h.last = t;
        return false;
    }
    const double d = t - h.last >= 0 ? t - h.last : h.last - t; // a backward run has τ decreasing
    h.last = t;
    const double previous = h.interval;
    h.interval = d;
    // No progress in time: intervals at the time resolution (a ball that stops dead, e = 0).
    h.tiny = d <= m_resolution ? h.tiny + 1 : 0;
    if (h.tiny >= kInARow)
        return true;
    if (previous < 0 || d > kNewFlight * previous) { // the first interval, or a new flight
        h.runStart = d;
        h.shrinking = 0;
        h.stalled = 0;
        return false;
    }
    if (d > h.runStart)
        h.runStart = d;
    const bool shrank = d < previous || d == 0;
    h.shrinking = shrank ? h.shrinking + 1 : 0;
    // Converged: the geometric rest d r/(1 − r) = d²/(previous − d) is below the time resolution.
    if (h.shrinking >= kInARow && (d == 0 || d * d <= m_resolution * (previous - d)))
        return true;
    // Stalled on round-off: collapsed, no longer shrinking, each event in the first step after the
    // last one (a whole step in between is progress and starts the count again).
    if (!noWholeStep)
        h.stalled = 0;
    else if (!shrank && d * kCollapse <= h.runStart)
        ++h.stalled;
    return h.stalled >= kInARow;
}

} // namespace fieldlab
