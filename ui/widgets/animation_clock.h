#pragma once
// The animation's time: where the canvas draws the runs up to, playing at a speed (one pass over
// the span in 10 s at 1×), stepping a frame at a time, or set by the time slider. Its frames are
// the scene's (animationFrames, scene_solver.h): every time.frame, or geometric ones on a
// logarithmic time axis, where playing moves at a constant rate in frames, so that each decade of
// t takes the same wall time. It reads the span, the frames and the direction of time from the
// document, so it never holds a stale copy of them.

#include "fieldlab/scene_solver.h"

#include <QObject>

#include <utility>

class QTimer;

namespace fieldlab {

class SceneDocument;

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
    /// One frame forward (+1) or back (−1), pausing. Times are the frames' exactly (t0 + n·frame,
    /// or t_first·r^n); the last frame is the span's end; the start and the end stop it.
    void stepFrame(int direction);
    /// The time at fraction (0 to 1) of the frames (of the span, for uniform ones; of log t for
    /// geometric ones), as the time slider sets it.
    void seek(double fraction);
    /// Where time() is, as seek's fraction: the time slider's position.
    double fraction() const;
    /// What one tick of the playing animation does after `seconds` of wall time: the position
    /// among the frames moves by length · speed · seconds / 10 s (a constant rate in t for
    /// uniform frames, in log t for geometric ones); at the end the animation stops there.
    void advanceBy(double seconds);

signals:
    void playingChanged(bool playing);
    /// time() or shownTime() changed.
    void timeChanged();

private:
    FrameTimes frames() const;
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
