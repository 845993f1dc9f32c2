#pragma once
// Output at animation frames t₀, t₀ + Δf, t₀ + 2Δf, … (METHODS.md §4).

#include "fieldlab/types.h"

#include <cstdint>
#include <functional>

namespace fieldlab {

enum class FrameMode {
    Clamp,   ///< never step past the next frame: h ← min(h, t_f − t); the frame is a step end
    Linear,  ///< overshoot, then X(t_f) = X(t−h) + (t_f − (t−h))/h · (X(t) − X(t−h))
    Hermite, ///< overshoot, then the method's dense output, or the cubic Hermite from f at both ends
};

const char *frameModeName(FrameMode mode);
bool parseFrameMode(const std::string &text, FrameMode &mode);

/// The interpolants available on one step [tA, tB] for FrameSampler::onStep.
struct StepSpan {
    double tA, tB;
    const Vector &xA, &xB;
    /// The method's own continuous extension X(tA + θ(tB − tA)), when it has one.
    std::function<void(double theta, Vector &out)> dense;
    /// f(X, t), for the Hermite derivatives when there is no dense output (counted by the caller).
    std::function<void(double t, const Vector &x, Vector &dxdt)> derivative;
};

/// Evaluates a step's interpolant: the method's dense output when it has one, otherwise the cubic
/// Hermite through both ends and their derivatives (f evaluated once, on first use).
///
/// Kept to what the step's ends say (the hull rule), per component, with Δ = x_B − x_A:
/// - monotone ends (h f_A and h f_B of the sign of Δ, or 0): the solution is taken as monotone on
///   the step, and the value stays in the hull [min(x_A, x_B), max(x_A, x_B)]. The cubic Hermite's
///   slopes are cut by Fritsch & Carlson's limiter wherever α² + β² > 9 (α = h f_A/Δ, β = h f_B/Δ),
///   on the whole step, which makes it monotone: a resolved step (α, β ≈ 1) is never touched, and
///   x' = x² at h = 0.3 no longer gives −4.3e8 between two positive steps. A dense output that
///   leaves the hull is replaced by that limited cubic;
/// - a turning point (the slopes disagree): out of the hull by at most h · max(|f_A|, |f_B|) / 4,
///   the cubic Hermite's own bound (its slope terms are h(f_A θ(1−θ)² − f_B θ²(1−θ))); a dense
///   output beyond it is replaced by the cubic Hermite.
class StepInterpolant {
public:
    explicit StepInterpolant(const StepSpan &span) : m_span(span) {}
    /// Dense output, or cubic Hermite: order 3 between the ends whatever the method, within the
    /// hull rule above. Linear where either is not finite (f undefined at an end the method never
    /// evaluated there, as the implicit midpoint's t0 of y/t): the ends of an accepted step are
    /// finite, so are its frames.
    void smooth(double theta, Vector &out);
    /// xA + θ (xB − xA).
    void linear(double theta, Vector &out) const;
    /// Values smooth() gave that the hull rule changed (one per call that changed a component).
    std::int64_t limited() const { return m_limited; }

private:
    /// The interpolant before the hull rule.
    void unlimited(double theta, Vector &out);
    /// f at both ends, evaluated once; false when either is not finite (or there is no f).
    bool derivatives();
    /// The hull rule on out, the interpolant at theta: true when it changed a component.
    bool keepToTheEnds(double theta, Vector &out);

    const StepSpan &m_span;
    Vector m_fA, m_fB;
    bool m_haveDerivatives = false;
    bool m_derivativesFinite = false;
    std::int64_t m_limited = 0;
};

/// Emits X at regular frame times from the steps of a run, in either direction.
class FrameSampler {
public:
    using Emit = std::function<void(double t, const Vector &x)>;

    /// Frames at t0 + kΔ (Δ = |interval|, direction of t1 − t0) up to t1 included.
    FrameSampler(double t0, double t1, double interval, FrameMode mode, Emit emit);

    FrameMode mode() const { return m_mode; }
    /// The frame at t0.
    void start(const Vector &x0);
    /// The next frame time not yet emitted (±∞ past the last one).
    double nextFrame() const;
    bool finished() const;
    /// Emits every frame in (tA, tB] of an accepted step.
    void onStep(const StepSpan &span);
    /// Frames the hull rule changed so far (StepInterpolant): the steps around them are too long
    /// for the solution's curve (a blow-up, a stiff transient at an explicit method's limit).
    std::int64_t limitedFrames() const { return m_limited; }

private:
    double frameTime(std::int64_t k) const;
    /// t0 + kΔ in the direction of t1.
    double regularTime(std::int64_t k) const;

    double m_t0, m_t1, m_interval;
    double m_direction;
    FrameMode m_mode;
    Emit m_emit;
    std::int64_t m_next = 0, m_count = 0, m_limited = 0;
    Vector m_out;
};

} // namespace fieldlab
