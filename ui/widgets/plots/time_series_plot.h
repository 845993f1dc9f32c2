#pragma once
// Components against t: one panel per component, stacked on a shared t axis, one curve per
// integrator in the integrator's own pen (its colour and, for a second row of a method, its
// dashes), a vertical line at the animation time, and a legend laid out under the panels in as
// many columns as fit whole. Without anything to plot it shows a centred message instead.

#include "widgets/plots/analysis_plot.h"

#include <QPen>

#include <array>
#include <limits>

class QCPAxisRect;
class QCPItemStraightLine;
class QCPLayoutGrid;
class QCPMarginGroup;
class QLabel;

namespace fieldlab {

/// One component of one integrator's run.
struct TimeSeriesCurve {
    QString name; ///< "rk4  h = 0.1: x"
    QPen pen;     ///< the integrator's pen (integratorPen)
    int panel = 0;
    bool diverged = false; ///< the run did not end well: drawn, but the scales ignore it
    QVector<double> t, value;
};

/// One stacked panel: a component's value axis.
struct TimeSeriesPanel {
    QString label;                ///< "θ", "x (m)"
    bool log = false;             ///< a logarithmic value axis (points ≤ 0 are left out)
    std::array<double, 2> range{-1, 1}; ///< shown while the panel has no finite sample
};

/// A legend entry: an integrator's label in its pen.
struct TimeSeriesKey {
    QString name;
    QPen pen;
};

struct TimeSeriesContent {
    QString title;
    QString timeLabel = QStringLiteral("t");
    bool logT = false;
    std::array<double, 2> timeRange{0, 1}; ///< shown while no run has a sample (the scene's span)
    std::vector<TimeSeriesPanel> panels;    ///< at least one
    std::vector<TimeSeriesCurve> curves;
    std::vector<TimeSeriesKey> keys;
};

class TimeSeriesPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit TimeSeriesPlot(QWidget *parent = nullptr);

    /// Replaces the panels, curves and legend, and shows the plot.
    void setContent(const TimeSeriesContent &content);
    /// Hides the plot and shows text, centred, in its place ("click a seed").
    void showMessage(const QString &text);
    /// The message shown instead of the plot, or empty while the plot is shown.
    QString message() const;

    /// Moves the time line to t (NaN hides it: whole trajectories are shown).
    void setTime(double t);
    /// Where the time line stands (NaN when hidden).
    double markedTime() const { return m_time; }

    int panelCount() const { return int(m_panels.size()); }
    /// Panel k's axes (its t axis is axis(atBottom), its value axis axis(atLeft)).
    QCPAxisRect *panel(int k) const { return m_panels[std::size_t(k)]; }

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    /// As many panels as asked, the first being the plot's own axis rectangle.
    void setPanelCount(int count);
    /// The legend shown in the layout's row under the panels, or hidden and out of the layout.
    void placeLegend(bool shown);
    /// Fits each panel's value axis to its curves and the shared t axis to all of them.
    void fitRanges(const TimeSeriesContent &content);
    /// Ticks far enough apart for their labels, and the legend in as many columns as fit whole.
    void layOutForWidth();
    void placeTimeLine();

    QCPLayoutGrid *m_body = nullptr; ///< the stacked panels
    std::vector<QCPAxisRect *> m_panels;
    QCPMarginGroup *m_margins = nullptr;
    std::vector<QCPItemStraightLine *> m_timeLines; ///< one per panel
    QLabel *m_message = nullptr;
    QString m_title; ///< in full (the shown one is elided to the width)
    double m_time = std::numeric_limits<double>::quiet_NaN();
};

} // namespace fieldlab
