// The analysis dock on gallery scenes: nothing is computed while it is hidden or for tabs not
// shown; the accuracy tab sweeps every integrator around its own setting; the invariant tab shows
// Euler's energy growing by (1 + h²)ⁿ; the stability tab places Euler's hλ = −2.5 outside its
// region (the row is warned) and implicit Euler's inside; a new scene drops stale work.

#include "ui_support.h"

#include "widgets/analysis_dock.h"
#include "widgets/plots/accuracy_cost_plot.h"
#include "widgets/plots/invariant_drift_plot.h"
#include "widgets/plots/stability_region_plot.h"
#include "widgets/plots/step_size_plot.h"

#include <qcustomplot.h>

#include <QMainWindow>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// FIELDLAB_KEEP_PLOTS=DIR keeps the dock's pictures there for a look.
void keep(const AnalysisPlot *plot, const QString &name)
{
    const QString dir = qEnvironmentVariable("FIELDLAB_KEEP_PLOTS");
    if (!dir.isEmpty())
        QVERIFY(plot->exportTo(dir + "/" + name + ".png").isEmpty());
}

/// The same for a whole window, as the screen shows it.
void keepWindow(QWidget *window, const QString &name)
{
    const QString dir = qEnvironmentVariable("FIELDLAB_KEEP_PLOTS");
    if (!dir.isEmpty())
        QVERIFY(window->grab().save(dir + "/" + name + ".png"));
}

/// The legend's names without their fits ("rk4: 3.98 (order 4)" → "rk4").
QStringList methodsOf(const QStringList &names)
{
    QStringList methods;
    for (const QString &name : names)
        methods << name.section(QStringLiteral(": "), 0, 0);
    return methods;
}

} // namespace

class TestAnalysisDock : public QObject {
    Q_OBJECT

    std::unique_ptr<QMainWindow> m_window;
    AnalysisDock *m_dock = nullptr;

private slots:
    void init()
    {
        m_window = std::make_unique<QMainWindow>();
        m_window->setCentralWidget(new QWidget);
        m_dock = new AnalysisDock(m_window.get());
        m_window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
        m_window->resize(1400, 900);
    }

    void cleanup() { m_window.reset(); }

    void nothingIsComputedWhileHidden()
    {
        m_dock->hide();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_dock->setScene(resourceScene(":/scenes/04-harmonic-energy.json"));
        QTest::qWait(50);
        QCOMPARE(m_dock->sweepsStarted(), 0);
        QCOMPARE(m_dock->trajectoryRunsStarted(), 0);
        // Shown on its first tab: the sweep, and only it.
        QSignalSpy updated(m_dock, &AnalysisDock::tabUpdated);
        m_dock->show();
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->accuracyPlot()->seriesNames().isEmpty(), kComputeTimeoutMs);
        QCOMPARE(m_dock->sweepsStarted(), 1);
        QCOMPARE(m_dock->trajectoryRunsStarted(), 0);
        QCOMPARE(methodsOf(m_dock->accuracyPlot()->seriesNames()),
                 QStringList({"euler", "implicit-euler", "rk4", "implicit-midpoint", "current settings"}));
        // Every curve rings the integrator's own h (0.05, 0.05, 0.3, 0.3: the third of its sweep).
        int rings = 0;
        for (int i = 0; i < m_dock->accuracyPlot()->plot()->graphCount(); ++i)
            rings += m_dock->accuracyPlot()->plot()->graph(i)->name().endsWith(": current settings");
        QCOMPARE(rings, 4);
        // Another tab of the same data does not sweep again.
        m_dock->setCurrentTab(AnalysisDock::ConvergenceTab);
        QCOMPARE(m_dock->sweepsStarted(), 1);
    }

    void invariantTabShowsEulersEnergyGrowth()
    {
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_dock->setCurrentTab(AnalysisDock::InvariantTab);
        m_dock->setScene(resourceScene(":/scenes/04-harmonic-energy.json"));
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->invariantPlot()->seriesNames().isEmpty(), kComputeTimeoutMs);
        QCOMPARE(m_dock->sweepsStarted(), 0); // the accuracy tabs were never shown
        QCOMPARE(m_dock->trajectoryRunsStarted(), 1);
        QCOMPARE(m_dock->invariantPlot()->seriesNames(), QStringList({"euler", "implicit-euler", "rk4", "implicit-midpoint"}));
        // Euler at h = 0.05 on x'' = −x: E_n = E_0 (1 + h²)ⁿ, 600 steps to t = 30.
        const QCPGraph *euler = m_dock->invariantPlot()->plot()->graph(0);
        const double last = (euler->data()->constEnd() - 1)->value;
        const double expected = std::pow(1 + 0.05 * 0.05, 600) - 1;
        QVERIFY2(std::abs(last / expected - 1) < 1e-3, qPrintable(QString("%1 against %2").arg(last).arg(expected)));
        // The implicit midpoint keeps the energy to rounding: its drift stays below 1e-12.
        const QCPGraph *midpoint = m_dock->invariantPlot()->plot()->graph(3);
        for (auto it = midpoint->data()->constBegin(); it != midpoint->data()->constEnd(); ++it)
            QVERIFY(it->value < 1e-12);
        // The step-size tab reuses the same runs.
        m_dock->setCurrentTab(AnalysisDock::StepSizeTab);
        QCOMPARE(m_dock->trajectoryRunsStarted(), 1);
        QCOMPARE(m_dock->stepSizePlot()->seriesNames().size(), 4);
        keep(m_dock->invariantPlot(), "dock-invariant");
        keep(m_dock->plot(AnalysisDock::ErrorTab), "dock-error");
    }

    void stabilityJudgesMinusTwoPointFive()
    {
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        // Decay k = 1 (as stiff-drift (1, −y)): Euler at h = 2.5 is row 2, implicit Euler at 2.5 row 3.
        const Scene scene = resourceScene(":/scenes/02-decay-stability.json");
        QCOMPARE(QString::fromStdString(scene.integrators[2].solver.method), QString("euler"));
        QCOMPARE(scene.integrators[2].solver.h, 2.5);
        m_dock->setCurrentTab(AnalysisDock::StabilityTab);
        m_dock->setSelectedIntegrator(2);
        m_dock->setScene(scene);
        m_dock->setAnimationTime(1.0);
        StabilityRegionPlot *plot = m_dock->stabilityPlot();
        QTRY_VERIFY_WITH_TIMEOUT(plot->method() == "euler" && plot->points().size() == 2, kComputeTimeoutMs);
        // The Jacobian's eigenvalues are 0 and −1: hλ = 0 (on the boundary) and −2.5 (outside).
        int outside = 0;
        for (std::size_t i = 0; i < plot->points().size(); ++i) {
            const Complex z = plot->points()[i];
            QVERIFY(std::abs(z.imag()) < 1e-12);
            if (std::abs(z.real() + 2.5) < 1e-6) {
                QVERIFY(!plot->inside()[i]);
                ++outside;
            } else {
                QVERIFY(std::abs(z.real()) < 1e-6 && plot->inside()[i]);
            }
        }
        QCOMPARE(outside, 1);
        QVERIFY(plot->anyOutside());
        keep(plot, "dock-stability");

        m_dock->setSelectedIntegrator(3); // implicit Euler at the same h: inside
        QTRY_VERIFY_WITH_TIMEOUT(plot->method() == "implicit-euler", kComputeTimeoutMs);
        QVERIFY(!plot->anyOutside());
    }

    void windowOffersTheDockInItsViewMenu()
    {
        MainWindow window; // opens the gallery's first lesson: Euler, RK4, implicit Euler and midpoint
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto *dock = window.findChild<AnalysisDock *>();
        QVERIFY(dock != nullptr);
        QVERIFY(!dock->isVisible());
        QAction *toggle = nullptr;
        for (QAction *menu : window.menuBar()->actions())
            if (menu->menu() != nullptr && menu->text() == "&View")
                for (QAction *a : menu->menu()->actions())
                    if (a->text() == "Analysis")
                        toggle = a;
        QVERIFY(toggle != nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        QCOMPARE(dock->sweepsStarted(), 0); // hidden: nothing computed
        toggle->trigger();
        QVERIFY(dock->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!dock->accuracyPlot()->seriesNames().isEmpty(), kComputeTimeoutMs);
        QCOMPARE(methodsOf(dock->accuracyPlot()->seriesNames()),
                 QStringList({"euler", "rk4", "implicit-euler", "implicit-midpoint", "current settings"}));
        dock->setCurrentTab(AnalysisDock::StabilityTab);
        QTRY_VERIFY_WITH_TIMEOUT(dock->stabilityPlot()->method() == "euler", kComputeTimeoutMs);
        keepWindow(&window, "window-stability");
    }

    void newSceneDropsStaleResults()
    {
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_dock->setCurrentTab(AnalysisDock::StepSizeTab);
        m_dock->setScene(resourceScene(":/scenes/10-arenstorf.json"));
        m_dock->setScene(resourceScene(":/scenes/01-euler-spiral.json")); // before the first finished
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->stepSizePlot()->seriesNames().size() == 4, kComputeTimeoutMs);
        QCOMPARE(m_dock->stepSizePlot()->seriesNames(),
                 QStringList({"euler", "rk4", "implicit-euler", "implicit-midpoint"}));
        QCOMPARE(m_dock->trajectoryRunsStarted(), 2);
        m_dock->setScene(resourceScene(":/scenes/03-stiff-drift.json"));
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->stepSizePlot()->seriesNames().contains("dopri5: rejected"), kComputeTimeoutMs);
        keep(m_dock->stepSizePlot(), "dock-steps");
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestAnalysisDock)
#include "test_analysis_dock.moc"
