#include "widgets/plots/work_precision_curves.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

QCPScatterStyle outlierStyle(const QColor &color)
{
    return QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(color, 2), Qt::white, 12);
}

} // namespace

std::vector<ConvergenceCurve> convergenceCurves(const WorkPrecisionResult &result,
                                                const std::vector<CurveStyle> &styles)
{
    std::vector<ConvergenceCurve> curves;
    for (const OrderFit &fit : fitOrders(result)) {
        if (fit.adaptive || fit.methodIndex < 0 || std::size_t(fit.methodIndex) >= styles.size())
            continue;
        ConvergenceCurve c;
        c.name = styles[std::size_t(fit.methodIndex)].name;
        c.color = styles[std::size_t(fit.methodIndex)].color;
        c.label = fitLabel(c.name, fit);
        for (std::size_t k = 0; k < fit.points.size(); ++k) {
            const WorkPrecisionPoint &p = result.points[std::size_t(fit.points[k])];
            c.h << p.parameter;
            c.error << (p.ok() ? p.finalError : INFINITY);
            c.outlier << isOutlier(fit.verdicts[k]);
        }
        if (fit.asymptotic) {
            c.fitted = true;
            int k = 0;
            for (int end : {fit.coarsestUsed, fit.finestUsed}) {
                const WorkPrecisionPoint &p = result.points[std::size_t(fit.points[std::size_t(end)])];
                c.fitH[k] = p.parameter;
                c.fitError[k++] = fit.fittedError(p);
            }
        }
        curves.push_back(std::move(c));
    }
    return curves;
}

void addFitLine(QCPGraph *graph, const QColor &color, const QVector<double> &x, const QVector<double> &y)
{
    // As the exported picture: a translucent band along the measured line over the stretch.
    QColor band = color;
    band.setAlpha(70);
    graph->setPen(QPen(band, 11, Qt::SolidLine, Qt::RoundCap));
    graph->setScatterStyle(QCPScatterStyle::ssNone);
    graph->setData(x, y);
}

void addOutlierKey(QCPGraph *graph)
{
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(outlierStyle(Qt::black));
}

void stageOutliers(const std::vector<OutlierMarks> &outliers, double y)
{
    for (const OutlierMarks &marks : outliers) {
        marks.graph->setLineStyle(QCPGraph::lsNone);
        marks.graph->setScatterStyle(QCPScatterStyle::ssNone);
        marks.graph->setData(marks.x, QVector<double>(marks.x.size(), y));
    }
}

void pinToTopEdge(QCustomPlot *plot, const std::vector<OutlierMarks> &outliers)
{
    if (outliers.empty())
        return;
    const QCPRange x = plot->xAxis->range();
    // 3 % of the axis below its top, so that the 12 px triangle is not cut by the axis' rectangle.
    const QCPRange y = plot->yAxis->range();
    const double top = y.lower > 0 ? y.upper * std::pow(y.lower / y.upper, 0.03) : y.upper - 0.03 * y.size();
    for (const OutlierMarks &marks : outliers) {
        marks.graph->setLineStyle(QCPGraph::lsNone);
        marks.graph->setScatterStyle(outlierStyle(marks.graph->pen().color()));
        QVector<double> keys, values;
        for (double v : marks.x)
            if (v > 0 && std::isfinite(v)) {
                // An outlier past the fitted cost range is put at the side edge it is beyond.
                keys << std::clamp(v, x.lower, x.upper);
                values << top;
            }
        marks.graph->setData(keys, values);
    }
    plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace fieldlab
