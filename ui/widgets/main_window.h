#pragma once
// The explorer: the canvas in the middle, the scene and the integrators in docks, the animation
// controls in a toolbar, and a status line that says in words what went wrong.

#include "widgets/animation_export_dialog.h"
#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"
#include "widgets/flow_controller.h"
#include "widgets/scene_document.h"
#include "widgets/scene_file_controller.h"

#include "fieldlab/scene.h"

#include <QFileDialog>
#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <initializer_list>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QAction;
class QLabel;
class QSlider;
class QComboBox;
class QMenu;
class QTimer;
class QProgressBar;
class QToolBar;
class QUndoStack;

namespace fieldlab {

class AnimationClock;
class IntegratorsPanel;
class LessonOverlay;
class PhaseAnalysis;
class PresentationMode;
class ScenePanel;
class SceneRecovery;
class TimeSeriesDock;
class WindowSettings;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Opens a scene file or a ":/scenes/…" resource; on failure keeps the current scene and says why.
    bool openScene(const QString &path, QString *error = nullptr);
    void setScene(const Scene &scene);
    const Scene &scene() const { return m_document->scene(); }
    /// The scene, its undo stack, its file, its baseline and its recovery file.
    SceneDocument *document() const { return m_document; }
    CanvasWidget *canvas() const { return m_canvas; }
    ComputeEngine *engine() const { return m_engine; }
    ScenePanel *scenePanel() const { return m_scenePanel; }
    IntegratorsPanel *integratorsPanel() const { return m_integratorsPanel; }
    PhaseAnalysis *phaseAnalysis() const { return m_phase; }
    TimeSeriesDock *timeSeriesDock() const { return m_timeSeries; }
    /// The lesson's texts over the canvas (View ▸ What to Look For).
    LessonOverlay *lessonOverlay() const { return m_overlay; }
    /// Full screen, docks hidden, everything drawn larger (View ▸ Presentation Mode, F11).
    PresentationMode *presentation() const { return m_presentation; }
    /// The scene's place in galleryPaths(), or −1 for a scene from a file or made in the window.
    int galleryIndex() const;
    bool isPlaying() const;
    /// Every action of the window that has a key, toolbars first, then the menus in order (the
    /// keyboard shortcuts dialog lists them).
    QList<QAction *> shortcutActions() const;
    /// The gallery, in order: the scenes compiled in as resources.
    static QStringList galleryPaths();

    /// Saves the scene (atomically: a failed save leaves the old file as it was) and makes it
    /// the baseline of the unsaved-changes check.
    bool saveScene(const QString &fileName, QString *error = nullptr);
    /// The scene differs from the one last opened or saved.
    bool isModified() const;
    /// Asks about unsaved changes (Save, Discard, Cancel) if there are any; true to go on.
    bool confirmDiscardChanges();
    /// Where the scene is autosaved while modified (tests point it at a temporary file).
    void setRecoveryFile(const QString &path);
    SceneRecovery *recovery() const { return m_document->recovery(); }
    /// The autosave period, 30 s by default.
    void setAutosaveInterval(int milliseconds);
    /// If an earlier session left a recovery file, offers to restore it; true if it was restored.
    bool offerRecovery();
    /// How the window asks a question: QMessageBox by default; tests answer without a dialog.
    using Asker = SceneFileController::Asker;
    void setAsker(Asker asker);
    /// How the window says that something failed (a file not opened, saved or exported):
    /// QMessageBox::warning by default; tests record it.
    using Warner = SceneFileController::Warner;
    void setWarner(Warner warner);
    /// How the window asks for a file: QFileDialog by default; tests answer without a dialog.
    /// start: the last folder used, with a suggested file name when saving. "" means cancelled.
    using FileChooser = SceneFileController::FileChooser;
    void setFileChooser(FileChooser chooser);

    /// Before the window is first shown: restores the last session's geometry and docks, then
    /// opens file — or, without one, the last scene if it still exists (the gallery's first lesson
    /// otherwise). False with the loader's reason when file cannot be opened; the lesson stays.
    bool startUp(const QString &file = QString(), QString *error = nullptr);

    /// Every edit of the scene, one command each; opening or setting a scene clears it. Pan, zoom
    /// and fit are navigation and stay out of it.
    QUndoStack *undoStack() const { return m_document->undoStack(); }
    /// Edit ▸ Undo and Redo, their text naming the step ("Undo Move Seed").
    QAction *undoAction() const { return m_undoAction; }
    QAction *redoAction() const { return m_redoAction; }
    /// Counts the user's gestures (a new one at every mouse press and focus change): the edits of
    /// one gesture — a drag, a slider sweep, a typing run — merge into one undo step.
    int gesture() const { return m_gesture; }

    bool exportImage(const QString &fileName, const QSize &size, QString *error = nullptr);
    bool exportCsv(const QString &fileName, QString *error = nullptr);
    /// File ▸ Export Animation…'s export (exportSceneAnimation, animation_export_dialog.h) of the
    /// scene drawn as the canvas draws it; never over the scene's own file.
    AnimationOutcome exportAnimation(const QString &fileName, const QSize &size, int fps,
                                     std::optional<double> duration, QString *error = nullptr);

public slots:
    void addSeed(const QPointF &world);
    void addSeed3d(const Point3 &point);
    void moveSeed(int seed, const QPointF &world, bool finished);
    /// A seed dragged on the 3-D view to `point` (view.3d's axes' components); undone as moveSeed.
    void moveSeed3d(int seed, const Point3 &point, bool finished);
    void removeSeed(int seed);
    void changeView(const ViewDef &view);
    void fitView();
    /// View ▸ Equal Scales: the scene's view.aspect, equal or free (a view change, as zoom is).
    void setEqualScales(bool on);
    /// The check of View ▸ Equal Scales from the scene; disabled where the scene decides itself.
    void showAspectInMenu();
    void togglePlaying();
    void resetAnimation();
    /// Moves the animation one of the scene's frames (every time.frame, or geometric) forward (+1)
    /// or back (−1) and pauses. Times are the frames' exactly (AnimationClock::stepFrame); the last
    /// frame is the span's end; the start and the end stop it.
    void stepFrame(int direction);
    /// Opens the next (+1) or previous (−1) lesson of the gallery, after asking about unsaved
    /// changes. The ends stop it (the status bar says so); a scene that is not a lesson goes to the
    /// first lesson forward and the last one backward.
    void openAdjacentLesson(int delta);
    /// Help ▸ Keyboard Shortcuts.
    void showShortcuts();

protected:
    void closeEvent(QCloseEvent *event) override;
    /// Installed on the application: a mouse press or a focus change starts a new gesture.
    bool eventFilter(QObject *watched, QEvent *event) override;
    /// A single local file dragged onto the window is opened as a scene.
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void buildActions();
    void buildDocks();
    /// Each kind of change of the document recomputes only what it changes (the undo commands
    /// apply their edits to the document, and these follow).
    void connectDocument();
    /// Another scene altogether: every panel shows it, every run is recomputed.
    void showNewScene();
    /// A seed added, moved or removed: the layers and views that follow the seeds.
    void seedsChanged(bool countChanged);
    void rebuildField();
    void showViewInPanel();
    void onRunFinished();
    void onAllFinished();
    void updateTimeSlider();
    void addIntegrator();
    void removeIntegrator(int row);
    void editIntegrator(int row, const IntegratorDef &integrator);
    void editField(const FieldDef &field);
    /// Pushes an edit of the scene as one undo step, after the loader's own checks (a refused
    /// edit says why, under the field and in the status bar, and changes nothing).
    void pushSceneEdit(const Scene &after, const QString &text, bool mergeable, bool panelShowsIt);
    void typeField();
    /// A refused edit: says why under the field and in the status bar; panelShowsIt: the panel's
    /// boxes go back to the scene in use.
    void showRefusal(const QString &message, bool panelShowsIt);
    /// The Jacobian view follows the field, the seeds and the equilibria found.
    void connectJacobianView();
    void drawStroke(const std::vector<std::array<double, 2>> &stroke, bool finished);
    void eraseStroke(const QPointF &world);
    void setShowFlag(bool ShowDef::*flag, bool on);
    /// View ▸ Flow: show.flow on (FlowController::defaultFlow) or off.
    void setFlowShown(bool on);
    /// The flows after a change of the scene, at the canvas's time.
    void updateFlows();
    void setTimeDirection(TimeDirection direction);
    void buildPhaseActions(QMenu *view);
    /// A View-menu check for each flag of ShowDef; its object name is the same in every language.
    struct ShowFlagAction {
        QString text;
        QString name;
        bool ShowDef::*flag;
    };
    void addShowFlagActions(QMenu *menu, std::initializer_list<ShowFlagAction> flags);
    void buildPresentationActions(QMenu *view, QToolBar *animation);
    /// The overlay's title and texts from the scene, and what its action's tooltip says.
    void updateLessonOverlay();
    void buildEditMenu();
    /// The View menu's checks follow the scene's flags and direction of time (without emitting).
    void showChecksInMenu();
    void buildFileMenu();
    /// File ▸ Recent Scenes from the settings; its actions open through the file controller.
    void rebuildRecentMenu();
    void updateWindowTitle();
    /// The [*] marker and Revert follow isModified() (the document says when it changes).
    void updateModifiedState();
    void exportImageDialog();
    void exportAnimationDialog();
    /// The phase layers of an export showing drawn (the scene, its view grown to the picture):
    /// the window's own, or at equal scales searched again over drawn; null when none is shown.
    std::shared_ptr<const PhasePortrait> exportPhase(const Scene &drawn) const;
    void populateGallery();

    SceneDocument *m_document;
    SceneFileController *m_files = nullptr;
    std::unique_ptr<System> m_field;
    CanvasWidget *m_canvas;
    ComputeEngine *m_engine;
    ScenePanel *m_scenePanel = nullptr;
    IntegratorsPanel *m_integratorsPanel = nullptr;
    PhaseAnalysis *m_phase = nullptr;
    TimeSeriesDock *m_timeSeries = nullptr;
    LessonOverlay *m_overlay = nullptr;
    PresentationMode *m_presentation = nullptr;
    QAction *m_overlayAction = nullptr;
    QAction *m_equalScalesAction = nullptr;
    QAction *m_stepForward = nullptr, *m_stepBack = nullptr;
    /// The View menu's checks and what each shows: showChecksInMenu() sets them from the scene.
    std::vector<std::pair<QAction *, bool ShowDef::*>> m_showActions;
    QAction *m_flowAction = nullptr;
    FlowController m_flowController;
    /// The layers the user turned on in the View menu and has not turned off since: every scene
    /// opened after shows them too (the rest as the scene says).
    std::vector<bool ShowDef::*> m_layersTurnedOn;
    std::vector<std::pair<QAction *, TimeDirection>> m_directionActions;
    AnimationClock *m_clock;
    QSlider *m_timeSlider = nullptr;
    QComboBox *m_speed = nullptr;
    QAction *m_playAction = nullptr;
    QLabel *m_hoverLabel, *m_timeLabel;
    QProgressBar *m_progress;
    int m_progressDone = 0, m_progressTotal = 0;
    DrawnFieldDef m_strokesBeforeDrawing; // while a stroke is painted
    FieldDef m_fieldBeforeDrawing;        // the field the stroke's undo restores
    std::uint64_t m_revisionBeforeDrawing = 0; // the document's revision that undo returns to
    bool m_drawing = false;
    QSize m_lastExportSize; ///< offered again by the next export (invalid: the canvas size)
    QTimer *m_statisticsTimer = nullptr; ///< refills the integrators' statistics at most at 10 Hz
    QTimer *m_canvasTimer = nullptr;     ///< repaints the canvas at most at 10 Hz while runs arrive
    QAction *m_undoAction = nullptr, *m_redoAction = nullptr;
    int m_gesture = 0;
    std::unique_ptr<WindowSettings> m_settings;
    QMenu *m_recentMenu = nullptr;
    QAction *m_revertAction = nullptr;
};

} // namespace fieldlab
