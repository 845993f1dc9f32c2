#pragma once
// Animated files of a scene: GIF (giflib) and WebM/MP4 (FFmpeg's libavformat and libavcodec).
// A writer takes RGB32 frames one at a time and writes them to a temporary beside the output
// (TemporaryOutput, output_file.h), renamed over it by finish(): a failed or cancelled export
// never leaves a file or a temporary behind.

#include "fieldlab/output_file.h"

#include <QImage>
#include <QRgb>
#include <QSize>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

enum class AnimationFormat { Gif, WebM, Mp4 };

/// The format of an animation file by its extension (.gif, .webm, .mp4), or nothing.
std::optional<AnimationFormat> animationFormatOf(const QString &fileName);

/// At most this many frames in one animation (5½ minutes at 30 frames per second).
constexpr std::int64_t kMaxAnimationFrames = 10000;
/// At most this many pixels over all frames (frames × width × height): 2,000 frames at 1000×1000,
/// bounded as a picture is by its 16…16384 px sides, so that an export ends in minutes.
constexpr double kMaxAnimationPixels = 2e9;
/// Frames per second: GIF delays are whole centiseconds, and viewers slow delays under 2 cs down.
constexpr double kMaxGifFps = 50;
constexpr double kMaxVideoFps = 120;

/// The encoder a container uses on this machine: WebM VP9 (libvpx-vp9); MP4 H.264 (libx264), else
/// AV1 (libaom-av1, then libsvtav1). `available` says whether FFmpeg has an encoder (by name:
/// videoEncoderAvailable); when none of the container's is, error names them and the formats
/// that can be written instead, and the result is empty. GIF needs no FFmpeg encoder: "giflib".
QString animationEncoderFor(AnimationFormat format, const std::function<bool(const char *)> &available,
                            QString *error);
/// Whether this FFmpeg build has the encoder (avcodec_find_encoder_by_name).
bool videoEncoderAvailable(const char *name);
/// The video encoders FieldLab can use that this FFmpeg build has, in order of preference.
QStringList availableVideoEncoders();

/// Why an animation of `frames` frames at `size` and `fps` cannot be written to fileName, or
/// nothing: an unknown extension, a file checkOutputFile refuses (a folder, a device, one of the
/// inputs), a side outside 16…16384 px (odd sides for video: 4:2:0 chroma needs even ones), fps
/// outside 1…kMaxGifFps (GIF) or kMaxVideoFps, fewer than 2 or more than kMaxAnimationFrames
/// frames, more than kMaxAnimationPixels pixels, or a missing encoder (animationEncoderFor).
std::optional<QString> checkAnimation(const QString &fileName, const QSize &size, std::int64_t frames, double fps,
                                      const std::vector<std::string> &inputs = {});

/// Writes an animation frame by frame. Destroyed before finish(), it removes its temporary.
class AnimationWriter {
public:
    /// A writer for fileName (format by its extension), or null with error set (checkAnimation's
    /// refusals, a temporary that cannot be created, an encoder that does not open). reserved:
    /// the colours a GIF's palettes hold exactly (the methods', the background's, the ink's).
    static std::unique_ptr<AnimationWriter> open(const QString &fileName, const QSize &size, std::int64_t frames,
                                                 double fps, const std::vector<QRgb> &reserved,
                                                 const std::vector<std::string> &inputs, QString *error);
    virtual ~AnimationWriter();
    AnimationWriter(const AnimationWriter &) = delete;
    AnimationWriter &operator=(const AnimationWriter &) = delete;

    /// Encodes the next frame (converted to RGB32 and checked to be of the writer's size).
    bool addFrame(const QImage &frame, QString *error);
    /// Flushes the encoder, closes the file and renames it over the output. False with error set
    /// (the temporary removed) on failure.
    bool finish(QString *error);
    const QString &fileName() const { return m_fileName; }
    /// The encoder in use ("giflib", "libvpx-vp9", "libx264", …).
    virtual QString encoder() const = 0;

protected:
    AnimationWriter(const QString &fileName, const QSize &size, double fps, std::unique_ptr<TemporaryOutput> file);
    virtual std::optional<QString> encode(const QImage &rgb32) = 0;
    virtual std::optional<QString> close() = 0;
    /// "FILE: why", for the errors the writers return.
    QString failure(const QString &why) const;
    /// Writes bytes to the temporary (retrying short writes): the count written, less after a
    /// write error, whose errno writeError() then says in words.
    int writeBytes(const std::uint8_t *bytes, int length);
    /// "cannot write the animation: no space left on the device" after a failed write, else empty.
    QString writeError() const;

    QString m_fileName;
    QSize m_size;
    double m_fps;
    std::int64_t m_written = 0;
    std::unique_ptr<TemporaryOutput> m_file;

private:
    /// Sets error to failure(why), removes the temporary and returns false.
    bool fail(QString *error, const QString &why);
    int m_writeErrno = 0;
};

/// The GIF writer (gif_writer.cpp): each frame with its own 256-colour palette, the reserved
/// colours first and exact, the rest by median cut of the frame's other colours, no dithering;
/// frame k's delay is round(100(k + 1)/fps) − round(100k/fps) cs, so the file lasts frames/fps
/// to the centisecond; it loops forever.
std::unique_ptr<AnimationWriter> makeGifWriter(const QString &fileName, const QSize &size, double fps,
                                               const std::vector<QRgb> &reserved,
                                               std::unique_ptr<TemporaryOutput> file, QString *error);
/// The WebM/MP4 writer (video_writer.cpp): RGB32 → YUV 4:2:0 (swscale, BT.601), time base 1/fps.
std::unique_ptr<AnimationWriter> makeVideoWriter(const QString &fileName, const QSize &size, double fps,
                                                 AnimationFormat format, const QString &encoder,
                                                 std::unique_ptr<TemporaryOutput> file, QString *error);

/// The 256-colour palette of a frame: reserved first (those of them the frame need not hold too),
/// then the median cut of the frame's other colours (all of them when they fit). Returned with the
/// index of each pixel, row by row.
struct PalettedFrame {
    std::vector<QRgb> palette;
    std::vector<std::uint8_t> indices;
};
PalettedFrame paletteFrame(const QImage &rgb32, const std::vector<QRgb> &reserved);

} // namespace fieldlab
