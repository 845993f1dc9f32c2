// The work–precision runner: each fixed-step method's order is recovered from its sweep against
// the exact solution (METHODS.md §2), adaptive errors fall with the tolerance, failed points are
// kept with their status, and the reference is computed once — a tight solve where there is no
// closed form.

#include "fieldlab/methods.h"
#include "fieldlab/order_fit.h"
#include "fieldlab/presets.h"
#include "fieldlab/work_precision.h"

#include <QDebug>
#include <QTest>

#include <cmath>

Q_DECLARE_METATYPE(fieldlab::Tolerance)

namespace fieldlab {

namespace {

Vector vec2(double a, double b)
{
    Vector v(2);
    v << a, b;
    return v;
}

InitialValueProblem ivp(double t1, const Vector &x0)
{
    InitialValueProblem p;
    p.t0 = 0;
    p.t1 = t1;
    p.x0 = x0;
    return p;
}

WorkPrecisionMethod fixedMethod(const std::string &name, double from, double to, int count)
{
    WorkPrecisionMethod m;
    m.solver.method = name;
    m.solver.adaptive = false;
    m.sweep = {from, to, count};
    m.extend = false; // exactly the sweep asked for: these tests count its points
    return m;
}

} // namespace

class TestWorkPrecision : public QObject {
    Q_OBJECT

private slots:
    void sweepValues_data()
    {
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("to");
        QTest::addColumn<int>("count");
        QTest::newRow("halvings") << 0.1 << 0.00625 << 5;
        QTest::newRow("tolerances") << 1e-3 << 1e-9 << 7;
        QTest::newRow("single") << 0.5 << 0.5 << 1;
    }
    void sweepValues()
    {
        QFETCH(double, from);
        QFETCH(double, to);
        QFETCH(int, count);
        const auto values = fieldlab::sweepValues({from, to, count});
        QCOMPARE(int(values.size()), count);
        QCOMPARE(values.front(), from);
        QCOMPARE(values.back(), to);
        for (std::size_t i = 1; i < values.size(); ++i)
            QVERIFY(std::abs(values[i] / values[i - 1] - values[1] / values[0]) < 1e-9);
    }

    // The sweep through an integrator's own setting v (the analysis dock's and bench's default):
    // fixed h from 4v to v/8 by halves, v the third of 6 points; a tolerance in 7 points a decade
    // apart down to max(10⁻³·v, 10⁻⁹); nothing for a setting that is not positive.
    void sweepAround_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("h");
        QTest::addColumn<Tolerance>("tolerance");
        QTest::addColumn<double>("setting"); // currentSetting
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("to");
        QTest::addColumn<int>("count");
        const Tolerance mixed = Tolerance::mixed(1e-6, 1e-6);
        QTest::newRow("rk4 h 0.1") << "rk4" << false << 0.1 << mixed << 0.1 << 0.4 << 0.0125 << 6;
        QTest::newRow("euler h 0.004") << "euler" << false << 0.004 << mixed << 0.004 << 0.016 << 0.0005 << 6;
        QTest::newRow("dopri5 rtol 1e-4") << "dopri5" << true << 0.01 << Tolerance::mixed(1e-8, 1e-4) << 1e-4 << 1e-1
                                          << 1e-7 << 7;
        QTest::newRow("bs23 absolute 1e-2") << "bs23" << true << 0.01 << Tolerance::absolute(1e-2) << 1e-2 << 1e1
                                            << 1e-5 << 7;
        QTest::newRow("dopri5 rtol 0: atol") << "dopri5" << true << 0.01 << Tolerance::mixed(1e-5, 0) << 1e-5 << 1e-2
                                             << 1e-8 << 7;
        // radau5 has no fixed mode: adaptive whatever the flag says, so its tolerance is swept.
        QTest::newRow("radau5 rtol 1e-3") << "radau5" << false << 0.01 << Tolerance::mixed(1e-3, 1e-3) << 1e-3 << 1.0
                                          << 1e-6 << 7;
        // 10⁻³·v below 10⁻⁹: the floor.
        QTest::newRow("dopri5 rtol 1e-8: floor") << "dopri5" << true << 0.01 << Tolerance::mixed(1e-8, 1e-8) << 1e-8
                                                 << 1e-3 << 1e-9 << 7;
        QTest::newRow("dopri5 absolute 1e-12: floor") << "dopri5" << true << 0.01 << Tolerance::absolute(1e-12) << 1e-12
                                                      << 1e-3 << 1e-9 << 7;
        QTest::newRow("rk4 h 0") << "rk4" << false << 0.0 << mixed << 0.0 << 0.0 << 0.0 << 0;
        QTest::newRow("rk4 h -0.1") << "rk4" << false << -0.1 << mixed << -0.1 << 0.0 << 0.0 << 0;
        QTest::newRow("rk4 h NaN") << "rk4" << false << std::nan("") << mixed << std::nan("") << 0.0 << 0.0 << 0;
        QTest::newRow("dopri5 absolute 0") << "dopri5" << true << 0.01 << Tolerance::absolute(0) << 0.0 << 0.0 << 0.0 << 0;
        QTest::newRow("dopri5 rtol 0 atol -1") << "dopri5" << true << 0.01 << Tolerance::mixed(-1, 0) << -1.0 << 0.0
                                               << 0.0 << 0;
    }
    void sweepAround()
    {
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(double, h);
        QFETCH(Tolerance, tolerance);
        QFETCH(double, setting);
        QFETCH(double, from);
        QFETCH(double, to);
        QFETCH(int, count);
        SolverDef solver;
        solver.method = method.toStdString();
        solver.adaptive = adaptive;
        solver.h = h;
        solver.tolerance = tolerance;
        const double current = currentSetting(solver);
        QVERIFY2(current == setting || (std::isnan(current) && std::isnan(setting)), qPrintable(QString::number(current)));
        const SweepDef sweep = fieldlab::sweepAround(solver);
        QCOMPARE(sweep.count, count);
        // Relative 1e-12: the bounds are v times a power of ten or of two, a rounding or two.
        QVERIFY2(std::abs(sweep.from - from) <= 1e-12 * from, qPrintable(QString::number(sweep.from, 'g', 17)));
        QVERIFY2(std::abs(sweep.to - to) <= 1e-12 * to, qPrintable(QString::number(sweep.to, 'g', 17)));
        const std::vector<double> values = fieldlab::sweepValues(sweep);
        QCOMPARE(int(values.size()), count);
        if (count == 0)
            return;
        const double ratio = isAdaptive(solver) ? 0.1 : 0.5;
        for (std::size_t i = 1; i < values.size(); ++i)
            QVERIFY2(std::abs(values[i] / values[i - 1] - ratio) < 1e-12, qPrintable(QString::number(values[i], 'g', 17)));
        if (!isAdaptive(solver))
            QVERIFY(std::abs(values[2] - setting) <= 1e-12 * setting); // h itself, the third point
    }

    void defaultSweepHasFivePoints()
    {
        auto system = makePreset("harmonic");
        WorkPrecisionDef def;
        WorkPrecisionMethod rk4;
        rk4.solver.method = "rk4";
        WorkPrecisionMethod dopri5;
        dopri5.solver.method = "dopri5";
        dopri5.solver.adaptive = true;
        def.methods = {rk4, dopri5};
        const auto result = runWorkPrecision(*system, ivp(5, vec2(1, 0)), def);
        int counts[2] = {0, 0};
        for (const auto &p : result.points)
            ++counts[p.methodIndex];
        QVERIFY(counts[0] >= 5);
        QVERIFY(counts[1] >= 5);
        QCOMPARE(result.reference, std::string("exact"));
    }

    void recoversOrder_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("order");
        QTest::addColumn<double>("h0");
        // h0 as in tests/core/test_orders.cpp: the five steps h0 … h0/16 sit in the asymptotic range.
        QTest::newRow("harmonic euler") << "harmonic" << "euler" << 1.0 << 0.02;
        QTest::newRow("harmonic midpoint") << "harmonic" << "midpoint" << 2.0 << 0.1;
        QTest::newRow("harmonic rk4") << "harmonic" << "rk4" << 4.0 << 0.2;
        QTest::newRow("harmonic implicit-midpoint") << "harmonic" << "implicit-midpoint" << 2.0 << 0.1;
        QTest::newRow("rotation euler") << "rotation" << "euler" << 1.0 << 0.02;
        QTest::newRow("rotation midpoint") << "rotation" << "midpoint" << 2.0 << 0.1;
        QTest::newRow("rotation rk4") << "rotation" << "rk4" << 4.0 << 0.2;
        QTest::newRow("rotation implicit-midpoint") << "rotation" << "implicit-midpoint" << 2.0 << 0.1;
    }
    void recoversOrder()
    {
        QFETCH(QString, problem);
        QFETCH(QString, method);
        QFETCH(double, order);
        QFETCH(double, h0);
        auto system = makePreset(problem.toStdString());
        WorkPrecisionDef def;
        def.frameInterval = 0.5;
        def.methods = {fixedMethod(method.toStdString(), h0, h0 / 16, 5)};
        const auto result = runWorkPrecision(*system, ivp(10, vec2(1, 0)), def);
        QCOMPARE(result.reference, std::string("exact"));
        QCOMPARE(result.referenceSolves, 1);
        QCOMPARE(int(result.points.size()), 5);
        for (const auto &p : result.points) {
            QVERIFY2(p.ok(), p.message.c_str());
            QVERIFY(p.maxError >= p.finalError);
            QVERIFY(p.fEvals > 0);
        }
        const auto fits = fitOrders(result);
        QCOMPARE(int(fits.size()), 1);
        QVERIFY(fits[0].asymptotic);
        QVERIFY(fits[0].pointsUsed >= kMinimumStretch);
        QCOMPARE(fits[0].nominalOrder, int(order));
        qInfo().noquote() << problem << method << "measured order" << fits[0].order;
        QVERIFY2(std::abs(fits[0].order - order) <= 0.2, qPrintable(QString::number(fits[0].order)));
    }

    void adaptiveErrorFallsWithTolerance_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QString>("method");
        QTest::newRow("harmonic dopri5") << "harmonic" << "dopri5";
        QTest::newRow("rotation dopri5") << "rotation" << "dopri5";
    }
    void adaptiveErrorFallsWithTolerance()
    {
        QFETCH(QString, problem);
        QFETCH(QString, method);
        auto system = makePreset(problem.toStdString());
        WorkPrecisionDef def;
        WorkPrecisionMethod m;
        m.solver.method = method.toStdString();
        m.solver.adaptive = true;
        m.sweep = {1e-3, 1e-9, 4};
        m.extend = false;
        def.methods = {m};
        const auto result = runWorkPrecision(*system, ivp(10, vec2(1, 0)), def);
        QCOMPARE(int(result.points.size()), 4);
        for (std::size_t i = 0; i < result.points.size(); ++i) {
            const auto &p = result.points[i];
            QVERIFY2(p.ok(), p.message.c_str());
            QVERIFY(p.adaptive);
            QVERIFY(p.maxError >= p.finalError);
            if (i > 0) {
                QVERIFY(p.finalError < result.points[i - 1].finalError);
                QVERIFY(p.fEvals > result.points[i - 1].fEvals);
            }
        }
        // Four points fit against 1/(f evaluations): three slopes, an order only if they agree.
        const auto fits = fitOrders(result);
        QCOMPARE(int(fits.size()), 1);
        QVERIFY(fits[0].adaptive);
        QVERIFY(!fits[0].asymptotic || std::abs(fits[0].order - 5) <= 0.3);
    }

    void failedPointIsKept_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("k");
        QTest::addColumn<double>("h");
        QTest::addColumn<qint64>("maxSteps");
        QTest::addColumn<int>("status");
        // Euler at h = 10/k > 2/k on decay: |1 − kh| = 9 per step, overflows within the 500 steps.
        QTest::newRow("euler beyond 2/k") << "euler" << 1000.0 << 0.01 << qint64(1000000)
                                          << int(RunStatus::NonFinite);
        QTest::newRow("max steps") << "rk4" << 1.0 << 0.001 << qint64(100) << int(RunStatus::MaxSteps);
    }
    void failedPointIsKept()
    {
        QFETCH(QString, method);
        QFETCH(double, k);
        QFETCH(double, h);
        QFETCH(qint64, maxSteps);
        QFETCH(int, status);
        auto system = makePreset("decay", {{"k", k}});
        WorkPrecisionDef def;
        WorkPrecisionMethod failing = fixedMethod(method.toStdString(), h, h, 1);
        failing.solver.maxSteps = maxSteps;
        WorkPrecisionMethod fine = fixedMethod("implicit-euler", 0.01, 0.005, 2);
        def.methods = {failing, fine};
        Vector x0(1);
        x0 << 1;
        const auto result = runWorkPrecision(*system, ivp(5, x0), def);
        QCOMPARE(int(result.points.size()), 3);
        const auto &bad = result.points[0];
        QCOMPARE(int(bad.status), status);
        QVERIFY(!bad.ok());
        QVERIFY(!bad.message.empty());
        QVERIFY(std::isinf(bad.finalError));
        QVERIFY(bad.maxError >= bad.finalError);
        QVERIFY(result.points[1].ok());
        QVERIFY(result.points[2].ok());
        const auto fits = fitOrders(result);
        QCOMPARE(int(fits.size()), 2);
        QCOMPARE(fits[0].pointsUsed, 0);
        QVERIFY(!fits[0].asymptotic);
        QVERIFY(std::isnan(fits[0].order));
        QCOMPARE(int(fits[0].verdicts[0]), int(FitVerdict::Failed));
    }

    void referenceSolveWithoutClosedForm()
    {
        auto system = makePreset("van-der-pol", {{"mu", 1.0}});
        WorkPrecisionDef def;
        def.frameInterval = 0.25;
        WorkPrecisionMethod dopri5;
        dopri5.solver.method = "dopri5";
        dopri5.solver.adaptive = true;
        dopri5.sweep = {1e-3, 1e-7, 3};
        dopri5.extend = false;
        def.methods = {fixedMethod("rk4", 0.05, 0.00625, 4), dopri5};
        const auto result = runWorkPrecision(*system, ivp(10, vec2(2, 0)), def);
        QCOMPARE(result.referenceSolves, 3); // the reference and its checks at 10 and 100 × its tolerance
        QVERIFY(result.referenceFinalError > 0);
        QVERIFY(result.referenceOk);
        QVERIFY2(result.reference.find("dopri5") != std::string::npos, result.reference.c_str());
        QCOMPARE(int(result.points.size()), 7);
        for (std::size_t i = 0; i < result.points.size(); ++i) {
            const auto &p = result.points[i];
            QVERIFY2(p.ok(), p.message.c_str());
            QVERIFY(p.maxError >= p.finalError);
            QVERIFY(p.finalError > 0);
            QVERIFY(p.wallSeconds >= 0);
            if (i != 0 && i != 4)
                QVERIFY(p.finalError < result.points[i - 1].finalError);
        }
        const auto fits = fitOrders(result);
        QCOMPARE(int(fits.size()), 2);
        qInfo() << "van der Pol rk4 measured order" << fits[0].order;
        QVERIFY(fits[0].asymptotic);
        QVERIFY(std::abs(fits[0].order - 4) <= 0.3);
    }

    void implicitCountsJacobians()
    {
        auto system = makePreset("van-der-pol", {{"mu", 1.0}});
        WorkPrecisionDef def;
        WorkPrecisionMethod radau;
        radau.solver.method = "radau5";
        radau.solver.adaptive = true;
        radau.sweep = {1e-4, 1e-6, 2};
        radau.extend = false;
        def.methods = {fixedMethod("implicit-midpoint", 0.05, 0.05, 1), radau};
        def.repeats = 3;
        const auto result = runWorkPrecision(*system, ivp(5, vec2(2, 0)), def);
        QCOMPARE(int(result.points.size()), 3);
        for (const auto &p : result.points) {
            QVERIFY2(p.ok(), p.message.c_str());
            QVERIFY(p.jacobianEvals > 0);
            QVERIFY(p.luDecompositions > 0);
            QVERIFY(p.wallSeconds > 0);
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestWorkPrecision)
#include "test_work_precision.moc"
