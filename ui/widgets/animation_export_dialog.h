#pragma once
// File ▸ Export Animation…: the file, frames per second, duration and size of a scene's animated
// export (render/animation_export.h), and the export itself under a progress dialog with Cancel.

#include "render/scene_renderer.h"

#include "fieldlab/scene.h"

#include <QDialog>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace fieldlab {

class SizeRow;

class AnimationExportDialog : public QDialog {
    Q_OBJECT

public:
    /// fileName: the file offered (the extension chooses GIF, WebM or MP4); size: the size offered.
    AnimationExportDialog(const QString &fileName, const QSize &size, QWidget *parent = nullptr);

    QString fileName() const;
    QSize chosenSize() const;
    int fps() const;
    /// Seconds the file lasts; nothing: every frame of the scene, at fps.
    std::optional<double> duration() const;

    QLineEdit *fileEdit() const { return m_file; }
    QSpinBox *fpsBox() const { return m_fps; }
    QDoubleSpinBox *durationBox() const { return m_duration; }
    QSpinBox *widthBox() const;
    QSpinBox *heightBox() const;

private:
    QLineEdit *m_file;
    QSpinBox *m_fps;
    SizeRow *m_size;
    QDoubleSpinBox *m_duration;
};

enum class AnimationOutcome { Written, Cancelled, Failed };

/// What an export draws of drawn (the scene, its view grown to the picture's size): fills input
/// with the runs, curves and layers to draw, and returns what keeps them alive for as long as the
/// export runs (the window's runs: the user's edits meanwhile replace the window's, not these).
using AnimationRuns = std::function<std::shared_ptr<const void>(const Scene &drawn, RenderInput &input)>;

/// Waits while remaining() (the runs, reference curves and phase-plane layers still computing) is
/// above 0, under a progress dialog with Cancel; the window's events go on meanwhile (what computes
/// is delivered through them). False: the user cancelled, and nothing is to be written.
bool waitForRuns(QWidget *parent, const std::function<int()> &remaining);

/// Writes scene's animation (as fieldlab-cli render --animate does: the view grown to size, each
/// frame drawn at its time, the flows of show.flow seeded over the region drawn and stepped frame
/// by frame) under a progress dialog whose Cancel stops it and removes the temporary. An export
/// checkAnimation refuses fails at once; one it accepts first waits for what remaining() counts
/// (waitForRuns; cancelled there: nothing written). runs then gives the trajectories: nothing is
/// solved here. One frame is drawn and encoded between the window's events, so the window keeps
/// repainting. Failed: error says why (nothing was written).
AnimationOutcome exportSceneAnimation(QWidget *parent, const Scene &scene, RenderStyle style, const QString &fileName,
                                      const QSize &size, int fps, std::optional<double> duration,
                                      const std::vector<std::string> &inputs, const std::function<int()> &remaining,
                                      const AnimationRuns &runs, QString *error);

} // namespace fieldlab
