#include "widgets/main_window.h"
#include "widgets/analysis_dock.h"
#include "widgets/animation_clock.h"
#include "widgets/integrators_panel.h"
#include "widgets/key_bindings.h"
#include "widgets/lesson_overlay.h"
#include "widgets/presentation_mode.h"
#include "widgets/shortcuts_dialog.h"
#include "widgets/phase_analysis.h"
#include "widgets/scene_commands.h"
#include "widgets/scene_document.h"
#include "widgets/scene_file_controller.h"
#include "widgets/runs_csv.h"
#include "widgets/scene_thumbnail.h"
#include "widgets/time_series_dock.h"
#include "widgets/scene_panel.h"
#include "widgets/jacobian_view.h"

#include "render/gallery_text.h"
#include "render/scene_export.h"
#include "widgets/export_size_dialog.h"
#include "widgets/scene_recovery.h"
#include "widgets/window_settings.h"
#include "fieldlab/scene_solution.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QAction>
#include <QAbstractSpinBox>
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QKeyEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QCloseEvent>
#include <QScrollArea>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QTextEdit>
#include <QToolBar>
#include <QUndoStack>

#include <algorithm>
#include <array>
#include <cmath>

namespace fieldlab {

namespace {

/// Redo keys besides the platform's: Ctrl+Shift+Z and Ctrl+Y, both common.
const QList<QKeySequence> kExtraRedoKeys = {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)};

/// The version of the saved dock and toolbar layout: raise it when the docks change, so that an
/// older layout is not restored onto docks it does not know.
constexpr int kLayoutVersion = 1;

/// The one local file dragged onto the window, or "" for anything else (several files, a web link, text).
QString droppedFile(const QMimeData *mime)
{
    if (mime == nullptr || !mime->hasUrls() || mime->urls().size() != 1 || !mime->urls().constFirst().isLocalFile())
        return QString();
    return mime->urls().constFirst().toLocalFile();
}

QString statusSentence(const Scene &scene, std::size_t integrator, const RunResult &result)
{
    return QCoreApplication::translate("MainWindow", "%1: %2")
        .arg(QString::fromStdString(scene.integrators[integrator].solver.method), QString::fromStdString(result.message));
}

} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("FieldLab"));
    m_document = new SceneDocument(SceneRecovery::defaultPath(), this);
    qApp->installEventFilter(this); // gestures: see eventFilter
    setAcceptDrops(true);
    m_settings = std::make_unique<WindowSettings>();
    m_lastExportSize = m_settings->exportSize();
    m_files = new SceneFileController(m_document, m_settings.get(), this);
    m_canvas = new CanvasWidget(this);
    setCentralWidget(m_canvas);
    m_engine = new ComputeEngine(this);
    m_canvas->setEngine(m_engine);
    m_phase = new PhaseAnalysis(this);
    m_clock = new AnimationClock(m_document, this);
    m_hoverLabel = new QLabel(this);
    m_hoverLabel->setObjectName(QStringLiteral("hoverReadout"));
    m_timeLabel = new QLabel(this);
    m_timeLabel->setObjectName(QStringLiteral("timeReadout"));
    m_progress = new QProgressBar(this);
    m_progress->setMaximumWidth(160);
    m_progress->setVisible(false);
    statusBar()->addPermanentWidget(m_hoverLabel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_timeLabel);

    // The overlay is a child of the canvas: it follows its size, and exports never see it.
    m_overlay = new LessonOverlay(m_canvas);
    m_overlay->setPlotMargins(SceneRenderer(m_canvas->renderStyle()).plotMargins());
    // The panel goes where the fewest trajectory samples are drawn (a few hundred per run).
    m_overlay->setOccupancy([this](const QRectF &rect) {
        int inside = 0;
        const std::size_t ax = std::size_t(scene().view.axes[0]), ay = std::size_t(scene().view.axes[1]);
        for (const auto &[key, outcome] : m_engine->outcomes()) {
            const Trajectory &t = outcome->trajectory;
            const std::size_t d = std::size_t(t.dimension), stride = std::max<std::size_t>(1, t.size() / 400);
            if (d <= std::max(ax, ay))
                continue;
            for (std::size_t i = 0; i < t.size(); i += stride)
                inside += rect.contains(m_canvas->toPixel(QPointF(t.states[i * d + ax], t.states[i * d + ay])));
        }
        return inside;
    });
    // … never over the legend …
    m_overlay->setLegend([this] { return m_canvas->legendFromCorner(); });
    // … and never over a seed (in a particle scene: over a particle where it starts).
    m_overlay->setSeeds([this] {
        std::vector<QPointF> pixels;
        if (const auto *particles = std::get_if<ParticlesDef>(&scene().field))
            for (const auto &particle : particles->particles)
                pixels.push_back(m_canvas->toPixel(QPointF(particle.x[0], particle.x[1])));
        const std::size_t ax = std::size_t(scene().view.axes[0]), ay = std::size_t(scene().view.axes[1]);
        for (const auto &seed : scene().seeds)
            if (seed.size() > std::max(ax, ay))
                pixels.push_back(m_canvas->toPixel(QPointF(seed[ax], seed[ay])));
        return pixels;
    });
    buildActions();
    buildDocks();

    connect(m_clock, &AnimationClock::playingChanged, this,
            [this](bool playing) { m_playAction->setText(playing ? tr("Pause") : tr("Play")); });
    connect(m_clock, &AnimationClock::timeChanged, this, [this] {
        m_flowController.advanceTo(scene(), m_clock->shownTime()); // drawn by the repaint setTime asks
        m_canvas->setTime(m_clock->shownTime());
        updateTimeSlider();
    });
    connect(m_engine, &ComputeEngine::runFinished, this, &MainWindow::onRunFinished);
    connect(m_engine, &ComputeEngine::referenceFinished, this, &MainWindow::onRunFinished);
    connect(m_engine, &ComputeEngine::allFinished, this, &MainWindow::onAllFinished);
    connect(m_engine, &ComputeEngine::allFinished, m_overlay, &LessonOverlay::updatePlacement);
    m_canvasTimer = new QTimer(this);
    m_canvasTimer->setSingleShot(true);
    m_canvasTimer->setInterval(100);
    connect(m_canvasTimer, &QTimer::timeout, m_canvas, qOverload<>(&QWidget::update));
    m_statisticsTimer = new QTimer(this);
    m_statisticsTimer->setSingleShot(true);
    m_statisticsTimer->setInterval(100);
    connect(m_statisticsTimer, &QTimer::timeout, this,
            [this] { m_integratorsPanel->showStatistics(scene(), *m_engine); });
    // QProgressBar::setValue repaints at once, flushing the dirty canvas inside every delivery
    // (a 600-run recompute took 40 s that way, bench_ui): the bar follows at 10 Hz instead.
    connect(m_engine, &ComputeEngine::progressChanged, this, [this](int done, int total) {
        m_progressDone = done;
        m_progressTotal = total;
    });
    auto *progressTimer = new QTimer(this);
    progressTimer->setInterval(100);
    connect(progressTimer, &QTimer::timeout, this, [this] {
        const bool busy = m_engine->pending() > 0 && m_progressTotal > 8;
        if (busy != m_progress->isVisible())
            m_progress->setVisible(busy);
        if (busy && (m_progress->maximum() != m_progressTotal || m_progress->value() != m_progressDone)) {
            m_progress->setRange(0, m_progressTotal);
            m_progress->setValue(m_progressDone);
        }
    });
    progressTimer->start();
    connect(m_canvas, &CanvasWidget::seedAddRequested, this, &MainWindow::addSeed);
    connect(m_canvas, &CanvasWidget::seedAdd3dRequested, this, &MainWindow::addSeed3d);
    connect(m_canvas, &CanvasWidget::seedMoveRequested, this, &MainWindow::moveSeed);
    connect(m_canvas, &CanvasWidget::seedMove3dRequested, this, &MainWindow::moveSeed3d);
    connect(m_canvas, &CanvasWidget::seedRemoveRequested, this, &MainWindow::removeSeed);
    connect(m_canvas, &CanvasWidget::viewChangeRequested, this, &MainWindow::changeView);
    connect(m_canvas, &CanvasWidget::strokeDrawn, this, &MainWindow::drawStroke);
    connect(m_canvas, &CanvasWidget::strokeEraseRequested, this, &MainWindow::eraseStroke);
    connect(m_canvas, &CanvasWidget::hovered, m_hoverLabel, &QLabel::setText);
    // The phase-plane layers arrive from their own thread; the canvas draws the latest.
    connect(m_phase, &PhaseAnalysis::portraitChanged, this, [this] { m_canvas->setPhasePortrait(m_phase->portrait()); });
    connect(m_canvas, &CanvasWidget::plotResized, this, [this] {
        m_phase->setPlotSize(m_canvas->plotSize()); // the region shown at equal scales
        m_phase->setScene(scene());
    });
    connect(m_phase, &PhaseAnalysis::problemReported, this, [this](const QString &message) {
        statusBar()->showMessage(message, 8000);
    });

    connect(m_files, &SceneFileController::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(m_files, &SceneFileController::sceneOpened, this, [this] {
        updateWindowTitle();
        if (m_scenePanel != nullptr)
            m_scenePanel->highlightLesson(galleryPaths().value(galleryIndex()));
    });
    connect(m_files, &SceneFileController::recentScenesChanged, this, &MainWindow::rebuildRecentMenu);
    connect(m_files, &SceneFileController::aboutToSave, m_scenePanel, [this] {
        // Ctrl+S in the middle of typing saves what was typed, not the field before the pause.
        if (m_scenePanel->hasPendingExpressions())
            m_scenePanel->commitExpressions();
    });
    connect(m_document, &SceneDocument::autosaveFailed, this, [this](const QString &error) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 8000);
    });
    connectDocument();

    populateGallery();
    resize(1400, 900);
    // The first lesson, not remembered as the last scene: startUp() still has to read that one.
    if (!m_files->loadScene(galleryPaths().value(0), nullptr))
        m_document->adopt(defaultScene(), QString());
}

bool MainWindow::startUp(const QString &file, QString *error)
{
    restoreGeometry(m_settings->geometry());
    restoreState(m_settings->windowState(), kLayoutVersion);
    // A file asked for on the command line wins over the last scene, even when it cannot be opened.
    if (!file.isEmpty())
        return openScene(file, error);
    const QString last = m_settings->lastScene();
    if (!last.isEmpty() && QFileInfo::exists(last))
        openScene(last); // a last scene that no longer reads says so in the status bar
    return true;
}

MainWindow::~MainWindow()
{
    // The document is a child: QObject deletes it after this destructor, and its stack's clear() then signals.
    disconnect(m_document, nullptr, this, nullptr);
    disconnect(m_document->undoStack(), nullptr, this, nullptr);
    m_engine->cancelAll();
    m_engine->waitForIdle();
}

void MainWindow::buildFileMenu()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    auto add = [file](const QString &text, const char *name, const QKeySequence &keys, const auto *receiver, auto slot) {
        QAction *action = file->addAction(text, keys, receiver, slot);
        action->setObjectName(QLatin1String(name));
        return action;
    };
    add(tr("&New"), "file-new", QKeySequence::New, m_files, &SceneFileController::newScene);
    add(tr("&Open…"), "file-open", QKeySequence::Open, m_files, &SceneFileController::openFileDialog);
    m_recentMenu = file->addMenu(tr("&Recent Scenes"));
    m_recentMenu->setObjectName(QStringLiteral("file-recent"));
    m_recentMenu->setToolTipsVisible(true);
    file->addSeparator();
    add(tr("&Save"), "file-save", QKeySequence::Save, m_files, &SceneFileController::saveToCurrentFile);
    add(tr("Save &As…"), "file-save-as", QKeySequence::SaveAs, m_files, &SceneFileController::saveFileDialog);
    m_revertAction = add(tr("Re&vert"), "file-revert", QKeySequence(), m_files, &SceneFileController::revertToSaved);
    m_revertAction->setToolTip(tr("Reload the scene as it was last saved"));
    file->addSeparator();
    add(tr("&Export Image…"), "file-export-image", QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportImageDialog);
    add(tr("Export Ani&mation…"), "file-export-animation", QKeySequence(), this, &MainWindow::exportAnimationDialog);
    add(tr("Export &Data (CSV)…"), "file-export-data", QKeySequence(), this, [this] {
        m_files->exportCsvDialog(m_field ? m_field->variableNames() : std::vector<std::string>{}, *m_engine);
    });
    file->addSeparator();
    add(tr("&Quit"), "file-quit", QKeySequence::Quit, this, &QWidget::close);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    // Later, not at once: this runs inside the triggered() of one of the actions it replaces.
    for (QAction *old : m_recentMenu->actions()) {
        m_recentMenu->removeAction(old);
        old->deleteLater();
    }
    const QStringList paths = m_settings->recentScenes();
    QStringList names;
    for (const QString &path : paths)
        names << QFileInfo(path).fileName();
    for (int i = 0; i < paths.size(); ++i) {
        QString name = names[i];
        // Two lessons of the same name from different folders: the folder tells them apart.
        if (names.count(name) > 1)
            name = tr("%1 (%2)").arg(name, QDir::toNativeSeparators(QFileInfo(paths[i]).absolutePath()));
        name.replace(QLatin1Char('&'), QStringLiteral("&&"));
        QAction *action = m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(name));
        action->setObjectName(QStringLiteral("recent-%1").arg(i + 1));
        action->setToolTip(QDir::toNativeSeparators(paths[i]));
        action->setStatusTip(QDir::toNativeSeparators(paths[i]));
        const QString path = paths[i];
        connect(action, &QAction::triggered, this, [this, path] { m_files->openRecentScene(path); });
    }
    if (paths.isEmpty())
        m_recentMenu->addAction(tr("No recent scenes"))->setEnabled(false);
    m_recentMenu->addSeparator();
    QAction *clear = m_recentMenu->addAction(tr("&Clear Recent"), this, [this] {
        m_settings->clearRecentScenes();
        rebuildRecentMenu();
    });
    clear->setObjectName(QStringLiteral("file-clear-recent"));
    clear->setEnabled(!paths.isEmpty());
}

void MainWindow::buildActions()
{
    buildFileMenu();
    buildEditMenu();

    QToolBar *bar = addToolBar(tr("Animation"));
    bar->setObjectName(QStringLiteral("animation"));
    m_playAction = bar->addAction(tr("Play"), this, &MainWindow::togglePlaying);
    m_playAction->setShortcut(keys::playPause());
    m_playAction->setToolTip(tr("Play or pause the animation (Space)"));
    QAction *reset = bar->addAction(tr("Reset"), this, &MainWindow::resetAnimation);
    reset->setShortcut(keys::resetAnimation());
    m_stepBack = bar->addAction(tr("Step Back"), this, [this] { stepFrame(-1); });
    m_stepBack->setIconText(tr("◀ Frame"));
    m_stepBack->setShortcuts(keys::stepBack(false));
    m_stepBack->setToolTip(tr("One animation frame back (comma; Left while presenting)"));
    m_stepForward = bar->addAction(tr("Step Forward"), this, [this] { stepFrame(+1); });
    m_stepForward->setIconText(tr("Frame ▶"));
    m_stepForward->setShortcuts(keys::stepForward(false));
    m_stepForward->setToolTip(tr("One animation frame forward (full stop; Right while presenting)"));
    m_timeSlider = new QSlider(Qt::Horizontal, bar);
    m_timeSlider->setRange(0, 1000);
    m_timeSlider->setMinimumWidth(260);
    m_timeSlider->setAccessibleName(tr("Time"));
    bar->addWidget(m_timeSlider);
    connect(m_timeSlider, &QSlider::sliderMoved, m_clock, [this](int position) { m_clock->seek(position / 1000.0); });
    m_speed = new QComboBox(bar);
    for (const double s : {0.25, 0.5, 1.0, 2.0, 4.0})
        m_speed->addItem(QStringLiteral("%1×").arg(s));
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Animation speed"));
    connect(m_speed, &QComboBox::currentIndexChanged, m_clock, [this](int index) {
        static const double speeds[] = {0.25, 0.5, 1, 2, 4};
        m_clock->setSpeed(speeds[index]);
    });
    bar->addWidget(m_speed);

    QToolBar *modes = addToolBar(tr("Mode"));
    modes->setObjectName(QStringLiteral("modes"));
    auto *group = new QActionGroup(this);
    struct ModeAction {
        QString text;
        QKeySequence key;
        CanvasWidget::Mode mode;
    };
    for (const ModeAction &m : {ModeAction{tr("Seeds"), keys::placeSeeds(), CanvasWidget::Mode::PlaceSeeds},
                                ModeAction{tr("Pan"), keys::pan(), CanvasWidget::Mode::Pan},
                                ModeAction{tr("Draw"), keys::drawField(), CanvasWidget::Mode::DrawField},
                                ModeAction{tr("Erase"), keys::eraseStrokes(), CanvasWidget::Mode::EraseStrokes}}) {
        QAction *a = modes->addAction(m.text);
        a->setCheckable(true);
        a->setShortcut(m.key);
        a->setChecked(m.mode == CanvasWidget::Mode::PlaceSeeds);
        group->addAction(a);
        const CanvasWidget::Mode mode = m.mode;
        connect(a, &QAction::triggered, this, [this, mode] { m_canvas->setMode(mode); });
    }
    QAction *stop = modes->addAction(tr("Stop"), this, [this] {
        // Esc leaves presentation mode first; pressed again, it cancels.
        if (m_presentation->isActive()) {
            m_presentation->setActive(false);
            return;
        }
        m_engine->cancelAll();
        m_progress->setVisible(false);
        statusBar()->showMessage(tr("Computation cancelled: the runs shown are those that had finished."), 6000);
    });
    stop->setShortcut(keys::stop());
    stop->setToolTip(tr("Cancel the runs in progress, or leave presentation mode (Esc)"));
    QAction *fit = modes->addAction(tr("Fit"), this, &MainWindow::fitView);
    fit->setShortcut(keys::fitView());
    fit->setToolTip(tr("Fit the view to the trajectories (F)"));

    QMenu *view = menuBar()->addMenu(tr("&View"));
    addShowFlagActions(view, {{tr("Arrows"), QStringLiteral("show-Arrows"), &ShowDef::arrows},
                              {tr("Streamlines"), QStringLiteral("show-Streamlines"), &ShowDef::streamlines},
                              {tr("Exact solution"), QStringLiteral("show-Exact solution"), &ShowDef::exact},
                              {tr("Step markers"), QStringLiteral("show-Step markers"), &ShowDef::steps}});
    m_flowAction = view->addAction(tr("Flow"));
    m_flowAction->setObjectName(QStringLiteral("show-flow"));
    m_flowAction->setCheckable(true);
    m_flowAction->setToolTip(tr("Thousands of tracers carried by the field with the scene's fixed-step methods, "
                                "overlaid in their colours (show.flow)"));
    connect(m_flowAction, &QAction::toggled, this, &MainWindow::setFlowShown);
    buildPhaseActions(view);
    view->addAction(fit);
    m_equalScalesAction = view->addAction(tr("Equal Scales"));
    m_equalScalesAction->setObjectName(QStringLiteral("equal-scales"));
    m_equalScalesAction->setCheckable(true);
    m_equalScalesAction->setToolTip(tr("One unit across is one unit up: a circle is drawn round (off: each range fills its side)"));
    connect(m_equalScalesAction, &QAction::toggled, this, &MainWindow::setEqualScales);
    buildPresentationActions(view, bar);
}

void MainWindow::buildPresentationActions(QMenu *view, QToolBar *animation)
{
    view->addSeparator();
    view->setToolTipsVisible(true); // the lesson overlay's says when a scene has no texts
    m_overlayAction = view->addAction(tr("What to Look For"));
    m_overlayAction->setObjectName(QStringLiteral("lesson-overlay"));
    m_overlayAction->setCheckable(true);
    m_overlayAction->setShortcut(keys::lessonOverlay());
    connect(m_overlayAction, &QAction::toggled, m_overlay, &LessonOverlay::setRequested);

    QAction *presenting = view->addAction(tr("Presentation Mode"));
    presenting->setObjectName(QStringLiteral("presentation-mode"));
    presenting->setCheckable(true);
    presenting->setShortcut(keys::presentationMode());
    presenting->setIconText(tr("Leave Presentation")); // its button on the toolbar while presenting
    presenting->setToolTip(tr("Full screen without the docks, with larger text and thicker curves (F11; Esc leaves)"));
    m_presentation = new PresentationMode(this, m_canvas, m_overlay, animation, this);
    m_presentation->setToggleAction(presenting);
    connect(presenting, &QAction::toggled, m_presentation, &PresentationMode::setActive);
    // The arrows step frames only while presenting: otherwise they belong to the docks' tables,
    // sliders and editors.
    connect(m_presentation, &PresentationMode::activeChanged, this, [this](bool on) {
        m_stepForward->setShortcuts(keys::stepForward(on));
        m_stepBack->setShortcuts(keys::stepBack(on));
    });
    addAction(presenting); // with the menu bar hidden, F11 still reaches it

    QAction *next = view->addAction(tr("Next Lesson"), this, [this] { openAdjacentLesson(+1); });
    next->setShortcut(keys::nextScene());
    QAction *previous = view->addAction(tr("Previous Lesson"), this, [this] { openAdjacentLesson(-1); });
    previous->setShortcut(keys::previousScene());

    // One Help menu, whoever adds to it first.
    QMenu *help = nullptr;
    for (QAction *menu : menuBar()->actions())
        if (menu->menu() != nullptr && menu->text() == tr("&Help"))
            help = menu->menu();
    if (help == nullptr)
        help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard Shortcuts…"), this, &MainWindow::showShortcuts);
}

QList<QAction *> MainWindow::shortcutActions() const
{
    QList<QAction *> found;
    std::function<void(const QList<QAction *> &)> add = [&](const QList<QAction *> &actions) {
        for (QAction *a : actions) {
            if (a->menu() != nullptr)
                add(a->menu()->actions());
            else if (!a->shortcuts().isEmpty() && !found.contains(a))
                found << a;
        }
    };
    for (const QToolBar *bar : findChildren<QToolBar *>())
        add(bar->actions());
    add(menuBar()->actions());
    add(actions());
    return found;
}

void MainWindow::showShortcuts()
{
    ShortcutsDialog dialog(shortcutActions(), this);
    dialog.exec();
}

void MainWindow::updateLessonOverlay()
{
    m_overlay->setLesson(galleryText(scene().title), galleryText(scene().whatToDo), galleryText(scene().whatToLookFor));
    const QString tip = m_overlay->hasLesson()
                            ? tr("Show what to do and what to look for in this lesson over the canvas (%1)")
                                  .arg(keys::lessonOverlay().toString(QKeySequence::NativeText))
                            : tr("This scene has no lesson texts to show.");
    m_overlayAction->setToolTip(tip);
    m_overlayAction->setStatusTip(tip);
}

void MainWindow::stepFrame(int direction) { m_clock->stepFrame(direction); }

void MainWindow::openAdjacentLesson(int delta)
{
    const QStringList paths = galleryPaths();
    if (paths.isEmpty())
        return;
    const int index = galleryIndex();
    const int target = index < 0 ? (delta > 0 ? 0 : int(paths.size()) - 1) : index + delta;
    if (target < 0 || target >= int(paths.size())) {
        statusBar()->showMessage(target < 0 ? tr("This is the first lesson of the gallery.")
                                            : tr("This is the last lesson of the gallery."),
                                 5000);
        return;
    }
    if (confirmDiscardChanges())
        openScene(paths[target]);
}

void MainWindow::buildEditMenu()
{
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("Undo"));
    m_undoAction->setObjectName(QStringLiteral("undo"));
    m_undoAction->setShortcuts(QKeySequence::Undo);
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("Redo"));
    m_redoAction->setObjectName(QStringLiteral("redo"));
    // Ctrl+Shift+Z first (the one the menu shows), the platform's Redo, and Ctrl+Y whatever the
    // platform prefers.
    QList<QKeySequence> redoKeys = {kExtraRedoKeys.front()};
    for (const QKeySequence &key : QKeySequence::keyBindings(QKeySequence::Redo) + kExtraRedoKeys)
        if (!redoKeys.contains(key))
            redoKeys << key;
    m_redoAction->setShortcuts(redoKeys);
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
}

bool MainWindow::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::FocusIn:
        ++m_gesture;
        break;
    case QEvent::ShortcutOverride: {
        // A focused text editor keeps its own keys (Qt gives it Ctrl+Z and the platform's Redo);
        // the redo keys added above must not reach the scene's stack from inside one either.
        const auto *key = static_cast<QKeyEvent *>(event);
        const bool textEditor = qobject_cast<QLineEdit *>(watched) != nullptr ||
                                qobject_cast<QPlainTextEdit *>(watched) != nullptr ||
                                qobject_cast<QTextEdit *>(watched) != nullptr ||
                                qobject_cast<QAbstractSpinBox *>(watched) != nullptr;
        if (textEditor && kExtraRedoKeys.contains(QKeySequence(key->keyCombination()))) {
            event->accept();
            return true;
        }
        break;
    }
    default:
        break;
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::buildPhaseActions(QMenu *view)
{
    view->addSeparator();
    addShowFlagActions(view, {{tr("Nullclines"), QStringLiteral("show-nullclines"), &ShowDef::nullclines},
                              {tr("Equilibria"), QStringLiteral("show-equilibria"), &ShowDef::equilibria},
                              {tr("Manifolds of saddles"), QStringLiteral("show-manifolds"), &ShowDef::manifolds},
                              {tr("Periods of closed orbits"), QStringLiteral("show-periods"), &ShowDef::periods}});
    QMenu *direction = view->addMenu(tr("Direction of time"));
    auto *group = new QActionGroup(this);
    struct Choice {
        QString text;
        QString name;
        TimeDirection direction;
    };
    for (const Choice &c : {Choice{tr("Forward"), QStringLiteral("direction-forward"), TimeDirection::OneWay},
                            Choice{tr("Backward"), QStringLiteral("direction-backward"), TimeDirection::Backward},
                            Choice{tr("Both"), QStringLiteral("direction-both"), TimeDirection::Both}}) {
        QAction *a = direction->addAction(c.text);
        a->setCheckable(true);
        a->setObjectName(c.name);
        group->addAction(a);
        const TimeDirection d = c.direction;
        connect(a, &QAction::triggered, this, [this, d] { setTimeDirection(d); });
        m_directionActions.push_back({a, d});
    }
    view->addSeparator();
}

void MainWindow::addShowFlagActions(QMenu *menu, std::initializer_list<ShowFlagAction> flags)
{
    for (const ShowFlagAction &f : flags) {
        QAction *a = menu->addAction(f.text);
        a->setCheckable(true);
        a->setObjectName(f.name); // the same in every language: tests find the action by it
        auto flag = f.flag;
        connect(a, &QAction::toggled, this, [this, flag](bool on) { setShowFlag(flag, on); });
        m_showActions.push_back({a, flag});
    }
}

void MainWindow::buildDocks()
{
    m_scenePanel = new ScenePanel(this);
    auto *sceneDock = new QDockWidget(tr("Scene"), this);
    sceneDock->setObjectName(QStringLiteral("scene"));
    // Gallery, field, parameters and view do not fit a short screen: the panel scrolls instead
    // of squeezing its parts over each other.
    auto *sceneScroll = new QScrollArea(sceneDock);
    sceneScroll->setWidget(m_scenePanel);
    sceneScroll->setWidgetResizable(true);
    sceneScroll->setFrameShape(QFrame::NoFrame);
    sceneScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    sceneScroll->setMinimumWidth(340);
    sceneDock->setWidget(sceneScroll);
    addDockWidget(Qt::LeftDockWidgetArea, sceneDock);
    connect(m_scenePanel, &ScenePanel::galleryActivated, this, [this](const QString &path) {
        if (confirmDiscardChanges())
            openScene(path);
    });
    connect(m_scenePanel, &ScenePanel::fieldEdited, this, &MainWindow::editField);
    connect(m_scenePanel, &ScenePanel::viewEdited, this, &MainWindow::changeView);
    connect(m_scenePanel, &ScenePanel::typeFieldRequested, this, &MainWindow::typeField);
    // The panel's edits of the whole scene: the document refuses what the file would, and says why.
    // A refused edit of a box the panel shows goes back to the scene in use.
    auto edit = [this](bool panelShowsIt, auto apply) {
        QString message;
        if (!apply(m_document, m_gesture, &message))
            showRefusal(message, panelShowsIt);
    };
    connect(m_scenePanel, &ScenePanel::titleEdited, this, [edit](const QString &title) {
        edit(true, [&](SceneDocument *d, int gesture, QString *error) { return d->editTitle(title, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::descriptionEdited, this, [edit](const QString &text) {
        edit(true, [&](SceneDocument *d, int gesture, QString *error) { return d->editDescription(text, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::timeSpanEdited, this, [edit](double t0, double t1) {
        edit(true, [&](SceneDocument *d, int gesture, QString *error) { return d->editTimeSpan(t0, t1, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::variableAddRequested, this, [edit] {
        edit(false, [&](SceneDocument *d, int gesture, QString *error) { return d->addVariable(gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::variableRemoveRequested, this, [edit](int component) {
        edit(false, [&](SceneDocument *d, int gesture, QString *error) { return d->removeVariable(component, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::parameterAddRequested, this, [edit](const QString &name, double value) {
        edit(false, [&](SceneDocument *d, int gesture, QString *error) { return d->addParameter(name, value, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::parameterRemoveRequested, this, [edit](const QString &name) {
        edit(false, [&](SceneDocument *d, int gesture, QString *error) { return d->removeParameter(name, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::parameterRangeEdited, this, [edit](const QString &name, double min, double max) {
        edit(true, [&](SceneDocument *d, int gesture, QString *error) { return d->editParameterRange(name, min, max, gesture, error); });
    });
    connect(m_scenePanel, &ScenePanel::variableRenameRequested, this, [edit](int component, const QString &name) {
        edit(true, [&](SceneDocument *d, int gesture, QString *error) { return d->renameVariable(component, name, gesture, error); });
    });
    connectJacobianView();

    m_integratorsPanel = new IntegratorsPanel(this);
    auto *integratorDock = new QDockWidget(tr("Integrators"), this);
    integratorDock->setObjectName(QStringLiteral("integrators"));
    integratorDock->setWidget(m_integratorsPanel);
    addDockWidget(Qt::BottomDockWidgetArea, integratorDock);
    connect(m_integratorsPanel, &IntegratorsPanel::integratorEdited, this, &MainWindow::editIntegrator);
    connect(m_integratorsPanel, &IntegratorsPanel::integratorAddRequested, this, &MainWindow::addIntegrator);
    connect(m_integratorsPanel, &IntegratorsPanel::integratorRemoveRequested, this, &MainWindow::removeIntegrator);

    // The analysis plots: hidden until asked for (View ▸ Analysis), and they compute only what
    // they show; they follow the scene as the engine delivers it, and the animation time.
    auto *analysis = new AnalysisDock(this);
    addDockWidget(Qt::RightDockWidgetArea, analysis);
    analysis->hide();
    connect(m_engine, &ComputeEngine::allFinished, analysis, [this, analysis] { analysis->setScene(scene()); });
    connect(m_timeSlider, &QSlider::valueChanged, analysis, [this, analysis] { analysis->setAnimationTime(m_clock->time()); });
    // The stability tab shows the integrator selected in the panel; the panel's ⚠ comes from each
    // run's own stability check (ComputeEngine), whether the dock was opened or not.
    connect(m_integratorsPanel, &IntegratorsPanel::integratorSelected, analysis, &AnalysisDock::setSelectedIntegrator);
    for (QAction *menu : menuBar()->actions())
        if (menu->menu() != nullptr && menu->text() == tr("&View"))
            menu->menu()->addAction(analysis->toggleViewAction());

    // The selected seed's components against t, beside the canvas, following the animation.
    m_timeSeries = new TimeSeriesDock(this);
    addDockWidget(Qt::RightDockWidgetArea, m_timeSeries);
    m_timeSeries->setSources(&scene(), m_engine);
    connect(m_canvas, &CanvasWidget::seedSelected, m_timeSeries, &TimeSeriesDock::selectSeed);
    // A particle scene has no seeds: a click in the plane picks the particle drawn nearest to it.
    connect(m_canvas, &CanvasWidget::seedAddRequested, m_timeSeries, &TimeSeriesDock::selectParticleNear);
    connect(m_canvas, &CanvasWidget::timeChanged, m_timeSeries, &TimeSeriesDock::setAnimationTime);
    connect(m_engine, &ComputeEngine::allFinished, m_timeSeries, &TimeSeriesDock::refresh);
    connect(m_engine, &ComputeEngine::runFinished, m_timeSeries, [this](std::size_t, std::size_t seed) {
        if (int(seed) == m_timeSeries->seed())
            m_timeSeries->refresh();
    });
    for (QAction *menu : menuBar()->actions())
        if (menu->menu() != nullptr && menu->text() == tr("&View"))
            menu->menu()->addAction(m_timeSeries->toggleViewAction());
}

void MainWindow::populateGallery()
{
    QStringList titles, paths;
    QList<QPixmap> thumbnails;
    for (const QString &path : galleryPaths()) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            continue;
        try {
            const Scene scene = parseScene(file.readAll().toStdString());
            thumbnails << sceneThumbnail(scene);
            titles << galleryText(scene.title);
            paths << path;
        } catch (const std::exception &) {
            continue; // a broken resource is a build defect, caught by the gallery tests
        }
    }
    m_scenePanel->setGallery(titles, paths, thumbnails);
    m_scenePanel->highlightLesson(galleryPaths().value(galleryIndex()));
}

namespace {

/// The field is another one, not the same one with other parameter values or strokes: another
/// kind, another preset, other variables or formulas.
bool fieldReplaced(const FieldDef &before, const FieldDef &after)
{
    if (before.index() != after.index())
        return true;
    if (const auto *p = std::get_if<PresetFieldDef>(&before))
        return p->name != std::get<PresetFieldDef>(after).name;
    if (const auto *e = std::get_if<ExpressionDef>(&before)) {
        const auto &f = std::get<ExpressionDef>(after);
        return e->variables != f.variables || e->rhs != f.rhs;
    }
    return false;
}

} // namespace

void MainWindow::updateWindowTitle()
{
    const QString &path = m_document->filePath();
    const Scene &opened = m_document->baseline();
    QString name = path.isEmpty() ? galleryText(scene().title) : QFileInfo(path).fileName();
    // A lesson whose field was replaced is not that lesson any more, unless the user named it.
    if (path.isEmpty() && galleryIndex() >= 0 && scene().title == opened.title && fieldReplaced(opened.field, scene().field))
        name = tr("Untitled (from %1)").arg(galleryText(opened.title));
    setWindowTitle(tr("%1[*] — FieldLab").arg(name));
}

void MainWindow::updateModifiedState()
{
    const bool modified = isModified();
    setWindowModified(modified);
    m_revertAction->setEnabled(modified && !m_document->filePath().isEmpty());
}

bool MainWindow::isModified() const { return m_document->isModified(); }

QStringList MainWindow::galleryPaths() { return SceneFileController::galleryPaths(); }

int MainWindow::galleryIndex() const { return m_files->galleryIndex(); }

bool MainWindow::openScene(const QString &path, QString *error) { return m_files->openScene(path, error); }

bool MainWindow::saveScene(const QString &fileName, QString *error) { return m_files->saveScene(fileName, error); }

bool MainWindow::confirmDiscardChanges() { return m_files->confirmDiscardChanges(); }

bool MainWindow::offerRecovery() { return m_files->offerRecovery(); }

void MainWindow::setAsker(Asker asker) { m_files->setAsker(std::move(asker)); }

void MainWindow::setWarner(Warner warner) { m_files->setWarner(std::move(warner)); }

void MainWindow::setFileChooser(FileChooser chooser) { m_files->setFileChooser(std::move(chooser)); }

void MainWindow::setRecoveryFile(const QString &path)
{
    m_document->setRecoveryFile(path);
    updateModifiedState();
}

void MainWindow::setAutosaveInterval(int milliseconds) { m_document->setAutosaveInterval(milliseconds); }

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!confirmDiscardChanges()) {
        event->ignore();
        return;
    }
    recovery()->discard();
    m_settings->setWindowLayout(saveGeometry(), saveState(kLayoutVersion));
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!droppedFile(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    // The question about unsaved changes is modal: asked once the drop has returned, so that the
    // file manager the file came from is not held in the middle of its drag.
    QTimer::singleShot(0, this, [this, path] { m_files->openAfterAsking(path); });
}

void MainWindow::setScene(const Scene &scene) { m_document->setScene(scene); }

void MainWindow::connectDocument()
{
    SceneDocument *d = m_document;
    connect(d, &SceneDocument::sceneReplaced, this, &MainWindow::showNewScene);
    connect(d, &SceneDocument::seedInserted, this, [this](std::size_t seed) {
        m_engine->insertSeed(scene(), seed); // only its runs; later seeds' shift up
        seedsChanged(true);
    });
    connect(d, &SceneDocument::seedMoved, this, [this](std::size_t seed) {
        m_engine->updateSeed(scene(), seed);
        seedsChanged(false);
    });
    connect(d, &SceneDocument::seedRemoved, this, [this](std::size_t seed) {
        m_engine->removeSeed(scene(), seed);
        seedsChanged(true);
    });
    connect(d, &SceneDocument::viewChanged, this, [this] {
        showAspectInMenu();
        showViewInPanel();
        m_phase->setScene(scene()); // nullclines and equilibria are searched in the view
        m_timeSeries->refresh();    // the drawn components may have changed
        updateFlows();              // seeded over the view
        m_canvas->update();
    });
    connect(d, &SceneDocument::fieldChanged, this, [this](bool showInPanel) {
        rebuildField();
        if (showInPanel)
            m_scenePanel->showScene(scene());
        m_engine->setScene(scene());
        updateWindowTitle();
    });
    connect(d, &SceneDocument::integratorInserted, this, [this](std::size_t row) {
        m_integratorsPanel->setIntegrators(scene().integrators);
        if (row + 1 == scene().integrators.size())
            m_engine->updateIntegrator(scene(), row); // only its runs
        else
            m_engine->setScene(scene()); // indices shift: recompute
        updateFlows();
        m_canvas->update();
    });
    connect(d, &SceneDocument::integratorRemoved, this, [this](std::size_t row) {
        m_integratorsPanel->setIntegrators(scene().integrators);
        if (row == scene().integrators.size())
            m_engine->updateIntegrator(scene(), row); // the last one: its runs go, nothing else moves
        else
            m_engine->setScene(scene()); // indices shift: recompute
        updateFlows();
        m_canvas->update();
    });
    connect(d, &SceneDocument::integratorChanged, this, [this](std::size_t row, bool showInPanel) {
        // Not while the row's own widgets are editing: rebuilding the row would delete the sender.
        if (showInPanel)
            m_integratorsPanel->setIntegrators(scene().integrators);
        m_engine->updateIntegrator(scene(), row);
        updateFlows(); // the step slider: a flow without its own h takes the row's
        m_canvas->update();
    });
    connect(d, &SceneDocument::flowChanged, this, [this] {
        showChecksInMenu();
        updateFlows();
    });
    connect(d, &SceneDocument::showFlagChanged, this, [this](ShowFlag flag) {
        showChecksInMenu();
        if (flag == &ShowDef::steps)
            m_engine->setScene(scene()); // step records are kept only when shown
        m_phase->setScene(scene());      // computes a phase-plane layer only while it is shown
        m_canvas->update();
    });
    connect(d, &SceneDocument::timeDirectionChanged, this, [this] {
        showChecksInMenu();
        m_engine->setScene(scene());
        resetAnimation(); // the runs now start elsewhere in t
    });
    connect(d, &SceneDocument::sceneEdited, this, [this](bool runsChanged, bool spanChanged, bool showInPanel) {
        if (runsChanged) {
            rebuildField();
            m_engine->setScene(scene()); // every run, to the new end
            m_timeSeries->refresh();
        }
        if (spanChanged)
            resetAnimation();
        if (showInPanel)
            m_scenePanel->showScene(scene());
        updateLessonOverlay();
        updateWindowTitle();
        updateFlows(); // t0 may have moved
        m_canvas->update();
    });
    connect(d, &SceneDocument::modifiedChanged, this, &MainWindow::updateModifiedState);
    connect(d, &SceneDocument::pathChanged, this, [this] {
        updateWindowTitle();
        updateModifiedState();
    });
}

void MainWindow::seedsChanged(bool countChanged)
{
    m_phase->setScene(scene());
    if (countChanged)
        m_timeSeries->refresh();
    m_scenePanel->jacobianView()->setSeeds(scene().seeds);
    m_canvas->update();
}

void MainWindow::showNewScene()
{
    {
        // Before anything is computed for the new scene, so each layer is computed once.
        const QSignalBlocker quiet(m_document);
        for (const ShowFlag flag : m_layersTurnedOn)
            if (!(scene().show.*flag))
                m_document->setShowFlag(flag, true);
    }
    rebuildField();
    updateLessonOverlay();
    m_scenePanel->showScene(scene());
    m_integratorsPanel->setIntegrators(scene().integrators);
    showChecksInMenu();
    showAspectInMenu();
    m_engine->setScene(scene());
    m_clock->reset();
}

void MainWindow::showChecksInMenu()
{
    for (const auto &[action, flag] : m_showActions) {
        const QSignalBlocker block(action);
        action->setChecked(scene().show.*flag);
    }
    for (const auto &[action, direction] : m_directionActions) {
        const QSignalBlocker block(action);
        action->setChecked(scene().time.direction == direction);
    }
    const QSignalBlocker block(m_flowAction);
    m_flowAction->setChecked(scene().show.flow.has_value());
}

void MainWindow::setFlowShown(bool on)
{
    if (on == scene().show.flow.has_value())
        return;
    if (on && (m_field == nullptr || m_field->dimension() != 2)) {
        statusBar()->showMessage(tr("Flow: the tracers need a plane field of 2 components"), 10000);
        const QSignalBlocker block(m_flowAction);
        m_flowAction->setChecked(false);
        return;
    }
    m_document->setFlow(on ? std::optional<FlowDef>(FlowController::defaultFlow(scene())) : std::nullopt);
}

void MainWindow::updateFlows()
{
    const QString error = m_flowController.update(scene());
    if (!error.isEmpty())
        statusBar()->showMessage(tr("Flow: %1").arg(error), 10000);
    m_flowController.advanceTo(scene(), m_canvas->time());
    m_canvas->setFlows(m_flowController.flows());
}

void MainWindow::rebuildField()
{
    try {
        m_field = buildSystem(scene().field);
    } catch (const std::exception &e) {
        m_field.reset();
        statusBar()->showMessage(QString::fromUtf8(e.what()), 10000);
    }
    m_canvas->setScene(&scene(), m_field.get());
    showViewInPanel();
    m_phase->setScene(scene());
    m_scenePanel->jacobianView()->setField(scene().field, m_field.get(), scene().time.t0);
    m_scenePanel->jacobianView()->setSeeds(scene().seeds);
    updateFlows();
}

void MainWindow::onRunFinished()
{
    // The last run in (a drag's seed, a recompute's end) is shown at once; while runs are still
    // coming the canvas follows at 10 Hz: a repaint of hundreds of curves between every two
    // deliveries took the UI thread from them (600 runs: 748 ms through the window, bench_ui).
    if (m_engine->pending() == 0)
        m_canvas->update();
    else if (!m_canvasTimer->isActive())
        m_canvasTimer->start();
    // The table follows at 10 Hz: refilled on every delivery it took ~6 ms each, 36 s of the UI
    // thread for 1,000 seeds × 6 integrators. allFinished refills it at once.
    if (!m_statisticsTimer->isActive())
        m_statisticsTimer->start();
}

void MainWindow::onAllFinished()
{
    m_statisticsTimer->stop();
    m_canvasTimer->stop();
    m_integratorsPanel->showStatistics(scene(), *m_engine);
    QStringList problems;
    for (const auto &[key, outcome] : m_engine->outcomes())
        if (outcome->result.status != RunStatus::Ok && problems.size() < 3)
            problems << statusSentence(scene(), key.first, outcome->result);
    if (!problems.isEmpty())
        statusBar()->showMessage(problems.join(QStringLiteral("; ")));
    else {
        // Where the runs end: t1, t0 − (t1 − t0) for a scene run backward, both ends both ways.
        const std::vector<RunSpan> spans = directionSpans(scene().time);
        const int runs = int(m_engine->outcomes().size());
        statusBar()->showMessage(spans.size() == 2 ? tr("%n run(s) reached t = %1 and t = %2", nullptr, runs)
                                                         .arg(spans[0].t1, 0, 'g', 4)
                                                         .arg(spans[1].t1, 0, 'g', 4)
                                                   : tr("%n run(s) reached t = %1", nullptr, runs).arg(spans.front().t1, 0, 'g', 4));
    }
    m_canvas->update();
}

void MainWindow::addSeed(const QPointF &world)
{
    if (std::holds_alternative<ParticlesDef>(scene().field)) {
        statusBar()->showMessage(tr("A particle scene starts from its particles: seeds do not apply."), 5000);
        return;
    }
    const int n = fieldDimension(scene().field);
    std::vector<double> seed(std::size_t(n), 0.0);
    if (!scene().seeds.empty())
        seed = scene().seeds.front();
    else if (const auto *preset = std::get_if<PresetFieldDef>(&scene().field))
        if (const PresetInfo *info = findPreset(preset->name))
            seed = info->x0;
    seed.resize(std::size_t(n), 0.0);
    seed[std::size_t(scene().view.axes[0])] = world.x();
    seed[std::size_t(scene().view.axes[1])] = world.y();
    m_document->undoStack()->push(new SeedCommand(m_document, m_gesture, SeedCommand::Kind::Add, scene().seeds.size(), {}, seed));
}

void MainWindow::addSeed3d(const Point3 &point)
{
    if (!view3dActive(scene()))
        return;
    // The other components as a seed placed in the plane would have them (addSeed).
    std::vector<double> seed(std::size_t(fieldDimension(scene().field)), 0.0);
    if (!scene().seeds.empty())
        seed = scene().seeds.front();
    seed.resize(std::size_t(fieldDimension(scene().field)), 0.0);
    for (std::size_t k = 0; k < 3; ++k)
        seed[std::size_t(scene().view.view3d->axes[k])] = point[k];
    m_document->undoStack()->push(new SeedCommand(m_document, m_gesture, SeedCommand::Kind::Add, scene().seeds.size(), {}, seed));
}

void MainWindow::moveSeed(int seed, const QPointF &world, bool)
{
    if (seed < 0 || seed >= int(scene().seeds.size()))
        return;
    const std::vector<double> &before = scene().seeds[std::size_t(seed)];
    std::vector<double> x = before;
    x[std::size_t(scene().view.axes[0])] = world.x();
    x[std::size_t(scene().view.axes[1])] = world.y();
    // The moves of one drag merge into one step (into the seed's addition if the drag placed it).
    m_document->undoStack()->push(new SeedCommand(m_document, m_gesture, SeedCommand::Kind::Move, std::size_t(seed), before, x));
}

void MainWindow::moveSeed3d(int seed, const Point3 &point, bool)
{
    if (seed < 0 || seed >= int(scene().seeds.size()) || !view3dActive(scene()))
        return;
    const std::vector<double> &before = scene().seeds[std::size_t(seed)];
    std::vector<double> x = before;
    for (std::size_t k = 0; k < 3; ++k)
        x[std::size_t(scene().view.view3d->axes[k])] = point[k];
    // One drag, one step, as in the plane (the gesture of its press).
    m_document->undoStack()->push(new SeedCommand(m_document, m_gesture, SeedCommand::Kind::Move, std::size_t(seed), before, x));
}

void MainWindow::removeSeed(int seed)
{
    if (seed < 0 || seed >= int(scene().seeds.size()))
        return;
    m_document->undoStack()->push(new SeedCommand(m_document, m_gesture, SeedCommand::Kind::Remove, std::size_t(seed),
                                 scene().seeds[std::size_t(seed)], {}));
}

void MainWindow::changeView(const ViewDef &view)
{
    ViewDef changed = view;
    // A log axis turned on ends equal scales: the scene file refuses "equal" with a log axis.
    if (changed.aspect == ViewAspect::Equal && (changed.logScale[0] || changed.logScale[1]))
        changed.aspect = ViewAspect::Auto;
    m_document->setView(changed);
}

void MainWindow::setEqualScales(bool on)
{
    const ViewAspect aspect = on ? ViewAspect::Equal : ViewAspect::Free;
    if (auto problem = aspectProblem(scene(), aspect)) {
        statusBar()->showMessage(QString::fromStdString(*problem), 6000);
        showAspectInMenu();
        return;
    }
    if (equalScales(scene()) == on)
        return;
    ViewDef view = scene().view;
    view.aspect = aspect;
    changeView(view);
}

void MainWindow::showAspectInMenu()
{
    const QSignalBlocker block(m_equalScalesAction);
    m_equalScalesAction->setChecked(equalScales(scene()));
    // A particle scene is always equal and a log axis never: nothing to choose there.
    m_equalScalesAction->setEnabled(!aspectProblem(scene(), ViewAspect::Equal) && !aspectProblem(scene(), ViewAspect::Free));
}

void MainWindow::showViewInPanel()
{
    QStringList names;
    if (std::holds_alternative<ParticlesDef>(scene().field))
        names << QStringLiteral("x") << QStringLiteral("y"); // particle positions, in the plane
    else if (m_field)
        for (const std::string &name : m_field->variableNames())
            names << QString::fromStdString(name);
    m_scenePanel->showView(scene().view, names);
    m_timeSeries->setVariableNames(names);
}

void MainWindow::fitView()
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const auto &[key, outcome] : m_engine->outcomes()) {
        const Trajectory &t = outcome->trajectory;
        for (std::size_t i = 0; i < t.size(); ++i)
            for (int a = 0; a < 2; ++a) {
                const double v = t.states[i * std::size_t(t.dimension) + std::size_t(scene().view.axes[std::size_t(a)])];
                if (std::isfinite(v) && std::abs(v) < 1e6) {
                    lo[a] = std::min(lo[a], v);
                    hi[a] = std::max(hi[a], v);
                }
            }
    }
    if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
        return;
    ViewDef view = scene().view;
    for (int a = 0; a < 2; ++a) {
        auto &range = a == 0 ? view.x : view.y;
        if (view.logScale[std::size_t(a)])
            continue;
        const double margin = 0.08 * (hi[a] - lo[a]);
        range = {lo[a] - margin, hi[a] + margin};
    }
    changeView(view);
}

bool MainWindow::isPlaying() const { return m_clock->isPlaying(); }

void MainWindow::togglePlaying() { m_clock->togglePlaying(); }

void MainWindow::resetAnimation() { m_clock->reset(); }

void MainWindow::updateTimeSlider()
{
    const double time = m_clock->time();
    const QSignalBlocker block(m_timeSlider);
    // At the clock's fraction: of the span, or of log t on geometric frames (seek's inverse).
    m_timeSlider->setValue(int(std::round(m_clock->fraction() * 1000)));
    // Reset or paused at rest, the canvas draws whole runs (a particle scene its last state): the
    // read-out says so, not the clock's t0.
    if (std::isnan(m_clock->shownTime())) {
        const auto [from, to] = m_clock->span();
        m_timeLabel->setText(tr("whole runs, t = %1 to %2").arg(from, 0, 'g', 4).arg(to, 0, 'g', 4));
    } else {
        m_timeLabel->setText(tr("t = %1").arg(time, 0, 'g', 4));
    }
}

void MainWindow::addIntegrator()
{
    IntegratorDef integrator;
    integrator.solver.method = "rk4";
    integrator.solver.h = scene().integrators.empty() ? 0.05 : scene().integrators.back().solver.h;
    if (integrator.solver.h <= 0)
        integrator.solver.h = 0.05;
    m_document->undoStack()->push(new IntegratorCommand(m_document, m_gesture, IntegratorCommand::Kind::Add, scene().integrators.size(), {},
                                       integrator));
}

void MainWindow::removeIntegrator(int row)
{
    if (row < 0 || row >= int(scene().integrators.size()))
        return;
    m_document->undoStack()->push(new IntegratorCommand(m_document, m_gesture, IntegratorCommand::Kind::Remove, std::size_t(row),
                                       scene().integrators[std::size_t(row)], {}));
}

void MainWindow::editIntegrator(int row, const IntegratorDef &integrator)
{
    if (row < 0 || row >= int(scene().integrators.size()))
        return;
    if (auto problem = validateSolverDef(integrator.solver)) {
        statusBar()->showMessage(tr("Integrator %1: %2").arg(row + 1).arg(QString::fromStdString(*problem)), 8000);
        return; // the previous settings stay
    }
    // A row re-sent unchanged (a tolerance cell left as it was) is no step.
    Scene edited = scene();
    edited.integrators[std::size_t(row)] = integrator;
    if (serializeScene(edited) == serializeScene(scene()))
        return;
    m_document->undoStack()->push(new IntegratorCommand(m_document, m_gesture, IntegratorCommand::Kind::Edit, std::size_t(row),
                                       scene().integrators[std::size_t(row)], integrator));
}

namespace {

/// The one parameter whose value differs between two fields that are otherwise the same, or "".
std::string changedParameter(const FieldDef &before, const FieldDef &after)
{
    const std::map<std::string, double> *a = nullptr, *b = nullptr;
    if (const auto *p = std::get_if<PresetFieldDef>(&before), *q = std::get_if<PresetFieldDef>(&after);
        p != nullptr && q != nullptr && p->name == q->name) {
        a = &p->parameters;
        b = &q->parameters;
    } else if (const auto *e = std::get_if<ExpressionDef>(&before), *f = std::get_if<ExpressionDef>(&after);
               e != nullptr && f != nullptr && e->variables == f->variables && e->rhs == f->rhs) {
        a = &e->parameters;
        b = &f->parameters;
    }
    if (a == nullptr)
        return {};
    for (const auto &[name, value] : *b)
        if (a->count(name) == 0 || a->at(name) != value)
            return name;
    return {};
}

} // namespace

void MainWindow::editField(const FieldDef &field)
{
    try {
        buildSystem(field);
    } catch (const std::exception &e) {
        statusBar()->showMessage(QString::fromUtf8(e.what()), 8000);
        return; // the previous field stays
    }
    const std::string parameter = changedParameter(scene().field, field);
    const QString text = parameter.empty() ? tr("Edit Field")
                                           : tr("Change Parameter %1").arg(QString::fromStdString(parameter));
    // A typing run or a slider sweep is one step.
    m_document->undoStack()->push(new FieldCommand(m_document, m_gesture, text, scene().field, field, true));
}

void MainWindow::pushSceneEdit(const Scene &after, const QString &text, bool mergeable, bool panelShowsIt)
{
    QString message;
    if (!m_document->pushSceneEdit(after, text, m_gesture, mergeable, panelShowsIt, &message))
        showRefusal(message, panelShowsIt);
}

void MainWindow::showRefusal(const QString &message, bool panelShowsIt)
{
    statusBar()->showMessage(message, 8000);
    if (panelShowsIt)
        m_scenePanel->showScene(scene()); // the boxes go back to the scene in use
    m_scenePanel->showFieldError(message);
}

void MainWindow::typeField()
{
    const auto *preset = std::get_if<PresetFieldDef>(&scene().field);
    if (preset == nullptr)
        return;
    Scene after = scene();
    try {
        after.field = expressionOfPreset(preset->name, preset->parameters);
    } catch (const std::exception &e) {
        statusBar()->showMessage(QString::fromUtf8(e.what()), 8000);
        return;
    }
    pushSceneEdit(after, tr("Type Field"), false, false);
}

void MainWindow::connectJacobianView()
{
    JacobianView *view = m_scenePanel->jacobianView();
    connect(m_canvas, &CanvasWidget::seedSelected, view, &JacobianView::selectSeed);
    connect(m_canvas, &CanvasWidget::equilibriumSelected, view, &JacobianView::selectEquilibrium);
    connect(m_phase, &PhaseAnalysis::portraitChanged, view, [this, view] {
        const PhasePortrait *portrait = m_phase->portrait();
        view->setEquilibria(portrait != nullptr ? portrait->equilibria : std::vector<Equilibrium>{});
    });
}

void MainWindow::drawStroke(const std::vector<std::array<double, 2>> &stroke, bool finished)
{
    if (std::holds_alternative<ParticlesDef>(scene().field) || fieldDimension(scene().field) != 2) {
        if (finished)
            statusBar()->showMessage(tr("Drawing makes a plane field: open a 2-D scene or the drawn-field lesson."), 6000);
        return;
    }
    const auto *current = std::get_if<DrawnFieldDef>(&scene().field);
    // The first stroke replaces the field with a drawn one, which the panel then shows.
    DrawnFieldDef drawn = current != nullptr ? *current : DrawnFieldDef{};
    if (!m_drawing) {
        m_fieldBeforeDrawing = scene().field;
        m_revisionBeforeDrawing = m_document->revision();
        m_strokesBeforeDrawing = drawn; // the strokes this one is added to
        m_drawing = true;
    }
    drawn.strokes = m_strokesBeforeDrawing.strokes;
    drawn.strokes.push_back(stroke);
    if (finished)
        m_drawing = false;
    // The field updates as you paint.
    m_document->setField(drawn, current == nullptr);
    if (finished) // the stroke is one step, made already
        m_document->undoStack()->push(new FieldCommand(m_document, m_gesture, tr("Draw Stroke"), m_fieldBeforeDrawing,
                                                       scene().field, m_revisionBeforeDrawing));
}

void MainWindow::eraseStroke(const QPointF &world)
{
    const auto *current = std::get_if<DrawnFieldDef>(&scene().field);
    if (current == nullptr)
        return;
    const FieldDef before = scene().field;
    DrawnFieldDef drawn = *current;
    const double reach = drawn.radius;
    auto near = [&](const std::vector<DrawnFieldDef::Point> &stroke) {
        for (const auto &p : stroke)
            if (std::hypot(p[0] - world.x(), p[1] - world.y()) <= reach)
                return true;
        return false;
    };
    const auto count = drawn.strokes.size();
    drawn.strokes.erase(std::remove_if(drawn.strokes.begin(), drawn.strokes.end(), near), drawn.strokes.end());
    if (drawn.strokes.size() == count)
        return;
    const std::uint64_t revision = m_document->revision();
    m_document->setField(drawn, false);
    m_document->undoStack()->push(new FieldCommand(m_document, m_gesture, tr("Erase Stroke"), before, scene().field, revision));
}

void MainWindow::setShowFlag(bool ShowDef::*flag, bool on)
{
    // The teacher's choice outlives the lesson: a layer turned on stays on in the next ones.
    const auto chosen = std::find(m_layersTurnedOn.begin(), m_layersTurnedOn.end(), flag);
    if (on && chosen == m_layersTurnedOn.end())
        m_layersTurnedOn.push_back(flag);
    else if (!on && chosen != m_layersTurnedOn.end())
        m_layersTurnedOn.erase(chosen);
    if (scene().show.*flag != on)
        m_document->setShowFlag(flag, on);
}

void MainWindow::setTimeDirection(TimeDirection direction)
{
    if (scene().time.direction != direction)
        m_document->undoStack()->push(new TimeDirectionCommand(m_document, m_gesture, scene().time.direction, direction));
}

bool MainWindow::exportImage(const QString &fileName, const QSize &size, QString *error)
{
    RenderInput input = m_engine->renderInput(scene(), m_field.get(), m_canvas->time());
    input.flows = m_flowController.flows();
    RenderStyle style = m_canvas->renderStyle();
    style.scale *= std::max(1.0, size.height() / 1000.0);
    Scene drawn = scene();
    drawn.view = SceneRenderer(style).transform(scene(), QRectF(QPointF(0, 0), QSizeF(size))).view();
    const std::shared_ptr<const PhasePortrait> phase = exportPhase(drawn);
    input.phase = phase.get();
    return exportPicture(input, style, fileName, size, error);
}

bool MainWindow::exportCsv(const QString &fileName, QString *error)
{
    return writeRunsCsv(fileName, scene(), m_field ? m_field->variableNames() : std::vector<std::string>{}, *m_engine, error);
}

AnimationOutcome MainWindow::exportAnimation(const QString &fileName, const QSize &size, int fps,
                                             std::optional<double> duration, QString *error)
{
    std::vector<std::string> inputs;
    if (!m_document->filePath().isEmpty())
        inputs.push_back(m_document->filePath().toStdString());
    // The window's runs drawn, none solved again: a copy of the scene's field and shared
    // references to the engine's runs, reference curves and phase layers (immutable once
    // delivered), held until the export ends, so that an edit meanwhile replaces the window's and
    // leaves the export's as they were. What still computes is waited for first, once the export
    // is accepted, with Cancel (then nothing is written).
    const auto remaining = [this] { return m_engine->pending() + (m_phase->busy() ? 1 : 0); };
    const AnimationRuns runs = [this](const Scene &drawn, RenderInput &input) -> std::shared_ptr<const void> {
        struct Held {
            std::unique_ptr<System> field;
            std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>> outcomes;
            std::map<std::size_t, std::shared_ptr<const Trajectory>> references;
            std::shared_ptr<const PhasePortrait> phase;
        };
        auto held = std::make_shared<Held>();
        held->field = m_field ? m_field->clone() : nullptr;
        held->outcomes = m_engine->outcomes();
        held->references = m_engine->references();
        held->phase = exportPhase(drawn);
        input = m_engine->renderInput(drawn, held->field.get(), std::nan(""));
        input.phase = held->phase.get();
        return held;
    };
    return exportSceneAnimation(this, scene(), m_canvas->renderStyle(), fileName, size, fps, duration, inputs, remaining,
                                runs, error);
}

std::shared_ptr<const PhasePortrait> MainWindow::exportPhase(const Scene &drawn) const
{
    std::shared_ptr<const PhasePortrait> shown = m_phase->sharedPortrait();
    // At equal scales a picture of another shape shows another region than the canvas: its
    // phase-plane layers are searched over what it shows, as fieldlab-cli render does.
    if (shown != nullptr && m_field && equalScales(scene()))
        return std::make_shared<const PhasePortrait>(computePhasePortrait(*m_field, drawn, PhaseRequest::shownBy(drawn.show)));
    return shown;
}

void MainWindow::exportAnimationDialog()
{
    const QString path = m_files->chooseFile(QFileDialog::AcceptSave, tr("Export Animation"),
                                             tr("Animations (*.gif *.webm *.mp4)"), m_files->suggestedFileName(QStringLiteral("gif")));
    if (path.isEmpty())
        return;
    AnimationExportDialog dialog(path, m_lastExportSize.isValid() ? m_lastExportSize : m_canvas->size(), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    switch (exportAnimation(dialog.fileName(), dialog.chosenSize(), dialog.fps(), dialog.duration(), &error)) {
    case AnimationOutcome::Written:
        statusBar()->showMessage(tr("Exported %1").arg(dialog.fileName()), 6000);
        break;
    case AnimationOutcome::Cancelled:
        statusBar()->showMessage(tr("Export cancelled: nothing was written"), 6000);
        break;
    case AnimationOutcome::Failed:
        m_files->warn(tr("Export Animation"), error);
        break;
    }
}

void MainWindow::exportImageDialog()
{
    const QString path = m_files->chooseFile(QFileDialog::AcceptSave, tr("Export Image"), tr("Pictures (*.png *.svg *.pdf)"),
                                             m_files->suggestedFileName(QStringLiteral("png")));
    if (path.isEmpty())
        return;
    ExportSizeDialog sizeDialog(m_canvas->size(), m_lastExportSize, this);
    if (sizeDialog.exec() != QDialog::Accepted)
        return;
    m_lastExportSize = sizeDialog.chosenSize();
    m_settings->setExportSize(m_lastExportSize);
    QString error;
    if (!exportImage(path, m_lastExportSize, &error))
        m_files->warn(tr("Export Image"), error);
    else
        statusBar()->showMessage(tr("Exported %1 (%2 × %3)").arg(path).arg(m_lastExportSize.width()).arg(m_lastExportSize.height()), 6000);
}

} // namespace fieldlab
