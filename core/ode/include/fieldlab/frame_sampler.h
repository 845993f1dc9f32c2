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
class StepInterpolant {
public:
    explicit StepInterpolant(const StepSpan &span) : m_span(span) {}
    /// Dense output, or cubic Hermite: order 3 between the ends whatever the method. Linear where
    /// either is not finite (f undefined at an end the method never evaluated there, as the
    /// implicit midpoint's t0 of y/t): the ends of an accepted step are finite, so are its frames.
    void smooth(double theta, Vector &out);
    /// xA + θ (xB − xA).
    void linear(double theta, Vector &out) const;

private:
    const StepSpan &m_span;
    Vector m_fA, m_fB;
    bool m_haveDerivatives = false;
    bool m_derivativesFinite = false;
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

private:
    double frameTime(std::int64_t k) const;
    /// t0 + kΔ in the direction of t1.
    double regularTime(std::int64_t k) const;

    double m_t0, m_t1, m_interval;
    double m_direction;
    FrameMode m_mode;
    Emit m_emit;
    std::int64_t m_next = 0, m_count = 0;
    Vector m_out;
};

} // namespace fieldlab
