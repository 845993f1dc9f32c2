// radau5 on particle scenes: the sparse path (System::sparseJacobian, Eigen's SparseLU for the real
// system γ/h − J and the complex one (α + iβ)/h − J) against the dense one on the same equations,
// its order on a closed form, and its memory on a scene far beyond the dense path's reach.
//
// Theory:
// - A ParticleSystem has a sparse Jacobian, so integrate() gives radau5 the sparse path; the same
//   particles seen through DenseView (a plain System forwarding evaluate() and the dense jacobian(),
//   which ParticleSystem derives from the sparse one) get the dense path. Both solve the same
//   linear systems exactly up to the round-off of their LU (partial pivoting on the dense matrix,
//   COLAMD-ordered supernodal LU on the sparse one, ~1e-15 relative a solve). The simplified Newton
//   iteration contracts such perturbations and the error estimate changes by as little, so step
//   acceptance and the step-size sequence are the same unless a decision lands within the round-off
//   of its threshold (the error estimate, a difference of the stages, carries ε·|X|/atol' relative
//   error; the Newton contraction θ of a nonlinear problem is well above round-off). On the cloths
//   and a chain under a swirling force: the accepted/rejected steps and the evaluation counts are
//   asserted equal, every state within 1e-10 · max |X| and every time within 1e-10 · t1 (measured
//   ≤ 1.7e-11 and 1.8e-12: the round-off of a few hundred steps, with a margin of 6).
// - One spring of stiffness k from a pinned particle to a free one of mass m, no other force, is the
//   harmonic oscillator: x(t) = L + A cos(ωt), ω = √(k/m), y = 0. radau5's global error on it follows
//   tol^{5/6} (tests/core/test_adaptive: h ∝ rtol^{1/6}, order 5, rtol' = 0.1·rtol^{2/3}), ±0.15.
// - Memory: a 71 × 71 cloth (5,041 particles, n = 20,164 state components) would need dense
//   matrices of n² · 8 bytes = 3.25 GB each (radau5 keeps J, γ/h − J and the complex (α+iβ)/h − J:
//   four such, 13 GB). Under `ulimit -v 1000000` (1 GB of address space) fieldlab-cli must solve a
//   few steps of it and exit 0: the sparse path keeps O(nnz) plus the LU's fill (measured: 146 MB of
//   resident memory; the 141 × 141 cloth of 19,881 particles, 50.6 GB a dense matrix, takes 610 MB).

#include "cli_process.h"
#include "particle_support.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/methods.h"
#include "fieldlab/particle_system.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// A pinned particle at the origin and a free one of mass m at (L + A, 0) on a spring k, rest L.
ParticlesDef oscillator(double k, double m, double rest, double amplitude)
{
    ParticlesDef def;
    def.particles.push_back(particle(0, 0, 0, 0, 1, true));
    def.particles.push_back(particle(rest + amplitude, 0, 0, 0, m));
    def.effects.push_back(spring(0, 1, k, rest));
    return def;
}

/// A chain of five particles hanging from a pinned one, with a swirling field force: its ∂F/∂x is not
/// symmetric, so the sparse LU works on a general pattern.
ParticlesDef swirlingChain()
{
    ParticlesDef def;
    for (int i = 0; i < 6; ++i)
        def.particles.push_back(particle(0.3 * i, 0, 0, 0, 0.5, i == 0));
    for (int i = 0; i + 1 < 6; ++i)
        def.effects.push_back(spring(i, i + 1, 200, 0.3, 0.5));
    def.effects.push_back(gravity(0, -9.81));
    FieldForceDef swirl;
    ExpressionDef field;
    field.rhs = {"-y", "x"};
    swirl.field = field;
    swirl.scale = 2;
    def.effects.push_back(swirl);
    return def;
}

/// Two particles that start at one point on a spring of rest length 0.5 (its Jacobian block is
/// missing there: J's pattern changes as they part, and the LUs are analysed again), one pinned.
ParticlesDef meetingEnds()
{
    ParticlesDef def;
    def.particles.push_back(particle(0, 0));
    def.particles.push_back(particle(0, 0, 1, 0));
    def.particles.push_back(particle(2, 0, 0, 0, 1, true));
    def.effects.push_back(spring(0, 1, 10, 0.5));
    def.effects.push_back(spring(1, 2, 10, 1));
    return def;
}

double maxAbs(const Trajectory &traj)
{
    double m = 0;
    for (std::size_t i = 0; i < traj.size(); ++i)
        m = std::max(m, traj.state(i).cwiseAbs().maxCoeff());
    return m;
}

struct Solved {
    RunResult result;
    Trajectory trajectory;
};

Solved solve(const System &system, const Vector &x0, double t1, double tol)
{
    Solved s;
    InitialValueProblem ivp;
    ivp.t0 = 0;
    ivp.t1 = t1;
    ivp.x0 = x0;
    OutputDef output;
    output.kind = OutputDef::Kind::EveryStep;
    s.result = integrate(system, adaptiveDef("radau5", tol), ivp, output, s.trajectory);
    return s;
}

/// A cloth scene file of side × side particles solved by radau5 over t1 (JSON text).
QByteArray clothScene(int side, double t1)
{
    const ParticlesDef def = cloth(side);
    QByteArray text = R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [)";
    for (std::size_t i = 0; i < def.particles.size(); ++i) {
        const ParticleDef &p = def.particles[i];
        text += (i ? "," : "") + QByteArray("{\"x\":[") + QByteArray::number(p.x[0], 'g', 17) + "," +
                QByteArray::number(p.x[1], 'g', 17) + "],\"mass\":0.01" + (p.fixed ? ",\"fixed\":true}" : "}");
    }
    text += R"(], "effects": [{"type":"gravity","g":[0,-9.81]},{"type":"drag","k":0.02})";
    for (const EffectDef &e : def.effects)
        if (const auto *s = std::get_if<SpringDef>(&e))
            text += ",{\"type\":\"spring\",\"a\":" + QByteArray::number(s->a) + ",\"b\":" + QByteArray::number(s->b) +
                    ",\"k\":" + QByteArray::number(s->k) + ",\"rest\":" + QByteArray::number(s->rest, 'g', 17) +
                    (s->damping != 0 ? ",\"damping\":0.01}" : "}");
    text += R"(]}, "time": {"t0": 0, "t1": )" + QByteArray::number(t1) + R"(, "frame": )" + QByteArray::number(t1) +
            R"(}, "integrators": [{"method": "radau5", "atol": 1e-3, "rtol": 1e-3}]})";
    return text;
}

} // namespace

class TestParticleRadau5 : public QObject {
    Q_OBJECT

private slots:
    void sparseAndDenseAgree_data()
    {
        QTest::addColumn<int>("scene");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("tol");
        QTest::newRow("cloth 4 x 4, tol 1e-6") << 0 << 1.0 << 1e-6;
        QTest::newRow("cloth 6 x 6, tol 1e-3") << 1 << 1.0 << 1e-3;
        QTest::newRow("swirling chain, tol 1e-8") << 2 << 2.0 << 1e-8;
        QTest::newRow("a spring whose ends meet, tol 1e-5") << 3 << 1.0 << 1e-5;
        // Not the oscillator: on a linear problem the simplified Newton converges in one iteration and
        // its contraction θ is round-off, which RADAU5 compares with 0.001 to keep J and h: there the
        // two LUs' round-off alone picks the branch, and the runs part (both correct to tol).
    }

    void sparseAndDenseAgree()
    {
        QFETCH(int, scene);
        QFETCH(double, t1);
        QFETCH(double, tol);
        const ParticlesDef def = scene == 0   ? cloth(4)
                                 : scene == 1 ? cloth(6)
                                 : scene == 2 ? swirlingChain()
                                              : meetingEnds();
        const ParticleSystem particles(def);
        QVERIFY(particles.hasSparseJacobian());
        const DenseView dense(particles);
        QVERIFY(!dense.hasSparseJacobian());
        const Solved s = solve(particles, particles.initialState(), t1, tol);
        const Solved d = solve(dense, particles.initialState(), t1, tol);
        QVERIFY2(s.result.status == RunStatus::Ok, s.result.message.c_str());
        QVERIFY2(d.result.status == RunStatus::Ok, d.result.message.c_str());
        QCOMPARE(s.result.stats.accepted, d.result.stats.accepted);
        QCOMPARE(s.result.stats.rejected, d.result.stats.rejected);
        QCOMPARE(s.result.stats.fEvals, d.result.stats.fEvals);
        QCOMPARE(s.result.stats.jacobianEvals, d.result.stats.jacobianEvals);
        QCOMPARE(s.result.stats.luDecompositions, d.result.stats.luDecompositions);
        QCOMPARE(s.trajectory.size(), d.trajectory.size());
        const double scale = maxAbs(d.trajectory);
        double gap = 0, timeGap = 0;
        for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
            timeGap = std::max(timeGap, std::abs(s.trajectory.times[i] - d.trajectory.times[i]));
            gap = std::max(gap, (s.trajectory.state(i) - d.trajectory.state(i)).cwiseAbs().maxCoeff());
        }
        qInfo("%lld accepted, %lld rejected, %lld f; max gap %.2e of max |X| %.3g, times %.2e",
              (long long)s.result.stats.accepted, (long long)s.result.stats.rejected, (long long)s.result.stats.fEvals,
              gap, scale, timeGap);
        QVERIFY2(timeGap <= 1e-10 * t1, qPrintable(QString::number(timeGap)));
        QVERIFY2(gap <= 1e-10 * scale, qPrintable(QString::number(gap / scale)));
        QVERIFY(s.result.stats.accepted > 10);
    }

    void denseJacobianIsTheSparseOne()
    {
        // ParticleSystem::jacobian() is SecondOrderSystem's sparse J made dense: entry for entry.
        const ParticleSystem particles(swirlingChain());
        const Vector x = particles.initialState() + Vector::LinSpaced(particles.dimension(), 0.01, 0.3);
        SparseMatrix sparse;
        particles.sparseJacobian(0.5, x, sparse);
        Matrix dense;
        particles.jacobian(0.5, x, dense);
        QCOMPARE(dense.rows(), Eigen::Index(particles.dimension()));
        QVERIFY(Matrix(sparse) == dense);
        // x' = v on free coordinates (1 at (i, m + i)), 0 on the pinned particle 0's rows.
        const int m = particles.dimension() / 2;
        QCOMPARE(dense(0, m), 0.0);
        QCOMPARE(dense(2, m + 2), 1.0);
        QVERIFY(dense.row(m).isZero(0));
        // Rows m + i hold ∂F/∂x and ∂F/∂v over the mass (0.5 kg): twice the force Jacobians' rows.
        SparseMatrix dFdx, dFdv;
        particles.forceJacobians(0.5, x, dFdx, dFdv);
        QVERIFY(dense.block(m + 2, 0, m - 2, m) == 2.0 * Matrix(dFdx).bottomRows(m - 2));
        QVERIFY(dense.block(m + 2, m, m - 2, m) == 2.0 * Matrix(dFdv).bottomRows(m - 2));
    }

    void orderOnTheOscillator()
    {
        // k = 4, m = 1: ω = 2, x = 1 + 0.1 cos 2t over ten time units (three periods).
        const double k = 4, m = 1, rest = 1, a = 0.1, t1 = 10;
        const ParticleSystem particles(oscillator(k, m, rest, a));
        const double w = std::sqrt(k / m);
        std::vector<double> tols, errors;
        for (double tol = 1e-3; tol >= 1e-9 * 0.999; tol /= 10) {
            const Solved s = solve(particles, particles.initialState(), t1, tol);
            QVERIFY2(s.result.status == RunStatus::Ok, s.result.message.c_str());
            const Vector x = s.trajectory.state(s.trajectory.size() - 1);
            QCOMPARE(s.trajectory.times.back(), t1);
            const double ex = rest + a * std::cos(w * t1), ev = -a * w * std::sin(w * t1);
            // The state: (x0, y0, x1, y1, vx0, vy0, vx1, vy1); y stays 0 exactly.
            QCOMPARE(x[3], 0.0);
            tols.push_back(tol);
            errors.push_back(std::hypot(x[2] - ex, x[6] - ev));
        }
        for (std::size_t i = 1; i < errors.size(); ++i)
            QVERIFY2(errors[i] < errors[i - 1], qPrintable(QString("error %1 at tol %2").arg(errors[i]).arg(tols[i])));
        // Least-squares slope of log(error) against log(tol).
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        const double n = double(tols.size());
        for (std::size_t i = 0; i < tols.size(); ++i) {
            const double lx = std::log(tols[i]), ly = std::log(errors[i]);
            sx += lx;
            sy += ly;
            sxx += lx * lx;
            sxy += lx * ly;
        }
        const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        qInfo("global error vs tol slope %.3f (theory 5/6 = 0.833); errors %.2e … %.2e", slope, errors.front(),
              errors.back());
        QVERIFY2(std::abs(slope - 5.0 / 6.0) <= 0.15, qPrintable(QString::number(slope)));
    }

    void bigClothInBoundedMemory()
    {
#if defined(__SANITIZE_ADDRESS__)
        QSKIP("AddressSanitizer reserves terabytes of address space: ulimit -v cannot be applied");
#endif
        // 71² = 5,041 particles, n = 20,164: the dense path would need n² · 8 bytes = 3.25 GB per
        // matrix; here 1 GB of address space must do for the whole process.
        const int side = 71;
        const int n = 4 * side * side;
        QCOMPARE(QString::fromStdString(denseMatrixSize(n)), QStringLiteral("3.25 GB"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString scene = dir.filePath("cloth.json");
        QFile file(scene);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(clothScene(side, 1e-4));
        file.close();
        const QString command = QStringLiteral("ulimit -v 1000000; exec '%1' solve --scene '%2' --format json")
                                    .arg(QStringLiteral(FIELDLAB_CLI_PATH), scene);
        const auto run = fieldlab::testing::runCliProcess("bash", {"-c", command}, 600000);
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(run.out).object();
        const QJsonArray runs = doc["runs"].toArray();
        QCOMPARE(runs.size(), 1);
        const QJsonObject stats = runs[0].toObject()["stats"].toObject();
        qInfo("radau5 on %d particles to t = 1e-4: %d accepted, %d rejected, %d LU", side * side,
              stats["accepted"].toInt(), stats["rejected"].toInt(), stats["lu_decompositions"].toInt());
        QVERIFY(stats["accepted"].toInt() >= 1);
        QCOMPARE(runs[0].toObject()["status"].toString(), QStringLiteral("ok"));
    }

    void denseMatricesBeyondTheBoundAreRefused()
    {
        // The same cloth as a plain System: radau5 would go dense, and is refused before any step.
        const ParticleSystem particles(cloth(33)); // 1089 particles, n = 4356 > 4096
        const DenseView dense(particles);
        const Solved d = solve(dense, particles.initialState(), 0.1, 1e-3);
        QCOMPARE(d.result.status, RunStatus::InvalidInput);
        QCOMPARE(QString::fromStdString(d.result.message),
                 QStringLiteral("radau5: the field has 4356 state components: a dense 4356 × 4356 Jacobian would "
                                "take 152 MB (at most 4096 components without a sparse Jacobian)"));
        QCOMPARE(d.result.stats.fEvals, std::int64_t(0));
        // The particle system itself takes radau5's sparse path and the reduced implicit methods.
        for (const char *method : {"radau5", "implicit-euler"}) {
            SolverDef def = adaptiveDef(method, 1e-3);
            QVERIFY(!denseMethodProblem(def, particles).has_value());
            QVERIFY(denseMethodProblem(def, dense).has_value());
        }
        SolverDef explicitDef = adaptiveDef("dopri5", 1e-3);
        QVERIFY(!denseMethodProblem(explicitDef, dense).has_value());
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestParticleRadau5)
#include "test_particle_radau5.moc"
