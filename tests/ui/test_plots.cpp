// The analysis plots, fed from real work–precision runs and trajectories: the series each shows
// (count and names), the fitted slopes printed beside the guides, failed points left out of the
// curves, the stability view's verdict on hλ = −2.5 for Euler and implicit Euler, and exports to
// PNG (loads at its size), SVG (parses) and PDF.

#include "widgets/plots/accuracy_cost_plot.h"
#include "widgets/plots/convergence_plot.h"
#include "widgets/plots/invariant_drift_plot.h"
#include "widgets/plots/stability_region_plot.h"
#include "widgets/plots/step_size_plot.h"
#include "widgets/plots/trajectory_error_plot.h"
#include "widgets/plots/work_precision_curves.h"

#include "render/integrator_pen.h"

#include "fieldlab/presets.h"

#include <qcustomplot.h>

#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

WorkPrecisionMethod method(const std::string &name, bool adaptive, SweepDef sweep = {})
{
    WorkPrecisionMethod m;
    m.solver.method = name;
    m.solver.adaptive = adaptive;
    m.sweep = sweep;
    m.extend = false; // the sweeps below are the ones the tests count
    return m;
}

/// The rotation field over one turn (exact solution): Euler, midpoint, RK4 swept over h, DOPRI5 over tol.
WorkPrecisionResult rotationRun()
{
    WorkPrecisionDef def;
    def.methods = {method("euler", false, {0.02, 0.00125, 5}), method("midpoint", false, {0.1, 0.00625, 5}),
                   method("rk4", false, {0.2, 0.0125, 5}), method("dopri5", true, {1e-3, 1e-9, 7})};
    Vector x0(2);
    x0 << 1, 0;
    return runWorkPrecision(*makePreset("rotation"), {0, 2 * M_PI, x0}, def);
}

std::vector<CurveStyle> styles(const QStringList &names)
{
    std::vector<CurveStyle> list;
    for (int i = 0; i < names.size(); ++i)
        list.push_back({names[i], methodQColor(names[i].toStdString()), 0});
    return list;
}

QCPGraph *graphNamed(QCustomPlot *plot, const QString &name)
{
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->name() == name)
            return plot->graph(i);
    return nullptr;
}

} // namespace

class TestPlots : public QObject {
    Q_OBJECT

    WorkPrecisionResult m_run;
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        m_run = rotationRun();
        QVERIFY(m_run.referenceOk);
        QCOMPARE(QString::fromStdString(m_run.reference), QString("exact"));
        // Keep the pictures for a look: FIELDLAB_KEEP_PLOTS=1 prints where they are.
        m_dir.setAutoRemove(qEnvironmentVariableIsEmpty("FIELDLAB_KEEP_PLOTS"));
        if (!m_dir.autoRemove())
            qInfo() << "plots kept in" << m_dir.path();
    }

    void accuracyCostHasOneCurvePerMethodAndRingsTheCurrentSettings()
    {
        AccuracyCostPlot plot;
        std::vector<CurveStyle> s = styles({"euler", "midpoint", "rk4", "dopri5"});
        s[2].current = 0.05;  // rk4's third h: 0.2 · 2^−2
        s[3].current = 1e-6;  // dopri5's fourth tolerance
        const std::vector<CostCurve> curves = costCurves(m_run, s);
        plot.setCurves(curves);
        // Each curve named with its fit ("rk4: 4.00 (order 4)"), and a dashed line per fit.
        QStringList labels;
        int fits = 0;
        for (const CostCurve &c : curves) {
            labels << c.label;
            QVERIFY2(c.label.startsWith(c.name + ": "), qPrintable(c.label));
            fits += c.fitFrom >= 0;
        }
        QCOMPARE(plot.seriesNames(), labels + QStringList({"current settings"}));
        QCOMPARE(plot.plot()->graphCount(), 4 + fits + 2 + 1);
        const QCPGraph *ring = graphNamed(plot.plot(), "rk4: current settings");
        QVERIFY(ring != nullptr);
        QCOMPARE(ring->dataCount(), 1);
        const WorkPrecisionPoint *rk4 = nullptr;
        for (const WorkPrecisionPoint &p : m_run.points)
            if (p.method == "rk4" && std::abs(p.parameter - 0.05) < 1e-12)
                rk4 = &p;
        QVERIFY(rk4 != nullptr);
        QCOMPARE(ring->data()->at(0)->key, double(rk4->fEvals));
        QCOMPARE(ring->data()->at(0)->value, rk4->finalError);
        QVERIFY(graphNamed(plot.plot(), "dopri5: current settings") != nullptr);
        QCOMPARE(plot.plot()->xAxis->label(), QString("f evaluations"));
        // Every point is ok here: each curve has all of its sweep.
        QCOMPARE(graphNamed(plot.plot(), curves[0].label)->dataCount(), 5);
        QCOMPARE(graphNamed(plot.plot(), curves[3].label)->dataCount(), 7);

        plot.setCostAxis(AccuracyCostPlot::CostAxis::WallTime);
        QCOMPARE(plot.plot()->xAxis->label(), QString("wall time, s"));
        // The curves are rebuilt for the new axis: the old graphs are deleted (ring dangles), the
        // same set is there again.
        QCOMPARE(plot.plot()->graphCount(), 4 + fits + 2 + 1);
        ring = graphNamed(plot.plot(), "rk4: current settings");
        QVERIFY(ring != nullptr);
        QCOMPARE(ring->data()->at(0)->key, rk4->wallSeconds);
    }

    void failedPointsAreLeftOutOfTheCurve()
    {
        // Euler on decay k = 100 past h = 2/k diverges to infinity over 400 steps; h = 0.01 does not.
        WorkPrecisionDef def;
        def.methods = {method("euler", false, {0.1, 0.0025, 6})};
        Vector x0(1);
        x0 << 1;
        const WorkPrecisionResult run = runWorkPrecision(*makePreset("decay", {{"k", 100}}), {0, 40, x0}, def);
        int failed = 0, drawable = 0; // (an error of exactly 0 has no place on a log axis either)
        for (const WorkPrecisionPoint &p : run.points) {
            failed += p.status == RunStatus::NonFinite;
            // A finite error past 10³ × (1 + max‖x‖) has diverged too: marked at the edge, not drawn.
            drawable += p.ok() && p.finalError > 0 && p.finalError <= 1e3 * (1 + run.solutionScale);
        }
        QVERIFY(failed >= 2); // h = 0.1 and 0.05: |R| = 9 and 4
        AccuracyCostPlot plot;
        const std::vector<CostCurve> curves = costCurves(run, styles({"euler"}));
        plot.setCurves(curves);
        QCOMPARE(graphNamed(plot.plot(), curves[0].label)->dataCount(), drawable);
        // The failed points are marked at the top edge, with their legend entry.
        QVERIFY(plot.seriesNames().contains("diverged or failed (at the edge)"));
    }

    // The window's plots as the picture: a diverged point (1e110) is a triangle on the top edge,
    // not a point stretching the error axis.
    void outliersDoNotStretchTheWindowsAxes_data()
    {
        QTest::addColumn<double>("outlierError");
        QTest::newRow("diverged 1e110") << 1e110;
        QTest::newRow("failed") << double(INFINITY);
    }
    void outliersDoNotStretchTheWindowsAxes()
    {
        QFETCH(double, outlierError);
        ConvergenceCurve c;
        c.name = c.label = "euler";
        c.color = methodQColor("euler");
        c.h = {0.1, 0.05, 0.025, 0.0125};
        c.error = {outlierError, 4e-3, 2e-3, 1e-3};
        c.outlier = {true, false, false, false};
        ConvergencePlot convergence;
        convergence.setCurves({c});
        QVERIFY2(convergence.plot()->yAxis->range().upper <= 1e-2, qPrintable(QString::number(convergence.plot()->yAxis->range().upper)));
        QVERIFY(convergence.plot()->xAxis->range().upper >= 0.1); // its h counts
        QVERIFY(convergence.seriesNames().contains("diverged or failed (at the edge)"));
        int pinned = 0;
        for (int i = 0; i < convergence.plot()->graphCount(); ++i) {
            const QCPGraph *g = convergence.plot()->graph(i);
            for (int k = 0; k < g->dataCount(); ++k)
                pinned += g->data()->at(k)->key == 0.1 && g->data()->at(k)->value <= convergence.plot()->yAxis->range().upper &&
                          g->data()->at(k)->value > 0.5 * convergence.plot()->yAxis->range().upper;
        }
        QCOMPARE(pinned, 1);

        CostCurve cost;
        cost.name = cost.label = "euler";
        cost.color = c.color;
        cost.fEvals = {10, 20, 40, 80};
        cost.seconds = {1e-6, 2e-6, 4e-6, 8e-6};
        cost.error = c.error;
        cost.outlier = c.outlier;
        AccuracyCostPlot accuracy;
        accuracy.setCurves({cost});
        QVERIFY(accuracy.plot()->yAxis->range().upper <= 1e-2);
        QVERIFY(accuracy.seriesNames().contains("diverged or failed (at the edge)"));
    }

    void convergencePrintsTheFittedSlopesBesideTheGuides()
    {
        ConvergencePlot plot;
        const auto curves = convergenceCurves(m_run, styles({"euler", "midpoint", "rk4", "dopri5"}));
        QCOMPARE(int(curves.size()), 3); // dopri5 is adaptive: it has no h
        plot.setCurves(curves);
        QStringList expected;
        for (const ConvergenceCurve &c : curves)
            expected << c.label;
        expected << "guide: slope 1" << "guide: slope 2" << "guide: slope 4" << "guide: slope 5";
        QCOMPARE(plot.seriesNames(), expected);
        // The printed orders are the methods' (METHODS.md §2): 1, 2, 4 within 0.15, each beside
        // its nominal order, its line drawn over exactly its stretch.
        const int nominal[3] = {1, 2, 4};
        for (int i = 0; i < 3; ++i) {
            const QRegularExpressionMatch m =
                QRegularExpression(R"(^\S+: (\d\.\d\d) \(order (\d)\)$)").match(curves[std::size_t(i)].label);
            QVERIFY2(m.hasMatch(), qPrintable(curves[std::size_t(i)].label));
            QVERIFY2(std::abs(m.captured(1).toDouble() - nominal[i]) < 0.15, qPrintable(curves[std::size_t(i)].label));
            QCOMPARE(m.captured(2).toInt(), nominal[i]);
            QVERIFY(curves[std::size_t(i)].fitted);
            QVERIFY(curves[std::size_t(i)].fitH[0] > curves[std::size_t(i)].fitH[1]);
            QVERIFY(curves[std::size_t(i)].fitH[0] <= curves[std::size_t(i)].h.front());
            QVERIFY(curves[std::size_t(i)].fitH[1] >= curves[std::size_t(i)].h.back());
        }
        // A guide of slope p falls by 2^p per halving of h.
        const QCPGraph *guide = graphNamed(plot.plot(), "guide: slope 4");
        const auto a = guide->data()->at(0), b = guide->data()->at(1);
        QVERIFY(std::abs(std::log(b->value / a->value) / std::log(b->key / a->key) - 4) < 1e-9);
    }

    void timePlotsHaveOneSeriesPerIntegrator()
    {
        const std::vector<PlotSeries> series{{"euler", methodQColor("euler"), {0, 1, 2}, {1e-3, 2e-3, 4e-3}},
                                             {"rk4", methodQColor("rk4"), {0, 1, 2}, {0, 1e-9, 2e-9}}};
        TrajectoryErrorPlot errors;
        errors.setSeries(series);
        QCOMPARE(errors.seriesNames(), QStringList({"euler", "rk4"}));
        QCOMPARE(graphNamed(errors.plot(), "rk4")->dataCount(), 2); // 0 has no place on a log axis
        InvariantDriftPlot drift;
        drift.setSeries("energy", series);
        QCOMPARE(drift.seriesNames(), QStringList({"euler", "rk4"}));
        drift.setSeries(QString(), {});
        QVERIFY(drift.seriesNames().isEmpty());

        StepSizePlot steps;
        steps.setSeries({{"rk4", methodQColor("rk4"), {0, 0.1, 0.2}, {0.1, 0.1, 0.1}, {}, {}},
                         {"dopri5", methodQColor("dopri5"), {0, 0.05, 0.15}, {0.05, 0.1, 0.2}, {0.05}, {0.4}}});
        QCOMPARE(steps.seriesNames(), QStringList({"rk4", "dopri5", "dopri5: rejected"}));
        // Each step holds its h to its end: rk4's line runs on to t = 0.3.
        const QCPGraph *rk4 = graphNamed(steps.plot(), "rk4");
        QCOMPARE(rk4->dataCount(), 4);
        QCOMPARE((rk4->data()->constEnd() - 1)->key, 0.2 + 0.1);
        const QCPGraph *rejected = graphNamed(steps.plot(), "dopri5: rejected");
        QCOMPARE(rejected->dataCount(), 1);
        QCOMPARE(rejected->data()->at(0)->value, 0.4);
    }

    void stabilityViewJudgesMinusTwoPointFive_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("inside");
        QTest::newRow("euler") << "euler" << false;
        QTest::newRow("implicit-euler") << "implicit-euler" << true;
        QTest::newRow("rk4") << "rk4" << true;
        QTest::newRow("rosenbrock23") << "rosenbrock23" << true;
        QTest::newRow("rodas4") << "rodas4" << true;
        // A multistep method has a region (its characteristic polynomial's) but no R(z): the view
        // judges its points all the same (ABM4 PECE: real interval (−1.285, 0)).
        QTest::newRow("abm4") << "abm4" << false;
    }

    void stabilityViewJudgesMinusTwoPointFive()
    {
        QFETCH(QString, method);
        QFETCH(bool, inside);
        StabilityRegionPlot plot;
        plot.setRegion(method, stabilityRegion(method.toStdString()));
        plot.setPoints({Complex(-2.5, 0), Complex(-0.5, 0.25)});
        QCOMPARE(int(plot.inside().size()), 2);
        QCOMPARE(bool(plot.inside()[0]), inside);
        QVERIFY(plot.inside()[1]);
        QCOMPARE(graphNamed(plot.plot(), "hλ outside")->dataCount(), inside ? 0 : 1);
        QCOMPARE(graphNamed(plot.plot(), "hλ inside")->dataCount(), inside ? 2 : 1);
        QCOMPARE(plot.seriesNames(), QStringList({"stable: " + method, "|R(hλ)| = 1", "hλ inside", "hλ outside"}));
        QCOMPARE(plot.anyOutside(), !inside);
        plot.setPoints({Complex(-0.5, 0)});
        QVERIFY(!plot.anyOutside());
        // Judged outside because the problem grows: its own series, not the method's warning.
        plot.setPoints({Complex(0.5, 0)}, {StepStability::ProblemGrows});
        QVERIFY(!plot.anyOutside());
        QCOMPARE(graphNamed(plot.plot(), "hλ outside: the problem grows")->dataCount(), 1);
        QCOMPARE(graphNamed(plot.plot(), "hλ outside")->dataCount(), 0);
        plot.setTrail({Complex(-0.1, 0), Complex(-0.2, 0)});
        QCOMPARE(graphNamed(plot.plot(), "hλ along the run")->dataCount(), 2);
    }

    void exports_data()
    {
        QTest::addColumn<QString>("suffix");
        QTest::newRow("png") << "png";
        QTest::newRow("svg") << "svg";
        QTest::newRow("pdf") << "pdf";
    }

    void exports()
    {
        QFETCH(QString, suffix);
        AccuracyCostPlot accuracy;
        accuracy.setCurves(costCurves(m_run, styles({"euler", "midpoint", "rk4", "dopri5"})));
        StabilityRegionPlot stability;
        stability.setRegion("euler", stabilityRegion("euler"));
        stability.setPoints({Complex(-2.5, 0), Complex(-0.5, 0.8), Complex(-0.5, -0.8)});
        ConvergencePlot convergence;
        convergence.setCurves(convergenceCurves(m_run, styles({"euler", "midpoint", "rk4", "dopri5"})));
        const QSize size(900, 600);
        for (const auto &[name, plot] : {std::pair<QString, AnalysisPlot *>{"accuracy", &accuracy},
                                         {"stability", &stability}, {"convergence", &convergence}}) {
            const QString file = m_dir.filePath(name + "." + suffix);
            const QString error = plot->exportTo(file, size);
            QVERIFY2(error.isEmpty(), qPrintable(error));
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            if (suffix == "png") {
                const QImage image = QImage::fromData(bytes, "PNG");
                QCOMPARE(image.size(), size);
            } else if (suffix == "svg") {
                QSvgRenderer renderer(bytes);
                QVERIFY(renderer.isValid());
                QVERIFY(bytes.contains("<path") || bytes.contains("<polyline"));
            } else {
                QVERIFY(bytes.startsWith("%PDF"));
            }
        }
        QVERIFY(!accuracy.exportTo(m_dir.filePath("plot.gif")).isEmpty());
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestPlots)
#include "test_plots.moc"
