#pragma once
// Step size along the trajectory: h against t for each integrator, rejected attempts marked with
// crosses at the h they tried.

#include "widgets/plots/analysis_plot.h"

namespace fieldlab {

struct StepSeries {
    QString name;
    QColor color;
    QVector<double> t, h;               ///< start and size of each accepted step
    QVector<double> rejectedT, rejectedH; ///< start and size of each rejected attempt
};

class StepSizePlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit StepSizePlot(QWidget *parent = nullptr);

    /// One line per integrator, plus "<name>: rejected" crosses for those that rejected a step.
    void setSeries(const std::vector<StepSeries> &series);
};

} // namespace fieldlab
