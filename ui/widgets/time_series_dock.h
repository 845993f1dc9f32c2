#pragma once
// A dock beside the canvas: the drawn components of the selected seed against t, one curve per
// enabled integrator, with a line at the animation time (TimeSeriesPlot).

#include "widgets/compute_engine.h"
#include "widgets/plots/time_series_plot.h"

#include <QDockWidget>

namespace fieldlab {

class TimeSeriesDock : public QDockWidget {
    Q_OBJECT

public:
    explicit TimeSeriesDock(QWidget *parent = nullptr);

    /// What the curves come from: the window's scene and its engine (both outlive the dock).
    void setSources(const Scene *scene, const ComputeEngine *engine);
    /// The components' names, in state order (the field's variables).
    void setVariableNames(const QStringList &names);
    int seed() const { return m_seed; }
    TimeSeriesPlot *plot() const { return m_plot; }

public slots:
    /// Follows seed j (clicked, dragged or hovered on the canvas).
    void selectSeed(int seed);
    /// Rebuilds the curves from the engine's finished runs.
    void refresh();
    /// Moves the time line (NaN hides it).
    void setAnimationTime(double t);

private:
    const Scene *m_scene = nullptr;
    const ComputeEngine *m_engine = nullptr;
    QStringList m_names;
    TimeSeriesPlot *m_plot;
    int m_seed = 0;
};

} // namespace fieldlab
