#pragma once
// Telling a Zeno sequence of impacts (infinitely many events before a finite time t∞, a ball
// coming to rest) from a long but legitimate one (an elastic ball bouncing forever, many balls).

#include <cstdint>
#include <vector>

namespace fieldlab {

/// Watches the event instants of every event function on its own (a Zeno sequence of the whole
/// system has at least one function firing infinitely often, and a subsequence of a converging
/// sequence converges; balls bouncing side by side never merge into one shrinking sequence).
///
/// For one function with instants τ₁ < τ₂ < … and intervals dₖ = τₖ − τₖ₋₁, a Zeno sequence has
/// dₖ → 0 with Σ dₖ finite; a geometric one (ratio r = dₖ/dₖ₋₁ < 1) accumulates at
/// t∞ = τₖ + dₖ r/(1 − r). Two ways the accumulation shows in floating point:
///  - converged: three intervals in a row shrink and the extrapolated rest dₖ r/(1 − r) is at most
///    the time resolution (1e-12 of the span), as for a floor at y = 0;
///  - stalled on round-off: the intervals fell by kCollapse (10⁴) from the start of the shrinking
///    run and then stop shrinking, at a floor set by the rounding of the state (a floor at y = 0.5
///    keeps y to 5.6e-17, so a ball resting on it leaves and lands again every ≈ 4e-9 s): three
///    such events that did not shrink, with no whole step between any two of them (each found in
///    the first step after the last event), which a step-resolved cycle (Euler's impacts 3h
///    apart, each after whole steps) never meets;
///  - no progress: three intervals in a row at most the time resolution (a ball that stops dead).
/// A growth of an interval by more than kNewFlight (×10) starts a new run: a new flight.
class ZenoGuard {
public:
    /// span = |t1 − t0|, s: the time resolution is 1e-12 · span.
    explicit ZenoGuard(double span) : m_resolution(1e-12 * span) {}

    /// Forgets every event, for a new run over span (the histories' storage is kept).
    void restart(double span);

    /// A step was accepted with no event in it: progress for every function.
    void wholeStep() { ++m_wholeSteps; }

    /// Event i happened at t (after any whole steps reported since its last one); true when its
    /// instants accumulate (a Zeno sequence: the run must stop there).
    bool onEvent(int i, double t);

    static constexpr double kCollapse = 1e4;
    static constexpr double kNewFlight = 10;
    static constexpr int kInARow = 3;

private:
    struct History {
        double last = 0;           ///< τ of the previous event, s
        double interval = -1;      ///< d of the previous event, s (−1: none yet)
        double runStart = 0;       ///< the largest interval of the current run, s
        int shrinking = 0;         ///< intervals in a row that shrank
        int stalled = 0;           ///< collapsed events that did not shrink, no whole step between
        int tiny = 0;              ///< intervals in a row at the time resolution
        std::int64_t wholeSteps = 0; ///< m_wholeSteps at the previous event
        bool seen = false;
    };
    double m_resolution;
    std::int64_t m_wholeSteps = 0;
    std::vector<History> m_histories; ///< by event index, grown to the largest seen
};

} // namespace fieldlab
