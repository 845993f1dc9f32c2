#include "fieldlab/event_locator.h"

namespace fieldlab {

EventCrossing locateEvent(const System &system, const StepSpan &span, const Vector &gStart, const Vector &gEnd,
                          Vector &xEvent, EventScratch &scratch)
{
    const int eventCount = int(gStart.size());
    StepInterpolant interpolant(span, scratch.fA, scratch.fB);
    Vector &g = scratch.g;
    g.resize(eventCount);
    EventCrossing first;
    for (int i = 0; i < eventCount; ++i) {
        if (!(gStart[i] >= 0 && gEnd[i] < 0))
            continue;
        double lo = 0, hi = 1;
        for (int k = 0; k < 60 && hi - lo > 1e-15; ++k) {
            const double mid = 0.5 * (lo + hi);
            interpolant.smooth(mid, xEvent);
            system.eventFunctions(span.tA + mid * (span.tB - span.tA), xEvent, g);
            (g[i] >= 0 ? lo : hi) = mid;
        }
        if (hi < first.theta) {
            first.theta = hi;
            first.event = i;
        }
    }
    if (first.event >= 0)
        interpolant.smooth(first.theta, xEvent);
    return first;
}

} // namespace fieldlab
