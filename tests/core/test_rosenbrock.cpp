// The Rosenbrock methods (METHODS.md §10): rosenbrock23 (MATLAB's ode23s) and rodas4 (Hairer &
// Wanner's RODAS). Their global error follows the tolerance as theory says on problems with closed
// forms (one linear and stiff, two non-autonomous, which exercise the ∂f/∂t term); they reach the
// published references of the Hairer–Wanner test set (vdpol, ε = 1e-6) and of Robertson within the
// tolerance (rosenbrock23's estimate working to tol^{3/2}, MethodEntry::toleranceExponent); they are
// L-stable; on a nonlinear stiff problem their steps are far beyond the explicit limit.

#include "support.h"

#include "fieldlab/method_registry.h"
#include "fieldlab/stability_function.h"

#include "method_theory.h"

#include <QDebug>
#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// u' = −u, v' = −1000 (v − u): eigenvalues −1 and −1000, a slow mode and a stiff one.
std::unique_ptr<ExpressionSystem> linearStiff()
{
    ExpressionDef def;
    def.variables = {"u", "v"};
    def.rhs = {"-u", "-1000*(v-u)"};
    def.exact = {"u0*exp(-(t-t0))",
                 "u0*1000/999*exp(-(t-t0)) + (v0 - u0*1000/999)*exp(-1000*(t-t0))"};
    return std::make_unique<ExpressionSystem>(def);
}

/// y' = −k (y − sin t), k = 100: stiff, linear, non-autonomous; y = yₚ + (y0 − yₚ(t0)) e^{−k(t − t0)}
/// with yₚ = k (k sin t − cos t)/(k² + 1).
std::unique_ptr<ExpressionSystem> forcedStiff()
{
    ExpressionDef def;
    def.variables = {"y"};
    def.rhs = {"-100*(y - sin(t))"};
    def.exact = {"100*(100*sin(t) - cos(t))/10001 + (y0 - 100*(100*sin(t0) - cos(t0))/10001)*exp(-100*(t-t0))"};
    return std::make_unique<ExpressionSystem>(def);
}

std::unique_ptr<System> problem(const QString &name)
{
    if (name == "linear-stiff")
        return linearStiff();
    if (name == "forced-stiff")
        return forcedStiff();
    return logisticField();
}

} // namespace

class TestRosenbrock : public QObject {
    Q_OBJECT

private slots:
    void toleranceProportionality_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QVector<double>>("x0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("slack");
        for (const char *method : {"rosenbrock23", "rodas4"}) {
            QTest::newRow(qPrintable(QStringLiteral("%1 linear-stiff").arg(method)))
                << method << "linear-stiff" << QVector<double>{1, 0} << 2.0 << 0.2;
            // rodas4 on forced-stiff: order reduction (fixedStepOrder) makes its errors fall
            // unevenly with the tolerance, 1.30 measured: the slack is wider for that row alone.
            QTest::newRow(qPrintable(QStringLiteral("%1 forced-stiff").arg(method)))
                << method << "forced-stiff" << QVector<double>{1} << 3.0 << (method == std::string("rodas4") ? 0.4 : 0.2);
            QTest::newRow(qPrintable(QStringLiteral("%1 logistic(t)").arg(method)))
                << method << "logistic" << QVector<double>{0.1} << 5.0 << 0.2;
        }
    }

    void toleranceProportionality()
    {
        // The step is chosen so that the estimate, the local error of the lower-order solution,
        // is about tol: h ∝ tol^{1/(q+1)} (q the estimate's order, MethodInfo::errorOrder), and the
        // global error of the order-p solution goes as h^p ∝ tol'^{p/(q+1)}, tol' = tol^e the
        // internal tolerance (e = MethodEntry::toleranceExponent = (q + 1)/p): slope 1 for rodas4
        // (4/4, e = 1) and for rosenbrock23 (2/3 · 3/2: ode23s advances with the second-order
        // solution, not the third-order one its estimate comes from). Five tolerances 1e-4 … 1e-8 (rtol = atol);
        // the least-squares slope of log error against log tol within ±slack of that, and every
        // error within 100 tol (the constant of proportionality is the problem's, not a bound).
        QFETCH(QString, method);
        QFETCH(QString, problem);
        QFETCH(QVector<double>, x0);
        QFETCH(double, t1);
        QFETCH(double, slack);
        const auto system = fieldlab::problem(problem);
        const Vector start = Eigen::Map<const Vector>(x0.data(), x0.size());
        const Vector reference = exact(*system, 0, start, t1);
        const MethodInfo &info = *findMethod(method.toStdString());
        const double expected =
            double(info.order) / double(info.errorOrder + 1) * findMethodEntry(method.toStdString())->toleranceExponent;
        std::vector<double> tols, errors;
        for (double tol = 1e-4; tol >= 1e-8 * 0.99; tol /= 10) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef(method, tol), 0, t1, start, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            tols.push_back(tol);
            errors.push_back((lastState(traj) - reference).norm());
            QVERIFY2(errors.back() <= 100 * tol, msg(QStringLiteral("tol %1: error %2 > 100 tol").arg(tol).arg(errors.back())));
        }
        const double slope = logLogSlope(tols, errors);
        qInfo().noquote() << QStringLiteral("%1 on %2: errors %3 at tol 1e-4…1e-8, slope %4 (theory %5)")
                                 .arg(method, problem, list(errors)).arg(slope, 0, 'f', 3).arg(expected, 0, 'f', 3);
        QVERIFY2(std::abs(slope - expected) <= slack,
                 msg(QStringLiteral("slope %1, theory %2 ± %3").arg(slope).arg(expected).arg(slack)));
    }

    void fixedStepOrder_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("problem");
        QTest::addColumn<double>("h0");
        // Non-autonomous and nonlinear (the logistic with rate 1 + cos t): a wrong γᵢ of the ∂f/∂t
        // term, or a Jacobian taken at the wrong point, drops the order.
        QTest::addColumn<double>("order");
        QTest::newRow("rosenbrock23 logistic(t)") << "rosenbrock23" << "logistic" << 0.1 << 2.0;
        QTest::newRow("rodas4 logistic(t)") << "rodas4" << "logistic" << 0.2 << 4.0;
        QTest::newRow("rosenbrock23 forced-stiff") << "rosenbrock23" << "forced-stiff" << 0.1 << 2.0;
        // In the stiff regime (h·k = 20 … 1.25) RODAS drops to order 3 on this Prothero–Robinson
        // type problem (2.90 measured): the order reduction of Rosenbrock methods that RODAS4P
        // was built to avoid. Shown, not hidden. (Where h·k ≪ 1 its errors are at round-off.)
        QTest::newRow("rodas4 forced-stiff, stiff regime") << "rodas4" << "forced-stiff" << 0.2 << 3.0;
    }

    void fixedStepOrder()
    {
        // Fixed steps h0 … h0/16: the empirical order within ±0.2 of the expected one (the method's
        // own where h·k is small).
        QFETCH(QString, method);
        QFETCH(QString, problem);
        QFETCH(double, h0);
        QFETCH(double, order);
        const auto system = fieldlab::problem(problem);
        const Vector x0 = problem == "logistic" ? vec({0.1}) : vec({1});
        const double t1 = 2.0;
        const OrderMeasurement m = measureOrder(*system, method.toStdString(), NewtonMode::Full, h0, t1, x0,
                                                exact(*system, 0, x0, t1));
        QVERIFY2(m.failure.empty(), m.failure.c_str());
        qInfo().noquote() << QStringLiteral("%1 on %2: errors %3, order %4").arg(method, problem, list(m.errors)).arg(m.slope, 0, 'f', 3);
        QVERIFY2(std::abs(m.slope - order) <= 0.2, msg(QStringLiteral("order %1, expected %2 ± 0.2").arg(m.slope).arg(order)));
    }

    void references_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("rtol");
        QTest::addColumn<double>("atol");
        QTest::addColumn<double>("factor");
        QTest::addColumn<QVector<double>>("reference");
        const QVector<double> &vdpol = kVdpolTestsetReference;
        const QVector<double> &rober = kRobertsonReference;
        const QString r = QStringLiteral("rodas4");
        QTest::newRow("rodas4 vdpol-testset 1e-6") << r << "vdpol-testset" << 2.0 << 1e-6 << 1e-6 << 1.0 << vdpol;
        QTest::newRow("rodas4 vdpol-testset 1e-8") << r << "vdpol-testset" << 2.0 << 1e-8 << 1e-8 << 1.0 << vdpol;
        QTest::newRow("rodas4 robertson 1e-6/1e-10") << r << "robertson" << 1e11 << 1e-6 << 1e-10 << 1.0 << rober;
        QTest::newRow("rodas4 robertson 1e-6/1e-14") << r << "robertson" << 1e11 << 1e-6 << 1e-14 << 1.0 << rober;
        // ode23s advances with its second-order solution under an O(h³) estimate: at the user's
        // tolerance its global error goes as tol^{2/3} (9–14× the allowance on vdpol at 1e-6,
        // 44–68× at 1e-8). Its estimate works to rtol' = rtol^{3/2} (MethodEntry::toleranceExponent),
        // so the user's tolerance bounds the global error: measured 0.10–0.15 at 1e-6 on vdpol, 0.013
        // on Robertson. The price is the order 2: 116,576 steps on vdpol at 1e-6, 1.7 million at 1e-8.
        const QString s = QStringLiteral("rosenbrock23");
        QTest::newRow("rosenbrock23 vdpol-testset 1e-6") << s << "vdpol-testset" << 2.0 << 1e-6 << 1e-6 << 1.0 << vdpol;
        QTest::newRow("rosenbrock23 vdpol-testset 1e-8") << s << "vdpol-testset" << 2.0 << 1e-8 << 1e-8 << 1.0 << vdpol;
        QTest::newRow("rosenbrock23 robertson 1e-6/1e-10") << s << "robertson" << 1e11 << 1e-6 << 1e-10 << 1.0 << rober;
    }

    void references()
    {
        // As radau5's (test_stiff): |yᵢ − refᵢ| ≤ factor · (atol + rtol |refᵢ|) for every component,
        // the tolerance given to the method as the user gives it (the method scales its own).
        QFETCH(QString, method);
        QFETCH(QString, preset);
        QFETCH(double, t1);
        QFETCH(double, rtol);
        QFETCH(double, atol);
        QFETCH(double, factor);
        QFETCH(QVector<double>, reference);
        const auto system = makePreset(preset.toStdString());
        Trajectory traj;
        SolverDef def = adaptiveDef(method, Tolerance::mixed(atol, rtol));
        def.maxSteps = 4'000'000; // rosenbrock23 on vdpol at 1e-8: 1.7 million steps
        const RunResult result = run(*system, def, 0, t1, presetX0(preset.toStdString()), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const std::vector<double> shares = allowanceShares(lastState(traj), reference, atol, rtol);
        qInfo().noquote() << QStringLiteral("%1 %2 rtol %3 atol %4: %5 accepted, %6 rejected, %7 f, %8 Jacobians, %9 LU;")
                                 .arg(method, preset).arg(rtol).arg(atol).arg(result.stats.accepted).arg(result.stats.rejected)
                                 .arg(result.stats.fEvals).arg(result.stats.jacobianEvals).arg(result.stats.luDecompositions)
                          << "error / allowance per component" << list(shares);
        // One Jacobian per accepted step: a retry after a rejection keeps J and refactors only.
        QVERIFY2(result.stats.jacobianEvals <= result.stats.accepted + 1,
                 msg(QStringLiteral("%1 Jacobians for %2 accepted steps").arg(result.stats.jacobianEvals).arg(result.stats.accepted)));
        QCOMPARE(result.stats.luDecompositions, result.stats.accepted + result.stats.rejected);
        QCOMPARE(result.stats.newtonIterations, 0);
        for (std::size_t i = 0; i < shares.size(); ++i)
            QVERIFY2(shares[i] <= factor, msg(QStringLiteral("y%1(%2): error %3 × atol + rtol|ref|, allowed %4×")
                                                  .arg(i + 1).arg(t1).arg(shares[i]).arg(factor)));
    }

    void autonomousSkipsTimeDifference_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        for (const char *method : {"rosenbrock23", "rodas4"}) {
            QTest::newRow(qPrintable(QStringLiteral("%1 vdpol-testset").arg(method))) << method << "vdpol-testset" << 2.0;
            QTest::newRow(qPrintable(QStringLiteral("%1 robertson").arg(method))) << method << "robertson" << 1e11;
        }
    }

    void autonomousSkipsTimeDifference()
    {
        // The preset says it is autonomous (System::isAutonomous); the same field behind
        // WithoutKernel does not, and pays one difference in t per Jacobian. For an f that does not
        // read t that difference is exactly 0, so both runs take the same steps to the same bits:
        // the f counts differ by exactly the Jacobian count, and nothing else differs.
        QFETCH(QString, method);
        QFETCH(QString, preset);
        QFETCH(double, t1);
        const auto system = makePreset(preset.toStdString());
        const WithoutKernel undeclared(*system);
        QVERIFY(system->isAutonomous());
        QVERIFY(!undeclared.isAutonomous());
        const SolverDef def = adaptiveDef(method, Tolerance::mixed(1e-10, 1e-6));
        const Vector x0 = presetX0(preset.toStdString());
        Trajectory declaredTraj, undeclaredTraj;
        const RunResult declared = run(*system, def, 0, t1, x0, declaredTraj);
        const RunResult plain = run(undeclared, def, 0, t1, x0, undeclaredTraj);
        QVERIFY2(declared.status == RunStatus::Ok, declared.message.c_str());
        QVERIFY2(plain.status == RunStatus::Ok, plain.message.c_str());
        qInfo().noquote() << QStringLiteral("%1 on %2: %3 f declared autonomous, %4 f undeclared, %5 Jacobians")
                                 .arg(method, preset).arg(declared.stats.fEvals).arg(plain.stats.fEvals)
                                 .arg(plain.stats.jacobianEvals);
        QCOMPARE(declared.stats.accepted, plain.stats.accepted);
        QCOMPARE(declared.stats.rejected, plain.stats.rejected);
        QCOMPARE(declared.stats.jacobianEvals, plain.stats.jacobianEvals);
        QCOMPARE(plain.stats.fEvals - declared.stats.fEvals, plain.stats.jacobianEvals);
        QVERIFY(lastState(declaredTraj) == lastState(undeclaredTraj));
    }

    void lStable_data()
    {
        QTest::addColumn<QString>("method");
        QTest::newRow("rosenbrock23") << "rosenbrock23";
        QTest::newRow("rodas4") << "rodas4";
    }

    void lStable()
    {
        // From the registry's R(z): R(∞) = 0 (|R(−10¹²)| below 10⁻⁶, it decays like 1/|z|) and
        // |R(iy)| ≤ 1 along the imaginary axis (10⁻³ … 10⁸), the catalogue says L-stable, and a
        // step of h = 1 on x' = −10⁶ x damps x by R(−10⁶) instead of ringing (the trapezoid's
        // R(∞) = −1, METHODS.md §9).
        QFETCH(QString, method);
        const std::string name = method.toStdString();
        QVERIFY(std::abs(stabilityFunction(name, Complex(-1e12, 0))) < 1e-6);
        QVERIFY(std::abs(stabilityFunction(name, Complex(0, 1e12))) < 1e-6);
        double worst = 0;
        for (int k = -300; k <= 800; k += 7)
            worst = std::max(worst, std::abs(stabilityFunction(name, Complex(0, std::pow(10.0, k / 100.0)))));
        QVERIFY2(worst <= 1.0 + 1e-12, msg(QStringLiteral("max |R(iy)| = %1").arg(worst, 0, 'g', 17)));
        QVERIFY(findMethod(name)->aStable);
        QVERIFY(findMethod(name)->lStable);
        QVERIFY(std::isinf(findMethod(name)->realStabilityLimit));

        const auto system = makePreset("decay", {{"k", 1e6}});
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, 1.0), 0, 1.0, vec({1}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const double x1 = lastState(traj)[0];
        QVERIFY2(std::abs(x1) <= 1e-5, msg(QStringLiteral("x(1) = %1 after one step of h·k = 1e6").arg(x1)));
        const double r = stabilityFunction(name, Complex(-1e6, 0)).real();
        // Round-off of the solves with hγk ≈ 10⁵: a relative 1e-8.
        QVERIFY2(std::abs(x1 - r) <= 1e-8 * std::abs(r), msg(QStringLiteral("x(1) = %1, R(−1e6) = %2").arg(x1).arg(r)));
    }

    void nonlinearStiffSteps_data()
    {
        QTest::addColumn<QString>("method");
        QTest::newRow("rosenbrock23") << "rosenbrock23";
        QTest::newRow("rodas4") << "rodas4";
    }

    void nonlinearStiffSteps()
    {
        // vdpol-testset (ε = 10⁻⁶) with the estimate working to 1e-6 (a user's tolerance of
        // 1e-6^{1/e}, e = MethodEntry::toleranceExponent: 1e-4 for rosenbrock23): its stiff eigenvalue at the end state is about
        // −(y1² − 1)/ε ≈ −2·10⁶, so an explicit method (RK4: |hλ| ≤ 2.785) would need h ≤ 1.5·10⁻⁶.
        // The mean accepted step must be at least 100 times that (measured: 199× for rosenbrock23,
        // 1350× for rodas4).
        QFETCH(QString, method);
        const auto system = makePreset("vdpol-testset");
        Trajectory traj;
        const double tol = std::pow(1e-6, 1.0 / findMethodEntry(method.toStdString())->toleranceExponent);
        const RunResult result =
            run(*system, adaptiveDef(method, Tolerance::mixed(tol, tol)), 0, 2.0, presetX0("vdpol-testset"), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        double stiffest = 0;
        for (const Complex &lambda : jacobianEigenvalues(*system, 2.0, lastState(traj)))
            stiffest = std::max(stiffest, std::abs(lambda));
        const double explicitLimit = findMethod("rk4")->realStabilityLimit / stiffest;
        const double meanH = 2.0 / double(result.stats.accepted);
        qInfo().noquote() << QStringLiteral("%1 on vdpol-testset: %2 accepted, mean h %3 = %4 × the explicit limit %5")
                                 .arg(method).arg(result.stats.accepted).arg(meanH, 0, 'g', 3)
                                 .arg(meanH / explicitLimit, 0, 'g', 3).arg(explicitLimit, 0, 'g', 3);
        QVERIFY(stiffest > 1e6);
        QVERIFY2(meanH >= 100 * explicitLimit, msg(QStringLiteral("mean h %1, explicit limit %2").arg(meanH).arg(explicitLimit)));
    }

    void maxStepsSaysWhy()
    {
        // rosenbrock23's error test works to rtol^{3/2} (MethodEntry::internalTolerance): run out
        // of steps, it says so, with the internal tolerance and what to do; rodas4 (exponent 1) not.
        const auto vdpol = makePreset("vdpol-testset");
        Trajectory traj;
        SolverDef def = adaptiveDef("rosenbrock23", 1e-8);
        def.maxSteps = 50;
        const RunResult r = run(*vdpol, def, 0, 2, presetX0("vdpol-testset"), traj);
        QCOMPARE(r.status, RunStatus::MaxSteps);
        QVERIFY2(r.message.find("rosenbrock23 works to rtol' = 1e-12 for 1e-08 asked") != std::string::npos &&
                     r.message.find("raise max-steps") != std::string::npos &&
                     r.message.find("(rodas4)") != std::string::npos,
                 r.message.c_str());
        // bdf is adaptive whatever def.adaptive says (adaptive-only), and says so too.
        SolverDef bdf = def;
        bdf.method = "bdf";
        bdf.adaptive = false;
        const RunResult multistep = run(*vdpol, bdf, 0, 2, presetX0("vdpol-testset"), traj);
        QCOMPARE(multistep.status, RunStatus::MaxSteps);
        QVERIFY2(multistep.message.find("bdf works to rtol' = ") != std::string::npos &&
                     multistep.message.find(" for 1e-08 asked") != std::string::npos &&
                     multistep.message.find("(rodas4)") == std::string::npos,
                 multistep.message.c_str());
        def.method = "rodas4";
        const RunResult plain = run(*vdpol, def, 0, 2, presetX0("vdpol-testset"), traj);
        QCOMPARE(plain.status, RunStatus::MaxSteps);
        QVERIFY2(plain.message.find("works to") == std::string::npos, plain.message.c_str());
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestRosenbrock)
#include "test_rosenbrock.moc"
