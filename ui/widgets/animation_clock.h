#pragma once
// The animation's time: where the canvas draws the runs up to, playing at a speed (one pass over
// the span in 10 s at 1×), stepping a frame (the scene's time.frame) at a time, or set by the
// time slider. It reads the span and the direction of time from the document, so it never holds
// a stale copy of them.

#include <QObject>

#include <utility>

class QTimer;

namespace fieldlab {

class SceneDocument;
struct TimeDef;

/// Where the animation starts and ends: the runs' span in the scene's direction of time.
std::pair<double, double> animatedSpan(const TimeDef &time);

class AnimationClock : public QObject {
    Q_OBJECT

public:
    explicit AnimationClock(const SceneDocument *document, QObject *parent = nullptr);

    /// The animation time, also while whole runs are shown.
    double time() const { return m_time; }
    /// The time the canvas draws up to: NaN for whole runs (reset and paused).
    double shownTime() const { return m_shownTime; }
    bool isPlaying() const { return m_playing; }
    /// The animated span, start first (animatedSpan of the document's time).
    std::pair<double, double> span() const;
    /// 0.25, 0.5, 1, 2 or 4 passes over the span per 10 s.
    void setSpeed(double speed) { m_speed = speed; }

    void togglePlaying();
    /// Back to the start; whole runs are shown unless playing.
    void reset();
    /// One frame forward (+1) or back (−1), pausing. Times are t0 + n·frame exactly; the last
    /// frame is the span's end; the start and the end stop it.
    void stepFrame(int direction);
    /// The time at fraction (0 to 1) of the span, as the time slider sets it.
    void seek(double fraction);

signals:
    void playingChanged(bool playing);
    /// time() or shownTime() changed.
    void timeChanged();

private:
    void advance();
    void show(double time);

    const SceneDocument *m_document;
    QTimer *m_timer;
    double m_time = 0;
    double m_shownTime;
    double m_speed = 1.0;
    bool m_playing = false;
};

} // namespace fieldlab
