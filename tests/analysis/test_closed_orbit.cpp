// Closed orbits: the Van der Pol cycle's published period and its attraction, the same cycle
// repelling under time reversal, a centre's neutral orbits, and searches that must end without one.

#include "fieldlab/closed_orbit.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"

#include <QTest>

#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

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


/// A planar field written twice: as text for the search, and as code for the test's own integral.
struct PlanarCase {
    const char *name;
    const char *rhs;
    double x, y; ///< the seed
    std::function<std::array<double, 2>(double, double)> f;
    std::function<double(double, double)> divergence; ///< ∂f₁/∂x + ∂f₂/∂y, by hand
    double closedForm; ///< ln m in closed form, or NaN
};

/// The Hopf normal form r' = r(μ − r²), θ' = ω in (x, y): its cycle r = √μ has period 2π/ω and
/// div f = 2μ − 4r² = −2μ on it, so ln m = −2μ · 2π/ω = −4πμ/ω. Time reversed (sign −1): the same
/// cycle repelling, ln m = +4πμ/ω.
PlanarCase hopf(const char *name, double mu, double omega, double sign, double x0)
{
    const std::string m = std::to_string(mu), w = std::to_string(omega), s = sign < 0 ? "-" : "";
    static std::vector<std::string> texts; // the rows' rhs outlive the table
    texts.push_back(s + "(" + m + "*x - " + w + "*y - x*(x^2 + y^2)), " + s + "(" + w + "*x + " + m +
                    "*y - y*(x^2 + y^2))");
    return {name,
            texts.back().c_str(),
            x0,
            0,
            [=](double x, double y) {
                const double r2 = x * x + y * y;
                return std::array<double, 2>{sign * (mu * x - omega * y - x * r2), sign * (omega * x + mu * y - y * r2)};
            },
            [=](double x, double y) { return sign * (2 * mu - 4 * (x * x + y * y)); },
            sign * -4 * std::numbers::pi * mu / omega};
}

const std::vector<PlanarCase> &planarCases()
{
    static const std::vector<PlanarCase> cases = [] {
        std::vector<PlanarCase> c;
        c.push_back(hopf("Hopf μ = 0.25, ω = 1: m = e^{−π}", 0.25, 1, 1, 0.1));
        c.push_back(hopf("Hopf μ = 3, ω = 1: m = e^{−12π} ≈ 4e-17", 3, 1, 1, 0.2));
        c.push_back(hopf("Hopf μ = 2, ω = 0.5: m = e^{−16π} ≈ 1e-22", 2, 0.5, 1, 3));
        c.push_back(hopf("Hopf μ = 1, ω = 2, time reversed: m = e^{2π}", 1, 2, -1, 0.5));
        // FitzHugh–Nagumo off the gallery's parameters (a = 0.7, b = 0.8, τ = 10, I = 0.6):
        // div f = 1 − x² − b/τ; strongly attracting, m ≈ 1e-14.
        c.push_back({"FitzHugh–Nagumo τ = 10, I = 0.6", "x - x^3/3 - y + 0.6, (x + 0.7 - 0.8*y)/10", -1, 1,
                     [](double x, double y) {
                         return std::array<double, 2>{x - x * x * x / 3 - y + 0.6, (x + 0.7 - 0.8 * y) / 10};
                     },
                     [](double x, double) { return 1 - x * x - 0.08; }, std::numeric_limits<double>::quiet_NaN()});
        // Rayleigh's oscillator x'' − μ(1 − x'²)x' + x = 0 at μ = 3: div f = μ(1 − 3y²).
        c.push_back({"Rayleigh μ = 3", "y, 3*(1 - y^2)*y - x", 0.5, 0,
                     [](double x, double y) { return std::array<double, 2>{y, 3 * (1 - y * y) * y - x}; },
                     [](double, double y) { return 3 * (1 - 3 * y * y); }, std::numeric_limits<double>::quiet_NaN()});
        return c;
    }();
    return cases;
}

/// ∫₀ᵀ div f dt from (x, y) by the test's own classical RK4 on (x, y, L)' = (f, div f), steps
/// steps; also where the run ends, so that the caller sees it closed on its start.
std::array<double, 3> rk4DivergenceIntegral(const PlanarCase &c, double x, double y, double period, int steps)
{
    const double h = period / steps;
    auto rate = [&](const std::array<double, 3> &s) {
        const auto f = c.f(s[0], s[1]);
        return std::array<double, 3>{f[0], f[1], c.divergence(s[0], s[1])};
    };
    std::array<double, 3> s{x, y, 0};
    for (int k = 0; k < steps; ++k) {
        auto add = [&](const std::array<double, 3> &d, double a) {
            return std::array<double, 3>{s[0] + a * d[0], s[1] + a * d[1], s[2] + a * d[2]};
        };
        const auto k1 = rate(s), k2 = rate(add(k1, h / 2)), k3 = rate(add(k2, h / 2)), k4 = rate(add(k3, h));
        for (int i = 0; i < 3; ++i)
            s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    return s;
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

    void thePlanarMultiplierIsTheDivergenceIntegral_data()
    {
        QTest::addColumn<int>("index");
        for (std::size_t k = 0; k < planarCases().size(); ++k)
            QTest::newRow(planarCases()[k].name) << int(k);
    }

    void thePlanarMultiplierIsTheDivergenceIntegral()
    {
        QFETCH(int, index);
        const PlanarCase &c = planarCases()[std::size_t(index)];
        const ExpressionSystem system = field(QString::fromUtf8(c.rhs));
        const ClosedOrbit orbit = findClosedOrbit(system, point(c.x, c.y));
        QVERIFY2(orbit.found, orbit.message.c_str());
        QCOMPARE(QString::fromStdString(orbit.multiplierMethod), QStringLiteral("divergence integral"));
        // The reference: ∮ div f dt by the test's RK4 along the cycle, in the direction in which it
        // attracts (h = T/20000: RK4's error ~ (h/T)⁴ is far below the tolerance), checked closed.
        const double sign = orbit.foundBackward ? -1 : 1;
        const auto end = rk4DivergenceIntegral(c, orbit.point[0], orbit.point[1], sign * orbit.period, 20000);
        QVERIFY2(std::hypot(end[0] - orbit.point[0], end[1] - orbit.point[1]) < 1e-7 * (1 + orbit.point.norm()),
                 "the test's run from the cycle's point over its period does not close");
        const double reference = sign * end[2];
        qInfo("period %.12g, ln m = %.12g, test's integral %.12g, closed form %.12g, m = %.6g", orbit.period,
              orbit.logMultiplier, reference, c.closedForm, orbit.multiplier);
        QVERIFY2(std::abs(orbit.logMultiplier - reference) <= 1e-7 * std::abs(reference),
                 qPrintable(QStringLiteral("ln m %1 against %2").arg(orbit.logMultiplier, 0, 'g', 15).arg(reference, 0, 'g', 15)));
        if (std::isfinite(c.closedForm))
            QVERIFY2(std::abs(orbit.logMultiplier - c.closedForm) <= 1e-7 * std::abs(c.closedForm),
                     qPrintable(QStringLiteral("ln m %1 against %2").arg(orbit.logMultiplier, 0, 'g', 15).arg(c.closedForm, 0, 'g', 15)));
        // A planar cycle's multiplier is positive, however strongly it attracts.
        QVERIFY(orbit.multiplier > 0);
        QVERIFY(std::abs(orbit.multiplier - std::exp(reference)) <= 1e-6 * std::exp(reference));
        QCOMPARE(orbit.stability, reference < 0 ? OrbitStability::Attracting : OrbitStability::Repelling);
        QCOMPARE(orbit.foundBackward, reference > 0);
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
