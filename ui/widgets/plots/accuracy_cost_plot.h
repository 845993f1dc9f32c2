#pragma once
// Accuracy against cost: log–log final error against f evaluations (or wall time), one curve per
// method from its work–precision sweep, the integrator's current settings ringed on its curve.

#include "widgets/plots/analysis_plot.h"

#include <vector>

namespace fieldlab {

/// One method's sweep, in sweep order.
struct CostCurve {
    QString name;
    QColor color;
    QVector<double> fEvals;  ///< f evaluations of each point
    QVector<double> seconds; ///< wall time of each point, s
    QVector<double> error;   ///< final error ‖x(t1) − ref(t1)‖∞ (+∞ for a failed point: not drawn)
    int current = -1;        ///< index of the point at the integrator's own h or tolerance (−1: none)
};

class AccuracyCostPlot : public AnalysisPlot {
    Q_OBJECT

public:
    enum class CostAxis { Evaluations, WallTime };
    Q_ENUM(CostAxis)

    explicit AccuracyCostPlot(QWidget *parent = nullptr);

    void setCurves(const std::vector<CostCurve> &curves);
    CostAxis costAxis() const { return m_axis; }

public slots:
    void setCostAxis(fieldlab::AccuracyCostPlot::CostAxis axis);

private:
    void rebuild();

    std::vector<CostCurve> m_curves;
    CostAxis m_axis = CostAxis::Evaluations;
};

} // namespace fieldlab
