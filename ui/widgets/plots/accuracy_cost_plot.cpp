#include "widgets/plots/accuracy_cost_plot.h"

#include <qcustomplot.h>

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
    for (const CostCurve &curve : m_curves) {
        const QVector<double> &cost = CostPlot::costs(curve, m_axis);
        setLogData(addSeries(curve.name, curve.color), cost, curve.error, true, true);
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
    rescaleAndReplot();
}

} // namespace fieldlab
