#pragma once
// The explorer: the canvas in the middle, the scene and the integrators in docks, the animation
// controls in a toolbar, and a status line that says in words what went wrong.

#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"

#include "fieldlab/scene.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QSlider;
class QComboBox;
class QMenu;
class QTimer;
class QProgressBar;
class QToolBar;

namespace fieldlab {

class IntegratorsPanel;
class LessonOverlay;
class PhaseAnalysis;
class PresentationMode;
class ScenePanel;
class SceneRecovery;
class TimeSeriesDock;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Opens a scene file or a ":/scenes/…" resource; on failure keeps the current scene and says why.
    bool openScene(const QString &path, QString *error = nullptr);
    void setScene(const Scene &scene);
    const Scene &scene() const { return m_scene; }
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
    int galleryIndex() const { return m_galleryIndex; }
    bool isPlaying() const { return m_playing; }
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
    SceneRecovery *recovery() const { return m_recovery; }
    /// The autosave period, 30 s by default.
    void setAutosaveInterval(int milliseconds);
    /// If an earlier session left a recovery file, offers to restore it; true if it was restored.
    bool offerRecovery();
    /// How the window asks a question: QMessageBox by default; tests answer without a dialog.
    using Asker = std::function<QMessageBox::StandardButton(const QString &question, QMessageBox::StandardButtons buttons)>;
    void setAsker(Asker asker) { m_ask = std::move(asker); }

    bool exportImage(const QString &fileName, const QSize &size, QString *error = nullptr);
    bool exportCsv(const QString &fileName, QString *error = nullptr);

public slots:
    void addSeed(const QPointF &world);
    void moveSeed(int seed, const QPointF &world, bool finished);
    void removeSeed(int seed);
    void changeView(const ViewDef &view);
    void fitView();
    void togglePlaying();
    void resetAnimation();
    /// Moves the animation one frame (the scene's time.frame) forward (+1) or back (−1) and pauses.
    /// Times are t0 + n·frame exactly; the last frame is the span's end; the start and the end stop it.
    void stepFrame(int direction);
    /// Opens the next (+1) or previous (−1) lesson of the gallery, after asking about unsaved
    /// changes. The ends stop it (the status bar says so); a scene that is not a lesson goes to the
    /// first lesson forward and the last one backward.
    void openAdjacentLesson(int delta);
    /// Help ▸ Keyboard Shortcuts.
    void showShortcuts();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildActions();
    void buildDocks();
    void rebuildField();
    void showViewInPanel();
    void onRunFinished();
    void onAllFinished();
    void advanceAnimation();
    void updateTimeSlider();
    void addIntegrator();
    void removeIntegrator(int row);
    void editIntegrator(int row, const IntegratorDef &integrator);
    void editField(const FieldDef &field);
    void drawStroke(const std::vector<std::array<double, 2>> &stroke, bool finished);
    void eraseStroke(const QPointF &world);
    void setShowFlag(bool ShowDef::*flag, bool on);
    void setTimeDirection(TimeDirection direction);
    void buildPhaseActions(QMenu *view);
    void buildPresentationActions(QMenu *view, QToolBar *animation);
    /// The overlay's title and texts from the scene, and what its action's tooltip says.
    void updateLessonOverlay();
    void openFileDialog();
    void saveFileDialog();
    void exportImageDialog();
    void exportCsvDialog();
    void populateGallery();

    Scene m_scene;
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
    QAction *m_stepForward = nullptr, *m_stepBack = nullptr;
    int m_galleryIndex = -1;
    QTimer *m_timer;
    QSlider *m_timeSlider = nullptr;
    QComboBox *m_speed = nullptr;
    QAction *m_playAction = nullptr;
    QLabel *m_hoverLabel, *m_timeLabel;
    QProgressBar *m_progress;
    int m_progressDone = 0, m_progressTotal = 0;
    double m_time = 0;
    bool m_playing = false;
    DrawnFieldDef m_strokesBeforeDrawing; // while a stroke is painted
    bool m_drawing = false;
    QSize m_lastExportSize; ///< offered again by the next export (invalid: the canvas size)
    SceneRecovery *m_recovery = nullptr;
    QTimer *m_autosave = nullptr;
    QTimer *m_statisticsTimer = nullptr; ///< refills the integrators' statistics at most at 10 Hz
    QString m_filePath; ///< the file the scene came from or was saved to ("" for a gallery scene)
    Asker m_ask;
};

} // namespace fieldlab
