// The per-step stability check (stability_check.h) against the closed forms of METHODS.md §2, §5:
// on x' = −kx one step multiplies x by R(−hk), so a fixed-step run is flagged exactly when
// |R(−hk)| > 1 (Euler: |1 − hk| > 1, past h = 2/k; RK4: past hk = 2.785293563405282); implicit
// Euler never is; on x' = x the exact solution grows, and the check says the problem grows, not the
// method. The lessons: Stiff drift's Euler at h = 0.0021 is flagged at t = 0 for λ = −1000, its
// Euler at 0.0019 is not; Arenstorf's accurate dopri5 is not; an adaptive run held at its
// stability limit by the error control is not either.

#include "run_support.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/stability_check.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// x' = a x in every one of n components, with its analytic Jacobian a I (or without it: the check
/// then differences f).
class Diagonal final : public System {
public:
    Diagonal(int n, double a, bool analytic) : m_n(n), m_a(a), m_analytic(analytic) {}
    int dimension() const override { return m_n; }
    void evaluate(double, const Vector &x, Vector &dxdt) const override { dxdt = m_a * x; }
    bool hasJacobian() const override { return m_analytic; }
    void jacobian(double, const Vector &, Matrix &J) const override { J = m_a * Matrix::Identity(m_n, m_n); }
    std::unique_ptr<System> clone() const override { return std::make_unique<Diagonal>(m_n, m_a, m_analytic); }

private:
    int m_n;
    double m_a;
    bool m_analytic;
};

StabilityReport checkedRun(const System &system, const SolverDef &solver, double t1, const Vector &x0)
{
    Trajectory trajectory; // step ends, frames, and the step records the check reads
    run(system, solver, 0, t1, x0, trajectory, {OutputDef::Kind::StepsAndFrames, 0.01, FrameMode::Hermite, true});
    return checkStability(system, solver, trajectory);
}

/// Every run of a gallery scene, with its step records, and the check of each.
struct SceneChecks {
    Scene scene;
    std::vector<SceneRun> runs;
    std::vector<StabilityReport> reports;
};

SceneChecks checkScene(const char *file)
{
    SceneChecks checks;
    checks.scene = loadSceneFile(std::string(FIELDLAB_SCENES_DIR) + "/" + file);
    checks.runs = solveScene(checks.scene, [&](const IntegratorDef &i) {
        OutputDef output = displayOutput(checks.scene, i);
        output.recordSteps = true;
        return output;
    });
    const std::unique_ptr<System> system = buildSystem(checks.scene.field);
    for (const SceneRun &r : checks.runs)
        checks.reports.push_back(checkStability(*system, checks.scene.integrators[r.integrator].solver, r.trajectory));
    return checks;
}

QByteArray describe(const StabilityReport &r)
{
    QByteArray text = "checked " + QByteArray::number(qlonglong(r.checkedSteps)) + " of " +
                      QByteArray::number(qlonglong(r.steps)) + ", outside " + QByteArray::number(qlonglong(r.outsideSteps)) +
                      ", peak growth " + QByteArray::number(r.peakGrowth);
    if (r.unstable)
        text += ", unstable at t = " + QByteArray::number(r.unstable->t) + " λ = " +
                QByteArray::number(r.unstable->lambda.real()) + (r.unstable->lambda.imag() >= 0 ? "+" : "") +
                QByteArray::number(r.unstable->lambda.imag()) + "i |R| = " + QByteArray::number(r.unstable->amplification);
    if (r.grows)
        text += ", grows at t = " + QByteArray::number(r.grows->t);
    if (!r.notChecked.empty())
        text += ", not checked: " + QByteArray::fromStdString(r.notChecked);
    return text;
}

} // namespace

class TestStabilityCheck : public QObject {
    Q_OBJECT

private slots:
    void decayIsFlaggedExactlyOutside_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("hk");       // h·k: the step's z = −hk
        QTest::addColumn<bool>("analytic");   // J analytic, or differenced by the check
        QTest::addColumn<bool>("flagged");    // the theory's |R(−hk)| > 1
        const double inside = 1 - 1e-6, outside = 1 + 1e-6;
        for (bool analytic : {true, false}) {
            const char *j = analytic ? "J analytic" : "J differenced";
            QTest::addRow("euler h = 2/k·(1 − 1e-6), %s", j) << "euler" << 2 * inside << analytic << false;
            QTest::addRow("euler h = 2/k·(1 + 1e-6), %s", j) << "euler" << 2 * outside << analytic << true;
            QTest::addRow("euler h = 1.5/k, %s", j) << "euler" << 1.5 << analytic << false;
            QTest::addRow("euler h = 2.1/k, %s", j) << "euler" << 2.1 << analytic << true;
            QTest::addRow("rk4 hk = 2.7853·(1 − 1e-6), %s", j) << "rk4" << 2.785293563405282 * inside << analytic << false;
            QTest::addRow("rk4 hk = 2.7853·(1 + 1e-6), %s", j) << "rk4" << 2.785293563405282 * outside << analytic << true;
            QTest::addRow("implicit-euler hk = 0.5, %s", j) << "implicit-euler" << 0.5 << analytic << false;
            QTest::addRow("implicit-euler hk = 100, %s", j) << "implicit-euler" << 100.0 << analytic << false;
            QTest::addRow("implicit-euler hk = 1e6, %s", j) << "implicit-euler" << 1e6 << analytic << false;
            QTest::addRow("implicit-trapezoid hk = 1e4, %s", j) << "implicit-trapezoid" << 1e4 << analytic << false;
        }
    }

    void decayIsFlaggedExactlyOutside()
    {
        QFETCH(QString, method);
        QFETCH(double, hk);
        QFETCH(bool, analytic);
        QFETCH(bool, flagged);
        const double k = 1000;
        const Diagonal decay(1, -k, analytic);
        const SolverDef solver = fixedDef(method, hk / k);
        const StabilityReport r = checkedRun(decay, solver, 20 * hk / k, vec({1.0}));
        QVERIFY2(r.checked, describe(r));
        QCOMPARE(r.steps, std::int64_t(20));
        QCOMPARE(r.checkedSteps, std::int64_t(20));
        QCOMPARE(r.stride, std::int64_t(1));
        // The amplification of each step is the closed form's |R(−hk)|.
        const double amplification = stepAmplification(solver, Complex(-hk, 0));
        if (method == "euler")
            QVERIFY(std::abs(amplification - std::abs(1 - hk)) < 1e-12);
        if (method == "implicit-euler")
            QVERIFY(std::abs(amplification - 1 / (1 + hk)) < 1e-12);
        QCOMPARE(amplification > 1, flagged);
        QVERIFY2(bool(r.unstable) == flagged, describe(r));
        QVERIFY2(!r.grows, describe(r)); // nothing grows in the exact solution
        QCOMPARE(r.outsideSteps, flagged ? std::int64_t(20) : std::int64_t(0));
        if (flagged) {
            // From the first step, for λ = −k (to the differences' rounding when J is differenced).
            QCOMPARE(r.unstable->t, 0.0);
            QCOMPARE(r.unstable->h, hk / k);
            QVERIFY2(std::abs(r.unstable->lambda - Complex(-k, 0)) < 1e-6 * k, describe(r));
            QVERIFY(std::abs(r.unstable->amplification - amplification) < 1e-6);
        }
        // The history holds hλ of every step: the step at t = 3.5 h is the fourth.
        const StabilityStep *step = r.stepAt(3.5 * hk / k);
        QVERIFY(step != nullptr);
        QVERIFY(std::abs(step->t - 3 * hk / k) < 1e-12 * hk / k * 10);
        QCOMPARE(r.lambdas(*step).size(), std::size_t(1));
    }

    void growthIsTheProblems_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h");
        QTest::addColumn<bool>("adaptive");
        QTest::newRow("euler h = 0.1") << "euler" << 0.1 << false;
        QTest::newRow("euler h = 1") << "euler" << 1.0 << false;
        QTest::newRow("rk4 h = 0.5") << "rk4" << 0.5 << false;
        QTest::newRow("implicit-euler h = 0.1") << "implicit-euler" << 0.1 << false;
        QTest::newRow("implicit-midpoint h = 0.2") << "implicit-midpoint" << 0.2 << false;
        QTest::newRow("dopri5 adaptive") << "dopri5" << 0.0 << true;
        QTest::newRow("rk4 step doubling") << "rk4" << 0.0 << true;
    }

    void growthIsTheProblems()
    {
        // x' = x: the exact solution grows by e^h a step; the method's R(h) is below or about
        // that (Euler 1 + h < e^h), so no warning about the method, and "the problem grows".
        QFETCH(QString, method);
        QFETCH(double, h);
        QFETCH(bool, adaptive);
        const Diagonal growth(2, 1.0, true);
        const SolverDef solver = adaptive ? adaptiveDef(method, 1e-6) : fixedDef(method, h);
        const StabilityReport r = checkedRun(growth, solver, 3, vec({1.0, -0.5}));
        QVERIFY2(r.checked, describe(r));
        QVERIFY2(!r.unstable, describe(r));
        QVERIFY2(r.grows, describe(r));
        QCOMPARE(r.grows->t, 0.0);
        QVERIFY(std::abs(r.grows->lambda - Complex(1, 0)) < 1e-12);
        QVERIFY(r.grows->amplification > 1 && r.grows->amplification <= r.grows->flowGrowth * r.grows->flowGrowth);
        QCOMPARE(r.outsideSteps, std::int64_t(0));
    }

    void eulerOnTheRotationIsTheMethods()
    {
        // x' = −y, y' = x: λ = ±i, Re λ = 0: the exact radius stays, Euler's |1 ± ih| = √(1 + h²) > 1
        // grows it: the method's, from the first step, at any h.
        class Rotation final : public System {
        public:
            int dimension() const override { return 2; }
            void evaluate(double, const Vector &x, Vector &d) const override { d = vec({-x[1], x[0]}); }
            std::unique_ptr<System> clone() const override { return std::make_unique<Rotation>(); }
        } rotation; // no analytic J: differenced
        const StabilityReport r = checkedRun(rotation, fixedDef("euler", 0.05), 1, vec({1.0, 0.0}));
        QVERIFY2(r.unstable, describe(r));
        QCOMPARE(r.unstable->t, 0.0);
        QVERIFY(std::abs(std::abs(r.unstable->lambda) - 1) < 1e-6);
        QVERIFY(std::abs(r.unstable->amplification - std::sqrt(1 + 0.05 * 0.05)) < 1e-6);
        QVERIFY2(!r.grows, describe(r));
    }

    void stepDoublingKeepsTwoHalfSteps()
    {
        // Adaptive Euler keeps two half steps: |R| = |1 + z/2|², stable up to hk = 4.
        const SolverDef solver = adaptiveDef("euler", 1e-6);
        QVERIFY(std::abs(stepAmplification(solver, Complex(-3, 0)) - 0.25) < 1e-12);
        QVERIFY(std::abs(stepAmplification(solver, Complex(-4.4, 0)) - 1.44) < 1e-12);
        QCOMPARE(regionPoint(solver, Complex(-3, 1)), Complex(-1.5, 0.5));
        QCOMPARE(regionPoint(fixedDef("euler", 0.1), Complex(-3, 1)), Complex(-3, 1));
    }

    void largeSystemsAreNotChecked()
    {
        const Diagonal big(kMaxCheckedDimension + 1, -1.0, true);
        const StabilityReport r = checkedRun(big, fixedDef("euler", 0.1), 1, Vector::Ones(kMaxCheckedDimension + 1));
        QVERIFY(!r.checked);
        QVERIFY2(r.notChecked.find("65 components") != std::string::npos, r.notChecked.c_str());
        QVERIFY(!r.unstable && !r.grows && r.history.empty());
        // The budget: every step of a small system, fewer of a larger one.
        QCOMPARE(checkedStepBudget(2), std::int64_t(20000));
        QCOMPARE(checkedStepBudget(64), std::int64_t(38));
        const Diagonal mid(40, -1.0, true);
        const StabilityReport sampled = checkedRun(mid, fixedDef("euler", 0.001), 1, Vector::Ones(40));
        QCOMPARE(sampled.steps, std::int64_t(1000));
        QCOMPARE(sampled.stride, std::int64_t((1000 + checkedStepBudget(40) - 1) / checkedStepBudget(40)));
        QVERIFY(sampled.stride > 1);
        QCOMPARE(sampled.checkedSteps, (1000 + sampled.stride - 1) / sampled.stride);
    }

    void stiffDrift_data()
    {
        QTest::addColumn<int>("integrator");
        QTest::addColumn<bool>("flagged");
        QTest::newRow("euler h = 0.0019") << 0 << false;
        QTest::newRow("euler h = 0.0021") << 1 << true;
        QTest::newRow("implicit-euler h = 0.1") << 2 << false;
        QTest::newRow("dopri5 held at its limit") << 3 << false;
        QTest::newRow("radau5") << 4 << false;
    }

    void stiffDrift()
    {
        QFETCH(int, integrator);
        QFETCH(bool, flagged);
        static const SceneChecks checks = checkScene("03-stiff-drift.json");
        const StabilityReport &r = checks.reports.at(std::size_t(integrator));
        qInfo("%s", describe(r).constData());
        QVERIFY2(r.checked && r.checkedSteps == r.steps, describe(r));
        QVERIFY2(bool(r.unstable) == flagged, describe(r));
        QVERIFY2(!r.grows, describe(r)); // λ = 0 and −1000: nothing grows
        if (flagged) {
            QCOMPARE(r.unstable->t, 0.0);
            QVERIFY2(std::abs(r.unstable->lambda.real() + 1000) <= 10 && std::abs(r.unstable->lambda.imag()) < 1e-9,
                     describe(r));
            QVERIFY(std::abs(r.unstable->amplification - 1.1) < 1e-9); // |1 − 2.1|
            // hλ of the first step, where the animation starts: −2.1 (not the last, clipped step's).
            const StabilityStep *first = r.stepAt(0.001);
            QVERIFY(first != nullptr);
            QVERIFY(std::abs(first->h - 0.0021) < 1e-15);
        }
        if (integrator == 3) {
            // dopri5 sits at its limit 3.3/k: many steps outside, the growth they make stays bounded.
            QVERIFY2(r.heldAtLimit && r.outsideSteps > 0, describe(r));
            QVERIFY2(r.peakGrowth < kAdaptiveGrowthBound, describe(r));
            // Bounded: along the whole run y stays within 2 atol = 2e-6 of the exact 1e-5·e^{−kt}
            // (the global error of a run controlled at 1e-6 is of that order).
            const Trajectory &run = checks.runs.at(3).trajectory;
            double worst = 0, at = 0;
            for (std::size_t i = 0; i < run.size(); ++i)
                if (const double e = std::abs(run.state(i)[1] - 1e-5 * std::exp(-1000 * run.times[i])); e > worst) {
                    worst = e;
                    at = run.times[i];
                }
            qInfo("dopri5: largest |y − y_exact| = %g at t = %g", worst, at);
            QVERIFY2(worst < 2e-6, QByteArray::number(worst));
        }
    }

    void bothWaysReadsBackwardSteps()
    {
        // Stiff drift both ways from t = 0, Euler at h = 0.0015: forward z = −1.5, |R| = 0.5;
        // backward z = +1.5, |R| = 2.5 ≤ e^{2·1.5}: the exact solution grows backward in time as fast.
        Scene scene = loadSceneFile(std::string(FIELDLAB_SCENES_DIR) + "/03-stiff-drift.json");
        scene.time.t1 = 0.03;
        scene.time.direction = TimeDirection::Both;
        const std::unique_ptr<System> system = buildSystem(scene.field);
        const SolverDef solver = fixedDef("euler", 0.0015);
        Trajectory run;
        OutputDef output = displayOutput(scene, scene.integrators[0]);
        output.recordSteps = true;
        integrateInDirection(*system, scene, solver, vec({0.0, 1e-5}), output, run);
        const StabilityReport r = checkStability(*system, solver, run);
        QCOMPARE(r.steps, std::int64_t(40));
        QVERIFY2(r.checkedSteps == r.steps, describe(r));
        QVERIFY2(!r.unstable && r.grows, describe(r));
        QCOMPARE(r.grows->t, 0.0);
        QCOMPARE(r.grows->h, -0.0015);
        QVERIFY(std::abs(r.grows->amplification - 2.5) < 1e-9);
        // The step holding t = −0.001 is the first backward one, t = 0.001 the first forward one.
        QCOMPARE(r.stepAt(-0.001)->h, -0.0015);
        QCOMPARE(r.stepAt(0.001)->h, 0.0015);
    }

    void arenstorf_data()
    {
        QTest::addColumn<int>("integrator");
        QTest::addColumn<bool>("flagged");
        QTest::newRow("rk4 h = 0.01") << 0 << true;
        QTest::newRow("dopri5") << 1 << false;
    }

    void arenstorf()
    {
        // The craft beside the Moon: J has real eigenvalues ±315 (tidal). The problem itself grows
        // along +315; dopri5 at 1e-7 follows it accurately, so it is not the method's instability.
        // RK4 at h = 0.01 puts the decaying −315 at z = −3.15, past its limit 2.785: flagged at t = 0
        // (it loses the orbit there, as the lesson says).
        QFETCH(int, integrator);
        QFETCH(bool, flagged);
        static const SceneChecks checks = checkScene("10-arenstorf.json");
        const StabilityReport &r = checks.reports.at(std::size_t(integrator));
        qInfo("%s", describe(r).constData());
        QVERIFY2(r.checked && r.checkedSteps == r.steps, describe(r));
        QVERIFY2(bool(r.unstable) == flagged, describe(r));
        QVERIFY2(r.grows, describe(r));
        QVERIFY(r.grows->lambda.real() > 0);
        if (flagged) {
            QCOMPARE(r.unstable->t, 0.0);
            QVERIFY2(std::abs(r.unstable->lambda.real() + 315) < 1 && r.unstable->lambda.imag() == 0, describe(r));
            QVERIFY(r.unstable->amplification > 1);
        }
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestStabilityCheck)
#include "test_stability_check.moc"
