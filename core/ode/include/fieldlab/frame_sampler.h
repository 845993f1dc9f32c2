#pragma once
// Output at animation frames t₀, t₀ + Δf, t₀ + 2Δf, … or, on a logarithmic time axis, at
// t₀ and geometric frames t_first·r^k (METHODS.md §4).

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

/// How the frames of a run are spaced in time.
enum class FrameSpacing {
    Uniform,   ///< t₀ + kΔ up to t₁: equal steps in t
    Geometric, ///< t₀, then t_first·r^k up to t₁: equal steps in log t (Robertson's 1e-6 to 1e11)
};

/// The frame times of one run, in order from t₀ to t₁ (both included): the one place they are
/// computed, for the runs' output (FrameSampler), the window's animation clock and frame keys,
/// and the command line.
class FrameTimes {
public:
    /// t₀ + kΔ (Δ = |interval|, toward t₁), k = 0 … K, none past t₁, then t₁ (which replaces the
    /// last when within 1e-9 Δ of it): the last frame is t₁ exactly whatever Δ.
    static FrameTimes uniform(double t0, double t1, double interval);
    /// t₀, then t_first·r^k, k = 0 … count − 1, r = (t₁/t_first)^(1/(count − 1)), the last t₁
    /// exactly; needs 0 ≤ t₀ < t_first < t₁ and count ≥ 2 (validateFrames says so).
    static FrameTimes geometric(double t0, double t1, double first, std::int64_t count);

    /// Frames, t₀ and t₁ included.
    std::int64_t size() const { return m_size; }
    /// Frame k (0: t₀, size() − 1: t₁).
    double at(std::int64_t k) const;
    double t0() const { return m_t0; }
    double t1() const { return m_t1; }
    FrameSpacing spacing() const { return m_spacing; }
    /// The ratio r = t_{k+1}/t_k of geometric frames (1 for uniform ones).
    double ratio() const { return m_ratio; }

    /// Where t is among the frames, 0 at t₀: k at frame k; between frames linear in t (uniform,
    /// (t − t₀)/Δ, so that the last partial frame ends at length()), or in log t between
    /// geometric frames (k + log(t/t_k)/log r), linear from t₀ to t_first. Clamped to [0, length()].
    double position(double t) const;
    /// The time at position p (position's inverse; clamped to t₀ … t₁).
    double timeAt(double p) const;
    /// position(t₁): |t₁ − t₀|/Δ uniform, count geometric.
    double length() const;

private:
    FrameTimes() = default;
    /// t₀ + kΔ in the direction of t₁.
    double regularTime(std::int64_t k) const;

    FrameSpacing m_spacing = FrameSpacing::Uniform;
    double m_t0 = 0, m_t1 = 0, m_direction = 1;
    double m_interval = 0;            ///< Δ, uniform
    double m_first = 0, m_ratio = 1;  ///< t_first and r, geometric
    double m_logRatio = 0;            ///< log r
    std::int64_t m_size = 0;
};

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
    /// fA, fB: where the Hermite end derivatives go, kept by the caller from step to step so that
    /// a step's interpolant allocates nothing once they have the state's size. startKnown: fA
    /// already holds f(tA, xA) (the previous step's f at its end, which is this one's start).
    StepInterpolant(const StepSpan &span, Vector &fA, Vector &fB, bool startKnown = false)
        : m_span(span), m_fA(fA), m_fB(fB), m_startKnown(startKnown)
    {
    }
    /// Dense output, or cubic Hermite: order 3 between the ends whatever the method, within the
    /// hull rule above. Linear where either is not finite (f undefined at an end the method never
    /// evaluated there, as the implicit midpoint's t0 of y/t): the ends of an accepted step are
    /// finite, so are its frames.
    void smooth(double theta, Vector &out);
    /// xA + θ (xB − xA).
    void linear(double theta, Vector &out) const;
    /// Values smooth() gave that the hull rule changed (one per call that changed a component).
    std::int64_t limited() const { return m_limited; }
    /// Whether fB holds f(tB, xB): the derivatives were evaluated.
    bool endDerivativeKnown() const { return m_haveDerivatives; }

private:
    /// The interpolant before the hull rule.
    void unlimited(double theta, Vector &out);
    /// f at both ends, evaluated once; false when either is not finite (or there is no f).
    bool derivatives();
    /// The hull rule on out, the interpolant at theta: true when it changed a component.
    bool keepToTheEnds(double theta, Vector &out);

    const StepSpan &m_span;
    Vector &m_fA, &m_fB;
    bool m_startKnown;
    bool m_haveDerivatives = false;
    bool m_derivativesFinite = false;
    std::int64_t m_limited = 0;
};

/// Emits X at the frame times from the steps of a run, in either direction.
class FrameSampler {
public:
    using Emit = std::function<void(double t, const Vector &x)>;

    /// Frames at t0 + kΔ (Δ = |interval|, direction of t1 − t0) up to t1 included.
    FrameSampler(double t0, double t1, double interval, FrameMode mode, Emit emit);
    /// Frames at the given times.
    FrameSampler(FrameTimes times, FrameMode mode, Emit emit);

    /// The same sampler for another run's frames (a run of a kept stepper): its buffers are kept,
    /// so that a warm run allocates nothing; the frame count restarts from the first frame.
    void restart(const FrameTimes &times, FrameMode mode, Emit emit);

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
    FrameTimes m_times;
    double m_direction;
    FrameMode m_mode;
    Emit m_emit;
    std::int64_t m_next = 0, m_limited = 0;
    Vector m_out, m_fA, m_fB; // a frame, and the Hermite end derivatives of the current step
    /// m_fB is f at (m_endT, m_endX), the last step's end: the next step's f at its start when it
    /// starts there, the same bits (f is a function of t and x: System::evaluate is const).
    /// Forgotten by start() and restart().
    bool m_endKnown = false;
    double m_endT = 0;
    Vector m_endX;
};

} // namespace fieldlab
