// The phase plane in the window, offscreen: the View menu has the toggles (nullclines, equilibria,
// manifolds, periods) and the direction of time; a layer is computed off the UI thread only while
// its toggle is on, and the canvas is handed it; hovering Lotka–Volterra's saddle gives a tooltip
// with its kind and eigenvalues (α = 2/3 and −γ = −1); the time-series dock shows one graph per
// enabled integrator and drawn component, named, holding the trajectory's samples (a panel per
// component, the legend naming each integrator once), with its time
// line at the animation time; particle scenes compute no layer and say so.

#include "ui_support.h"

#include "widgets/phase_analysis.h"
#include "widgets/plots/time_series_plot.h"
#include "widgets/time_series_dock.h"

#include <qcustomplot.h>

#include <QAction>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

namespace fieldlab {

using namespace testing;

namespace {

QAction *action(MainWindow &window, const char *name) { return window.findChild<QAction *>(QString::fromLatin1(name)); }

} // namespace

class TestPhaseWindow : public QObject {
    Q_OBJECT

private slots:
    void theViewMenuHasTheToggles_data()
    {
        QTest::addColumn<QString>("name");
        for (const char *name : {"show-nullclines", "show-equilibria", "show-manifolds", "show-periods",
                                 "direction-forward", "direction-backward", "direction-both"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }

    void theViewMenuHasTheToggles()
    {
        QFETCH(QString, name);
        MainWindow window;
        QAction *a = window.findChild<QAction *>(name);
        QVERIFY2(a != nullptr, qPrintable(name));
        QVERIFY(a->isCheckable());
    }

    void aLayerIsComputedOnlyWhileShown()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/07-van-der-pol.json")));
        window.show();
        PhaseAnalysis *phase = window.phaseAnalysis();
        const int before = phase->started();
        QVERIFY(window.canvas()->phasePortrait() == nullptr);
        action(window, "show-nullclines")->trigger();
        QVERIFY(window.scene().show.nullclines);
        QCOMPARE(phase->started(), before + 1);
        QTRY_VERIFY_WITH_TIMEOUT(window.canvas()->phasePortrait() != nullptr, kComputeTimeoutMs);
        QVERIFY(window.canvas()->phasePortrait()->nullclines.has_value());
        // A change the layers do not depend on (an integrator's colour) starts nothing.
        window.setScene(window.scene());
        QCOMPARE(phase->started(), before + 1);
        // The view does: a new search, and the old layers stay drawn until it arrives.
        ViewDef view = window.scene().view;
        view.x = {-3, 3};
        window.changeView(view);
        QCOMPARE(phase->started(), before + 2);
        QVERIFY(window.canvas()->phasePortrait() != nullptr);
        // Off: nothing drawn, nothing computed.
        action(window, "show-nullclines")->trigger();
        QVERIFY(window.canvas()->phasePortrait() == nullptr);
        window.changeView(window.scene().view);
        QCOMPARE(phase->started(), before + 2);
    }

    void theSaddleTooltipListsItsEigenvalues()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/09-lotka-volterra.json")));
        window.show();
        action(window, "show-equilibria")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window.canvas()->phasePortrait() != nullptr, kComputeTimeoutMs);
        CanvasWidget *canvas = window.canvas();
        const QString saddle = canvas->toolTipAt(canvas->toPixel(QPointF(0, 0)) + QPointF(2, -2));
        QVERIFY2(saddle.startsWith(QStringLiteral("saddle")), qPrintable(saddle));
        // λ = α = 2/3 and −γ = −1, three significant digits.
        QVERIFY2(saddle.contains(QStringLiteral("0.667")) && saddle.contains(QStringLiteral("-1")), qPrintable(saddle));
        const QString centre = canvas->toolTipAt(canvas->toPixel(QPointF(1, 0.5)));
        // ±i √(αγ) = ±0.816i.
        QVERIFY2(centre.startsWith(QStringLiteral("centre")) && centre.contains(QStringLiteral("0.816i")), qPrintable(centre));
        QVERIFY(canvas->toolTipAt(canvas->toPixel(QPointF(2.5, 2))).isEmpty());
    }

    void theTimeSeriesShowsTheSelectedSeed()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/07-van-der-pol.json")));
        window.show();
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        TimeSeriesDock *dock = window.timeSeriesDock();
        QVERIFY(dock != nullptr && dock->isVisible());
        dock->selectSeed(1);
        QCOMPARE(dock->seed(), 1);
        QCustomPlot *plot = dock->plot()->plot();
        const Scene &scene = window.scene();
        // One panel per drawn component; the legend names each enabled integrator once.
        QCOMPARE(dock->plot()->panelCount(), 2);
        QStringList expected;
        for (const IntegratorDef &i : scene.integrators)
            if (i.enabled)
                expected << SceneRenderer::integratorLabel(i);
        QStringList names = dock->plot()->seriesNames();
        QCOMPARE(names.size(), expected.size());
        for (int k = 0; k < names.size(); ++k) // a run that did not end well says how after its label
            QVERIFY2(names[k].startsWith(expected[k]), qPrintable(names[k] + QStringLiteral(" / ") + expected[k]));
        QStringList graphNames, expectedGraphs;
        for (const QString &label : expected)
            for (const char *name : {"x", "y"})
                expectedGraphs << label + QStringLiteral(": ") + QString::fromLatin1(name);
        for (int g = 0; g < plot->graphCount(); ++g)
            if (!plot->graph(g)->property("notFitted").toBool()) // not a legend swatch
                graphNames << plot->graph(g)->name();
        graphNames.sort();
        expectedGraphs.sort();
        QCOMPARE(graphNames, expectedGraphs);
        // Each graph holds its run's samples of its component, in order.
        for (int g = 0; g < plot->graphCount(); ++g) {
            if (plot->graph(g)->property("notFitted").toBool())
                continue;
            const QString name = plot->graph(g)->name();
            std::size_t integrator = scene.integrators.size();
            for (std::size_t i = 0; i < scene.integrators.size(); ++i)
                if (name.startsWith(SceneRenderer::integratorLabel(scene.integrators[i]) + QStringLiteral(":")))
                    integrator = i;
            QVERIFY(integrator < scene.integrators.size());
            const int c = name.endsWith(QStringLiteral(": y")) ? 1 : 0;
            const Trajectory &t = window.engine()->outcomes().at({integrator, 1})->trajectory;
            const auto data = plot->graph(g)->data();
            // Non-finite samples (Euler diverging) are left out; the others are there exactly.
            int finite = 0;
            for (std::size_t k = 0; k < t.size(); ++k)
                finite += std::isfinite(t.states[2 * k + std::size_t(c)]) ? 1 : 0;
            QCOMPARE(data->size(), finite);
            int k = 0;
            for (auto it = data->constBegin(); it != data->constEnd(); ++it, ++k) {
                while (!std::isfinite(t.states[2 * std::size_t(k) + std::size_t(c)]))
                    ++k;
                QCOMPARE(it->key, t.times[std::size_t(k)]);
                QCOMPARE(it->value, t.states[2 * std::size_t(k) + std::size_t(c)]);
            }
        }
        // The time line follows the animation time.
        window.canvas()->setTime(3.25);
        QCOMPARE(dock->plot()->markedTime(), 3.25);
        window.canvas()->setTime(std::nan(""));
        QVERIFY(std::isnan(dock->plot()->markedTime()));
        // A click on the other seed selects it.
        QSignalSpy selected(window.canvas(), &CanvasWidget::seedSelected);
        const auto &seed = scene.seeds[0];
        QTest::mousePress(window.canvas(), Qt::LeftButton, {}, window.canvas()->toPixel(QPointF(seed[0], seed[1])).toPoint());
        QTest::mouseRelease(window.canvas(), Qt::LeftButton, {}, window.canvas()->toPixel(QPointF(seed[0], seed[1])).toPoint());
        QVERIFY(!selected.isEmpty());
        QCOMPARE(selected.last().at(0).toInt(), 0);
        QCOMPARE(dock->seed(), 0);
    }

    void particleScenesComputeNoLayer()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/20-cloth.json")));
        const int before = window.phaseAnalysis()->started();
        action(window, "show-nullclines")->trigger();
        QCOMPARE(window.phaseAnalysis()->started(), before);
        QVERIFY(window.canvas()->phasePortrait() == nullptr);
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("particle")),
                 qPrintable(window.statusBar()->currentMessage()));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestPhaseWindow)
#include "test_ui_phase_window.moc"
