#include "render/animation_export.h"
#include "render/integrator_pen.h"
#include "render/scene_export.h"

#include <QCoreApplication>
#include <QPainter>

#include <cmath>

namespace fieldlab {

std::int64_t animationFrameCount(const FrameTimes &frames, double fps, std::optional<double> duration)
{
    if (!duration)
        return frames.size();
    const double wanted = std::round(*duration * fps);
    return wanted >= 0 && wanted < 1e15 ? std::int64_t(wanted) : std::int64_t(1e15);
}

std::vector<double> animationTimes(const FrameTimes &frames, double fps, std::optional<double> duration)
{
    const std::int64_t n = animationFrameCount(frames, fps, duration);
    std::vector<double> times;
    times.reserve(std::size_t(std::min<std::int64_t>(n, kMaxAnimationFrames)));
    if (!duration) {
        for (std::int64_t k = 0; k < n; ++k)
            times.push_back(frames.at(k));
        return times;
    }
    const double length = frames.length();
    for (std::int64_t i = 0; i < n; ++i)
        times.push_back(i == 0 ? frames.t0() : i == n - 1 ? frames.t1() : frames.timeAt(length * double(i) / double(n - 1)));
    return times;
}

std::vector<QRgb> animationReservedColors(const Scene &scene)
{
    std::vector<QRgb> colors{qRgb(255, 255, 255)};
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        colors.push_back(integratorColor(scene.integrators, i).rgb());
    // The renderer's ink: axes and ticks, labels, the legend's text and box, fixed points.
    for (int grey : {20, 25, 30, 40})
        colors.push_back(qRgb(grey, grey, grey));
    colors.push_back(SceneRenderer::nullclineColor(0).rgb());
    colors.push_back(SceneRenderer::nullclineColor(1).rgb());
    return colors;
}

AnimationExport::AnimationExport(const RenderInput &input, const RenderStyle &style, const QSize &size,
                                 std::vector<double> times, std::vector<TracerFlow> flows)
    : m_input(input), m_style(style), m_size(size), m_times(std::move(times)), m_flows(std::move(flows))
{
}

AnimationExport::~AnimationExport() = default;

QImage AnimationExport::frame(std::size_t k)
{
    RenderInput at = m_input;
    at.time = m_times.at(k);
    at.flows.clear();
    for (TracerFlow &flow : m_flows) {
        if (at.time < flow.time())
            flow.restart();
        flow.advanceTo(at.time);
        at.flows.push_back(&flow);
    }
    const SceneRenderer renderer(m_style);
    return paintedImage(m_size, [&](QPainter &painter, const QRectF &target) { renderer.paint(painter, target, at); });
}

bool AnimationExport::start(const QString &fileName, double fps, const std::vector<std::string> &inputs, QString *error)
{
    m_next = 0;
    const std::vector<QRgb> reserved = m_input.scene != nullptr ? animationReservedColors(*m_input.scene) : std::vector<QRgb>{};
    m_writer = AnimationWriter::open(fileName, m_size, std::int64_t(m_times.size()), fps, reserved, inputs, error);
    return m_writer != nullptr;
}

bool AnimationExport::writeNext(QString *error)
{
    if (!m_writer || m_next >= m_times.size()) {
        if (error != nullptr)
            *error = QCoreApplication::translate("AnimationExport", "no animation is being written");
        return false;
    }
    const QImage image = frame(m_next);
    if (image.isNull()) {
        if (error != nullptr)
            *error = m_writer->fileName() + QStringLiteral(": ") +
                     QCoreApplication::translate("SceneExport", "out of memory for a %1×%2 picture").arg(m_size.width()).arg(m_size.height());
        cancel();
        return false;
    }
    if (!m_writer->addFrame(image, error)) {
        cancel();
        return false;
    }
    ++m_next;
    return true;
}

bool AnimationExport::finish(QString *error)
{
    if (!m_writer || m_next != m_times.size()) {
        if (error != nullptr)
            *error = QCoreApplication::translate("AnimationExport", "no animation is being written");
        cancel();
        return false;
    }
    const bool ok = m_writer->finish(error);
    m_writer.reset();
    return ok;
}

void AnimationExport::cancel() { m_writer.reset(); }

QString AnimationExport::encoder() const { return m_writer ? m_writer->encoder() : QString(); }

} // namespace fieldlab
