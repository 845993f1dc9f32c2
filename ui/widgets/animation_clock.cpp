#include "widgets/animation_clock.h"

#include "widgets/scene_document.h"

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// Seconds of wall time one pass over the scene's time span takes at speed 1×.
constexpr double kSecondsPerSpan = 10.0;

} // namespace

AnimationClock::AnimationClock(const SceneDocument *document, QObject *parent)
    : QObject(parent), m_document(document), m_timer(new QTimer(this)), m_shownTime(std::nan(""))
{
    m_timer->setInterval(16);
    connect(m_timer, &QTimer::timeout, this, &AnimationClock::advance);
}

std::pair<double, double> AnimationClock::span() const { return animatedSpan(m_document->scene().time); }

void AnimationClock::show(double time)
{
    m_shownTime = time;
    emit timeChanged();
}

void AnimationClock::togglePlaying()
{
    m_playing = !m_playing;
    emit playingChanged(m_playing);
    if (m_playing) {
        const auto [start, end] = span();
        if (!std::isfinite(m_shownTime) || (end - start) * (m_time - end) >= 0)
            m_time = start;
        m_timer->start();
        show(m_time);
    } else {
        m_timer->stop();
        emit timeChanged();
    }
}

void AnimationClock::reset()
{
    m_time = span().first;
    show(m_playing ? m_time : std::nan(""));
}

void AnimationClock::stepFrame(int direction)
{
    if (m_playing)
        togglePlaying();
    const FrameTimes frames = this->frames();
    if (!(frames.length() > 0))
        return;
    // Counted from the start, so that n frames forward and n back return exactly where they began;
    // a time between frames (a paused animation) goes to the neighbouring frame.
    const double at = frames.position(m_time);
    constexpr double kSlack = 1e-9;
    const double n = direction > 0 ? std::floor(at + kSlack) + 1 : std::ceil(at - kSlack) - 1;
    m_time = frames.at(std::int64_t(std::clamp(n, 0.0, double(frames.size() - 1))));
    show(m_time);
}

void AnimationClock::seek(double fraction)
{
    const FrameTimes frames = this->frames();
    m_time = frames.timeAt(fraction * frames.length());
    show(m_time);
}

double AnimationClock::fraction() const
{
    const FrameTimes frames = this->frames();
    return frames.length() > 0 ? frames.position(m_time) / frames.length() : 0.0;
}

FrameTimes AnimationClock::frames() const { return animationFrames(m_document->scene().time); }

void AnimationClock::advance() { advanceBy(m_timer->interval() / 1000.0); }

void AnimationClock::advanceBy(double seconds)
{
    // A constant rate in frames: uniform frames, a constant rate in t; geometric ones, in log t.
    const FrameTimes frames = this->frames();
    const double length = frames.length();
    const double p = frames.position(m_time) + length * m_speed * seconds / kSecondsPerSpan;
    m_time = frames.timeAt(p);
    if (p >= length) {
        m_time = frames.t1();
        if (m_playing)
            togglePlaying();
    }
    show(m_time);
}

} // namespace fieldlab
