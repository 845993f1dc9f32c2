// When things go wrong (METHODS.md §3, §7, §9): every early stop has its own status and is never
// dressed up as Ok. NaN never passes as a good error estimate; a solution that leaves the domain of
// f or blows up ends at the place it happens; bounds, cancellation and bad settings are reported
// with their own status and a message that names the culprit.

#include "support.h"

#include "fieldlab/step_controller.h"
#include "fieldlab/tolerance.h"

#include <QTest>

#include <atomic>
#include <thread>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// dx/dt = 1 where x ≤ 1; NaN beyond. The exact solution x = x0 + t leaves the domain of f at
/// t = 1 − x0 and has no continuation: no run may claim to have reached t1 past that.
class DomainEdgeSystem final : public System {
public:
    int dimension() const override { return 1; }
    void evaluate(double, const Vector &x, Vector &dxdt) const override
    {
        dxdt[0] = x[0] <= 1.0 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
    }
    bool hasJacobian() const override { return true; }
    void jacobian(double, const Vector &x, Matrix &J) const override
    {
        J(0, 0) = x[0] <= 1.0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    }
    std::unique_ptr<System> clone() const override { return std::make_unique<DomainEdgeSystem>(); }
};

std::unique_ptr<System> typedField(const char *rhs)
{
    ExpressionDef def;
    def.variables = {"x"};
    def.rhs = {rhs};
    return std::make_unique<ExpressionSystem>(def);
}

/// Counts samples and can pull the cancel flag after a given number of them.
class CancellingObserver final : public Observer {
public:
    CancellingObserver(RunControl &control, std::int64_t cancelAfter) : m_control(control), m_cancelAfter(cancelAfter) {}
    void onSample(double t, const Vector &) override
    {
        last = t;
        if (++samples >= m_cancelAfter)
            m_control.cancel = true;
    }
    std::atomic<std::int64_t> samples{0};
    double last = NAN;

private:
    RunControl &m_control;
    std::int64_t m_cancelAfter;
};

bool endedEarly(RunStatus s) { return s == RunStatus::NonFinite || s == RunStatus::StepUnderflow; }

} // namespace

class TestFaults : public QObject {
    Q_OBJECT

private slots:
    void nonFiniteEstimateIsRejected()
    {
        // odeint-v2#79: NaN <= 1 is false, but so is NaN > 1; a controller that tests "err > 1"
        // accepts NaN. The norm must turn any non-finite estimate into +∞ …
        const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
        const Vector x = vec({1.0, 2.0});
        for (const Tolerance &tol : {Tolerance::absolute(1e-6), Tolerance::mixed(1e-6, 1e-6)}) {
            QCOMPARE(tol.errorNorm(vec({nan, 0.0}), x, x), inf);
            QCOMPARE(tol.errorNorm(vec({0.0, inf}), x, x), inf);
        }
        // … and the controller must reject +∞ and NaN alike, shrinking by the minimum factor, and
        // call it an underflow only once |h| is already at hmin.
        StepControllerDef def;
        def.hmin = 1e-6;
        StepController controller(def, 4);
        for (double bad : {nan, inf}) {
            const StepController::Decision d = controller.decide(bad, 0.5);
            QVERIFY(!d.accepted);
            QVERIFY(!d.underflow);
            QCOMPARE(d.hNext, 0.5 * def.minFactor);
            const StepController::Decision pinned = controller.decide(bad, -1e-6);
            QVERIFY(!pinned.accepted);
            QVERIFY(pinned.underflow);
            QCOMPARE(pinned.hNext, -1e-6);
        }
    }

    void leavingTheDomainOfF_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("field");
        for (const char *m : adaptiveMethods()) {
            QTest::newRow(qPrintable(QStringLiteral("%1 compiled").arg(m))) << QString::fromLatin1(m) << "compiled";
            QTest::newRow(qPrintable(QStringLiteral("%1 typed").arg(m))) << QString::fromLatin1(m) << "typed";
        }
    }

    void leavingTheDomainOfF()
    {
        // f = 1 while x ≤ 1, NaN beyond (compiled, with an analytic Jacobian; and typed as
        // 1 + 0·sqrt(1 − x), whose symbolic Jacobian is 0). From x0 = 0 the
        // solution reaches the edge at t = 1. Every attempt that samples f beyond the edge gets
        // a NaN estimate: rejected, h shrinks, and the run must end NonFinite or StepUnderflow
        // close to t = 1, with every sample finite and every accepted step's error ≤ 1.
        QFETCH(QString, method);
        QFETCH(QString, field);
        std::unique_ptr<System> system;
        if (field == QLatin1String("compiled"))
            system = std::make_unique<DomainEdgeSystem>();
        else
            system = typedField("1 + 0*sqrt(1 - x)");
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(*system, adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)), 0, 2, vec({0.0}), traj, output);
        QVERIFY2(endedEarly(result.status), msg(QStringLiteral("%1 (%2) ended %3: %4")
                                                    .arg(method, field, runStatusName(result.status), result.message.c_str())));
        // Near the edge: not before it (a method may stop one finite-difference increment short
        // of it, ~1e-8), and not far past it (a method whose stages all stayed inside may have
        // stepped over the edge once, blind, but never twice: the next step samples f beyond it).
        QVERIFY2(result.tEnd >= 1 - 1e-6 && result.tEnd <= 1.1, msg(QStringLiteral("tEnd = %1").arg(result.tEnd, 0, 'g', 12)));
        QVERIFY2(result.status == RunStatus::NonFinite && result.message.find("the field is not finite") == 0 &&
                     result.message.find(": f[0] = nan") != std::string::npos,
                 result.message.c_str());
        for (double v : traj.states)
            QVERIFY2(std::isfinite(v), "a non-finite sample was emitted");
        for (const StepRecord &s : traj.steps)
            if (s.accepted)
                QVERIFY2(std::isfinite(s.errorNorm) && s.errorNorm <= 1,
                         msg(QStringLiteral("accepted a step with error norm %1 at t = %2").arg(s.errorNorm).arg(s.t)));
    }

    void fixedStepIntoNaN()
    {
        // Fixed steps cannot shrink: RK4 at h = 0.3 samples x = 0.9 + 0.15 > 1 in the fourth
        // step and must stop there, NonFinite, with the last good state at t = 0.9.
        DomainEdgeSystem system;
        Trajectory traj;
        const RunResult result = run(system, fixedDef("rk4", 0.3), 0, 2, vec({0.0}), traj);
        QCOMPARE(result.status, RunStatus::NonFinite);
        QVERIFY2(std::abs(result.tEnd - 0.9) <= 1e-12, msg(QStringLiteral("tEnd = %1").arg(result.tEnd, 0, 'g', 17)));
        QCOMPARE(result.stats.accepted, std::int64_t(3));
        QCOMPARE(int(traj.size()), 4);
        QVERIFY(std::isfinite(traj.states.back()));
    }

    void jumpNeverReached()
    {
        // The example of the issue, x' = sign(x) from x0 = −1, never meets its jump: x' = −1 for
        // x < 0, so x = −1 − t moves away from 0. f is constant along the solution, every method
        // is exact, and every adaptive method must reach t = 2 with x = −3.
        const auto system = typedField("sign(x)");
        for (const char *m : adaptiveMethods()) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef(m, Tolerance::mixed(1e-6, 1e-6)), 0, 2, vec({-1.0}), traj);
            QVERIFY2(result.status == RunStatus::Ok, msg(QStringLiteral("%1: %2").arg(m, result.message.c_str())));
            QVERIFY2(std::abs(traj.states.back() + 3) <= 1e-9, msg(QStringLiteral("%1: x(2) = %2").arg(m).arg(traj.states.back(), 0, 'g', 16)));
        }
    }

    void blowUpIsDiagnosed_data()
    {
        // Closed-form blow-ups: x' = x² from x0 blows up at t* = t0 + 1/x0 (x = x0/(1 − x0(t − t0)));
        // x' = 1 + x² from 0 at t* = π/2 (x = tan t); x' = x² from x0 = −1 backward, at t* = −1.
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("tStar");
        for (const char *m : adaptiveMethods()) {
            QTest::newRow(qPrintable(QStringLiteral("%1 x^2 from 1").arg(m))) << QString::fromLatin1(m) << "x^2" << 1.0 << 2.0 << 1.0;
            QTest::newRow(qPrintable(QStringLiteral("%1 x^2 from 4").arg(m))) << QString::fromLatin1(m) << "x^2" << 4.0 << 2.0 << 0.25;
            QTest::newRow(qPrintable(QStringLiteral("%1 1+x^2 from 0").arg(m))) << QString::fromLatin1(m) << "1 + x^2" << 0.0 << 2.0
                                                                                 << M_PI / 2;
            QTest::newRow(qPrintable(QStringLiteral("%1 x^2 from -1 backward").arg(m)))
                << QString::fromLatin1(m) << "x^2" << -1.0 << -2.0 << -1.0;
        }
    }

    void blowUpIsDiagnosed()
    {
        // With a relative tolerance h shrinks like the distance to the singularity until it is
        // pinned at hmin: StepUnderflow, diagnosed as a blow-up ("|x| grows without bound as h
        // shrinks"), not blamed on stiffness, at a t close to t*. Order-1 methods misjudge the
        // blow-up time by O(tol^{1/2}) ≈ 1e-3; the others (order ≥ 2 at tol 1e-8) within 1e-5.
        QFETCH(QString, method);
        QFETCH(QString, rhs);
        QFETCH(double, x0);
        QFETCH(double, t1);
        QFETCH(double, tStar);
        const auto system = typedField(qPrintable(rhs));
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8)), 0, t1, vec({x0}), traj);
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(result.status == RunStatus::StepUnderflow,
                 msg(QStringLiteral("%1 ended %2: %3").arg(method, runStatusName(result.status), message)));
        const int order = findMethod(method.toStdString())->order;
        const double slack = order == 1 ? 1e-2 : 1e-5;
        QVERIFY2(std::abs(result.tEnd - tStar) <= slack,
                 msg(QStringLiteral("tEnd = %1, t* = %2").arg(result.tEnd, 0, 'g', 12).arg(tStar, 0, 'g', 12)));
        QVERIFY2(std::isfinite(traj.states.back()) && std::abs(traj.states.back()) > 1e6,
                 msg(QStringLiteral("x(tEnd) = %1").arg(traj.states.back())));
        // The message says where, as the run ended: "near t = <tEnd to 6 digits> (|x| = …)".
        const QString expected = QStringLiteral("the solution blows up near t = %1 (|x| = ").arg(result.tEnd, 0, 'g', 6);
        QVERIFY2(message.startsWith(expected), msg(QStringLiteral("'%1' does not start '%2'").arg(message, expected)));
    }

    void fieldNotFiniteAtTheStart_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        for (const char *m : adaptiveMethods()) {
            QTest::newRow(qPrintable(QStringLiteral("%1 adaptive").arg(m))) << QString::fromLatin1(m) << true;
            if (QLatin1String(m) != QLatin1String("radau5"))
                QTest::newRow(qPrintable(QStringLiteral("%1 fixed").arg(m))) << QString::fromLatin1(m) << false;
        }
    }

    void fieldNotFiniteAtTheStart()
    {
        // f = sqrt(−1 − x²) is NaN everywhere: the run ends NonFinite at t0 without a step, and the
        // message says where and which component, not "step size fell to hmin". An explicit
        // adaptive run sees it in f(t0, x0) of its starting-step estimate and makes no attempt.
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        const auto system = typedField("sqrt(-1 - x^2)");
        const SolverDef def = adaptive ? adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)) : fixedDef(method, 0.1);
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(*system, def, 0, 1, vec({0.0}), traj, output);
        QVERIFY2(result.status == RunStatus::NonFinite,
                 msg(QStringLiteral("ended %1: %2").arg(runStatusName(result.status), result.message.c_str())));
        QCOMPARE(result.message, std::string("the field is not finite at t = 0, x = (0): f[0] = nan"));
        QCOMPARE(result.tEnd, 0.0);
        QCOMPARE(result.stats.accepted, std::int64_t(0));
        QCOMPARE(int(traj.size()), 1);
        if (adaptive && !findMethod(method.toStdString())->implicit) {
            QCOMPARE(result.stats.fEvals, std::int64_t(1)); // f(t0, x0), nothing more
            QCOMPARE(int(traj.steps.size()), 0);           // no attempt
        }
    }

    void fieldNotFiniteInPartOfThePlane_data()
    {
        QTest::addColumn<QString>("method");
        for (const char *m : adaptiveMethods())
            QTest::newRow(m) << QString::fromLatin1(m);
    }

    void fieldNotFiniteInPartOfThePlane()
    {
        // x' = −1, y' = sqrt(x) from (1, 0): x = 1 − t reaches the edge x = 0 of the domain of
        // f[1] at t = 1. The run ends NonFinite close to t = 1 with the place and the component.
        QFETCH(QString, method);
        ExpressionDef def;
        def.variables = {"x", "y"};
        def.rhs = {"-1", "sqrt(x)"};
        const ExpressionSystem system(def);
        Trajectory traj;
        const RunResult result = run(system, adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)), 0, 2, vec({1.0, 0.0}), traj);
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(result.status == RunStatus::NonFinite,
                 msg(QStringLiteral("ended %1: %2").arg(runStatusName(result.status), message)));
        QVERIFY2(message.startsWith(QLatin1String("the field is not finite at t = ")) &&
                     message.contains(QLatin1String(": f[1] = nan")),
                 msg(message));
        QVERIFY2(result.tEnd >= 1 - 1e-6 && result.tEnd <= 1.1, msg(QStringLiteral("tEnd = %1").arg(result.tEnd, 0, 'g', 12)));
    }

    void timeTooLargeForTheStep_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h"); // 0: adaptive
        QTest::addColumn<double>("t0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<QString>("expected");
        const QString message = QStringLiteral("time too large for this step: t = %1 has a resolution of %2, the step is ");
        QTest::newRow("rk4 at 1e17") << "rk4" << 0.01 << 1e17 << 2e17 << message.arg("1e+17", "16") + "0.01";
        QTest::newRow("rk4 at -1e17 backward") << "rk4" << 0.01 << -1e17 << -2e17 << message.arg("-1e+17", "16") + "0.01";
        QTest::newRow("rk4 at 2^60") << "rk4" << 100.0 << std::ldexp(1.0, 60) << std::ldexp(1.0, 61)
                                     << message.arg("1.15292e+18", "256") + "100";
        // Adaptive runs start at 64 spacings of t0 (1024 at 1e17) and shrink towards the step the
        // field needs (x' = −1000 x: about 1e-3), which the time cannot resolve. (Not radau5: it
        // is L-stable, and its steps of 1024 decay x to 0 within the tolerance.)
        QTest::newRow("dopri5 at 1e17") << "dopri5" << 0.0 << 1e17 << 2e17 << message.arg("1e+17", "16");
        QTest::newRow("rk4 adaptive at 1e17") << "rk4" << 0.0 << 1e17 << 2e17 << message.arg("1e+17", "16");
        QTest::newRow("bs23 at -1e17 backward") << "bs23" << 0.0 << -1e17 << -2e17 << message.arg("-1e+17", "16");
    }

    void timeTooLargeForTheStep()
    {
        // t + h == t: the doubles near t are further apart than the step. Not a stiff field: the
        // message gives the resolution of t (ulp: 16 at 1e17) and the step.
        QFETCH(QString, method);
        QFETCH(double, h);
        QFETCH(double, t0);
        QFETCH(double, t1);
        QFETCH(QString, expected);
        const auto system = typedField(h > 0 ? "1" : "-1000*x");
        const SolverDef def = h > 0 ? fixedDef(method, h) : adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6));
        Trajectory traj;
        const RunResult result = run(*system, def, t0, t1, vec({h > 0 ? 0.0 : 1.0}), traj);
        QCOMPARE(result.status, RunStatus::StepUnderflow);
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(message.startsWith(expected), msg(QStringLiteral("'%1' does not start '%2'").arg(message, expected)));
        if (h > 0) {
            QCOMPARE(message, expected);
            QCOMPARE(result.tEnd, t0);
        } else {
            QVERIFY2(message.endsWith(QLatin1String(" (the steps shrank to it after rejected attempts: the field may be "
                                                    "discontinuous or stiff there)")),
                     msg(message));
            QVERIFY(result.stats.rejected > 0);
        }
        QCOMPARE(timeResolution(1e17), 16.0);
        QCOMPARE(timeResolution(-1e17, -1), 16.0);
    }

    void toleranceBelowTheRoundOffIsNamed()
    {
        // An absolute tolerance is in the units of x, so 1e-300 is not refused up front (x may be
        // that small); against x ≈ 1, whose round-off is about ε, no step meets it, and the
        // message says so instead of blaming the field.
        const auto system = typedField("x");
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef("dopri5", Tolerance::absolute(1e-300)), 0, 1, vec({1.0}), traj);
        QCOMPARE(result.status, RunStatus::StepUnderflow);
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(message.contains(QString::fromUtf8(": the tolerance 1e-300 of x[0] = 1 is below its round-off "
                                                    "(100 ε |x| = 2.22045e-14), no step can meet it")),
                 msg(message));
    }

    void smallestRelativeTolerance_data()
    {
        QTest::addColumn<double>("atol");
        QTest::addColumn<double>("rtol");
        QTest::addColumn<QString>("refusal"); // empty: accepted
        const double eps = std::numeric_limits<double>::epsilon();
        QTest::newRow("rtol 1e-300") << 1e-6 << 1e-300 << "rtol: 1e-300 is below 100 ε = 2.2e-14";
        QTest::newRow("rtol 1e-15") << 0.0 << 1e-15 << "rtol: 1e-15 is below 100 ε = 2.2e-14";
        QTest::newRow("rtol just below 100 ε") << 1e-6 << std::nextafter(100 * eps, 0.0) << "rtol: 2.22e-14 is below 100 ε";
        QTest::newRow("rtol 100 ε") << 1e-6 << 100 * eps << "";
        QTest::newRow("rtol 0, atol 1e-10 (absolute mixed norm)") << 1e-10 << 0.0 << "";
        QTest::newRow("atol 0, rtol 1e-8") << 0.0 << 1e-8 << "";
        QTest::newRow("atol 1e-300, rtol 1e-8") << 1e-300 << 1e-8 << "";
    }

    void smallestRelativeTolerance()
    {
        // rtol < 100 ε asks for digits a double does not have: refused as bad input. rtol = 0
        // (an absolute mixed norm) and any atol ≥ 0 are legitimate: atol is in the units of x.
        QFETCH(double, atol);
        QFETCH(double, rtol);
        QFETCH(QString, refusal);
        const SolverDef def = adaptiveDef("dopri5", Tolerance::mixed(atol, rtol));
        const auto problem = validateSolverDef(def);
        QCOMPARE(problem.has_value(), !refusal.isEmpty());
        if (problem)
            QVERIFY2(QString::fromStdString(*problem).startsWith(refusal), problem->c_str());
        QCOMPARE(kSmallestRtol, 100 * std::numeric_limits<double>::epsilon());
        // Accepted settings run (x' = −x from 1 over [0, 1]: x(1) = e^{-1}).
        if (!problem) {
            const auto system = typedField("-x");
            Trajectory traj;
            const RunResult result = run(*system, def, 0, 1, vec({1.0}), traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            QVERIFY(std::abs(traj.states.back() - std::exp(-1.0)) < 1e-5);
        }
    }

    void boundedJumpIsCrossed_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("seesTheEnd"); // the estimate samples f at the end of the step
        // Euler and both midpoint rules sample f only at t, t + h/4, t + h/2, t + 3h/4 (step
        // doubling) or at midpoints: a step whose samples all fall before the jump is accepted
        // blind (gauss4 too). The others sample f at the end state (an FSAL stage, k4 of RK4, the implicit
        // stage at c = 1, Radau's c₃ = 1), so a step that crosses the jump is always seen.
        for (const char *m : adaptiveMethods()) {
            const QString name = QString::fromLatin1(m);
            // gauss4 too: its nodes ½ ∓ √3/6 are inside the step (its end is never evaluated).
            const bool blind = name == QLatin1String("euler") || name.endsWith(QLatin1String("midpoint")) ||
                               name == QLatin1String("gauss4");
            QTest::newRow(m) << name << !blind;
        }
    }

    void boundedJumpIsCrossed()
    {
        // f = 1 + [x > 1]: the solution x = t, then 1 + 2(t − 1), crosses the jump transversally
        // at t = 1. A bounded jump does not stop an adaptive method (Hairer–Nørsett–Wanner I,
        // §II.6): the local error of a crossing step is O(h·[f]), so h shrinks to about tol/[f]
        // and the run passes. (METHODS.md's "every adaptive method shrinks to h_min" holds only
        // when that is below hmin: see jumpBelowHminUnderflows.) Methods that see the crossing
        // reject steps there and end within 1e-3 of x(2) = 3.
        QFETCH(QString, method);
        QFETCH(bool, seesTheEnd);
        const auto system = typedField("1 + (x > 1)");
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(*system, adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)), 0, 2, vec({0.0}), traj, output);
        QVERIFY2(result.status == RunStatus::Ok, msg(QStringLiteral("%1: %2").arg(method, result.message.c_str())));
        if (!seesTheEnd)
            return;
        int rejectedAtJump = 0;
        for (const StepRecord &s : traj.steps)
            if (!s.accepted && s.t <= 1 && s.t + s.h > 1 - 1e-6)
                ++rejectedAtJump;
        QVERIFY2(rejectedAtJump > 0, msg(QStringLiteral("%1 never rejected a step at the jump").arg(method)));
        QVERIFY2(std::abs(traj.states.back() - 3) <= 1e-3, msg(QStringLiteral("%1: x(2) = %2").arg(method).arg(traj.states.back(), 0, 'g', 12)));
    }

    void jumpBelowHminUnderflows_data()
    {
        QTest::addColumn<QString>("method");
        for (const char *m : {"dopri5", "bs23", "radau5", "trapezoid", "rk4", "implicit-trapezoid"})
            QTest::newRow(m) << QString::fromLatin1(m);
    }

    void jumpBelowHminUnderflows()
    {
        // The same jump with tol = 1e-10 and hmin = 1e-6: crossing needs h ≈ tol/[f] ≈ 1e-10,
        // below hmin, so a method that sees the jump is pinned at hmin right before it and must
        // report StepUnderflow there (METHODS.md §3: "must be reported, not hidden").
        // (Implicit Euler is left out: it lands exactly on x = 1, where its Newton iteration
        // meets the jump.)
        QFETCH(QString, method);
        const auto system = typedField("1 + (x > 1)");
        SolverDef def = adaptiveDef(method, Tolerance::mixed(1e-10, 1e-10));
        def.hmin = 1e-6;
        Trajectory traj;
        const RunResult result = run(*system, def, 0, 2, vec({0.0}), traj);
        QVERIFY2(result.status == RunStatus::StepUnderflow,
                 msg(QStringLiteral("%1 ended %2: %3").arg(method, runStatusName(result.status), result.message.c_str())));
        QVERIFY2(result.tEnd > 1 - 1e-4 && result.tEnd <= 1 + 1e-12, msg(QStringLiteral("tEnd = %1").arg(result.tEnd, 0, 'g', 12)));
        // A finite field, a bounded state, a tolerance above round-off: what remains is named so.
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(message.startsWith(QLatin1String("step size fell to hmin = 1e-06 at t = ")) &&
                     message.contains(QLatin1String(": the error estimate stays above the tolerance (")) &&
                     message.endsWith(QLatin1String("; the field may be discontinuous or stiff there")),
                 msg(message));
    }

    void maxSteps_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<int>("maxSteps");
        QTest::newRow("rk4 fixed, 10") << "rk4" << false << 10;
        QTest::newRow("implicit-euler fixed, 1") << "implicit-euler" << false << 1;
        QTest::newRow("dopri5 adaptive, 25") << "dopri5" << true << 25;
        QTest::newRow("radau5, 7") << "radau5" << true << 7;
        QTest::newRow("rk4 step doubling, 12") << "rk4" << true << 12;
    }

    void maxSteps()
    {
        // The bound counts attempts (accepted + rejected) and stops the run with its own status.
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(int, maxSteps);
        const auto system = makePreset("arenstorf");
        SolverDef def = adaptive ? adaptiveDef(method, Tolerance::mixed(1e-7, 1e-7)) : fixedDef(method, 0.001);
        def.maxSteps = maxSteps;
        Trajectory traj;
        const RunResult result = run(*system, def, 0, 17, presetX0("arenstorf"), traj);
        QCOMPARE(result.status, RunStatus::MaxSteps);
        QCOMPARE(result.stats.accepted + result.stats.rejected, std::int64_t(maxSteps));
        QCOMPARE(std::int64_t(traj.size()), result.stats.accepted + 1);
        QVERIFY2(result.tEnd > 0 && result.tEnd < 17, msg(QStringLiteral("tEnd = %1").arg(result.tEnd)));
        QVERIFY2(QString::fromStdString(result.message).contains(QLatin1String("max-steps")), result.message.c_str());
    }

    void cancelledBeforeStart()
    {
        RunControl control;
        control.cancel = true;
        const auto system = makePreset("rotation");
        Trajectory traj;
        const RunResult result = run(*system, fixedDef("rk4", 0.01), 0, 1, vec({1, 0}), traj, {}, &control);
        QCOMPARE(result.status, RunStatus::Cancelled);
        QCOMPARE(result.tEnd, 0.0);
        QCOMPARE(result.stats.accepted, std::int64_t(0));
        QCOMPARE(result.stats.fEvals, std::int64_t(0));
        QCOMPARE(int(traj.size()), 1); // the seed, nothing else
    }

    void cancelledWhileRunning_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::newRow("rk4") << "rk4" << false;
        QTest::newRow("dopri5") << "dopri5" << true;
        QTest::newRow("radau5") << "radau5" << true;
    }

    void cancelledWhileRunning()
    {
        // The flag is read before every attempt: set during sample 20, the run stops right after
        // it, at the time of that sample.
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        RunControl control;
        CancellingObserver observer(control, 20);
        const auto system = makePreset("van-der-pol");
        SolverDef def = adaptive ? adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8)) : fixedDef(method, 0.01);
        InitialValueProblem ivp;
        ivp.t1 = 100;
        ivp.x0 = vec({2, 0});
        const RunResult result = integrate(*system, def, ivp, {}, observer, &control);
        QCOMPARE(result.status, RunStatus::Cancelled);
        QCOMPARE(observer.samples.load(), std::int64_t(20));
        QCOMPARE(result.tEnd, observer.last);
        QVERIFY(QString::fromStdString(result.message).contains(QLatin1String("cancelled")));
    }

    void cancelledFromProgress()
    {
        // The progress callback (at most every 1/64 of the span) may cancel too.
        RunControl control;
        std::vector<double> reported;
        control.progress = [&](double fraction) {
            reported.push_back(fraction);
            if (fraction >= 0.25)
                control.cancel = true;
        };
        const auto system = makePreset("rotation");
        Trajectory traj;
        const RunResult result = run(*system, fixedDef("rk4", 0.01), 0, 10, vec({1, 0}), traj, {}, &control);
        QCOMPARE(result.status, RunStatus::Cancelled);
        // It stops after the step that crossed a quarter of the span (one step of 0.01 at most).
        QVERIFY2(result.tEnd >= 2.5 - 1e-9 && result.tEnd < 2.51 + 1e-9, msg(QStringLiteral("tEnd = %1").arg(result.tEnd, 0, 'g', 17)));
        // "At most every 1/64": no two reports in the same 1/64 of the span.
        QVERIFY(!reported.empty());
        for (std::size_t i = 1; i < reported.size(); ++i)
            QVERIFY2(std::floor(reported[i] * 64) > std::floor(reported[i - 1] * 64),
                     msg(QStringLiteral("reports %1 then %2").arg(reported[i - 1]).arg(reported[i])));
    }

    void cancelledFromAnotherThread()
    {
        // The real use: the UI thread sets the flag while a worker integrates. The run is far too
        // long to finish (1e9 Euler steps); it must come back Cancelled, promptly.
        RunControl control;
        CancellingObserver observer(control, std::numeric_limits<std::int64_t>::max());
        const auto system = makePreset("decay");
        SolverDef def = fixedDef("euler", 1e-8);
        def.maxSteps = 2'000'000'000;
        InitialValueProblem ivp;
        ivp.t1 = 10;
        ivp.x0 = vec({1});
        RunResult result;
        std::thread worker([&] { result = integrate(*system, def, ivp, {}, observer, &control); });
        while (observer.samples.load() < 1000)
            std::this_thread::yield();
        control.cancel = true;
        worker.join();
        QCOMPARE(result.status, RunStatus::Cancelled);
        QVERIFY(result.tEnd < 10);
        QVERIFY(result.stats.accepted < 1'000'000'000);
    }

    void invalidSettings_data()
    {
        QTest::addColumn<QString>("setting"); // what is wrong
        QTest::addColumn<QString>("expected"); // a substring of the message naming it
        QTest::newRow("h = 0 (fixed)") << "h0" << "h:";
        QTest::newRow("h < 0 (fixed)") << "h-" << "h:";
        QTest::newRow("h NaN (fixed)") << "hnan" << "h:";
        QTest::newRow("h < 0 (adaptive)") << "h-adaptive" << "h:";
        QTest::newRow("tol = 0 (absolute)") << "tol0" << "tol:";
        QTest::newRow("tol < 0 (absolute)") << "tol-" << "tol:";
        QTest::newRow("atol < 0 (mixed)") << "atol-" << "atol:";
        QTest::newRow("rtol NaN (mixed)") << "rtolnan" << "rtol:";
        QTest::newRow("atol = rtol = 0") << "tol00" << "atol, rtol:";
        QTest::newRow("hmin > hmax") << "hmin>hmax" << "hmin";
        QTest::newRow("hmin = 0") << "hmin0" << "hmin:";
        QTest::newRow("hmax < 0") << "hmax-" << "hmax:";
        QTest::newRow("t1 == t0") << "t1=t0" << "t1";
        QTest::newRow("t1 infinite") << "t1inf" << "t1:";
        QTest::newRow("t0 NaN") << "t0nan" << "t0:";
        QTest::newRow("x0 too short") << "x0short" << "x0:";
        QTest::newRow("x0 too long") << "x0long" << "x0:";
        QTest::newRow("x0 NaN") << "x0nan" << "x0[1]";
        QTest::newRow("x0 infinite") << "x0inf" << "x0[0]";
        QTest::newRow("unknown method") << "method" << "method:";
        QTest::newRow("max-steps 0") << "maxsteps" << "max-steps:";
        QTest::newRow("newton iterations 0") << "newton" << "newton iterations:";
        QTest::newRow("frame interval 0") << "frames" << "frames:";
        QTest::newRow("span overflows") << "spanoverflow" << "t1: the span t1 − t0 overflows a double (t0 = -1e+308, t1 = 1e+308)";
        QTest::newRow("rtol below 100 ε") << "rtoltiny" << "rtol: 1e-300 is below 100 ε = 2.2e-14";
        QTest::newRow("frames below the resolution of t")
            << "framesfine" << "frames: the interval 1 is too short for times near 1e+17, whose resolution is 16 (at least 64)";
        QTest::newRow("frame interval past 1e7 frames") << "framesmany" << "frames: 1e+08 frames is too many (at most 1e+07)";
    }

    void invalidSettings()
    {
        // Refused before the first step: InvalidInput, nothing evaluated, nothing emitted, and
        // the message names the setting the way the CLI and the scene files name it.
        QFETCH(QString, setting);
        QFETCH(QString, expected);
        const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
        const auto system = makePreset("rotation");
        SolverDef def = fixedDef("rk4", 0.01);
        InitialValueProblem ivp;
        ivp.t0 = 0;
        ivp.t1 = 1;
        ivp.x0 = vec({1, 0});
        OutputDef output;
        const auto adaptive = [&def](const Tolerance &tol) { def = adaptiveDef("dopri5", tol); };
        if (setting == "h0") def.h = 0;
        else if (setting == "h-") def.h = -0.1;
        else if (setting == "hnan") def.h = nan;
        else if (setting == "h-adaptive") { adaptive(Tolerance::mixed(1e-6, 1e-6)); def.h = -1; }
        else if (setting == "tol0") adaptive(Tolerance::absolute(0));
        else if (setting == "tol-") adaptive(Tolerance::absolute(-1e-6));
        else if (setting == "atol-") adaptive(Tolerance::mixed(-1e-6, 1e-6));
        else if (setting == "rtolnan") adaptive(Tolerance::mixed(1e-6, nan));
        else if (setting == "tol00") adaptive(Tolerance::mixed(0, 0));
        else if (setting == "hmin>hmax") { adaptive(Tolerance::mixed(1e-6, 1e-6)); def.hmin = 0.1; def.hmax = 0.01; }
        else if (setting == "hmin0") { adaptive(Tolerance::mixed(1e-6, 1e-6)); def.hmin = 0; }
        else if (setting == "hmax-") { adaptive(Tolerance::mixed(1e-6, 1e-6)); def.hmax = -1; }
        else if (setting == "t1=t0") ivp.t1 = ivp.t0;
        else if (setting == "t1inf") ivp.t1 = inf;
        else if (setting == "t0nan") ivp.t0 = nan;
        else if (setting == "x0short") ivp.x0 = vec({1});
        else if (setting == "x0long") ivp.x0 = vec({1, 0, 0});
        else if (setting == "x0nan") ivp.x0 = vec({1, nan});
        else if (setting == "x0inf") ivp.x0 = vec({inf, 0});
        else if (setting == "method") def.method = "runge-kutta-17";
        else if (setting == "maxsteps") def.maxSteps = 0;
        else if (setting == "newton") { def.method = "implicit-euler"; def.newton.maxIterations = 0; }
        else if (setting == "frames") { output.kind = OutputDef::Kind::Frames; output.frameInterval = 0; }
        else if (setting == "spanoverflow") { ivp.t0 = -1e308; ivp.t1 = 1e308; }
        else if (setting == "rtoltiny") adaptive(Tolerance::mixed(1e-6, 1e-300));
        else if (setting == "framesfine") { ivp.t0 = 1e17; ivp.t1 = 1e17 + 1024; output.kind = OutputDef::Kind::Frames; output.frameInterval = 1; }
        else if (setting == "framesmany") { output.kind = OutputDef::Kind::StepsAndFrames; output.frameInterval = 1e-8; }
        else QFAIL("unknown row");

        Trajectory traj;
        const RunResult result = integrate(*system, def, ivp, output, traj);
        QCOMPARE(result.status, RunStatus::InvalidInput);
        const QString message = QString::fromStdString(result.message);
        QVERIFY2(message.contains(expected), msg(QStringLiteral("message '%1' does not name '%2'").arg(message, expected)));
        QCOMPARE(result.stats.fEvals, std::int64_t(0));
        QCOMPARE(result.stats.accepted, std::int64_t(0));
        QCOMPARE(int(traj.size()), 0);
        QCOMPARE(validateSolverDef(def).has_value(), result.message.find("x0") == std::string::npos &&
                                                          result.message.find("t0") == std::string::npos &&
                                                          result.message.find("t1") == std::string::npos &&
                                                          result.message.find("frames") == std::string::npos);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestFaults)
#include "test_faults.moc"
