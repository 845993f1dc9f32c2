// A field that keeps the non-negative orthant (concentrations, populations) is recognised from its
// formula, and an adaptive run started in the orthant stays within the tolerance of it: a step that
// leaves it by more is rejected (after Shampine, Sandu & Thompson, "Non-negative solutions of
// ODEs", 2005), and a run that cannot stay says so. Before, radau5 on Robertson at rtol 1e-2 /
// atol 1e-6 let y1 cross 0 near t = 2.7e10, where the exact flow blows up, and ended "ok" at
// y1 = −2.5e7.

#include "support.h"

#include "fieldlab/symbolic_jacobian.h"

#include <QTest>

namespace fieldlab {

using namespace fieldlab::testing;

class TestOrthant : public QObject {
    Q_OBJECT

private slots:
    void recognised_data()
    {
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("c");
        QTest::addColumn<bool>("keeps");
        const QStringList xy{"x", "y"};
        // fᵢ on the face xᵢ = 0 must be a polynomial with coefficients ≥ 0 in the other variables.
        QTest::newRow("mass action (Robertson)") << QStringList{"a", "b", "d"}
                                                 << "-0.04*a + 1e4*b*d, 0.04*a - 1e4*b*d - 3e7*b^2, 3e7*b^2" << 0.0 << true;
        QTest::newRow("Lotka-Volterra") << xy << "x*(1 - y), y*(x - 1)" << 0.0 << true;
        QTest::newRow("inflow") << xy << "c + x^2*y - 4*x, 3*x - x^2*y" << 1.0 << true;
        QTest::newRow("outflow at the face") << xy << "c + x^2*y - 4*x, 3*x - x^2*y" << -1.0 << false;
        QTest::newRow("decay") << QStringList{"x"} << "-c*x" << 2.0 << true;
        QTest::newRow("rotation") << xy << "-y, x" << 0.0 << false;
        QTest::newRow("a constant push out") << QStringList{"x"} << "-1" << 0.0 << false;
        QTest::newRow("time on the face") << xy << "t*y, x" << 0.0 << false;
        QTest::newRow("not shown: a function") << xy << "exp(y), x" << 0.0 << false;
        QTest::newRow("a product of faces") << xy << "x*y - x, c*(x + 1)^3 - y" << 0.5 << true;
        QTest::newRow("too large to expand") << xy << "(x + y + 1)^400, x" << 0.0 << false;
    }

    void recognised()
    {
        QFETCH(QStringList, variables);
        QFETCH(QString, rhs);
        QFETCH(double, c);
        QFETCH(bool, keeps);
        ExpressionDef def;
        def.variables.clear();
        for (const QString &v : variables)
            def.variables.push_back(v.toStdString());
        def.rhs = splitComponents(rhs.toStdString());
        if (rhs.contains('c'))
            def.parameters = {{"c", c}};
        QCOMPARE(ExpressionSystem(def).keepsNonNegative(), keeps);
    }

    void presetsFromTheirFormula_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<bool>("keeps");
        for (const char *p : {"robertson", "lotka-volterra", "brusselator", "decay", "saddle", "stiff-drift"})
            QTest::newRow(p) << QString::fromLatin1(p) << true;
        for (const char *p : {"rotation", "van-der-pol", "harmonic", "pendulum", "arenstorf", "spiral-sink"})
            QTest::newRow(p) << QString::fromLatin1(p) << false;
    }

    void presetsFromTheirFormula()
    {
        QFETCH(QString, preset);
        QFETCH(bool, keeps);
        QCOMPARE(makePreset(preset.toStdString())->keepsNonNegative(), keeps);
        QCOMPARE(ExpressionSystem(expressionOfPreset(preset.toStdString())).keepsNonNegative(), keeps);
    }

    void robertsonStaysNonNegative_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("rtol");
        for (const char *method : {"radau5", "implicit-euler"})
            for (double rtol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
                if (QByteArray(method) == "implicit-euler" && rtol < 1e-6)
                    continue; // order 1: 1e7 steps and more
                QTest::newRow(qPrintable(QStringLiteral("%1 rtol %2").arg(method).arg(rtol))) << method << rtol;
            }
    }

    void robertsonStaysNonNegative()
    {
        // Typed Robertson to t = 1e11 at atol = 1e-4·rtol: either the run is ok, every sample is
        // ≥ −2√3·atol (the scaled RMS norm of the negative parts is at most 1: each at most
        // √n·(atol + rtol·|yᵢ|)), y1 + y2 + y3 = 1 to 10·rtol and y1(1e11) is the published value;
        // or it stops and says that it left the orthant.
        QFETCH(QString, method);
        QFETCH(double, rtol);
        const double atol = 1e-4 * rtol;
        const ExpressionSystem typed(expressionOfPreset("robertson"));
        QVERIFY(typed.keepsNonNegative());
        Trajectory traj;
        const RunResult result = run(typed, adaptiveDef(method, Tolerance::mixed(atol, rtol)), 0, 1e11,
                                     presetX0("robertson"), traj);
        double lowest = 0;
        for (std::size_t k = 0; k < traj.size(); ++k)
            lowest = std::min(lowest, traj.state(k).minCoeff());
        qInfo().noquote() << QStringLiteral("%1 rtol %2: %3 + %4 steps, lowest yᵢ %5, %6")
                                 .arg(method).arg(rtol).arg(result.stats.accepted).arg(result.stats.rejected)
                                 .arg(lowest).arg(QString::fromStdString(result.message));
        if (result.status != RunStatus::Ok) {
            QVERIFY2(QString::fromStdString(result.message).contains(QStringLiteral("left x ≥ 0")), result.message.c_str());
            return;
        }
        for (std::size_t k = 0; k < traj.size(); ++k) {
            const Vector y = traj.state(k);
            QVERIFY2(y.minCoeff() >= -2 * std::sqrt(3.0) * atol,
                     msg(QStringLiteral("y = (%1, %2, %3) at t = %4").arg(y[0]).arg(y[1]).arg(y[2]).arg(traj.times[k])));
            QVERIFY2(std::abs(y.sum() - 1) <= 10 * rtol,
                     msg(QStringLiteral("mass %1 at t = %2").arg(y.sum(), 0, 'g', 12).arg(traj.times[k])));
        }
        // The end is Robertson's at t = 1e11 (Hairer & Wanner): y1 = 2.083e-8, y3 = 1 − y1.
        const Vector end = lastState(traj);
        QVERIFY2(std::abs(end[0] - kRobertsonEnd[0]) <= 10 * (atol + rtol * kRobertsonEnd[0]),
                 msg(QStringLiteral("y1(1e11) = %1").arg(end[0])));
    }

    void otherFieldsLeaveTheOrthant()
    {
        // dx/dt = −1 leaves the orthant, as it should: x(2) = −1, nothing rejected for it.
        ExpressionDef def;
        def.variables = {"x"};
        def.rhs = {"-1"};
        const ExpressionSystem system(def);
        QVERIFY(!system.keepsNonNegative());
        Trajectory traj;
        const RunResult result = run(system, adaptiveDef("dopri5", Tolerance::mixed(1e-8, 1e-8)), 0, 2, vec({1}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QVERIFY(std::abs(lastState(traj)[0] + 1) <= 1e-12);
    }

    void backwardInTimeIsLeftAlone()
    {
        // x' = 1 − x keeps x ≥ 0 forward in time, not backward: from x0 = 0.5 the solution
        // 1 − 0.5·e^{−t} is 1 − 0.5e² < 0 at t = −2, and the run goes there.
        ExpressionDef def;
        def.variables = {"x"};
        def.rhs = {"1 - x"};
        const ExpressionSystem system(def);
        QVERIFY(system.keepsNonNegative());
        Trajectory traj;
        const RunResult result = run(system, adaptiveDef("dopri5", Tolerance::mixed(1e-9, 1e-9)), 0, -2, vec({0.5}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QVERIFY(std::abs(lastState(traj)[0] - (1 - 0.5 * std::exp(2.0))) <= 1e-7);
    }

    void leavingIsNamed()
    {
        // Robertson at rtol 1e-2 / atol 1e-6 cannot stay (y1 ≈ 2e-8 is below what atol resolves):
        // the run stops and says where and why, not "ok" at y1 = −2.5e7.
        const ExpressionSystem typed(expressionOfPreset("robertson"));
        Trajectory traj;
        const RunResult result = run(typed, adaptiveDef("radau5", Tolerance::mixed(1e-6, 1e-2)), 0, 1e11,
                                     presetX0("robertson"), traj);
        QCOMPARE(result.status, RunStatus::StepUnderflow);
        QVERIFY2(QString::fromStdString(result.message).contains(QStringLiteral("left x ≥ 0")), result.message.c_str());
        QVERIFY2(QString::fromStdString(result.message).contains(QStringLiteral("lower atol")), result.message.c_str());
        QVERIFY(result.tEnd > 1e10 && result.tEnd < 1e11);
    }

    void aStartOutsideIsLeftAlone()
    {
        // The orthant is invariant, not attracting: from x0 = (−1, 1) Lotka–Volterra is run as typed.
        const auto system = makePreset("lotka-volterra");
        Trajectory traj;
        const RunResult result =
            run(*system, adaptiveDef("dopri5", Tolerance::mixed(1e-8, 1e-8)), 0, 1, vec({-1, 1}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QVERIFY(lastState(traj)[0] < 0);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestOrthant)
#include "test_orthant.moc"
