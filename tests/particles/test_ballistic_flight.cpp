// The bouncing ball's closed form (ballistic_flight.h), the exact curve a particle scene shows
// when only gravity and one floor act. Held to the formula: a ball dropped from H above the floor
// under g, restitution e, first lands at t_1 = √(2H/g) and then at
//   t_k = t_1 (1 + 2e + 2e² + … + 2e^(k−1)),
// its apex after impact k at t_k + e^k √(2gH)/g, e^(2k) H above the floor; with e < 1 the
// impacts accumulate at t∞ = t_1 (1 + 2e/(1 − e)) and the ball rests on the floor from there. Its
// horizontal motion is x0 + vx t + gx t²/2 throughout. Tolerances: 1e-12 s and 1e-12 m against
// the formula (both are round-off of the same few operations, ~1e-15 per impact); 1e-7 m against
// dopri5 at atol = rtol = 1e-10, whose parabolas are exact and impacts found to round-off (the
// run's own error, ~1e-9 m, is what remains). And nothing else: a drag, a spring, a second ground
// or a run backward in time has no closed form here, and no exact curve is shown.

#include "particle_support.h"

#include "fieldlab/ballistic_flight.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solution.h"
#include "fieldlab/scene_solver.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace testing;

namespace {

Scene ballScene(double height, double floor, double e, double vx, double gx, double gy, double t1)
{
    Scene scene;
    ParticlesDef def;
    def.particles = {particle(0, floor + height, vx, 0)};
    def.effects = {gravity(gx, gy), ground(floor, e)};
    scene.field = def;
    scene.seeds.clear();
    scene.time = {0, t1, 0.01};
    scene.show.exact = true;
    return scene;
}

/// The closed form's state at t: the last sample of the curve ending at t.
Vector closedFormAt(const ParticlesDef &def, const std::vector<double> &x0, double t)
{
    const Trajectory curve = ballisticFlight(def, x0, 0, t, 0.5);
    return curve.state(curve.size() - 1);
}

} // namespace

class TestBallisticFlight : public QObject {
    Q_OBJECT

private slots:
    void impactsAndApexesFollowTheFormula_data()
    {
        QTest::addColumn<double>("height");
        QTest::addColumn<double>("floor");
        QTest::addColumn<double>("e");
        QTest::addColumn<double>("vx");
        QTest::addColumn<double>("g");
        QTest::addColumn<double>("t1");
        QTest::newRow("the lesson: 1 m, e = 0.8") << 1.0 << 0.0 << 0.8 << 0.5 << 9.81 << 3.0;
        QTest::newRow("2 m on a floor at 0.25, e = 0.5") << 2.0 << 0.25 << 0.5 << 0.0 << 9.81 << 3.0;
        QTest::newRow("elastic under the Moon's g") << 0.5 << 0.0 << 1.0 << -0.3 << 1.62 << 6.0;
        QTest::newRow("e = 0.9, 40 s") << 1.0 << 0.0 << 0.9 << 0.1 << 9.81 << 40.0;
    }

    void impactsAndApexesFollowTheFormula()
    {
        QFETCH(double, height);
        QFETCH(double, floor);
        QFETCH(double, e);
        QFETCH(double, vx);
        QFETCH(double, g);
        QFETCH(double, t1);
        const Scene scene = ballScene(height, floor, e, vx, 0, -g, t1);
        const auto &def = std::get<ParticlesDef>(scene.field);
        QVERIFY(hasBallisticClosedForm(def));
        const std::vector<double> x0 = initialStates(scene).front();
        const std::vector<double> impacts = ballisticImpacts(def, x0, 0, t1).front();
        const double tFirst = std::sqrt(2 * height / g), v1 = std::sqrt(2 * g * height);
        const double tRest = e < 1 ? tFirst * (1 + 2 * e / (1 - e)) : INFINITY;
        // Impact k at t_1 (1 + 2 Σ_{j<k} e^j); a resting particle's last entry is t∞.
        std::size_t expectedCount = 0;
        for (double t = tFirst, flight = 2 * e * v1 / g; t <= t1 && expectedCount < 1000 && t < tRest; t += flight, flight *= e)
            ++expectedCount;
        QVERIFY2(impacts.size() >= std::min<std::size_t>(expectedCount, 5),
                 qPrintable(QStringLiteral("%1 impacts, the formula has %2 by t1").arg(impacts.size()).arg(expectedCount)));
        double sum = 1;
        for (std::size_t k = 0; k < std::min<std::size_t>(impacts.size(), 30); ++k) {
            const double expected = tFirst * sum;
            if (expected >= tRest - 1e-9)
                break;
            QVERIFY2(std::abs(impacts[k] - expected) <= 1e-12 * double(k + 1),
                     qPrintable(QStringLiteral("impact %1 at %2, the formula says %3").arg(k + 1).arg(impacts[k], 0, 'g', 17).arg(expected, 0, 'g', 17)));
            // The apex after it: e^(2(k+1)) H above the floor, e^(k+1) v1 / g later.
            const double up = std::pow(e, double(k + 1)) * v1, tApex = expected + up / g;
            if (tApex < t1) {
                const Vector apex = closedFormAt(def, x0, tApex);
                QVERIFY2(std::abs(apex[1] - (floor + std::pow(e, 2.0 * double(k + 1)) * height)) <= 1e-12,
                         qPrintable(QStringLiteral("apex %1 at height %2, the formula says %3")
                                        .arg(k + 1).arg(apex[1], 0, 'g', 17).arg(floor + std::pow(e, 2.0 * double(k + 1)) * height, 0, 'g', 17)));
                QVERIFY2(std::abs(apex[3]) <= 1e-12, qPrintable(QStringLiteral("vy = %1 at apex %2").arg(apex[3]).arg(k + 1)));
                QVERIFY2(std::abs(apex[0] - vx * tApex) <= 1e-12, "x moves at vx throughout");
            }
            sum += 2 * std::pow(e, double(k + 1));
        }
        // Past t∞ it rests on the floor.
        if (tRest < t1) {
            const Vector rest = closedFormAt(def, x0, 0.5 * (tRest + t1));
            QCOMPARE(rest[1], floor);
            QCOMPARE(rest[3], 0.0);
        }
    }

    void agreesWithATightDopri5Run_data()
    {
        QTest::addColumn<double>("e");
        QTest::addColumn<double>("gx");
        QTest::newRow("e = 0.8") << 0.8 << 0.0;
        QTest::newRow("e = 0.75, a sideways pull (t∞ = 7 t_1 = 3.16 s, after the span)") << 0.75 << 0.7;
        QTest::newRow("elastic") << 1.0 << 0.0;
    }

    void agreesWithATightDopri5Run()
    {
        QFETCH(double, e);
        QFETCH(double, gx);
        Scene scene = ballScene(1, 0, e, 0.5, gx, -9.81, 3);
        IntegratorDef dopri5;
        dopri5.solver.method = "dopri5";
        dopri5.solver.adaptive = true;
        dopri5.solver.tolerance = Tolerance::mixed(1e-10, 1e-10);
        scene.integrators = {dopri5};
        OutputDef frames;
        frames.kind = OutputDef::Kind::Frames;
        frames.frameInterval = 0.01;
        const std::vector<SceneRun> runs = solveScene(scene, frames);
        QCOMPARE(runs.size(), std::size_t(1));
        QVERIFY2(runs[0].result.status == RunStatus::Ok, runs[0].result.message.c_str());
        const auto &def = std::get<ParticlesDef>(scene.field);
        const std::vector<double> x0 = initialStates(scene).front();
        const Trajectory &run = runs[0].trajectory;
        QVERIFY(run.size() >= 300);
        double worst = 0, at = 0;
        for (std::size_t k = 1; k < run.size(); ++k) {
            const Vector exact = closedFormAt(def, x0, run.times[k]);
            const double d = (run.state(k).head(2) - exact.head(2)).norm();
            if (d > worst) {
                worst = d;
                at = run.times[k];
            }
        }
        QVERIFY2(worst <= 1e-7, qPrintable(QStringLiteral("dopri5 is %1 m from the closed form at t = %2").arg(worst).arg(at)));
    }

    void theGalleryBallShowsItsClosedForm()
    {
        const Scene scene = loadSceneFile(FIELDLAB_SCENES_DIR "/21-bouncing-ball.json");
        QVERIFY(scene.show.exact);
        const SceneSolution solution = solveForDisplay(scene);
        QCOMPARE(solution.exact.size(), std::size_t(1));
        const Trajectory &exact = solution.exact.front();
        QVERIFY2(exact.size() >= 300, qPrintable(QStringLiteral("%1 samples").arg(exact.size())));
        // The lesson's numbers: impacts at 0.452, 1.174, 1.752, 2.214 and 2.584 s, each a sample.
        const auto &def = std::get<ParticlesDef>(scene.field);
        const std::vector<double> impacts = ballisticImpacts(def, initialStates(scene).front(), scene.time.t0, scene.time.t1).front();
        const double lesson[] = {0.452, 1.174, 1.752, 2.214, 2.584};
        QVERIFY(impacts.size() >= 5);
        for (std::size_t k = 0; k < 5; ++k) {
            QVERIFY2(std::abs(impacts[k] - lesson[k]) <= 0.0005,
                     qPrintable(QStringLiteral("impact %1 at %2, the lesson says %3").arg(k + 1).arg(impacts[k]).arg(lesson[k])));
            QVERIFY2(std::find(exact.times.begin(), exact.times.end(), impacts[k]) != exact.times.end(),
                     qPrintable(QStringLiteral("impact %1 is not a sample of the curve").arg(k + 1)));
        }
    }

    void noClosedFormWhereOtherEffectsAct_data()
    {
        QTest::addColumn<int>("extra"); // 0 drag, 1 a second ground, 2 a spring, 3 wind; 4 none but both directions
        QTest::newRow("drag") << 0;
        QTest::newRow("a second ground") << 1;
        QTest::newRow("a spring") << 2;
        QTest::newRow("wind") << 3;
        QTest::newRow("integrated both ways") << 4;
    }

    void noClosedFormWhereOtherEffectsAct()
    {
        QFETCH(int, extra);
        Scene scene = ballScene(1, 0, 0.8, 0, 0, -9.81, 2);
        auto &def = std::get<ParticlesDef>(scene.field);
        switch (extra) {
        case 0: def.effects.push_back(DragDef{0.1}); break;
        case 1: def.effects.push_back(ground(-1, 0.5)); break;
        case 2:
            def.particles.push_back(particle(1, 1));
            def.effects.push_back(spring(0, 1, 10, 1));
            break;
        case 3: def.effects.push_back(wind(1, 0, 0.1)); break;
        default: scene.time.direction = TimeDirection::Both; break;
        }
        QCOMPARE(hasBallisticClosedForm(def), extra == 4);
        const std::unique_ptr<System> field = buildSystem(scene.field);
        QCOMPARE(exactCurve(*field, scene, initialStates(scene).front()).size(), std::size_t(0));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestBallisticFlight)
#include "test_ballistic_flight.moc"
