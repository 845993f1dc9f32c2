#include "widgets/plots/trajectory_error_plot.h"

namespace fieldlab {

TrajectoryErrorPlot::TrajectoryErrorPlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(false, true);
    setSeries({});
}

void TrajectoryErrorPlot::setSeries(const std::vector<PlotSeries> &series)
{
    setLabels(tr("Error along the trajectory"), QStringLiteral("t"),
              tr("error, ‖x(t) − x_ref(t)‖∞"));
    showSeries(series, false, true);
}

} // namespace fieldlab
