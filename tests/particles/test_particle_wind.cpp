// The wind effect: drag relative to a uniform air velocity w, F = −k (v − w), k in kg/s as drag's.
//
// Theory:
// - A free particle of mass m under wind alone obeys m v' = −k (v − w): v(t) = w + (v0 − w) e^{−λt}
//   with λ = k/m, and x(t) = x0 + w t + (v0 − w)(1 − e^{−λt})/λ. It tends to the terminal velocity
//   w whatever v0. The problem is linear with eigenvalue −λ (twice per particle) and 0: RK4 at
//   h = 0.01 (λh = 0.002) has a global error of about λT·(λh)⁴/120 relative, below 1e-13; the
//   adaptive rows at tol 1e-10 keep the error of this contracting problem within a small multiple
//   of tol, and 1e-8 absolute on x and v is asserted (|x| ≲ 10, |v| ≲ 3 here).
// - At w = 0 the force is −k (v − 0) = −k v: wind is drag, bit for bit (f and both Jacobians).
// - ∂F/∂x = 0 and ∂F/∂v = −k I, so J = ∂f/∂X is exact: central differences of evaluate() agree to
//   their own error, about 1e-10 relative (1e-6 asserted, as for the other effects).
// - Scene files: "w" and "k" are required; k is a finite number ≥ 0 and w a vector [x, y].

#include "difference_jacobian.h"
#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

Q_DECLARE_METATYPE(fieldlab::ParticlesDef)
Q_DECLARE_METATYPE(fieldlab::SolverDef)

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// Generic positions and velocities, the first particle pinned.
std::vector<ParticleDef> fourParticles()
{
    return {particle(0.1, 0.2, 0.3, -0.1, 1.5, true), particle(1.1, -0.3, -0.7, 0.4, 0.8),
            particle(0.4, -1.2, 0.2, 0.9, 2.0), particle(-0.6, -0.9, 1.1, -0.5, 1.2)};
}

/// Two particles and the given effects, as a scene file.
std::string windScene(const std::string &effects)
{
    return R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [{"x": [0, 0]}, {"x": [1, 0], "fixed": true}],
               "effects": [)" + effects + "]}}";
}

} // namespace

class TestParticleWind : public QObject {
    Q_OBJECT

private slots:
    void terminalVelocity_data();
    void terminalVelocity();
    void stillAirIsDrag();
    void jacobianMatchesDifferences_data();
    void jacobianMatchesDifferences();
    void countedAsWind();
    void sceneRoundTrip();
    void sceneRefused_data();
    void sceneRefused();
    void systemRefuses_data();
    void systemRefuses();
};

void TestParticleWind::terminalVelocity_data()
{
    QTest::addColumn<SolverDef>("solver");
    QTest::addColumn<double>("tolerance"); // on every component of x and v, absolute

    QTest::newRow("rk4 h=0.01") << fixedDef("rk4", 0.01) << 1e-11;
    QTest::newRow("radau5 tol=1e-10") << adaptiveDef("radau5", 1e-10) << 1e-8;
    QTest::newRow("dopri5 tol=1e-10") << adaptiveDef("dopri5", 1e-10) << 1e-8;
}

void TestParticleWind::terminalVelocity()
{
    QFETCH(SolverDef, solver);
    QFETCH(double, tolerance);

    // Two free particles of different masses in the same wind, and a pinned one it must not move.
    const double k = 0.8, T = 10;
    const std::array<double, 2> w{-1.0, 0.5};
    ParticlesDef def;
    def.particles = {particle(0, 0, 3, -1, 2.0), particle(1, 2, 0, 0, 0.5), particle(-1, 1, 0, 0, 1, true)};
    def.effects = {wind(w[0], w[1], k)};
    const ParticleSystem system(def);
    Trajectory trajectory;
    const RunResult result = run(system, solver, 0, T, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    const Vector X = lastState(trajectory);
    const int m = 2 * system.particleCount();

    double worst = 0;
    for (int i = 0; i < 2; ++i) {
        const ParticleDef &p = def.particles[std::size_t(i)];
        const double lambda = k / p.mass, decay = std::exp(-lambda * T);
        for (int c = 0; c < 2; ++c) {
            const double v = w[c] + (p.v[c] - w[c]) * decay;
            const double x = p.x[c] + w[c] * T + (p.v[c] - w[c]) * (1 - decay) / lambda;
            worst = std::max({worst, std::abs(X[m + 2 * i + c] - v), std::abs(X[2 * i + c] - x)});
        }
    }
    // The light particle (λ = 1.6) has reached its terminal velocity w to e^{−16} ≈ 1e-7 of v0 − w.
    const double lag = std::hypot(X[m + 2] - w[0], X[m + 3] - w[1]);
    const QString report = QStringLiteral("max error against the closed form %1, |v1 − w| = %2, %3 steps")
                               .arg(worst, 0, 'e', 2)
                               .arg(lag, 0, 'e', 2)
                               .arg(result.stats.accepted);
    qInfo("%s", qPrintable(report));
    QVERIFY2(worst <= tolerance, msg(report));
    QVERIFY2(lag <= 1.2 * std::hypot(w[0], w[1]) * std::exp(-1.6 * T) + tolerance, msg(report));
    // The pinned particle stays where it is.
    QCOMPARE(X[4], -1.0);
    QCOMPARE(X[5], 1.0);
    QCOMPARE(X[m + 4], 0.0);
    QCOMPARE(X[m + 5], 0.0);
}

void TestParticleWind::stillAirIsDrag()
{
    for (const double k : {0.0, 0.05, 0.1, 3.7}) {
        ParticlesDef a, b;
        a.particles = b.particles = fourParticles();
        a.effects = {gravity(0, -9.81), wind(0, 0, k), spring(1, 2, 50, 0.5, 0.3)};
        b.effects = {gravity(0, -9.81), DragDef{k}, spring(1, 2, 50, 0.5, 0.3)};
        const ParticleSystem withWind(a), withDrag(b);
        Vector X = withWind.initialState();
        for (double t : {0.0, 0.4}) {
            Vector fa(X.size()), fb(X.size());
            withWind.evaluate(t, X, fa);
            withDrag.evaluate(t, X, fb);
            QVERIFY2(fa == fb, msg(QStringLiteral("k = %1, t = %2: f differs by %3").arg(k).arg(t).arg(maxAbs(fa - fb))));
            SparseMatrix ax, av, bx, bv;
            withWind.forceJacobians(t, X, ax, av);
            withDrag.forceJacobians(t, X, bx, bv);
            QVERIFY2(Matrix(ax) == Matrix(bx) && Matrix(av) == Matrix(bv),
                     msg(QStringLiteral("k = %1: the force Jacobians differ").arg(k)));
            X.tail(X.size() / 2) *= -1.7; // another velocity
        }
    }
}

void TestParticleWind::jacobianMatchesDifferences_data()
{
    QTest::addColumn<ParticlesDef>("def");

    ParticlesDef alone;
    alone.particles = fourParticles();
    alone.effects = {wind(2, -0.5, 0.6)};
    QTest::newRow("wind alone") << alone;
    ParticlesDef mixed = alone;
    mixed.effects = {gravity(0, -9.81), wind(-1, 3, 1.5), spring(1, 3, 40, 0.7, 0.0), wind(0.5, 0.5, 0.2)};
    QTest::newRow("two winds, gravity, a spring") << mixed;
}

void TestParticleWind::jacobianMatchesDifferences()
{
    QFETCH(ParticlesDef, def);

    const ParticleSystem system(def);
    QVERIFY(system.symmetricJacobians());
    const double t = 0.3;
    const Vector X = system.initialState();
    const int n = system.dimension();
    Matrix J(n, n);
    system.jacobian(t, X, J);
    const double difference = testing::differenceFromCentral(system, t, X, J);
    const QString report = QStringLiteral("max |J − J_fd| / max|J| = %1").arg(difference, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    QVERIFY2(difference <= 1e-6, msg(report));

    // ∂F/∂v is −(sum of the k of the winds) on the diagonal, nothing else.
    double k = 0;
    for (const EffectDef &e : def.effects)
        if (const auto *w = std::get_if<WindDef>(&e))
            k += w->k;
    SparseMatrix dFdx, dFdv;
    system.forceJacobians(t, X, dFdx, dFdv);
    QVERIFY2((Matrix(dFdv) + k * Matrix::Identity(n / 2, n / 2)).isZero(1e-15), "∂F/∂v is not −k I");
}

void TestParticleWind::countedAsWind()
{
    ParticlesDef def;
    def.particles = fourParticles();
    def.effects = {wind(1, 0, 0.5), gravity(0, -1), wind(0, 1, 0.5)};
    const ParticleSystem system(def);
    const Vector X = system.initialState();
    Vector f(X.size());
    for (int i = 0; i < 3; ++i)
        system.evaluate(0, X, f);
    SparseMatrix dFdx, dFdv;
    system.forceJacobians(0, X, dFdx, dFdv);
    QCOMPARE(system.effectEvaluations().at("wind"), std::int64_t(6)); // two winds, three evaluations
    QCOMPARE(system.effectEvaluations().at("drag"), std::int64_t(0));
    QCOMPARE(system.effectJacobianEvaluations().at("wind"), std::int64_t(2));
}

void TestParticleWind::sceneRoundTrip()
{
    const std::string text = windScene(R"({"type": "wind", "w": [2.5, -0.125], "k": 0.3}, {"type": "wind", "k": 0, "w": [0, 0]})");
    const Scene scene = parseScene(text);
    const auto &def = std::get<ParticlesDef>(scene.field);
    QCOMPARE(def.effects.size(), std::size_t(2));
    const auto &first = std::get<WindDef>(def.effects[0]);
    QCOMPARE(first.w[0], 2.5);
    QCOMPARE(first.w[1], -0.125);
    QCOMPARE(first.k, 0.3);
    QCOMPARE(QString(effectTypeName(def.effects[1])), QStringLiteral("wind"));

    const std::string saved = serializeScene(scene);
    // Written as documented: "type", then "w", then "k".
    const std::string expected = R"("type": "wind",
        "w": [
          2.5,
          -0.125
        ],
        "k": 0.3)";
    QVERIFY2(saved.find(expected) != std::string::npos, msg(QString::fromStdString(saved)));
    const Scene again = parseScene(saved);
    QVERIFY2(serializeScene(again) == saved, "serializeScene(parseScene(text)) differs from text");
    const auto &back = std::get<WindDef>(std::get<ParticlesDef>(again.field).effects[0]);
    QVERIFY(back.w == first.w && back.k == first.k);
}

void TestParticleWind::sceneRefused_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");

    auto row = [](const char *tag, const std::string &effects, const char *message) {
        QTest::newRow(tag) << QString::fromStdString(windScene(effects)) << QString::fromUtf8(message);
    };
    row("k missing", R"({"type": "wind", "w": [1, 0]})", "field.effects[0].k: is missing");
    row("w missing", R"({"type": "gravity"}, {"type": "wind", "k": 0.1})", "field.effects[1].w: is missing");
    row("k negative", R"({"type": "wind", "w": [1, 0], "k": -0.5})", "field.effects[0].k: must not be negative");
    row("k not a number", R"({"type": "wind", "w": [1, 0], "k": "strong"})",
        "field.effects[0].k: must be a number, not a string");
    row("k null", R"({"type": "wind", "w": [1, 0], "k": null})", "field.effects[0].k: must be a number, not null");
    row("k beyond a double", R"({"type": "wind", "w": [1, 0], "k": 1e999})",
        "not valid JSON: number overflow parsing '1e999'");
    row("w too short", R"({"type": "wind", "w": [1], "k": 0.1})", "field.effects[0].w: must be a vector [x, y]");
    row("w too long", R"({"type": "wind", "w": [1, 0, 0], "k": 0.1})", "field.effects[0].w: has 3 numbers (at most 2)");
    row("w not an array", R"({"type": "wind", "w": 3, "k": 0.1})", "field.effects[0].w: must be an array, not a number");
    row("w component not a number", R"({"type": "wind", "w": [1, "x"], "k": 0.1})",
        "field.effects[0].w[1]: must be a number, not a string");
    row("unknown key", R"({"type": "wind", "w": [1, 0], "k": 0.1, "gust": 2})", "field.effects[0].gust: unknown key");
}

void TestParticleWind::sceneRefused()
{
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(QString::fromStdString(sceneVerdict(text.toStdString())), message);
}

void TestParticleWind::systemRefuses_data()
{
    QTest::addColumn<ParticlesDef>("def");
    QTest::addColumn<QString>("message");

    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto row = [](const char *tag, const WindDef &w, const char *message) {
        ParticlesDef def;
        def.particles = fourParticles();
        def.effects = {gravity(0, -1), w};
        QTest::newRow(tag) << def << QString::fromUtf8(message);
    };
    row("k NaN", wind(1, 0, nan), "effects[1].k: must be a finite number, not negative");
    row("k infinite", wind(1, 0, inf), "effects[1].k: must be a finite number, not negative");
    row("k negative", wind(1, 0, -0.1), "effects[1].k: must be a finite number, not negative");
    row("w NaN", wind(nan, 0, 0.1), "effects[1].w: must be a finite vector");
    row("w infinite", wind(0, -inf, 0.1), "effects[1].w: must be a finite vector");
}

void TestParticleWind::systemRefuses()
{
    QFETCH(ParticlesDef, def);
    QFETCH(QString, message);

    QCOMPARE(buildVerdict(def), message);
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleWind)
#include "test_particle_wind.moc"
