#pragma once
// World coordinates of the drawn state components ↔ pixels of the plot area.

#include "fieldlab/scene.h"

#include <QPointF>
#include <QRectF>

namespace fieldlab {

/// Maps the view's ranges (linear or logarithmic per axis) onto a pixel rectangle, y upward.
class ViewTransform {
public:
    ViewTransform(const ViewDef &view, const QRectF &plot);

    QPointF toPixel(double wx, double wy) const;
    QPointF toWorld(const QPointF &pixel) const;
    /// Whether a world point can be drawn (finite, and positive on a log axis).
    bool drawable(double wx, double wy) const;

    const QRectF &plot() const { return m_plot; }
    const ViewDef &view() const { return m_view; }
    /// World units per pixel on the horizontal axis (linear axes).
    double worldPerPixelX() const;
    double worldPerPixelY() const;

private:
    double axisToUnit(int axis, double w) const;
    double unitToAxis(int axis, double u) const;

    ViewDef m_view;
    QRectF m_plot;
};

} // namespace fieldlab
