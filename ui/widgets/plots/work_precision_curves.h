#pragma once
// From a work–precision run to the curves of the convergence plot: one per fixed-step method of the
// run, in its order, with its fit (order_fit.h). The accuracy-vs-cost curves (costCurves,
// CurveStyle, uniqueNames, fitLabel) are the renderer's (render/cost_plot.h), which
// `fieldlab-cli bench --plot` draws without Qt Widgets. Also what the window's two plots share to
// draw a fit and the outliers.

#include "render/cost_plot.h"
#include "widgets/plots/convergence_plot.h"

#include "fieldlab/work_precision.h"

#include <vector>

class QCPGraph;
class QCustomPlot;

namespace fieldlab {

/// One curve per fixed-step method of the run, with its fit (fitOrders) and its outliers.
std::vector<ConvergenceCurve> convergenceCurves(const WorkPrecisionResult &result,
                                                const std::vector<CurveStyle> &styles);

/// A curve's outliers: the graph that marks them and their x (h or cost).
struct OutlierMarks {
    QCPGraph *graph;
    QVector<double> x;
};

/// graph as the fitted line over its stretch: a translucent band of the curve's colour, no markers.
void addFitLine(QCPGraph *graph, const QColor &color, const QVector<double> &x, const QVector<double> &y);
/// graph as the legend's key of the outliers: a hollow triangle, no line.
void addOutlierKey(QCPGraph *graph);
/// Gives each curve's outliers the place (x, y) before the axes are fitted, y inside the other data's
/// range (the geometric mean of their errors): their x counts for the axis, their error does not.
void stageOutliers(const std::vector<OutlierMarks> &outliers, double y);
/// Puts each curve's outliers on the top edge of the axes as hollow triangles (after the axes were
/// fitted to the other data, so that they never stretch them) and repaints.
void pinToTopEdge(QCustomPlot *plot, const std::vector<OutlierMarks> &outliers);

} // namespace fieldlab
