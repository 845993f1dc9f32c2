// Equilibria: linear type of every kind from a table of matrices, Lotka–Volterra's saddle and
// centre, the pendulum's saddles and centre, and its heteroclinic orbit traced from a saddle.

#include "fieldlab/equilibria.h"
#include "fieldlab/presets.h"

#include "plane_view.h"

#include <QTest>

#include <cmath>
#include <numbers>

namespace fieldlab {

namespace {

/// dX/dt = A (X − c): one equilibrium c, of the type of A.
class AffineSystem final : public System {
public:
    AffineSystem(const Matrix &a, const Vector &c) : m_a(a), m_c(c) {}
    int dimension() const override { return int(m_c.size()); }
    void evaluate(double, const Vector &x, Vector &d) const override { d = m_a * (x - m_c); }
    bool hasJacobian() const override { return true; }
    void jacobian(double, const Vector &, Matrix &J) const override { J = m_a; }
    std::unique_ptr<System> clone() const override { return std::make_unique<AffineSystem>(*this); }

private:
    Matrix m_a;
    Vector m_c;
};

Matrix matrix2(double a, double b, double c, double d)
{
    Matrix m(2, 2);
    m << a, b, c, d;
    return m;
}

EquilibriumSearchDef view(double xMin, double xMax, double yMin, double yMax)
{
    return testing::planeView<EquilibriumSearchDef>(xMin, xMax, yMin, yMax);
}

} // namespace

class TestEquilibria : public QObject {
    Q_OBJECT

private slots:
    void linearKinds_data()
    {
        QTest::addColumn<Matrix>("a");
        QTest::addColumn<int>("kind");
        QTest::newRow("saddle") << matrix2(1, 0, 0, -2) << int(EquilibriumKind::Saddle);
        QTest::newRow("saddle, sheared") << matrix2(1, 3, 2, -1) << int(EquilibriumKind::Saddle);
        QTest::newRow("stable node") << matrix2(-1, 0, 0, -3) << int(EquilibriumKind::StableNode);
        QTest::newRow("stable node, sheared") << matrix2(-2, 1, 0, -3) << int(EquilibriumKind::StableNode);
        QTest::newRow("unstable node") << matrix2(2, 1, 0, 1) << int(EquilibriumKind::UnstableNode);
        QTest::newRow("stable focus") << matrix2(-0.2, -1, 1, -0.2) << int(EquilibriumKind::StableFocus);
        QTest::newRow("unstable focus") << matrix2(0.5, -2, 3, 0.1) << int(EquilibriumKind::UnstableFocus);
        // A linear field's centre: the return map closes (to rounding), a confirmed centre.
        QTest::newRow("centre") << matrix2(0, -1, 1, 0) << int(EquilibriumKind::Centre);
        QTest::newRow("centre, elliptic") << matrix2(1, -2, 5, -1) << int(EquilibriumKind::Centre);
        // A zero eigenvalue of a linear field: the line X_x = c_x of equilibria.
        QTest::newRow("zero eigenvalue: non-isolated") << matrix2(1, 0, 0, 0) << int(EquilibriumKind::NonIsolated);
        QTest::newRow("repeated, star, stable") << matrix2(-1, 0, 0, -1) << int(EquilibriumKind::StableStarNode);
        QTest::newRow("repeated, star, unstable") << matrix2(0.5, 0, 0, 0.5) << int(EquilibriumKind::UnstableStarNode);
        QTest::newRow("repeated, Jordan, unstable") << matrix2(2, 1, 0, 2) << int(EquilibriumKind::UnstableDegenerateNode);
        QTest::newRow("repeated, Jordan, stable") << matrix2(-1, 0, 3, -1) << int(EquilibriumKind::StableDegenerateNode);
    }

    void linearKinds()
    {
        QFETCH(Matrix, a);
        QFETCH(int, kind);
        Vector c(2);
        c << 0.3, -0.2;
        const AffineSystem system(a, c);
        if (kind == int(EquilibriumKind::NonIsolated)) {
            // A zero eigenvalue: a line of equilibria, Newton's matrix is singular; the type is
            // that of the linearisation at c.
            const Equilibrium e = analyseEquilibrium(system, c, view(-1, 1, -1, 1));
            QCOMPARE(int(e.kind), kind);
            return;
        }
        const auto found = findEquilibria(system, view(-1, 1, -1, 1));
        QCOMPARE(int(found.size()), 1);
        QVERIFY((found[0].x - c).norm() < 1e-12);
        QCOMPARE(int(found[0].kind), kind);
        QVERIFY2(int(found[0].kind) == kind, equilibriumKindName(found[0].kind));
        if (kind == int(EquilibriumKind::Saddle)) {
            // The directions are eigenvectors: A v = λ v with λ of the right sign.
            for (const Vector &v : {found[0].unstableDirection, found[0].stableDirection}) {
                QVERIFY(std::abs(v.norm() - 1) < 1e-12);
                const Vector av = a * v;
                const double lambda = av.dot(v);
                QVERIFY((av - lambda * v).norm() < 1e-10);
            }
            QVERIFY((a * found[0].unstableDirection).dot(found[0].unstableDirection) > 0);
            QVERIFY((a * found[0].stableDirection).dot(found[0].stableDirection) < 0);
        }
    }

    void lotkaVolterra()
    {
        const double alpha = 2.0 / 3.0, beta = 4.0 / 3.0, delta = 1, gamma = 1;
        const auto system = makePreset("lotka-volterra");
        const auto found = findEquilibria(*system, view(-0.5, 3, -0.5, 2));
        QCOMPARE(int(found.size()), 2);
        QVERIFY(found[0].x.norm() < 1e-12);
        QCOMPARE(int(found[0].kind), int(EquilibriumKind::Saddle));
        QVERIFY(std::abs(found[1].x[0] - gamma / delta) < 1e-12);
        QVERIFY(std::abs(found[1].x[1] - alpha / beta) < 1e-12);
        QCOMPARE(int(found[1].kind), int(EquilibriumKind::Centre));
        // λ = ±i √(αγ)
        QVERIFY(std::abs(std::abs(found[1].eigenvalues[0].imag()) - std::sqrt(alpha * gamma)) < 1e-10);
    }

    void pendulum()
    {
        const double pi = std::numbers::pi;
        const auto system = makePreset("pendulum");
        const auto found = findEquilibria(*system, view(-4, 4, -3, 3));
        QCOMPARE(int(found.size()), 3);
        const double theta[3] = {-pi, 0, pi};
        const EquilibriumKind kind[3] = {EquilibriumKind::Saddle, EquilibriumKind::Centre, EquilibriumKind::Saddle};
        for (int k = 0; k < 3; ++k) {
            QVERIFY(std::abs(found[k].x[0] - theta[k]) < 1e-12);
            QVERIFY(std::abs(found[k].x[1]) < 1e-12);
            QCOMPARE(int(found[k].kind), int(kind[k]));
        }
        // Saddle eigenvalues ±√(g/L).
        const double w = std::sqrt(9.81);
        QVERIFY(std::abs(std::max(found[0].eigenvalues[0].real(), found[0].eigenvalues[1].real()) - w) < 1e-10);
    }

    void pendulumHeteroclinic()
    {
        // The separatrix from the saddle at −π reaches the saddle at +π. The branch leaves along
        // v_u on the level E = ω²/2 − w² cos θ = w² of the saddles, up to O(ε²) and the
        // integration error δE (≈ rtol · w² = 1e-11 · 10); near the other saddle, in the
        // coordinates ξ, η of its eigen-directions, the orbit follows the hyperbola ξη ≈ δE / (2w),
        // whose closest approach is √(2|ξη|) ≈ √(δE / w) ≈ 1e-5. Tolerance 1e-4: ten times that.
        const double pi = std::numbers::pi;
        const auto system = makePreset("pendulum");
        const auto found = findEquilibria(*system, view(-4, 4, -3, 3));
        QCOMPARE(int(found.size()), 3);
        ManifoldDef def;
        def.duration = 15; // ≈ 2 ln(1/ε)/w to leave one saddle and reach the other, with margin
        const SaddleManifolds m = traceManifolds(*system, found[0], def);
        QCOMPARE(int(m.status), int(RunStatus::Ok));
        // The branch going right (θ increasing).
        const Trajectory &branch = m.unstable[0].state(1)[0] > -pi ? m.unstable[0] : m.unstable[1];
        double closest = 1e300;
        for (std::size_t s = 0; s < branch.size(); ++s) {
            const Vector x = branch.state(s);
            closest = std::min(closest, std::hypot(x[0] - pi, x[1]));
        }
        qInfo("closest approach of W^u(−π) to (π, 0): %.3e", closest);
        QVERIFY(closest < 1e-4);
        // The stable manifold of −π, traced backward, comes from +π too (the upper or lower arc).
        double closestStable = 1e300;
        for (const Trajectory &tr : m.stable)
            for (std::size_t s = 0; s < tr.size(); ++s) {
                const Vector x = tr.state(s);
                closestStable = std::min(closestStable, std::hypot(x[0] - pi, x[1]));
            }
        qInfo("closest approach of W^s(−π) to (π, 0): %.3e", closestStable);
        QVERIFY(closestStable < 1e-4);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestEquilibria)
#include "test_equilibria.moc"
