#pragma once
// Accuracy against cost: log–log final error against f evaluations (or wall time), one curve per
// method from its work–precision sweep, the integrator's current settings ringed on its curve.
// The interactive twin of the renderer's CostPlot (render/cost_plot.h): the same curves and texts.

#include "render/cost_plot.h"
#include "widgets/plots/analysis_plot.h"

#include <vector>

namespace fieldlab {

class AccuracyCostPlot : public AnalysisPlot {
    Q_OBJECT

public:
    using CostAxis = fieldlab::CostAxis;

    explicit AccuracyCostPlot(QWidget *parent = nullptr);

    void setCurves(const std::vector<CostCurve> &curves);
    CostAxis costAxis() const { return m_axis; }

public slots:
    void setCostAxis(fieldlab::CostAxis axis);

private:
    void rebuild();

    std::vector<CostCurve> m_curves;
    CostAxis m_axis = CostAxis::Evaluations;
};

} // namespace fieldlab
