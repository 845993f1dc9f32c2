#include "widgets/animation_export_dialog.h"
#include "widgets/size_row.h"

#include "render/animation_export.h"
#include "render/render_input.h"

#include "fieldlab/tracer_flow.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressDialog>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fieldlab {

AnimationExportDialog::AnimationExportDialog(const QString &fileName, const QSize &size, QWidget *parent) : QDialog(parent)
{
    setWindowTitle(tr("Export Animation"));
    m_file = new QLineEdit(fileName, this);
    m_fps = new QSpinBox(this);
    m_fps->setRange(1, int(kMaxVideoFps));
    m_fps->setValue(25);
    m_fps->setSuffix(tr(" frames/s"));
    m_duration = new QDoubleSpinBox(this);
    m_duration->setRange(0, 3600);
    m_duration->setDecimals(1);
    m_duration->setSingleStep(1);
    m_duration->setValue(0);
    m_duration->setSuffix(tr(" s"));
    // 0 is the scene's own frames, one per file frame.
    m_duration->setSpecialValueText(tr("Every frame of the scene"));
    m_size = new SizeRow(size, this);
    auto *form = new QFormLayout;
    form->addRow(tr("File (.gif, .webm or .mp4)"), m_file);
    form->addRow(tr("Frames per second"), m_fps);
    form->addRow(tr("Duration"), m_duration);
    form->addRow(tr("Width × height"), m_size);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("GIF keeps every method colour exactly; WebM and MP4 are smaller and need even sizes."), this));
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString AnimationExportDialog::fileName() const { return m_file->text().trimmed(); }
QSize AnimationExportDialog::chosenSize() const { return m_size->size(); }
QSpinBox *AnimationExportDialog::widthBox() const { return m_size->widthBox(); }
QSpinBox *AnimationExportDialog::heightBox() const { return m_size->heightBox(); }
int AnimationExportDialog::fps() const { return m_fps->value(); }

std::optional<double> AnimationExportDialog::duration() const
{
    if (m_duration->value() <= 0)
        return std::nullopt;
    return m_duration->value();
}

bool waitForRuns(QWidget *parent, const std::function<int()> &remaining)
{
    if (remaining() <= 0)
        return true;
    auto label = [](int left) {
        return AnimationExportDialog::tr("Waiting for the runs, reference curves and phase-plane layers still computing (%1 left)…")
            .arg(left);
    };
    QProgressDialog progress(label(remaining()), AnimationExportDialog::tr("Cancel"), 0, 0, parent);
    progress.setWindowTitle(AnimationExportDialog::tr("Export Animation"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    QEventLoop loop;
    // What computes says it has ended through the window's events: looked at four times a second.
    QTimer poll;
    poll.setInterval(250);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        const int left = remaining();
        if (left <= 0)
            loop.quit();
        else
            progress.setLabelText(label(left));
    });
    QObject::connect(&progress, &QProgressDialog::canceled, &loop, &QEventLoop::quit);
    poll.start();
    progress.show();
    loop.exec();
    return !progress.wasCanceled();
}

AnimationOutcome exportSceneAnimation(QWidget *parent, const Scene &scene, RenderStyle style, const QString &fileName,
                                      const QSize &size, int fps, std::optional<double> duration,
                                      const std::vector<std::string> &inputs, const std::function<int()> &remaining,
                                      const AnimationRuns &runs, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error != nullptr)
            *error = why;
        return AnimationOutcome::Failed;
    };
    // Refused before anything is solved or drawn: the file, the format, the budget, the encoder.
    const FrameTimes frames = animationFrames(scene.time);
    if (auto problem = checkAnimation(fileName, size, animationFrameCount(frames, fps, duration), fps, inputs))
        return fail(fileName + QStringLiteral(": ") + *problem);
    // The animation's own copy of the scene, its view the region a picture of this size shows,
    // and of what it draws: the window's runs can be replaced while the frames are drawn between
    // its events.
    style.scale *= std::max(1.0, size.height() / 1000.0);
    Scene drawn = scene;
    drawn.view = SceneRenderer(style).transform(scene, QRectF(QPointF(0, 0), QSizeF(size))).view();
    std::vector<TracerFlow> flows;
    try {
        flows = sceneFlows(drawn);
    } catch (const std::exception &e) {
        return fail(QString::fromUtf8(e.what())); // sceneFlows names the key, or the field

    }
    // Accepted: what still computes is waited for, then drawn as it is then.
    if (!waitForRuns(parent, remaining))
        return AnimationOutcome::Cancelled;
    RenderInput input;
    const std::shared_ptr<const void> held = runs(drawn, input);
    input.scene = &drawn;
    input.time = std::nan("");
    AnimationExport animation(input, style, size, animationTimes(frames, fps, duration), std::move(flows));
    QString why;
    if (!animation.start(fileName, fps, inputs, &why))
        return fail(why);
    QProgressDialog progress(AnimationExportDialog::tr("Writing %1…").arg(fileName), AnimationExportDialog::tr("Cancel"), 0, int(animation.total()), parent);
    progress.setWindowTitle(AnimationExportDialog::tr("Export Animation"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setValue(0);
    while (animation.written() < animation.total()) {
        QApplication::processEvents();
        if (progress.wasCanceled()) {
            animation.cancel();
            return AnimationOutcome::Cancelled;
        }
        if (!animation.writeNext(&why))
            return fail(why);
        progress.setValue(int(animation.written()));
    }
    if (!animation.finish(&why))
        return fail(why);
    return AnimationOutcome::Written;
}

} // namespace fieldlab
