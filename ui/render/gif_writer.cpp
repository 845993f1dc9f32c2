#include "render/animation_writer.h"

#include <QCoreApplication>

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <unistd.h>
#include <unordered_map>

namespace fieldlab {

namespace {

/// One distinct colour of a frame and how many pixels have it.
struct ColorCount {
    QRgb rgb;
    std::uint32_t count;
};

int rgbChannel(QRgb rgb, int c) { return c == 0 ? qRed(rgb) : c == 1 ? qGreen(rgb) : qBlue(rgb); }

/// Heckbert's median cut: `room` boxes over the colours, each split on its widest channel at the
/// pixel-weighted median; each box's colour is its pixel-weighted mean.
std::vector<QRgb> medianCut(std::vector<ColorCount> colors, std::size_t room)
{
    struct Box {
        std::size_t begin, end;
        int widest = 0, range = 0;
        std::uint64_t pixels = 0;
    };
    auto measure = [&](Box &box) {
        std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
        box.pixels = 0;
        for (std::size_t i = box.begin; i < box.end; ++i) {
            for (int c = 0; c < 3; ++c) {
                lo[std::size_t(c)] = std::min(lo[std::size_t(c)], rgbChannel(colors[i].rgb, c));
                hi[std::size_t(c)] = std::max(hi[std::size_t(c)], rgbChannel(colors[i].rgb, c));
            }
            box.pixels += colors[i].count;
        }
        box.range = -1;
        for (int c = 0; c < 3; ++c)
            if (hi[std::size_t(c)] - lo[std::size_t(c)] > box.range) {
                box.range = hi[std::size_t(c)] - lo[std::size_t(c)];
                box.widest = c;
            }
    };
    std::vector<Box> boxes{{0, colors.size()}};
    measure(boxes.front());
    while (boxes.size() < room) {
        // The box to split: the most pixels times its widest range (a big box of one colour stays).
        std::size_t pick = boxes.size();
        double best = 0;
        for (std::size_t b = 0; b < boxes.size(); ++b) {
            const double score = double(boxes[b].pixels) * boxes[b].range;
            if (boxes[b].end - boxes[b].begin > 1 && score > best) {
                best = score;
                pick = b;
            }
        }
        if (pick == boxes.size())
            break;
        Box &box = boxes[pick];
        const int c = box.widest;
        std::sort(colors.begin() + std::ptrdiff_t(box.begin), colors.begin() + std::ptrdiff_t(box.end),
                  [c](const ColorCount &a, const ColorCount &b) { return rgbChannel(a.rgb, c) < rgbChannel(b.rgb, c); });
        std::uint64_t seen = 0;
        std::size_t split = box.begin + 1;
        for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
            seen += colors[i].count;
            split = i + 1;
            if (2 * seen >= box.pixels)
                break;
        }
        Box upper{split, box.end};
        box.end = split;
        measure(box);
        measure(upper);
        boxes.push_back(upper);
    }
    std::vector<QRgb> palette;
    for (const Box &box : boxes) {
        std::array<double, 3> sum{};
        for (std::size_t i = box.begin; i < box.end; ++i)
            for (int c = 0; c < 3; ++c)
                sum[std::size_t(c)] += double(rgbChannel(colors[i].rgb, c)) * colors[i].count;
        const double n = double(box.pixels);
        palette.push_back(qRgb(int(std::lround(sum[0] / n)), int(std::lround(sum[1] / n)), int(std::lround(sum[2] / n))));
    }
    return palette;
}

} // namespace

PalettedFrame paletteFrame(const QImage &rgb32, const std::vector<QRgb> &reserved)
{
    PalettedFrame out;
    std::unordered_map<QRgb, std::uint8_t> index;
    for (QRgb c : reserved) {
        const QRgb opaque = c | 0xff000000u;
        if (out.palette.size() < 255 && index.emplace(opaque, std::uint8_t(out.palette.size())).second)
            out.palette.push_back(opaque);
    }
    std::unordered_map<QRgb, std::uint32_t> histogram;
    for (int y = 0; y < rgb32.height(); ++y) {
        const auto *line = reinterpret_cast<const QRgb *>(rgb32.constScanLine(y));
        for (int x = 0; x < rgb32.width(); ++x) {
            const QRgb c = line[x] | 0xff000000u;
            if (!index.contains(c))
                ++histogram[c];
        }
    }
    std::vector<ColorCount> others;
    others.reserve(histogram.size());
    for (const auto &[rgb, count] : histogram)
        others.push_back({rgb, count});
    const std::size_t room = 256 - out.palette.size();
    std::vector<QRgb> filled;
    if (others.size() <= room) {
        for (const ColorCount &c : others)
            filled.push_back(c.rgb);
    } else {
        filled = medianCut(std::move(others), room);
    }
    for (QRgb c : filled)
        out.palette.push_back(c);
    // Each other colour goes to its nearest entry (reserved ones included), found once per colour.
    auto nearest = [&](QRgb c) {
        std::size_t best = 0;
        int bestDistance = 1 << 30;
        for (std::size_t i = 0; i < out.palette.size(); ++i) {
            const int dr = qRed(c) - qRed(out.palette[i]), dg = qGreen(c) - qGreen(out.palette[i]),
                      db = qBlue(c) - qBlue(out.palette[i]);
            const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
            if (d < bestDistance) {
                bestDistance = d;
                best = i;
            }
        }
        return std::uint8_t(best);
    };
    for (const auto &entry : histogram)
        index.emplace(entry.first, nearest(entry.first));
    out.indices.resize(std::size_t(rgb32.width()) * std::size_t(rgb32.height()));
    std::size_t k = 0;
    for (int y = 0; y < rgb32.height(); ++y) {
        const auto *line = reinterpret_cast<const QRgb *>(rgb32.constScanLine(y));
        for (int x = 0; x < rgb32.width(); ++x)
            out.indices[k++] = index.at(line[x] | 0xff000000u);
    }
    return out;
}

namespace {

class GifWriter : public AnimationWriter {
public:
    GifWriter(const QString &fileName, const QSize &size, double fps, const std::vector<QRgb> &reserved,
              std::unique_ptr<TemporaryOutput> file)
        : AnimationWriter(fileName, size, fps, std::move(file)), m_reserved(reserved)
    {
    }
    ~GifWriter() override
    {
        if (m_gif != nullptr) {
            int code = 0;
            EGifCloseFile(m_gif, &code);
        }
    }

    QString encoder() const override { return QStringLiteral("giflib"); }

    std::optional<QString> start()
    {
        int code = 0;
        m_gif = EGifOpen(this, &GifWriter::output, &code);
        if (m_gif == nullptr)
            return giflibError(code);
        EGifSetGifVersion(m_gif, true);
        if (EGifPutScreenDesc(m_gif, m_size.width(), m_size.height(), 8, 0, nullptr) == GIF_ERROR)
            return giflibError(m_gif->Error);
        // Netscape's application extension: loop count 0, forever.
        static const GifByteType loop[3] = {1, 0, 0};
        if (EGifPutExtensionLeader(m_gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
            EGifPutExtensionBlock(m_gif, 11, "NETSCAPE2.0") == GIF_ERROR || EGifPutExtensionBlock(m_gif, 3, loop) == GIF_ERROR ||
            EGifPutExtensionTrailer(m_gif) == GIF_ERROR)
            return giflibError(m_gif->Error);
        return std::nullopt;
    }

protected:
    std::optional<QString> encode(const QImage &rgb32) override
    {
        // Only the rectangle that changed since the previous frame is stored (the rest stays, as
        // DISPOSE_DO_NOT says): the field's arrows and the legend are written once.
        const QRect changed = changedRect(rgb32);
        m_previous = rgb32;
        const PalettedFrame frame = paletteFrame(rgb32.copy(changed), m_reserved);
        // The delays add up to frames/fps to the centisecond: each is the step of round(100 k/fps).
        const auto k = double(m_written);
        GraphicsControlBlock control{};
        control.DisposalMode = DISPOSE_DO_NOT;
        control.UserInputFlag = false;
        control.DelayTime = int(std::lround(100 * (k + 1) / m_fps) - std::lround(100 * k / m_fps));
        control.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType extension[4];
        const auto length = EGifGCBToExtension(&control, extension);
        if (EGifPutExtension(m_gif, GRAPHICS_EXT_FUNC_CODE, int(length), extension) == GIF_ERROR)
            return giflibError(m_gif->Error);
        std::vector<GifColorType> colors(256, GifColorType{0, 0, 0});
        for (std::size_t i = 0; i < frame.palette.size(); ++i)
            colors[i] = GifColorType{GifByteType(qRed(frame.palette[i])), GifByteType(qGreen(frame.palette[i])),
                                     GifByteType(qBlue(frame.palette[i]))};
        ColorMapObject *map = GifMakeMapObject(256, colors.data());
        if (map == nullptr)
            return QCoreApplication::translate("AnimationExport", "out of memory for a GIF palette");
        const int put = EGifPutImageDesc(m_gif, changed.x(), changed.y(), changed.width(), changed.height(), false, map);
        GifFreeMapObject(map);
        if (put == GIF_ERROR)
            return giflibError(m_gif->Error);
        std::vector<GifPixelType> row(std::size_t(changed.width()));
        for (int y = 0; y < changed.height(); ++y) {
            const auto *begin = frame.indices.data() + std::size_t(y) * row.size();
            std::copy(begin, begin + row.size(), row.begin());
            if (EGifPutLine(m_gif, row.data(), changed.width()) == GIF_ERROR)
                return giflibError(m_gif->Error);
        }
        return std::nullopt;
    }

    std::optional<QString> close() override
    {
        int code = 0;
        GifFileType *gif = m_gif;
        m_gif = nullptr;
        if (EGifCloseFile(gif, &code) == GIF_ERROR)
            return giflibError(code);
        if (!writeError().isEmpty())
            return writeError();
        return std::nullopt;
    }

private:
    /// The bounding box of the pixels that differ from the previous frame: all of the first frame,
    /// one pixel when nothing changed (a GIF image is never empty).
    QRect changedRect(const QImage &rgb32) const
    {
        if (m_previous.isNull())
            return rgb32.rect();
        int left = rgb32.width(), right = -1, top = rgb32.height(), bottom = -1;
        for (int y = 0; y < rgb32.height(); ++y) {
            const auto *now = reinterpret_cast<const QRgb *>(rgb32.constScanLine(y));
            const auto *before = reinterpret_cast<const QRgb *>(m_previous.constScanLine(y));
            int x = 0;
            while (x < rgb32.width() && now[x] == before[x])
                ++x;
            if (x == rgb32.width())
                continue;
            int last = rgb32.width() - 1;
            while (now[last] == before[last])
                --last;
            left = std::min(left, x);
            right = std::max(right, last);
            top = std::min(top, y);
            bottom = y;
        }
        if (right < 0)
            return QRect(0, 0, 1, 1);
        return QRect(QPoint(left, top), QPoint(right, bottom));
    }

    /// giflib's output: the temporary's descriptor (a short count on a write error).
    static int output(GifFileType *gif, const GifByteType *bytes, int length)
    {
        return static_cast<GifWriter *>(gif->UserData)->writeBytes(bytes, length);
    }

    QString giflibError(int code) const
    {
        if (!writeError().isEmpty())
            return writeError();
        const char *text = GifErrorString(code);
        return QStringLiteral("giflib: ") + QString::fromLatin1(text != nullptr ? text : "unknown error");
    }

    std::vector<QRgb> m_reserved;
    QImage m_previous;
    GifFileType *m_gif = nullptr;
};

} // namespace

std::unique_ptr<AnimationWriter> makeGifWriter(const QString &fileName, const QSize &size, double fps,
                                               const std::vector<QRgb> &reserved,
                                               std::unique_ptr<TemporaryOutput> file, QString *error)
{
    auto writer = std::make_unique<GifWriter>(fileName, size, fps, reserved, std::move(file));
    if (auto problem = writer->start()) {
        if (error != nullptr)
            *error = fileName + QStringLiteral(": ") + *problem;
        return nullptr;
    }
    return writer;
}

} // namespace fieldlab
