#pragma once
// From a work–precision run to the curves of the accuracy-vs-cost and convergence plots: one per
// method of the run, in its order. Shared by the analysis dock and `fieldlab-cli bench --plot`.

#include "widgets/plots/accuracy_cost_plot.h"
#include "widgets/plots/convergence_plot.h"

#include "fieldlab/work_precision.h"

#include <vector>

namespace fieldlab {

/// The legend names of a list of methods: each method once, repeats numbered ("rk4", "rk4 #2").
QStringList uniqueNames(const std::vector<std::string> &methods);

/// How method i of a run is drawn.
struct CurveStyle {
    QString name;
    QColor color;
    double current = 0; ///< the integrator's own h or tolerance, ringed on its curve (0: none)
};

/// One curve per style (index = WorkPrecisionPoint::methodIndex), points in sweep order.
std::vector<CostCurve> costCurves(const WorkPrecisionResult &result, const std::vector<CurveStyle> &styles);

/// One curve per fixed-step method of the run, with its fitted slope (fitOrders).
std::vector<ConvergenceCurve> convergenceCurves(const WorkPrecisionResult &result,
                                                const std::vector<CurveStyle> &styles);

} // namespace fieldlab
