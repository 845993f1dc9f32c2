#pragma once
// Convergence: final error against h for each fixed-step method, its fitted slope (the empirical
// order) printed in the legend beside the guide slopes 1, 2, 4 and 5.

#include "widgets/plots/analysis_plot.h"

#include <vector>

namespace fieldlab {

struct ConvergenceCurve {
    QString name;
    QColor color;
    QVector<double> h;     ///< step sizes of the sweep
    QVector<double> error; ///< final error at each h (+∞ for a failed point: not drawn)
    double slope = 0;      ///< least-squares slope of log error against log h (NaN: not enough points)
};

class ConvergencePlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit ConvergencePlot(QWidget *parent = nullptr);

    void setCurves(const std::vector<ConvergenceCurve> &curves);

    /// The orders the guides show: a method of order p runs parallel to the guide p.
    static QVector<int> guideSlopes() { return {1, 2, 4, 5}; }
    /// The legend name of a curve: "rk4: slope 4.00".
    static QString curveName(const ConvergenceCurve &curve);
};

} // namespace fieldlab
