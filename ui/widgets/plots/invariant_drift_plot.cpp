#include "widgets/plots/invariant_drift_plot.h"

namespace fieldlab {

InvariantDriftPlot::InvariantDriftPlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(false, true);
    setSeries(QString(), {});
}

void InvariantDriftPlot::setSeries(const QString &invariantName, const std::vector<PlotSeries> &series)
{
    setLabels(invariantName.isEmpty() ? QStringLiteral("Invariant drift: this scene defines no invariant")
                                      : QStringLiteral("Drift of the %1").arg(invariantName),
              QStringLiteral("t"), QStringLiteral("relative change, |I(t) − I(0)| / |I(0)|"));
    showSeries(series, false, true);
}

} // namespace fieldlab
