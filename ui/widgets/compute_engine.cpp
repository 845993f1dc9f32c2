#include "widgets/compute_engine.h"

#include "fieldlab/ballistic_flight.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/scene_solution.h"
#include "render/scene_renderer.h"

#include <QMetaObject>
#include <QRunnable>

#include <optional>
#include <set>
#include <stdexcept>

namespace fieldlab {

struct ComputeEngine::Job {
    std::size_t integrator = 0, seed = 0;
    RunControl control;
};

/// The scene as it was when the jobs were started, with its field built and its initial states
/// worked out once: each job integrates its own clone (a typed field is not parsed and
/// differentiated again per integrator and seed).
struct ComputeEngine::Snapshot {
    Scene scene;
    std::vector<std::vector<double>> starts; ///< empty when the scene has none (or is invalid)
    std::unique_ptr<const System> system;    ///< null when the field cannot be built
    std::string systemProblem;               ///< why, then
    /// Per integrator, worked out once for all its seeds (keptSolver alone scans every integrator
    /// and seed of the scene: once per job it made 600 runs quadratic in the runs).
    std::vector<SolverDef> solvers;          ///< keptSolvers: the step bound of the memory budget (empty: no job runs)
    std::vector<OutputDef> outputs;          ///< displayOutput, every accepted step recorded for the check
    std::vector<bool> showSteps;             ///< whether the picture keeps the step records
};

namespace {

/// Whether kept was taken from owner (by owner, not by address).
bool sameOwner(const std::weak_ptr<const void> &kept, const std::shared_ptr<const void> &owner)
{
    return !kept.owner_before(owner) && !owner.owner_before(kept);
}

/// What a worker thread keeps between its jobs, for the snapshot it ran last: one clone of the
/// field and, per integrator, its method built once for that clone (a ControlledStepper serves any
/// number of runs, each as a fresh build would: startRun). 600 runs made 600 clones and 600 builds.
struct WorkerCache {
    /// The snapshot the rest was made for (weak: the cache never keeps a scene alive; compared by
    /// owner, so a new snapshot at a freed one's address is not mistaken for it).
    std::weak_ptr<const void> snapshot;
    std::unique_ptr<System> system;
    std::vector<std::optional<ControlledStepper>> steppers; ///< built on first use
    std::vector<bool> tried;                                ///< its build was tried (and may have failed)

    /// Made anew when snapshot is not the one it was made for (owner is never empty: a cache that
    /// shares its owner was made for it, and system was cloned then).
    void use(const std::shared_ptr<const void> &owner, const System &field, std::size_t integrators)
    {
        if (sameOwner(snapshot, owner))
            return;
        std::unique_ptr<System> clone = field.clone(); // first: should it throw, the cache is as it was
        steppers.clear(); // before the system they refer to
        system = std::move(clone);
        steppers.resize(integrators);
        tried.assign(integrators, false);
        snapshot = owner;
    }

    /// Integrator i's method for the cached system, or null when it cannot be built (the run then
    /// goes through integrate(), which ends it with the build's message).
    ControlledStepper *stepper(std::size_t i, const SolverDef &solver)
    {
        if (!tried[i]) {
            tried[i] = true;
            steppers[i] = buildMethod(solver, *system);
        }
        return steppers[i] ? &*steppers[i] : nullptr;
    }
};

thread_local WorkerCache t_worker;

} // namespace

void ComputeEngine::takeSnapshot(const Scene &scene)
{
    auto snapshot = std::make_shared<Snapshot>();
    snapshot->scene = scene;
    try {
        snapshot->starts = initialStates(scene);
    } catch (const std::exception &) {
        snapshot->starts.clear(); // the jobs have nothing to start from; the scene's checks say why
    }
    try {
        snapshot->system = buildSystem(scene.field);
    } catch (const std::exception &e) {
        snapshot->systemProblem = e.what();
    }
    // Read by the jobs only, and none runs without a start and a field: the estimate they are cut
    // from would throw here, on the UI thread (an unknown preset has no dimension, particles that
    // cannot be built have no start).
    if (!snapshot->starts.empty() && snapshot->system)
        snapshot->solvers = keptSolvers(scene);
    for (const IntegratorDef &integrator : scene.integrators) {
        OutputDef output = displayOutput(scene, integrator);
        snapshot->showSteps.push_back(output.recordSteps);
        output.recordSteps = true; // the stability check reads every accepted step
        snapshot->outputs.push_back(output);
    }
    m_snapshot = std::move(snapshot);
}

const Trajectory *ComputeEngine::reference(std::size_t seed) const
{
    const auto it = m_references.find(seed);
    return it == m_references.end() ? nullptr : it->second.get();
}

RenderInput ComputeEngine::renderInput(const Scene &scene, const System *field, double time) const
{
    RenderInput input;
    input.scene = &scene;
    input.field = field;
    input.time = time;
    for (const auto &[key, outcome] : m_outcomes)
        input.runs.push_back({key.first, key.second, &outcome->trajectory, outcome->result.status, outcome->id});
    const std::size_t starts = initialStateCount(scene);
    for (std::size_t j = 0; j < starts; ++j) {
        const Trajectory *curve = reference(j);
        input.exact.push_back(curve != nullptr && curve->size() > 0 ? curve : nullptr);
        const auto id = m_referenceIds.find(j);
        input.exactIds.push_back(id == m_referenceIds.end() ? 0 : id->second);
    }
    if (view3dActive(scene)) {
        std::vector<std::uint64_t> ids;
        ids.reserve(input.runs.size());
        for (const RenderRun &run : input.runs)
            ids.push_back(run.id);
        // Until a run arrives the box spans the starts: the snapshot's scene's (a particle scene's
        // are worked out from its particles), kept until another snapshot replaces it.
        const bool kept = m_box.valid && m_box.axes == scene.view.view3d->axes && m_box.ids == ids &&
                          (!ids.empty() || (m_snapshot != nullptr && sameOwner(m_box.snapshot, m_snapshot)));
        if (!kept)
            m_box = {true, scene.view.view3d->axes, std::move(ids), m_snapshot, SceneRenderer::scanBox3d(input)};
        input.box3d = m_box.box;
    }
    return input;
}

ComputeEngine::ComputeEngine(QObject *parent) : QObject(parent)
{
    // Every core integrates: the UI thread only receives results and paints.
    setWorkerThreads(QThread::idealThreadCount());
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

void ComputeEngine::setWorkerThreads(int count) { m_pool.setMaxThreadCount(std::max(1, count)); }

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
    if (integrator != kReference)
        ++m_started;
    ++m_total;
    // The snapshot is shared, never changed: the UI may change the scene while the job runs.
    const std::shared_ptr<const Snapshot> snapshot = m_snapshot;
    // The engine outlives its jobs: its destructor waits for the pool.
    m_pool.start([this, job, snapshot] {
        auto outcome = std::make_shared<RunOutcome>();
        const Scene &scene = snapshot->scene;
        try {
            if (!snapshot->system)
                throw std::invalid_argument(snapshot->systemProblem);
            t_worker.use(snapshot, *snapshot->system, scene.integrators.size());
            const System &system = *t_worker.system;
            if (job->integrator == kReference) {
                outcome->trajectory = exactCurve(system, scene, snapshot->starts[job->seed], &job->control);
            } else {
                const IntegratorDef &integrator = scene.integrators[job->integrator];
                const std::vector<double> &x0 = snapshot->starts[job->seed];
                const Eigen::Map<const Vector> start(x0.data(), Eigen::Index(x0.size()));
                // The scene's direction of time: forward, the span reversed, or both ways joined.
                // The run keeps its samples: bounded by its share of the scene's memory budget.
                const SolverDef &solver = snapshot->solvers[job->integrator];
                const OutputDef &output = snapshot->outputs[job->integrator];
                ControlledStepper *stepper = t_worker.stepper(job->integrator, solver);
                outcome->result = stepper != nullptr
                                      ? integrateInDirection(system, scene, *stepper, start, output, outcome->trajectory,
                                                             &job->control)
                                      : integrateInDirection(system, scene, solver, start, output, outcome->trajectory,
                                                             &job->control);
                explainKeptBound(integrator.solver, solver, outcome->result);
                if (!job->control.cancel && outcome->result.status != RunStatus::InvalidInput)
                    outcome->stability = checkStability(system, solver, outcome->trajectory);
                if (!snapshot->showSteps[job->integrator]) // the records were the check's; the picture does not keep them
                    std::vector<StepRecord>().swap(outcome->trajectory.steps);
            }
        } catch (const std::exception &e) {
            outcome->result.status = RunStatus::InvalidInput;
            outcome->result.message = e.what();
        }
        if (job->control.cancel)
            return;
        post(job, outcome);
    });
}

void ComputeEngine::post(std::shared_ptr<Job> job, std::shared_ptr<RunOutcome> outcome)
{
    bool call = false;
    {
        const std::lock_guard<std::mutex> lock(m_inboxMutex);
        m_inbox.emplace_back(std::move(job), std::move(outcome));
        call = !m_deliveryPosted;
        m_deliveryPosted = true;
    }
    // Queued to the engine's thread; dropped by Qt if the engine is gone by then.
    if (call)
        QMetaObject::invokeMethod(this, [this] { deliverInbox(); }, Qt::QueuedConnection);
}

void ComputeEngine::deliverInbox()
{
    std::vector<std::pair<std::shared_ptr<Job>, std::shared_ptr<RunOutcome>>> arrived;
    {
        const std::lock_guard<std::mutex> lock(m_inboxMutex);
        arrived.swap(m_inbox);
        m_deliveryPosted = false;
    }
    for (auto &[job, outcome] : arrived)
        deliver(std::move(job), std::move(outcome));
}

void ComputeEngine::startReference(std::size_t seed)
{
    // A particle scene has an exact curve only where its closed form is known (ballistic_flight.h):
    // a numerical reference would be a second cloth solve as costly as the runs.
    const auto *particles = std::get_if<ParticlesDef>(&m_snapshot->scene.field);
    if ((particles != nullptr && !hasBallisticClosedForm(*particles)) || seed >= m_snapshot->starts.size())
        return;
    start(kReference, seed);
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
    if (key.first == kReference) {
        m_references[key.second] = std::make_shared<const Trajectory>(std::move(outcome->trajectory));
        m_referenceIds[key.second] = ++m_lastId;
        emit referenceFinished(key.second);
    } else {
        outcome->id = ++m_lastId;
        m_outcomes[key] = std::move(outcome);
        emit runFinished(key.first, key.second);
    }
    emit progressChanged(m_done, m_total);
    finishDelivery();
}

void ComputeEngine::finishDelivery()
{
    if (m_pending == 0) {
        m_done = m_total = 0;
        emit allFinished();
    }
}

void ComputeEngine::setScene(const Scene &scene)
{
    cancelAll();
    takeSnapshot(scene);
    // The old runs and reference curves are freed after the new jobs are queued: the workers
    // start at once instead of after 600 trajectories' destructors (≈ 2e7 instructions on this
    // thread, callgrind).
    auto oldOutcomes = std::exchange(m_outcomes, {});
    auto oldReferences = std::exchange(m_references, {});
    m_referenceIds.clear();
    m_done = m_total = 0;
    const std::size_t starts = m_snapshot->starts.size();
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        if (scene.integrators[i].enabled)
            for (std::size_t j = 0; j < starts; ++j)
                start(i, j);
    // After the runs: the pool is first in, first out, and the runs are what the class watches.
    for (std::size_t j = 0; j < starts; ++j)
        startReference(j);
    oldOutcomes.clear();
    oldReferences.clear();
    finishDelivery();
}

void ComputeEngine::updateSeed(const Scene &scene, std::size_t seed)
{
    takeSnapshot(scene);
    cancelWhere([seed](std::size_t, std::size_t j) { return j == seed; });
    // The old curves stay on screen until their replacements land: erasing them first made a
    // dragged seed's trajectories blink out on every move.
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        if (scene.integrators[i].enabled && seed < m_snapshot->starts.size())
            start(i, seed);
        else
            m_outcomes.erase({i, seed});
    }
    startReference(seed); // none for a particle scene: startReference() decides
}

void ComputeEngine::removeSeed(const Scene &scene, std::size_t seed)
{
    renumberSeeds(scene, seed, [seed](std::size_t j) -> std::optional<std::size_t> {
        if (j == seed)
            return std::nullopt;
        return j > seed ? j - 1 : j;
    });
}

void ComputeEngine::insertSeed(const Scene &scene, std::size_t seed)
{
    renumberSeeds(scene, seed, [seed](std::size_t j) -> std::optional<std::size_t> { return j >= seed ? j + 1 : j; });
}

void ComputeEngine::renumberSeeds(const Scene &scene, std::size_t first,
                                  const std::function<std::optional<std::size_t>(std::size_t)> &renumber)
{
    // Runs in flight for later seeds would land on the wrong index: they restart under their new
    // index (an outcome kept on screen while its replacement ran is stale and is redone too).
    std::set<std::pair<std::size_t, std::size_t>> redo;
    for (const auto &[key, job] : m_running)
        if (key.second >= first)
            if (const auto j = renumber(key.second))
                redo.insert({key.first, *j});
    cancelWhere([first](std::size_t, std::size_t j) { return j >= first; });
    std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>> shifted;
    for (auto &[key, outcome] : m_outcomes)
        if (const auto j = renumber(key.second))
            shifted[{key.first, *j}] = outcome;
    m_outcomes = std::move(shifted);
    std::map<std::size_t, std::shared_ptr<const Trajectory>> shiftedReferences;
    std::map<std::size_t, std::uint64_t> shiftedIds;
    for (auto &[seed, curve] : m_references)
        if (const auto j = renumber(seed)) {
            shiftedReferences[*j] = curve;
            shiftedIds[*j] = m_referenceIds[seed];
        }
    m_references = std::move(shiftedReferences);
    m_referenceIds = std::move(shiftedIds);
    // What has no outcome under its new index (an inserted seed, a restarted run) is computed.
    takeSnapshot(scene);
    const std::size_t starts = m_snapshot->starts.size();
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        for (std::size_t j = first; j < starts; ++j)
            if (scene.integrators[i].enabled && (m_outcomes.count({i, j}) == 0 || redo.count({i, j}) > 0))
                start(i, j);
    for (std::size_t j = first; j < starts; ++j)
        if (m_references.count(j) == 0 || redo.count({kReference, j}) > 0)
            startReference(j);
    finishDelivery();
}

void ComputeEngine::updateIntegrator(const Scene &scene, std::size_t integrator)
{
    takeSnapshot(scene);
    cancelWhere([integrator](std::size_t i, std::size_t) { return i == integrator; });
    const bool enabled = integrator < scene.integrators.size() && scene.integrators[integrator].enabled;
    // As for a moved seed, the old curves stay until the new ones replace them.
    for (auto it = m_outcomes.begin(); it != m_outcomes.end();)
        it = it->first.first == integrator && (!enabled || it->first.second >= m_snapshot->starts.size())
                 ? m_outcomes.erase(it)
                 : std::next(it);
    if (enabled)
        for (std::size_t j = 0; j < m_snapshot->starts.size(); ++j)
            start(integrator, j);
    finishDelivery();
}

} // namespace fieldlab
