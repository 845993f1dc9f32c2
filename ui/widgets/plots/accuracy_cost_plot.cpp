#include "widgets/plots/accuracy_cost_plot.h"

#include "widgets/plots/work_precision_curves.h"

#include <qcustomplot.h>

#include <cmath>

namespace fieldlab {

AccuracyCostPlot::AccuracyCostPlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(true, true);
    rebuild();
}

void AccuracyCostPlot::setCurves(const std::vector<CostCurve> &curves)
{
    m_curves = curves;
    rebuild();
}

void AccuracyCostPlot::setCostAxis(CostAxis axis)
{
    if (axis == m_axis)
        return;
    m_axis = axis;
    rebuild();
}

void AccuracyCostPlot::rebuild()
{
    clearPlot();
    const CostPlotTexts texts = costPlotTexts(m_axis);
    setLabels(texts.title, texts.costLabel, texts.errorLabel);
    bool ringed = false;
    std::vector<OutlierMarks> outliers;
    double logSum = 0;
    int onAxes = 0;
    for (const CostCurve &curve : m_curves) {
        const QVector<double> &cost = CostPlot::costs(curve, m_axis);
        // As the exported picture: outliers off the line, marked at the top edge; the fit a band
        // over exactly its stretch.
        QVector<double> x, y;
        OutlierMarks marks{nullptr, {}};
        for (int i = 0; i < std::min(cost.size(), curve.error.size()); ++i) {
            if (CostPlot::onAxes(curve, m_axis, i)) {
                x << cost[i];
                y << curve.error[i];
                logSum += std::log(curve.error[i]);
                ++onAxes;
            } else if (CostPlot::markedOutlier(curve, m_axis, i)) {
                marks.x << cost[i];
            }
        }
        setLogData(addSeries(curve.label.isEmpty() ? curve.name : curve.label, curve.color), x, y, true, true);
        if (curve.fitFrom >= 0 && curve.fitTo >= 0 && curve.fitFrom < cost.size() && curve.fitTo < cost.size())
            addFitLine(addSeries(QString(), curve.color, false), curve.color, {cost[curve.fitFrom], cost[curve.fitTo]},
                       {curve.fitError[0], curve.fitError[1]});
        if (!marks.x.isEmpty()) {
            marks.graph = addSeries(QString(), curve.color, false);
            outliers.push_back(std::move(marks));
        }
        // As the exported picture: a ring, and its legend entries, only where the point is drawn.
        if (!CostPlot::ringed(curve, m_axis))
            continue;
        // The current settings: a large ring around the point, outside the legend.
        QCPGraph *mark = addSeries(currentSettingsOf(curve.name), curve.color, false);
        mark->setLineStyle(QCPGraph::lsNone);
        mark->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(curve.color, 3), Qt::NoBrush, 18));
        setLogData(mark, {cost[curve.current]}, {curve.error[curve.current]}, true, true);
        ringed = true;
    }
    if (ringed) { // one legend entry says what the rings mean
        QCPGraph *key = addSeries(texts.currentSettings, Qt::black);
        key->setLineStyle(QCPGraph::lsNone);
        key->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 3), Qt::NoBrush, 14));
    }
    if (!outliers.empty())
        addOutlierKey(addSeries(texts.outliers, Qt::black));
    stageOutliers(outliers, onAxes > 0 ? std::exp(logSum / onAxes) : 1.0);
    rescaleAndReplot();
    pinToTopEdge(plot(), outliers);
}

} // namespace fieldlab
