// JacobiConjugateGradient is Eigen's ConjugateGradient<SparseMatrix, Lower | Upper> from x = 0,
// iterate for iterate: the same solution bit for bit, the same iterations and relative residual,
// the same verdict, at the tolerances inexact Newton asks for (10⁻¹ … 10⁻¹²) and to round-off, on
// symmetric positive definite matrices of the reduced cloth's kind (a mass plus a stiffness on a
// grid, both triangles stored) — and it does solve them: ‖b − S x‖ ≤ tolerance·‖b‖.

#include "fieldlab/conjugate_gradient.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <random>

namespace fieldlab {

namespace {

/// S = M + K on a side × side grid, two unknowns a node: M diagonal (masses of 0.5 … 1.5), K a
/// sum of random 2 × 2 positive semidefinite blocks kᵉ [I −I; −I I]-like over the grid's edges,
/// scaled by `stiffness` (S's condition number grows with it).
SparseMatrix gridMatrix(int side, double stiffness, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int nodes = side * side, m = 2 * nodes;
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < m; ++i)
        entries.emplace_back(i, i, 0.5 + unit(random));
    auto edge = [&](int a, int b) {
        // k (d dᵀ) between the two nodes' coordinates, d a random direction: semidefinite.
        const double k = stiffness * (0.2 + unit(random)), angle = 6.283185307179586 * unit(random);
        const double d[2] = {std::cos(angle), std::sin(angle)};
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) {
                const double v = k * d[r] * d[c];
                entries.emplace_back(2 * a + r, 2 * a + c, v);
                entries.emplace_back(2 * b + r, 2 * b + c, v);
                entries.emplace_back(2 * a + r, 2 * b + c, -v);
                entries.emplace_back(2 * b + r, 2 * a + c, -v);
            }
    };
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            if (x + 1 < side)
                edge(y * side + x, y * side + x + 1);
            if (y + 1 < side)
                edge(y * side + x, (y + 1) * side + x);
            if (x + 1 < side && y + 1 < side)
                edge(y * side + x, (y + 1) * side + x + 1);
        }
    SparseMatrix S(m, m);
    S.setFromTriplets(entries.begin(), entries.end());
    return S;
}

Vector randomVector(int m, unsigned seed)
{
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    Vector b(m);
    for (int i = 0; i < m; ++i)
        b[i] = normal(random);
    return b;
}

bool sameBits(const Vector &a, const Vector &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

} // namespace

class TestConjugateGradient : public QObject {
    Q_OBJECT

private slots:
    void sameIteratesAsEigen_data()
    {
        QTest::addColumn<int>("side");
        QTest::addColumn<double>("stiffness");
        QTest::addColumn<double>("tolerance");
        QTest::addColumn<int>("maxIterations");
        QTest::newRow("inexact Newton's first correction, 10⁻¹") << 40 << 30.0 << 1e-1 << 1000;
        QTest::newRow("a later correction, 10⁻²") << 40 << 30.0 << 1e-2 << 1000;
        QTest::newRow("10⁻⁶") << 40 << 30.0 << 1e-6 << 1000;
        QTest::newRow("inexact Newton's floor, 10⁻¹²") << 40 << 30.0 << 1e-12 << 1000;
        QTest::newRow("the linearized step, to round-off (10⁻¹⁴)") << 40 << 30.0 << 1e-14 << 1000;
        QTest::newRow("stiffer, 10⁻¹⁰") << 30 << 3000.0 << 1e-10 << 2000;
        QTest::newRow("a few unknowns, 10⁻¹²") << 2 << 10.0 << 1e-12 << 100;
        QTest::newRow("stopped by the iteration cap") << 40 << 3000.0 << 1e-14 << 7;
    }
    void sameIteratesAsEigen()
    {
        QFETCH(int, side);
        QFETCH(double, stiffness);
        QFETCH(double, tolerance);
        QFETCH(int, maxIterations);
        const SparseMatrix S = gridMatrix(side, stiffness, 7u + unsigned(side));
        const Vector b = randomVector(int(S.rows()), 11u);

        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> eigen;
        eigen.setTolerance(tolerance);
        eigen.setMaxIterations(maxIterations);
        eigen.compute(S);
        const Vector expected = eigen.solve(b);

        JacobiConjugateGradient cg;
        cg.setTolerance(tolerance);
        cg.setMaxIterations(maxIterations);
        cg.compute(S);
        Vector x;
        const bool converged = cg.solve(b, x);

        QVERIFY2(sameBits(x, expected), qPrintable(QStringLiteral("max |x − Eigen's| = %1")
                                                         .arg((x - expected).cwiseAbs().maxCoeff())));
        QCOMPARE(cg.iterations(), int(eigen.iterations()));
        QCOMPARE(cg.error(), eigen.error());
        QCOMPARE(converged, eigen.info() == Eigen::Success);
        const double relative = (b - S * x).norm() / b.norm();
        if (converged) {
            // The recurrence's residual is the true one to rounding: a few ε·‖S‖‖x‖/‖b‖.
            QVERIFY2(relative <= tolerance * 1.01 + 1e-13,
                     qPrintable(QStringLiteral("‖b − Sx‖/‖b‖ = %1 > %2").arg(relative).arg(tolerance)));
        } else {
            QCOMPARE(cg.iterations(), maxIterations);
            QVERIFY(cg.error() > tolerance);
        }
    }

    /// The same solver solves again on the same S and on a new S of the same size (its buffers
    /// kept): each answer as a fresh Eigen solver's.
    void solvesAgainWithItsBuffers()
    {
        const SparseMatrix first = gridMatrix(20, 30.0, 3u), second = gridMatrix(20, 300.0, 4u);
        JacobiConjugateGradient cg;
        cg.setTolerance(1e-9);
        cg.setMaxIterations(1000);
        Vector x;
        for (const SparseMatrix *S : {&first, &first, &second}) {
            cg.compute(*S);
            for (unsigned seed : {1u, 2u}) {
                const Vector b = randomVector(int(S->rows()), seed);
                Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> eigen(*S);
                eigen.setTolerance(1e-9);
                eigen.setMaxIterations(1000);
                QVERIFY(cg.solve(b, x));
                QVERIFY(sameBits(x, eigen.solve(b)));
            }
        }
    }

    /// A b so small that ‖b‖² is below DBL_MIN (Eigen's least threshold): its relative residual
    /// at x = 0 is 1, not converged, as Eigen says; a b of −0 entries is zero.
    void tinyRightHandSides_data()
    {
        QTest::addColumn<double>("scale");
        QTest::newRow("‖b‖² ≈ 1e-320 (subnormal)") << 1e-162;
        QTest::newRow("‖b‖² ≈ 1e-300") << 1e-152;
        QTest::newRow("−0") << -0.0;
    }
    void tinyRightHandSides()
    {
        QFETCH(double, scale);
        const SparseMatrix S = gridMatrix(8, 10.0, 6u);
        const Vector b = scale * randomVector(int(S.rows()), 12u);
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> eigen(S);
        eigen.setTolerance(1e-10);
        const Vector expected = eigen.solve(b);
        JacobiConjugateGradient cg;
        cg.setTolerance(1e-10);
        cg.setMaxIterations(int(eigen.maxIterations()));
        cg.compute(S);
        Vector x;
        QCOMPARE(cg.solve(b, x), eigen.info() == Eigen::Success);
        QVERIFY(sameBits(x, expected));
        QCOMPARE(cg.iterations(), int(eigen.iterations()));
        QCOMPARE(cg.error(), eigen.error());
    }

    /// S not finite (a NaN entry): no answer, as Eigen's (which runs to its cap first).
    void nonFiniteMatrix()
    {
        SparseMatrix S = gridMatrix(8, 10.0, 8u);
        S.coeffRef(5, 5) = std::numeric_limits<double>::quiet_NaN();
        const Vector b = randomVector(int(S.rows()), 13u);
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> eigen(S);
        eigen.setMaxIterations(50);
        const Vector expected = eigen.solve(b);
        JacobiConjugateGradient cg;
        cg.setMaxIterations(50);
        cg.compute(S);
        Vector x;
        QVERIFY(!cg.solve(b, x));
        QCOMPARE(eigen.info() == Eigen::Success, false);
        QVERIFY(cg.iterations() < 50);
    }

    /// b = 0: x = 0 at once; a non-finite b: no answer, and no iteration spent on it.
    void zeroAndNonFiniteRightHandSides()
    {
        const SparseMatrix S = gridMatrix(6, 10.0, 5u);
        JacobiConjugateGradient cg;
        cg.compute(S);
        Vector x = Vector::Ones(S.rows());
        QVERIFY(cg.solve(Vector::Zero(S.rows()), x));
        QCOMPARE(x.cwiseAbs().maxCoeff(), 0.0);
        QCOMPARE(cg.iterations(), 0);
        Vector b = randomVector(int(S.rows()), 9u);
        b[3] = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!cg.solve(b, x));
        QCOMPARE(cg.iterations(), 0);
        b[3] = std::numeric_limits<double>::infinity();
        QVERIFY(!cg.solve(b, x));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestConjugateGradient)
#include "test_conjugate_gradient.moc"
