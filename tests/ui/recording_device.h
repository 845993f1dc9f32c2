#pragma once
// A paint device that draws nothing and remembers every primitive QPainter hands its engine:
// the kind, the pen and brush in force, the points in device coordinates, and the text of text
// items. QPicture cannot be iterated; this can.

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainterPath>
#include <QPolygonF>
#include <QTextItem>
#include <QTransform>

#include <climits>
#include <memory>
#include <vector>

namespace fieldlab::testing {

struct PaintCall {
    enum Kind { Polyline, Polygon, Lines, Path, Ellipse, Rects, Points, Text, Pixmap, Image };
    Kind kind;
    QPen pen;
    QBrush brush;
    QPolygonF points; ///< device coordinates (the painter's transform applied); lines as point pairs
    QString text;     ///< Text: the item's text
    QFont font;       ///< Text: the item's font
};

class RecordingEngine final : public QPaintEngine {
public:
    // Every feature: QPainter passes primitives through unchanged, with the transform in the state.
    RecordingEngine() : QPaintEngine(QPaintEngine::AllFeatures) {}

    std::vector<PaintCall> calls;

    bool begin(QPaintDevice *) override { return true; }
    bool end() override { return true; }
    Type type() const override { return QPaintEngine::User; }

    void updateState(const QPaintEngineState &state) override
    {
        const QPaintEngine::DirtyFlags flags = state.state();
        if (flags & DirtyPen)
            m_pen = state.pen();
        if (flags & DirtyBrush)
            m_brush = state.brush();
        if (flags & DirtyTransform)
            m_transform = state.transform();
    }

    void drawPolygon(const QPointF *points, int count, PolygonDrawMode mode) override
    {
        record(mode == PolylineMode ? PaintCall::Polyline : PaintCall::Polygon, QPolygonF(QList<QPointF>(points, points + count)));
    }
    void drawPolygon(const QPoint *points, int count, PolygonDrawMode mode) override
    {
        QPolygonF p;
        for (int i = 0; i < count; ++i)
            p << QPointF(points[i]);
        record(mode == PolylineMode ? PaintCall::Polyline : PaintCall::Polygon, p);
    }
    void drawLines(const QLineF *lines, int count) override
    {
        QPolygonF p;
        for (int i = 0; i < count; ++i)
            p << lines[i].p1() << lines[i].p2();
        record(PaintCall::Lines, p);
    }
    void drawLines(const QLine *lines, int count) override
    {
        QPolygonF p;
        for (int i = 0; i < count; ++i)
            p << QPointF(lines[i].p1()) << QPointF(lines[i].p2());
        record(PaintCall::Lines, p);
    }
    void drawPath(const QPainterPath &path) override
    {
        QPolygonF p;
        for (int i = 0; i < path.elementCount(); ++i)
            p << QPointF(path.elementAt(i));
        record(PaintCall::Path, p);
    }
    void drawEllipse(const QRectF &r) override { record(PaintCall::Ellipse, QPolygonF(r)); }
    void drawEllipse(const QRect &r) override { record(PaintCall::Ellipse, QPolygonF(QRectF(r))); }
    void drawRects(const QRectF *rects, int count) override
    {
        for (int i = 0; i < count; ++i)
            record(PaintCall::Rects, QPolygonF(rects[i]));
    }
    void drawRects(const QRect *rects, int count) override
    {
        for (int i = 0; i < count; ++i)
            record(PaintCall::Rects, QPolygonF(QRectF(rects[i])));
    }
    void drawPoints(const QPointF *points, int count) override
    {
        record(PaintCall::Points, QPolygonF(QList<QPointF>(points, points + count)));
    }
    void drawPoints(const QPoint *points, int count) override
    {
        QPolygonF p;
        for (int i = 0; i < count; ++i)
            p << QPointF(points[i]);
        record(PaintCall::Points, p);
    }
    void drawTextItem(const QPointF &p, const QTextItem &item) override
    {
        record(PaintCall::Text, QPolygonF(QList<QPointF>{p}), item.text(), item.font());
    }
    void drawPixmap(const QRectF &r, const QPixmap &, const QRectF &) override { record(PaintCall::Pixmap, QPolygonF(r)); }
    void drawTiledPixmap(const QRectF &r, const QPixmap &, const QPointF &) override { record(PaintCall::Pixmap, QPolygonF(r)); }
    void drawImage(const QRectF &r, const QImage &, const QRectF &, Qt::ImageConversionFlags) override
    {
        record(PaintCall::Image, QPolygonF(r));
    }

private:
    void record(PaintCall::Kind kind, const QPolygonF &points, const QString &text = {}, const QFont &font = {})
    {
        calls.push_back({kind, m_pen, m_brush, m_transform.map(points), text, font});
    }

    QPen m_pen;
    QBrush m_brush;
    QTransform m_transform;
};

class RecordingDevice final : public QPaintDevice {
public:
    explicit RecordingDevice(QSize size) : m_size(size), m_engine(std::make_unique<RecordingEngine>()) {}
    ~RecordingDevice() override = default;

    QPaintEngine *paintEngine() const override { return m_engine.get(); }
    const std::vector<PaintCall> &calls() const { return m_engine->calls; }

protected:
    int metric(PaintDeviceMetric metric) const override
    {
        switch (metric) {
        case PdmWidth: return m_size.width();
        case PdmHeight: return m_size.height();
        case PdmWidthMM: return int(m_size.width() * 25.4 / 96);
        case PdmHeightMM: return int(m_size.height() * 25.4 / 96);
        case PdmNumColors: return INT_MAX;
        case PdmDepth: return 32;
        case PdmDpiX:
        case PdmDpiY:
        case PdmPhysicalDpiX:
        case PdmPhysicalDpiY: return 96;
        case PdmDevicePixelRatio: return 1;
        case PdmDevicePixelRatioScaled: return int(devicePixelRatioFScale());
        }
        return 0;
    }

private:
    QSize m_size;
    std::unique_ptr<RecordingEngine> m_engine;
};

} // namespace fieldlab::testing
