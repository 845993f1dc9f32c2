#include "widgets/plots/convergence_plot.h"

#include "widgets/plots/work_precision_curves.h"

#include <qcustomplot.h>

#include <cmath>

namespace fieldlab {

namespace {

/// The geometric mean of the errors on the axes (1 when there is none).
template <class OnAxes>
double middleError(const std::vector<ConvergenceCurve> &curves, OnAxes onAxes)
{
    double sum = 0;
    int n = 0;
    for (const ConvergenceCurve &c : curves)
        for (int i = 0; i < c.h.size(); ++i)
            if (onAxes(c, i)) {
                sum += std::log(c.error[i]);
                ++n;
            }
    return n > 0 ? std::exp(sum / n) : 1.0;
}

} // namespace

ConvergencePlot::ConvergencePlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(true, true);
    setCurves({});
}

QString ConvergencePlot::curveName(const ConvergenceCurve &curve)
{
    return curve.label.isEmpty() ? curve.name : curve.label;
}

void ConvergencePlot::setCurves(const std::vector<ConvergenceCurve> &curves)
{
    clearPlot();
    setLabels(tr("Convergence"), tr("step size h"),
              tr("error at t1, ‖x − x_ref‖∞"));
    // The guides pass through the geometric mean of the errors at the largest h of all curves.
    auto onAxes = [](const ConvergenceCurve &c, int i) {
        return std::isfinite(c.error[i]) && c.error[i] > 0 && !(i < c.outlier.size() && c.outlier[i]);
    };
    double hMax = 0, hMin = INFINITY;
    for (const ConvergenceCurve &c : curves)
        for (int i = 0; i < c.h.size(); ++i)
            if (onAxes(c, i)) {
                hMax = std::max(hMax, c.h[i]);
                hMin = std::min(hMin, c.h[i]);
            }
    double logSum = 0;
    int n = 0;
    for (const ConvergenceCurve &c : curves)
        for (int i = 0; i < c.h.size(); ++i)
            if (c.h[i] == hMax && onAxes(c, i)) {
                logSum += std::log(c.error[i]);
                ++n;
            }
    std::vector<OutlierMarks> outliers;
    for (const ConvergenceCurve &curve : curves) {
        QVector<double> h, error;
        OutlierMarks marks{nullptr, {}};
        for (int i = 0; i < curve.h.size(); ++i) {
            if (onAxes(curve, i)) {
                h << curve.h[i];
                error << curve.error[i];
            } else if (i < curve.outlier.size() && curve.outlier[i]) {
                marks.x << curve.h[i];
            }
        }
        setLogData(addSeries(curveName(curve), curve.color), h, error, true, true);
        if (curve.fitted)
            addFitLine(addSeries(QString(), curve.color, false), curve.color, {curve.fitH[0], curve.fitH[1]},
                       {curve.fitError[0], curve.fitError[1]});
        if (!marks.x.isEmpty()) {
            marks.graph = addSeries(QString(), curve.color, false);
            outliers.push_back(std::move(marks));
        }
    }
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
    if (!outliers.empty())
        addOutlierKey(addSeries(costPlotTexts(CostAxis::Evaluations).outliers, Qt::black));
    stageOutliers(outliers, middleError(curves, onAxes));
    rescaleAndReplot();
    pinToTopEdge(plot(), outliers);
}

} // namespace fieldlab
