#include "fieldlab/output_policy.h"

namespace fieldlab {

OutputPolicy::OutputPolicy(const OutputDef &def, double t0, double t1, Observer &observer,
                           std::optional<FrameSampler> &kept)
    : m_observer(observer),
      m_steps(def.kind != OutputDef::Kind::Frames),
      m_clamp(def.kind != OutputDef::Kind::EveryStep && def.frameMode == FrameMode::Clamp)
{
    if (def.kind == OutputDef::Kind::EveryStep)
        return;
    // One pointer captured: std::function keeps it in place, without the heap.
    FrameSampler::Emit emitter = [this](double t, const Vector &x) { emit(t, x); };
    if (kept)
        kept->restart(frameTimes(def, t0, t1), def.frameMode, std::move(emitter));
    else
        kept.emplace(frameTimes(def, t0, t1), def.frameMode, std::move(emitter));
    m_sampler = &*kept;
}

FrameTimes frameTimes(const OutputDef &output, double t0, double t1)
{
    if (output.frameSpacing == FrameSpacing::Geometric)
        return FrameTimes::geometric(t0, t1, output.firstFrame, output.frameCount);
    return FrameTimes::uniform(t0, t1, output.frameInterval);
}

void OutputPolicy::start(double t0, const Vector &x0)
{
    if (m_sampler)
        m_sampler->start(x0);
    else
        emit(t0, x0);
}

void OutputPolicy::step(const StepSpan &span)
{
    if (m_sampler)
        m_sampler->onStep(span);
    stepEnd(span.tB, span.xB);
}

void OutputPolicy::framesUpTo(const StepSpan &cut)
{
    if (m_sampler)
        m_sampler->onStep(cut);
}

void OutputPolicy::afterJump(double t, const Vector &x)
{
    if (m_steps)
        emit(t, x);
}

void OutputPolicy::emit(double t, const Vector &x)
{
    m_observer.onSample(t, x);
    m_lastEmitted = t;
}

} // namespace fieldlab
