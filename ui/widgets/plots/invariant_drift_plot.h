#pragma once
// Invariant drift: |I(x(t)) − I(x0)| / |I(x0)| against t for each integrator, where the scene
// has an invariant (the oscillator's energy, Arenstorf's Jacobi constant, …), log scale.

#include "widgets/plots/analysis_plot.h"

namespace fieldlab {

class InvariantDriftPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit InvariantDriftPlot(QWidget *parent = nullptr);

    /// invariantName: what is conserved ("energy"); empty: the scene has none, and the plot says so.
    void setSeries(const QString &invariantName, const std::vector<PlotSeries> &series);
};

} // namespace fieldlab
