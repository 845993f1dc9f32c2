#include "widgets/analysis_dock.h"

#include "widgets/plots/accuracy_cost_plot.h"
#include "widgets/plots/convergence_plot.h"
#include "widgets/plots/invariant_drift_plot.h"
#include "widgets/plots/stability_region_plot.h"
#include "widgets/plots/step_size_plot.h"
#include "widgets/plots/trajectory_error_plot.h"
#include "widgets/plots/work_precision_curves.h"

#include "render/integrator_pen.h"

#include "fieldlab/invariant.h"
#include "fieldlab/reference_solution.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/stability_check.h"
#include "fieldlab/trajectory_error.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace fieldlab {

/// The work–precision run of the enabled integrators, each swept around its own setting.
struct SweepAnalysis {
    WorkPrecisionResult result;
    std::vector<CurveStyle> styles;
};

/// Every enabled integrator's run from the seed, at the scene's frames, with its steps.
struct TrajectoryAnalysis {
    std::vector<std::size_t> integrators;  ///< the scene indices of the runs below
    std::vector<Trajectory> runs;
    std::vector<PlotSeries> errors, drift;
    std::vector<StepSeries> steps;
    QString invariantName;                 ///< empty: the scene has no invariant
    std::vector<StabilityReport> stability; ///< each run's steps checked (hλ of every step)
};

/// hλ at the animation time of one integrator's run, its trail, and its method's region when it
/// had to be (re)computed.
struct StabilityAnalysis {
    int generation = 0;
    std::vector<Complex> hLambda;
    std::vector<StepStability> verdicts;
    std::vector<Complex> trail;
    QString note;
    std::shared_ptr<const StabilityRegion> region;
    QString method;
};

namespace {

std::vector<std::size_t> enabledIntegrators(const Scene &scene)
{
    std::vector<std::size_t> list;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        if (scene.integrators[i].enabled)
            list.push_back(i);
    return list;
}

QStringList seriesNames(const Scene &scene, const std::vector<std::size_t> &integrators)
{
    std::vector<std::string> methods;
    for (std::size_t i : integrators)
        methods.push_back(scene.integrators[i].solver.method);
    return uniqueNames(methods);
}

InitialValueProblem problemOf(const Scene &scene, int seed)
{
    const std::vector<std::vector<double>> states = initialStates(scene);
    const std::vector<double> &x0 = states.at(std::size_t(std::clamp(seed, 0, int(states.size()) - 1)));
    return {scene.time.t0, scene.time.t1, Eigen::Map<const Vector>(x0.data(), Eigen::Index(x0.size()))};
}

std::shared_ptr<SweepAnalysis> computeSweep(const Scene &scene, int seed)
{
    auto analysis = std::make_shared<SweepAnalysis>();
    const auto integrators = enabledIntegrators(scene);
    const QStringList names = seriesNames(scene, integrators);
    WorkPrecisionDef def;
    for (std::size_t k = 0; k < integrators.size(); ++k) {
        const IntegratorDef &integrator = scene.integrators[integrators[k]];
        def.methods.push_back({integrator.solver, sweepAround(integrator.solver)});
        analysis->styles.push_back({names[int(k)], integratorColor(scene.integrators, integrators[k]), currentSetting(integrator.solver)});
    }
    const auto system = buildSystem(scene.field);
    analysis->result = runWorkPrecision(*system, problemOf(scene, seed), def);
    return analysis;
}

std::shared_ptr<TrajectoryAnalysis> computeTrajectories(const Scene &scene, int seed, RunControl &control)
{
    auto analysis = std::make_shared<TrajectoryAnalysis>();
    const std::unique_ptr<System> system = buildSystem(scene.field);
    const InitialValueProblem ivp = problemOf(scene, seed);
    analysis->integrators = enabledIntegrators(scene);
    const QStringList names = seriesNames(scene, analysis->integrators);
    // Step ends for the invariant (an interpolated frame is off the method's own states), frames
    // for the error against the reference (sampled at the same frames, uniform or geometric).
    OutputDef output = sceneFrames(scene.time);
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.recordSteps = true;
    const ReferenceSolution reference = referenceSolution(*system, ivp, sceneFrames(scene.time), &control);
    // Both have the same frame times, bit for bit: matched within 10⁻⁶ of the shortest gap.
    const double gap = scene.time.frames == FrameSpacing::Geometric ? scene.time.firstFrame - scene.time.t0
                                                                    : scene.time.frame;
    std::unique_ptr<Invariant> invariant;
    try {
        invariant = sceneInvariant(scene);
    } catch (const std::exception &) {
        // A scene file's invariant is checked on load; a field edited since may no longer fit it.
    }
    if (invariant)
        analysis->invariantName = QString::fromStdString(invariant->info().name);
    for (std::size_t k = 0; k < analysis->integrators.size() && !control.cancel; ++k) {
        const IntegratorDef &integrator = scene.integrators[analysis->integrators[k]];
        Trajectory run;
        integrate(*system, integrator.solver, ivp, output, run, &control);
        analysis->stability.push_back(checkStability(*system, integrator.solver, run));
        const QString name = names[int(k)];
        const QColor color = integratorColor(scene.integrators, analysis->integrators[k]);
        if (reference.ok || reference.trajectory.size() > 0) {
            const ErrorSeries error = errorAlong(run, reference.trajectory, gap);
            analysis->errors.push_back({name, color, QVector<double>(error.t.begin(), error.t.end()),
                                        QVector<double>(error.error.begin(), error.error.end())});
        }
        StepSeries steps{name, color, {}, {}, {}, {}};
        for (const StepRecord &s : run.steps) {
            (s.accepted ? steps.t : steps.rejectedT) << s.t;
            (s.accepted ? steps.h : steps.rejectedH) << std::abs(s.h);
        }
        analysis->steps.push_back(std::move(steps));
        if (invariant && run.size() > 0) {
            PlotSeries drift{name, color, {}, {}};
            const double i0 = invariant->value(run.times[0], run.state(0));
            const double scale = i0 != 0 ? std::abs(i0) : 1.0; // relative, unless I(x0) = 0
            for (std::size_t i : stepEnds(run)) {
                drift.x << run.times[i];
                drift.y << std::abs(invariant->value(run.times[i], run.state(i)) - i0) / scale;
            }
            analysis->drift.push_back(std::move(drift));
        }
        analysis->runs.push_back(std::move(run));
    }
    return analysis;
}

/// The window of the region plot: the usual one, widened to every hλ.
StabilityRegionDef windowFor(const std::vector<Complex> &points)
{
    StabilityRegionDef def;
    for (Complex z : points) {
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            continue;
        def.re = {std::min(def.re[0], 1.2 * z.real()), std::max(def.re[1], 1.2 * z.real())};
        def.im = {std::min(def.im[0], -1.2 * std::abs(z.imag())), std::max(def.im[1], 1.2 * std::abs(z.imag()))};
    }
    return def;
}

} // namespace

AnalysisDock::AnalysisDock(QWidget *parent)
    : QDockWidget(tr("Analysis"), parent), m_tabs(new QTabWidget), m_costAxis(new QComboBox),
      m_integratorChoice(new QComboBox),
      m_accuracy(new AccuracyCostPlot), m_convergence(new ConvergencePlot), m_error(new TrajectoryErrorPlot),
      m_steps(new StepSizePlot), m_invariant(new InvariantDriftPlot), m_stability(new StabilityRegionPlot)
{
    setObjectName(QStringLiteral("analysisDock"));
    m_tabs->addTab(m_accuracy, tr("Accuracy vs cost"));
    m_tabs->addTab(m_convergence, tr("Convergence"));
    m_tabs->addTab(m_error, tr("Error along t"));
    m_tabs->addTab(m_steps, tr("Step size"));
    m_tabs->addTab(m_invariant, tr("Invariant"));
    m_tabs->addTab(m_stability, tr("Stability"));

    m_costAxis->addItem(tr("against f evaluations"));
    m_costAxis->addItem(tr("against wall time"));
    auto *exportButton = new QPushButton(tr("Export…"));
    auto *bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Accuracy")));
    bar->addWidget(m_costAxis);
    bar->addWidget(new QLabel(tr("Stability of")));
    bar->addWidget(m_integratorChoice);
    bar->addStretch(1);
    bar->addWidget(exportButton);
    auto *page = new QWidget;
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(bar);
    layout->addWidget(m_tabs, 1);
    setWidget(page);

    connect(m_costAxis, &QComboBox::currentIndexChanged, this, [this](int index) {
        m_accuracy->setCostAxis(index == 1 ? AccuracyCostPlot::CostAxis::WallTime : AccuracyCostPlot::CostAxis::Evaluations);
    });
    connect(m_integratorChoice, &QComboBox::activated, this, &AnalysisDock::setSelectedIntegrator);
    connect(exportButton, &QPushButton::clicked, this, &AnalysisDock::exportCurrentPlot);
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        m_costAxis->setEnabled(currentTab() == AccuracyTab);
        refresh();
    });
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            openAtUsableSize();
        refresh();
    });
    connect(&m_sweepWatcher, &QFutureWatcherBase::finished, this, &AnalysisDock::showSweep);
    connect(&m_trajectoryWatcher, &QFutureWatcherBase::finished, this, &AnalysisDock::showTrajectories);
    connect(&m_stabilityWatcher, &QFutureWatcherBase::finished, this, &AnalysisDock::showStability);
}

AnalysisDock::~AnalysisDock()
{
    // The jobs own their inputs; the trajectories stop at their next step, the rest is dropped.
    if (m_trajectoryControl)
        m_trajectoryControl->cancel = true;
}

AnalysisPlot *AnalysisDock::plot(Tab tab) const { return qobject_cast<AnalysisPlot *>(m_tabs->widget(int(tab))); }

AnalysisDock::Tab AnalysisDock::currentTab() const { return Tab(m_tabs->currentIndex()); }

void AnalysisDock::setCurrentTab(Tab tab) { m_tabs->setCurrentIndex(int(tab)); }

bool AnalysisDock::tabVisible(Tab tab) const { return currentTab() == tab && m_tabs->widget(int(tab))->isVisible(); }

void AnalysisDock::setScene(const Scene &scene)
{
    m_scene = std::make_shared<const Scene>(scene);
    ++m_generation;
    m_integratorChoice->clear();
    std::vector<std::string> methods;
    for (const IntegratorDef &integrator : scene.integrators)
        methods.push_back(integrator.solver.method);
    m_integratorChoice->addItems(uniqueNames(methods));
    m_integratorChoice->setCurrentIndex(m_selected);
    if (m_trajectoryControl)
        m_trajectoryControl->cancel = true;
    m_trajectories.reset();
    refresh();
}

void AnalysisDock::setSeed(int seed)
{
    if (seed == m_seed)
        return;
    m_seed = seed;
    if (m_scene)
        setScene(*m_scene);
}

void AnalysisDock::setSelectedIntegrator(int integrator)
{
    m_selected = integrator;
    m_integratorChoice->setCurrentIndex(integrator);
    refresh();
}

void AnalysisDock::setAnimationTime(double t)
{
    m_time = t;
    if (tabVisible(StabilityTab))
        startStability();
}

void AnalysisDock::openAtUsableSize()
{
    auto *window = qobject_cast<QMainWindow *>(parentWidget());
    if (m_sized || window == nullptr || isFloating())
        return;
    m_sized = true;
    const int wanted = window->height() * 60 / 100;
    window->resizeDocks({this}, {std::max(width(), std::min(680, window->width() * 45 / 100))}, Qt::Horizontal);
    window->resizeDocks({this}, {std::max(height(), wanted)}, Qt::Vertical);
    // Where the docks beside it in the area leave it less than that (their own least heights),
    // it shares their place as a tab, in front, rather than squeezing its plots to a strip.
    const Qt::DockWidgetArea area = window->dockWidgetArea(this);
    int total = height(), others = 0;
    QDockWidget *neighbour = nullptr;
    for (QDockWidget *dock : window->findChildren<QDockWidget *>())
        if (dock != this && dock->isVisible() && !dock->isFloating() && window->dockWidgetArea(dock) == area &&
            window->tabifiedDockWidgets(dock).isEmpty()) {
            total += dock->height();
            others += dock->minimumSizeHint().height();
            neighbour = neighbour != nullptr ? neighbour : dock;
        }
    if (neighbour != nullptr && total - others < wanted) {
        window->tabifyDockWidget(neighbour, this);
        raise();
    }
}

void AnalysisDock::refresh()
{
    if (!m_scene || !isVisible())
        return;
    const Tab tab = currentTab();
    if (!tabVisible(tab))
        return;
    if ((tab == AccuracyTab || tab == ConvergenceTab) && m_sweepGeneration != m_generation)
        startSweep();
    if (tab >= ErrorTab) {
        if (m_trajectoryGeneration != m_generation)
            startTrajectories();
        else if (tab == StabilityTab)
            startStability();
    }
}

void AnalysisDock::startSweep()
{
    m_sweepGeneration = m_generation;
    ++m_sweepsStarted;
    // runWorkPrecision cannot be stopped halfway: a stale sweep runs out and is dropped.
    const auto scene = m_scene;
    const int seed = m_seed;
    m_sweepWatcher.setProperty("generation", m_generation);
    m_sweepWatcher.setFuture(QtConcurrent::run([scene, seed] { return computeSweep(*scene, seed); }));
}

void AnalysisDock::showSweep()
{
    if (m_sweepWatcher.property("generation").toInt() != m_generation)
        return;
    const auto analysis = m_sweepWatcher.result();
    m_accuracy->setCurves(costCurves(analysis->result, analysis->styles));
    m_convergence->setCurves(convergenceCurves(analysis->result, analysis->styles));
    emit tabUpdated(AccuracyTab);
    emit tabUpdated(ConvergenceTab);
}

void AnalysisDock::startTrajectories()
{
    m_trajectoryGeneration = m_generation;
    ++m_trajectoriesStarted;
    if (m_trajectoryControl)
        m_trajectoryControl->cancel = true;
    m_trajectoryControl = std::make_shared<RunControl>();
    const auto scene = m_scene;
    const auto control = m_trajectoryControl;
    const int seed = m_seed;
    m_trajectoryWatcher.setProperty("generation", m_generation);
    m_trajectoryWatcher.setFuture(
        QtConcurrent::run([scene, seed, control] { return computeTrajectories(*scene, seed, *control); }));
}

void AnalysisDock::showTrajectories()
{
    if (m_trajectoryWatcher.property("generation").toInt() != m_generation)
        return;
    m_trajectories = m_trajectoryWatcher.result();
    m_error->setSeries(m_trajectories->errors);
    m_steps->setSeries(m_trajectories->steps);
    m_invariant->setSeries(m_trajectories->invariantName, m_trajectories->drift);
    emit tabUpdated(ErrorTab);
    emit tabUpdated(StepSizeTab);
    emit tabUpdated(InvariantTab);
    if (tabVisible(StabilityTab))
        startStability();
}

namespace {

/// The most trail points drawn: longer runs show every k-th step.
constexpr std::size_t kMaxTrailPoints = 4000;

/// What the Stability tab shows of report at time: hλ of the step that holds it (z/2 for step
/// doubling: its two half steps are the method's), each judged, the other steps as a trail, and
/// a line that says when and with which h.
void viewAt(const StabilityReport &report, const SolverDef &solver, double time, StabilityAnalysis &view)
{
    const std::size_t points = report.eigenvalues.size();
    const std::size_t every = std::max<std::size_t>(1, (points + kMaxTrailPoints - 1) / kMaxTrailPoints);
    std::size_t k = 0;
    for (const StabilityStep &s : report.history)
        for (Complex lambda : report.lambdas(s))
            if (k++ % every == 0)
                view.trail.push_back(regionPoint(solver, s.h * lambda));
    const StabilityStep *step = report.stepAt(time);
    if (step == nullptr) {
        view.note = report.checked ? QString()
                                   : AnalysisDock::tr("not checked: %1").arg(QString::fromStdString(report.notChecked));
        return;
    }
    QStringList lambdas;
    QString grows;
    for (Complex lambda : report.lambdas(*step)) {
        const Complex z = step->h * lambda;
        view.hLambda.push_back(regionPoint(solver, z));
        view.verdicts.push_back(classifyStep(solver, z));
        lambdas << StabilityRegionPlot::complexText(lambda);
        if (view.verdicts.back() == StepStability::ProblemGrows && grows.isEmpty())
            grows = AnalysisDock::tr("the problem itself grows here: λ = %1").arg(StabilityRegionPlot::complexText(lambda));
    }
    view.note = AnalysisDock::tr("t = %1: h = %2, λ = %3")
                    .arg(QString::number(time, 'g', 4), QString::number(step->h, 'g', 3),
                         lambdas.join(QStringLiteral(", ")));
    if (regionPoint(solver, Complex(1, 0)) != Complex(1, 0))
        view.note += AnalysisDock::tr(" (step doubling: (h/2)λ shown)");
    const bool outside =
        std::find(view.verdicts.begin(), view.verdicts.end(), StepStability::MethodUnstable) != view.verdicts.end();
    if (outside && report.adaptive && !report.unstable)
        view.note += AnalysisDock::tr("\nheld at its limit by the error control: growth at most ×%1")
                         .arg(QString::number(report.peakGrowth, 'g', 3));
    if (!grows.isEmpty())
        view.note += QLatin1Char('\n') + grows;
}

} // namespace

void AnalysisDock::startStability()
{
    if (!m_trajectories || !m_scene)
        return;
    const auto &list = m_trajectories->integrators;
    const auto found = std::find(list.begin(), list.end(), std::size_t(std::max(0, m_selected)));
    if (found == list.end())
        return;
    const std::size_t k = std::size_t(found - list.begin());
    // hλ of the step at the animation time, from the run's own check: no eigenproblem here.
    auto analysis = std::make_shared<StabilityAnalysis>();
    analysis->generation = m_generation;
    analysis->method = QString::fromStdString(m_scene->integrators[*found].solver.method);
    viewAt(m_trajectories->stability[k], m_scene->integrators[*found].solver, m_time, *analysis);
    // The region is kept while the method and its window stay; only a new one is computed off the UI thread.
    const StabilityRegionDef window = windowFor(analysis->hLambda);
    const StabilityRegionDef shown = m_stability->region().def;
    if (m_stability->method() == analysis->method && window.re == shown.re && window.im == shown.im) {
        showStabilityAnalysis(*analysis);
        return;
    }
    if (m_stabilityWatcher.isRunning()) { // one at a time: the latest request follows it
        m_stabilityPending = true;
        return;
    }
    m_stabilityWatcher.setFuture(QtConcurrent::run([analysis, window] {
        analysis->region =
            std::make_shared<const StabilityRegion>(stabilityRegion(analysis->method.toStdString(), window));
        return analysis;
    }));
}

void AnalysisDock::showStabilityAnalysis(const StabilityAnalysis &analysis)
{
    if (analysis.generation != m_generation)
        return;
    if (analysis.region)
        m_stability->setRegion(analysis.method, *analysis.region);
    m_stability->setTrail(analysis.trail);
    m_stability->setNote(analysis.note);
    m_stability->setPoints(analysis.hLambda, analysis.verdicts);
    emit tabUpdated(StabilityTab);
}

void AnalysisDock::showStability()
{
    showStabilityAnalysis(*m_stabilityWatcher.result());
    if (m_stabilityPending) {
        m_stabilityPending = false;
        startStability();
    }
}

void AnalysisDock::exportCurrentPlot()
{
    const QString file = QFileDialog::getSaveFileName(this, tr("Export the plot"), QString(),
                                                      tr("Pictures (*.png *.svg *.pdf)"));
    if (file.isEmpty())
        return;
    const QString error = plot(currentTab())->exportTo(file, AnalysisPlot::defaultExportSize());
    if (!error.isEmpty())
        QMessageBox::warning(this, tr("Export"), error);
}

} // namespace fieldlab
