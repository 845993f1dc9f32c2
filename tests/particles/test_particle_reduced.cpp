// The reduced second-order implicit methods (ReducedImplicit, METHODS.md §6) against the dense
// one-stage implicit methods applied to the very same equations.
//
// integrate() gives a ParticleSystem (a SecondOrderSystem) the reduced m×m sparse form; the same
// particles seen through DenseView, a plain System that forwards evaluate() and jacobian() but is
// not a SecondOrderSystem, get the dense 2m×2m OneStageImplicit. The system: three particles (the
// first pinned), two springs, gravity.
//
// Theory:
// - Full Newton: both solve the same implicit equations X1 = X0 + h[(1 − b) f0 + b f(X0 + c ΔX)]
//   to the Newton tolerance 1e-12 (relative increments), so they agree to about that per step;
//   the method is stable, so 100 steps keep the gap near 1e-11 — asserted 1e-8.
//   (Their Newton strategies differ: the counts of iterations do.)
// - Linearized: the dense step is one Newton step from X1 = X0, (I − γJ) ΔX = h f(X0, t0 + ch)
//   (γ = h b c). Its x-rows say Δx = h v0 + γ Δv; putting that into the v-rows gives exactly the
//   reduced step (I − γ ∂a/∂v − γ² ∂a/∂x) Δv = h (a0 + γ ∂a/∂x v0): the same algebra, Baraff &
//   Witkin's for implicit Euler (γ = h), provided the reduced step, too, takes the implicit part
//   of the force at the stage time t0 + ch. So the two differ only by the round-off of their different linear solves (sparse
//   LDLᵀ of the mass-weighted m×m matrix, against dense partial-pivoting LU of the 2m×2m one),
//   which the stable recursion does not amplify: asserted 1e-12 over 100 steps — far tighter than
//   the full-mode bound, and far below the O(h²)-per-step gap between linearized and converged.
// - The forced rows add a time-dependent field force, so that the stage time of each formula
//   matters: f(X0, t1) for implicit Euler, f0 + f(X0, t1) for the trapezoid, f(X0, t0 + h/2) for
//   the midpoint, in the reduced form as in the dense one.
// - Gaps are relative to max |X| over the run (positions and velocities).
// - The damped rows use the Jacobian without the non-symmetric damping term (both forms share it):
//   in linearized mode both make the same approximate step; in full mode Newton still converges.

#include "particle_support.h"

#include "fieldlab/methods.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/reduced_implicit.h"

#include <QTest>

#include <cmath>
#include <cstring>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

ParticlesDef threeParticles(double damping, bool forced = false)
{
    ParticlesDef def;
    def.particles = {particle(0, 0, 0, 0, 1, true), particle(0.8, -0.3, 0.2, 0.5, 0.7),
                     particle(1.5, -0.9, -0.4, 0.1, 1.3)};
    def.effects = {gravity(0, -9.81), spring(0, 1, 200, 0.7, damping), spring(1, 2, 150, 0.8, 0.6 * damping)};
    if (forced) {
        // A time-dependent push: a(t) makes the stage time of each formula matter.
        ExpressionDef field;
        field.rhs = {"2*sin(7*t)", "3*cos(5*t) + x"};
        FieldForceDef push;
        push.field = field;
        push.scale = 1.0;
        def.effects.push_back(push);
    }
    return def;
}

double maxGap(const Trajectory &a, const Trajectory &b)
{
    double gap = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        gap = std::max(gap, (a.state(i) - b.state(i)).cwiseAbs().maxCoeff());
    return gap;
}

} // namespace

class TestParticleReduced : public QObject {
    Q_OBJECT

private slots:
    void formsArePicked();
    void reducedMatchesDense_data();
    void reducedMatchesDense();
    void linearizedIsBaraffWitkin();
    void springEndsTogether_data();
    void springEndsTogether();
    void largeFullNewtonSolvesItsEquations_data();
    void largeFullNewtonSolvesItsEquations();
    void assemblyInPlaceIsTheTripletsSum();
};

void TestParticleReduced::formsArePicked()
{
    const ParticleSystem particles(threeParticles(0));
    const DenseView view(particles);
    for (const char *method : {"implicit-euler", "implicit-trapezoid", "implicit-midpoint"}) {
        const SolverDef def = fixedDef(method, 0.01);
        const std::string reduced = makeMethod(def, &particles).fixed->info().title;
        const std::string dense = makeMethod(def, &view).fixed->info().title;
        QVERIFY2(reduced.find("reduced second-order form") != std::string::npos, reduced.c_str());
        QVERIFY2(dense.find("reduced") == std::string::npos, dense.c_str());
    }
}

void TestParticleReduced::reducedMatchesDense_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("newton");
    QTest::addColumn<double>("damping");
    QTest::addColumn<bool>("forced");
    QTest::addColumn<double>("tolerance");

    for (const char *method : {"implicit-euler", "implicit-trapezoid", "implicit-midpoint"})
        for (int variant = 0; variant < 3; ++variant) {
            const double damping = variant == 1 ? 2.0 : 0.0;
            const bool forced = variant == 2;
            const QByteArray tag = QByteArray(method) + (forced ? " forced" : damping > 0 ? " damped" : " undamped");
            QTest::newRow(tag + " full") << method << "full" << damping << forced << 1e-8;
            QTest::newRow(tag + " linearized") << method << "linearized" << damping << forced << 1e-12;
        }
}

void TestParticleReduced::reducedMatchesDense()
{
    QFETCH(QString, method);
    QFETCH(QString, newton);
    QFETCH(double, damping);
    QFETCH(bool, forced);
    QFETCH(double, tolerance);

    const ParticleSystem particles(threeParticles(damping, forced));
    const DenseView view(particles);
    const double h = 0.01, t1 = 1.0; // 100 steps
    const SolverDef def = fixedDef(method.toStdString(), h, newtonMode(newton));
    Trajectory reduced, dense;
    const RunResult r = run(particles, def, 0, t1, particles.initialState(), reduced);
    const RunResult d = run(view, def, 0, t1, particles.initialState(), dense);
    QVERIFY2(r.status == RunStatus::Ok, msg("reduced: " + describe(r)));
    QVERIFY2(d.status == RunStatus::Ok, msg("dense: " + describe(d)));
    QCOMPARE(r.stats.accepted, std::int64_t(100));
    QCOMPARE(reduced.size(), dense.size());

    double scale = 1;
    for (std::size_t i = 0; i < reduced.size(); ++i)
        scale = std::max(scale, reduced.state(i).cwiseAbs().maxCoeff());
    const double gap = maxGap(reduced, dense) / scale;
    // The other Newton mode, for scale: how far linearized is from converged.
    SolverDef other = def;
    other.newton.mode = other.newton.mode == NewtonMode::Full ? NewtonMode::Linearized : NewtonMode::Full;
    Trajectory otherRun;
    run(particles, other, 0, t1, particles.initialState(), otherRun);
    const double modeGap = maxGap(reduced, otherRun) / scale;
    // The pinned particle never moved in either.
    for (const Trajectory *tr : {&reduced, &dense})
        for (int k : {0, 1, 6, 7})
            QCOMPARE(tr->state(tr->size() - 1)[k], 0.0);
    const QString report = QStringLiteral("%1: max |reduced − dense| / max |X| over 100 steps %2 (tolerance %3, "
                                          "max |X| = %4); full vs linearized %5; Newton iterations reduced %6, "
                                          "dense %7; f evaluations reduced %8, dense %9")
                               .arg(QTest::currentDataTag())
                               .arg(gap, 0, 'e', 2)
                               .arg(tolerance, 0, 'e', 0)
                               .arg(scale, 0, 'g', 3)
                               .arg(modeGap, 0, 'e', 2)
                               .arg(r.stats.newtonIterations)
                               .arg(d.stats.newtonIterations)
                               .arg(r.stats.fEvals)
                               .arg(d.stats.fEvals);
    qInfo("%s", qPrintable(report));
    QVERIFY2(gap <= tolerance, msg(report));
    // The same formula costs the same: one f per step (two for the trapezoid's f0 and f(X0, t1)).
    if (newton == "linearized")
        QVERIFY2(r.stats.fEvals == d.stats.fEvals && r.stats.fEvals == (method == "implicit-trapezoid" ? 200 : 100),
                 msg(report));
    QVERIFY2(modeGap > 1e3 * tolerance, msg(report)); // the modes really differ: the agreement is not vacuous
}

void TestParticleReduced::linearizedIsBaraffWitkin()
{
    // One linearized implicit Euler step of the reduced form against the formula of METHODS.md §6,
    // (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f(x0, v0) + h ∂f/∂x v0), Δx = h (v0 + Δv), solved densely
    // here (f = M⁻¹F; pinned coordinates: identity rows, Δv = 0).
    const ParticleSystem particles(threeParticles(1.0));
    const double h = 0.05;
    const Vector X0 = particles.initialState();
    const int n = particles.dimension(), m = n / 2;
    Trajectory trajectory;
    const RunResult result = run(particles, fixedDef("implicit-euler", h, NewtonMode::Linearized), 0, h, X0, trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));

    SparseMatrix dFdx, dFdv;
    particles.forceJacobians(0, X0, dFdx, dFdv);
    Vector f0(n);
    particles.evaluate(0, X0, f0);
    Matrix A = Matrix::Identity(m, m);
    Vector rhs(m);
    const Vector &mass = particles.masses();
    const Matrix ax = Matrix(dFdx), av = Matrix(dFdv);
    const Vector v0 = X0.tail(m);
    for (int i = 0; i < m; ++i) {
        if (particles.isFixed(i)) {
            rhs[i] = 0;
            continue;
        }
        for (int j = 0; j < m; ++j)
            if (!particles.isFixed(j))
                A(i, j) -= (h * av(i, j) + h * h * ax(i, j)) / mass[i];
        rhs[i] = h * (f0[m + i] + h * ax.row(i).dot(v0) / mass[i]);
    }
    const Vector dv = A.partialPivLu().solve(rhs);
    Vector expected(n);
    expected.head(m) = X0.head(m) + h * (v0 + dv);
    expected.tail(m) = v0 + dv;
    for (int i = 0; i < m; ++i)
        if (particles.isFixed(i)) {
            expected[i] = X0[i];
            expected[m + i] = X0[m + i];
        }
    const double gap = (lastState(trajectory) - expected).cwiseAbs().maxCoeff();
    qInfo("reduced linearized step vs the formula: %.2e", gap);
    QVERIFY2(gap <= 1e-13, msg(QStringLiteral("gap %1").arg(gap, 0, 'e', 2)));
}

void TestParticleReduced::largeFullNewtonSolvesItsEquations_data()
{
    QTest::addColumn<int>("side");
    // 2·side² unknowns: 40² solves S by LDLᵀ, 46² (4232 ≥ kIterativeCoordinates) by inexact Newton
    // on conjugate gradients; both must solve implicit Euler's equations, not only approach them.
    QTest::newRow("40² (LDLᵀ)") << 40;
    QTest::newRow("46² (inexact Newton, CG)") << 46;
}

/// Full Newton's end state satisfies implicit Euler's equations, x1 = x0 + h v1 and
/// v1 = v0 + h M⁻¹F(x1, v1), to the Newton tolerance; the linearized step (one Newton step) does
/// not: its residual is the O(h²) it leaves, far above.
void TestParticleReduced::largeFullNewtonSolvesItsEquations()
{
    QFETCH(int, side);
    const ParticleSystem particles(cloth(side));
    const int n = particles.dimension(), m = n / 2;
    QCOMPARE(m >= ReducedImplicit::kIterativeCoordinates, side == 46);
    const double h = 1.0 / 30;
    // From the state after three frames of falling, where the springs are stretched.
    Trajectory fall;
    QVERIFY(run(particles, fixedDef("implicit-euler", h, NewtonMode::Linearized), 0, 3 * h, particles.initialState(), fall)
                .status == RunStatus::Ok);
    const Vector X0 = lastState(fall);
    auto residual = [&](const Vector &X1) {
        Vector f1(n);
        particles.evaluate(3 * h + h, X1, f1);
        double worst = 0;
        for (int i = 0; i < m; ++i) {
            if (particles.isFixed(i))
                continue;
            worst = std::max(worst, std::abs(X1[i] - X0[i] - h * X1[m + i]) / (1 + std::abs(X1[i])));
            worst = std::max(worst, std::abs(X1[m + i] - X0[m + i] - h * f1[m + i]) / (1 + std::abs(X1[m + i])));
        }
        return worst;
    };
    double residuals[2] = {0, 0};
    for (NewtonMode mode : {NewtonMode::Full, NewtonMode::Linearized}) {
        Trajectory step;
        const RunResult result = run(particles, fixedDef("implicit-euler", h, mode), 3 * h, 4 * h, X0, step);
        QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
        residuals[mode == NewtonMode::Full ? 0 : 1] = residual(lastState(step));
        if (mode == NewtonMode::Full && side == 46)
            QVERIFY2(result.stats.luDecompositions == 0,
                     msg(QStringLiteral("%1 factorisations: CG fell back to LDLᵀ").arg(result.stats.luDecompositions)));
    }
    qInfo("%d²: implicit Euler residual %.2e full Newton, %.2e linearized", side, residuals[0], residuals[1]);
    // The Newton tolerance 1e-12 bounds the last correction relative to 1 + |Δv|; the residual of
    // the v-rows is that times S's norm over M's, h² k/m ≈ 5.6 for these springs: 1e-10 with margin.
    QVERIFY2(residuals[0] <= 1e-10, msg(QStringLiteral("full Newton residual %1").arg(residuals[0])));
    QVERIFY2(residuals[1] >= 1e3 * residuals[0] && residuals[1] >= 1e-6,
             msg(QStringLiteral("linearized residual %1").arg(residuals[1])));
}

void TestParticleReduced::springEndsTogether_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("newton");

    QTest::newRow("implicit-euler linearized") << "implicit-euler" << "linearized";
    QTest::newRow("implicit-trapezoid linearized") << "implicit-trapezoid" << "linearized";
    QTest::newRow("implicit-euler full") << "implicit-euler" << "full";
}

void TestParticleReduced::springEndsTogether()
{
    // A particle that starts on its pin: the spring between them has no direction, hence no force
    // and no Jacobian block at t0 (ParticleSystem skips it), and has both once gravity pulls the
    // particle off. So the sparsity pattern of the reduced matrix changes after the first step;
    // the LDLᵀ's symbolic analysis must follow it (it once factorised the new pattern with the old
    // analysis and hung in the solve). Linearized, the reduced step is still the dense one.
    // Full Newton meets a force that jumps at zero length (k·rest = 500 N in a direction set by
    // the round-off of the first iterate): it need not converge, but it must end, with a status.
    QFETCH(QString, method);
    QFETCH(QString, newton);

    ParticlesDef def;
    def.particles = {particle(0, 0, 0, 0, 1, true), particle(0, 0), particle(1, 0)};
    def.effects = {gravity(0, -9.81), spring(0, 1, 1000, 0.5), spring(1, 2, 1000, 1.0)};
    const ParticleSystem particles(def);
    const DenseView view(particles);
    const SolverDef solver = fixedDef(method.toStdString(), 0.01, newtonMode(newton));
    Trajectory reduced, dense;
    const RunResult r = run(particles, solver, 0, 1, particles.initialState(), reduced);
    const RunResult d = run(view, solver, 0, 1, particles.initialState(), dense);
    const QString report = QStringLiteral("reduced %1 after %2 steps; dense %3 after %4 steps")
                               .arg(describe(r))
                               .arg(r.stats.accepted)
                               .arg(describe(d))
                               .arg(d.stats.accepted);
    qInfo("%s", qPrintable(report));
    if (newton == "full") {
        for (const RunResult *result : {&r, &d})
            QVERIFY2(result->status == RunStatus::Ok || result->status == RunStatus::NewtonFailure, msg(report));
        return;
    }
    QVERIFY2(r.status == RunStatus::Ok && d.status == RunStatus::Ok, msg(report));
    double scale = 1;
    for (std::size_t i = 0; i < reduced.size(); ++i)
        scale = std::max(scale, reduced.state(i).cwiseAbs().maxCoeff());
    const double gap = maxGap(reduced, dense) / scale;
    QVERIFY2(gap <= 1e-12, msg(report + QStringLiteral("; max |reduced − dense| / max |X| = %1").arg(gap, 0, 'e', 2)));
}

/// ReducedMatrixAssembly's later calls add the force Jacobians' entries straight into S's values:
/// at every state of a falling cloth, and in 3-D, S is the triplets' sum of a fresh assembly (its
/// first call) bit for bit, with the pattern kept; a Jacobian with another pattern (a spring less)
/// goes back to the triplets.
void TestParticleReduced::assemblyInPlaceIsTheTripletsSum()
{
    const double h = 1.0 / 30;
    for (const ParticlesDef &def : {cloth(12), cloth3d(7)}) {
        const ParticleSystem particles(def);
        Trajectory fall;
        QVERIFY(run(particles, fixedDef("implicit-euler", h, NewtonMode::Linearized), 0, 4 * h, particles.initialState(),
                    fall)
                    .status == RunStatus::Ok);
        QCOMPARE(fall.size(), std::size_t(5));
        ReducedMatrixAssembly kept;
        SparseMatrix keptS, dFdx, dFdv;
        for (std::size_t k = 0; k < fall.size(); ++k) {
            particles.forceJacobians(fall.times[k], fall.state(k), dFdx, dFdv);
            const double gamma = h * (1 + 0.1 * double(k)); // another γ each time as well
            kept.assemble(particles, dFdx, dFdv, gamma, keptS);
            QCOMPARE(kept.patternKept(), k > 0);
            ReducedMatrixAssembly fresh;
            SparseMatrix freshS;
            fresh.assemble(particles, dFdx, dFdv, gamma, freshS);
            QCOMPARE(keptS.nonZeros(), freshS.nonZeros());
            QVERIFY(std::equal(freshS.innerIndexPtr(), freshS.innerIndexPtr() + freshS.nonZeros(), keptS.innerIndexPtr()));
            QVERIFY2(std::memcmp(freshS.valuePtr(), keptS.valuePtr(), sizeof(double) * std::size_t(freshS.nonZeros())) == 0,
                     msg(QStringLiteral("state %1: max |S − S_triplets| = %2")
                             .arg(k)
                             .arg((SparseMatrix(keptS - freshS)).coeffs().cwiseAbs().maxCoeff())));
        }
        const auto same = [](const SparseMatrix &a, const SparseMatrix &b) {
            return a.nonZeros() == b.nonZeros() && a.outerSize() == b.outerSize() &&
                   std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
                   std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr()) &&
                   std::memcmp(a.valuePtr(), b.valuePtr(), sizeof(double) * std::size_t(a.nonZeros())) == 0;
        };
        const auto freshAssembly = [&](const ParticleSystem &system, const SparseMatrix &x, const SparseMatrix &v) {
            ReducedMatrixAssembly fresh;
            SparseMatrix freshS;
            fresh.assemble(system, x, v, h, freshS);
            return freshS;
        };
        // Other pins on the same patterns: S follows the pins of this call.
        ParticlesDef pinned = def;
        pinned.particles[5].fixed = true;
        const ParticleSystem repinned(pinned);
        SparseMatrix pinnedX, pinnedV;
        repinned.forceJacobians(fall.times.back(), fall.state(fall.size() - 1), pinnedX, pinnedV);
        kept.assemble(repinned, pinnedX, pinnedV, h, keptS);
        QVERIFY(same(keptS, freshAssembly(repinned, pinnedX, pinnedV)));
        QVERIFY(!same(keptS, freshAssembly(particles, dFdx, dFdv)));
        // An S the caller changed to another pattern of as many entries: put back on the pattern.
        SparseMatrix moved = keptS;
        for (SparseMatrix::InnerIterator it(moved, 0); it; ++it)
            if (it.row() != 0) {
                std::vector<Eigen::Triplet<double>> entries;
                for (int c = 0; c < moved.outerSize(); ++c)
                    for (SparseMatrix::InnerIterator e(moved, c); e; ++e)
                        entries.emplace_back(e.index() == it.index() && c == 0 ? int(moved.rows()) - 1 : int(e.row()), c,
                                             e.value());
                moved.setFromTriplets(entries.begin(), entries.end());
                break;
            }
        QCOMPARE(moved.nonZeros(), keptS.nonZeros());
        QVERIFY(!same(moved, keptS));
        kept.assemble(repinned, pinnedX, pinnedV, h, moved);
        QVERIFY(same(moved, freshAssembly(repinned, pinnedX, pinnedV)));
        // A Jacobian of another pattern, one entry fewer, for each Jacobian: the triplets again.
        for (bool ofX : {true, false}) {
            SparseMatrix fewer = ofX ? pinnedX : pinnedV;
            const Eigen::Index row = fewer.innerIndexPtr()[fewer.outerIndexPtr()[2]];
            fewer.prune([row](Eigen::Index r, Eigen::Index c, double) { return !(r == row && c == 2); });
            fewer.makeCompressed();
            QCOMPARE(fewer.nonZeros() + 1, (ofX ? pinnedX : pinnedV).nonZeros());
            const SparseMatrix &x = ofX ? fewer : pinnedX, &v = ofX ? pinnedV : fewer;
            kept.assemble(repinned, x, v, h, keptS);
            QVERIFY(same(keptS, freshAssembly(repinned, x, v)));
        }
    }
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleReduced)
#include "test_particle_reduced.moc"
