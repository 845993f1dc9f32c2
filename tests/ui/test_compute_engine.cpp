// ComputeEngine's runs are the headless solver's, bit for bit: its worker threads keep one clone of
// the field and each integrator's method between jobs (a ControlledStepper serves many runs), so
// a run must not depend on the runs before it on that thread, nor on the scene computed before.

#include "run_support.h"
#include "ui_support.h"

#include "fieldlab/scene_solver.h"
#include "fieldlab/stability_check.h"
#include "render/scene_renderer.h"

#include <QEventLoop>
#include <QTimer>
#include <QtTest>

#include <cmath>
#include <optional>

namespace fieldlab {

namespace {

/// Waits until every run and reference of the engine's scene is in.
bool settle(ComputeEngine &engine, const Scene &scene)
{
    QEventLoop loop;
    QObject::connect(&engine, &ComputeEngine::allFinished, &loop, &QEventLoop::quit);
    QTimer::singleShot(testing::kComputeTimeoutMs, &loop, &QEventLoop::quit);
    if (!testing::allComplete(engine, scene))
        loop.exec();
    return testing::allComplete(engine, scene);
}

/// method at a fixed step h, or adaptive at atol = rtol = 1e-6 with h its first try (0: automatic).
IntegratorDef integrator(const std::string &method, double h, bool adaptive = false)
{
    IntegratorDef i;
    i.solver = adaptive ? testing::adaptiveDef(method, 1e-6) : testing::fixedDef(method, h);
    i.solver.h = h;
    return i;
}

/// Van der Pol at μ, five seeds, explicit, implicit and adaptive methods (dopri5, rk4 by step doubling).
Scene vanDerPol(double mu, TimeDirection direction)
{
    Scene scene;
    scene.field = PresetFieldDef{"van-der-pol", {{"mu", mu}}};
    scene.time = {0, 4, 0.1};
    scene.time.direction = direction;
    scene.seeds = {{2, 0}, {-1, 1}, {0.5, -2}, {3, 3}, {-2.5, 0.2}};
    scene.integrators = {integrator("euler", 0.05), integrator("rk4", 0.1), integrator("implicit-midpoint", 0.1),
                         integrator("dopri5", 0, true), integrator("rk4", 0.1, true)};
    scene.show.exact = false;
    return scene;
}

} // namespace

class TestComputeEngine : public QObject {
    Q_OBJECT

private slots:
    void runsAreTheSolversBitForBit_data()
    {
        QTest::addColumn<double>("firstMu");
        QTest::addColumn<double>("mu");
        QTest::addColumn<int>("direction");
        QTest::newRow("after another field, forward") << 1.0 << 3.0 << int(TimeDirection::OneWay);
        QTest::newRow("after another field, both ways") << 3.0 << 0.5 << int(TimeDirection::Both);
        QTest::newRow("the same scene twice") << 1.0 << 1.0 << int(TimeDirection::OneWay);
    }

    void runsAreTheSolversBitForBit()
    {
        QFETCH(double, firstMu);
        QFETCH(double, mu);
        QFETCH(int, direction);
        ComputeEngine engine;
        // A first scene warms every worker's kept field and methods.
        const Scene first = vanDerPol(firstMu, TimeDirection(direction));
        engine.setScene(first);
        QVERIFY(settle(engine, first));
        const Scene scene = vanDerPol(mu, TimeDirection(direction));
        engine.setScene(scene);
        QVERIFY(settle(engine, scene));
        // A moved seed recomputes its runs on whichever worker is free.
        Scene moved = scene;
        moved.seeds[2] = {1.5, 1.5};
        engine.updateSeed(moved, 2);
        QVERIFY(settle(engine, moved));

        // The same runs, one after another with one method built per integrator, as the engine
        // computes them: every step recorded for the stability check.
        const std::vector<SceneRun> runs = solveScene(moved, [&moved](const IntegratorDef &i) {
            OutputDef output = displayOutput(moved, i);
            output.recordSteps = true;
            return output;
        });
        QCOMPARE(runs.size(), engine.outcomes().size());
        int ok = 0;
        const std::unique_ptr<System> field = buildSystem(moved.field);
        for (const SceneRun &run : runs) {
            const auto it = engine.outcomes().find({run.integrator, run.seed});
            QVERIFY(it != engine.outcomes().end());
            const RunOutcome &outcome = *it->second;
            const QString where = QStringLiteral("%1 on seed %2")
                                      .arg(QString::fromStdString(moved.integrators[run.integrator].solver.method))
                                      .arg(run.seed);
            QVERIFY2(outcome.result.status == run.result.status, qPrintable(where + ": another status"));
            QVERIFY2(outcome.trajectory.times == run.trajectory.times, qPrintable(where + ": times differ"));
            QVERIFY2(outcome.trajectory.states == run.trajectory.states, qPrintable(where + ": states differ"));
            ok += run.result.status == RunStatus::Ok ? 1 : 0;
            QCOMPARE(outcome.result.stats.accepted, run.result.stats.accepted);
            QCOMPARE(outcome.result.stats.rejected, run.result.stats.rejected);
            QCOMPARE(outcome.result.stats.fEvals, run.result.stats.fEvals);
            // The check the engine made is the one of the same steps.
            const StabilityReport expected = checkStability(*field, keptSolver(moved, moved.integrators[run.integrator]), run.trajectory);
            QCOMPARE(outcome.stability.checkedSteps, expected.checkedSteps);
            QCOMPARE(outcome.stability.outsideSteps, expected.outsideSteps);
            QCOMPARE(outcome.stability.unstable.has_value(), expected.unstable.has_value());
            QCOMPARE(outcome.stability.peakGrowth, expected.peakGrowth);
        }
        QVERIFY2(ok >= int(runs.size()) / 2, "most runs reach t1 (the comparison is of whole runs)");
    }

    /// A field that cannot be built ends every run with the reason; the UI thread's setScene does
    /// not throw (the memory budget's estimate needs the field's dimension, which an unknown
    /// preset has not).
    void aFieldThatCannotBeBuiltEndsItsRuns()
    {
        Scene scene = vanDerPol(1, TimeDirection::OneWay);
        scene.field = PresetFieldDef{"no-such-preset", {}};
        ComputeEngine engine;
        try {
            engine.setScene(scene);
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("setScene threw: %1").arg(QString::fromUtf8(e.what()))));
        }
        QVERIFY(settle(engine, scene));
        QCOMPARE(engine.outcomes().size(), scene.integrators.size() * scene.seeds.size());
        for (const auto &[key, outcome] : engine.outcomes()) {
            QCOMPARE(outcome->result.status, RunStatus::InvalidInput);
            QVERIFY2(outcome->result.message.find("no-such-preset") != std::string::npos, outcome->result.message.c_str());
        }
    }

    /// Before a run arrives the 3-D box spans the starts (a particle scene's from its particles,
    /// built from their definition): scanned once for the scene, not again on each paint or mouse
    /// move (each makes a render input and a camera), and anew for another scene.
    void theStartsBoxIsScannedOncePerScene()
    {
        Scene cloth = testing::resourceScene(QStringLiteral(":/scenes/28-cloth-3d.json"));
        Scene lorenz = testing::resourceScene(QStringLiteral(":/scenes/26-lorenz-3d.json"));
        for (Scene *scene : {&cloth, &lorenz}) {
            QVERIFY(view3dActive(*scene));
            for (IntegratorDef &i : scene->integrators)
                i.enabled = false; // no run ever arrives
            scene->show.exact = false;
        }
        ComputeEngine engine;
        const SceneRenderer renderer;
        const QRectF target(0, 0, 600, 400);
        auto cameras = [&](const Scene &scene, int count) {
            std::optional<Camera3d> camera;
            for (int k = 0; k < count; ++k)
                camera = renderer.camera3d(engine.renderInput(scene, nullptr, std::nan("")), target);
            return *camera;
        };
        engine.setScene(cloth);
        const long before = SceneRenderer::box3dScans();
        const Camera3d first = cameras(cloth, 10);
        QCOMPARE(SceneRenderer::box3dScans(), before + 1);
        // The box is the one a scan of the same input makes.
        RenderInput bare = engine.renderInput(cloth, nullptr, std::nan(""));
        bare.box3d.reset();
        QCOMPARE(first.lo(), SceneRenderer::box3d(bare)[0]);
        QCOMPARE(first.hi(), SceneRenderer::box3d(bare)[1]);
        // Another scene: its own box, once.
        engine.setScene(lorenz);
        const long afterCloth = SceneRenderer::box3dScans();
        const Camera3d second = cameras(lorenz, 10);
        QCOMPARE(SceneRenderer::box3dScans(), afterCloth + 1);
        QVERIFY(second.lo() != first.lo());
    }

    /// Particles that cannot be built have no start: nothing runs, and setScene does not throw.
    void particlesThatCannotBeBuiltStartNothing()
    {
        Scene scene = vanDerPol(1, TimeDirection::OneWay);
        scene.field = ParticlesDef{}; // no particle
        scene.seeds.clear();
        ComputeEngine engine;
        try {
            engine.setScene(scene);
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("setScene threw: %1").arg(QString::fromUtf8(e.what()))));
        }
        QCOMPARE(engine.pending(), 0);
        QVERIFY(engine.outcomes().empty());
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestComputeEngine)
#include "test_compute_engine.moc"
