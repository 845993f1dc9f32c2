#include "widgets/time_series_dock.h"

#include "render/integrator_pen.h"
#include "render/run_status_label.h"
#include "render/scene_renderer.h"

#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

constexpr double kPenWidth = 2.0;

/// The span the runs cover: t0 to t1, reversed or both ways as the scene's direction says.
std::array<double, 2> timeSpan(const TimeDef &time)
{
    const double span = time.t1 - time.t0;
    switch (time.direction) {
    case TimeDirection::Backward:
        return {time.t0 - span, time.t0};
    case TimeDirection::Both:
        return {time.t0 - std::abs(span), time.t0 + std::abs(span)};
    case TimeDirection::OneWay:
        break;
    }
    return {time.t0, time.t1};
}

/// Component c of every sample of a run, with its times.
TimeSeriesCurve componentCurve(const RunOutcome &run, int c, int panel, const QString &name, const QPen &pen)
{
    const Trajectory &trajectory = run.trajectory;
    TimeSeriesCurve curve;
    curve.name = name;
    curve.pen = pen;
    curve.panel = panel;
    curve.diverged = run.result.status != RunStatus::Ok;
    if (curve.diverged) { // thin and faint, as the canvas draws it: it must not flood the panel
        curve.pen.setWidthF(1.0);
        QColor faint = curve.pen.color();
        faint.setAlphaF(0.6f);
        curve.pen.setColor(faint);
    }
    const std::size_t n = std::size_t(trajectory.dimension);
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
        curve.t << trajectory.times[k];
        curve.value << trajectory.states[k * n + std::size_t(c)];
    }
    return curve;
}

} // namespace

bool logTimeAxis(const Scene &scene)
{
    return scene.time.frames == FrameSpacing::Geometric;
}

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

void TimeSeriesDock::selectParticleNear(const QPointF &world)
{
    if (m_scene == nullptr || m_engine == nullptr)
        return;
    const auto *particles = std::get_if<ParticlesDef>(&m_scene->field);
    if (particles == nullptr || particles->particles.empty())
        return;
    // Where the canvas draws them now: each run's state at the animation time (its last sample
    // when whole paths are shown), or where they start while nothing is solved.
    std::vector<Vector> states;
    for (const auto &[key, outcome] : m_engine->outcomes()) {
        const Trajectory &trajectory = outcome->trajectory;
        if (trajectory.size() == 0)
            continue;
        const double t = std::isfinite(m_plot->markedTime()) ? m_plot->markedTime() : trajectory.times.back();
        Vector state;
        if (!SceneRenderer::stateAt(trajectory, t, state))
            state = trajectory.state(trajectory.size() - 1);
        states.push_back(std::move(state));
    }
    const auto dim = std::size_t(particles->dimension); // a 3-D scene: its x–y projection, as drawn
    if (states.empty()) {
        Vector start(Eigen::Index(dim * particles->particles.size()));
        for (std::size_t i = 0; i < particles->particles.size(); ++i) {
            start[Eigen::Index(dim * i)] = particles->particles[i].x[0];
            start[Eigen::Index(dim * i + 1)] = particles->particles[i].x[1];
        }
        states.push_back(std::move(start));
    }
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const Vector &state : states)
        for (std::size_t i = 0; i < particles->particles.size() && Eigen::Index(dim * i + 1) < state.size(); ++i) {
            const double d = std::hypot(state[Eigen::Index(dim * i)] - world.x(), state[Eigen::Index(dim * i + 1)] - world.y());
            if (std::isfinite(d) && d < best) {
                best = d;
                nearest = int(i);
            }
        }
    if (nearest < 0 || nearest == m_particle)
        return;
    m_particle = nearest;
    m_particleScene = QString::fromStdString(m_scene->title);
    refresh();
}

void TimeSeriesDock::setAnimationTime(double t) { m_plot->setTime(t); }

std::vector<TimeSeriesKey> TimeSeriesDock::integratorKeys(const Scene &scene, std::size_t seed) const
{
    std::vector<TimeSeriesKey> keys;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        if (!scene.integrators[i].enabled)
            continue;
        QString label = SceneRenderer::integratorLabel(scene.integrators[i]);
        // As the canvas's legend says it: how a run that did not end well ended.
        const auto run = m_engine->outcomes().find({i, seed});
        if (run != m_engine->outcomes().end() && run->second->result.status != RunStatus::Ok)
            label += QStringLiteral("  (%1)").arg(runStatusLabel(run->second->result.status));
        keys.push_back({label, integratorPen(scene.integrators, i, kPenWidth)});
    }
    return keys;
}

void TimeSeriesDock::refresh()
{
    if (m_scene == nullptr || m_engine == nullptr)
        return;
    const Scene &scene = *m_scene;
    if (const auto *particles = std::get_if<ParticlesDef>(&scene.field)) {
        if (particles->particles.empty())
            m_plot->showMessage(tr("This scene has no particles to plot against t."));
        else
            m_plot->setContent(particleContent(scene, *particles));
        return;
    }
    if (scene.seeds.empty()) {
        m_plot->showMessage(tr("Click a seed to plot it against t. This scene has none yet: click in the plane to place one."));
        return;
    }
    m_plot->setContent(seedContent(scene, m_seed < int(scene.seeds.size()) ? m_seed : 0));
}

TimeSeriesContent TimeSeriesDock::seedContent(const Scene &scene, int seed) const
{
    TimeSeriesContent content;
    content.title = tr("Seed %1 against t").arg(seed + 1);
    content.logT = logTimeAxis(scene);
    content.timeRange = timeSpan(scene.time);
    content.keys = integratorKeys(scene, std::size_t(seed));
    // The drawn components, one panel each: their own scales (θ and ω differ), log where the view is.
    std::vector<int> components;
    for (int a = 0; a < 2; ++a) {
        const int c = scene.view.axes[std::size_t(a)];
        if (a == 1 && c == components.front())
            continue;
        components.push_back(c);
        content.panels.push_back({m_names.value(c, QStringLiteral("x%1").arg(c + 1)), scene.view.logScale[std::size_t(a)],
                                  a == 0 ? scene.view.x : scene.view.y});
    }
    for (const auto &[key, outcome] : m_engine->outcomes()) {
        const auto [i, j] = key;
        if (int(j) != seed || i >= scene.integrators.size() || !scene.integrators[i].enabled)
            continue;
        const QPen pen = integratorPen(scene.integrators, i, kPenWidth);
        const QString label = SceneRenderer::integratorLabel(scene.integrators[i]);
        for (std::size_t p = 0; p < components.size(); ++p)
            if (components[p] < outcome->trajectory.dimension)
                content.curves.push_back(componentCurve(*outcome, components[p], int(p),
                                                        tr("%1: %2", "integrator: component").arg(label, content.panels[p].label), pen));
    }
    return content;
}

TimeSeriesContent TimeSeriesDock::particleContent(const Scene &scene, const ParticlesDef &particles)
{
    const int count = int(particles.particles.size());
    // A new scene starts from its first free particle (a pinned one only sits still).
    if (m_particleScene != QString::fromStdString(scene.title) || m_particle < 0 || m_particle >= count) {
        m_particle = 0;
        for (int i = count - 1; i >= 0; --i)
            if (!particles.particles[std::size_t(i)].fixed)
                m_particle = i;
        m_particleScene = QString::fromStdString(scene.title);
    }
    const int p = m_particle;
    TimeSeriesContent content;
    content.title = particles.particles[std::size_t(p)].fixed ? tr("Particle %1 (pinned) against t").arg(p + 1)
                                                              : tr("Particle %1 against t").arg(p + 1);
    content.timeLabel = QStringLiteral("t (s)");
    content.timeRange = timeSpan(scene.time);
    content.keys = integratorKeys(scene, 0);
    // X = (x₁, y₁[, z₁], …, vx₁, vy₁[, vz₁], …): particle p's position at dp, its velocity at dN + dp
    // (d = 2 or 3; in 3-D all three of each: x, y, z, vx, vy, vz).
    const int d = particles.dimension;
    std::vector<int> components;
    for (const int base : {d * p, d * count + d * p})
        for (int k = 0; k < d; ++k)
            components.push_back(base + k);
    content.panels = {{QStringLiteral("x (m)"), false, scene.view.x}, {QStringLiteral("y (m)"), false, scene.view.y}};
    if (d == 3)
        content.panels.push_back({QStringLiteral("z (m)"), false, scene.view.x});
    content.panels.push_back({QStringLiteral("vx (m/s)"), false, {-1, 1}});
    content.panels.push_back({QStringLiteral("vy (m/s)"), false, {-1, 1}});
    if (d == 3)
        content.panels.push_back({QStringLiteral("vz (m/s)"), false, {-1, 1}});
    for (const auto &[key, outcome] : m_engine->outcomes()) {
        const std::size_t i = key.first;
        if (i >= scene.integrators.size() || !scene.integrators[i].enabled || outcome->trajectory.dimension != 2 * d * count)
            continue;
        const QPen pen = integratorPen(scene.integrators, i, kPenWidth);
        const QString label = SceneRenderer::integratorLabel(scene.integrators[i]);
        for (std::size_t k = 0; k < components.size(); ++k)
            content.curves.push_back(componentCurve(*outcome, components[k], int(k),
                                                    tr("%1: %2", "integrator: component").arg(label, content.panels[k].label), pen));
    }
    return content;
}

} // namespace fieldlab
