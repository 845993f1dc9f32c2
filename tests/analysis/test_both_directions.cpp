// Both directions of time from one seed: backward then forward returns to the seed, the joined
// trajectory runs through the seed in increasing t, and scenes say "direction" in their files.

#include "fieldlab/both_directions.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <cmath>
#include <numbers>

namespace fieldlab {

namespace {

SolverDef dopri5(double tol)
{
    SolverDef def;
    def.method = "dopri5";
    def.adaptive = true;
    def.h = 0;
    def.tolerance = Tolerance::mixed(tol, tol);
    return def;
}

Vector point(double x, double y)
{
    Vector v(2);
    v << x, y;
    return v;
}

std::string sceneWithTime(const std::string &time)
{
    return R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"}, "time": )" + time + "}";
}

} // namespace

class TestBothDirections : public QObject {
    Q_OBJECT

private slots:
    void everyMethodIntegratesBackward_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("bound");
        // Rotation over T = 1 backward: fixed steps h = 1e-3 give an error ≲ T·h^p (Euler's
        // growth (1 + h²)^{n/2} − 1 ≈ T·h/2); the bound is 2·T·h^p. Adaptive runs at 1e-9: 1e-6.
        const double h = 1e-3;
        // (The methods of X = (x, v) run on the harmonic oscillator, the rotation's second-order twin.)
        for (const MethodInfo &info : methodCatalog()) {
            const bool adaptive = info.adaptiveOnly || info.errorOrder > 0;
            const double bound = adaptive ? 1e-6 : std::max(2 * std::pow(h, info.order), 1e-12);
            QTest::newRow(info.name.c_str()) << QString::fromStdString(info.name) << adaptive << bound;
        }
    }

    void everyMethodIntegratesBackward()
    {
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(double, bound);
        const bool secondOrder = findMethod(method.toStdString())->secondOrder;
        const auto system = makePreset(secondOrder ? "harmonic" : "rotation");
        SolverDef def = dopri5(1e-9);
        def.method = method.toStdString();
        def.adaptive = adaptive;
        def.h = adaptive ? 0 : 1e-3;
        // Every step end, and regular frames, run downward in t to t1 < t0.
        for (const auto kind : {OutputDef::Kind::EveryStep, OutputDef::Kind::Frames}) {
            OutputDef output;
            output.kind = kind;
            output.frameInterval = 0.125;
            Trajectory run;
            const RunResult result = integrate(*system, def, {0.5, -0.5, point(1, 0)}, output, run);
            QCOMPARE(result.status, RunStatus::Ok);
            QCOMPARE(result.tEnd, -0.5);
            QCOMPARE(run.times.back(), -0.5);
            for (std::size_t k = 1; k < run.size(); ++k)
                QVERIFY(run.times[k] < run.times[k - 1]);
            if (kind == OutputDef::Kind::Frames) {
                QCOMPARE(run.size(), std::size_t(9)); // 0.5, 0.375, …, −0.5
                QCOMPARE(run.times[4], 0.0);
            }
            // From (1, 0) at t = 0.5 to t = −0.5: the rotation turns by −1, the oscillator (x, v) too, mirrored.
            const Vector expected = secondOrder ? point(std::cos(1.0), std::sin(1.0)) : point(std::cos(1.0), -std::sin(1.0));
            const double error = (run.state(run.size() - 1) - expected).norm();
            QVERIFY2(error < bound, qPrintable(QStringLiteral("error %1, bound %2").arg(error).arg(bound)));
        }
    }

    void backwardThenForwardReturnsToTheSeed_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("span");
        QTest::addColumn<double>("tolerance");
        // dopri5 at 1e-11: the global error grows with the flow's expansion, at most e^{|λ|T}
        // (VdP: |div f| = μ|1 − x²| ≤ 3 for |x| ≤ 2, over T = 3); the bounds leave room for it.
        QTest::newRow("rotation, a turn") << "rotation" << 2 * std::numbers::pi << 1e-9;
        QTest::newRow("damped spring") << "damped-spring" << 5.0 << 1e-8;
        QTest::newRow("Van der Pol") << "van-der-pol" << 3.0 << 1e-6;
    }

    void backwardThenForwardReturnsToTheSeed()
    {
        QFETCH(QString, preset);
        QFETCH(double, span);
        QFETCH(double, tolerance);
        const auto system = makePreset(preset.toStdString());
        const Vector seed = point(1, 0.5);
        // Backward (t1 < t0) from the seed, then forward from where that ended, over the same span.
        Trajectory back, forth;
        const RunResult b = integrate(*system, dopri5(1e-11), {2, 2 - span, seed}, OutputDef{}, back);
        QCOMPARE(b.status, RunStatus::Ok);
        QCOMPARE(back.times.back(), 2 - span);
        QVERIFY(back.times[1] < back.times[0]);
        const RunResult f = integrate(*system, dopri5(1e-11), {2 - span, 2, back.state(back.size() - 1)}, OutputDef{}, forth);
        QCOMPARE(f.status, RunStatus::Ok);
        const double error = (forth.state(forth.size() - 1) - seed).norm();
        QVERIFY2(error < tolerance, qPrintable(QString::number(error)));
    }

    void bothDirectionsJoinThroughTheSeed()
    {
        // Rotation: X(t) = R(t − t0) X₀, so the two ends are the seed turned by ∓span.
        const auto system = makePreset("rotation");
        const Vector seed = point(1, 0);
        const double t0 = 1, span = 1.5;
        // The span is |t1 − t0|: t1 on either side of t0 gives the same two runs.
        for (const double t1 : {t0 + span, t0 - span}) {
            const BothDirections runs = integrateBothDirections(*system, dopri5(1e-10), {t0, t1, seed}, OutputDef{});
            QCOMPARE(runs.backwardResult.status, RunStatus::Ok);
            QCOMPARE(runs.forwardResult.status, RunStatus::Ok);
            QCOMPARE(runs.backward.times.back(), t0 - span);
            QCOMPARE(runs.forward.times.back(), t0 + span);
            QVERIFY((runs.backward.state(runs.backward.size() - 1) - point(std::cos(span), -std::sin(span))).norm() < 1e-8);
            QVERIFY((runs.forward.state(runs.forward.size() - 1) - point(std::cos(span), std::sin(span))).norm() < 1e-8);
            const Trajectory all = runs.joined();
            QCOMPARE(all.dimension, 2);
            QCOMPARE(all.size(), runs.backward.size() + runs.forward.size() - 1); // the seed once
            QCOMPARE(all.states.size(), all.size() * 2);
            QCOMPARE(all.times.front(), t0 - span);
            QCOMPARE(all.times.back(), t0 + span);
            int seeds = 0;
            for (std::size_t k = 0; k < all.size(); ++k) {
                if (k > 0)
                    QVERIFY(all.times[k] > all.times[k - 1]);
                seeds += all.times[k] == t0;
                // Every sample on the unit circle, at the angle its time says.
                const Vector x = all.state(k);
                QVERIFY((x - point(std::cos(all.times[k] - t0), std::sin(all.times[k] - t0))).norm() < 1e-8);
            }
            QCOMPARE(seeds, 1);
        }
    }

    void badSpanIsRefusedInBothRuns()
    {
        const auto system = makePreset("rotation");
        const BothDirections runs = integrateBothDirections(*system, dopri5(1e-8), {0, 0, point(1, 0)}, OutputDef{});
        QCOMPARE(runs.backwardResult.status, RunStatus::InvalidInput);
        QCOMPARE(runs.forwardResult.status, RunStatus::InvalidInput);
        QVERIFY(QString::fromStdString(runs.forwardResult.message).contains("t1"));
        QVERIFY(runs.joined().size() == 0);
    }

    void sceneDirection_data()
    {
        QTest::addColumn<QString>("time");
        QTest::addColumn<int>("direction");
        QTest::newRow("absent: one way, as every version-1 file") << R"({"t0": 0, "t1": 5})" << int(TimeDirection::OneWay);
        QTest::newRow("one-way") << R"({"t1": -5, "direction": "one-way"})" << int(TimeDirection::OneWay);
        QTest::newRow("both") << R"({"t1": 5, "direction": "both"})" << int(TimeDirection::Both);
        QTest::newRow("backward") << R"({"t1": 5, "direction": "backward"})" << int(TimeDirection::Backward);
    }

    void sceneDirection()
    {
        QFETCH(QString, time);
        QFETCH(int, direction);
        const Scene scene = parseScene(sceneWithTime(time.toStdString()));
        QCOMPARE(int(scene.time.direction), direction);
        // Saved and read back the same; the default is not written, so older readers still accept it.
        const std::string text = serializeScene(scene);
        QCOMPARE(int(parseScene(text).time.direction), direction);
        QCOMPARE(text.find("direction") != std::string::npos, direction != int(TimeDirection::OneWay));
    }

    void badSceneDirectionNamesItsPath_data()
    {
        QTest::addColumn<QString>("time");
        QTest::addColumn<QString>("reason");
        QTest::newRow("unknown word") << R"({"direction": "backwards"})" << "must be 'one-way', 'both' or 'backward'";
        QTest::newRow("a number") << R"({"direction": -1})" << "must be a string";
        QTest::newRow("a flag") << R"({"direction": true})" << "must be a string";
    }

    void badSceneDirectionNamesItsPath()
    {
        QFETCH(QString, time);
        QFETCH(QString, reason);
        try {
            parseScene(sceneWithTime(time.toStdString()));
            QFAIL("accepted");
        } catch (const SceneError &e) {
            QCOMPARE(QString::fromStdString(e.path()), QStringLiteral("time.direction"));
            QVERIFY2(QString::fromStdString(e.reason()).contains(reason), e.what());
        }
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestBothDirections)
#include "test_both_directions.moc"
