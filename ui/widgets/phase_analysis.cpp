#include "widgets/phase_analysis.h"

#include "fieldlab/scene_file.h"
#include "render/view_transform.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>

namespace fieldlab {

struct PhaseAnalysis::Job {
    Scene scene;
    PhaseRequest request;
    std::atomic<bool> cancel{false};
    PhasePortrait portrait;
    double seconds = 0;
};

namespace {

/// What the layers depend on, as text: the field, the view, the seeds, t0, the span (manifolds)
/// and the request. Integrators, colours and the other show flags do not count.
std::string keyOf(const Scene &scene, const ViewDef &searched, const PhaseRequest &request)
{
    Scene reduced;
    reduced.field = scene.field;
    reduced.view = searched;
    reduced.seeds = scene.seeds;
    reduced.time = scene.time;
    reduced.show = {};
    reduced.show.nullclines = request.nullclines;
    reduced.show.equilibria = request.equilibria;
    reduced.show.manifolds = request.manifolds;
    reduced.show.periods = request.periods;
    return serializeScene(reduced);
}

} // namespace

PhaseAnalysis::PhaseAnalysis(QObject *parent) : QObject(parent)
{
    // One search at a time: a newer one supersedes the running one, which is cancelled.
    m_pool.setMaxThreadCount(1);
}

PhaseAnalysis::~PhaseAnalysis()
{
    if (m_running)
        m_running->cancel = true;
    m_pool.waitForDone();
}

void PhaseAnalysis::setScene(const Scene &scene)
{
    const PhaseRequest request = PhaseRequest::shownBy(scene.show);
    if (!request.any()) {
        if (m_running)
            m_running->cancel = true;
        m_running.reset();
        m_key.clear();
        if (m_portrait) {
            m_portrait.reset();
            emit portraitChanged();
        }
        return;
    }
    if (std::holds_alternative<ParticlesDef>(scene.field)) {
        if (m_running)
            m_running->cancel = true;
        m_running.reset();
        m_key.clear();
        m_portrait.reset();
        emit portraitChanged();
        emit problemReported(tr("Nullclines, equilibria and periods are not computed for particle scenes."));
        return;
    }
    // The region the canvas shows, as ViewTransform maps it.
    const ViewDef searched = equalScales(scene) ? ViewTransform::equalScaled(scene.view, m_plotSize) : scene.view;
    std::string key;
    try {
        key = keyOf(scene, searched, request);
    } catch (const std::exception &e) {
        emit problemReported(tr("Phase plane: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    if (key == m_key)
        return;
    if (m_running)
        m_running->cancel = true;
    m_key = key;
    auto job = std::make_shared<Job>();
    job->scene = scene;
    job->scene.view = searched;
    job->request = request;
    m_running = job;
    ++m_started;
    QPointer<PhaseAnalysis> self(this);
    m_pool.start([self, job] {
        QElapsedTimer clock;
        clock.start();
        try {
            const std::unique_ptr<System> field = buildSystem(job->scene.field);
            job->portrait = computePhasePortrait(*field, job->scene, job->request, &job->cancel);
        } catch (const std::exception &e) {
            job->portrait.message = e.what();
        }
        job->seconds = double(clock.nsecsElapsed()) * 1e-9;
        if (job->cancel)
            return;
        QMetaObject::invokeMethod(
            self.data(),
            [self, job] {
                if (self)
                    self->deliver(job);
            },
            Qt::QueuedConnection);
    });
}

void PhaseAnalysis::deliver(const std::shared_ptr<Job> &job)
{
    if (job != m_running || job->cancel)
        return; // superseded while it was queued
    m_running.reset();
    m_lastSeconds = job->seconds;
    m_portrait = std::make_shared<const PhasePortrait>(std::move(job->portrait));
    emit portraitChanged();
    if (!m_portrait->message.empty())
        emit problemReported(tr("Phase plane: %1").arg(QString::fromStdString(m_portrait->message)));
}

void PhaseAnalysis::waitForIdle()
{
    m_pool.waitForDone();
    if (m_running)
        deliver(m_running);
}

} // namespace fieldlab
