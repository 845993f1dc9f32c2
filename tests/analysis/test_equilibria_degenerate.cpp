// Equilibria where the linearisation does not decide, on typed fields outside the gallery: curves
// of equilibria against their exact lengths, star and degenerate nodes, saddle-nodes, weak foci
// against the closed form of their first Lyapunov coefficient, centres, and views of ±1e300.

#include "fieldlab/equilibria.h"

#include "plane_view.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fieldlab {

namespace {

ExpressionSystem field(const QString &rhs) { return testing::typedField(rhs); }

EquilibriumSearchDef view(double xMin, double xMax, double yMin, double yMax)
{
    return testing::planeView<EquilibriumSearchDef>(xMin, xMax, yMin, yMax);
}

/// The perimeter of the ellipse (x/a)² + (y/b)² = 1 by Simpson's rule on ∫ √(a² sin² θ + b² cos² θ) dθ
/// over [0, 2π] in 20000 intervals (periodic and smooth: the error is far below 1e-12).
double ellipsePerimeter(double a, double b)
{
    const int n = 20000;
    const double h = 2 * std::numbers::pi / n;
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
        const double t = k * h, w = k == 0 || k == n ? 1 : (k % 2 ? 4 : 2);
        sum += w * std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
    }
    return sum * h / 3;
}

double distanceToCurve(double x, double y, const Polyline &c)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto &p : c.points)
        best = std::min(best, std::hypot(p[0] - x, p[1] - y));
    return best;
}

} // namespace

class TestEquilibriaDegenerate : public QObject {
    Q_OBJECT

private slots:
    void curvesOfEquilibria_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<int>("curves");
        QTest::addColumn<int>("closed");
        QTest::addColumn<double>("length"); // exact total length inside the view [-4, 4]²
        QTest::addColumn<int>("isolated");
        const double pi = std::numbers::pi;
        // y = x from corner to corner: 8√2.
        QTest::newRow("line x = y") << "x - y, 2*(x - y)" << 1 << 0 << 8 * std::sqrt(2.0) << 0;
        QTest::newRow("x axis of y, -y") << "y, -y" << 1 << 0 << 8.0 << 0;
        // f_y = −y vanishes on the x axis only: the circle where f_x vanishes is not a continuum.
        QTest::newRow("x axis, not the circle") << "y*(x^2+y^2-1), -y" << 1 << 0 << 8.0 << 0;
        QTest::newRow("unit circle") << "x^2+y^2-1, 0" << 1 << 1 << 2 * pi << 0;
        // The circle, and (2, 0) where J = 3 I: an isolated unstable star node off the curve.
        QTest::newRow("circle and a star node") << "(x^2+y^2-1)*(x-2), (x^2+y^2-1)*y" << 1 << 1 << 2 * pi << 1;
        QTest::newRow("both axes") << "x*y, 0" << 2 << 0 << 16.0 << 0;
        QTest::newRow("ellipse a = 2, b = 1") << "(x^2/4 + y^2 - 1)*(y - 3), x^2/4 + y^2 - 1" << 1 << 1
                                              << ellipsePerimeter(2, 1) << 0;
        // y = x² for |x| ≤ 2 (y ≤ 4): 2 ∫₀² √(1 + 4x²) dx = 2 (√17 + asinh(4)/4).
        QTest::newRow("parabola y = x^2") << "y - x^2, 2*(y - x^2)" << 1 << 0 << 2 * (std::sqrt(17.0) + std::asinh(4.0) / 4)
                                          << 0;
    }

    void curvesOfEquilibria()
    {
        QFETCH(QString, rhs);
        QFETCH(int, curves);
        QFETCH(int, closed);
        QFETCH(double, length);
        QFETCH(int, isolated);
        const ExpressionSystem system = field(rhs);
        const EquilibriumSearchDef def = view(-4, 4, -4, 4);
        const EquilibriumSet set = findEquilibriumSet(system, def);
        QVERIFY(set.continuum());
        QVERIFY(!set.wholeView);
        QCOMPARE(int(set.curves.size()), curves);
        double total = 0;
        int closedCount = 0;
        Vector x(2), f(2);
        for (const Polyline &c : set.curves) {
            total += c.length();
            closedCount += c.closed;
            for (const auto &p : c.points) {
                x << p[0], p[1];
                system.evaluate(0, x, f);
                QVERIFY2(f.norm() <= 1e-10 * (1 + x.norm()), qPrintable(QStringLiteral("|f| = %1 at (%2, %3)").arg(f.norm()).arg(p[0]).arg(p[1])));
                QVERIFY(std::abs(p[0]) <= 4 + 1e-12 && std::abs(p[1]) <= 4 + 1e-12);
            }
        }
        QCOMPARE(closedCount, closed);
        // Chords of d = 10⁻³ of the diagonal (0.0113) under-run a curve of radius R by L d²/(24 R²):
        // 5e-6 L for the unit circle, 2e-5 L at the ellipse's ends (R = ½); 1e-4 L leaves margin.
        qInfo("length %.10g, exact %.10g, relative error %.2e", total, length, std::abs(total - length) / length);
        QVERIFY(std::abs(total - length) <= 1e-4 * length);
        QCOMPARE(int(set.isolated.size()), isolated);
        // No isolated point on a curve: each is at least 10⁻³ away (far more than the search's ½ chord).
        for (const Equilibrium &e : set.isolated)
            for (const Polyline &c : set.curves)
                QVERIFY(distanceToCurve(e.x[0], e.x[1], c) > 1e-3);
        if (isolated == 1) {
            QVERIFY(std::hypot(set.isolated[0].x[0] - 2, set.isolated[0].x[1]) < 1e-12);
            QCOMPARE(set.isolated[0].kind, EquilibriumKind::UnstableStarNode);
        }
    }

    void kinds_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<int>("kind");
        QTest::newRow("-x, -y: stable star") << "-x, -y" << 0.0 << 0.0 << int(EquilibriumKind::StableStarNode);
        QTest::newRow("sin: unstable star at 0") << "sin(x), sin(y)" << 0.0 << 0.0 << int(EquilibriumKind::UnstableStarNode);
        QTest::newRow("sin: stable star at (pi, pi)") << "sin(x), sin(y)" << std::numbers::pi << std::numbers::pi
                                                      << int(EquilibriumKind::StableStarNode);
        QTest::newRow("x+y, y: Jordan, unstable") << "x+y, y" << 0.0 << 0.0 << int(EquilibriumKind::UnstableDegenerateNode);
        QTest::newRow("-x+y, -y: Jordan, stable") << "-x+y, -y" << 0.0 << 0.0 << int(EquilibriumKind::StableDegenerateNode);
        QTest::newRow("x^2, -y: saddle-node") << "x^2, -y" << 0.0 << 0.0 << int(EquilibriumKind::SaddleNode);
        // J = [[0, 1], [0, −1]]: l = (1, 1), v = (1, 0), a = ½ l·D²F(v, v) = −1.
        QTest::newRow("y - x^2, -y: saddle-node") << "y - x^2, -y" << 0.0 << 0.0 << int(EquilibriumKind::SaddleNode);
        QTest::newRow("x^3, -y: higher order") << "x^3, -y" << 0.0 << 0.0 << int(EquilibriumKind::DegenerateHigherOrder);
        QTest::newRow("x^2, y^2: double zero") << "x^2, y^2" << 0.0 << 0.0 << int(EquilibriumKind::DegenerateDoubleZero);
        QTest::newRow("z^2: double zero") << "x^2 - y^2, 2*x*y" << 0.0 << 0.0 << int(EquilibriumKind::DegenerateDoubleZero);
    }

    void kinds()
    {
        QFETCH(QString, rhs);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(int, kind);
        const ExpressionSystem system = field(rhs);
        const EquilibriumSet set = findEquilibriumSet(system, view(-4, 4, -4, 4));
        QVERIFY(set.curves.empty());
        const Equilibrium *found = nullptr;
        for (const Equilibrium &e : set.isolated)
            if (std::hypot(e.x[0] - x, e.x[1] - y) < 1e-3) {
                QVERIFY2(found == nullptr, "two equilibria where there is one");
                found = &e;
            }
        QVERIFY2(found != nullptr, qPrintable(QStringLiteral("%1 equilibria, none at (%2, %3)").arg(set.isolated.size()).arg(x).arg(y)));
        QVERIFY2(int(found->kind) == kind, equilibriumKindName(found->kind));
    }

    void weakFociAndCentres_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<QList<double>>("box"); // xMin, xMax, yMin, yMax
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("lyapunov"); // NaN: not checked
        const QList<double> unit{-1, 1, -1, 1};
        const double nan = std::numeric_limits<double>::quiet_NaN();
        // r' = c r³, θ' = ω in polar coordinates: a = c exactly, whatever ω (orbits blow up at
        // t = 1/(2 c r₀²) for c > 0).
        QTest::newRow("r' = r^3: unstable") << "-y + x*(x^2+y^2), x + y*(x^2+y^2)" << unit << 0.0 << 0.0
                                            << int(EquilibriumKind::UnstableWeakFocus) << 1.0;
        QTest::newRow("r' = -r^3: stable") << "-y - x*(x^2+y^2), x - y*(x^2+y^2)" << unit << 0.0 << 0.0
                                           << int(EquilibriumKind::StableWeakFocus) << -1.0;
        QTest::newRow("r' = -r^3/2, omega = 2") << "-2*y - 0.5*x*(x^2+y^2), 2*x - 0.5*y*(x^2+y^2)" << unit << 0.0 << 0.0
                                                << int(EquilibriumKind::StableWeakFocus) << -0.5;
        // The same flow about (1, −2): a = 0.25.
        QTest::newRow("r' = r^3/4 about (1, -2)")
            << "-(y+2) + 0.25*(x-1)*((x-1)^2+(y+2)^2), (x-1) + 0.25*(y+2)*((x-1)^2+(y+2)^2)" << QList<double>{0, 2, -3, -1}
            << 1.0 << -2.0 << int(EquilibriumKind::UnstableWeakFocus) << 0.25;
        // r' = ±r⁵: a = 0, the return map decides.
        QTest::newRow("r' = r^5: a = 0, unstable") << "-y + x*(x^2+y^2)^2, x + y*(x^2+y^2)^2" << unit << 0.0 << 0.0
                                                   << int(EquilibriumKind::UnstableWeakFocus) << 0.0;
        QTest::newRow("r' = -r^5: a = 0, stable") << "-y - x*(x^2+y^2)^2, x - y*(x^2+y^2)^2" << unit << 0.0 << 0.0
                                                  << int(EquilibriumKind::StableWeakFocus) << 0.0;
        QTest::newRow("harmonic oscillator") << "y, -4*x" << unit << 0.0 << 0.0 << int(EquilibriumKind::Centre) << 0.0;
        QTest::newRow("pendulum, g/L = 2") << "y, -2*sin(x)" << QList<double>{-4, 4, -3, 3} << 0.0 << 0.0
                                           << int(EquilibriumKind::Centre) << nan;
        // Reversible under (x, y, t) → (x, −y, −t): a centre with a saddle at (−½, 0) nearby.
        QTest::newRow("reversible quadratic") << "-2*y + x*y, 0.5*x + x^2" << unit << 0.0 << 0.0
                                              << int(EquilibriumKind::Centre) << nan;
        // Lotka–Volterra with α = 2, β = 1, γ = 3, δ = 1: conserved δx − γ ln x + βy − α ln y.
        QTest::newRow("Lotka-Volterra (3, 2)") << "x*(2 - y), -y*(3 - x)" << QList<double>{1, 5, 0.5, 4} << 3.0 << 2.0
                                               << int(EquilibriumKind::Centre) << nan;
    }

    void weakFociAndCentres()
    {
        QFETCH(QString, rhs);
        QFETCH(QList<double>, box);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(int, kind);
        QFETCH(double, lyapunov);
        const ExpressionSystem system = field(rhs);
        const auto found = findEquilibria(system, view(box[0], box[1], box[2], box[3]));
        const Equilibrium *e = nullptr;
        for (const Equilibrium &q : found)
            if (std::hypot(q.x[0] - x, q.x[1] - y) < 1e-9)
                e = &q;
        QVERIFY(e != nullptr);
        qInfo("%s: %s", equilibriumKindName(e->kind), e->evidence.c_str());
        QVERIFY2(int(e->kind) == kind, equilibriumKindName(e->kind));
        QVERIFY(!e->evidence.empty());
        // Differences of f in the normal coordinates at steps 0.5 L and 0.25 L, Richardson: exact for
        // a cubic field up to rounding; 1e-9 relative.
        if (!std::isnan(lyapunov))
            QVERIFY2(std::abs(e->lyapunovCoefficient - lyapunov) <= 1e-9 * std::max(1.0, std::abs(lyapunov)),
                     qPrintable(QString::number(e->lyapunovCoefficient, 'g', 15)));
    }

    void linearCentreWithoutEvidenceIsUndecided()
    {
        // A linear centre whose return map is not asked to close (tolerance 0): never a bare centre.
        const ExpressionSystem system = field("y, -x");
        EquilibriumSearchDef def = view(-1, 1, -1, 1);
        def.returnMapTolerance = 0;
        const auto found = findEquilibria(system, def);
        QCOMPARE(int(found.size()), 1);
        QCOMPARE(found[0].kind, EquilibriumKind::LinearCentre);
        QCOMPARE(QString::fromLatin1(equilibriumKindName(found[0].kind)), QStringLiteral("linear centre: undecided"));
    }

    void hugeViews_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("half");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<int>("kind");
        QTest::newRow("Van der Pol in 1e300") << "y, (1 - x^2)*y - x" << 1e300 << 0.0 << 0.0 << int(EquilibriumKind::UnstableFocus);
        QTest::newRow("shifted sink in 1e300") << "3 - x, -2 - y" << 1e300 << 3.0 << -2.0 << int(EquilibriumKind::StableStarNode);
        QTest::newRow("Van der Pol in 1e10") << "y, (1 - x^2)*y - x" << 1e10 << 0.0 << 0.0 << int(EquilibriumKind::UnstableFocus);
    }

    void hugeViews()
    {
        QFETCH(QString, rhs);
        QFETCH(double, half);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(int, kind);
        const ExpressionSystem system = field(rhs);
        const EquilibriumSet set = findEquilibriumSet(system, view(-half, half, -half, half));
        QVERIFY(set.curves.empty());
        QCOMPARE(int(set.isolated.size()), 1);
        QVERIFY(std::hypot(set.isolated[0].x[0] - x, set.isolated[0].x[1] - y) < 1e-12);
        QCOMPARE(int(set.isolated[0].kind), kind);
    }

    void overflowingViewIsRefusedByName()
    {
        const ExpressionSystem system = field("y, (1 - x^2)*y - x");
        try {
            findEquilibriumSet(system, view(-1.7e308, 1.7e308, -1, 1));
            QFAIL("a view 3.4e308 wide was searched");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString::fromLatin1(e.what()).contains(QStringLiteral("view")), e.what());
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestEquilibriaDegenerate)
#include "test_equilibria_degenerate.moc"
