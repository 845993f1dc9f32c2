// The memory budget of a scene's kept runs (issue 14): the estimate the loader checks is the count
// of numbers the runs keep, in closed form; what it leaves is shared by the adaptive runs, whose
// step bound keptSolver cuts, and a run ended by that bound says so.

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QDir>
#include <QtTest/QtTest>

#include <cmath>
#include <string>

using namespace fieldlab;

namespace {

/// A rotation scene (2-D: 3 numbers a sample) with the given seeds count, span, frame and integrators.
Scene rotationScene(int seeds, double t1, double frame, const std::string &integrators, const std::string &more = {},
                    const std::string &timeMore = {})
{
    std::string list;
    for (int i = 0; i < seeds; ++i)
        list += std::string(i ? "," : "") + "[1, 0]";
    return parseScene(R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"}, "seeds": [)" + list +
                      R"(], "time": {"t1": )" + std::to_string(t1) + R"(, "frame": )" + std::to_string(frame) + timeMore + "}" + more +
                      R"(, "integrators": )" + integrators + "}");
}

} // namespace

class TestMemoryBudget : public QObject {
    Q_OBJECT

private slots:
    void estimateCountsSamplesInClosedForm_data()
    {
        QTest::addColumn<int>("seeds");
        QTest::addColumn<QString>("integrators");
        QTest::addColumn<QString>("more");
        QTest::addColumn<double>("numbers");
        // t1 = 10, frame 0.1: 101 frames a direction; rk4 h = 0.01: 1,000 steps; 3 numbers each.
        const QString rk4 = R"([{"method": "rk4", "h": 0.01}])";
        QTest::newRow("one fixed run") << 1 << rk4 << "" << 3.0 * (101 + 1000);
        QTest::newRow("seeds multiply") << 7 << rk4 << "" << 7 * 3.0 * (101 + 1000);
        QTest::newRow("both ways: twice") << 2 << rk4 << R"(, "direction": "both")" << 2 * 2 * 3.0 * (101 + 1000);
        QTest::newRow("an adaptive run: its frames") << 3 << R"([{"method": "dopri5", "adaptive": true}])" << "" << 3 * 3.0 * 101;
        QTest::newRow("max_steps bounds fixed steps") << 1 << R"([{"method": "euler", "h": 1e-6, "max_steps": 5000}])" << ""
                                                      << 3.0 * (101 + 5000);
        QTest::newRow("a disabled integrator keeps nothing")
            << 2 << R"([{"method": "rk4", "h": 0.01}, {"method": "euler", "h": 0.001, "enabled": false}])" << "" << 2 * 3.0 * (101 + 1000);
        QTest::newRow("shown steps: 4 numbers more a step")
            << 1 << rk4 << R"(, "show": {"steps": true})" << 3.0 * 101 + 7.0 * 1000;
    }

    void estimateCountsSamplesInClosedForm()
    {
        QFETCH(int, seeds);
        QFETCH(QString, integrators);
        QFETCH(QString, more);
        QFETCH(double, numbers);
        const Scene scene = more.contains("direction") ? rotationScene(seeds, 10, 0.1, integrators.toStdString(), "", more.toStdString())
                                                       : rotationScene(seeds, 10, 0.1, integrators.toStdString(), more.toStdString());
        const KeptEstimate e = estimateKeptNumbers(scene);
        // ceil(10 / 0.01) may be 1,001 where 10 / 0.01 rounds above 1,000: a step's numbers at most.
        QVERIFY2(std::abs(e.numbers - numbers) <= 7.0 * seeds * 2,
                 qPrintable(QStringLiteral("estimate %1, expected %2").arg(e.numbers).arg(numbers)));
        QVERIFY(!checkKeptNumbers(scene));
    }

    void theLoaderRefusesTheProductOfTheLimits()
    {
        // 40 seeds × 2 Euler runs of 1e6 steps: each limit allowed, 2.4e8 numbers together.
        std::string seeds;
        for (int i = 0; i < 40; ++i)
            seeds += std::string(i ? "," : "") + "[1, 0]";
        const std::string text = R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"}, "seeds": [)" + seeds +
                                 R"(], "time": {"t1": 10}, "integrators": [{"method": "euler", "h": 1e-5}, {"method": "rk4", "h": 1e-5}]})";
        try {
            parseScene(text);
            QFAIL("the scene is refused");
        } catch (const SceneError &e) {
            QVERIFY2(std::string(e.what()).find("the runs would keep about 2.4e+08 numbers in memory (80 runs") != std::string::npos, e.what());
        }
        // Half the seeds fit: 1.2e8.
        std::string half;
        for (int i = 0; i < 20; ++i)
            half += std::string(i ? "," : "") + "[1, 0]";
        const std::string fits = std::string(text).replace(text.find(seeds), seeds.size(), half);
        QCOMPARE(parseScene(fits).seeds.size(), std::size_t(20));
    }

    void adaptiveRunsShareWhatIsLeft()
    {
        // Two Euler runs (two seeds) of 2.5e7 steps keep 1.5e8 of the 2e8 numbers; the two dopri5
        // runs share the rest: (2e8 − 1.5e8 − frames) / 2 runs / 3 numbers a step ≈ 8.3e6 steps
        // each, below the 1e7 they ask for, so their bound is cut; the Euler runs keep theirs.
        Scene scene = rotationScene(2, 10, 1, R"([{"method": "euler", "h": 4e-7, "max_steps": 30000000},
                                                 {"method": "dopri5", "adaptive": true, "max_steps": 10000000}])");
        const KeptEstimate e = estimateKeptNumbers(scene);
        QCOMPARE(e.adaptiveRuns, std::size_t(2));
        const double expected = (kMaxKeptNumbers - e.numbers) / 2 / 3;
        QVERIFY(expected < 1e7 && expected > 1e5);
        const SolverDef adaptive = keptSolver(scene, scene.integrators[1]);
        QVERIFY2(std::abs(double(adaptive.maxSteps) - expected) <= 1,
                 qPrintable(QStringLiteral("%1 steps, expected %2").arg(adaptive.maxSteps).arg(expected)));
        QCOMPARE(keptSolver(scene, scene.integrators[0]).maxSteps, std::int64_t(30000000));
        // A run that ended on that bound says why; one that ended on its own max_steps does not.
        RunResult stopped;
        stopped.status = RunStatus::MaxSteps;
        stopped.message = "stopped after 1 steps (max-steps) at t = 0.1";
        RunResult own = stopped;
        explainKeptBound(scene.integrators[1].solver, adaptive, stopped);
        QVERIFY2(stopped.message.find("the memory budget of the scene's runs (2e+08 numbers) allows this run ") != std::string::npos,
                 stopped.message.c_str());
        explainKeptBound(scene.integrators[0].solver, keptSolver(scene, scene.integrators[0]), own);
        QCOMPARE(own.message, std::string("stopped after 1 steps (max-steps) at t = 0.1"));
    }

    void keptSolversMakeTheEstimateOnce()
    {
        // The scene of adaptiveRunsShareWhatIsLeft with a third, disabled, dopri5: it keeps nothing
        // (not in the estimate) and runs nothing, so its bound stays the one it asks for.
        Scene scene = rotationScene(2, 10, 1, R"([{"method": "euler", "h": 4e-7, "max_steps": 30000000},
                                                 {"method": "dopri5", "adaptive": true, "max_steps": 10000000},
                                                 {"method": "dopri5", "adaptive": true, "max_steps": 10000000, "enabled": false}])");
        const std::vector<SolverDef> kept = keptSolvers(scene);
        QCOMPARE(kept.size(), std::size_t(3));
        QCOMPARE(kept[0].maxSteps, keptSolver(scene, scene.integrators[0]).maxSteps);
        QCOMPARE(kept[1].maxSteps, keptSolver(scene, scene.integrators[1]).maxSteps);
        QVERIFY(kept[1].maxSteps < 10000000);
        QCOMPARE(kept[2].maxSteps, std::int64_t(10000000));
    }

    void aSmallSceneIsNotBounded()
    {
        const Scene scene = rotationScene(3, 10, 0.1, R"([{"method": "dopri5", "adaptive": true}])");
        QCOMPARE(keptSolver(scene, scene.integrators[0]).maxSteps, scene.integrators[0].solver.maxSteps);
    }

    void everyGallerySceneFits()
    {
        QDir dir(QStringLiteral(FIELDLAB_SCENES_DIR));
        const QStringList files = dir.entryList({QStringLiteral("*.json")});
        QVERIFY(files.size() >= 20);
        for (const QString &f : files) {
            const Scene scene = loadSceneFile(dir.filePath(f).toStdString());
            // Well inside: a gallery scene uses less than a hundredth of the budget.
            QVERIFY2(estimateKeptNumbers(scene).numbers < kMaxKeptNumbers / 100, qPrintable(f));
            for (const IntegratorDef &i : scene.integrators)
                QCOMPARE(keptSolver(scene, i).maxSteps, i.solver.maxSteps);
        }
    }
};

QTEST_GUILESS_MAIN(TestMemoryBudget)
#include "test_memory_budget.moc"
