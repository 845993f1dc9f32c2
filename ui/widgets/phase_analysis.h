#pragma once
// The phase-plane layers of the window's scene (nullclines, equilibria, saddle manifolds, periods
// of closed orbits), computed off the UI thread only while a layer is shown, the stale search
// cancelled as soon as the field, its parameters, the view or the seeds change.

#include "fieldlab/phase_portrait.h"

#include <QObject>
#include <QSizeF>
#include <QThreadPool>

#include <atomic>
#include <memory>
#include <string>

namespace fieldlab {

class PhaseAnalysis : public QObject {
    Q_OBJECT

public:
    explicit PhaseAnalysis(QObject *parent = nullptr);
    ~PhaseAnalysis() override;

    /// The scene changed: the layers it shows are recomputed if what they depend on changed.
    void setScene(const Scene &scene);
    /// The canvas's plot, in pixels: at equal scales the layers are searched over all that it
    /// shows (the view grown on its short side), not only over the scene's view. Takes effect at
    /// the next setScene.
    void setPlotSize(const QSizeF &plot) { m_plotSize = plot; }
    /// The latest finished layers (kept while newer ones compute), or null when none is shown.
    const PhasePortrait *portrait() const { return m_portrait.get(); }
    /// The same layers, shared: kept alive by the holder when newer ones replace them (an export).
    std::shared_ptr<const PhasePortrait> sharedPortrait() const { return m_portrait; }
    /// A search is in flight.
    bool busy() const { return m_running != nullptr; }
    /// Searches started since construction (tests count what a change recomputed).
    int started() const { return m_started; }
    /// Wall time of the last finished search, s.
    double lastSeconds() const { return m_lastSeconds; }
    /// Blocks until the search in flight has ended and delivers it (tests).
    void waitForIdle();

signals:
    /// New layers arrived (or the layers were switched off): the canvas repaints.
    void portraitChanged();
    /// What could not be computed, in words, for the status bar.
    void problemReported(const QString &message);

private:
    struct Job;
    void deliver(const std::shared_ptr<Job> &job);

    QThreadPool m_pool;
    std::shared_ptr<const PhasePortrait> m_portrait;
    std::shared_ptr<Job> m_running;
    std::string m_key; ///< what the current (or running) layers were computed from
    QSizeF m_plotSize;
    int m_started = 0;
    double m_lastSeconds = 0;
};

} // namespace fieldlab
