#pragma once
// Convergence: final error against h for each fixed-step method, its order fitted over the
// asymptotic range only (order_fit.h) and drawn over exactly that stretch, the legend saying
// "rk4: 3.98 (order 4)" or "rk4: no asymptotic range in this sweep", beside the guide slopes 1, 2,
// 4 and 5. Failed and diverged points are marked at the top edge, never stretching the axis.

#include "widgets/plots/analysis_plot.h"

#include <vector>

namespace fieldlab {

struct ConvergenceCurve {
    QString name;
    QColor color;
    QVector<double> h;      ///< step sizes of the sweep
    QVector<double> error;  ///< final error at each h (+∞ for a failed point)
    QVector<bool> outlier;  ///< failed or diverged: marked at the top edge, not on the axes
    QString label;          ///< the legend's text (fitLabel); the name alone when empty
    bool fitted = false;    ///< an asymptotic stretch was found: the line below is drawn
    double fitH[2] = {0, 0};     ///< the stretch's largest and smallest h
    double fitError[2] = {0, 0}; ///< the fitted errors there
};

class ConvergencePlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit ConvergencePlot(QWidget *parent = nullptr);

    void setCurves(const std::vector<ConvergenceCurve> &curves);

    /// The orders the guides show: a method of order p runs parallel to the guide p.
    static QVector<int> guideSlopes() { return {1, 2, 4, 5}; }
    /// The legend name of a curve: its label, "rk4: 3.98 (order 4)".
    static QString curveName(const ConvergenceCurve &curve);
};

} // namespace fieldlab
