// The drawn field: what a stroke does to the flow, on the grid and in the exact blend.
//
// Notation (drawn_field.h): r the radius, s = r/8 the grid spacing (for strokes spanning less than
// 511·s), g(d) = exp(−d²/r²) the weight of a segment at distance d, cut off beyond 3r.
//
// For one straight segment every tangent is the same t, so the blend is f = speed·t·g(d) (W ≤ 1)
// and, with |g'| ≤ √2·e^(−1/2)/r (at d = r/√2) and |g''| ≤ 2/r² (at d = 0):
//  * Lipschitz: between neighbouring nodes the blend changes by at most speed·(√2e^(−1/2)/r·s + e^(−9))
//    (the e^(−9) is the cut-off step at 3r), so inside a cell |∂f/∂x|, |∂f/∂y| ≤
//    G = speed·(√2e^(−1/2) + 8e^(−9))/r, and |f(p) − f(q)| ≤ G·(|Δx| + |Δy|) ≤ √2·G·|p − q|.
//  * Interpolation: bilinear error ≤ s²/8·(‖f_xx‖ + ‖f_yy‖) ≤ s²/8·4/r²·speed = speed/128, plus the
//    cut-off step e^(−9)·speed where a cell straddles 3r.

#include "fieldlab/drawn_field.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

Q_DECLARE_METATYPE(fieldlab::DrawnFieldDef)

namespace fieldlab {

namespace {

using Point = DrawnFieldDef::Point;

DrawnFieldDef straight(double radius, double speed, std::vector<Point> stroke = {{-2, 0}, {2, 0}})
{
    DrawnFieldDef def;
    def.strokes = {std::move(stroke)};
    def.radius = radius;
    def.speed = speed;
    return def;
}

/// An arc of radius R around the origin from angle a0 to a1, n points.
std::vector<Point> arc(double R, double a0, double a1, int n)
{
    std::vector<Point> points;
    for (int i = 0; i < n; ++i) {
        const double a = a0 + (a1 - a0) * i / (n - 1);
        points.push_back({R * std::cos(a), R * std::sin(a)});
    }
    return points;
}

struct F {
    double x, y;
};

F field(const DrawnField &f, double px, double py)
{
    Vector x(2), dxdt(2);
    x << px, py;
    f.evaluate(0, x, dxdt);
    return {dxdt[0], dxdt[1]};
}

F exactBlend(const DrawnField &f, double px, double py)
{
    F b{};
    f.blend(px, py, b.x, b.y);
    return b;
}

double distanceToSegment(Point a, Point b, double px, double py)
{
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double l2 = dx * dx + dy * dy;
    const double u = l2 > 0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(a[0] + u * dx - px, a[1] + u * dy - py);
}

double distanceToStrokes(const DrawnFieldDef &def, double px, double py)
{
    double d = std::numeric_limits<double>::infinity();
    for (const auto &stroke : def.strokes)
        for (std::size_t i = 0; i + 1 < stroke.size(); ++i)
            d = std::min(d, distanceToSegment(stroke[i], stroke[i + 1], px, py));
    return d;
}

/// The per-axis bound G on the interpolant's slopes for one straight segment (see the top).
double slopeBound(double radius, double speed)
{
    return std::abs(speed) * (std::sqrt(2.0) * std::exp(-0.5) + 8 * std::exp(-9.0)) / radius;
}

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

/// Walks from (x0, y0) in steps (dx, dy), n steps, and returns the largest ratio
/// |Δf_c| / (G·(|dx| + |dy|)) over consecutive samples and both components.
struct Walk {
    double worst = 0, atX = 0, atY = 0;
    long pairs = 0;
};

void walk(const DrawnField &f, double G, double x0, double y0, double dx, double dy, long n, Walk &w)
{
    F previous = field(f, x0, y0);
    const double allowed = G * (std::abs(dx) + std::abs(dy));
    for (long k = 1; k <= n; ++k) {
        const double px = x0 + k * dx, py = y0 + k * dy;
        const F now = field(f, px, py);
        const double jump = std::max(std::abs(now.x - previous.x), std::abs(now.y - previous.y));
        // 1e-15: rounding of the interpolation, far below any bound here.
        const double ratio = jump <= 1e-15 ? 0.0 : jump / allowed;
        if (ratio > w.worst) {
            w.worst = ratio;
            w.atX = px;
            w.atY = py;
        }
        ++w.pairs;
        previous = now;
    }
}

} // namespace

class TestDrawnField : public QObject {
    Q_OBJECT

private slots:
    void straightStrokeCarriesTheFlowAlongIt_data()
    {
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("speed");
        QTest::newRow("r = 0.5, speed 1") << 0.5 << 1.0;
        QTest::newRow("r = 1, speed 2.5") << 1.0 << 2.5;
        QTest::newRow("r = 2, speed 0.3") << 2.0 << 0.3;
        QTest::newRow("r = 0.6, speed 1 (spacing not a power of 2)") << 0.6 << 1.0;
        QTest::newRow("r = 0.25, speed -1 (flow against the stroke)") << 0.25 << -1.0;
    }

    /// On the stroke near its middle: parallel to it, of magnitude speed (within 1 %).
    void straightStrokeCarriesTheFlowAlongIt()
    {
        QFETCH(double, radius);
        QFETCH(double, speed);
        const DrawnField f(straight(radius, speed));
        double worstAngle = 0, worstMagnitude = 0;
        for (int i = 0; i <= 200; ++i) {
            const double x = -0.5 + i * 0.005;
            const F v = field(f, x, 0.0);
            const double along = speed > 0 ? v.x : -v.x; // the stroke's direction times sign(speed)
            const double angle = std::atan2(std::abs(v.y), along);
            const double magnitude = std::hypot(v.x, v.y);
            worstAngle = std::max(worstAngle, angle);
            worstMagnitude = std::max(worstMagnitude, std::abs(magnitude - std::abs(speed)) / std::abs(speed));
            QVERIFY2(angle < 1e-6, qPrintable(QStringLiteral("at x = %1: f = (%2, %3), angle %4 rad")
                                                  .arg(x).arg(v.x, 0, 'g', 17).arg(v.y, 0, 'g', 17).arg(angle)));
            QVERIFY2(std::abs(magnitude - std::abs(speed)) <= 0.01 * std::abs(speed),
                     qPrintable(QStringLiteral("at x = %1: |f| = %2, speed %3").arg(x).arg(magnitude, 0, 'g', 17).arg(speed)));
        }
        qInfo("worst angle %.3g rad, worst |f|/speed - 1 = %.3g", worstAngle, worstMagnitude);
    }

    /// A diagonal stroke: parallel exactly (one segment, one tangent); the grid nodes do not lie
    /// on it, so the magnitude is at least speed·g(cell diagonal) = speed·exp(−2/64).
    void diagonalStrokeIsParallelToo()
    {
        const double r = 0.5, speed = 1.5;
        const DrawnField f(straight(r, speed, {{-1.5, -1.0}, {1.5, 1.25}}));
        const double tx = 3.0 / 3.75, ty = 2.25 / 3.75; // the unit tangent (3, 2.25)/3.75
        for (int i = 0; i <= 100; ++i) {
            const double u = 0.3 + 0.004 * i; // the middle 40 %
            const double x = -1.5 + 3.0 * u, y = -1.0 + 2.25 * u;
            const F v = field(f, x, y);
            const double angle = std::atan2(std::abs(v.x * ty - v.y * tx), v.x * tx + v.y * ty);
            const double magnitude = std::hypot(v.x, v.y);
            QVERIFY2(angle < 1e-6, qPrintable(QStringLiteral("at (%1, %2): angle %3 rad").arg(x).arg(y).arg(angle)));
            QVERIFY2(magnitude <= speed * (1 + 1e-12) && magnitude >= speed * std::exp(-2.0 / 64),
                     qPrintable(QStringLiteral("at (%1, %2): |f| = %3").arg(x).arg(y).arg(magnitude, 0, 'g', 17)));
        }
    }

    void continuousEverywhere_data()
    {
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("speed");
        QTest::newRow("r = 0.5") << 0.5 << 1.0;
        QTest::newRow("r = 1") << 1.0 << 1.0;
        QTest::newRow("r = 2") << 2.0 << 1.0;
        QTest::newRow("r = 0.3, speed 4") << 0.3 << 4.0;
    }

    /// Pairs 1e-4 apart on horizontal, vertical and diagonal lines across a box reaching r beyond
    /// the 3r cut-off: |Δf| ≤ G·(|Δx| + |Δy|), G from the spacing r/8 and the Gaussian (see the top).
    void continuousEverywhere()
    {
        QFETCH(double, radius);
        QFETCH(double, speed);
        const DrawnField f(straight(radius, speed));
        const double G = slopeBound(radius, speed);
        const double x0 = -2 - 4 * radius, x1 = 2 + 4 * radius, y0 = -4 * radius, y1 = 4 * radius;
        const double step = 1e-4;
        Walk w;
        const int lines = 16;
        for (int k = 0; k < lines; ++k) {
            const double fy = y0 + (k + 0.371) * (y1 - y0) / lines; // not on a grid row
            walk(f, G, x0, fy, step, 0, long((x1 - x0) / step), w);
            const double fx = x0 + (k + 0.629) * (x1 - x0) / lines;
            walk(f, G, fx, y0, 0, step, long((y1 - y0) / step), w);
        }
        // Diagonals through the stroke and out across the corners of the grid.
        const double d = step / std::sqrt(2.0);
        for (int k = 0; k < 6; ++k)
            walk(f, G, x0 + k * (x1 - x0) / 6, y0, d, d, long((y1 - y0) / d), w);
        // The edge where the field fades to nothing, in steps of 1e-7, across the bottom edge
        // and the right-hand end.
        const double s = radius / 8;
        walk(f, G, 0.1234, -3 * radius - 2 * s, 0, 1e-7, long(3 * s / 1e-7), w);
        walk(f, G, 2 + 3 * radius - s, 0.0, 1e-7, 0, long(3 * s / 1e-7), w);
        qInfo("%ld pairs, worst |Δf| / (G·|Δ|₁) = %.4f at (%.7f, %.7f), G = %.4f", w.pairs, w.worst, w.atX, w.atY, G);
        QVERIFY2(w.worst <= 1.0 + 1e-9,
                 qPrintable(QStringLiteral("|Δf| = %1 × G·|Δ|₁ at (%2, %3), G = %4: not continuous")
                                .arg(w.worst).arg(w.atX, 0, 'f', 7).arg(w.atY, 0, 'f', 7).arg(G)));
        QVERIFY2(w.worst > 0.3, qPrintable(QStringLiteral("worst ratio %1: the walk never crossed the stroke's slope")
                                               .arg(w.worst)));
    }

    /// Beyond 3r of every stroke the blend is exactly 0; the grid, which interpolates between
    /// nodes, is exactly 0 beyond 3r plus one cell diagonal (s·√2).
    void zeroFarFromEveryStroke()
    {
        DrawnFieldDef def = straight(0.5, 1.0);
        def.strokes.push_back(arc(1.5, 0.3, 2.5, 15));
        const DrawnField f(def);
        const double r = def.radius, s = r / 8;
        int blendZeros = 0, gridZeros = 0;
        for (int i = 0; i <= 300; ++i)
            for (int j = 0; j <= 300; ++j) {
                const double px = -6 + 12 * (i + 0.1) / 300, py = -6 + 12 * (j + 0.3) / 300;
                const double d = distanceToStrokes(def, px, py);
                const F b = exactBlend(f, px, py);
                const F g = field(f, px, py);
                if (d > 3 * r * (1 + 1e-12)) {
                    QVERIFY2(b.x == 0 && b.y == 0, qPrintable(QStringLiteral("blend (%1, %2) at distance %3")
                                                                  .arg(b.x).arg(b.y).arg(d)));
                    ++blendZeros;
                }
                if (d > 3 * r + std::sqrt(2.0) * s) {
                    QVERIFY2(g.x == 0 && g.y == 0, qPrintable(QStringLiteral("grid (%1, %2) at (%3, %4), distance %5 = 3r + %6")
                                                                  .arg(g.x).arg(g.y).arg(px).arg(py).arg(d).arg(d - 3 * r)));
                    ++gridZeros;
                }
            }
        QVERIFY2(blendZeros > 10000 && gridZeros > 10000, qPrintable(QStringLiteral("%1, %2").arg(blendZeros).arg(gridZeros)));
        for (const auto &p : {F{1e6, 0}, F{-1e300, 1e300}, F{std::numeric_limits<double>::infinity(), 0},
                              F{std::nan(""), 0}, F{0, std::nan("")}}) {
            const F g = field(f, p.x, p.y);
            QVERIFY2(g.x == 0 && g.y == 0, qPrintable(QStringLiteral("(%1, %2) at (%3, %4)").arg(g.x).arg(g.y).arg(p.x).arg(p.y)));
            Matrix J(2, 2);
            Vector x(2);
            x << p.x, p.y;
            f.jacobian(0, x, J);
            QVERIFY2(J.isZero(0), qPrintable(QStringLiteral("J ≠ 0 at (%1, %2)").arg(p.x).arg(p.y)));
        }
        // No strokes, or strokes without length: no flow anywhere.
        DrawnFieldDef none;
        none.strokes = {{}, {{1, 1}}, {{2, 2}, {2, 2}}};
        const DrawnField empty(none);
        for (const auto &p : {F{0, 0}, F{1, 1}, F{2, 2}}) {
            const F g = field(empty, p.x, p.y);
            QVERIFY2(g.x == 0 && g.y == 0, qPrintable(QStringLiteral("(%1, %2)").arg(g.x).arg(g.y)));
        }
    }

    /// Two builds from the same strokes, and a clone, give bit-identical samples and Jacobians.
    void deterministic()
    {
        DrawnFieldDef def = straight(0.6, 1.3);
        def.strokes.push_back(arc(1.5, 0.0, 6.0, 40));
        def.strokes.push_back(arc(0.7, 3.0, -1.0, 9));
        const DrawnField a(def);
        const DrawnField other(straight(0.2, 9.0)); // unrelated work in between
        const DrawnField b(def);
        const std::unique_ptr<System> c = a.clone();
        Vector x(2), fa(2), fb(2), fc(2);
        Matrix Ja(2, 2), Jb(2, 2), Jc(2, 2);
        long nonzero = 0;
        for (int i = 0; i < 200; ++i)
            for (int j = 0; j < 200; ++j) {
                x << -4 + 8 * (i + 0.17) / 200, -4 + 8 * (j + 0.61) / 200;
                a.evaluate(0, x, fa);
                b.evaluate(0, x, fb);
                c->evaluate(0, x, fc);
                a.jacobian(0, x, Ja);
                b.jacobian(0, x, Jb);
                c->jacobian(0, x, Jc);
                for (int k = 0; k < 2; ++k) {
                    QVERIFY2(bits(fa[k]) == bits(fb[k]) && bits(fa[k]) == bits(fc[k]),
                             qPrintable(QStringLiteral("f[%1] at (%2, %3): %4, %5, %6").arg(k).arg(x[0]).arg(x[1])
                                            .arg(fa[k], 0, 'g', 17).arg(fb[k], 0, 'g', 17).arg(fc[k], 0, 'g', 17)));
                    for (int l = 0; l < 2; ++l)
                        QVERIFY2(bits(Ja(k, l)) == bits(Jb(k, l)) && bits(Ja(k, l)) == bits(Jc(k, l)),
                                 qPrintable(QStringLiteral("J(%1, %2) at (%3, %4)").arg(k).arg(l).arg(x[0]).arg(x[1])));
                }
                nonzero += fa[0] != 0 || fa[1] != 0;
            }
        QVERIFY2(nonzero > 1000, qPrintable(QStringLiteral("only %1 samples with flow").arg(nonzero)));
    }

    void gridMatchesTheBlend_data()
    {
        QTest::addColumn<DrawnFieldDef>("def");
        QTest::newRow("r = 0.5, speed 1") << straight(0.5, 1.0);
        QTest::newRow("r = 1, speed 2") << straight(1.0, 2.0);
        QTest::newRow("r = 0.3, speed -0.7") << straight(0.3, -0.7);
        QTest::newRow("r = 0.5, diagonal") << straight(0.5, 1.0, {{-1.5, -1.0}, {1.5, 1.25}});
    }

    /// The grid is the bilinear interpolant of the blend at the nodes: off the nodes it differs
    /// by at most speed·(1/128 + e^(−9)) (see the top), and by much less than that at the nodes.
    void gridMatchesTheBlend()
    {
        QFETCH(DrawnFieldDef, def);
        const DrawnField f(def);
        const double r = def.radius, tolerance = std::abs(def.speed) * (1.0 / 128 + std::exp(-9.0));
        double worst = 0, wx = 0, wy = 0;
        for (int i = 0; i <= 400; ++i)
            for (int j = 0; j <= 400; ++j) {
                const double px = -2 - 4 * r + (4 + 8 * r) * (i + 0.237) / 400;
                const double py = -2 - 4 * r + (4 + 8 * r) * (j + 0.519) / 400;
                const F g = field(f, px, py), b = exactBlend(f, px, py);
                const double e = std::max(std::abs(g.x - b.x), std::abs(g.y - b.y));
                if (e > worst) {
                    worst = e;
                    wx = px;
                    wy = py;
                }
            }
        qInfo("worst |grid − blend| = %.3e at (%.4f, %.4f), tolerance %.3e", worst, wx, wy, tolerance);
        QVERIFY2(worst <= tolerance, qPrintable(QStringLiteral("|grid − blend| = %1 at (%2, %3) > %4")
                                                    .arg(worst).arg(wx).arg(wy).arg(tolerance)));
        QVERIFY2(worst > tolerance / 20, qPrintable(QStringLiteral("worst %1: the sample missed the curvature").arg(worst)));
    }

    /// A second stroke changes the field near it, and nothing (bit for bit) farther than 3r plus a
    /// cell diagonal from it. It is placed up and to the right so that the grid keeps its origin.
    void addingAStrokeChangesTheFieldOnlyNearIt()
    {
        const DrawnFieldDef one = straight(0.5, 1.0);
        DrawnFieldDef two = one;
        const std::vector<Point> added = {{3.0, 3.0}, {4.0, 3.5}};
        two.strokes.push_back(added);
        const DrawnField a(one), b(two);
        const double r = 0.5, s = r / 8;

        const F before = field(a, 3.5, 3.25), after = field(b, 3.5, 3.25);
        QVERIFY2(before.x == 0 && before.y == 0, qPrintable(QStringLiteral("(%1, %2)").arg(before.x).arg(before.y)));
        const double tx = 1 / std::hypot(1.0, 0.5), ty = 0.5 / std::hypot(1.0, 0.5);
        QVERIFY2(std::abs(after.x * ty - after.y * tx) < 1e-9 && after.x * tx + after.y * ty > 0.95,
                 qPrintable(QStringLiteral("on the new stroke: (%1, %2)").arg(after.x).arg(after.y)));

        int near = 0, far = 0;
        for (int i = 0; i <= 250; ++i)
            for (int j = 0; j <= 250; ++j) {
                const double px = -4 + 10 * (i + 0.33) / 250, py = -2 + 8 * (j + 0.77) / 250;
                const double d = distanceToSegment(added[0], added[1], px, py);
                const F ga = field(a, px, py), gb = field(b, px, py);
                const F ba = exactBlend(a, px, py), bb = exactBlend(b, px, py);
                if (d > 3 * r + std::sqrt(2.0) * s) {
                    QVERIFY2(bits(ga.x) == bits(gb.x) && bits(ga.y) == bits(gb.y),
                             qPrintable(QStringLiteral("grid at (%1, %2), %3 from the new stroke: (%4, %5) became (%6, %7)")
                                            .arg(px).arg(py).arg(d).arg(ga.x, 0, 'g', 17).arg(ga.y, 0, 'g', 17)
                                            .arg(gb.x, 0, 'g', 17).arg(gb.y, 0, 'g', 17)));
                    QVERIFY2(bits(ba.x) == bits(bb.x) && bits(ba.y) == bits(bb.y),
                             qPrintable(QStringLiteral("blend at (%1, %2) changed").arg(px).arg(py)));
                    ++far;
                } else if (d < r) {
                    QVERIFY2(std::hypot(gb.x - ga.x, gb.y - ga.y) > 0.1,
                             qPrintable(QStringLiteral("at (%1, %2), %3 from the new stroke: (%4, %5) stayed (%6, %7)")
                                            .arg(px).arg(py).arg(d).arg(ga.x).arg(ga.y).arg(gb.x).arg(gb.y)));
                    ++near;
                }
            }
        QVERIFY2(near > 100 && far > 10000, qPrintable(QStringLiteral("near %1, far %2").arg(near).arg(far)));
    }

    void jacobianMatchesFiniteDifferences_data()
    {
        QTest::addColumn<DrawnFieldDef>("def");
        QTest::newRow("straight, r = 0.5") << straight(0.5, 1.0);
        DrawnFieldDef curved = straight(0.4, 2.0, arc(1.2, -0.5, 4.0, 30));
        curved.strokes.push_back({{-2, -2}, {0.5, -1.0}, {2, -2.2}});
        QTest::newRow("arc and a bent line, r = 0.4") << curved;
    }

    /// Inside a cell the interpolant is bilinear, so a central difference with both points in the
    /// cell is exact up to rounding: |J − J_fd| ≤ 1e-6·(1 + |J|).
    void jacobianMatchesFiniteDifferences()
    {
        QFETCH(DrawnFieldDef, def);
        const DrawnField f(def);
        const double r = def.radius, s = r / 8, reach = 3 * r;
        // The grid's nodes lie at (min x − 3r + i·s, min y − 3r + j·s) (its lattice, whatever its extent).
        double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
        for (const auto &stroke : def.strokes)
            for (const Point &p : stroke) {
                minX = std::min(minX, p[0]);
                minY = std::min(minY, p[1]);
                maxX = std::max(maxX, p[0]);
                maxY = std::max(maxY, p[1]);
            }
        const double ox = minX - reach, oy = minY - reach;
        const int ni = int((maxX - minX + 2 * reach) / s), nj = int((maxY - minY + 2 * reach) / s);
        QVERIFY2(std::max(maxX - minX, maxY - minY) + 2 * reach < 511 * s, "the strokes are too large for spacing r/8");
        const double delta = 1e-5 * s;
        double worst = 0;
        int nontrivial = 0;
        Vector x(2), fp(2), fm(2);
        Matrix J(2, 2);
        for (int i = 0; i < ni; i += 3)
            for (int j = 0; j < nj; j += 3)
                for (const double a : {0.21, 0.5, 0.83}) {
                    const double b = 1 - a;
                    x << ox + (i + a) * s, oy + (j + b) * s;
                    f.jacobian(0, x, J);
                    for (int c = 0; c < 2; ++c) {
                        Vector xp = x, xm = x;
                        xp[c] += delta;
                        xm[c] -= delta;
                        f.evaluate(0, xp, fp);
                        f.evaluate(0, xm, fm);
                        for (int k = 0; k < 2; ++k) {
                            const double fd = (fp[k] - fm[k]) / (2 * delta);
                            const double e = std::abs(J(k, c) - fd) / (1 + std::abs(J(k, c)));
                            worst = std::max(worst, e);
                            QVERIFY2(e <= 1e-6, qPrintable(QStringLiteral("∂f%1/∂x%2 at (%3, %4): J = %5, FD = %6")
                                                               .arg(k).arg(c).arg(x[0], 0, 'f', 6).arg(x[1], 0, 'f', 6)
                                                               .arg(J(k, c), 0, 'g', 12).arg(fd, 0, 'g', 12)));
                            nontrivial += std::abs(J(k, c)) > 0.1;
                        }
                    }
                }
        qInfo("worst relative |J − J_fd| = %.3e over %d sizeable entries", worst, nontrivial);
        QVERIFY2(nontrivial > 100, qPrintable(QStringLiteral("only %1 sizeable Jacobian entries").arg(nontrivial)));
    }

    /// Strokes a file may legally hold (finite numbers) but far apart or at extreme radii: the
    /// field builds and every sample is finite, or it is refused with std::invalid_argument (what
    /// buildSystem promises); never another exception, never NaN.
    void extremeStrokesAreFiniteOrRefused_data()
    {
        QTest::addColumn<DrawnFieldDef>("def");
        DrawnFieldDef apart;
        apart.strokes = {{{-1e308, 0}, {-1e308, 1}}, {{1e308, 0}, {1e308, 1}}};
        QTest::newRow("strokes at ±1e308") << apart;
        QTest::newRow("radius 1e200") << straight(1e200, 1.0);
        QTest::newRow("radius 1e-300") << straight(1e-300, 1.0);
        QTest::newRow("radius 5e-324") << straight(5e-324, 1.0);
        QTest::newRow("a stroke spanning 2e300") << straight(0.5, 1.0, {{-1e300, 0}, {0, 0}, {1e300, 0}});
        QTest::newRow("strokes at 1e300") << straight(0.5, 1.0, {{1e300, 0}, {1e300, 1}});
        QTest::newRow("speed 1e300") << straight(0.5, 1e300);
    }

    void extremeStrokesAreFiniteOrRefused()
    {
        QFETCH(DrawnFieldDef, def);
        try {
            const DrawnField f(def);
            for (const F p : {F{0, 0}, F{0.5, 0.5}, F{-1e308, 0.5}, F{1e308, 0.5}, F{1e200, 1e200}, F{-3, 1e-300},
                              F{1e300, 0.5}}) {
                const F g = field(f, p.x, p.y), b = exactBlend(f, p.x, p.y);
                QVERIFY2(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(b.x) && std::isfinite(b.y),
                         qPrintable(QStringLiteral("at (%1, %2): grid (%3, %4), blend (%5, %6)")
                                        .arg(p.x).arg(p.y).arg(g.x).arg(g.y).arg(b.x).arg(b.y)));
            }
        } catch (const std::invalid_argument &e) {
            qInfo("refused: %s", e.what());
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("not std::invalid_argument but %1: %2").arg(typeid(e).name(), e.what())));
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestDrawnField)
#include "test_drawn_field.moc"
