#pragma once
// Presentation mode (View ▸ Presentation Mode, F11): the window full screen, the docks, the menu
// bar and every toolbar but the animation's hidden, the canvas drawn at kPresentationScale (thicker
// curves, larger fonts, markers and arrows). Leaving it restores exactly what was there: the window
// state, the docks that were visible (and only those), the bars and the canvas's style.

#include <QFont>
#include <QList>
#include <QObject>
#include <QPointer>

class QAction;
class QDockWidget;
class QMainWindow;
class QToolBar;

namespace fieldlab {

class CanvasWidget;
class LessonOverlay;

class PresentationMode : public QObject {
    Q_OBJECT

public:
    /// keep: the toolbar left visible; its actions stay, and toggle (the mode's own action) is
    /// added to it while presenting so that a mouse can leave the mode too.
    PresentationMode(QMainWindow *window, CanvasWidget *canvas, LessonOverlay *overlay, QToolBar *keep,
                     QObject *parent = nullptr);

    bool isActive() const { return m_active; }
    /// The action that toggles the mode (checkable); its checked state follows the mode.
    void setToggleAction(QAction *toggle);
    /// The docks that were visible when the mode was entered (empty when not presenting).
    QList<QDockWidget *> restoredDocks() const;

public slots:
    void setActive(bool on);

signals:
    void activeChanged(bool active);

private:
    void enter();
    void leave();

    QMainWindow *m_window;
    CanvasWidget *m_canvas;
    LessonOverlay *m_overlay;
    QToolBar *m_keep;
    QAction *m_toggle = nullptr;
    bool m_active = false;
    Qt::WindowStates m_windowState;
    double m_scaleBefore = 1.0;
    bool m_menuBarVisible = true;
    QFont m_barFont, m_statusFont;
    QList<QPointer<QDockWidget>> m_visibleDocks;
    QList<QPointer<QToolBar>> m_visibleToolBars;
};

} // namespace fieldlab
