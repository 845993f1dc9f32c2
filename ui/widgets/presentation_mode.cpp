#include "widgets/presentation_mode.h"
#include "widgets/canvas_widget.h"
#include "widgets/lesson_overlay.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

namespace fieldlab {

namespace {

/// The toolbar's and the status bar's text while presenting, against their own (about 1.5×, as the
/// canvas's 1.8× would crowd the toolbar's time slider off a 1280-pixel projector).
constexpr double kBarFontFactor = 1.5;

/// Every action of a menu and its submenus.
void collectActions(const QList<QAction *> &actions, QList<QAction *> &out)
{
    for (QAction *a : actions) {
        if (a->menu() != nullptr)
            collectActions(a->menu()->actions(), out);
        else if (!a->isSeparator())
            out << a;
    }
}

} // namespace

PresentationMode::PresentationMode(QMainWindow *window, CanvasWidget *canvas, LessonOverlay *overlay, QToolBar *keep,
                                   QObject *parent)
    : QObject(parent), m_window(window), m_canvas(canvas), m_overlay(overlay), m_keep(keep)
{
}

void PresentationMode::setToggleAction(QAction *toggle) { m_toggle = toggle; }

QList<QDockWidget *> PresentationMode::restoredDocks() const
{
    QList<QDockWidget *> docks;
    for (const QPointer<QDockWidget> &d : m_visibleDocks)
        if (d)
            docks << d;
    return docks;
}

void PresentationMode::setActive(bool on)
{
    if (on == m_active)
        return;
    if (on)
        enter();
    else
        leave();
    m_active = on;
    if (m_toggle != nullptr) {
        const QSignalBlocker block(m_toggle);
        m_toggle->setChecked(on);
    }
    emit activeChanged(on);
}

void PresentationMode::enter()
{
    // The menu bar and the other toolbars are hidden, and Qt ignores the shortcuts of actions
    // whose only widgets are hidden: the window itself carries them while presenting.
    QList<QAction *> actions;
    collectActions(m_window->menuBar()->actions(), actions);
    for (QToolBar *bar : m_window->findChildren<QToolBar *>())
        collectActions(bar->actions(), actions);
    for (QAction *a : actions)
        if (!a->shortcuts().isEmpty() && !m_window->actions().contains(a))
            m_window->addAction(a);

    m_windowState = m_window->windowState();
    m_visibleDocks.clear();
    for (QDockWidget *dock : m_window->findChildren<QDockWidget *>())
        if (dock->parentWidget() == m_window && dock->toggleViewAction()->isChecked()) {
            m_visibleDocks << dock;
            dock->hide();
        }
    m_visibleToolBars.clear();
    for (QToolBar *bar : m_window->findChildren<QToolBar *>())
        if (bar != m_keep && bar->parentWidget() == m_window && !bar->isHidden()) {
            m_visibleToolBars << bar;
            bar->hide();
        }
    m_menuBarVisible = !m_window->menuBar()->isHidden();
    m_window->menuBar()->hide();
    if (m_keep != nullptr && m_toggle != nullptr)
        m_keep->addAction(m_toggle);
    // The bars that stay are read from the back of the room too.
    m_barFont = m_keep != nullptr ? m_keep->font() : QFont();
    m_statusFont = m_window->statusBar()->font();
    for (QWidget *w : {static_cast<QWidget *>(m_keep), static_cast<QWidget *>(m_window->statusBar())})
        if (w != nullptr) {
            QFont f = w->font();
            f.setPointSizeF(f.pointSizeF() * kBarFontFactor);
            w->setFont(f);
        }

    RenderStyle style = m_canvas->renderStyle();
    m_scaleBefore = style.scale;
    style.scale = kPresentationScale;
    m_canvas->setRenderStyle(style);
    m_overlay->setScale(kPresentationScale);
    m_overlay->setPlotMargins(SceneRenderer(style).plotMargins());
    m_window->setWindowState(m_windowState | Qt::WindowFullScreen);
    m_window->show();
}

void PresentationMode::leave()
{
    if (m_keep != nullptr && m_toggle != nullptr)
        m_keep->removeAction(m_toggle);
    if (m_keep != nullptr)
        m_keep->setFont(m_barFont);
    m_window->statusBar()->setFont(m_statusFont);
    m_window->setWindowState(m_windowState);
    m_window->show();
    m_window->menuBar()->setVisible(m_menuBarVisible);
    for (const QPointer<QToolBar> &bar : m_visibleToolBars)
        if (bar)
            bar->show();
    for (const QPointer<QDockWidget> &dock : m_visibleDocks)
        if (dock)
            dock->show();
    m_visibleDocks.clear();
    m_visibleToolBars.clear();

    RenderStyle style = m_canvas->renderStyle();
    style.scale = m_scaleBefore;
    m_canvas->setRenderStyle(style);
    m_overlay->setScale(m_scaleBefore);
    m_overlay->setPlotMargins(SceneRenderer(style).plotMargins());
}

} // namespace fieldlab
