#pragma once
// Animation files read back by the libraries that wrote them (giflib's DGifSlurp; libavformat and
// libavcodec, then swscale to RGB32), for the suites of render --animate and Export Animation.

#include <QImage>
#include <QString>
#include <QtGlobal>

#include <gif_lib.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace fieldlab::testing {

/// What an animation file holds, as its own library reads it.
struct ReadBack {
    int frames = 0;
    double seconds = 0;          ///< the frames' delays (GIF) or last pts + one frame (video)
    double containerSeconds = 0; ///< the container's own duration (video)
    bool loops = false;          ///< GIF: Netscape's loop extension
    QImage first, last;
    std::vector<std::vector<QRgb>> palettes; ///< GIF: each frame's colour map
    std::int64_t pixels = 0;                 ///< GIF: the pixels its images store
};

inline ReadBack readGif(const QString &path)
{
    ReadBack back;
    int code = 0;
    GifFileType *gif = DGifOpenFileName(path.toLocal8Bit().constData(), &code);
    if (gif == nullptr || DGifSlurp(gif) != GIF_OK) {
        qWarning("giflib cannot read %s", qPrintable(path));
        return back;
    }
    back.frames = gif->ImageCount;
    int centiseconds = 0;
    QImage screen(gif->SWidth, gif->SHeight, QImage::Format_RGB32);
    screen.fill(Qt::black);
    for (int i = 0; i < gif->ImageCount; ++i) {
        const SavedImage &image = gif->SavedImages[i];
        GraphicsControlBlock control{};
        if (DGifSavedExtensionToGCB(gif, i, &control) == GIF_OK)
            centiseconds += control.DelayTime;
        for (int e = 0; e < image.ExtensionBlockCount; ++e) {
            const ExtensionBlock &block = image.ExtensionBlocks[e];
            if (block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
                std::string(reinterpret_cast<const char *>(block.Bytes), 11) == "NETSCAPE2.0")
                back.loops = true;
        }
        const ColorMapObject *map = image.ImageDesc.ColorMap != nullptr ? image.ImageDesc.ColorMap : gif->SColorMap;
        std::vector<QRgb> palette;
        for (int c = 0; map != nullptr && c < map->ColorCount; ++c)
            palette.push_back(qRgb(map->Colors[c].Red, map->Colors[c].Green, map->Colors[c].Blue));
        back.palettes.push_back(palette);
        // Each image covers its rectangle of the screen; the rest stays from the frames before.
        const GifImageDesc &desc = image.ImageDesc;
        for (int y = 0; y < desc.Height; ++y)
            for (int x = 0; x < desc.Width; ++x)
                screen.setPixel(desc.Left + x, desc.Top + y, palette.at(image.RasterBits[y * desc.Width + x]));
        back.pixels += std::int64_t(desc.Width) * desc.Height;
        if (i == 0)
            back.first = screen.copy();
        back.last = screen.copy();
    }
    back.seconds = centiseconds / 100.0;
    DGifCloseFile(gif, &code);
    return back;
}

inline QImage toImage(const AVFrame *frame)
{
    QImage image(frame->width, frame->height, QImage::Format_RGB32);
    SwsContext *scale = sws_getContext(frame->width, frame->height, AVPixelFormat(frame->format), frame->width, frame->height,
                                       AV_PIX_FMT_BGRA, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
    uint8_t *target[1] = {image.bits()};
    const int stride[1] = {int(image.bytesPerLine())};
    sws_scale(scale, frame->data, frame->linesize, 0, frame->height, target, stride);
    sws_freeContext(scale);
    return image;
}

inline ReadBack readVideo(const QString &path)
{
    ReadBack back;
    AVFormatContext *format = nullptr;
    if (avformat_open_input(&format, path.toLocal8Bit().constData(), nullptr, nullptr) < 0 ||
        avformat_find_stream_info(format, nullptr) < 0) {
        qWarning("libavformat cannot read %s", qPrintable(path));
        return back;
    }
    const AVCodec *codec = nullptr;
    const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (stream < 0 || codec == nullptr) {
        avformat_close_input(&format);
        return back;
    }
    const AVRational base = format->streams[stream]->time_base;
    const AVRational rate = format->streams[stream]->avg_frame_rate;
    AVCodecContext *decoder = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(decoder, format->streams[stream]->codecpar);
    avcodec_open2(decoder, codec, nullptr);
    AVPacket *packet = av_packet_alloc();
    AVFrame *frame = av_frame_alloc();
    std::int64_t lastPts = 0;
    auto receive = [&] {
        while (avcodec_receive_frame(decoder, frame) >= 0) {
            const QImage image = toImage(frame);
            if (back.frames == 0)
                back.first = image;
            back.last = image;
            ++back.frames;
        }
    };
    while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == stream) {
            lastPts = std::max(lastPts, packet->pts);
            avcodec_send_packet(decoder, packet);
            receive();
        }
        av_packet_unref(packet);
    }
    avcodec_send_packet(decoder, nullptr);
    receive();
    back.seconds = double(lastPts) * av_q2d(base) + (rate.num > 0 ? 1.0 / av_q2d(rate) : 0.0);
    back.containerSeconds = double(format->duration) / AV_TIME_BASE;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
    return back;
}

} // namespace fieldlab::testing
