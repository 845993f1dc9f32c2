#include "render/cost_plot.h"

#include "render/axis_ticks.h"
#include "render/scene_export.h"
#include "render/view_transform.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QPolygonF>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

// Sizes in pixels of the picture: at 1200×800 as large as the window's plot at 11–14 pt.
constexpr double kFontPixels = 15, kTitlePixels = 19;
constexpr double kLineWidth = 2.5, kMarkerRadius = 3.5, kRingRadius = 9, kRingWidth = 3;
constexpr double kOutlierSize = 12, kFitWidth = 11;
constexpr int kFitAlpha = 70;
constexpr double kTickLength = 6, kSampleLength = 36, kLegendGap = 14, kLegendPadding = 10;
constexpr double kInf = std::numeric_limits<double>::infinity();

const QColor kInk(40, 40, 40);
const QColor kGrid(0, 0, 0, 40);

QFont pixelFont(double pixels, bool bold = false)
{
    QFont font;
    font.setPixelSize(int(std::round(pixels)));
    font.setBold(bold);
    return font;
}

/// [lo, hi] widened to whole decades, at least one; 10⁰…10¹ when there is no value (lo > hi).
std::array<double, 2> decades(double lo, double hi)
{
    if (!(lo <= hi))
        return {1.0, 10.0};
    const double from = std::floor(std::log10(lo) + 1e-9), to = std::ceil(std::log10(hi) - 1e-9);
    return {std::pow(10.0, from), std::pow(10.0, std::max(to, from + 1))};
}

} // namespace

QStringList uniqueNames(const std::vector<std::string> &methods)
{
    QStringList names;
    for (std::size_t i = 0; i < methods.size(); ++i) {
        const int same = int(std::count(methods.begin(), methods.begin() + std::ptrdiff_t(i) + 1, methods[i]));
        names << QString::fromStdString(methods[i]) + (same > 1 ? QStringLiteral(" #%1").arg(same) : QString());
    }
    return names;
}

QString fitLabel(const QString &name, const OrderFit &fit)
{
    if (!fit.asymptotic)
        return QCoreApplication::translate("CostPlot", "%1: no asymptotic range in this sweep").arg(name);
    const QString order = QString::number(fit.order, 'f', 2);
    if (fit.nominalOrder <= 0)
        return QCoreApplication::translate("CostPlot", "%1: %2").arg(name, order);
    return QCoreApplication::translate("CostPlot", "%1: %2 (order %3)").arg(name, order).arg(fit.nominalOrder);
}

std::vector<CostCurve> costCurves(const WorkPrecisionResult &result, const std::vector<CurveStyle> &styles)
{
    std::vector<CostCurve> curves(styles.size());
    std::vector<double> nearest(styles.size(), kInf);
    for (std::size_t i = 0; i < styles.size(); ++i) {
        curves[i].name = styles[i].name;
        curves[i].color = styles[i].color;
    }
    std::vector<bool> outlier(result.points.size(), false);
    for (const OrderFit &fit : fitOrders(result)) {
        for (std::size_t k = 0; k < fit.points.size(); ++k)
            outlier[std::size_t(fit.points[k])] = isOutlier(fit.verdicts[k]);
        if (fit.methodIndex < 0 || std::size_t(fit.methodIndex) >= curves.size())
            continue;
        CostCurve &c = curves[std::size_t(fit.methodIndex)];
        c.label = fitLabel(c.name, fit);
        if (fit.asymptotic) {
            // Positions among the method's points are the curve's indices: both in sweep order.
            c.fitFrom = fit.coarsestUsed;
            c.fitTo = fit.finestUsed;
            c.fitError[0] = fit.fittedError(result.points[std::size_t(fit.points[std::size_t(c.fitFrom)])]);
            c.fitError[1] = fit.fittedError(result.points[std::size_t(fit.points[std::size_t(c.fitTo)])]);
        }
    }
    for (const WorkPrecisionPoint &p : result.points) {
        if (p.methodIndex < 0 || std::size_t(p.methodIndex) >= curves.size())
            continue;
        CostCurve &c = curves[std::size_t(p.methodIndex)];
        c.fEvals << double(p.fEvals);
        c.seconds << p.wallSeconds;
        c.error << (p.ok() ? p.finalError : kInf);
        c.outlier << outlier[std::size_t(&p - result.points.data())];
        // The point nearest the integrator's own setting, in ratio, within 1 %.
        const double current = styles[std::size_t(p.methodIndex)].current;
        if (current > 0) {
            const double distance = std::abs(std::log(p.parameter / current));
            if (distance < std::log(1.01) && distance < nearest[std::size_t(p.methodIndex)]) {
                nearest[std::size_t(p.methodIndex)] = distance;
                c.current = int(c.error.size()) - 1;
            }
        }
    }
    return curves;
}

CostPlotTexts costPlotTexts(CostAxis axis)
{
    return {QCoreApplication::translate("CostPlot", "Accuracy against cost"),
            axis == CostAxis::WallTime ? QCoreApplication::translate("CostPlot", "wall time, s")
                                       : QCoreApplication::translate("CostPlot", "f evaluations"),
            QCoreApplication::translate("CostPlot", "error at t1, ‖x − x_ref‖∞"),
            QCoreApplication::translate("CostPlot", "current settings"),
            QCoreApplication::translate("CostPlot", "diverged or failed (at the edge)")};
}

QString currentSettingsOf(const QString &curveName)
{
    return QCoreApplication::translate("CostPlot", "%1: current settings").arg(curveName);
}

CostPlot::CostPlot(std::vector<CostCurve> curves, CostAxis axis)
    : m_curves(std::move(curves)), m_axis(axis), m_texts(costPlotTexts(axis))
{
    double costLo = kInf, costHi = -kInf, errorLo = kInf, errorHi = -kInf;
    for (const CostCurve &curve : m_curves) {
        const QVector<double> &cost = costs(curve, m_axis);
        for (int i = 0; i < std::min(cost.size(), curve.error.size()); ++i) {
            if (onAxes(curve, m_axis, i)) {
                errorLo = std::min(errorLo, curve.error[i]);
                errorHi = std::max(errorHi, curve.error[i]);
            }
            if (onAxes(curve, m_axis, i) || markedOutlier(curve, m_axis, i)) {
                costLo = std::min(costLo, cost[i]);
                costHi = std::max(costHi, cost[i]);
            }
        }
    }
    m_view.x = decades(costLo, costHi);
    m_view.y = decades(errorLo, errorHi);
    m_view.logScale = {true, true};
}

bool CostPlot::drawable(double cost, double error)
{
    return std::isfinite(cost) && cost > 0 && std::isfinite(error) && error > 0;
}

const QVector<double> &CostPlot::costs(const CostCurve &curve, CostAxis axis)
{
    return axis == CostAxis::WallTime ? curve.seconds : curve.fEvals;
}

bool CostPlot::onAxes(const CostCurve &curve, CostAxis axis, int i)
{
    const QVector<double> &cost = costs(curve, axis);
    return i >= 0 && i < std::min(cost.size(), curve.error.size()) && drawable(cost[i], curve.error[i]) &&
           !(i < curve.outlier.size() && curve.outlier[i]);
}

bool CostPlot::markedOutlier(const CostCurve &curve, CostAxis axis, int i)
{
    const QVector<double> &cost = costs(curve, axis);
    return i >= 0 && i < std::min(cost.size(), curve.outlier.size()) && curve.outlier[i] && std::isfinite(cost[i]) &&
           cost[i] > 0;
}

bool CostPlot::ringed(const CostCurve &curve, CostAxis axis)
{
    return onAxes(curve, axis, curve.current);
}

QStringList CostPlot::legendNames() const
{
    QStringList names;
    bool rings = false, outliers = false;
    for (const CostCurve &curve : m_curves) {
        names << (curve.label.isEmpty() ? curve.name : curve.label);
        rings |= ringed(curve, m_axis);
        for (int i = 0; i < curve.outlier.size(); ++i)
            outliers |= markedOutlier(curve, m_axis, i);
    }
    if (rings)
        names << m_texts.currentSettings;
    if (outliers)
        names << m_texts.outliers;
    return names;
}

double CostPlot::legendWidth() const
{
    const QFontMetricsF metrics(pixelFont(kFontPixels));
    double widest = 0;
    for (const QString &name : legendNames())
        widest = std::max(widest, metrics.horizontalAdvance(name));
    return widest > 0 ? 2 * kLegendPadding + kSampleLength + 8 + widest : 0;
}

QRectF CostPlot::plotRect(const QRectF &target) const
{
    const QFontMetricsF metrics(pixelFont(kFontPixels)), title(pixelFont(kTitlePixels, true));
    double tickWidth = 0;
    for (const Tick &tick : logTicks(m_view.y[0], m_view.y[1]))
        tickWidth = std::max(tickWidth, metrics.horizontalAdvance(tick.label));
    const double legend = legendWidth();
    const double left = 12 + metrics.height() * 1.6 + tickWidth + kTickLength + 4;
    const double top = title.height() * 2.2;
    const double right = (legend > 0 ? legend + kLegendGap : 0) + 16;
    const double bottom = kTickLength + 4 + metrics.height() * 2.6 + 12;
    QRectF plot = target.adjusted(left, top, -right, -bottom);
    // A picture too small for its margins still gets axes of a few pixels, never a negative rectangle.
    plot.setWidth(std::max(plot.width(), 8.0));
    plot.setHeight(std::max(plot.height(), 8.0));
    return plot;
}

QPointF CostPlot::toPixel(const QRectF &target, double cost, double error) const
{
    return ViewTransform(m_view, plotRect(target)).toPixel(cost, error);
}

void CostPlot::paint(QPainter &painter, const QRectF &target) const
{
    painter.save();
    painter.fillRect(target, Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF plot = plotRect(target);
    const ViewTransform view(m_view, plot);
    paintAxes(painter, plot, target);
    for (const CostCurve &curve : m_curves) {
        // The sweep's order is the curve's (a sweep is not sorted by cost); outliers are not on
        // the line, but marked at the top edge, as the window's plot marks them.
        const QVector<double> &cost = costs(curve, m_axis);
        QPolygonF line;
        for (int i = 0; i < std::min(cost.size(), curve.error.size()); ++i)
            if (onAxes(curve, m_axis, i))
                line << view.toPixel(cost[i], curve.error[i]);
            else if (markedOutlier(curve, m_axis, i))
                paintOutlier(painter, QPointF(view.toPixel(cost[i], m_view.y[1]).x(), plot.top()), curve.color);
        if (curve.fitFrom >= 0 && curve.fitTo >= 0 && curve.fitFrom < cost.size() && curve.fitTo < cost.size() &&
            drawable(cost[curve.fitFrom], curve.fitError[0]) && drawable(cost[curve.fitTo], curve.fitError[1])) {
            // The fitted line over exactly its stretch: a translucent band under the measured line,
            // which it follows where the order shows.
            QColor band = curve.color;
            band.setAlpha(kFitAlpha);
            painter.setPen(QPen(band, kFitWidth, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(view.toPixel(cost[curve.fitFrom], curve.fitError[0]),
                             view.toPixel(cost[curve.fitTo], curve.fitError[1]));
        }
        painter.setPen(QPen(curve.color, kLineWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(line);
        painter.setPen(Qt::NoPen);
        painter.setBrush(curve.color);
        for (const QPointF &point : line)
            painter.drawEllipse(point, kMarkerRadius, kMarkerRadius);
        if (ringed(curve, m_axis)) {
            painter.setPen(QPen(curve.color, kRingWidth));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(view.toPixel(cost[curve.current], curve.error[curve.current]), kRingRadius, kRingRadius);
        }
    }
    paintLegend(painter, plot);
    painter.restore();
}

void CostPlot::paintAxes(QPainter &p, const QRectF &plot, const QRectF &target) const
{
    const QFont font = pixelFont(kFontPixels);
    const QFontMetricsF metrics(font);
    p.setFont(font);
    const ViewTransform view(m_view, plot);
    // Every decade ticked (the labels are thinned past eight), and 2…9 × 10ᵏ as short ticks where
    // the decades are few enough to read a slope from them.
    const double decadesX = std::log10(m_view.x[1] / m_view.x[0]), decadesY = std::log10(m_view.y[1] / m_view.y[0]);
    p.setPen(QPen(kInk, 1.0));
    for (double k = m_view.x[0]; k < m_view.x[1] * 1.001; k *= 10)
        for (int m = 1; m <= (decadesX <= 10 && k < m_view.x[1] * 0.999 ? 9 : 1); ++m) {
            const double x = view.toPixel(k * m, m_view.y[0]).x();
            p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + (m == 1 ? kTickLength : kTickLength / 2)));
        }
    for (double k = m_view.y[0]; k < m_view.y[1] * 1.001; k *= 10)
        for (int m = 1; m <= (decadesY <= 10 && k < m_view.y[1] * 0.999 ? 9 : 1); ++m) {
            const double y = view.toPixel(m_view.x[0], k * m).y();
            p.drawLine(QPointF(plot.left() - (m == 1 ? kTickLength : kTickLength / 2), y), QPointF(plot.left(), y));
        }
    for (const Tick &tick : logTicks(m_view.x[0], m_view.x[1])) {
        const double x = view.toPixel(tick.value, m_view.y[0]).x();
        p.setPen(QPen(kGrid, 1.0, Qt::DotLine));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(QPen(kInk, 1.2));
        p.drawText(QPointF(x - metrics.horizontalAdvance(tick.label) / 2, plot.bottom() + kTickLength + 4 + metrics.ascent()),
                   tick.label);
    }
    for (const Tick &tick : logTicks(m_view.y[0], m_view.y[1])) {
        const double y = view.toPixel(m_view.x[0], tick.value).y();
        p.setPen(QPen(kGrid, 1.0, Qt::DotLine));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(QPen(kInk, 1.2));
        p.drawText(QPointF(plot.left() - kTickLength - 4 - metrics.horizontalAdvance(tick.label), y + metrics.ascent() / 2 - 1),
                   tick.label);
    }
    p.setPen(QPen(kInk, 1.4));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    // The axis titles: centred under the tick labels, and turned up the left side.
    p.drawText(QPointF(plot.center().x() - metrics.horizontalAdvance(m_texts.costLabel) / 2,
                       plot.bottom() + kTickLength + 4 + metrics.height() * 1.3 + metrics.ascent()),
               m_texts.costLabel);
    p.save();
    p.translate(target.left() + 12 + metrics.ascent(), plot.center().y() + metrics.horizontalAdvance(m_texts.errorLabel) / 2);
    p.rotate(-90);
    p.drawText(QPointF(0, 0), m_texts.errorLabel);
    p.restore();
    // The title, centred over the picture, cut with an ellipsis when a translation is too long for it.
    const QFont titleFont = pixelFont(kTitlePixels, true);
    const QFontMetricsF titleMetrics(titleFont);
    const QString title = titleMetrics.elidedText(m_texts.title, Qt::ElideRight, target.width() - 24);
    p.setFont(titleFont);
    p.drawText(QPointF(target.center().x() - titleMetrics.horizontalAdvance(title) / 2,
                       target.top() + titleMetrics.height() * 0.6 + titleMetrics.ascent()),
               title);
    p.setFont(font);
}

void CostPlot::paintLegend(QPainter &p, const QRectF &plot) const
{
    const QStringList names = legendNames();
    if (names.isEmpty())
        return;
    const QFont font = pixelFont(kFontPixels);
    const QFontMetricsF metrics(font);
    p.setFont(font);
    const double row = metrics.height() * 1.5;
    const QRectF box(plot.right() + kLegendGap, plot.top(), legendWidth(), row * double(names.size()) + kLegendPadding);
    p.setPen(QPen(QColor(0, 0, 0, 90), 1.0));
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRect(box);
    for (int i = 0; i < names.size(); ++i) {
        const double y = box.top() + kLegendPadding / 2 + row * (i + 0.5);
        const QPointF sample(box.left() + kLegendPadding + kSampleLength / 2, y);
        if (i < int(m_curves.size())) {
            const QColor &color = m_curves[std::size_t(i)].color;
            p.setPen(QPen(color, kLineWidth, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(box.left() + kLegendPadding, y), QPointF(box.left() + kLegendPadding + kSampleLength, y));
            p.setPen(Qt::NoPen);
            p.setBrush(color);
            p.drawEllipse(sample, kMarkerRadius, kMarkerRadius);
        } else if (names[i] == m_texts.outliers) {
            paintOutlier(p, sample + QPointF(0, -kOutlierSize / 2), Qt::black);
        } else { // the rings' entry
            p.setPen(QPen(Qt::black, kRingWidth));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(sample, kRingRadius * 0.75, kRingRadius * 0.75);
        }
        p.setPen(kInk);
        p.drawText(QPointF(box.left() + kLegendPadding + kSampleLength + 8, y + metrics.ascent() / 2 - 1), names[i]);
    }
}

void CostPlot::paintOutlier(QPainter &p, const QPointF &edge, const QColor &color)
{
    // A hollow triangle hanging from the edge, pointing up and out: "off the top of the axes".
    const QPolygonF triangle{edge, edge + QPointF(-kOutlierSize / 2, kOutlierSize), edge + QPointF(kOutlierSize / 2, kOutlierSize)};
    p.setPen(QPen(color, 2.0));
    p.setBrush(Qt::white);
    p.drawPolygon(triangle);
}

bool exportCostPlot(const CostPlot &plot, const QString &fileName, const QSize &size, QString *error)
{
    return exportPainting(fileName, size, plot.texts().title,
                          [&](QPainter &painter, const QRectF &target) { plot.paint(painter, target); }, error);
}

} // namespace fieldlab
