#pragma once
// The analysis dock: a tab per plot (accuracy against cost, convergence, error and step size
// along t, invariant drift, stability region), each computed off the UI thread and only while it
// is the visible tab; a change of the scene makes everything stale and cancels what it can.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"
#include "fieldlab/stability_function.h"

#include <QDockWidget>
#include <QFutureWatcher>

#include <memory>
#include <vector>

class QComboBox;
class QTabWidget;

namespace fieldlab {

class AccuracyCostPlot;
class AnalysisPlot;
class ConvergencePlot;
class InvariantDriftPlot;
class StabilityRegionPlot;
class StepSizePlot;
class TrajectoryErrorPlot;
struct SweepAnalysis;
struct TrajectoryAnalysis;
struct StabilityAnalysis;

class AnalysisDock : public QDockWidget {
    Q_OBJECT

public:
    enum Tab { AccuracyTab, ConvergenceTab, ErrorTab, StepSizeTab, InvariantTab, StabilityTab };
    Q_ENUM(Tab)

    explicit AnalysisDock(QWidget *parent = nullptr);
    ~AnalysisDock() override;

    AccuracyCostPlot *accuracyPlot() const { return m_accuracy; }
    ConvergencePlot *convergencePlot() const { return m_convergence; }
    TrajectoryErrorPlot *errorPlot() const { return m_error; }
    StepSizePlot *stepSizePlot() const { return m_steps; }
    InvariantDriftPlot *invariantPlot() const { return m_invariant; }
    StabilityRegionPlot *stabilityPlot() const { return m_stability; }
    AnalysisPlot *plot(Tab tab) const;

    Tab currentTab() const;
    void setCurrentTab(Tab tab);

    /// Work started since construction, by kind (tests count what a change and a tab computed).
    int sweepsStarted() const { return m_sweepsStarted; }
    int trajectoryRunsStarted() const { return m_trajectoriesStarted; }

public slots:
    /// Any change of the scene: every tab is stale, work in flight is cancelled or dropped.
    void setScene(const fieldlab::Scene &scene);
    /// The seed the plots follow (default 0).
    void setSeed(int seed);
    /// The integrator whose stability region is drawn (a row of the integrators panel).
    void setSelectedIntegrator(int integrator);
    /// The animation time: the Stability tab shows hλ of the selected run's step there, live.
    void setAnimationTime(double t);
    /// Asks for a file and exports the visible plot (PNG, SVG or PDF).
    void exportCurrentPlot();

signals:
    /// A tab's plot shows new results.
    void tabUpdated(fieldlab::AnalysisDock::Tab tab);

private:
    /// On the first showing in a window's dock area: at least a usable plot (about 45 % of the
    /// window's width, at most 680 px, and 60 % of its height), not the strip the area would leave.
    void openAtUsableSize();
    void refresh();
    bool tabVisible(Tab tab) const;
    void startSweep();
    void startTrajectories();
    void startStability();
    void showSweep();
    void showTrajectories();
    void showStability();
    void showStabilityAnalysis(const StabilityAnalysis &analysis);

    QTabWidget *m_tabs;
    QComboBox *m_costAxis;
    QComboBox *m_integratorChoice; ///< whose stability region is drawn
    AccuracyCostPlot *m_accuracy;
    ConvergencePlot *m_convergence;
    TrajectoryErrorPlot *m_error;
    StepSizePlot *m_steps;
    InvariantDriftPlot *m_invariant;
    StabilityRegionPlot *m_stability;

    std::shared_ptr<const Scene> m_scene;
    int m_seed = 0;
    int m_selected = 0;
    double m_time = 0;
    /// Bumped by every change: results of an older generation are dropped.
    int m_generation = 0;
    int m_sweepGeneration = -1, m_trajectoryGeneration = -1; ///< what is shown or computing
    int m_sweepsStarted = 0, m_trajectoriesStarted = 0;
    std::shared_ptr<RunControl> m_trajectoryControl;
    QFutureWatcher<std::shared_ptr<SweepAnalysis>> m_sweepWatcher;
    QFutureWatcher<std::shared_ptr<TrajectoryAnalysis>> m_trajectoryWatcher;
    QFutureWatcher<std::shared_ptr<StabilityAnalysis>> m_stabilityWatcher;
    std::shared_ptr<const TrajectoryAnalysis> m_trajectories;
    bool m_stabilityPending = false; ///< a request came while one was computing
    bool m_sized = false;            ///< openAtUsableSize has run
};

} // namespace fieldlab
