#pragma once
// File ▸ Export Animation…: the file, frames per second, duration and size of a scene's animated
// export (render/animation_export.h), and the export itself under a progress dialog with Cancel.

#include "render/scene_renderer.h"

#include "fieldlab/scene.h"

#include <QDialog>

#include <optional>
#include <string>
#include <vector>

class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace fieldlab {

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
    QSpinBox *widthBox() const { return m_width; }
    QSpinBox *heightBox() const { return m_height; }

private:
    QLineEdit *m_file;
    QSpinBox *m_fps, *m_width, *m_height;
    QDoubleSpinBox *m_duration;
};

enum class AnimationOutcome { Written, Cancelled, Failed };

/// Writes scene's animation (as fieldlab-cli render --animate does: the view grown to size, the
/// scene solved for it, each frame drawn at its time) under a progress dialog whose Cancel stops
/// it and removes the temporary. One frame is drawn and encoded between the window's events, so
/// the window keeps repainting. Failed: error says why (nothing was written).
AnimationOutcome exportSceneAnimation(QWidget *parent, const Scene &scene, RenderStyle style, const QString &fileName,
                                      const QSize &size, int fps, std::optional<double> duration,
                                      const std::vector<std::string> &inputs, QString *error);

} // namespace fieldlab
