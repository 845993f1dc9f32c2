// The figures the geometric and multistep lessons state in their "what to look for" texts, each
// measured on the scene itself (and on the variation the "what to do" text asks for) and held to
// the theory it illustrates: the pendulum's energy under RK4, Verlet and Gauss–Legendre, and the
// Adams methods' growth factors against their characteristic roots.

#include "fieldlab/invariant.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/stability_function.h"

#include <QDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

Scene lesson(const char *file)
{
    return loadSceneFile(QDir(QStringLiteral(FIELDLAB_SCENES_DIR)).filePath(QString::fromLatin1(file)).toStdString());
}

/// The runs of the scene's one seed, every accepted step kept.
std::vector<SceneRun> runsOf(const Scene &scene)
{
    OutputDef output;
    output.kind = OutputDef::Kind::EveryStep;
    return solveScene(scene, output);
}

/// Largest |E(t) − E(t0)| over ta ≤ t ≤ tb, relative to the swing energy E(t0) − E_bottom: the
/// share of the energy the pendulum swings with that the method has gained or lost.
double swingEnergyError(const Scene &scene, const Trajectory &t, double ta, double tb)
{
    const Invariant energy(scene.field, *presetInvariant("pendulum"));
    const auto &parameters = std::get<PresetFieldDef>(scene.field).parameters;
    const double bottom = -parameters.at("g") / parameters.at("L"); // E at θ = 0, ω = 0
    const double e0 = energy.value(t.times.front(), t.state(0));
    double worst = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t.times[k] >= ta && t.times[k] <= tb)
            worst = std::max(worst, std::abs(energy.value(t.times[k], t.state(k)) - e0));
    return worst / (e0 - bottom);
}

} // namespace

class TestLessonFigures : public QObject {
    Q_OBJECT

private slots:
    void leapfrogEnergy_data()
    {
        QTest::addColumn<int>("integrator");
        QTest::addColumn<double>("h");        // 0: the scene's own step
        QTest::addColumn<double>("firstTenth"); // stated share over 0 ≤ t ≤ 10
        QTest::addColumn<double>("lastTenth");  // … over 90 ≤ t ≤ 100
        QTest::addColumn<double>("tolerance");  // absolute, on the stated rounding
        QTest::newRow("rk4 loses 8 % then 61 %") << 0 << 0.0 << 0.08 << 0.61 << 0.01;
        QTest::newRow("verlet within 14 %, not growing") << 1 << 0.0 << 0.14 << 0.14 << 0.005;
        QTest::newRow("gauss4 within 0.04 %") << 2 << 0.0 << 0.0004 << 0.0004 << 0.00005;
        QTest::newRow("verlet at h/4 within 0.9 %") << 1 << 0.0625 << 0.009 << 0.009 << 0.0005;
    }

    void leapfrogEnergy()
    {
        QFETCH(int, integrator);
        QFETCH(double, h);
        QFETCH(double, firstTenth);
        QFETCH(double, lastTenth);
        QFETCH(double, tolerance);
        Scene scene = lesson("22-leapfrog-energy.json");
        QCOMPARE(scene.time.t1, 100.0);
        for (std::size_t i = 0; i < scene.integrators.size(); ++i)
            scene.integrators[i].enabled = int(i) == integrator;
        if (h > 0)
            scene.integrators[std::size_t(integrator)].solver.h = h;
        const std::vector<SceneRun> runs = runsOf(scene);
        QCOMPARE(runs.size(), std::size_t(1));
        const Trajectory &t = runs.front().trajectory;
        const double first = swingEnergyError(scene, t, 0, 10), last = swingEnergyError(scene, t, 90, 100);
        qInfo("%s: swing energy error %.4f over the first 10 s, %.4f over the last", QTest::currentDataTag(), first, last);
        QVERIFY2(std::abs(first - firstTenth) <= tolerance, qPrintable(QString::number(first)));
        QVERIFY2(std::abs(last - lastTenth) <= tolerance, qPrintable(QString::number(last)));
        if (integrator == 0) {
            // Lost, not gained (RK4's |R(iy)| < 1 damps the swing): the energy left at t1 is a
            // swing to θmax = acos(1 − (E − E_bottom) L/g) = 0.61 rad.
            const Invariant energy(scene.field, *presetInvariant("pendulum"));
            const auto &parameters = std::get<PresetFieldDef>(scene.field).parameters;
            const double gOverL = parameters.at("g") / parameters.at("L");
            const double left = energy.value(t.times.back(), t.state(t.size() - 1)) + gOverL;
            QVERIFY2(left < energy.value(t.times.front(), t.state(0)) + gOverL, "RK4 gained energy");
            const double swing = std::acos(1 - left / gOverL);
            QVERIFY2(std::abs(swing - 0.61) <= 0.005, qPrintable(QString::number(swing)));
        }
    }

    /// The symplectic method's error scales as h²: a quarter of the step, a sixteenth of the error.
    void leapfrogErrorIsSecondOrder()
    {
        Scene scene = lesson("22-leapfrog-energy.json");
        scene.integrators = {scene.integrators[1]};
        const double coarse = swingEnergyError(scene, runsOf(scene).front().trajectory, 0, 100);
        scene.integrators[0].solver.h /= 4;
        const double fine = swingEnergyError(scene, runsOf(scene).front().trajectory, 0, 100);
        QVERIFY2(std::abs(coarse / fine - 16) <= 1.0, qPrintable(QString::number(coarse / fine)));
    }

    /// AB4 at hk = 1 grows by its largest characteristic root a step; ABM4 and RK4 decay; AB4 at
    /// h = 0.025 costs one evaluation a step plus three for each of its three RK4 starting steps.
    void adamsStart()
    {
        const Scene scene = lesson("23-adams-start.json");
        const auto &parameters = std::get<PresetFieldDef>(scene.field).parameters;
        const double k = parameters.at("k");
        const std::vector<SceneRun> runs = runsOf(scene);
        QCOMPARE(runs.size(), std::size_t(4));
        auto y = [&](std::size_t run, std::size_t back) {
            const Trajectory &t = runs[run].trajectory;
            return t.state(t.size() - 1 - back)[1];
        };
        const double z = -k * scene.integrators[0].solver.h;
        QCOMPARE(z, -1.0);
        // The last step is whole (5 = 50 × 0.1), so the ratio of its two ends is the root itself.
        const double ratio = y(0, 0) / y(0, 1);
        QVERIFY2(std::abs(std::abs(ratio) - stepGrowth("ab4", z)) <= 1e-6 * stepGrowth("ab4", z), qPrintable(QString::number(ratio)));
        QVERIFY2(ratio < 0 && std::abs(std::abs(ratio) - 2.53) < 0.005, qPrintable(QString::number(ratio)));
        QVERIFY2(std::abs(y(0, 0)) > 1e16 && std::abs(y(0, 0)) < 1e18, qPrintable(QString::number(y(0, 0))));
        QVERIFY2(std::abs(y(1, 0) + 7e-7) < 0.5e-7, qPrintable(QString::number(y(1, 0))));
        // RK4 multiplies y by R(−1) = 0.375 a step: 0.375⁵⁰ = 5.0e-22 against e⁻⁵⁰ = 1.9e-22.
        QVERIFY2(std::abs(y(2, 0) / std::pow(stepGrowth("rk4", z), 50) - 1) < 1e-9, qPrintable(QString::number(y(2, 0))));
        QVERIFY2(std::abs(y(3, 0)) < 1e-14, qPrintable(QString::number(y(3, 0))));
        QCOMPARE(runs[2].result.stats.fEvals, std::int64_t(200));
        QCOMPARE(runs[3].result.stats.fEvals, std::int64_t(209));
        QCOMPARE(runs[3].result.stats.starterSteps, std::int64_t(3));
    }

    /// At hk = 0.3, AB4's real-axis limit, its root −1 keeps a ±9e-5 oscillation for ever.
    void adamsAtItsLimit()
    {
        Scene scene = lesson("23-adams-start.json");
        scene.integrators = {scene.integrators[0]};
        scene.integrators[0].solver.h = 0.03;
        QVERIFY(std::abs(stepGrowth("ab4", -0.3) - 1) < 1e-9);
        const std::vector<SceneRun> runs = runsOf(scene);
        const Trajectory &t = runs.front().trajectory;
        // Samples at t ≈ 1.8 and t ≈ 4.8, both whole steps of the run (the last, shortened, is not).
        auto near = [&](double time) {
            std::size_t best = 0;
            for (std::size_t k = 0; k < t.size(); ++k)
                if (std::abs(t.times[k] - time) < std::abs(t.times[best] - time))
                    best = k;
            return std::abs(t.state(best)[1]);
        };
        QVERIFY2(std::abs(near(1.8) - 9e-5) < 0.05e-5, qPrintable(QString::number(near(1.8))));
        QVERIFY2(std::abs(near(4.8) / near(1.8) - 1) < 1e-3, qPrintable(QString::number(near(4.8) / near(1.8))));
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestLessonFigures)
#include "test_lesson_figures.moc"
