#pragma once
// The window's keys, in one place: the actions take their shortcuts from here, and Help ▸ Keyboard
// Shortcuts lists the actions that carry them. The canvas's own keys (Delete, Backspace) and the
// line editors' keys (arrows, Home, End while typing) do not collide with any of these: the
// arrows are bound only while presenting, when the docks are hidden.

#include <QKeySequence>
#include <QList>

namespace fieldlab::keys {

inline QKeySequence playPause() { return QKeySequence(Qt::Key_Space); }
inline QKeySequence resetAnimation() { return QKeySequence(Qt::Key_Home); }
/// One of the scene's animation frames (time.frame, or geometric ones) forward or back; the animation pauses.
inline QList<QKeySequence> stepForward(bool presenting)
{
    QList<QKeySequence> keys{QKeySequence(Qt::Key_Period)};
    if (presenting)
        keys << QKeySequence(Qt::Key_Right);
    return keys;
}
inline QList<QKeySequence> stepBack(bool presenting)
{
    QList<QKeySequence> keys{QKeySequence(Qt::Key_Comma)};
    if (presenting)
        keys << QKeySequence(Qt::Key_Left);
    return keys;
}
/// The next and previous lesson of the gallery (a presenter's clicker sends these).
inline QKeySequence nextScene() { return QKeySequence(Qt::Key_PageDown); }
inline QKeySequence previousScene() { return QKeySequence(Qt::Key_PageUp); }
inline QKeySequence presentationMode() { return QKeySequence(Qt::Key_F11); }
/// Also leaves presentation mode (else it cancels the runs in progress).
inline QKeySequence stop() { return QKeySequence(Qt::Key_Escape); }
inline QKeySequence lessonOverlay() { return QKeySequence(Qt::Key_Question); }
inline QKeySequence placeSeeds() { return QKeySequence(Qt::Key_S); }
inline QKeySequence pan() { return QKeySequence(Qt::Key_P); }
inline QKeySequence drawField() { return QKeySequence(Qt::Key_D); }
inline QKeySequence eraseStrokes() { return QKeySequence(Qt::Key_E); }
inline QKeySequence fitView() { return QKeySequence(Qt::Key_F); }

} // namespace fieldlab::keys
