// Closed orbits: the Van der Pol cycle's published period and its attraction, the same cycle
// repelling under time reversal, a centre's neutral orbits, and searches that must end without one.

#include "fieldlab/closed_orbit.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <numbers>

namespace fieldlab {

namespace {

/// The period of the Van der Pol cycle at μ = 1 (Hairer, Nørsett and Wanner; to 14 digits).
constexpr double kVanDerPolPeriod = 6.6632868593231;

ExpressionSystem field(const QString &rhs)
{
    ExpressionDef def;
    def.rhs = splitComponents(rhs.toStdString());
    return ExpressionSystem(def);
}

Vector point(double x, double y)
{
    Vector v(2);
    v << x, y;
    return v;
}

/// ∫ div f dt over the cycle's samples (trapezoid): in the plane, ln m = ∮ div f dt (Liouville).
double divergenceIntegral(const Trajectory &cycle, double mu)
{
    double sum = 0;
    for (std::size_t k = 1; k < cycle.size(); ++k) {
        const double a = cycle.state(k - 1)[0], b = cycle.state(k)[0];
        sum += 0.5 * (cycle.times[k] - cycle.times[k - 1]) * mu * ((1 - a * a) + (1 - b * b));
    }
    return sum;
}

} // namespace

class TestClosedOrbit : public QObject {
    Q_OBJECT

private slots:
    void vanDerPolCycle_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::newRow("from inside, near the focus") << 0.1 << 0.0;
        QTest::newRow("from outside") << 3.5 << 3.0;
        QTest::newRow("from near the cycle") << 2.0 << 0.0;
        QTest::newRow("off the axes") << -1.0 << 1.5;
    }

    void vanDerPolCycle()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        const auto system = makePreset("van-der-pol", {{"mu", 1.0}});
        const ClosedOrbit orbit = findClosedOrbit(*system, point(x, y));
        QVERIFY2(orbit.found, orbit.message.c_str());
        QVERIFY(!orbit.foundBackward);
        const double error = std::abs(orbit.period - kVanDerPolPeriod) / kVanDerPolPeriod;
        qInfo("period %.15g, relative error %.2g, multiplier %.6g, %d returns: %s", orbit.period, error,
              orbit.multiplier, orbit.returns, orbit.message.c_str());
        QVERIFY2(error < 1e-6, qPrintable(QStringLiteral("period %1, relative error %2")
                                              .arg(orbit.period, 0, 'g', 15).arg(error)));
        QCOMPARE(orbit.stability, OrbitStability::Attracting);
        QCOMPARE(QString(orbitStabilityName(orbit.stability)), QStringLiteral("attracting"));
        // The multiplier of the return map is exp ∮ div f dt, μ(1 − x²) integrated over one period.
        QVERIFY(orbit.multiplier > 0 && orbit.multiplier < 1);
        const double exponent = divergenceIntegral(orbit.cycle, 1.0);
        QVERIFY2(std::abs(std::log(orbit.multiplier) - exponent) < 1e-3 * std::abs(exponent),
                 qPrintable(QStringLiteral("ln m = %1, ∮ div f = %2").arg(std::log(orbit.multiplier)).arg(exponent)));
        // The drawn cycle closes on itself after one period and passes through |x| ≈ 2.
        QVERIFY(orbit.cycle.size() > 100);
        QVERIFY((orbit.cycle.state(orbit.cycle.size() - 1) - orbit.cycle.state(0)).norm() < 1e-7);
        QCOMPARE(orbit.cycle.times.back() - orbit.cycle.times.front(), orbit.period);
    }

    void aWavyCycleCrossesTheSectionSeveralTimes_data()
    {
        QTest::addColumn<double>("c");
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("y0");
        // The line through the seed cuts these cycles many times; the rows reach their answer by
        // a return two sheets on, four sheets on, and by a local section past the transient.
        QTest::newRow("c = 0.6, k = 6, inside") << 0.6 << 6.0 << -0.9;
        QTest::newRow("c = 1, k = 12, outside") << 1.0 << 12.0 << 1.2;
        QTest::newRow("c = 0.8, k = 8, inside") << 0.8 << 8.0 << -0.9;
        QTest::newRow("c = 0.3, k = 3, near the focus") << 0.3 << 3.0 << 0.3;
    }

    void aWavyCycleCrossesTheSectionSeveralTimes()
    {
        QFETCH(double, c);
        QFETCH(double, k);
        QFETCH(double, y0);
        // In (u, w) = (x, y − c sin kx) the flow is r' = r(1 − r²), θ' = 1: the cycle r = 1 of
        // period 2π, the wave y = w + c sin kx in (x, y), multiplier e^{−2·2π} (r' linearised: −2).
        ExpressionDef def;
        def.parameters = {{"c", c}, {"k", k}};
        const std::string w = "(y - c*sin(k*x))", r2 = "(x^2 + " + w + "^2)";
        const std::string dx = "(-" + w + " + x*(1 - " + r2 + "))";
        def.rhs = {dx, "(x + " + w + "*(1 - " + r2 + ")) + c*k*cos(k*x)*" + dx};
        const ExpressionSystem system(def);
        ClosedOrbitDef search;
        search.sectionRadius = 6;
        const ClosedOrbit orbit = findClosedOrbit(system, point(0, y0), search);
        QVERIFY2(orbit.found, orbit.message.c_str());
        qInfo("period %.15g, multiplier %.6g, %d crossings, %d returns", orbit.period, orbit.multiplier,
              orbit.crossings, orbit.returns);
        QVERIFY(std::abs(orbit.period - 2 * std::numbers::pi) < 1e-6 * 2 * std::numbers::pi);
        QCOMPARE(orbit.stability, OrbitStability::Attracting);
        QVERIFY(std::abs(std::log(orbit.multiplier) + 4 * std::numbers::pi) < 1e-2 * 4 * std::numbers::pi);
        const double u = orbit.point[0], ww = orbit.point[1] - c * std::sin(k * orbit.point[0]);
        QVERIFY(std::abs(std::hypot(u, ww) - 1) < 1e-8);
    }

    void aCycleOfAThreeDimensionalField()
    {
        // Van der Pol in (x, y) and dz/dt = −z: the cycle at z = 0 attracts in every direction
        // (multipliers 8.6e-4 in the plane, e^{−T} ≈ 1.3e-3 along z); the section is a plane in R³.
        ExpressionDef def;
        def.variables = {"x", "y", "z"};
        def.rhs = {"y", "(1 - x^2)*y - x", "-z"};
        const ExpressionSystem system(def);
        Vector seed(3);
        seed << 0.5, 0.5, 1;
        const ClosedOrbit orbit = findClosedOrbit(system, seed);
        QVERIFY2(orbit.found, orbit.message.c_str());
        QVERIFY(std::abs(orbit.period - kVanDerPolPeriod) / kVanDerPolPeriod < 1e-6);
        QVERIFY(std::abs(orbit.point[2]) < 1e-8);
        QCOMPARE(orbit.stability, OrbitStability::Attracting);
    }

    void timeReversedVanDerPolRepels_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::newRow("from inside: forward it falls into the focus") << 0.1 << 0.0;
        QTest::newRow("from outside: forward it leaves for infinity") << 3.0 << 3.0;
    }

    void timeReversedVanDerPolRepels()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        // dX/dt = −f_VdP: the same cycle, traversed backward, repelling.
        const ExpressionSystem system = field("-y, -((1 - x^2)*y - x)");
        const ClosedOrbit orbit = findClosedOrbit(system, point(x, y));
        QVERIFY2(orbit.found, orbit.message.c_str());
        QVERIFY(orbit.foundBackward);
        qInfo("period %.15g, multiplier %.6g: %s", orbit.period, orbit.multiplier, orbit.message.c_str());
        QVERIFY(std::abs(orbit.period - kVanDerPolPeriod) / kVanDerPolPeriod < 1e-6);
        QCOMPARE(orbit.stability, OrbitStability::Repelling);
        QVERIFY(orbit.multiplier > 1);
    }

    void aRepellingCycleIsNotSearchedWithoutBackward()
    {
        const ExpressionSystem system = field("-y, -((1 - x^2)*y - x)");
        ClosedOrbitDef def;
        def.backward = false;
        def.maxTime = 100;
        const ClosedOrbit orbit = findClosedOrbit(system, point(0.1, 0), def);
        QVERIFY(!orbit.found);
        QVERIFY2(QString::fromStdString(orbit.message).contains("equilibrium") ||
                     QString::fromStdString(orbit.message).contains("no return"),
                 orbit.message.c_str());
    }

    void centreOrbitsAreNeutral_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("period");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("rotation, ω = 1") << "rotation" << 1.0 << 0.0 << 2 * std::numbers::pi << 1e-9;
        QTest::newRow("harmonic, ω = 1") << "harmonic" << 0.0 << 2.0 << 2 * std::numbers::pi << 1e-9;
        // Small Lotka–Volterra orbits about (γ/δ, α/β) = (1, 1/2): T → 2π/√(αγ), to O(amplitude²).
        QTest::newRow("Lotka–Volterra, small orbit")
            << "lotka-volterra" << 1.001 << 0.5 << 2 * std::numbers::pi / std::sqrt(2.0 / 3.0) << 1e-5;
    }

    void centreOrbitsAreNeutral()
    {
        QFETCH(QString, preset);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, period);
        QFETCH(double, tolerance);
        const auto system = makePreset(preset.toStdString());
        const ClosedOrbit orbit = findClosedOrbit(*system, point(x, y));
        QVERIFY2(orbit.found, orbit.message.c_str());
        QCOMPARE(orbit.returns, 1); // every orbit is closed: the first return is the seed
        QVERIFY2(std::abs(orbit.period - period) < tolerance * period,
                 qPrintable(QString::number(orbit.period, 'g', 15)));
        QCOMPARE(orbit.stability, OrbitStability::Neutral);
        QVERIFY(std::abs(orbit.multiplier - 1) < 1e-5);
    }

    void noCycleEndsWithAReason_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("x");
        QTest::addColumn<QString>("reason");
        // A stable focus: forward the returns close in on it, backward the spiral leaves.
        QTest::newRow("spiral sink") << "-0.2*x - y, x - 0.2*y" << 1.0 << "equilibrium";
        // Damped spring, c = 0.5: the returns shrink by e^{−πc/ω_d} ≈ 0.44 a turn, towards the focus.
        QTest::newRow("lightly damped spring") << "y, -(x + 0.5*y)" << 1.0 << "equilibrium";
        QTest::newRow("weakly damped spring") << "y, -(x + 0.01*y)" << 1.0 << "equilibrium";
        // A flow that never comes back.
        QTest::newRow("uniform drift") << "1, 0.5" << 0.0 << "no return";
        QTest::newRow("the seed is an equilibrium") << "x, -y" << 0.0 << "seed is an equilibrium";
    }

    void noCycleEndsWithAReason()
    {
        QFETCH(QString, rhs);
        QFETCH(double, x);
        QFETCH(QString, reason);
        const ExpressionSystem system = field(rhs);
        ClosedOrbitDef def;
        def.maxTime = 200;
        const ClosedOrbit orbit = findClosedOrbit(system, point(x, 0), def);
        QVERIFY(!orbit.found);
        QVERIFY2(QString::fromStdString(orbit.message).contains(reason), orbit.message.c_str());
    }

    void theStepBudgetEndsTheSearch()
    {
        // A period of VdP takes about 600 dopri5 steps at 1e-12: 100 for both directions cannot do.
        const auto system = makePreset("van-der-pol");
        ClosedOrbitDef def;
        def.maxSteps = 100;
        const ClosedOrbit orbit = findClosedOrbit(*system, point(2, 0), def);
        QVERIFY(!orbit.found);
        QVERIFY2(QString::fromStdString(orbit.message).contains("maxSteps (100 steps)"), orbit.message.c_str());
    }

    void aCancelledSearchEnds()
    {
        // Set before the start (as a window does when the seed moves again): no run gets going.
        const auto system = makePreset("van-der-pol");
        std::atomic<bool> cancel{true};
        const ClosedOrbit orbit = findClosedOrbit(*system, point(0.1, 0), {}, &cancel);
        QVERIFY(!orbit.found);
        QVERIFY2(QString::fromStdString(orbit.message).contains("cancelled"), orbit.message.c_str());
        QCOMPARE(orbit.returns, 0);
    }

    void badInputIsNamed()
    {
        const auto system = makePreset("van-der-pol");
        QVERIFY(QString::fromStdString(findClosedOrbit(*system, Vector::Zero(3)).message).contains("seed"));
        ClosedOrbitDef def;
        def.maxTime = -1;
        QVERIFY(QString::fromStdString(findClosedOrbit(*system, point(2, 0), def).message).contains("maxTime"));
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestClosedOrbit)
#include "test_closed_orbit.moc"
