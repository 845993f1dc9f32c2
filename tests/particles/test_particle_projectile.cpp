// A projectile under gravity alone: x(t) = x0 + v0 t + g t²/2, v(t) = v0 + g t, the one particle
// motion every method can be held to exactly.
//
// Theory (constant acceleration, so the path is a quadratic in t):
// - RK4, DOPRI5 and every method of order ≥ 2 integrate x' = v, v' = g exactly: the Taylor series
//   of the solution stops at t², which any order-2 method reproduces. What is left is round-off:
//   100 steps of a state of size ≤ 6, each adding a few ulps, stay below 1e-12.
// - Implicit trapezoid and implicit midpoint (reduced form): Δv = h g, Δx = h v0 + (h/2)Δv =
//   h (v0 + v1)/2: exact, the same round-off bound.
// - Implicit Euler (reduced form): Δv = h g, Δx = h v1, so v_n = v0 + n h g exactly but
//   x_n = x0 + h Σ_{k=1..n} v_k = x0 + v0 t + g t²/2 + g h t/2: the position error is exactly
//   +g·h·t/2 (in y: −9.81·h·t/2; none in x, where g_x = 0) and the velocity error is zero.
// - Explicit Euler: x_n = x0 + h Σ_{k=0..n−1} v_k: the same error with the other sign, −g·h·t/2.
// Through solveScene, only the named effect (gravity) is ever evaluated: once per f evaluation,
// so its count equals RunStats::fEvals, and every other type's count is exactly zero.

#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_solver.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

constexpr double kG = -9.81;
const double kX0[2] = {0, 0}, kV0[2] = {3, 4};

ParticlesDef projectile()
{
    ParticlesDef def;
    def.particles.push_back(particle(kX0[0], kX0[1], kV0[0], kV0[1]));
    def.effects.push_back(gravity(0, kG));
    return def;
}

/// x, y, vx, vy of the closed form at t.
Vector closedForm(double t)
{
    Vector x(4);
    x << kX0[0] + kV0[0] * t, kX0[1] + kV0[1] * t + 0.5 * kG * t * t, kV0[0], kV0[1] + kG * t;
    return x;
}

} // namespace

class TestParticleProjectile : public QObject {
    Q_OBJECT

private slots:
    void stateAtOne_data();
    void stateAtOne();
    void onlyNamedEffectsEvaluated();
    void everyNamedEffectCounted();
};

void TestParticleProjectile::stateAtOne_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");      // 0: adaptive
    QTest::addColumn<double>("bias");   // position error = bias · g · h · t / 2 (see the header)
    QTest::addColumn<double>("tolerance");

    QTest::newRow("rk4 h=0.01") << "rk4" << 0.01 << 0.0 << 1e-12;
    QTest::newRow("dopri5 adaptive") << "dopri5" << 0.0 << 0.0 << 1e-12;
    QTest::newRow("implicit-euler h=0.01") << "implicit-euler" << 0.01 << 1.0 << 1e-12;
    QTest::newRow("implicit-euler h=0.1") << "implicit-euler" << 0.1 << 1.0 << 1e-12;
    QTest::newRow("implicit-trapezoid h=0.01") << "implicit-trapezoid" << 0.01 << 0.0 << 1e-12;
    QTest::newRow("implicit-midpoint h=0.01") << "implicit-midpoint" << 0.01 << 0.0 << 1e-12;
    QTest::newRow("euler h=0.01") << "euler" << 0.01 << -1.0 << 1e-12;
}

void TestParticleProjectile::stateAtOne()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(double, bias);
    QFETCH(double, tolerance);

    const ParticleSystem system(projectile());
    const SolverDef def = h > 0 ? fixedDef(method.toStdString(), h) : adaptiveDef(method.toStdString(), 1e-8);
    Trajectory trajectory;
    const double t1 = 1.0;
    const RunResult result = run(system, def, 0, t1, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    QCOMPARE(trajectory.times.back(), t1);
    if (h > 0)
        QCOMPARE(result.stats.accepted, std::int64_t(std::llround(t1 / h)));

    const Vector x = lastState(trajectory);
    Vector expected = closedForm(t1);
    // The predicted bias of the first-order methods: in the positions only (g_x = 0 leaves x alone).
    expected[1] += bias * kG * h * t1 / 2;
    const double errX = std::abs(x[0] - expected[0]), errY = std::abs(x[1] - expected[1]);
    const double errV = std::max(std::abs(x[2] - expected[2]), std::abs(x[3] - expected[3]));
    const double yError = x[1] - closedForm(t1)[1];
    const QString report = QStringLiteral("%1: y error %2 (predicted %3); residuals x %4, y %5, v %6 (tolerance %7)")
                     .arg(method)
                     .arg(yError, 0, 'e', 6)
                     .arg(bias * kG * h * t1 / 2, 0, 'e', 6)
                     .arg(errX, 0, 'e', 2)
                     .arg(errY, 0, 'e', 2)
                     .arg(errV, 0, 'e', 2)
                     .arg(tolerance, 0, 'e', 0);
    qInfo("%s", qPrintable(report));
    QVERIFY2(errX <= tolerance && errY <= tolerance && errV <= tolerance, msg(report));
}

namespace {

Scene sceneOf(const ParticlesDef &particles, double t1)
{
    Scene scene;
    scene.title = "particles";
    scene.field = particles;
    scene.time.t0 = 0;
    scene.time.t1 = t1;
    for (const SolverDef &def : {fixedDef("rk4", 0.01), adaptiveDef("dopri5", 1e-8), fixedDef("implicit-euler", 0.01),
                                 fixedDef("implicit-trapezoid", 0.01)}) {
        IntegratorDef integrator;
        integrator.solver = def;
        scene.integrators.push_back(integrator);
    }
    return scene;
}

QString counts(const std::map<std::string, std::int64_t> &map)
{
    QString text;
    for (const auto &[type, count] : map)
        text += QStringLiteral("%1%2=%3").arg(text.isEmpty() ? "" : ", ", QString::fromStdString(type)).arg(count);
    return text;
}

} // namespace

void TestParticleProjectile::onlyNamedEffectsEvaluated()
{
    const Scene scene = sceneOf(projectile(), 1.0);
    const std::vector<SceneRun> runs = solveScene(scene, OutputDef{});
    QCOMPARE(runs.size(), scene.integrators.size());
    for (const SceneRun &run : runs) {
        const QString method = QString::fromStdString(scene.integrators[run.integrator].solver.method);
        QVERIFY2(run.result.status == RunStatus::Ok, msg(method + ": " + describe(run.result)));
        const auto &e = run.effectEvaluations;
        const QString text = method + ": " + counts(e) + QStringLiteral(", fEvals=%1").arg(run.result.stats.fEvals);
        QCOMPARE(e.size(), std::variant_size_v<EffectDef>); // every effect type, named or not
        for (const char *type : {"gravity", "drag", "spring", "field-force", "ground"})
            QVERIFY2(e.count(type) == 1, msg(text + " lacks " + type));
        QVERIFY2(e.at("gravity") > 0, msg(text));
        // One gravity effect, evaluated once per evaluation of f (and nowhere else).
        QVERIFY2(e.at("gravity") == run.result.stats.fEvals, msg(text));
        QVERIFY2(e.at("spring") == 0 && e.at("drag") == 0 && e.at("field-force") == 0 && e.at("ground") == 0,
                 msg(text));
        // The scene path gives the same closed-form answer.
        const Vector x = lastState(run.trajectory);
        const double bias = method == "implicit-euler" ? kG * 0.01 / 2 : 0.0;
        QVERIFY2(std::abs(x[1] - closedForm(1.0)[1] - bias) <= 1e-12 && std::abs(x[0] - 3.0) <= 1e-12,
                 msg(method + QStringLiteral(": final (%1, %2)").arg(x[0], 0, 'g', 17).arg(x[1], 0, 'g', 17)));
    }
}

void TestParticleProjectile::everyNamedEffectCounted()
{
    // The converse, so that the zeros above can fail: a scene naming every type counts each one.
    // Particle 0 pinned, 1 and 2 hanging on two springs, 3 free and dropped onto the ground
    // (from 0.5 m it lands at t = √(2·0.5/9.81) ≈ 0.32 s, well inside the span).
    ParticlesDef def;
    def.particles = {particle(0, 2, 0, 0, 1, true), particle(0.5, 1.5), particle(1, 1), particle(3, 0.5)};
    DragDef drag;
    drag.k = 0.1;
    FieldForceDef swirl;
    ExpressionDef field;
    field.rhs = {"-y", "x"};
    swirl.field = field;
    swirl.scale = 0.1;
    def.effects = {gravity(0, kG), spring(0, 1, 20, 0.5), spring(1, 2, 20, 0.5), drag, swirl, ground(0, 0.8)};

    Scene scene = sceneOf(def, 1.0);
    scene.integrators.resize(1); // rk4 at h = 0.01: every f evaluation goes through the Evaluator
    const std::vector<SceneRun> runs = solveScene(scene, OutputDef{});
    QCOMPARE(runs.size(), std::size_t(1));
    const SceneRun &run = runs[0];
    QVERIFY2(run.result.status == RunStatus::Ok, msg(describe(run.result)));
    const auto &e = run.effectEvaluations;
    // Every evaluation of f, the method's and the output's (the interpolant the ground impacts are
    // located on), evaluates every effect once.
    const std::int64_t f = run.result.stats.fEvals + run.result.stats.outputEvals;
    const QString text = counts(e) + QStringLiteral(", fEvals=%1, outputEvals=%2")
                                         .arg(run.result.stats.fEvals).arg(run.result.stats.outputEvals);
    QVERIFY2(f > 0, msg(text));
    QVERIFY2(e.at("gravity") == f && e.at("drag") == f && e.at("field-force") == f, msg(text));
    QVERIFY2(e.at("spring") == 2 * f, msg(text)); // one per spring per f
    // One ground evaluation per impact; after each, the sample has the particle exactly on the
    // ground (y₁, y₂, y₃ are components 3, 5, 7).
    std::int64_t impacts = 0;
    for (std::size_t i = 1; i < run.trajectory.size(); ++i)
        for (int k : {3, 5, 7})
            impacts += run.trajectory.state(i)[k] == 0.0 ? 1 : 0;
    QVERIFY2(impacts > 0 && e.at("ground") == impacts, msg(text + QStringLiteral(", impacts=%1").arg(impacts)));
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleProjectile)
#include "test_particle_projectile.moc"
