#include "widgets/plots/time_series_plot.h"

#include <qcustomplot.h>

#include <cmath>

namespace fieldlab {

TimeSeriesPlot::TimeSeriesPlot(QWidget *parent) : AnalysisPlot(parent)
{
    // Beside the canvas the plot is narrow: the legend goes under the axes, two entries a row,
    // instead of taking a column of their width.
    QCPLegend *legend = plot()->legend;
    if (auto *cell = qobject_cast<QCPLayoutGrid *>(legend->layout())) {
        cell->take(legend);
        plot()->plotLayout()->remove(cell); // the side column, now only a spacer
    }
    plot()->plotLayout()->simplify();
    plot()->plotLayout()->addElement(plot()->plotLayout()->rowCount(), 0, legend);
    plot()->plotLayout()->setRowStretchFactor(plot()->plotLayout()->rowCount() - 1, 0.001);
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    legend->setWrap(2);
    setMinimumWidth(420);
    setCurves(tr("Time series"), {}, false, false);
}

void TimeSeriesPlot::setCurves(const QString &title, const std::vector<TimeSeriesCurve> &curves, bool logT,
                               bool logValue)
{
    clearPlot(); // removes the time line too (an item)
    setLogAxes(logT, logValue);
    setLabels(title, QStringLiteral("t"), tr("horizontal (solid), vertical (dashed)"));
    for (const TimeSeriesCurve &c : curves) {
        QCPGraph *graph = addSeries(c.name, c.color);
        graph->setScatterStyle(QCPScatterStyle::ssNone); // samples at every frame: a line reads better
        QPen pen = graph->pen();
        pen.setStyle(c.dashed ? Qt::DashLine : Qt::SolidLine);
        graph->setPen(pen);
        setLogData(graph, c.t, c.value, logT, logValue);
    }
    m_timeLine = new QCPItemStraightLine(plot());
    m_timeLine->setPen(QPen(QColor(40, 40, 40, 170), 1.5));
    // t in the plot's coordinates, the height in the axis rectangle's (a log axis has no 0).
    for (QCPItemPosition *point : {m_timeLine->point1, m_timeLine->point2})
        point->setTypeY(QCPItemPosition::ptAxisRectRatio);
    rescaleAndReplot();
    placeTimeLine();
}

void TimeSeriesPlot::setTime(double t)
{
    if (t == m_time || (std::isnan(t) && std::isnan(m_time)))
        return;
    m_time = t;
    placeTimeLine();
}

void TimeSeriesPlot::placeTimeLine()
{
    const bool shown = std::isfinite(m_time) && (plot()->xAxis->scaleType() != QCPAxis::stLogarithmic || m_time > 0);
    m_timeLine->setVisible(shown);
    if (shown) {
        m_timeLine->point1->setCoords(m_time, 0);
        m_timeLine->point2->setCoords(m_time, 1);
    }
    // Queued: scrubbing the slider coalesces into one repaint per frame.
    plot()->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace fieldlab
