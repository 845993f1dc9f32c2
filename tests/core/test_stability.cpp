// Linear stability, measured step by step: on a linear field every one-step method multiplies the
// state by its stability function R(z), z = hλ. The course's facts (METHODS.md §2, §5, §8, §9)
// follow from R: Euler on decay is monotone for h ≤ 1/k, alternates for 1/k < h < 2/k, diverges past
// 2/k; implicit Euler is monotone at any h; the trapezoid rule rings on stiff decay (R(−∞) = −1)
// while implicit Euler and Radau IIA damp (R(−∞) = 0); on the rotation field |R(iω h)| decides
// whether the radius grows (Euler), shrinks (implicit Euler) or stays (implicit midpoint).

#include "support.h"

#include "method_theory.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/radau5.h"

#include <QTest>

#include <complex>

namespace fieldlab {

using namespace fieldlab::testing;
using Complex = std::complex<double>;

namespace {

/// Stability function of a method at z (the amplification of one step on x' = λx), in closed
/// form (method_theory.h); NaN for a method without its row there.
Complex stabilityFunction(const QString &method, Complex z)
{
    const testing::MethodTheory *theory = testing::methodTheory(method.toStdString());
    return theory == nullptr || theory->stability == nullptr ? Complex(NAN, NAN) : theory->stability(z);
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

} // namespace

class TestStability : public QObject {
    Q_OBJECT

private slots:
    void eulerOnDecay_data()
    {
        QTest::addColumn<double>("hk");       // h·k, the only thing that matters
        QTest::addColumn<QString>("regime");  // what METHODS.md §2 predicts
        QTest::newRow("h = 0.25/k") << 0.25 << "monotone";
        QTest::newRow("h = 0.5/k") << 0.5 << "monotone";
        QTest::newRow("h = 1/k (lands on 0)") << 1.0 << "monotone";
        QTest::newRow("h = 1.25/k") << 1.25 << "alternating";
        QTest::newRow("h = 1.75/k") << 1.75 << "alternating";
        QTest::newRow("h = 1.9375/k") << 1.9375 << "alternating";
        QTest::newRow("h = 2/k (neutral)") << 2.0 << "neutral";
        QTest::newRow("h = 2.25/k") << 2.25 << "divergent";
        QTest::newRow("h = 3/k") << 3.0 << "divergent";
    }

    void eulerOnDecay()
    {
        QFETCH(double, hk);
        QFETCH(QString, regime);
        // k = 4 and dyadic hk: h = hk/k and every t = nh are exact in binary, so each step is h
        // exactly (the integrator's last step, t1 − t, too) and R = 1 − hk exactly.
        const double k = 4.0, h = hk / k;
        const int steps = 40;
        const auto system = makePreset("decay", {{"k", k}});
        Trajectory traj;
        const RunResult result = run(*system, fixedDef("euler", h), 0, steps * h, vec({1.0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(int(traj.size()), steps + 1);

        const double R = 1.0 - hk;
        for (int n = 1; n <= steps; ++n) {
            const double previous = traj.states[n - 1], x = traj.states[n];
            // x1 = x0 (1 − kh), exactly the course's formula (up to the two roundings of x + h·(−kx)).
            QVERIFY2(std::abs(x - R * previous) <= 2 * (1 + hk) * 2.2e-16 * std::abs(previous) + 1e-300,
                     msg(QStringLiteral("step %1: x = %2, expected (1 - hk)·%3 = %4")
                             .arg(n).arg(x, 0, 'g', 17).arg(previous, 0, 'g', 17).arg(R * previous, 0, 'g', 17)));
            if (regime == QLatin1String("monotone")) {
                QVERIFY2(x >= 0 && x <= previous,
                         msg(QStringLiteral("h = %1/k not monotone at step %2: %3 after %4").arg(hk).arg(n).arg(x).arg(previous)));
            } else if (regime == QLatin1String("alternating")) {
                QVERIFY2(x * previous < 0 && std::abs(x) < std::abs(previous),
                         msg(QStringLiteral("h = %1/k: step %2 should flip the sign and shrink: %3 after %4")
                                 .arg(hk).arg(n).arg(x).arg(previous)));
            } else if (regime == QLatin1String("neutral")) {
                QVERIFY2(x * previous < 0 && relative(std::abs(x), std::abs(previous)) <= 1e-15,
                         msg(QStringLiteral("h = 2/k: |x| should stay put with flipping sign: %1 after %2").arg(x).arg(previous)));
            } else {
                QVERIFY2(x * previous < 0 && std::abs(x) > std::abs(previous),
                         msg(QStringLiteral("h = %1/k: step %2 should flip the sign and grow: %3 after %4")
                                 .arg(hk).arg(n).arg(x).arg(previous)));
            }
        }
        // After N steps |x| = |1 − hk|^N: below 1 except in the divergent regime.
        const double amplitude = std::pow(std::abs(R), steps);
        QVERIFY2(relative(std::abs(traj.states.back()), amplitude) <= 1e-13 || amplitude == 0,
                 msg(QStringLiteral("|x(t1)| = %1, |1 - hk|^N = %2").arg(traj.states.back(), 0, 'g', 16).arg(amplitude, 0, 'g', 16)));
        if (regime == QLatin1String("divergent"))
            QVERIFY2(std::abs(traj.states.back()) > 1, msg(QStringLiteral("|x(t1)| = %1").arg(traj.states.back())));
        else
            QVERIFY2(std::abs(traj.states.back()) <= 1, msg(QStringLiteral("|x(t1)| = %1").arg(traj.states.back())));
    }

    void implicitMethodsOnStiffDecay_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::addColumn<bool>("rings"); // R(−100) < 0
        for (const char *newton : {"full", "linearized"}) {
            QTest::newRow(qPrintable(QStringLiteral("implicit-euler %1").arg(newton))) << "implicit-euler" << newton << false;
            QTest::newRow(qPrintable(QStringLiteral("implicit-trapezoid %1").arg(newton))) << "implicit-trapezoid" << newton << true;
            QTest::newRow(qPrintable(QStringLiteral("implicit-midpoint %1").arg(newton))) << "implicit-midpoint" << newton << true;
        }
    }

    void implicitMethodsOnStiffDecay()
    {
        QFETCH(QString, method);
        QFETCH(QString, newton);
        QFETCH(bool, rings);
        // h = 100/k: fifty times past Euler's divergence limit. All three are A-stable (|R| < 1),
        // but only implicit Euler is L-stable: R = 1/101 > 0. The trapezoid and midpoint rules have
        // R = (1 − 50)/(1 + 50) = −49/51: bounded, yet the sign flips at every step (they ring).
        const double k = 1000.0, h = 100.0 / k;
        const int steps = 30;
        const auto system = makePreset("decay", {{"k", k}});
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, h, newtonMode(newton)), 0, steps * h, vec({1.0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const double R = stabilityFunction(method, Complex(-h * k, 0)).real();
        int signFlips = 0;
        for (int n = 1; n <= steps; ++n) {
            const double previous = traj.states[n - 1], x = traj.states[n];
            QVERIFY2(std::abs(x - R * previous) <= 1e-13 * std::abs(previous),
                     msg(QStringLiteral("%1 step %2: ratio %3, R(-100) = %4").arg(method).arg(n).arg(x / previous, 0, 'g', 16).arg(R, 0, 'g', 16)));
            QVERIFY2(std::abs(x) < std::abs(previous), msg(QStringLiteral("%1 grew at step %2").arg(method).arg(n)));
            if (x * previous < 0)
                ++signFlips;
            else
                QVERIFY2(x >= 0, msg(QStringLiteral("%1 went negative without a flip").arg(method)));
        }
        QCOMPARE(signFlips, rings ? steps : 0);
        if (!rings)
            // Monotone and damped to nothing: (1/101)^30 underflows the tolerance of any display.
            QVERIFY2(traj.states.back() >= 0 && traj.states.back() < 1e-50, msg(QStringLiteral("x(t1) = %1").arg(traj.states.back())));
        else
            // Ringing persists: (49/51)^30 ≈ 0.30 of the initial amplitude is still there.
            QVERIFY2(std::abs(traj.states.back()) > 0.25, msg(QStringLiteral("|x(t1)| = %1").arg(traj.states.back())));
    }

    void radau5StepDampsStiffDecay_data()
    {
        QTest::addColumn<double>("hk");
        QTest::newRow("hk = 100") << 100.0;
        QTest::newRow("hk = 1e4") << 1e4;
        QTest::newRow("hk = 1e6") << 1e6;
    }

    void radau5StepDampsStiffDecay()
    {
        // One Radau IIA step on decay multiplies x by the (2,3) Padé approximant R(−hk), which is
        // positive and tends to 0 like 3/(hk): the stiff mode is damped, never rung (L-stability).
        // A step this long only passes a very loose tolerance, which is what we want: the factor,
        // not the accuracy, is under test.
        QFETCH(double, hk);
        const double k = 1.0, h = hk / k;
        const auto system = makePreset("decay", {{"k", k}});
        RunStats stats;
        Evaluator f(*system, stats);
        Radau5 radau(Tolerance::mixed(1e3, 1e3));
        radau.reset(1);
        const Vector x0 = vec({1.0});
        Vector x1(1);
        const TryResult r = radau.tryStep(f, 0.0, x0, h, x1);
        QVERIFY2(r.code == StepCode::Ok && r.accepted, msg(QStringLiteral("step not accepted, error norm %1").arg(r.errorNorm)));
        const double R = stabilityFunction("radau5", Complex(-hk, 0)).real();
        QVERIFY2(R > 0, "the Padé factor is positive on the negative axis");
        QVERIFY2(std::abs(x1[0] - R) <= 1e-12 * R + 1e-15,
                 msg(QStringLiteral("radau5: x1 = %1, R(-%2) = %3").arg(x1[0], 0, 'g', 16).arg(hk).arg(R, 0, 'g', 16)));
    }

    void radau5RunDampsStiffDecay()
    {
        // The adaptive run on stiff decay (k = 1e4, first step 100/k): no sign flip beyond the
        // absolute tolerance, and x(1) = e^{-1e4} = 0 to within atol.
        const double k = 1e4, atol = 1e-8;
        const auto system = makePreset("decay", {{"k", k}});
        SolverDef def = adaptiveDef("radau5", Tolerance::mixed(atol, 1e-6));
        def.h = 100.0 / k;
        Trajectory traj;
        const RunResult result = run(*system, def, 0, 1, vec({1.0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        for (std::size_t i = 0; i < traj.size(); ++i)
            QVERIFY2(traj.states[i] >= -atol, msg(QStringLiteral("radau5 rang: x(%1) = %2").arg(traj.times[i]).arg(traj.states[i])));
        QVERIFY2(std::abs(traj.states.back()) <= atol, msg(QStringLiteral("x(1) = %1").arg(traj.states.back())));
    }

    void rotationRadius_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::addColumn<double>("h");
        QTest::addColumn<int>("drift"); // +1 grows, −1 shrinks, 0 keeps (METHODS.md §8)
        for (double h : {0.001, 0.1, 0.5}) {
            const QString tag = QStringLiteral(" h=%1").arg(h);
            QTest::newRow(qPrintable("euler" + tag)) << "euler" << "full" << h << +1;
            QTest::newRow(qPrintable("implicit-euler full" + tag)) << "implicit-euler" << "full" << h << -1;
            QTest::newRow(qPrintable("implicit-euler linearized" + tag)) << "implicit-euler" << "linearized" << h << -1;
            QTest::newRow(qPrintable("implicit-midpoint full" + tag)) << "implicit-midpoint" << "full" << h << 0;
            QTest::newRow(qPrintable("implicit-midpoint linearized" + tag)) << "implicit-midpoint" << "linearized" << h << 0;
            QTest::newRow(qPrintable("implicit-trapezoid full" + tag)) << "implicit-trapezoid" << "full" << h << 0;
        }
        // Beyond the course: |1 + z + z²/2| = √(1 + h⁴/4) > 1 (order-2 explicit methods spiral out
        // too, slowly); RK4's |R(ih)|² = 1 − h⁶/72 + h⁸/576 < 1 for small h: it spirals in.
        QTest::newRow("midpoint h=0.1") << "midpoint" << "full" << 0.1 << +1;
        QTest::newRow("trapezoid h=0.1") << "trapezoid" << "full" << 0.1 << +1;
        QTest::newRow("rk4 h=0.1") << "rk4" << "full" << 0.1 << -1;
    }

    void rotationRadius()
    {
        QFETCH(QString, method);
        QFETCH(QString, newton);
        QFETCH(double, h);
        QFETCH(int, drift);
        const int steps = 200;
        const auto system = makePreset("rotation"); // ω = 1: λ = ±i
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, h, newtonMode(newton)), 0, steps * h, vec({1.0, 0.0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(int(traj.size()), steps + 1);
        const double r0 = traj.state(0).norm(), rN = lastState(traj).norm();
        // Radius after N steps: |R(ih)|^N exactly (a linear map that commutes with the rotation).
        const double factor = std::abs(stabilityFunction(method, Complex(0, h)));
        const double expected = std::pow(factor, steps);
        QVERIFY2(relative(rN / r0, expected) <= 1e-12,
                 msg(QStringLiteral("%1 (%2), h = %3: r_N/r_0 = %4, |R(ih)|^N = %5")
                         .arg(method, newton).arg(h).arg(rN / r0, 0, 'g', 16).arg(expected, 0, 'g', 16)));
        if (drift > 0)
            QVERIFY2(rN > r0 * (1 + 1e-12), msg(QStringLiteral("%1 should spiral out: r = %2").arg(method).arg(rN, 0, 'g', 16)));
        else if (drift < 0)
            QVERIFY2(rN < r0 * (1 - 1e-12), msg(QStringLiteral("%1 should spiral in: r = %2").arg(method).arg(rN, 0, 'g', 16)));
        else
            // Symplectic (a Cayley transform of a skew matrix is orthogonal): the radius stays to
            // round-off, whatever h. Full Newton stops at 1e-12 relative; on a linear field its
            // first iteration is already exact, so only rounding remains.
            QVERIFY2(relative(rN, r0) <= 1e-12, msg(QStringLiteral("%1 (%2): radius drift %3 relative")
                                                        .arg(method, newton).arg(relative(rN, r0), 0, 'e', 2)));
        // Every intermediate radius moves monotonically in the predicted direction, too.
        for (int n = 1; n <= steps && drift != 0; ++n) {
            const double a = traj.state(std::size_t(n - 1)).norm(), b = traj.state(std::size_t(n)).norm();
            QVERIFY2(drift > 0 ? b > a : b < a, msg(QStringLiteral("step %1: %2 → %3").arg(n).arg(a, 0, 'g', 17).arg(b, 0, 'g', 17)));
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestStability)
#include "test_stability.moc"
