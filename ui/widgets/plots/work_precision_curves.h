#pragma once
// From a work–precision run to the curves of the convergence plot: one per fixed-step method of the
// run, in its order. The accuracy-vs-cost curves (costCurves, CurveStyle, uniqueNames) are the
// renderer's (render/cost_plot.h), which `fieldlab-cli bench --plot` draws without Qt Widgets.

#include "render/cost_plot.h"
#include "widgets/plots/convergence_plot.h"

#include "fieldlab/work_precision.h"

#include <vector>

namespace fieldlab {

/// One curve per fixed-step method of the run, with its fitted slope (fitOrders).
std::vector<ConvergenceCurve> convergenceCurves(const WorkPrecisionResult &result,
                                                const std::vector<CurveStyle> &styles);

} // namespace fieldlab
