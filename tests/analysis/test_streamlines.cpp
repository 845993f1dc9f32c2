// Streamlines: tangent to the field, by arc length in the picture's units, ending where the field
// vanishes, turns non-finite or leaves the box. Checked against the circle of the rotation field
// and straight lines whose points are known in closed form.

#include "fieldlab/streamlines.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>

namespace fieldlab {

namespace {

/// f(t, x) given as a function of the plane's two components.
class PlaneField final : public System {
public:
    using F = std::function<void(double t, double x, double y, double &fx, double &fy)>;
    explicit PlaneField(F f) : m_f(std::move(f)) {}
    int dimension() const override { return 2; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_f(t, x[0], x[1], dxdt[0], dxdt[1]); }
    std::unique_ptr<System> clone() const override { return std::make_unique<PlaneField>(m_f); }

private:
    F m_f;
};

Vector at(double x, double y)
{
    Vector v(2);
    v << x, y;
    return v;
}

StreamlineDef wideOpen(double step, int maxSteps)
{
    StreamlineDef def;
    def.step = step;
    def.maxSteps = maxSteps;
    def.xRange = {-1e3, 1e3};
    def.yRange = {-1e3, 1e3};
    return def;
}

const PlaneField rotation([](double, double x, double y, double &fx, double &fy) {
    fx = -y;
    fy = x;
});

} // namespace

class TestStreamlines : public QObject {
    Q_OBJECT

private slots:
    /// The rotation field's streamline from (r, 0) is the circle of radius r, traversed
    /// counter-clockwise forward and clockwise backward, ds apart along it, within rk4's error.
    void circleOfTheRotationField_data()
    {
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("direction");
        QTest::newRow("r = 1 forward") << 1.0 << 1.0;
        QTest::newRow("r = 1 backward") << 1.0 << -1.0;
        QTest::newRow("r = 40 forward") << 40.0 << 1.0;
    }
    void circleOfTheRotationField()
    {
        QFETCH(double, radius);
        QFETCH(double, direction);
        const double ds = 0.05 * radius;
        const auto line = traceStreamline(rotation, at(radius, 0), direction, wideOpen(ds, 120));
        QCOMPARE(line.size(), std::size_t(121));
        for (std::size_t i = 0; i < line.size(); ++i) {
            // rk4 spirals inward, by less than the linear rotation's θ⁶/144 per step (θ = ds/r).
            const double drift = (std::hypot(line[i][0], line[i][1]) - radius) / radius;
            QVERIFY2(drift <= 1e-15 && drift >= -double(i) * std::pow(ds / radius, 6) / 144 - 1e-15,
                     qPrintable(QString("point %1: relative radius error %2").arg(i).arg(drift)));
            // The polar angle advances by θ = ds / r per step, less rk4's phase error, which on
            // the unit-speed field stays below the θ⁵/120 per step of the linear rotation.
            const double theta = ds / radius;
            const double angle = std::atan2(direction * line[i][1], line[i][0]);
            const double lag = std::remainder(double(i) * theta - angle, 2 * std::numbers::pi);
            QVERIFY(std::abs(lag) <= double(i) * std::pow(theta, 5) / 120 + 1e-14);
        }
        QVERIFY(direction > 0 ? line[1][1] > 0 : line[1][1] < 0);
    }

    /// The streamline is rk4's: the angle reached after a quarter turn has a global error of
    /// order 4 in ds (halving ds divides it by 2⁴ = 16, within 10 %).
    void fourthOrderInTheStep()
    {
        auto quarterTurnError = [](int steps) {
            const double ds = (std::numbers::pi / 2) / steps;
            const auto line = traceStreamline(rotation, at(1, 0), 1, wideOpen(ds, steps));
            return std::abs(std::atan2(line.back()[1], line.back()[0]) - std::numbers::pi / 2);
        };
        const double coarse = quarterTurnError(10), fine = quarterTurnError(20);
        QVERIFY2(coarse / fine > 16 * 0.9 && coarse / fine < 16 * 1.1, qPrintable(QString::number(coarse / fine)));
    }

    /// With unit = (1, 10) (an axis ten times as long in world units per pixel), f = (1, 1) moves
    /// (ds, ds/10)-proportionally on screen: each step is ds long in those units, and the world
    /// step is (Δ, Δ) with Δ = ds / hypot(1, 1/10).
    void arcLengthInTheGivenUnits()
    {
        const PlaneField diagonal([](double, double, double, double &fx, double &fy) {
            fx = 1;
            fy = 1;
        });
        StreamlineDef def = wideOpen(2, 10);
        def.unit = {1, 10};
        const auto line = traceStreamline(diagonal, at(0, 0), 1, def);
        QCOMPARE(line.size(), std::size_t(11));
        const double delta = 2 / std::hypot(1.0, 0.1);
        for (std::size_t i = 1; i < line.size(); ++i) {
            QVERIFY(std::abs(line[i][0] - line[i - 1][0] - delta) < 1e-12);
            QVERIFY(std::abs(line[i][1] - line[i - 1][1] - delta) < 1e-12);
            QVERIFY(std::abs(std::hypot(line[i][0] - line[i - 1][0], (line[i][1] - line[i - 1][1]) / 10) - 2) < 1e-12);
        }
    }

    /// The line ends before its first point outside the box: from 0 by 0.3 in [−1, 1], the points
    /// 0, 0.3, 0.6 and 0.9 (1.2 is out). Drawn components other than (0, 1) are followed too.
    void endsAtTheBox()
    {
        const PlaneField east([](double, double, double, double &fx, double &fy) {
            fx = 1;
            fy = 0;
        });
        StreamlineDef def = wideOpen(0.3, 100);
        def.xRange = {1, -1}; // either order
        const auto line = traceStreamline(east, at(0, 0.5), 1, def);
        QCOMPARE(line.size(), std::size_t(4));
        QVERIFY(std::abs(line.back()[0] - 0.9) < 1e-12);
        QCOMPARE(line.back()[1], 0.5);
        def.axes = {1, 0};
        def.xRange = {-1e3, 1e3};
        def.yRange = {-1, 1};
        const auto swapped = traceStreamline(east, at(0, 0.5), 1, def);
        QCOMPARE(swapped.size(), std::size_t(4));
        QCOMPARE(swapped.back()[0], 0.5);
        QVERIFY(std::abs(swapped.back()[1] - 0.9) < 1e-12);
    }

    /// Where f vanishes or is not finite the direction is undefined: the line ends before it.
    void endsWhereTheDirectionIsUndefined_data()
    {
        QTest::addColumn<double>("x0");
        QTest::addColumn<int>("points");
        // f = (1, 0) for x ≤ 0.45, NaN beyond: from 0 by 0.2, rk4's midpoint stage of the step
        // from 0.4 is at 0.5, so the points are 0, 0.2 and 0.4.
        QTest::newRow("NaN ahead") << 0.0 << 3;
        QTest::newRow("NaN at the start") << 1.0 << 1;
        // f = 0 on the line x = −1.
        QTest::newRow("zero at the start") << -1.0 << 1;
    }
    void endsWhereTheDirectionIsUndefined()
    {
        QFETCH(double, x0);
        QFETCH(int, points);
        const PlaneField partial([](double, double x, double, double &fx, double &fy) {
            fx = x > 0.45 ? std::nan("") : x == -1 ? 0.0 : 1.0;
            fy = 0;
        });
        const auto line = traceStreamline(partial, at(x0, 0), 1, wideOpen(0.2, 100));
        QCOMPARE(int(line.size()), points);
        QCOMPARE(line.front()[0], x0);
    }

    /// A non-autonomous field is frozen at def.t: f = (t, 0) is zero at t = 0 and moves at t = 2.
    void frozenAtTheGivenTime()
    {
        const PlaneField growing([](double t, double, double, double &fx, double &fy) {
            fx = t;
            fy = 0;
        });
        StreamlineDef def = wideOpen(0.5, 4);
        QCOMPARE(traceStreamline(growing, at(0, 0), 1, def).size(), std::size_t(1));
        def.t = 2;
        const auto line = traceStreamline(growing, at(0, 0), 1, def);
        QCOMPARE(line.size(), std::size_t(5));
        QVERIFY(std::abs(line.back()[0] - 2) < 1e-12);
    }

    /// What cannot be traced gives no line rather than a wrong one.
    void refusesWhatItCannotTrace()
    {
        StreamlineDef def = wideOpen(1, 10);
        Vector three(3);
        three << 1, 0, 0;
        QVERIFY(traceStreamline(rotation, three, 1, def).empty());
        def.axes = {0, 2};
        QVERIFY(traceStreamline(rotation, at(1, 0), 1, def).empty());
        def.axes = {0, 1};
        def.step = 0;
        QVERIFY(traceStreamline(rotation, at(1, 0), 1, def).empty());
        def.step = std::nan("");
        QVERIFY(traceStreamline(rotation, at(1, 0), 1, def).empty());
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestStreamlines)
#include "test_streamlines.moc"
