#pragma once
// The drawn components of one seed against t: one curve per integrator and component in the
// integrator's colour (the horizontal component solid, the vertical one dashed), and a vertical
// line at the animation time.

#include "widgets/plots/analysis_plot.h"

#include <limits>

class QCPItemStraightLine;

namespace fieldlab {

/// One component of one integrator's run.
struct TimeSeriesCurve {
    QString name;   ///< "rk4  h = 0.1: x"
    QColor color;
    bool dashed = false;
    QVector<double> t, value;
};

class TimeSeriesPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit TimeSeriesPlot(QWidget *parent = nullptr);

    /// Replaces the curves; logT, logValue: logarithmic axes (points ≤ 0 are left out).
    void setCurves(const QString &title, const std::vector<TimeSeriesCurve> &curves, bool logT, bool logValue);
    /// Moves the time line to t (NaN hides it: whole trajectories are shown).
    void setTime(double t);
    /// Where the time line stands (NaN when hidden).
    double markedTime() const { return m_time; }

private:
    void placeTimeLine();

    QCPItemStraightLine *m_timeLine = nullptr;
    double m_time = std::numeric_limits<double>::quiet_NaN();
};

} // namespace fieldlab
