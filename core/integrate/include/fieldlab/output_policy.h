#pragma once
// What a run gives its observer (METHODS.md §4): the end of every accepted step, the frames
// (uniform or geometric), or both in time order.

#include "fieldlab/frame_sampler.h"
#include "fieldlab/integrator.h"

#include <cstdint>
#include <limits>
#include <optional>

namespace fieldlab {

/// The output of one run, as OutputDef asks for it.
class OutputPolicy {
public:
    /// Frames (when asked for) at frameTimes(def, t0, t1); the samples go to observer. The frame
    /// sampler is kept in `kept` (made there on first use, restarted after), so that the runs of a
    /// kept stepper (ControlledStepper::LoopBuffers) do not build one each.
    OutputPolicy(const OutputDef &def, double t0, double t1, Observer &observer, std::optional<FrameSampler> &kept);
    OutputPolicy(const OutputPolicy &) = delete;
    OutputPolicy &operator=(const OutputPolicy &) = delete;

    /// The sample at t0: the first frame, or the first step end.
    void start(double t0, const Vector &x0);
    /// Whether the end of every step is given (EveryStep, StepsAndFrames).
    bool keepsStepEnds() const { return m_steps; }
    /// Whether frames are given (Frames, StepsAndFrames).
    bool hasFrames() const { return m_sampler != nullptr; }
    /// Whether a step must not pass the next frame (FrameMode::Clamp).
    bool clampsToFrames() const { return m_clamp; }
    /// The next frame time not yet given (only with frames).
    double nextFrame() const { return m_sampler->nextFrame(); }
    /// Frames the interpolant's hull rule changed (FrameSampler::limitedFrames; 0 without frames).
    std::int64_t limitedFrames() const { return m_sampler ? m_sampler->limitedFrames() : 0; }
    /// Whether a frame is due within the step from t to tNew (its end included, to rounding).
    bool frameDue(double t, double tNew, double direction) const
    {
        return m_sampler && direction * (m_sampler->nextFrame() - tNew) <= 1e-12 * std::abs(tNew - t);
    }
    /// The end of a step in which no frame is due.
    void stepEnd(double t, const Vector &x)
    {
        if (m_steps && m_lastEmitted != t)
            emit(t, x);
    }
    /// A step's output: its frames, then its end unless a frame fell exactly on it.
    void step(const StepSpan &span);
    /// The frames of a step cut at an event (its end is given after the jump, by afterJump).
    void framesUpTo(const StepSpan &cut);
    /// The state just after a jump at t (the new velocity), when step ends are kept.
    void afterJump(double t, const Vector &x);

private:
    void emit(double t, const Vector &x);

    Observer &m_observer;
    bool m_steps, m_clamp;
    double m_lastEmitted = std::numeric_limits<double>::quiet_NaN();
    FrameSampler *m_sampler = nullptr; ///< the kept sampler, null without frames
};

} // namespace fieldlab
