#include "widgets/compute_engine.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_solver.h"

#include <QMetaObject>
#include <QPointer>
#include <QRunnable>

namespace fieldlab {

struct ComputeEngine::Job {
    std::size_t integrator = 0, seed = 0;
    RunControl control;
};

ComputeEngine::ComputeEngine(QObject *parent) : QObject(parent)
{
    // Every core integrates: the UI thread only receives results and paints.
    m_pool.setMaxThreadCount(std::max(1, QThread::idealThreadCount()));
}

ComputeEngine::~ComputeEngine()
{
    cancelAll();
    m_pool.waitForDone();
}

void ComputeEngine::cancelAll()
{
    cancelWhere([](std::size_t, std::size_t) { return true; });
}

void ComputeEngine::waitForIdle() { m_pool.waitForDone(); }

void ComputeEngine::cancelWhere(const std::function<bool(std::size_t, std::size_t)> &match)
{
    for (auto it = m_running.begin(); it != m_running.end();) {
        if (match(it->first.first, it->first.second)) {
            it->second->control.cancel = true;
            it = m_running.erase(it);
            --m_pending;
        } else {
            ++it;
        }
    }
}

void ComputeEngine::start(std::size_t integrator, std::size_t seed)
{
    auto job = std::make_shared<Job>();
    job->integrator = integrator;
    job->seed = seed;
    m_running[{integrator, seed}] = job;
    ++m_pending;
    ++m_started;
    ++m_total;
    // Everything the job needs is copied: the UI may change the scene while it runs.
    const Scene scene = m_scene;
    QPointer<ComputeEngine> self(this);
    m_pool.start([self, job, scene] {
        auto outcome = std::make_shared<RunOutcome>();
        try {
            const std::unique_ptr<System> system = buildSystem(scene.field);
            const std::vector<std::vector<double>> starts = initialStates(scene);
            const IntegratorDef &integrator = scene.integrators[job->integrator];
            const std::vector<double> &x0 = starts[job->seed];
            const InitialValueProblem ivp{scene.time.t0, scene.time.t1,
                                          Eigen::Map<const Vector>(x0.data(), Eigen::Index(x0.size()))};
            outcome->result = integrate(*system, integrator.solver, ivp, displayOutput(scene, integrator),
                                        outcome->trajectory, &job->control);
        } catch (const std::exception &e) {
            outcome->result.status = RunStatus::InvalidInput;
            outcome->result.message = e.what();
        }
        if (job->control.cancel)
            return;
        QMetaObject::invokeMethod(
            self.data(),
            [self, job, outcome] {
                if (self)
                    self->deliver(job, outcome);
            },
            Qt::QueuedConnection);
    });
}

void ComputeEngine::deliver(std::shared_ptr<Job> job, std::shared_ptr<RunOutcome> outcome)
{
    const auto key = std::make_pair(job->integrator, job->seed);
    const auto it = m_running.find(key);
    if (it == m_running.end() || it->second != job)
        return; // superseded while it ran
    m_running.erase(it);
    --m_pending;
    ++m_done;
    m_outcomes[key] = std::move(outcome);
    emit runFinished(key.first, key.second);
    emit progressChanged(m_done, m_total);
    if (m_pending == 0) {
        m_done = m_total = 0;
        emit allFinished();
    }
}

void ComputeEngine::setScene(const Scene &scene)
{
    cancelAll();
    m_scene = scene;
    m_outcomes.clear();
    m_done = m_total = 0;
    std::size_t starts = 0;
    try {
        starts = initialStates(scene).size();
    } catch (const std::exception &) {
        starts = 0;
    }
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        if (scene.integrators[i].enabled)
            for (std::size_t j = 0; j < starts; ++j)
                start(i, j);
    if (m_pending == 0)
        emit allFinished();
}

void ComputeEngine::updateSeed(const Scene &scene, std::size_t seed)
{
    m_scene = scene;
    cancelWhere([seed](std::size_t, std::size_t j) { return j == seed; });
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        m_outcomes.erase({i, seed});
        if (scene.integrators[i].enabled)
            start(i, seed);
    }
}

void ComputeEngine::removeSeed(const Scene &scene, std::size_t seed)
{
    // Runs in flight for later seeds would land on the wrong index: restart them.
    cancelWhere([seed](std::size_t, std::size_t j) { return j >= seed; });
    std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>> shifted;
    for (auto &[key, outcome] : m_outcomes) {
        if (key.second == seed)
            continue;
        shifted[{key.first, key.second > seed ? key.second - 1 : key.second}] = outcome;
    }
    m_outcomes = std::move(shifted);
    m_scene = scene;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        for (std::size_t j = seed; j < scene.seeds.size(); ++j)
            if (scene.integrators[i].enabled && m_outcomes.count({i, j}) == 0)
                start(i, j);
    if (m_pending == 0)
        emit allFinished();
}

void ComputeEngine::updateIntegrator(const Scene &scene, std::size_t integrator)
{
    m_scene = scene;
    cancelWhere([integrator](std::size_t i, std::size_t) { return i == integrator; });
    for (auto it = m_outcomes.begin(); it != m_outcomes.end();)
        it = it->first.first == integrator ? m_outcomes.erase(it) : std::next(it);
    if (integrator < scene.integrators.size() && scene.integrators[integrator].enabled) {
        const std::size_t starts = initialStates(scene).size();
        for (std::size_t j = 0; j < starts; ++j)
            start(integrator, j);
    }
    if (m_pending == 0)
        emit allFinished();
}

} // namespace fieldlab
