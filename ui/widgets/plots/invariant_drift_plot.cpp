#include "widgets/plots/invariant_drift_plot.h"

#include <QCoreApplication>

namespace fieldlab {

namespace {

// The names of the built-in invariants (core/scene/src/invariant.cpp), for lupdate: the title shows them
// translated (context "Invariant"); a scene's own invariant name is shown as written.
[[maybe_unused]] const char *const kInvariantNames[] = {
    QT_TRANSLATE_NOOP("Invariant", "radius²"),
    QT_TRANSLATE_NOOP("Invariant", "energy"),
    QT_TRANSLATE_NOOP("Invariant", "Jacobi constant"),
    QT_TRANSLATE_NOOP("Invariant", "first integral"),
};

} // namespace

InvariantDriftPlot::InvariantDriftPlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(false, true);
    setSeries(QString(), {});
}

void InvariantDriftPlot::setSeries(const QString &invariantName, const std::vector<PlotSeries> &series)
{
    setLabels(invariantName.isEmpty() ? tr("Invariant drift: this scene defines no invariant")
                                      : tr("Drift of the %1").arg(QCoreApplication::translate("Invariant", invariantName.toUtf8().constData())),
              QStringLiteral("t"), tr("relative change, |I(t) − I(0)| / |I(0)|"));
    showSeries(series, false, true);
}

} // namespace fieldlab
