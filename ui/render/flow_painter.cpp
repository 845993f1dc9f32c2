#include "render/flow_painter.h"

#include "fieldlab/integrator_style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fieldlab {

namespace {

/// v·a/255 on the two channels of v at bits 0–7 and 16–23, rounded (Qt's BYTE_MUL): two channels
/// a multiplication.
inline std::uint32_t twoChannelsTimes(std::uint32_t v, std::uint32_t a)
{
    v = (v & 0x00ff00ffU) * a + 0x00800080U;
    return ((v + ((v >> 8) & 0x00ff00ffU)) >> 8) & 0x00ff00ffU;
}

/// A premultiplied colour at one alpha, and "over" onto one ARGB32-premultiplied pixel:
/// dst = src + dst·(255 − a)/255.
class Ink {
public:
    Ink(const QColor &c, int alpha) : m_inverse(255 - std::uint32_t(alpha))
    {
        const std::uint32_t opaque = 0xff000000U | std::uint32_t(c.rgb() & 0x00ffffffU);
        const std::uint32_t a = std::uint32_t(alpha);
        m_src = twoChannelsTimes(opaque, a) | (twoChannelsTimes(opaque >> 8, a) << 8);
    }
    void over(std::uint32_t &dst) const
    {
        dst = m_src + (twoChannelsTimes(dst, m_inverse) | (twoChannelsTimes(dst >> 8, m_inverse) << 8));
    }

private:
    std::uint32_t m_src = 0, m_inverse = 0;
};

/// floor(v) for the pixel coordinates of a plot (|v| < 2²⁰), without the library call.
inline int floorPixel(double v) { return int(v + 1048576.0) - 1048576; }

/// The world → image-pixel map: affine on linear axes (two multiply-adds a point), the view's own
/// mapping on a log axis.
struct PixelMap {
    const ViewTransform &view;
    bool linear;
    double ax, bx, ay, by, left, top;

    PixelMap(const ViewTransform &v, const QPoint &origin)
        : view(v), linear(!v.view().logScale[0] && !v.view().logScale[1]), ax(0), bx(0), ay(0), by(0),
          left(origin.x()), top(origin.y())
    {
        if (linear) {
            const QPointF o = v.toPixel(0, 0), one = v.toPixel(1, 1);
            ax = one.x() - o.x();
            bx = o.x() - left;
            ay = one.y() - o.y();
            by = o.y() - top;
        }
    }
    bool map(double x, double y, double &px, double &py) const
    {
        if (linear) {
            px = ax * x + bx;
            py = ay * y + by;
            return true;
        }
        if (!view.drawable(x, y))
            return false;
        const QPointF p = view.toPixel(x, y);
        px = p.x() - left;
        py = p.y() - top;
        return true;
    }
};

} // namespace

int flowTrailAlpha(int j) { return 230 * (kFlowTrail - 1 - j) / (kFlowTrail - 1); }

QColor flowColor(const std::string &method) { return QColor(QString::fromStdString(methodColor(method))); }

void drawFlows(QImage &image, const QPoint &origin, const ViewTransform &view,
               const std::vector<const TracerFlow *> &flows, int dot)
{
    if (image.isNull() || image.format() != QImage::Format_ARGB32_Premultiplied)
        return;
    const int w = image.width(), h = image.height();
    auto *bits = reinterpret_cast<std::uint32_t *>(image.bits());
    const qsizetype stride = image.bytesPerLine() / 4;
    const PixelMap map(view, origin);
    const auto plot = [&](int x, int y, const Ink &ink) {
        if (x >= 0 && y >= 0 && x < w && y < h)
            ink.over(bits[qsizetype(y) * stride + x]);
    };
    // A segment longer than the plot's diagonal is no trail (a tracer cannot cross the view in a
    // step and stay): not drawn, and the loop below stays bounded.
    const double longest = std::hypot(double(w), double(h));
    for (const TracerFlow *flow : flows) {
        const QColor colour = flowColor(flow->setup().method);
        std::vector<Ink> inks;
        for (int j = 0; j < kFlowTrail; ++j)
            inks.emplace_back(colour, flowTrailAlpha(j));
        const Ink head(colour, 255);
        for (int i = 0; i < flow->count(); ++i) {
            const int length = flow->trailLength(i);
            std::array<float, 2> a = flow->trailPoint(i, 0);
            double ax = 0, ay = 0;
            // Far off the image (a flow seeded beyond the plot): nothing of it is drawn, and the
            // pixel arithmetic below stays in range.
            if (!map.map(a[0], a[1], ax, ay) || !(std::abs(ax) < 1e6 && std::abs(ay) < 1e6))
                continue;
            for (int j = 1; j < length; ++j) {
                const std::array<float, 2> b = flow->trailPoint(i, j);
                double bx = 0, by = 0;
                if (!map.map(b[0], b[1], bx, by))
                    break;
                const double dx = bx - ax, dy = by - ay;
                const double n = std::ceil(std::max(std::abs(dx), std::abs(dy)));
                if (!(n <= longest))
                    break;
                // From a (exclusive: the newer segment drew it) to b, one pixel per unit of the longer
                // side, stepped by increments (no division a pixel).
                const Ink &ink = inks[std::size_t(j - 1)];
                const double sx = dx / n, sy = dy / n;
                double px = ax, py = ay;
                for (int s = int(n); s > 0; --s) {
                    px += sx;
                    py += sy;
                    plot(floorPixel(px), floorPixel(py), ink);
                }
                ax = bx;
                ay = by;
            }
            double hx = 0, hy = 0;
            map.map(a[0], a[1], hx, hy);
            const int x0 = floorPixel(hx) - dot / 2, y0 = floorPixel(hy) - dot / 2;
            for (int y = y0; y < y0 + dot; ++y)
                for (int x = x0; x < x0 + dot; ++x)
                    plot(x, y, head);
        }
    }
}

void paintFlows(QPainter &painter, const ViewTransform &view, const std::vector<const TracerFlow *> &flows,
                double scale)
{
    if (flows.empty())
        return;
    // Whole pixels: an image drawn at a fractional position would be resampled, its dots blurred.
    const QRectF plot = view.plot();
    const QPoint origin(int(std::floor(plot.left())), int(std::floor(plot.top())));
    const QSize size(std::max(1, int(std::ceil(plot.right())) - origin.x()),
                     std::max(1, int(std::ceil(plot.bottom())) - origin.y()));
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    drawFlows(image, origin, view, flows, std::max(2, int(std::lround(2 * scale))));
    painter.drawImage(origin, image);
}

} // namespace fieldlab
