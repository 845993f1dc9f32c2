#pragma once
// World coordinates of the drawn state components ↔ pixels of the plot area.

#include "fieldlab/scene.h"

#include <QPointF>
#include <QRectF>

#include <array>
#include <cmath>
#include <cstddef>

namespace fieldlab {

/// Maps the view's ranges (linear or logarithmic per axis) onto a pixel rectangle, y upward.
/// Every pixel of a scene's picture (curves, arrows, seeds, the mouse, zoom and pan) is mapped by
/// the one ofScene() gives, so that what is drawn and what is clicked agree.
class ViewTransform {
public:
    /// equal: the view's ranges grown on the short side (equalScaled) before they are mapped.
    ViewTransform(const ViewDef &view, const QRectF &plot, bool equal = false);
    /// The transform scene is drawn with in plot: at equal scales where equalScales(scene) says so.
    static ViewTransform ofScene(const Scene &scene, const QRectF &plot);
    /// view with the range of its short side grown about its centre so that one unit spans as many
    /// pixels across as up in a plot of that size: the view is the region that must be visible,
    /// and the plot is filled. s = max(Δx/W, Δy/H) units per pixel, then Δx' = sW, Δy' = sH.
    /// Unchanged on a log axis, or for an empty plot.
    static ViewDef equalScaled(const ViewDef &view, const QSizeF &plot);

    /// Inline: the renderer maps every sample of a thousand curves.
    QPointF toPixel(double wx, double wy) const
    {
        return {m_plot.left() + axisToUnit(0, wx) * m_plot.width(), m_plot.bottom() - axisToUnit(1, wy) * m_plot.height()};
    }
    QPointF toWorld(const QPointF &pixel) const;
    /// Whether a world point can be drawn (finite, and positive on a log axis).
    bool drawable(double wx, double wy) const
    {
        if (!std::isfinite(wx) || !std::isfinite(wy))
            return false;
        return !(m_view.logScale[0] && !(wx > 0)) && !(m_view.logScale[1] && !(wy > 0));
    }

    const QRectF &plot() const { return m_plot; }
    /// The ranges drawn: the scene's view, grown on the short side at equal scales.
    const ViewDef &view() const { return m_view; }
    /// World units per pixel on the horizontal axis (linear axes).
    double worldPerPixelX() const;
    double worldPerPixelY() const;

private:
    double axisToUnit(int axis, double w) const
    {
        const auto &range = axis == 0 ? m_view.x : m_view.y;
        if (m_view.logScale[std::size_t(axis)])
            return logAxisToUnit(range, w);
        return (w - range[0]) / (range[1] - range[0]);
    }
    static double logAxisToUnit(const std::array<double, 2> &range, double w);
    double unitToAxis(int axis, double u) const;

    ViewDef m_view;
    QRectF m_plot;
};

} // namespace fieldlab
