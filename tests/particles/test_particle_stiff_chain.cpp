// The stiff spring chain of the gallery (19-stiff-spring-chain.json): eight unit masses, the first
// pinned, on seven springs of k = 1e5 N/m and rest 0.5 m, laid out horizontally at rest, under
// gravity, stepped at the animation rate h = 1/60 s for 3 s.
//
// Theory:
// - The fastest mode of the chain has ω ≤ 2√(k/m) ≈ 632 rad/s, so hω ≈ 10.5: far outside the
//   stability regions: Euler's, |1 + z| ≤ 1, meets the imaginary axis only at 0 (an undamped mode
//   grows by √(1 + (hω)²) ≈ 10.5 per step), RK4's covers it up to |hω| ≤ 2.83. Both blow up
//   and end NonFinite before t1.
// - Implicit Euler (reduced form, full Newton and the course's linearized step) is stable for any
//   h and damps the stiff modes: the run ends Ok, every sample is finite, and the chain stays
//   within its length of the pin. The springs do stretch: statically the top spring carries
//   7 m g, so the chain lengthens by Σ_{j=1..7} j m g / k = 28·9.81/1e5 = 2.7e-3 m, and the swing
//   adds centripetal load (a pendulum released level pulls 3 m g at the bottom): about 1e-2 m.
//   The bound asserted is L (1 + 1e-2) = 3.535 m, L = 7·0.5 m; an explicit blow-up is unbounded.
// - Energy (kinetic + gravitational + spring) starts at E0 = 0 (all y = 0, at rest, springs
//   relaxed). The exact motion conserves it. Implicit Euler (Δx = h v1, m Δv = −h ∇V(x1))
//   changes it by ΔE = −½ m|Δv|² − ½ Δxᵀ ∇²V(ξ) Δx, and ∇²V is positive semi-definite while
//   every spring is at or beyond its rest length (k[uuᵀ + (1 − rest/L)(I − uuᵀ)] per spring), as
//   in a hanging chain: E never rises, step by step. Asserted: E(t) ≤ E0 + 1e-9 J at every
//   sample and E_{i+1} ≤ E_i + 1e-9 J (round-off of sums of terms ≤ m g L N ≈ 270 J), for the
//   full Newton solution and for the course's linearized step alike, and a real loss by t1.

#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

Scene chainScene()
{
    return loadSceneFile(std::string(FIELDLAB_SCENES_DIR) + "/19-stiff-spring-chain.json");
}

} // namespace

class TestParticleStiffChain : public QObject {
    Q_OBJECT

private slots:
    void sceneIsTheLesson();
    void chain_data();
    void chain();
};

void TestParticleStiffChain::sceneIsTheLesson()
{
    // The figures of the header are those of the file.
    const Scene scene = chainScene();
    const auto &def = std::get<ParticlesDef>(scene.field);
    QCOMPARE(def.particles.size(), std::size_t(8));
    QVERIFY(def.particles[0].fixed);
    int springs = 0;
    for (const EffectDef &e : def.effects)
        if (const auto *s = std::get_if<SpringDef>(&e)) {
            ++springs;
            QCOMPARE(s->k, 1e5);
            QCOMPARE(s->rest, 0.5);
            QCOMPARE(s->damping, 0.0);
        }
    QCOMPARE(springs, 7);
    QCOMPARE(scene.integrators.size(), std::size_t(4));
    for (const IntegratorDef &i : scene.integrators)
        QCOMPARE(i.solver.h, 1.0 / 60);
}

void TestParticleStiffChain::chain_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("newton");
    QTest::addColumn<int>("expected"); // RunStatus

    QTest::newRow("euler") << "euler" << "full" << int(RunStatus::NonFinite);
    QTest::newRow("rk4") << "rk4" << "full" << int(RunStatus::NonFinite);
    QTest::newRow("implicit-euler full Newton") << "implicit-euler" << "full" << int(RunStatus::Ok);
    QTest::newRow("implicit-euler linearized") << "implicit-euler" << "linearized" << int(RunStatus::Ok);
}

void TestParticleStiffChain::chain()
{
    QFETCH(QString, method);
    QFETCH(QString, newton);
    QFETCH(int, expected);

    const Scene scene = chainScene();
    const ParticleSystem system(std::get<ParticlesDef>(scene.field));
    const SolverDef def = fixedDef(method.toStdString(), 1.0 / 60, newtonMode(newton));
    Trajectory trajectory;
    const RunResult result = run(system, def, scene.time.t0, scene.time.t1, system.initialState(), trajectory);
    QVERIFY2(int(result.status) == expected,
             msg(QStringLiteral("%1 (%2): %3, expected %4")
                     .arg(method, newton, describe(result), runStatusName(RunStatus(expected)))));
    if (result.status != RunStatus::Ok) {
        qInfo("%s: %s after %lld steps", qPrintable(method), result.message.c_str(),
              static_cast<long long>(result.stats.accepted));
        QVERIFY2(result.tEnd < scene.time.t1, msg(describe(result)));
        return;
    }
    QCOMPARE(trajectory.times.back(), scene.time.t1);

    const int N = system.particleCount();
    const double length = 7 * 0.5;
    const Vector x0 = system.initialState();
    const double e0 = system.energy(x0);
    QVERIFY2(std::abs(e0) <= 1e-12, msg(QStringLiteral("E0 = %1").arg(e0)));
    double farthest = 0, highest = -1e300, lowest = 1e300;
    std::size_t highestAt = 0;
    double rise = -1e300, previous = e0;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const Vector x = trajectory.state(i);
        QVERIFY2(x.allFinite(), msg(QStringLiteral("non-finite sample at t = %1").arg(trajectory.times[i])));
        for (int p = 1; p < N; ++p)
            farthest = std::max(farthest, std::hypot(x[2 * p] - x0[0], x[2 * p + 1] - x0[1]));
        const double e = system.energy(x);
        if (e > highest) {
            highest = e;
            highestAt = i;
        }
        lowest = std::min(lowest, e);
        if (i > 0)
            rise = std::max(rise, e - previous);
        previous = e;
    }
    const double eEnd = system.energy(lastState(trajectory));
    const QString report = QStringLiteral("%1 (%2): farthest particle %3 m from the pin (L = %4); energy "
                                          "E0 = %5, max %6 J at t = %7, min %8 J, final %9 J; largest rise in one step %10 J")
                               .arg(method, newton)
                               .arg(farthest, 0, 'g', 8)
                               .arg(length)
                               .arg(e0, 0, 'g', 6)
                               .arg(highest, 0, 'e', 3)
                               .arg(trajectory.times[highestAt], 0, 'g', 4)
                               .arg(lowest, 0, 'g', 6)
                               .arg(eEnd, 0, 'g', 6)
                               .arg(rise, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    QVERIFY2(farthest <= length * (1 + 1e-2), msg(report));
    QVERIFY2(highest <= e0 + 1e-9, msg(report));
    QVERIFY2(rise <= 1e-9, msg(report));
    // And it did dissipate: the chain fell (−m g y grew negative) faster than it gained kinetic
    // energy, by a margin far above round-off.
    QVERIFY2(eEnd < e0 - 1.0, msg(report));
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleStiffChain)
#include "test_particle_stiff_chain.moc"
