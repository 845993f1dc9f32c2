// Nullclines: lines that cross the view, closed loops, several branches of one component, a root on
// the grid's nodes, branches that cross (straight through) and that only come close (apart), a
// discontinuity that is not a root, and bad settings refused by name; the contour tracer beneath
// them on a plain function.

#include "fieldlab/contour.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/nullclines.h"

#include "plane_view.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace fieldlab {

namespace {

ExpressionSystem field(const QString &rhs)
{
    ExpressionDef def;
    def.rhs = splitComponents(rhs.toStdString());
    return ExpressionSystem(def);
}

NullclineDef view(double xMin, double xMax, double yMin, double yMax)
{
    return testing::planeView<NullclineDef>(xMin, xMax, yMin, yMax);
}

/// Bound on how much shorter an inscribed polyline is than its curve: each chord c of a curve of
/// curvature κ misses κ²c³/24, and a chord inside a cell is at most its diagonal d.
double chordDeficit(double length, double curvature, const NullclineDef &def)
{
    const double d = std::hypot((def.xMax - def.xMin) / def.gridX, (def.yMax - def.yMin) / def.gridY);
    return length * curvature * curvature * d * d / 24;
}

} // namespace

class TestNullclines : public QObject {
    Q_OBJECT

private slots:
    void branches_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<int>("component");
        QTest::addColumn<int>("open");
        QTest::addColumn<int>("closed");
        QTest::addColumn<double>("length");    // of each branch, from theory
        QTest::addColumn<double>("curvature"); // largest, for the chord bound (0: straight)
        constexpr double pi = std::numbers::pi;
        // View [-3, 3] × [-2, 2] for every row: lines x = ±1 run its full height, 4.
        QTest::newRow("two lines x = ±1") << "x^2 - 1, 1" << 0 << 2 << 0 << 4.0 << 0.0;
        QTest::newRow("unit circle") << "x^2 + y^2 - 1, 1" << 0 << 0 << 1 << 2 * pi << 1.0;
        QTest::newRow("two circles of radius 1/2, f_y")
            << "1, ((x - 1.5)^2 + y^2 - 0.25) * ((x + 1.5)^2 + y^2 - 0.25)" << 1 << 0 << 2 << pi << 2.0;
        // f = y vanishes on a row of grid nodes: the branch is found once, along the view's width.
        QTest::newRow("root on the nodes, y = 0") << "y, 1" << 0 << 1 << 0 << 6.0 << 0.0;
        // √x is undefined (NaN) left of x = 0: those cells are skipped, the root x = 1/4 is whole.
        QTest::newRow("f undefined on part of the view") << "sqrt(x) - 0.5, 1" << 0 << 1 << 0 << 4.0 << 0.0;
    }

    void branches()
    {
        QFETCH(QString, rhs);
        QFETCH(int, component);
        QFETCH(int, open);
        QFETCH(int, closed);
        QFETCH(double, length);
        QFETCH(double, curvature);
        const ExpressionSystem system = field(rhs);
        const NullclineDef def = view(-3, 3, -2, 2);
        const auto nullclines = findNullclines(system, def);
        QCOMPARE(nullclines[0].component, 0);
        QCOMPARE(nullclines[1].component, 1);
        QVERIFY(nullclines[1 - component].branches.empty()); // the other component is 1: no root
        const Nullcline &n = nullclines[std::size_t(component)];
        QCOMPARE(n.jumps, 0);
        int openCount = 0, closedCount = 0;
        for (const Polyline &branch : n.branches) {
            (branch.closed ? closedCount : openCount) += 1;
            const double deficit = length - branch.length();
            // Roots are located to ~1e-15 of a cell; the polyline is inscribed, so never longer.
            const double bound = chordDeficit(length, curvature, def) + 1e-9;
            QVERIFY2(deficit >= -1e-9 && deficit <= bound,
                     qPrintable(QStringLiteral("length %1, theory %2, bound %3").arg(branch.length(), 0, 'g', 12)
                                    .arg(length, 0, 'g', 12).arg(bound)));
            for (const auto &p : branch.points) {
                QVERIFY(p[0] >= def.xMin && p[0] <= def.xMax && p[1] >= def.yMin && p[1] <= def.yMax);
                Vector x(2), f(2);
                x << p[0], p[1];
                system.evaluate(0, x, f);
                QVERIFY2(std::abs(f[component]) < 1e-12, qPrintable(QString::number(f[component])));
            }
        }
        QCOMPARE(openCount, open);
        QCOMPARE(closedCount, closed);
    }

    void unitCircleLengthConverges()
    {
        // 2π − L ≤ 2π d²/24 on a 200² grid of [-2, 2]²: d = 0.028, so within 2.1e-4; and a finer
        // grid must do better, as d².
        const ExpressionSystem system = field("x^2 + y^2 - 1, 1");
        NullclineDef def = view(-2, 2, -2, 2);
        const double coarse = findNullclines(system, def)[0].branches.at(0).length();
        def.gridX = def.gridY = 800;
        const double fine = findNullclines(system, def)[0].branches.at(0).length();
        const double twoPi = 2 * std::numbers::pi;
        QVERIFY(twoPi - coarse > 0 && twoPi - coarse <= twoPi * 2 * 0.02 * 0.02 / 24);
        QVERIFY(twoPi - fine > 0 && twoPi - fine < (twoPi - coarse) / 8);
    }

    void vanDerPolHasThreeBranchesOfItsCubicNullcline()
    {
        // f_y = (1 − x²)y − x = 0: y = x/(1 − x²), one branch on each side of the asymptotes x = ±1
        // and one between them; f_x = y: the x axis, once.
        const ExpressionSystem system = field("y, (1 - x^2)*y - x");
        const NullclineDef def = view(-4, 4, -4, 4);
        const auto n = findNullclines(system, def);
        QCOMPARE(n[0].branches.size(), std::size_t(1));
        QCOMPARE(n[0].branches[0].length(), 8.0);
        QCOMPARE(n[1].branches.size(), std::size_t(3));
        std::vector<double> middles;
        for (const Polyline &b : n[1].branches) {
            QVERIFY(!b.closed);
            double xs = 0;
            for (const auto &p : b.points)
                xs += p[0];
            middles.push_back(xs / double(b.points.size()));
        }
        std::sort(middles.begin(), middles.end());
        QVERIFY(middles[0] < -1 && std::abs(middles[1]) < 1 && middles[2] > 1);
    }

    void crossingBranchesGoStraightThrough_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<QList<double>>("box");       // xMin, xMax, yMin, yMax
        QTest::addColumn<QList<double>>("lengths");   // of the curves, ascending, from theory
        QTest::addColumn<QList<double>>("curvatures"); // the largest of each, for the chord bound
        QTest::addColumn<int>("closed");
        const QList<double> wide{-4, 4, -4, 4};
        // The lines x = 0 and y = 0.3: x = 0 runs along a column of nodes of the ±4 view's grid
        // (f = 0 there), so no cell is a saddle and the tracer had them turn into each other:
        // lengths 7.68 and 8.28.
        QTest::newRow("x = 0 on the nodes crosses y = 0.3") << "x*(y - 0.3)" << wide << QList<double>{8, 8}
                                                             << QList<double>{0, 0} << 0;
        QTest::newRow("both axes, crossing on a node") << "x*y" << wide << QList<double>{8, 8} << QList<double>{0, 0} << 0;
        QTest::newRow("crossing inside a saddle cell") << "(x - 0.1)*(y - 0.3)" << wide << QList<double>{8, 8}
                                                       << QList<double>{0, 0} << 0;
        QTest::newRow("both axes of an off-centre view")
            << "x*y" << QList<double>{-1.013, 1, -1.007, 1} << QList<double>{2.007, 2.013} << QList<double>{0, 0} << 0;
        // y = 0.3x + 0.1 and y = −0.2x + 0.05 at 28° to each other, across the view's width 8.
        QTest::newRow("two slanted lines") << "(y - 0.3*x - 0.1)*(y + 0.2*x - 0.05)" << wide
                                           << QList<double>{8 * std::sqrt(1.04), 8 * std::sqrt(1.09)}
                                           << QList<double>{0, 0} << 0;
        // Lotka–Volterra's prey nullclines over the whole plane: x = 0 and y = α/β = 1/2.
        QTest::newRow("Lotka–Volterra, f_x") << "x*(2/3 - 4/3*y)" << wide << QList<double>{8, 8} << QList<double>{0, 0} << 0;
        // The circle r = 2 (length 4π, κ = 1/2) cut twice by the line y = 1/2.
        QTest::newRow("a circle crossing a line") << "(x^2 + y^2 - 4)*(y - 0.5)" << wide
                                                  << QList<double>{8, 4 * std::numbers::pi} << QList<double>{0, 0.5} << 1;
        // y = x² for |x| ≤ 2, ∫√(1 + 4x²) dx = 2√17 + asinh(4)/2 (κ ≤ 2), and y = −x across the view
        // (8√2): they cross at (0, 0) and, at 18°, at (−1, 1).
        QTest::newRow("a parabola crossing a line twice")
            << "(y - x^2)*(y + x)" << wide << QList<double>{2 * std::sqrt(17.0) + std::asinh(4.0) / 2, 8 * std::sqrt(2.0)}
            << QList<double>{2, 0} << 0;
        // The lemniscate (x² + y²)² = a²(x² − y²), a = 2: one closed curve through its own crossing,
        // length 4a ∫₀¹ dt/√(1 − t⁴) = 4a · 1.3110287771461 (κ ≤ 3/a).
        QTest::newRow("a lemniscate crosses itself") << "(x^2 + y^2)^2 - 4*(x^2 - y^2)" << wide
                                                     << QList<double>{8 * 1.3110287771461} << QList<double>{1.5} << 1;
    }

    void crossingBranchesGoStraightThrough()
    {
        QFETCH(QString, rhs);
        QFETCH(QList<double>, box);
        QFETCH(QList<double>, lengths);
        QFETCH(QList<double>, curvatures);
        QFETCH(int, closed);
        const ExpressionSystem system = field(rhs + ", 1");
        const NullclineDef def = view(box[0], box[1], box[2], box[3]);
        const Nullcline n = findNullclines(system, def)[0];
        QCOMPARE(n.branches.size(), std::size_t(lengths.size()));
        std::vector<const Polyline *> sorted;
        for (const Polyline &b : n.branches)
            sorted.push_back(&b);
        std::sort(sorted.begin(), sorted.end(), [](const Polyline *a, const Polyline *b) { return a->length() < b->length(); });
        int closedCount = 0;
        for (std::size_t k = 0; k < sorted.size(); ++k) {
            const Polyline &b = *sorted[k];
            closedCount += b.closed;
            const double length = lengths[qsizetype(k)];
            const double deficit = length - b.length();
            const double bound = chordDeficit(length, curvatures[qsizetype(k)], def) + 1e-9;
            QVERIFY2(deficit >= -1e-9 && deficit <= bound,
                     qPrintable(QStringLiteral("length %1, theory %2, bound %3").arg(b.length(), 0, 'g', 12)
                                    .arg(length, 0, 'g', 12).arg(bound)));
            // Every point is a root, the crossings through which the branches are joined too.
            for (const auto &p : b.points) {
                Vector x(2), f(2);
                x << p[0], p[1];
                system.evaluate(0, x, f);
                QVERIFY2(std::abs(f[0]) < 1e-12, qPrintable(QString::number(f[0])));
            }
        }
        QCOMPARE(closedCount, closed);
    }

    void branchesThatOnlyComeCloseAreNotJoined_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<int>("branches");
        // xy = 0.05: two hyperbola branches 2√0.1 ≈ 0.63 apart at their vertices (f's saddle at
        // the origin has f = −0.05, far from 0); (x² − 1)(y² − 1) = 0.01: the four lines x, y = ±1
        // pulled apart at their crossings (saddles of f = −0.01, the branches 0.14 apart there),
        // a closed loop round the centre and an arc in each corner.
        QTest::newRow("hyperbola") << "x*y - 0.05" << 2;
        QTest::newRow("four lines pulled apart") << "(x^2 - 1)*(y^2 - 1) - 0.01" << 5;
    }

    void branchesThatOnlyComeCloseAreNotJoined()
    {
        QFETCH(QString, rhs);
        QFETCH(int, branches);
        const ExpressionSystem system = field(rhs + ", 1");
        const Nullcline n = findNullclines(system, view(-4, 4, -4, 4))[0];
        QCOMPARE(int(n.branches.size()), branches);
        for (const Polyline &b : n.branches)
            for (const auto &p : b.points) {
                Vector x(2), f(2);
                x << p[0], p[1];
                system.evaluate(0, x, f);
                QVERIFY2(std::abs(f[0]) < 1e-12, qPrintable(QString::number(f[0])));
            }
    }

    void nullclinesOnTheViewsBorder()
    {
        // Lotka–Volterra seen from the origin: f_x = x(α − βy) vanishes on x = 0, the view's left
        // border, and on y = α/β; f_y = y(δx − γ) on y = 0, its bottom border, and on x = γ/δ.
        // Each pair crosses on the border, and each line goes straight through: 2.5 and 3.5.
        const ExpressionSystem system = field("x*(2/3 - 4/3*y), y*(x - 1)");
        const NullclineDef def = view(0, 3.5, 0, 2.5);
        const auto n = findNullclines(system, def);
        for (const Nullcline &c : n) {
            bool onBorder = false;
            QCOMPARE(c.branches.size(), std::size_t(2));
            std::vector<double> lengths;
            for (const Polyline &b : c.branches) {
                lengths.push_back(b.length());
                for (const auto &p : b.points) {
                    QVERIFY(p[0] >= 0 && p[0] <= 3.5 && p[1] >= 0 && p[1] <= 2.5);
                    onBorder = onBorder || (c.component == 0 ? p[0] < 1e-12 && p[1] > 2 : p[1] < 1e-12 && p[0] < 0.5);
                }
            }
            std::sort(lengths.begin(), lengths.end());
            QVERIFY2(std::abs(lengths[0] - 2.5) < 1e-9 && std::abs(lengths[1] - 3.5) < 1e-9,
                     qPrintable(QStringLiteral("%1, %2").arg(lengths[0], 0, 'g', 12).arg(lengths[1], 0, 'g', 12)));
            QVERIFY(onBorder);
        }
    }

    void heldComponentsOfAHigherDimensionalField()
    {
        // f_x = x² + y² − z² in the (x, y) plane at z = 0.5: a circle of radius 0.5.
        ExpressionDef def;
        def.variables = {"x", "y", "z"};
        def.rhs = {"x^2 + y^2 - z^2", "1", "0"};
        const ExpressionSystem system(def);
        NullclineDef nd = view(-1, 1, -1, 1);
        nd.held = Vector::Zero(3);
        nd.held[2] = 0.5;
        const auto n = findNullclines(system, nd);
        QCOMPARE(n[0].branches.size(), std::size_t(1));
        QVERIFY(n[0].branches[0].closed);
        QVERIFY(std::abs(n[0].branches[0].length() - std::numbers::pi) < chordDeficit(std::numbers::pi, 2, nd));
    }

    void aJumpIsNotARoot()
    {
        // ±(1 + y²) changes sign across x = 0.1234 without vanishing anywhere: no nullcline, one
        // refused crossing per row of nodes; the root of f_y = x − 0.1234 on the same line is kept.
        const ExpressionSystem system = field("(x > 0.1234 ? 1 : -1)*(1 + y^2), x - 0.1234");
        const NullclineDef def = view(-1, 1, -1, 1);
        const auto n = findNullclines(system, def);
        QVERIFY(n[0].branches.empty());
        QCOMPARE(n[0].jumps, def.gridY + 1); // one per row of nodes in the view
        QCOMPARE(n[1].branches.size(), std::size_t(1));
        QCOMPARE(n[1].branches[0].length(), 2.0);
    }

    void contourOfAPlainFunction()
    {
        // traceZeroContour on its own, as a stability region would use it: |z| − 1 on [-2, 2]²
        // gives the unit circle, a step in x gives its jumps' places and no branch.
        ContourGrid grid;
        grid.xMin = grid.yMin = -2;
        grid.xMax = grid.yMax = 2;
        grid.cellsX = grid.cellsY = 100;
        auto sample = [&](const std::function<double(double, double)> &f) {
            std::vector<double> v;
            for (int j = 0; j <= grid.cellsY; ++j)
                for (int i = 0; i <= grid.cellsX; ++i)
                    v.push_back(f(grid.xMin + i * 0.04, grid.yMin + j * 0.04));
            return v;
        };
        const auto circle = [](double x, double y) { return std::hypot(x, y) - 1; };
        const Contour c = traceZeroContour(sample(circle), circle, grid);
        QCOMPARE(c.branches.size(), std::size_t(1));
        QVERIFY(c.branches[0].closed);
        const double deficit = 2 * std::numbers::pi - c.branches[0].length();
        QVERIFY(deficit > 0 && deficit < 2 * std::numbers::pi * 2 * 0.04 * 0.04 / 24);
        QVERIFY(c.jumps.empty());
        const auto step = [](double x, double) { return x > 0.1234 ? 1.0 : -1.0; };
        const Contour s = traceZeroContour(sample(step), step, grid);
        QVERIFY(s.branches.empty());
        QCOMPARE(s.jumps.size(), std::size_t(grid.cellsY + 1));
        for (const auto &p : s.jumps)
            QVERIFY(std::abs(p[0] - 0.1234) < 1e-12);
    }

    void badSettingsAreRefusedByName_data()
    {
        QTest::addColumn<int>("gridX");
        QTest::addColumn<double>("xMax");
        QTest::addColumn<int>("yIndex");
        QTest::addColumn<QString>("named");
        QTest::newRow("grid of one cell") << 1 << 1.0 << 1 << "gridX";
        QTest::newRow("grid too fine") << 100000 << 1.0 << 1 << "gridX";
        QTest::newRow("empty view") << 10 << -1.0 << 1 << "xMax";
        QTest::newRow("same component twice") << 10 << 1.0 << 0 << "yIndex";
        QTest::newRow("component out of range") << 10 << 1.0 << 2 << "yIndex";
    }

    void badSettingsAreRefusedByName()
    {
        QFETCH(int, gridX);
        QFETCH(double, xMax);
        QFETCH(int, yIndex);
        QFETCH(QString, named);
        const ExpressionSystem system = field("x, y");
        NullclineDef def = view(-1, xMax, -1, 1);
        def.gridX = gridX;
        def.yIndex = yIndex;
        try {
            findNullclines(system, def);
            QFAIL("accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(named), e.what());
        }
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestNullclines)
#include "test_nullclines.moc"
