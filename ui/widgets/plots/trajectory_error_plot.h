#pragma once
// Error along the trajectory: ‖x(t) − x_ref(t)‖∞ against t for each integrator, log scale.

#include "widgets/plots/analysis_plot.h"

namespace fieldlab {

class TrajectoryErrorPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit TrajectoryErrorPlot(QWidget *parent = nullptr);

    /// One series per integrator: x = t, y = the error at t (points ≤ 0 or non-finite are not drawn).
    void setSeries(const std::vector<PlotSeries> &series);
};

} // namespace fieldlab
