#include "render/stroke_list.h"

#include "render/paint_threads.h"

#include <QImage>
#include <QTransform>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>

namespace fieldlab {

namespace {

/// The points' bounding rectangle; one that reaches everywhere when a point is not finite (such a
/// stroke is never left out of a band).
QRectF boundsOf(const QPointF *points, qsizetype count)
{
    double left = std::numeric_limits<double>::infinity(), right = -left, top = left, bottom = -left;
    for (qsizetype i = 0; i < count; ++i) {
        const double x = points[i].x(), y = points[i].y();
        if (!std::isfinite(x) || !std::isfinite(y)) {
            constexpr double far = 1e300;
            return QRectF(QPointF(-far, -far), QPointF(far, far));
        }
        left = std::min(left, x);
        right = std::max(right, x);
        top = std::min(top, y);
        bottom = std::max(bottom, y);
    }
    return count == 0 ? QRectF() : QRectF(QPointF(left, top), QPointF(right, bottom));
}

/// Whether two rectangles agree to a millionth of a pixel (a clip read back through the transform
/// it was set under).
bool sameRect(const QRectF &a, const QRectF &b)
{
    const double tolerance = 1e-6;
    return std::abs(a.left() - b.left()) <= tolerance && std::abs(a.top() - b.top()) <= tolerance &&
           std::abs(a.right() - b.right()) <= tolerance && std::abs(a.bottom() - b.bottom()) <= tolerance;
}

/// Whether QPainter paints on images of this format (the bands are images of the same format).
bool paintable(QImage::Format format)
{
    return format != QImage::Format_Invalid && format != QImage::Format_Mono && format != QImage::Format_MonoLSB &&
           format != QImage::Format_Indexed8;
}

/// How far a pen's width reaches across the image's rows, in device pixels: a cosmetic pen's width
/// is in them (0 draws 1 px); another's is stretched vertically by up to `rowStretch` (the transform's
/// largest stretch of a logical length along the rows, hypot(m12, m22)).
double rowReach(const QPen &pen, double rowStretch, double ratio)
{
    return pen.isCosmetic() ? std::max(1.0, pen.widthF()) * std::max(1.0, ratio) : std::max(1.0, pen.widthF() * rowStretch);
}

} // namespace

void StrokeList::setPen(const QPen &pen)
{
    if (m_pen >= 0 && m_pens[std::size_t(m_pen)] == pen)
        return;
    m_pens.push_back(pen);
    // A predefined style's pattern is filled in the pen's shared data on its first reading: read
    // here, on one thread, before the bands' painters read it at once.
    (void)m_pens.back().dashPattern();
    m_pen = int(m_pens.size()) - 1;
}

void StrokeList::setBrush(const QBrush &brush)
{
    if (m_brush >= 0 && m_brushes[std::size_t(m_brush)] == brush)
        return;
    m_brushes.push_back(brush);
    m_brush = int(m_brushes.size()) - 1;
}

void StrokeList::add(Kind kind, qsizetype first, qsizetype count, const QRectF &bounds)
{
    m_items.push_back(Item{kind, m_pen, m_brush, first, count, bounds});
}

void StrokeList::drawPolyline(const QPointF *points, qsizetype count)
{
    if (count <= 0)
        return;
    const qsizetype first = qsizetype(m_points.size());
    m_points.insert(m_points.end(), points, points + count);
    add(Kind::Polyline, first, count, boundsOf(points, count));
}

void StrokeList::drawLine(const QPointF &a, const QPointF &b)
{
    const qsizetype first = qsizetype(m_points.size());
    m_points.push_back(a);
    m_points.push_back(b);
    add(Kind::Line, first, 2, boundsOf(m_points.data() + first, 2));
}

void StrokeList::drawEllipse(const QPointF &centre, double rx, double ry)
{
    const qsizetype first = qsizetype(m_points.size());
    m_points.push_back(centre);
    m_points.push_back(QPointF(rx, ry));
    const QPointF corners[2] = {centre - QPointF(std::abs(rx), std::abs(ry)), centre + QPointF(std::abs(rx), std::abs(ry))};
    add(Kind::Ellipse, first, 2, boundsOf(corners, 2));
}

void StrokeList::replay(QPainter &p, const Reach *reach, double top, double bottom) const
{
    int pen = -2, brush = -2;
    const QPointF *points = m_points.data();
    for (std::size_t i = 0; i < m_items.size(); ++i) {
        if (reach != nullptr && (reach[i].bottom < top || reach[i].top >= bottom))
            continue;
        const Item &item = m_items[i];
        if (item.pen != pen) {
            p.setPen(item.pen >= 0 ? m_pens[std::size_t(item.pen)] : QPen());
            pen = item.pen;
        }
        if (item.brush != brush) {
            p.setBrush(item.brush >= 0 ? m_brushes[std::size_t(item.brush)] : QBrush());
            brush = item.brush;
        }
        const QPointF *at = points + item.first;
        switch (item.kind) {
        case Kind::Polyline:
            p.drawPolyline(at, int(item.count));
            break;
        case Kind::Line:
            p.drawLine(at[0], at[1]);
            break;
        case Kind::Ellipse:
            p.drawEllipse(at[0], at[1].x(), at[1].y());
            break;
        }
    }
}

bool StrokeList::plan(const QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists,
                      std::vector<std::vector<Reach>> &reaches)
{
    const QPaintDevice *device = painter.device();
    const QImage *image = device != nullptr && device->devType() == QInternal::Image ? static_cast<const QImage *>(device) : nullptr;
    if (image == nullptr || !paintable(image->format()) || image->height() <= kBandRows ||
        image->sizeInBytes() > qsizetype(kKeptScratchBytes))
        return false;
    // Painter state the bands repeat: the transform it maps with (its world transform where
    // enabled, the view's, the image's ratio; an affine one), hints, composition mode, opacity,
    // and the clip rectangle given. Under anything else the lists are painted on the painter.
    const QTransform toDevice = painter.deviceTransform();
    if (toDevice.type() == QTransform::TxProject ||
        painter.backgroundMode() != Qt::TransparentMode || painter.brushOrigin() != QPointF() ||
        painter.hasClipping() != !clip.isEmpty() || (!clip.isEmpty() && !sameRect(painter.clipBoundingRect(), clip)))
        return false;
    const double scale = std::sqrt(std::abs(toDevice.determinant())), ratio = image->devicePixelRatio();
    const double rowStretch = std::hypot(toDevice.m12(), toDevice.m22());
    const int bands = (image->height() + kBandRows - 1) / kBandRows;
    double work = 0, repeated = 0; // in a thin line's points and pixels
    reaches.resize(lists.size());
    for (std::size_t l = 0; l < lists.size(); ++l) {
        const StrokeList &list = lists[l];
        reaches[l].resize(list.m_items.size());
        for (std::size_t i = 0; i < list.m_items.size(); ++i) {
            const Item &item = list.m_items[i];
            const QPen pen = item.pen >= 0 ? list.m_pens[std::size_t(item.pen)] : QPen();
            // Generous: a miter or square cap reaches past half the width; a band given a stroke
            // it does not touch only clips it away.
            const double pad = 2 * rowReach(pen, rowStretch, ratio) * std::max(1.0, pen.miterLimit()) + 2;
            const QRectF b = toDevice.mapRect(item.bounds);
            const Reach reach{b.top() - pad, b.bottom() + pad};
            reaches[l][i] = reach;
            // QPainter draws a line of at most one device pixel as it goes: it costs each band
            // only its own pixels. A wider stroke or a disc is outlined first, again in every band
            // it reaches.
            const bool thin = item.kind != Kind::Ellipse && pen.style() != Qt::NoPen &&
                              (pen.isCosmetic() ? pen.widthF() <= 1 : pen.widthF() * scale <= 1);
            // A line's pixels: about the width and height it spans (a stroke that leaves the
            // image is clipped to it).
            const double pixels = std::min(b.width(), double(image->width())) + std::min(b.height(), double(image->height()));
            const double cost = item.kind == Kind::Ellipse ? kOutlinedDiscCost
                                : thin                     ? double(item.count) + pixels
                                                           : kOutlinedPointCost * double(item.count) + pixels;
            work += cost;
            if (!thin && std::isfinite(reach.top) && std::isfinite(reach.bottom)) {
                const double first = std::clamp(std::floor(reach.top / kBandRows), 0.0, double(bands - 1));
                const double last = std::clamp(std::floor(reach.bottom / kBandRows), 0.0, double(bands - 1));
                repeated += cost * std::max(0.0, last - first);
            } else if (!thin) {
                repeated += cost * (bands - 1);
            }
        }
    }
    // Worth it when the work, repeated where bands share a stroke, shared by two threads takes
    // at most kBandedShare of the time one painter takes (the same pixels either way).
    return work >= kBandedWork && (work + repeated) / 2 <= kBandedShare * work;
}

bool StrokeList::paintsInBands(const QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists)
{
    std::vector<std::vector<Reach>> reaches;
    return plan(painter, clip, lists, reaches);
}

void StrokeList::paint(QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists)
{
    std::vector<std::vector<Reach>> reaches;
    if (!plan(painter, clip, lists, reaches)) {
        painter.save();
        for (const StrokeList &list : lists)
            list.replay(painter, nullptr, 0, 0);
        painter.restore();
        return;
    }
    QImage *image = static_cast<QImage *>(painter.device());
    const int rows = image->height();
    const int bands = (rows + kBandRows - 1) / kBandRows;
    const QTransform toDevice = painter.deviceTransform();
    const QPainter::RenderHints hints = painter.renderHints();
    const QPainter::CompositionMode mode = painter.compositionMode();
    const double opacity = painter.opacity();
    // Written through as the painter's engine writes (bits() would detach an image shared since).
    uchar *bits = const_cast<uchar *>(image->constBits());
    const qsizetype stride = image->bytesPerLine();
    const int width = image->width();
    const QImage::Format format = image->format();
    const std::size_t imageBytes = std::size_t(rows) * std::size_t(stride);
    // A band's painter in the state the bands repeat: within device rows (empty: all), then the
    // transform, then the clip given within both.
    auto setUpBand = [&](QPainter &p, const QRect &deviceRows, const QTransform &transform) {
        p.setRenderHints(hints);
        p.setCompositionMode(mode);
        p.setOpacity(opacity);
        if (!deviceRows.isEmpty())
            p.setClipRect(deviceRows);
        p.setWorldTransform(transform);
        if (!clip.isEmpty())
            p.setClipRect(clip, deviceRows.isEmpty() ? Qt::ReplaceClip : Qt::IntersectClip);
    };
    runInParallel(bands, [&](int b) {
        // The band's rows are painted in a copy of the image (this thread's, of which only those
        // rows are copied in and out), the same pixels at the same coordinates as on one painter,
        // clipped kBandMargin rows past the band: a shape clipped at the clip's edge is rasterised
        // differently beside it, which must not fall on a kept row.
        const int top = b * kBandRows, bottom = std::min(rows, top + kBandRows);
        thread_local std::unique_ptr<uchar[]> scratch;
        thread_local std::size_t scratchBytes = 0;
        if (scratchBytes < imageBytes) {
            scratch.reset(new (std::nothrow) uchar[imageBytes]); // uninitialised: only the band's rows are read back
            scratchBytes = scratch ? imageBytes : 0;
        }
        const std::size_t first = std::size_t(top) * std::size_t(stride), count = std::size_t(bottom - top) * std::size_t(stride);
        if (!scratch) {
            // No memory for the copy: the band painted on its own rows, clipped at their edges
            // (a pixel by a clipped end may differ from one painter's; nothing is lost).
            QImage rowsOnly(bits + first, width, bottom - top, stride, format);
            QPainter p(&rowsOnly);
            setUpBand(p, QRect(), toDevice * QTransform::fromTranslate(0, -top));
            for (std::size_t l = 0; l < lists.size(); ++l)
                lists[l].replay(p, reaches[l].data(), top, bottom);
            return;
        }
        std::memcpy(scratch.get() + first, bits + first, count);
        {
            QImage copy(scratch.get(), width, rows, stride, format);
            QPainter p(&copy);
            setUpBand(p, QRect(0, top - kBandMargin, width, bottom - top + 2 * kBandMargin), toDevice);
            for (std::size_t l = 0; l < lists.size(); ++l)
                lists[l].replay(p, reaches[l].data(), top, bottom); // a stroke that reaches only the margin leaves the band's rows as they are
        }
        std::memcpy(bits + first, scratch.get() + first, count);
    });
}

} // namespace fieldlab
