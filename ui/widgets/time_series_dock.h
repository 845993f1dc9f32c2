#pragma once
// A dock beside the canvas: what the selected seed or particle does against t, one curve per
// enabled integrator in its own pen, with a line at the animation time (TimeSeriesPlot). A plane
// field shows its two drawn components; a particle scene one particle's x, y, vx and vy (in 3-D also z and vz).

#include "widgets/compute_engine.h"
#include "widgets/plots/time_series_plot.h"

#include <QDockWidget>
#include <QPointF>

namespace fieldlab {

/// Whether the scene's t is read on a log axis: its frames are geometric (time.frames, Robertson's
/// 1e-6 … 1e11), so its time is logarithmic.
bool logTimeAxis(const Scene &scene);

class TimeSeriesDock : public QDockWidget {
    Q_OBJECT

public:
    explicit TimeSeriesDock(QWidget *parent = nullptr);

    /// What the curves come from: the window's scene and its engine (both outlive the dock).
    void setSources(const Scene *scene, const ComputeEngine *engine);
    /// The components' names, in state order (the field's variables).
    void setVariableNames(const QStringList &names);
    int seed() const { return m_seed; }
    /// The particle shown in a particle scene (its index in the scene's list).
    int particle() const { return m_particle; }
    TimeSeriesPlot *plot() const { return m_plot; }

public slots:
    /// Follows seed j (clicked, dragged or hovered on the canvas).
    void selectSeed(int seed);
    /// In a particle scene, follows the particle drawn nearest to world (m) at the animation time.
    void selectParticleNear(const QPointF &world);
    /// Rebuilds the curves from the engine's finished runs.
    void refresh();
    /// Moves the time line (NaN hides it).
    void setAnimationTime(double t);

private:
    TimeSeriesContent seedContent(const Scene &scene, int seed) const;
    TimeSeriesContent particleContent(const Scene &scene, const ParticlesDef &particles);
    /// The legend's entries: every enabled integrator in its pen, with how its run of seed ended
    /// when it did not end well.
    std::vector<TimeSeriesKey> integratorKeys(const Scene &scene, std::size_t seed) const;

    const Scene *m_scene = nullptr;
    const ComputeEngine *m_engine = nullptr;
    QStringList m_names;
    TimeSeriesPlot *m_plot;
    int m_seed = 0;
    int m_particle = -1;     ///< −1: the scene's first free particle
    QString m_particleScene; ///< the scene m_particle was chosen in (another one starts afresh)
};

} // namespace fieldlab
