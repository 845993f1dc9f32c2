// Springs, drag and field forces: the period of a Hooke spring, and the analytic Jacobians of
// ParticleSystem against finite differences of its own evaluate().
//
// Theory:
// - One free mass m on an undamped spring of stiffness k from a pinned particle, no gravity:
//   the stretch s = |x| − rest obeys s'' = −(k/m) s (the motion stays on the line through the
//   pin), so s(t) = s0 cos ωt with ω = √(k/m): period T = 2π√(m/k), zeros at ωt = π/2 + jπ.
//   DOPRI5 at atol = rtol = 1e-12, sampled at frames Δf = 1e-3 from its dense output, locates the
//   zeros by linear interpolation between frames. That misses a root r in [a, b] by
//   |s''(ξ)|(r − a)(b − r)/(2|s'|); at a zero of a cosine s'' vanishes and |s''(ξ)| ≤ ω²|s'|Δf,
//   so the miss is at most ω²Δf³/8: 3e-9 s for ω = 5, 5e-8 s (1.6e-7 T) for ω = 20, below the
//   1e-6 T asserted, which leaves the integration itself to be measured.
// - J = ∂f/∂X is analytic for springs (undamped: exact), drag and field forces (the plane field's
//   own Jacobian, or its central differences). Central differences of evaluate() with
//   δ = 1e-6·max(1, |Xⱼ|) carry an error of about δ²·|f'''| + ε|f|/δ ≈ 1e-10 relative, so the
//   two agree to the 1e-6 (relative to max |J|) asserted.
// - For damped springs the analytic ∂F/∂x drops, as Baraff & Witkin do, the non-symmetric part
//   −c u Δvᵀ(I − uuᵀ)/L: finite differences must differ from it by exactly that term.
// - forceJacobians() is symmetric when symmetricJacobians() says so (springs, damped or not, and
//   drag: each block is a polynomial in uuᵀ), and a rotational field force really is not.

#include "difference_jacobian.h"
#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/presets.h"

#include <QTest>

#include <cmath>
#include <numbers>

Q_DECLARE_METATYPE(fieldlab::ParticlesDef)

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

FieldForceDef expressionForce(const std::vector<std::string> &rhs, double scale)
{
    ExpressionDef field;
    field.rhs = rhs;
    FieldForceDef force;
    force.field = field;
    force.scale = scale;
    return force;
}

DragDef drag(double k)
{
    DragDef d;
    d.k = k;
    return d;
}

/// Generic positions and velocities: no symmetry that would hide a wrong sign.
std::vector<ParticleDef> fourParticles(bool pinFirst)
{
    return {particle(0.1, 0.2, 0.3, -0.1, 1.5, pinFirst), particle(1.1, -0.3, -0.7, 0.4, 0.8),
            particle(0.4, -1.2, 0.2, 0.9, 2.0), particle(-0.6, -0.9, 1.1, -0.5, 1.2)};
}

} // namespace

class TestParticleSprings : public QObject {
    Q_OBJECT

private slots:
    void period_data();
    void period();
    void jacobianMatchesDifferences_data();
    void jacobianMatchesDifferences();
    void dampedSpringDropsOnlyTheDocumentedTerm();
};

void TestParticleSprings::period_data()
{
    QTest::addColumn<double>("mass");
    QTest::addColumn<double>("k");
    QTest::addColumn<double>("angle"); // direction of the spring from the pin, radians

    QTest::newRow("m=2 k=50 along x") << 2.0 << 50.0 << 0.0;
    QTest::newRow("m=2 k=50 at 30 degrees") << 2.0 << 50.0 << std::numbers::pi / 6;
    QTest::newRow("m=0.5 k=200 at 120 degrees") << 0.5 << 200.0 << 2 * std::numbers::pi / 3;
}

void TestParticleSprings::period()
{
    QFETCH(double, mass);
    QFETCH(double, k);
    QFETCH(double, angle);

    const double rest = 1.0, s0 = 0.3;
    const double omega = std::sqrt(k / mass), T = 2 * std::numbers::pi / omega;
    const double c = std::cos(angle), s = std::sin(angle);
    ParticlesDef def;
    def.particles = {particle(0, 0, 0, 0, 1, true), particle((rest + s0) * c, (rest + s0) * s, 0, 0, mass)};
    def.effects = {spring(0, 1, k, rest)};
    const ParticleSystem system(def);

    SolverDef solver = adaptiveDef("dopri5", 1e-12);
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = 1e-3;
    output.frameMode = FrameMode::Hermite;
    Trajectory trajectory;
    const int periods = 5;
    const RunResult result = run(system, solver, 0, periods * T + 0.1 * T, system.initialState(), trajectory, output);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));

    auto stretch = [&](std::size_t i) {
        const Vector x = trajectory.state(i);
        return std::hypot(x[2], x[3]) - rest;
    };
    std::vector<double> zeros;
    for (std::size_t i = 1; i < trajectory.size(); ++i) {
        const double a = stretch(i - 1), b = stretch(i);
        if ((a > 0) != (b > 0)) {
            const double ta = trajectory.times[i - 1], tb = trajectory.times[i];
            zeros.push_back(ta + (tb - ta) * a / (a - b));
        }
    }
    QVERIFY2(zeros.size() == std::size_t(2 * periods),
             msg(QStringLiteral("%1 zero crossings, expected %2").arg(zeros.size()).arg(2 * periods)));

    double worstZero = 0, worstPeriod = 0;
    std::vector<double> measured;
    for (std::size_t j = 0; j < zeros.size(); ++j) {
        const double exact = (std::numbers::pi / 2 + double(j) * std::numbers::pi) / omega;
        worstZero = std::max(worstZero, std::abs(zeros[j] - exact) / T);
        if (j >= 2) {
            measured.push_back(zeros[j] - zeros[j - 2]);
            worstPeriod = std::max(worstPeriod, std::abs(measured.back() - T) / T);
        }
    }
    // The motion stays on the line through the pin: no sideways drift.
    double sideways = 0;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const Vector x = trajectory.state(i);
        sideways = std::max(sideways, std::abs(-s * x[2] + c * x[3]));
    }
    const QString report = QStringLiteral("T = %1 s (2π√(m/k)); measured periods %2; worst relative period error "
                                          "%3, worst zero-time error %4 T; sideways %5 m")
                               .arg(T, 0, 'g', 12)
                               .arg(list(measured, 12))
                               .arg(worstPeriod, 0, 'e', 2)
                               .arg(worstZero, 0, 'e', 2)
                               .arg(sideways, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    QVERIFY2(worstPeriod <= 1e-6, msg(report));
    QVERIFY2(worstZero <= 1e-6, msg(report));
    QVERIFY2(sideways <= 1e-9, msg(report));
}

void TestParticleSprings::jacobianMatchesDifferences_data()
{
    QTest::addColumn<ParticlesDef>("def");
    QTest::addColumn<bool>("symmetric");

    ParticlesDef springs;
    springs.particles = fourParticles(true);
    springs.effects = {spring(0, 1, 100, 0.8), spring(1, 2, 40, 1.3), spring(2, 3, 250, 0.5), spring(1, 3, 75, 1.0)};
    QTest::newRow("undamped springs, one pinned") << springs << true;

    ParticlesDef dragged;
    dragged.particles = fourParticles(false);
    dragged.effects = {gravity(0.5, -9.81), drag(0.3), drag(0.05)};
    QTest::newRow("gravity and drag") << dragged << true;

    ParticlesDef expression;
    expression.particles = fourParticles(false);
    expression.effects = {expressionForce({"x*y - sin(y) + t", "cos(x) + x*y*y"}, 0.7)};
    QTest::newRow("field-force, expression field") << expression << false;

    ParticlesDef preset;
    preset.particles = fourParticles(false);
    FieldForceDef vdp;
    vdp.field = PresetFieldDef{"van-der-pol", {{"mu", 2.0}}};
    vdp.scale = 1.5;
    preset.effects = {vdp};
    QTest::newRow("field-force, preset van-der-pol") << preset << false;

    ParticlesDef all;
    all.particles = fourParticles(true);
    all.effects = {gravity(0, -9.81), drag(0.2), spring(0, 1, 100, 0.8), spring(2, 3, 60, 0.4),
                   expressionForce({"-y", "x"}, 0.4), ground(-5, 0.5)};
    QTest::newRow("everything undamped, one pinned") << all << false;
}

void TestParticleSprings::jacobianMatchesDifferences()
{
    QFETCH(ParticlesDef, def);
    QFETCH(bool, symmetric);

    const ParticleSystem system(def);
    QCOMPARE(system.hasJacobian(), true);
    QCOMPARE(system.symmetricJacobians(), symmetric);
    const double t = 0.3;
    const Vector X = system.initialState();
    const int n = system.dimension();
    Matrix J(n, n);
    system.jacobian(t, X, J);
    const double difference = testing::differenceFromCentral(system, t, X, J);
    const QString report = QStringLiteral("max |J − J_fd| / max|J| = %1 (max|J| = %2)")
                               .arg(difference, 0, 'e', 2)
                               .arg(maxAbs(J), 0, 'g', 6);
    qInfo("%s", qPrintable(report));
    QVERIFY2(difference <= 1e-6, msg(report));
    // Pinned particles never move: their rows are zero in both.
    for (int p = 0; p < system.particleCount(); ++p)
        if (def.particles[std::size_t(p)].fixed)
            for (int r : {2 * p, 2 * p + 1, n / 2 + 2 * p, n / 2 + 2 * p + 1})
                QVERIFY2(J.row(r).isZero(0.0), msg(QStringLiteral("row %1 of a pinned particle is not zero").arg(r)));

    SparseMatrix dFdx, dFdv;
    system.forceJacobians(t, X, dFdx, dFdv);
    const Matrix ax(dFdx), av(dFdv);
    const double asymX = maxAbs(ax - ax.transpose()), asymV = maxAbs(av - av.transpose());
    const QString symmetry = QStringLiteral("asymmetry of ∂F/∂x %1, of ∂F/∂v %2 (max |∂F/∂x| %3)")
                                 .arg(asymX, 0, 'e', 2)
                                 .arg(asymV, 0, 'e', 2)
                                 .arg(maxAbs(ax), 0, 'g', 6);
    if (symmetric)
        QVERIFY2(asymX <= 1e-14 * std::max(1.0, maxAbs(ax)) && asymV <= 1e-14 * std::max(1.0, maxAbs(av)),
                 msg(symmetry));
    else
        QVERIFY2(asymX > 1e-3, msg("symmetricJacobians() is false, yet " + symmetry));
}

void TestParticleSprings::dampedSpringDropsOnlyTheDocumentedTerm()
{
    // Two free particles on one damped spring, moving apart and sideways.
    const double k = 80, rest = 0.7, damping = 3.0;
    ParticlesDef def;
    def.particles = {particle(0.2, 0.1, 0.5, -0.3, 1.3), particle(1.0, 0.6, -0.4, 0.8, 0.9)};
    def.effects = {spring(0, 1, k, rest, damping)};
    const ParticleSystem system(def);
    QVERIFY(system.symmetricJacobians());
    const Vector X = system.initialState();
    const int n = system.dimension(), m = n / 2;
    Matrix J(n, n);
    system.jacobian(0, X, J);
    const Matrix fd = testing::centralDifferenceJacobian(system, 0, X);

    // ∂a/∂v (the velocity columns) is exact: −c uuᵀ/mass per block.
    const double scale = std::max(1.0, maxAbs(J));
    const double velocityColumns = maxAbs(J.rightCols(m) - fd.rightCols(m)) / scale;
    // ∂a/∂x differs by the dropped term: block (a, a) of ∂F/∂x gets −c u Δvᵀ (I − uuᵀ)/L,
    // (a, b) its negative, and the rows of b the opposite signs; divided by each row's mass.
    const Eigen::Vector2d d = X.segment<2>(0) - X.segment<2>(2);
    const double L = d.norm();
    const Eigen::Vector2d u = d / L;
    const Eigen::Vector2d dv = X.segment<2>(m) - X.segment<2>(m + 2);
    const Eigen::Matrix2d dropped = -damping * u * dv.transpose() * (Eigen::Matrix2d::Identity() - u * u.transpose()) / L;
    Matrix expected = J.leftCols(m);
    const double masses[2] = {def.particles[0].mass, def.particles[1].mass};
    for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q)
            expected.block(m + 2 * p, 2 * q, 2, 2) += (p == q ? 1.0 : -1.0) * dropped / masses[p];
    const double withDropped = maxAbs(expected - fd.leftCols(m)) / scale;
    const double withoutDropped = maxAbs(J.leftCols(m) - fd.leftCols(m)) / scale;
    const QString report = QStringLiteral("velocity columns %1; position columns %2 without the dropped term, %3 with it")
                               .arg(velocityColumns, 0, 'e', 2)
                               .arg(withoutDropped, 0, 'e', 2)
                               .arg(withDropped, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    QVERIFY2(velocityColumns <= 1e-6, msg(report));
    QVERIFY2(withDropped <= 1e-6, msg(report));
    QVERIFY2(withoutDropped >= 1e-3, msg(report)); // the term is really there to drop
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleSprings)
#include "test_particle_springs.moc"
