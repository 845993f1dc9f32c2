// The cost of a run is its evaluations of f (METHODS.md §2): they are counted exactly — stages,
// FSAL reuse, Newton iterations, finite-difference Jacobians — and the finite-difference Jacobian
// of a typed field is the analytic one of the compiled preset to the accuracy theory predicts.

#include "support.h"

#include "method_theory.h"

#include "fieldlab/evaluator.h"

#include <QTest>

#include <random>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

std::unique_ptr<ExpressionSystem> typed(std::vector<std::string> variables, std::vector<std::string> rhs,
                                        std::map<std::string, double> parameters = {})
{
    ExpressionDef def;
    def.variables = std::move(variables);
    def.rhs = std::move(rhs);
    def.parameters = std::move(parameters);
    return std::make_unique<ExpressionSystem>(def);
}

std::unique_ptr<ExpressionSystem> typedPreset(const QString &name)
{
    if (name == QLatin1String("van-der-pol"))
        return typed({"x", "y"}, {"y", "mu*(1 - x^2)*y - x"}, {{"mu", 1.0}});
    if (name == QLatin1String("robertson"))
        return typed({"a", "b", "c"}, {"-0.04*a + 1e4*b*c", "0.04*a - 1e4*b*c - 3e7*b^2", "3e7*b^2"});
    if (name == QLatin1String("arenstorf"))
        return typed({"x", "y", "u", "v"},
                     {"u", "v", "x + 2*v - (1-m)*(x+m)/((x+m)^2+y^2)^1.5 - m*(x-(1-m))/((x-(1-m))^2+y^2)^1.5",
                      "y - 2*u - (1-m)*y/((x+m)^2+y^2)^1.5 - m*y/((x-(1-m))^2+y^2)^1.5"},
                     {{"m", 0.012277471}});
    if (name == QLatin1String("lotka-volterra"))
        return typed({"x", "y"}, {"a*x - b*x*y", "d*x*y - g*y"}, {{"a", 2.0 / 3.0}, {"b", 4.0 / 3.0}, {"d", 1.0}, {"g", 1.0}});
    return typed({"x", "y"}, {"-y", "x"}); // rotation
}

} // namespace

class TestEvaluations : public QObject {
    Q_OBJECT

private slots:
    void explicitCounts_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("perStep");
        QTest::addColumn<int>("once"); // FSAL: the first step's k1 is not shared with anything
        QTest::addColumn<int>("steps");
        // Every explicit method of the catalogue, its counts from method_theory.h.
        // (Not adams: its fixed-point corrector iterates a varying number of times a step.)
        for (const std::string &m : testing::catalogMethods([](const MethodInfo &i) { return !i.implicit && i.minOrder == 0; })) {
            const testing::MethodTheory *theory = testing::methodTheory(m);
            QVERIFY2(theory != nullptr, qPrintable(QString::fromStdString(m + ": no row in method_theory.h")));
            for (int steps : {1, 7, 100, 1000})
                QTest::newRow(qPrintable(QStringLiteral("%1 N=%2").arg(QString::fromStdString(m)).arg(steps)))
                    << QString::fromStdString(m) << theory->evalsPerStep << (theory->fsal ? 1 : 0) << steps;
        }
    }

    void framesCostNoEvaluations()
    {
        // Hermite frames need f at the ends of the steps they fall in: the output's cost, not the
        // method's. RK4 over 20 steps pays 4 · 20 whatever the frames (100 here, 5 per step).
        const auto system = makePreset("rotation");
        OutputDef frames;
        frames.kind = OutputDef::Kind::Frames;
        frames.frameInterval = 0.01;
        frames.frameMode = FrameMode::Hermite;
        for (const OutputDef &output : {OutputDef{}, frames}) {
            Trajectory traj;
            const RunResult result = run(*system, fixedDef("rk4", 0.05), 0, 1, vec({1, 0}), traj, output);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            QCOMPARE(int(traj.size()), output.kind == OutputDef::Kind::Frames ? 101 : 21);
            QCOMPARE(result.stats.fEvals, std::int64_t(4 * 20));
            // … and the output's evaluations are counted apart: f at both ends of the 20 steps the
            // frames fall in, each step's start being the last one's end (20 + 1), none for the
            // steps themselves.
            QCOMPARE(result.stats.outputEvals, std::int64_t(output.kind == OutputDef::Kind::Frames ? 20 + 1 : 0));
        }
    }

    void explicitCounts()
    {
        // RK4: exactly 4N; DOPRI5 fixed: 6N + 1 (FSAL: k7 of a step is k1 of the next); BS23:
        // 3N + 1. Nothing else is evaluated in an EveryStep run.
        QFETCH(QString, method);
        QFETCH(int, perStep);
        QFETCH(int, once);
        QFETCH(int, steps);
        // A method of X = (x, v) on the harmonic oscillator, the rotation's second-order twin.
        const MethodInfo &info = *findMethod(method.toStdString());
        const auto system = makePreset(info.secondOrder ? "harmonic" : "rotation");
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, 1.0 / steps), 0, 1, vec({1, 0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(result.stats.accepted, std::int64_t(steps));
        QCOMPARE(result.stats.rejected, std::int64_t(0));
        // A 4-step method's first 3 steps are RK4's (4 evaluations each), said in the statistics.
        const std::int64_t started = std::min<std::int64_t>(steps, std::max(0, info.multistepSteps - 1));
        QCOMPARE(result.stats.starterSteps, started);
        QCOMPARE(result.stats.fEvals, 4 * started + std::int64_t(perStep) * (steps - started) + once);
        QCOMPARE(result.stats.jacobianEvals, std::int64_t(0));
        QCOMPARE(result.stats.luDecompositions, std::int64_t(0));
        QCOMPARE(findMethod(method.toStdString())->evalsPerStep, perStep);
    }

    void implicitLinearizedCounts_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("analytic");
        QTest::addColumn<int>("fPerStep"); // without the Jacobian's
        for (bool analytic : {true, false}) {
            const char *tag = analytic ? "analytic J" : "finite differences";
            // Implicit Euler and midpoint: one evaluation at the Newton stage; the trapezoid
            // rule adds f(X0, t0) for its explicit half.
            QTest::newRow(qPrintable(QStringLiteral("implicit-euler, %1").arg(tag))) << "implicit-euler" << analytic << 1;
            QTest::newRow(qPrintable(QStringLiteral("implicit-trapezoid, %1").arg(tag))) << "implicit-trapezoid" << analytic << 2;
            QTest::newRow(qPrintable(QStringLiteral("implicit-midpoint, %1").arg(tag))) << "implicit-midpoint" << analytic << 1;
        }
    }

    void implicitLinearizedCounts()
    {
        // The course's linearised step: a fresh J(X0) at every step, one LU, one Newton solve.
        // A finite-difference J of an n-dimensional field costs n + 1 evaluations (f at X0 and at
        // n perturbed states; the stage is not X0's f, so nothing can be shared).
        QFETCH(QString, method);
        QFETCH(bool, analytic);
        QFETCH(int, fPerStep);
        const int steps = 50, n = 2;
        const std::unique_ptr<System> system =
            analytic ? makePreset("rotation") : std::make_unique<WithoutJacobian>(typedPreset("rotation"));
        QCOMPARE(system->hasJacobian(), analytic);
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, 0.02, NewtonMode::Linearized), 0, 1, vec({1, 0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(result.stats.accepted, std::int64_t(steps));
        QCOMPARE(result.stats.jacobianEvals, std::int64_t(steps));
        QCOMPARE(result.stats.luDecompositions, std::int64_t(steps));
        QCOMPARE(result.stats.newtonIterations, std::int64_t(steps));
        QCOMPARE(result.stats.fEvals, std::int64_t(steps) * (fPerStep + (analytic ? 0 : n + 1)));
    }

    void fullNewtonReusesTheJacobian()
    {
        // Full Newton keeps J and its LU while h·b·c is unchanged and convergence is fast. On a
        // linear field the first iteration is exact and the second confirms it: 2 iterations and
        // 2 evaluations a step, a single Jacobian and a single factorisation for the whole run.
        // (h = 1/64 so that every t is exact and the last step is h itself: a last step cut to
        // t1 − t by rounding changes h·b·c and, rightly, costs one more factorisation.)
        const auto system = makePreset("rotation");
        const int steps = 64;
        Trajectory traj;
        const RunResult result = run(*system, fixedDef("implicit-euler", 1.0 / 64, NewtonMode::Full), 0, 1, vec({1, 0}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(result.stats.accepted, std::int64_t(steps));
        QCOMPARE(result.stats.jacobianEvals, std::int64_t(1));
        QCOMPARE(result.stats.luDecompositions, std::int64_t(1));
        QCOMPARE(result.stats.newtonIterations, std::int64_t(2 * steps));
        QCOMPARE(result.stats.fEvals, std::int64_t(2 * steps));
    }

    // Full Newton evaluates J afresh when the contraction rate of an iteration passes
    // jacobianRefreshRate (newton_progress.h): 10⁻² for an iteration matrix of at most
    // kSmallLuMaxDimension (8) rows, whose J and LU cost less than the iterations a stale J adds,
    // ½ for a larger one. Van der Pol μ = 1 at h = 0.05 over [0, 20] (400 steps) from (2, 0), in
    // uncoupled copies: with a small matrix J is refreshed every few steps (202, 113 and 85 times
    // on the plane) and a step takes about six iterations (implicit Euler 6.5, the midpoint rule
    // 6.0, gauss4 5.7); past 8 rows the run keeps one J and takes the stale J's iterations (11.3,
    // 9.1, 7.9 for five copies). The rows sit on both sides of the bound: 4 and 5 copies (M = n = 8,
    // 10), and for gauss4, whose M is 2n, 2 and 3 (M = 8, 12). The policy changes the cost, not the
    // answer: each copy ends where the plane's own run ends, to the Newton tolerance (10⁻¹²) times
    // the 400 steps' growth.
    void fullNewtonRefreshesASmallSystemsJacobian_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("copies");
        QTest::addColumn<bool>("refreshed"); // the small matrix's policy
        QTest::addColumn<double>("iterations"); // a step: at most when refreshed, else at least
        const auto row = [](const char *method, int copies, int rows, bool refreshed, double iterations) {
            QTest::newRow(qPrintable(QStringLiteral("%1, %2 %3 (M %4 × %4)").arg(method).arg(copies).arg(copies == 1 ? "copy" : "copies").arg(rows)))
                << QString(method) << copies << refreshed << iterations;
        };
        row("implicit-euler", 1, 2, true, 7.0);
        row("implicit-euler", 4, 8, true, 7.0);
        row("implicit-euler", 5, 10, false, 10.0);
        row("implicit-midpoint", 1, 2, true, 6.5);
        row("implicit-midpoint", 4, 8, true, 6.5);
        row("implicit-midpoint", 5, 10, false, 8.0);
        row("gauss4", 1, 4, true, 6.5);
        row("gauss4", 2, 8, true, 6.5);
        row("gauss4", 3, 12, false, 7.0);
        row("gauss4", 5, 20, false, 7.0);
    }

    void fullNewtonRefreshesASmallSystemsJacobian()
    {
        QFETCH(QString, method);
        QFETCH(int, copies);
        QFETCH(bool, refreshed);
        QFETCH(double, iterations);
        const int steps = 400;
        const auto plane = typedPreset(QStringLiteral("van-der-pol"));
        std::vector<std::string> variables, rhs;
        for (int c = 0; c < copies; ++c) {
            const std::string x = "x" + std::to_string(c), y = "y" + std::to_string(c);
            variables.insert(variables.end(), {x, y});
            rhs.insert(rhs.end(), {y, "mu*(1 - " + x + "^2)*" + y + " - " + x});
        }
        const auto field = typed(variables, rhs, {{"mu", 1.0}});
        Vector start(2 * copies);
        for (int c = 0; c < copies; ++c)
            start.segment(2 * c, 2) = vec({2, 0});

        Trajectory alone, together;
        const SolverDef def = fixedDef(method.toStdString(), 0.05, NewtonMode::Full);
        const RunResult p = run(*plane, def, 0, 20, vec({2, 0}), alone);
        const RunResult r = run(*field, def, 0, 20, start, together);
        QVERIFY2(p.status == RunStatus::Ok && r.status == RunStatus::Ok, (p.message + r.message).c_str());
        QCOMPARE(r.stats.accepted, std::int64_t(steps));
        const double perStep = double(r.stats.newtonIterations) / steps;
        const QString counts = QStringLiteral("%1, n = %2: %3 iterations a step, %4 Jacobians")
                                   .arg(method).arg(2 * copies).arg(perStep).arg(r.stats.jacobianEvals);
        qInfo("%s", qPrintable(counts));
        if (refreshed) {
            QVERIFY2(perStep <= iterations, qPrintable(counts));
            QVERIFY2(r.stats.jacobianEvals > steps / 8 && r.stats.jacobianEvals <= 2 * steps, qPrintable(counts));
        } else {
            QVERIFY2(perStep >= iterations && r.stats.jacobianEvals <= 10, qPrintable(counts));
        }
        const Vector endAlone = lastState(alone), endTogether = lastState(together);
        for (int c = 0; c < copies; ++c)
            QVERIFY2((endTogether.segment(2 * c, 2) - endAlone).norm() <= 1e-9,
                     qPrintable(QStringLiteral("copy %1 ends %2 from the plane's run").arg(c).arg((endTogether.segment(2 * c, 2) - endAlone).norm())));
    }

    void finiteDifferenceJacobian_data()
    {
        QTest::addColumn<QString>("preset");
        for (const char *p : {"rotation", "van-der-pol", "lotka-volterra", "robertson", "arenstorf"})
            QTest::newRow(p) << QString::fromLatin1(p);
    }

    void finiteDifferenceJacobian()
    {
        // Forward differences with δⱼ = √(ε·max(1e-5, |xⱼ|)) (no tolerance: RADAU5's): truncation
        // δ·|f''|/2 plus cancellation ε·|f|/δ, both ~√ε ≈ 1.5e-8 relative for O(1) data. Against
        // the analytic Jacobian of the compiled preset the error must be below 1e-6 of ‖J‖ at
        // random states (kept 0.3 away from Arenstorf's two singular points).
        QFETCH(QString, preset);
        const auto compiled = makePreset(preset.toStdString());
        const auto typedField = std::make_unique<WithoutJacobian>(typedPreset(preset));
        QVERIFY(compiled->hasJacobian());
        QVERIFY(!typedField->hasJacobian());
        const int n = compiled->dimension();
        std::mt19937 random(11);
        std::uniform_real_distribution<double> uniform(-1.2, 1.2);
        double worst = 0;
        for (int trial = 0; trial < 40; ++trial) {
            Vector x(n);
            for (int i = 0; i < n; ++i)
                x[i] = uniform(random);
            if (preset == QLatin1String("arenstorf")) {
                const double mu = 0.012277471;
                if (std::hypot(x[0] + mu, x[1]) < 0.3 || std::hypot(x[0] - (1 - mu), x[1]) < 0.3)
                    continue;
            }
            const double t = 0.25;
            Matrix analytic(n, n), differences(n, n);
            RunStats analyticStats, fdStats;
            Evaluator exactJ(*compiled, analyticStats);
            Evaluator fd(*typedField, fdStats);
            exactJ.jacobian(t, x, analytic);
            fd.jacobian(t, x, differences);
            QCOMPARE(analyticStats.fEvals, std::int64_t(0));
            QCOMPARE(fdStats.fEvals, std::int64_t(n + 1)); // f(x) and one per column
            QCOMPARE(fdStats.jacobianEvals, std::int64_t(1));
            // Given f(x), the base evaluation is saved: n.
            Vector fx(n);
            typedField->evaluate(t, x, fx);
            RunStats savedStats;
            Evaluator saved(*typedField, savedStats);
            Matrix again(n, n);
            saved.jacobian(t, x, again, &fx);
            QCOMPARE(savedStats.fEvals, std::int64_t(n));
            QCOMPARE(again, differences);

            const double scale = analytic.cwiseAbs().maxCoeff();
            const double error = (differences - analytic).cwiseAbs().maxCoeff() / scale;
            worst = std::max(worst, error);
            QVERIFY2(error <= 1e-6, msg(QStringLiteral("%1 at trial %2: finite-difference J off by %3 of ‖J‖")
                                            .arg(preset).arg(trial).arg(error, 0, 'e', 2)));
        }
        qInfo().noquote() << QStringLiteral("%1: finite-difference Jacobian, worst relative error %2")
                                 .arg(preset, -15).arg(worst, 0, 'e', 2);
    }

    void typedAndCompiledRunsAgree_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::newRow("implicit-euler full") << "implicit-euler" << "full";
        QTest::newRow("implicit-trapezoid full") << "implicit-trapezoid" << "full";
        QTest::newRow("implicit-midpoint linearized") << "implicit-midpoint" << "linearized";
        QTest::newRow("radau5") << "radau5" << "full";
    }

    void typedAndCompiledRunsAgree()
    {
        // The finite-difference Jacobian only steers Newton: a full Newton solve converges to the
        // same X1 (to its 1e-12 tolerance), and radau5's simplified Newton to within its own
        // stopping test. The linearised step uses J itself, so there the difference is
        // δJ·h·ΔX per step, ~1e-8·h² — far below the method's error. Van der Pol, μ = 1, t ∈ [0, 2].
        QFETCH(QString, method);
        QFETCH(QString, newton);
        const auto compiled = makePreset("van-der-pol");
        const auto typedField = std::make_unique<WithoutJacobian>(typedPreset("van-der-pol"));
        const SolverDef def = method == QLatin1String("radau5") ? adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8))
                                                                : fixedDef(method, 0.01, newtonMode(newton));
        Trajectory a, b;
        const RunResult ra = run(*compiled, def, 0, 2, vec({2, 0}), a);
        const RunResult rb = run(*typedField, def, 0, 2, vec({2, 0}), b);
        QVERIFY2(ra.status == RunStatus::Ok && rb.status == RunStatus::Ok, rb.message.c_str());
        const double difference = (lastState(a) - lastState(b)).norm();
        QVERIFY2(difference <= 1e-8, msg(QStringLiteral("%1: typed and compiled runs differ by %2").arg(method).arg(difference)));
        QVERIFY(rb.stats.fEvals > ra.stats.fEvals); // the differences are paid in f
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestEvaluations)
#include "test_evaluations.moc"
