#pragma once
// Strokes recorded once and painted later: the renderer traces a thousand curves into lists (in
// parallel, a list per run) and paints the lists in order. On a large image mostly of thin strokes
// the painting is split into horizontal bands of the image, painted by several threads at once:
// each band gets every stroke that reaches it, in the recorded order, at the same coordinates, so
// every pixel comes out as on one painter (tests/ui/test_stroke_list.cpp compares them bit for
// bit). The bands are fixed rows of the image, whatever the number of threads.

#include <QBrush>
#include <QPainter>
#include <QPen>
#include <QPointF>
#include <QRectF>

#include <cstdint>
#include <span>
#include <vector>

namespace fieldlab {

class StrokeList {
public:
    /// The pen and brush of the strokes recorded after this call (as QPainter's; before the first
    /// call, QPen() and no brush).
    void setPen(const QPen &pen);
    void setBrush(const QBrush &brush);
    /// As QPainter's: a polyline of count points, a line, an ellipse of radii rx, ry (pixels).
    void drawPolyline(const QPointF *points, qsizetype count);
    void drawLine(const QPointF &a, const QPointF &b);
    void drawEllipse(const QPointF &centre, double rx, double ry);

    /// Paints the lists' strokes in order with the painter's transform, hints, composition mode
    /// and opacity, within clip (logical coordinates: the clip rectangle the painter has, which
    /// each band repeats; an empty one: no clip). In bands when paintsInBands, else on painter.
    static void paint(QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists);
    void paint(QPainter &painter, const QRectF &clip) const { paint(painter, clip, std::span(this, 1)); }
    /// Whether paint paints these lists band by band (kBandRows device rows each, on runInParallel's
    /// threads): on an image of more than one band and at most kKeptScratchBytes (each thread paints
    /// in a copy of it), under a painter whose state the bands repeat (an affine transform, hints,
    /// composition mode, opacity and the clip rectangle given; no other clip, no opaque background,
    /// no brush origin), for at least kBandedWork of work, when two threads would take at most
    /// kBandedShare of one painter's time. A line at most a device pixel wide costs its points and
    /// pixels, in the bands it crosses; a wider stroke's outline, or a disc's, is made again in every
    /// band it reaches (a hundred 2 px curves: not banded; a thousand heads, the grid: banded). The
    /// decision does not depend on the machine, nor do the pixels on it.
    static bool paintsInBands(const QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists);

    /// Device rows of a band: a few strokes cross two, the threads get several each.
    static constexpr int kBandRows = 96;
    /// Rows past a band painted with it and dropped: a shape clipped at the band's edge is
    /// rasterised differently beside the clip (a disc on the edge: up to 3 levels in 255).
    static constexpr int kBandMargin = 16;
    /// Work from which a paint is banded (a thin line's point or pixel is 1): below, a painter per
    /// band costs more than it saves.
    static constexpr double kBandedWork = 8192;
    /// A point of an outlined (wider than a pixel) stroke and an outlined disc, in that unit: rough
    /// ratios of QPainter's times at 1080p (1,000 curves of 316 points: 1 px 32 ms, 2 px in pieces
    /// 0.3 s; a thousand 4.5 px discs 10 ms).
    static constexpr double kOutlinedPointCost = 10;
    static constexpr double kOutlinedDiscCost = 100;
    /// The largest image painted in bands (a 4K canvas): a thread's copy of it is kept between paints.
    static constexpr std::size_t kKeptScratchBytes = std::size_t(3840) * 2160 * 4;
    /// The share of one painter's time below which bands are worth a copy of their rows.
    static constexpr double kBandedShare = 0.8;

private:
    enum class Kind : std::uint8_t { Polyline, Line, Ellipse };
    struct Item {
        Kind kind = Kind::Polyline;
        int pen = -1, brush = -1; ///< indices in m_pens, m_brushes; −1: the painter's
        qsizetype first = 0, count = 0; ///< in m_points (an ellipse: centre, then (rx, ry))
        QRectF bounds; ///< of the points (the ellipse), logical, before the pen's width
    };
    /// Device rows an item's pixels may reach, its pen's width included.
    struct Reach {
        double top = 0, bottom = 0;
    };
    /// Whether to paint in bands (paintsInBands), and the device rows each item reaches.
    static bool plan(const QPainter &painter, const QRectF &clip, std::span<const StrokeList> lists,
                     std::vector<std::vector<Reach>> &reaches);
    /// The items on p in order; with reach, only those that reach rows [top, bottom).
    void replay(QPainter &p, const Reach *reach, double top, double bottom) const;
    void add(Kind kind, qsizetype first, qsizetype count, const QRectF &bounds);

    std::vector<QPen> m_pens;
    std::vector<QBrush> m_brushes;
    std::vector<QPointF> m_points;
    std::vector<Item> m_items;
    int m_pen = -1, m_brush = -1;
};

} // namespace fieldlab
