#include "render/animation_writer.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <cerrno>
#include <cmath>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
}

namespace fieldlab {

namespace {

/// The encoders each video container can take, in order of preference.
std::vector<const char *> containerEncoders(AnimationFormat format)
{
    if (format == AnimationFormat::WebM)
        return {"libvpx-vp9"};
    if (format == AnimationFormat::Mp4)
        return {"libx264", "libaom-av1", "libsvtav1"};
    return {};
}

} // namespace

std::optional<AnimationFormat> animationFormatOf(const QString &fileName)
{
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (suffix == QLatin1String("gif"))
        return AnimationFormat::Gif;
    if (suffix == QLatin1String("webm"))
        return AnimationFormat::WebM;
    if (suffix == QLatin1String("mp4"))
        return AnimationFormat::Mp4;
    return std::nullopt;
}

bool videoEncoderAvailable(const char *name) { return avcodec_find_encoder_by_name(name) != nullptr; }

QStringList availableVideoEncoders()
{
    QStringList names;
    for (AnimationFormat format : {AnimationFormat::WebM, AnimationFormat::Mp4})
        for (const char *name : containerEncoders(format))
            if (videoEncoderAvailable(name))
                names << QString::fromLatin1(name);
    return names;
}

QString animationEncoderFor(AnimationFormat format, const std::function<bool(const char *)> &available, QString *error)
{
    if (format == AnimationFormat::Gif)
        return QStringLiteral("giflib");
    QStringList wanted, alternatives{QStringLiteral(".gif")};
    for (const char *name : containerEncoders(format)) {
        if (available(name))
            return QString::fromLatin1(name);
        wanted << QString::fromLatin1(name);
    }
    for (AnimationFormat other : {AnimationFormat::WebM, AnimationFormat::Mp4}) {
        if (other == format)
            continue;
        for (const char *name : containerEncoders(other))
            if (available(name)) {
                alternatives << (other == AnimationFormat::WebM ? QStringLiteral(".webm") : QStringLiteral(".mp4"));
                break;
            }
    }
    if (error != nullptr)
        *error = QCoreApplication::translate("AnimationExport", "this FFmpeg has no %1 encoder (%2); write %3 instead")
                     .arg(format == AnimationFormat::WebM ? QStringLiteral("WebM") : QStringLiteral("MP4"),
                          wanted.join(QStringLiteral(", ")), alternatives.join(QStringLiteral(" or ")));
    return {};
}

std::optional<QString> checkAnimation(const QString &fileName, const QSize &size, std::int64_t frames, double fps,
                                      const std::vector<std::string> &inputs)
{
    if (auto problem = checkOutputFile(fileName.toStdString(), inputs))
        return QString::fromStdString(*problem);
    const auto format = animationFormatOf(fileName);
    if (!format)
        return QCoreApplication::translate("AnimationExport", "unknown animation format '.%1' (gif, webm or mp4)").arg(QFileInfo(fileName).suffix().toLower());
    if (size.width() < 16 || size.height() < 16 || size.width() > 16384 || size.height() > 16384)
        return QCoreApplication::translate("SceneExport", "size %1×%2 is outside 16…16384 pixels").arg(size.width()).arg(size.height());
    const bool gif = *format == AnimationFormat::Gif;
    if (!gif && (size.width() % 2 != 0 || size.height() % 2 != 0))
        return QCoreApplication::translate("AnimationExport", "size %1×%2: a video needs an even width and height").arg(size.width()).arg(size.height());
    const double maxFps = gif ? kMaxGifFps : kMaxVideoFps;
    if (!(fps >= 1 && fps <= maxFps) || fps != std::floor(fps))
        return QCoreApplication::translate("AnimationExport", "%1 frames per second: a whole number from 1 to %2 for this format").arg(fps).arg(maxFps);
    if (frames < 2 || frames > kMaxAnimationFrames)
        return QCoreApplication::translate("AnimationExport", "%1 frames: an animation has from 2 to %2").arg(frames).arg(kMaxAnimationFrames);
    const double pixels = double(frames) * size.width() * size.height();
    if (pixels > kMaxAnimationPixels)
        return QCoreApplication::translate("AnimationExport", "%1 frames of %2×%3 are %4 pixels, more than the budget of %5: fewer frames or a smaller size")
            .arg(frames)
            .arg(size.width())
            .arg(size.height())
            .arg(pixels, 0, 'g', 3)
            .arg(kMaxAnimationPixels, 0, 'g', 3);
    QString missing;
    if (animationEncoderFor(*format, videoEncoderAvailable, &missing).isEmpty())
        return missing;
    return std::nullopt;
}

std::unique_ptr<AnimationWriter> AnimationWriter::open(const QString &fileName, const QSize &size, std::int64_t frames,
                                                       double fps, const std::vector<QRgb> &reserved,
                                                       const std::vector<std::string> &inputs, QString *error)
{
    auto fail = [&](const QString &why) -> std::unique_ptr<AnimationWriter> {
        if (error != nullptr)
            *error = fileName + QStringLiteral(": ") + why;
        return nullptr;
    };
    if (auto problem = checkAnimation(fileName, size, frames, fps, inputs))
        return fail(*problem);
    auto file = std::make_unique<TemporaryOutput>(fileName.toStdString(), inputs);
    if (file->fd() < 0)
        return fail(QString::fromStdString(file->error()));
    const AnimationFormat format = *animationFormatOf(fileName);
    if (format == AnimationFormat::Gif)
        return makeGifWriter(fileName, size, fps, reserved, std::move(file), error);
    return makeVideoWriter(fileName, size, fps, format, animationEncoderFor(format, videoEncoderAvailable, nullptr),
                           std::move(file), error);
}

AnimationWriter::AnimationWriter(const QString &fileName, const QSize &size, double fps,
                                 std::unique_ptr<TemporaryOutput> file)
    : m_fileName(fileName), m_size(size), m_fps(fps), m_file(std::move(file))
{
}

AnimationWriter::~AnimationWriter() = default;

QString AnimationWriter::failure(const QString &why) const { return m_fileName + QStringLiteral(": ") + why; }

bool AnimationWriter::fail(QString *error, const QString &why)
{
    if (error != nullptr)
        *error = failure(why);
    m_file->discard();
    return false;
}

int AnimationWriter::writeBytes(const std::uint8_t *bytes, int length)
{
    int done = 0;
    while (done < length) {
        const ssize_t n = write(m_file->fd(), bytes + done, std::size_t(length - done));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            m_writeErrno = errno;
            break;
        }
        done += int(n);
    }
    return done;
}

QString AnimationWriter::writeError() const
{
    if (m_writeErrno == 0)
        return {};
    return QCoreApplication::translate("AnimationExport", "cannot write the animation: %1")
        .arg(QString::fromStdString(describeFileError(m_writeErrno)));
}

bool AnimationWriter::addFrame(const QImage &frame, QString *error)
{
    if (m_file->fd() < 0)
        return fail(error, QCoreApplication::translate("AnimationExport", "the animation is closed"));
    if (frame.size() != m_size)
        return fail(error, QCoreApplication::translate("AnimationExport", "a frame of %1×%2 in an animation of %3×%4")
                               .arg(frame.width())
                               .arg(frame.height())
                               .arg(m_size.width())
                               .arg(m_size.height()));
    const QImage rgb = frame.format() == QImage::Format_RGB32 ? frame : frame.convertToFormat(QImage::Format_RGB32);
    if (auto problem = encode(rgb))
        return fail(error, *problem);
    ++m_written;
    return true;
}

bool AnimationWriter::finish(QString *error)
{
    if (m_file->fd() < 0)
        return fail(error, QCoreApplication::translate("AnimationExport", "the animation is closed"));
    if (auto problem = close())
        return fail(error, *problem);
    if (auto problem = m_file->commit())
        return fail(error, QCoreApplication::translate("AnimationExport", "cannot write the animation: %1").arg(QString::fromStdString(*problem)));
    return true;
}

} // namespace fieldlab
