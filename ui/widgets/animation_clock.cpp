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

std::pair<double, double> animatedSpan(const TimeDef &time)
{
    const double span = time.t1 - time.t0;
    switch (time.direction) {
    case TimeDirection::OneWay:
        break;
    case TimeDirection::Backward:
        return {time.t0, time.t0 - span};
    case TimeDirection::Both:
        return {time.t0 - std::abs(span), time.t0 + std::abs(span)};
    }
    return {time.t0, time.t1};
}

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
    const auto [start, end] = span();
    const double frame = m_document->scene().time.frame;
    if (start == end || !(frame > 0))
        return;
    const double sign = end > start ? 1.0 : -1.0;
    const double frames = std::abs(end - start) / frame; // the last one may be partial: it ends at `end`
    // Counted from the start, so that n frames forward and n back return exactly where they began;
    // a time between frames (a paused animation) goes to the neighbouring frame.
    const double at = (m_time - start) * sign / frame;
    constexpr double kSlack = 1e-9;
    double n = direction > 0 ? std::floor(at + kSlack) + 1 : std::ceil(at - kSlack) - 1;
    n = std::clamp(n, 0.0, std::ceil(frames - kSlack));
    m_time = n >= frames ? end : start + sign * n * frame;
    show(m_time);
}

void AnimationClock::seek(double fraction)
{
    const auto [start, end] = span();
    m_time = start + (end - start) * fraction;
    show(m_time);
}

void AnimationClock::advance()
{
    const auto [start, end] = span();
    const double span = end - start;
    m_time += span * m_speed * (m_timer->interval() / 1000.0) / kSecondsPerSpan;
    if ((span > 0 && m_time >= end) || (span < 0 && m_time <= end)) {
        m_time = end;
        togglePlaying();
    }
    show(m_time);
}

} // namespace fieldlab
