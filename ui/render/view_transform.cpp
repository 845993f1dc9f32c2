#include "render/view_transform.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

ViewTransform::ViewTransform(const ViewDef &view, const QRectF &plot, bool equal)
    : m_view(equal ? equalScaled(view, plot.size()) : view), m_plot(plot)
{
}

ViewTransform ViewTransform::ofScene(const Scene &scene, const QRectF &plot)
{
    return ViewTransform(scene.view, plot, equalScales(scene));
}

ViewDef ViewTransform::equalScaled(const ViewDef &view, const QSizeF &plot)
{
    if (view.logScale[0] || view.logScale[1] || !(plot.width() > 0) || !(plot.height() > 0))
        return view;
    const double dx = view.x[1] - view.x[0], dy = view.y[1] - view.y[0];
    const double unit = std::max(dx / plot.width(), dy / plot.height());
    if (!std::isfinite(unit) || !(unit > 0))
        return view;
    ViewDef out = view;
    // Only the short side grows: the long one keeps its ends exactly.
    auto grow = [](std::array<double, 2> &range, double width) {
        const double centre = 0.5 * (range[0] + range[1]);
        if (width > (range[1] - range[0]) * (1 + 1e-12))
            range = {centre - 0.5 * width, centre + 0.5 * width};
    };
    grow(out.x, unit * plot.width());
    grow(out.y, unit * plot.height());
    return out;
}

double ViewTransform::logAxisToUnit(const std::array<double, 2> &range, double w)
{
    return (std::log10(w) - std::log10(range[0])) / (std::log10(range[1]) - std::log10(range[0]));
}

double ViewTransform::unitToAxis(int axis, double u) const
{
    const auto &range = axis == 0 ? m_view.x : m_view.y;
    if (m_view.logScale[std::size_t(axis)])
        return std::pow(10.0, std::log10(range[0]) + u * (std::log10(range[1]) - std::log10(range[0])));
    return range[0] + u * (range[1] - range[0]);
}

QPointF ViewTransform::toWorld(const QPointF &p) const
{
    return {unitToAxis(0, (p.x() - m_plot.left()) / m_plot.width()),
            unitToAxis(1, (m_plot.bottom() - p.y()) / m_plot.height())};
}

double ViewTransform::worldPerPixelX() const { return (m_view.x[1] - m_view.x[0]) / m_plot.width(); }
double ViewTransform::worldPerPixelY() const { return (m_view.y[1] - m_view.y[0]) / m_plot.height(); }

} // namespace fieldlab
