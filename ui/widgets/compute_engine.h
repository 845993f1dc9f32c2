#pragma once
// Integrates a scene off the UI thread: one job per (integrator, seed) and one reference (exact or
// tight) curve per seed, stale work cancelled the moment anything changes, results delivered as they
// arrive. The GUI integrates a copy: the jobs of one change share an immutable snapshot of the
// scene, and each builds its own field from it.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"
#include "fieldlab/stability_check.h"
#include "render/render_input.h"

#include <QHash>
#include <QObject>
#include <QThreadPool>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

namespace fieldlab {

/// What a run produced, shared with the renderer (immutable once delivered).
struct RunOutcome {
    Trajectory trajectory;
    RunResult result;
    /// Each accepted step's hλ against the method's region, checked for every run (the panel's ⚠).
    StabilityReport stability;
    /// Names this outcome's trajectory for the canvas's caches (RenderRun::id): set at delivery, unique.
    std::uint64_t id = 0;
};

class ComputeEngine : public QObject {
    Q_OBJECT

public:
    explicit ComputeEngine(QObject *parent = nullptr);
    ~ComputeEngine() override;

    /// A new scene (or a new field, parameters, time span): everything is recomputed.
    void setScene(const Scene &scene);
    /// Only seed j changed (moved, added): its runs are recomputed.
    void updateSeed(const Scene &scene, std::size_t seed);
    /// A seed was removed: runs of later seeds shift down; nothing is recomputed.
    void removeSeed(const Scene &scene, std::size_t seed);
    /// A seed was inserted at index seed (an undone removal): later seeds' runs shift up, only its
    /// own are computed.
    void insertSeed(const Scene &scene, std::size_t seed);
    /// Only integrator i changed: its runs are recomputed.
    void updateIntegrator(const Scene &scene, std::size_t integrator);

    /// The finished runs, by (integrator, seed).
    const std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>> &outcomes() const
    {
        return m_outcomes;
    }
    /// The exact (or reference) curve of each seed whose solve has finished (empty: none exists).
    const std::map<std::size_t, std::shared_ptr<const Trajectory>> &references() const { return m_references; }
    /// The reference curve of seed j, or null while it computes (or for particle scenes).
    const Trajectory *reference(std::size_t seed) const;

    /// What the renderer draws of the finished work: every run and each seed's reference curve
    /// (pointers into this engine, valid until its next change).
    RenderInput renderInput(const Scene &scene, const System *field, double time) const;

    /// Runs (and reference solves) still computing.
    int pending() const { return m_pending; }
    /// Runs started since construction (tests count what a change recomputed).
    int started() const { return m_started; }
    /// Cancels everything in flight.
    void cancelAll();
    /// Blocks until every job has ended (tests, shutdown).
    void waitForIdle();
    /// How many worker threads run the jobs (default: one per core). One gives the same work on
    /// one core, the reference of fieldlab-bench-ui's speed-up.
    void setWorkerThreads(int count);

signals:
    void runFinished(std::size_t integrator, std::size_t seed);
    void referenceFinished(std::size_t seed);
    void allFinished();
    void progressChanged(int done, int total);

private:
    struct Job;
    struct Snapshot;
    /// The integrator index of a reference job (in m_running only).
    static constexpr std::size_t kReference = std::size_t(-1);

    void takeSnapshot(const Scene &scene);
    void start(std::size_t integrator, std::size_t seed);
    void startReference(std::size_t seed);
    /// Seeds from first on take the index renumber(j) (none: dropped); what then lacks an outcome is computed.
    void renumberSeeds(const Scene &scene, std::size_t first,
                       const std::function<std::optional<std::size_t>(std::size_t)> &renumber);
    void cancelWhere(const std::function<bool(std::size_t, std::size_t)> &match);
    /// A worker's finished job, to the UI thread: into the inbox, and one queued call to empty it if
    /// none is on its way (600 runs make a few dozen deliveries instead of 600).
    void post(std::shared_ptr<Job> job, std::shared_ptr<RunOutcome> outcome);
    /// Delivers everything in the inbox, in the order the jobs finished.
    void deliverInbox();
    void deliver(std::shared_ptr<Job> job, std::shared_ptr<RunOutcome> outcome);
    void finishDelivery();

    std::shared_ptr<const Snapshot> m_snapshot;
    QThreadPool m_pool;
    std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>> m_outcomes;
    std::map<std::size_t, std::shared_ptr<const Trajectory>> m_references;
    std::map<std::size_t, std::uint64_t> m_referenceIds; ///< RenderInput::exactIds of m_references
    std::uint64_t m_lastId = 0;                          ///< the last id given to a delivered curve
    /// The 3-D view's box (RenderInput::box3d) and what it was scanned from: view.3d's axes and
    /// the delivered runs' ids, or while none has arrived the snapshot whose starts (the seeds, a
    /// particle scene's particles) it spans. Scanned again only when one of them changed, not on
    /// every paint, mouse move or click. Written by renderInput without a lock: the UI thread's alone.
    struct BoxCache {
        bool valid = false;
        std::array<int, 3> axes{};
        std::vector<std::uint64_t> ids;
        std::weak_ptr<const void> snapshot; ///< compared by owner: a new snapshot at a freed one's address is not it
        Box3d box{};
    };
    mutable BoxCache m_box;
    std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<Job>> m_running;
    int m_pending = 0, m_total = 0, m_done = 0, m_started = 0;
    std::mutex m_inboxMutex; ///< guards m_inbox and m_deliveryPosted (workers and the UI thread)
    std::vector<std::pair<std::shared_ptr<Job>, std::shared_ptr<RunOutcome>>> m_inbox;
    bool m_deliveryPosted = false;
};

} // namespace fieldlab
