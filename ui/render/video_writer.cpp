#include "render/animation_writer.h"

#include <QCoreApplication>

#include <cerrno>
#include <cmath>
#include <sys/stat.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace fieldlab {

namespace {

QString avError(int code)
{
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return QString::fromLocal8Bit(text);
}

class VideoWriter : public AnimationWriter {
public:
    VideoWriter(const QString &fileName, const QSize &size, double fps, const QString &encoder,
                std::unique_ptr<TemporaryOutput> file)
        : AnimationWriter(fileName, size, fps, std::move(file)), m_encoder(encoder)
    {
    }
    ~VideoWriter() override { release(); }

    QString encoder() const override { return m_encoder; }

    std::optional<QString> start(AnimationFormat format)
    {
        // FFmpeg's own notes go to stderr, where the CLI's progress is: errors only.
        av_log_set_level(AV_LOG_ERROR);
        const char *container = format == AnimationFormat::WebM ? "webm" : "mp4";
        int code = avformat_alloc_output_context2(&m_format, nullptr, container, nullptr);
        if (code < 0 || m_format == nullptr)
            return QStringLiteral("libavformat (%1): %2").arg(QLatin1String(container), avError(code));
        const QByteArray name = m_encoder.toLatin1();
        const AVCodec *codec = avcodec_find_encoder_by_name(name.constData());
        if (codec == nullptr)
            return QCoreApplication::translate("AnimationExport", "this FFmpeg has no %1 encoder").arg(m_encoder);
        m_stream = avformat_new_stream(m_format, nullptr);
        m_codec = avcodec_alloc_context3(codec);
        if (m_stream == nullptr || m_codec == nullptr)
            return QCoreApplication::translate("AnimationExport", "out of memory for the encoder");
        // A whole number of frames per second: the time base is 1/fps, frame k at pts k.
        const int fps = int(std::lround(m_fps));
        m_codec->width = m_size.width();
        m_codec->height = m_size.height();
        m_codec->time_base = AVRational{1, fps};
        m_codec->framerate = AVRational{fps, 1};
        m_codec->pix_fmt = AV_PIX_FMT_YUV420P;
        m_codec->gop_size = 2 * fps;
        // BT.601 in the limited range: what swscale converts to by default, said in the file so
        // that players convert back the same way.
        m_codec->colorspace = AVCOL_SPC_SMPTE170M;
        m_codec->color_range = AVCOL_RANGE_MPEG;
        m_codec->color_primaries = AVCOL_PRI_SMPTE170M;
        m_codec->color_trc = AVCOL_TRC_SMPTE170M;
        if ((m_format->oformat->flags & AVFMT_GLOBALHEADER) != 0)
            m_codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        // Constant quality. What is lost is mostly 4:2:0's halved chroma on 2-px coloured curves:
        // crf 12 instead of these gives the same error within 0.05 levels of 255 (test_cli_animation).
        AVDictionary *options = nullptr;
        if (m_encoder == QLatin1String("libvpx-vp9")) {
            m_codec->bit_rate = 0;
            av_dict_set(&options, "crf", "18", 0);
            av_dict_set(&options, "deadline", "good", 0);
            av_dict_set(&options, "cpu-used", "4", 0);
            av_dict_set(&options, "row-mt", "1", 0);
        } else if (m_encoder == QLatin1String("libx264")) {
            av_dict_set(&options, "crf", "16", 0);
            av_dict_set(&options, "preset", "medium", 0);
        } else if (m_encoder == QLatin1String("libaom-av1")) {
            av_dict_set(&options, "crf", "20", 0);
            av_dict_set(&options, "cpu-used", "6", 0);
        } else if (m_encoder == QLatin1String("libsvtav1")) {
            av_dict_set(&options, "crf", "24", 0);
            av_dict_set(&options, "preset", "8", 0);
        }
        code = avcodec_open2(m_codec, codec, &options);
        av_dict_free(&options);
        if (code < 0)
            return QStringLiteral("%1: %2").arg(m_encoder, avError(code));
        if ((code = avcodec_parameters_from_context(m_stream->codecpar, m_codec)) < 0)
            return QStringLiteral("%1: %2").arg(m_encoder, avError(code));
        m_stream->time_base = m_codec->time_base;
        m_stream->avg_frame_rate = m_codec->framerate;
        // The container writes into the temporary's descriptor (seeking back for MP4's index).
        constexpr int kBuffer = 1 << 16;
        auto *buffer = static_cast<unsigned char *>(av_malloc(kBuffer));
        m_io = avio_alloc_context(buffer, kBuffer, 1, this, nullptr, &VideoWriter::writePacket, &VideoWriter::seek);
        if (m_io == nullptr) {
            av_free(buffer);
            return QCoreApplication::translate("AnimationExport", "out of memory for the encoder");
        }
        m_format->pb = m_io;
        m_format->flags |= AVFMT_FLAG_CUSTOM_IO;
        if ((code = avformat_write_header(m_format, nullptr)) < 0)
            return ioOr(QStringLiteral("libavformat: %1").arg(avError(code)));
        m_headerWritten = true;
        m_frame = av_frame_alloc();
        m_packet = av_packet_alloc();
        if (m_frame == nullptr || m_packet == nullptr)
            return QCoreApplication::translate("AnimationExport", "out of memory for the encoder");
        m_frame->format = AV_PIX_FMT_YUV420P;
        m_frame->width = m_size.width();
        m_frame->height = m_size.height();
        if ((code = av_frame_get_buffer(m_frame, 0)) < 0)
            return QStringLiteral("libavutil: %1").arg(avError(code));
        // QImage::Format_RGB32 is 0xffRRGGBB in native order: B, G, R, A bytes on this little-endian machine.
        m_scale = sws_getContext(m_size.width(), m_size.height(), AV_PIX_FMT_BGRA, m_size.width(), m_size.height(),
                                 AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
        if (m_scale == nullptr)
            return QStringLiteral("swscale: cannot convert RGB32 to YUV 4:2:0");
        return std::nullopt;
    }

protected:
    std::optional<QString> encode(const QImage &rgb32) override
    {
        int code = av_frame_make_writable(m_frame);
        if (code < 0)
            return QStringLiteral("libavutil: %1").arg(avError(code));
        const uint8_t *source[1] = {rgb32.constBits()};
        const int stride[1] = {int(rgb32.bytesPerLine())};
        sws_scale(m_scale, source, stride, 0, m_size.height(), m_frame->data, m_frame->linesize);
        m_frame->pts = m_written;
        return send(m_frame);
    }

    std::optional<QString> close() override
    {
        if (auto problem = send(nullptr))
            return problem;
        const int code = av_write_trailer(m_format);
        m_headerWritten = false;
        avio_flush(m_io);
        if (code < 0 || !writeError().isEmpty())
            return ioOr(QStringLiteral("libavformat: %1").arg(avError(code)));
        release();
        return std::nullopt;
    }

private:
    /// Sends a frame (null: the end) and writes every packet the encoder has ready.
    std::optional<QString> send(const AVFrame *frame)
    {
        int code = avcodec_send_frame(m_codec, frame);
        if (code < 0)
            return QStringLiteral("%1: %2").arg(m_encoder, avError(code));
        while ((code = avcodec_receive_packet(m_codec, m_packet)) >= 0) {
            av_packet_rescale_ts(m_packet, m_codec->time_base, m_stream->time_base);
            m_packet->stream_index = m_stream->index;
            code = av_interleaved_write_frame(m_format, m_packet);
            if (code < 0)
                return ioOr(QStringLiteral("libavformat: %1").arg(avError(code)));
        }
        if (code != AVERROR(EAGAIN) && code != AVERROR_EOF)
            return QStringLiteral("%1: %2").arg(m_encoder, avError(code));
        if (!writeError().isEmpty())
            return writeError();
        return std::nullopt;
    }

    /// The write error said in words when there was one, else why.
    QString ioOr(const QString &why) const { return writeError().isEmpty() ? why : writeError(); }

    static int writePacket(void *opaque, uint8_t *bytes, int length)
    {
        auto *self = static_cast<VideoWriter *>(opaque);
        const int done = self->writeBytes(bytes, length);
        return done == length ? done : AVERROR(EIO);
    }

    static int64_t seek(void *opaque, int64_t offset, int whence)
    {
        auto *self = static_cast<VideoWriter *>(opaque);
        if (whence == AVSEEK_SIZE) {
            struct stat info {};
            return fstat(self->m_file->fd(), &info) == 0 ? int64_t(info.st_size) : AVERROR(errno);
        }
        const off_t at = lseek(self->m_file->fd(), off_t(offset), whence & ~AVSEEK_FORCE);
        return at < 0 ? AVERROR(errno) : int64_t(at);
    }

    void release()
    {
        // Unfinished (a failure, a cancel): no trailer, the temporary is removed anyway.
        m_headerWritten = false;
        sws_freeContext(m_scale);
        m_scale = nullptr;
        av_packet_free(&m_packet);
        av_frame_free(&m_frame);
        avcodec_free_context(&m_codec);
        if (m_io != nullptr) {
            av_freep(&m_io->buffer);
            avio_context_free(&m_io);
        }
        if (m_format != nullptr) {
            m_format->pb = nullptr;
            avformat_free_context(m_format);
            m_format = nullptr;
        }
    }

    QString m_encoder;
    AVFormatContext *m_format = nullptr;
    AVStream *m_stream = nullptr;
    AVCodecContext *m_codec = nullptr;
    AVIOContext *m_io = nullptr;
    AVFrame *m_frame = nullptr;
    AVPacket *m_packet = nullptr;
    SwsContext *m_scale = nullptr;
    bool m_headerWritten = false;
};

} // namespace

std::unique_ptr<AnimationWriter> makeVideoWriter(const QString &fileName, const QSize &size, double fps,
                                                 AnimationFormat format, const QString &encoder,
                                                 std::unique_ptr<TemporaryOutput> file, QString *error)
{
    auto writer = std::make_unique<VideoWriter>(fileName, size, fps, encoder, std::move(file));
    if (auto problem = writer->start(format)) {
        if (error != nullptr)
            *error = fileName + QStringLiteral(": ") + *problem;
        return nullptr;
    }
    return writer;
}

} // namespace fieldlab
