#include "widgets/plots/convergence_plot.h"

#include <qcustomplot.h>

#include <cmath>

namespace fieldlab {

ConvergencePlot::ConvergencePlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(true, true);
    setCurves({});
}

QString ConvergencePlot::curveName(const ConvergenceCurve &curve)
{
    return std::isfinite(curve.slope) ? tr("%1: slope %2").arg(curve.name).arg(curve.slope, 0, 'f', 2)
                                      : tr("%1: slope n/a").arg(curve.name);
}

void ConvergencePlot::setCurves(const std::vector<ConvergenceCurve> &curves)
{
    clearPlot();
    setLabels(tr("Convergence"), tr("step size h"),
              tr("error at t1, ‖x − x_ref‖∞"));
    // The guides pass through the geometric mean of the errors at the largest h of all curves.
    double hMax = 0, hMin = INFINITY;
    for (const ConvergenceCurve &c : curves)
        for (int i = 0; i < c.h.size(); ++i)
            if (std::isfinite(c.error[i]) && c.error[i] > 0) {
                hMax = std::max(hMax, c.h[i]);
                hMin = std::min(hMin, c.h[i]);
            }
    double logSum = 0;
    int n = 0;
    for (const ConvergenceCurve &c : curves)
        for (int i = 0; i < c.h.size(); ++i)
            if (c.h[i] == hMax && std::isfinite(c.error[i]) && c.error[i] > 0) {
                logSum += std::log(c.error[i]);
                ++n;
            }
    for (const ConvergenceCurve &curve : curves)
        setLogData(addSeries(curveName(curve), curve.color), curve.h, curve.error, true, true);
    if (n > 0 && hMin < hMax) {
        const double anchor = std::exp(logSum / n);
        const QVector<Qt::PenStyle> dashes{Qt::DotLine, Qt::DashLine, Qt::DashDotLine, Qt::DashDotDotLine};
        int k = 0;
        for (int p : guideSlopes()) {
            QCPGraph *guide = addSeries(tr("guide: slope %1").arg(p), QColor(90, 90, 90));
            guide->setPen(QPen(QColor(90, 90, 90), 1.5, dashes[k++ % dashes.size()]));
            guide->setScatterStyle(QCPScatterStyle::ssNone);
            guide->setData({hMin, hMax}, {anchor * std::pow(hMin / hMax, p), anchor});
            guide->setProperty(kNotFitted, true); // a steep guide must not squash the methods
        }
    }
    rescaleAndReplot();
}

} // namespace fieldlab
