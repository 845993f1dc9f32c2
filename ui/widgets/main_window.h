#pragma once
// The explorer: the canvas in the middle, the scene and the integrators in docks, the animation
// controls in a toolbar, and a status line that says in words what went wrong.

#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"

#include "fieldlab/scene.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QLabel;
class QSlider;
class QComboBox;
class QTimer;
class QProgressBar;

namespace fieldlab {

class IntegratorsPanel;
class ScenePanel;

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
    /// The gallery, in order: the scenes compiled in as resources.
    static QStringList galleryPaths();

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
};

} // namespace fieldlab
