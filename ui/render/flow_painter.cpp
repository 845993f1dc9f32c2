#include "render/flow_painter.h"

#include "fieldlab/integrator_style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fieldlab {

namespace {

/// A premultiplied colour at each trail alpha, and "over" onto one pixel.
class Ink {
public:
    Ink(const QColor &c, int alpha)
        : m_a(std::uint32_t(alpha)), m_inverse(255 - std::uint32_t(alpha))
    {
        m_r = std::uint32_t(c.red()) * m_a / 255;
        m_g = std::uint32_t(c.green()) * m_a / 255;
        m_b = std::uint32_t(c.blue()) * m_a / 255;
    }
    void over(std::uint32_t &dst) const
    {
        const auto channel = [&](int shift, std::uint32_t src) {
            return (src + (((dst >> shift) & 0xff) * m_inverse + 127) / 255) << shift;
        };
        dst = channel(24, m_a) | channel(16, m_r) | channel(8, m_g) | channel(0, m_b);
    }

private:
    std::uint32_t m_a, m_inverse, m_r = 0, m_g = 0, m_b = 0;
};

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
            if (!map.map(a[0], a[1], ax, ay))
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
                // From a (exclusive: the newer segment drew it) to b, one pixel per unit of the longer side.
                for (int s = 1; s <= int(n); ++s) {
                    const double u = double(s) / n;
                    plot(int(std::floor(ax + u * dx)), int(std::floor(ay + u * dy)), inks[std::size_t(j - 1)]);
                }
                ax = bx;
                ay = by;
            }
            double hx = 0, hy = 0;
            map.map(a[0], a[1], hx, hy);
            const int x0 = int(std::floor(hx)) - dot / 2, y0 = int(std::floor(hy)) - dot / 2;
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
