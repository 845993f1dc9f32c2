#pragma once
// The explorer: the canvas in the middle, the scene and the integrators in docks, the animation
// controls in a toolbar, and a status line that says in words what went wrong.

#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"

#include "fieldlab/scene.h"

#include <QFileDialog>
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

namespace fieldlab {

class IntegratorsPanel;
class PhaseAnalysis;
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
    const Scene &scene() const { return m_scene; }
    CanvasWidget *canvas() const { return m_canvas; }
    ComputeEngine *engine() const { return m_engine; }
    ScenePanel *scenePanel() const { return m_scenePanel; }
    IntegratorsPanel *integratorsPanel() const { return m_integratorsPanel; }
    PhaseAnalysis *phaseAnalysis() const { return m_phase; }
    TimeSeriesDock *timeSeriesDock() const { return m_timeSeries; }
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
    /// How the window says that something failed (a file not opened, saved or exported):
    /// QMessageBox::warning by default; tests record it.
    using Warner = std::function<void(const QString &title, const QString &message)>;
    void setWarner(Warner warner) { m_warn = std::move(warner); }
    /// How the window asks for a file: QFileDialog by default; tests answer without a dialog.
    /// start: the last folder used, with a suggested file name when saving. "" means cancelled.
    using FileChooser = std::function<QString(QFileDialog::AcceptMode mode, const QString &caption,
                                              const QString &start, const QString &filter)>;
    void setFileChooser(FileChooser chooser) { m_chooseFile = std::move(chooser); }

    /// Before the window is first shown: restores the last session's geometry and docks, then
    /// opens file — or, without one, the last scene if it still exists (the gallery's first lesson
    /// otherwise). False with the loader's reason when file cannot be opened; the lesson stays.
    bool startUp(const QString &file = QString(), QString *error = nullptr);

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

protected:
    void closeEvent(QCloseEvent *event) override;
    /// A single local file dragged onto the window is opened as a scene.
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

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
    void buildFileMenu();
    /// Opens path without remembering it as the last or a recent scene.
    bool loadScene(const QString &path, QString *error);
    /// The scene now shown came from filePath ("" for none): the baseline, the title, the marker.
    void adoptScene(const Scene &scene, const QString &filePath);
    void rememberScene(const QString &path);
    void newScene();
    void openFileDialog();
    /// Asks about unsaved changes, then opens path; says why if it could not.
    bool openAfterAsking(const QString &path);
    bool openOrWarn(const QString &path);
    bool saveOrWarn(const QString &path);
    void openRecentScene(const QString &path);
    void rebuildRecentMenu();
    bool saveToCurrentFile();
    bool saveFileDialog();
    void revertToSaved();
    /// What a save or export dialog proposes: the scene file's name, or its title, with suffix.
    QString suggestedFileName(const QString &suffix) const;
    QString chooseFile(QFileDialog::AcceptMode mode, const QString &caption, const QString &filter,
                       const QString &suggestedName = QString());
    void updateWindowTitle();
    /// The [*] marker and Revert follow isModified(); after a user action, at most 10 times a second.
    void updateModifiedState();
    void watchForEdits();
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
    Warner m_warn;
    FileChooser m_chooseFile;
    std::unique_ptr<WindowSettings> m_settings;
    QMenu *m_recentMenu = nullptr;
    QAction *m_revertAction = nullptr;
    QTimer *m_modifiedCheck = nullptr;
};

} // namespace fieldlab
