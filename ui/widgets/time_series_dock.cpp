#include "widgets/time_series_dock.h"

#include "render/integrator_pen.h"
#include "render/scene_renderer.h"

namespace fieldlab {

TimeSeriesDock::TimeSeriesDock(QWidget *parent) : QDockWidget(tr("Time series"), parent), m_plot(new TimeSeriesPlot(this))
{
    setObjectName(QStringLiteral("time-series"));
    setWidget(m_plot);
}

void TimeSeriesDock::setSources(const Scene *scene, const ComputeEngine *engine)
{
    m_scene = scene;
    m_engine = engine;
    refresh();
}

void TimeSeriesDock::setVariableNames(const QStringList &names) { m_names = names; }

void TimeSeriesDock::selectSeed(int seed)
{
    if (seed == m_seed || seed < 0)
        return;
    m_seed = seed;
    refresh();
}

void TimeSeriesDock::setAnimationTime(double t) { m_plot->setTime(t); }

void TimeSeriesDock::refresh()
{
    if (m_scene == nullptr || m_engine == nullptr)
        return;
    const Scene &scene = *m_scene;
    if (std::holds_alternative<ParticlesDef>(scene.field)) {
        m_plot->setCurves(tr("Time series: not shown for particle scenes"), {}, false, false);
        return;
    }
    const int seed = m_seed < int(scene.seeds.size()) ? m_seed : 0;
    std::vector<TimeSeriesCurve> curves;
    for (const auto &[key, outcome] : m_engine->outcomes()) {
        const auto [i, j] = key;
        if (int(j) != seed || i >= scene.integrators.size() || !scene.integrators[i].enabled)
            continue;
        const Trajectory &trajectory = outcome->trajectory;
        const QColor color = integratorColor(scene.integrators, i);
        for (int a = 0; a < 2; ++a) {
            const int c = scene.view.axes[std::size_t(a)];
            if (c >= trajectory.dimension)
                continue;
            TimeSeriesCurve curve;
            curve.name = tr("%1: %2", "integrator: component")
                             .arg(SceneRenderer::integratorLabel(scene.integrators[i]), m_names.value(c, QStringLiteral("x%1").arg(c)));
            curve.color = color;
            curve.dashed = a == 1;
            const std::size_t n = std::size_t(trajectory.dimension);
            for (std::size_t k = 0; k < trajectory.size(); ++k) {
                curve.t << trajectory.times[k];
                curve.value << trajectory.states[k * n + std::size_t(c)];
            }
            curves.push_back(std::move(curve));
        }
    }
    // Log axes where the view has them (Robertson): t too when the span starts at 0 or later and
    // covers decades, since its runs take steps from 1e-6 to 1e10.
    const bool logValue = scene.view.logScale[0] || scene.view.logScale[1];
    const bool logT = logValue && scene.time.t0 >= 0 && scene.time.t1 > 1e3;
    m_plot->setCurves(tr("Seed %1 against t").arg(seed + 1), curves, logT, logValue);
}

} // namespace fieldlab
