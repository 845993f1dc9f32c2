// A preset's compiled steps (System::stepKernel) are the general steppers' steps: every preset
// that offers them, run with and without them (the same f behind a System that offers none), gives
// the same run bit for bit — samples, counts, status and message — whatever the output asks for:
// every step (one kernel call a step), frames only (runs of whole steps between frames, one call
// each), the ends only (one run), backward, and a run that diverges on the way; RK4 fixed, and
// dopri5 and dop853 fixed and adaptive (their attempts, rejections and FSAL stages). So are a
// typed field's steps on its register program (program_steps.h), against the same field's virtual
// evaluate().

#include "run_comparison.h"
#include "support.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"
#include "fieldlab/step_kernel.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <thread>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

Outcome run(const System &system, const SolverDef &def, const InitialValueProblem &ivp, const OutputDef &output)
{
    Outcome out;
    out.result = integrate(system, def, ivp, output, out.trajectory);
    return out;
}

OutputDef outputOf(const QString &kind, double span)
{
    OutputDef output;
    if (kind == QLatin1String("every step")) {
        output.kind = OutputDef::Kind::EveryStep;
    } else if (kind == QLatin1String("frames")) {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = std::abs(span) / 37; // frames off the step grid, inside steps
    } else if (kind == QLatin1String("clamped frames")) {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = std::abs(span) / 37;
        output.frameMode = FrameMode::Clamp; // steps cut at every frame: the grid restarts there
    } else {
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = std::abs(span); // t0 and t1 only
    }
    return output;
}

/// A typed field with where its runs start and end.
struct TypedCase {
    ExpressionDef def;
    Vector x0;
    double t1 = 0;
};

/// The typed fields of the rows below, by name: presets typed (the rotation, Arenstorf's 4
/// components) and fields of one and three components, with ?: and with t.
TypedCase typedCase(const QString &name)
{
    TypedCase c;
    const auto preset = [&c](const std::string &preset) {
        c.def = expressionOfPreset(preset);
        c.x0 = presetX0(preset);
        c.t1 = findPreset(preset)->t1;
    };
    if (name == QLatin1String("rotation")) {
        preset("rotation");
    } else if (name == QLatin1String("arenstorf")) {
        preset("arenstorf");
    } else if (name == QLatin1String("piecewise ?:")) {
        // Stiffer on x < 0: the branch taken changes along the orbit.
        c.def.variables = {"x", "y"};
        c.def.rhs = {"y", "x > 0 ? -x - 0.2*y : -4*x - 0.2*y"};
        c.x0 = Vector::Constant(2, 0.0);
        c.x0[0] = 1;
        c.t1 = 20;
    } else if (name == QLatin1String("forced Duffing, t")) {
        c.def.variables = {"x", "v"};
        c.def.rhs = {"v", "-delta*v - x^3 + gamma*cos(w*t)"};
        c.def.parameters = {{"delta", 0.1}, {"gamma", 0.3}, {"w", 1.2}};
        c.x0 = Vector::Constant(2, 0.5);
        c.t1 = 15;
    } else if (name == QLatin1String("logistic 1-D, t")) {
        c.def.variables = {"x"};
        c.def.rhs = {"x*(1-x)*(1+cos(t))"};
        c.x0 = Vector::Constant(1, 0.1);
        c.t1 = 10;
    } else if (name == QLatin1String("rigid body 3-D")) {
        // Euler's equations of a free rigid body (Hairer, Lubich & Wanner's moments 2, 1, 2/3):
        // bounded both ways, so that the backward runs reach their end as well.
        c.def.variables = {"x", "y", "z"};
        c.def.rhs = {"a*y*z", "b*x*z", "c*x*y"};
        c.def.parameters = {{"a", 1.0 / 6.0}, {"b", -4.0 / 3.0}, {"c", 1.5}};
        c.x0 = Vector::Constant(3, 0.0);
        c.x0[0] = std::cos(1.1);
        c.x0[2] = std::sin(1.1);
        c.t1 = 20;
    } else {
        qFatal("no typed case named %s", qPrintable(name));
    }
    return c;
}

const char *const kTypedCases[] = {"rotation", "arenstorf", "piecewise ?:", "forced Duffing, t",
                                   "logistic 1-D, t", "rigid body 3-D"};

} // namespace

class TestStepKernel : public QObject {
    Q_OBJECT

private slots:
    /// The presets of two, three and four components compile their steps; a field of any size
    /// (linear() beyond the plane) does not need to.
    void presetsOfFixedSizeHaveThem_data()
    {
        QTest::addColumn<QString>("preset");
        for (const char *name : {"rotation", "harmonic", "pendulum", "van-der-pol", "arenstorf", "robertson",
                                 "lotka-volterra", "brusselator", "stiff-drift"})
            QTest::newRow(name) << name;
    }
    void presetsOfFixedSizeHaveThem()
    {
        QFETCH(QString, preset);
        QVERIFY(makePreset(preset.toStdString())->stepKernel() != nullptr);
    }

    void sameRunsWithAndWithout_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("output");
        QTest::addColumn<double>("h");
        QTest::addColumn<double>("t1");
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        int kernels = 0;
        for (const PresetInfo &info : presetCatalog()) {
            if (makePreset(info.name)->stepKernel() == nullptr)
                continue;
            ++kernels;
            const QString name = QString::fromStdString(info.name);
            for (const char *output : {"every step", "frames", "clamped frames", "ends"}) {
                for (const char *method : {"rk4", "dopri5", "dop853"}) {
                    // h does not divide the span: the last step is clipped to land on t1.
                    QTest::addRow("%s %s, %s", method, info.name.c_str(), output)
                        << name << output << info.t1 / 997.3 << info.t1 << method << false;
                    QTest::addRow("%s %s, %s, backward", method, info.name.c_str(), output)
                        << name << output << -info.t1 / 501.7 << -info.t1 << method << false;
                }
                QTest::addRow("dopri5 adaptive %s, %s", info.name.c_str(), output)
                    << name << output << 0.0 << info.t1 << "dopri5" << true;
                QTest::addRow("dopri5 adaptive %s, %s, backward", info.name.c_str(), output)
                    << name << output << 0.0 << -info.t1 << "dopri5" << true;
                // dop853's compiled attempt (StepKernel::dop853Step), its FSAL stage in accept(),
                // and its runs of attempts (dop853Steps) under the combined norm of two estimates.
                QTest::addRow("dop853 adaptive %s, %s", info.name.c_str(), output)
                    << name << output << 0.0 << info.t1 << "dop853" << true;
                QTest::addRow("dop853 adaptive %s, %s, backward", info.name.c_str(), output)
                    << name << output << 0.0 << -info.t1 << "dop853" << true;
            }
        }
        QVERIFY(kernels >= 9);
        // A first try of 1e6 on van der Pol's cubic term: the attempt's end overflows
        // (firstTryOverflows). An adaptive trial that is not finite is a rejection
        // (EmbeddedAdaptive::tryStep), in the kernel's runs of attempts as one by one.
        for (const char *output : {"frames", "ends"})
            for (const char *method : {"dopri5", "dop853"})
                QTest::addRow("%s adaptive van-der-pol, first try 1e6 overflows, %s", method, output)
                    << "van-der-pol" << output << 1e6 << 1e7 << method << true;
        // hλ = −10 per step: RK4's |R| ≈ 291 (dopri5's more), the state overflows on the way.
        for (const char *method : {"rk4", "dopri5", "dop853"})
            for (const char *output : {"every step", "frames", "ends"})
                QTest::addRow("%s stiff-drift diverging, %s", method, output)
                    << "stiff-drift" << output << 0.01 << 10.0 << method << false;
    }
    void sameRunsWithAndWithout()
    {
        QFETCH(QString, preset);
        QFETCH(QString, output);
        QFETCH(double, h);
        QFETCH(double, t1);
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        const std::unique_ptr<System> field = makePreset(preset.toStdString());
        const WithoutKernel plain(*field);
        QVERIFY(plain.stepKernel() == nullptr);
        const InitialValueProblem ivp{0.0, t1, presetX0(preset.toStdString())};
        SolverDef def = fixedDef(method, std::abs(h));
        if (adaptive) {
            def = adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6));
            def.h = std::abs(h); // the first try (0: automatic)
            def.maxSteps = 20000; // dopri5 on the stiff presets stops at it (max-steps), alike
        }
        const OutputDef out = outputOf(output, t1);
        const Outcome compiled = run(*field, def, ivp, out);
        const Outcome general = run(plain, def, ivp, out);
        const QString diff = difference(general, compiled);
        QVERIFY2(diff.isEmpty(), msg(diff));
        // The stiff presets at a thousandth of their span are past RK4's limit and blow up, both
        // ways alike (compared above); every other run reaches t1.
        const bool stiff = preset == QLatin1String("robertson") || preset == QLatin1String("vdpol-testset") ||
                           (preset == QLatin1String("stiff-drift") && (t1 < 0 || t1 == 10.0));
        if (adaptive && h != 0) {
            // 20000 attempts do not cross 1e7 time units of van der Pol (over a million periods).
            QCOMPARE(compiled.result.status, RunStatus::MaxSteps);
            // The overflowing first try, and the one after it, alone: each a rejection, the run
            // still at t0. maxSteps = 1: the loop's own attempt (a run of attempts stops before the
            // last one max-steps allows). 2: with the ends only (no frame before 1e6), the first is
            // the kernel's run's (of one attempt), the second the loop's, at the step the rejection
            // cut, still far too long to be accepted.
            for (const std::int64_t attempts : {std::int64_t(1), std::int64_t(2)}) {
                SolverDef first = def;
                first.maxSteps = attempts;
                const Outcome compiledFirst = run(*field, first, ivp, out);
                const QString firstDiff = difference(run(plain, first, ivp, out), compiledFirst);
                QVERIFY2(firstDiff.isEmpty(), msg(firstDiff));
                QCOMPARE(compiledFirst.result.status, RunStatus::MaxSteps);
                QCOMPARE(compiledFirst.result.stats.rejected, attempts);
                QCOMPARE(compiledFirst.result.stats.accepted, std::int64_t(0));
                QCOMPARE(compiledFirst.result.tEnd, 0.0);
            }
        } else if (stiff && adaptive) {
            if (preset == QLatin1String("stiff-drift")) {
                // Backward, y = y0·e^{k|t|} grows: it leaves the doubles at |t| = ln(DBL_MAX/y0)/k
                // (0.7213 for y0 = 1e-5, k = 1000). The error estimate, k·y times the step, overflows
                // a little before the state: the run cannot meet the tolerance there.
                const double tOverflow =
                    (std::log(std::numeric_limits<double>::max()) - std::log(presetX0("stiff-drift")[1])) / 1000.0;
                QCOMPARE(compiled.result.status, RunStatus::StepUnderflow);
                QVERIFY2(std::abs(compiled.result.tEnd) > 0.97 * tOverflow &&
                             std::abs(compiled.result.tEnd) <= tOverflow,
                         msg(QString::number(compiled.result.tEnd)));
            } else {
                // Robertson and vdpol-testset: the steps are held at the pair's stability limit by
                // the stiff eigenvalue (−1e4 … −3e6), not by the tolerance — over 10⁴ accepted steps
                // (a non-stiff run at 1e-6 takes hundreds), to t1 or until max-steps stops the run.
                QVERIFY(compiled.result.stats.accepted > 10000);
                QVERIFY(compiled.result.status == RunStatus::MaxSteps ||
                        (compiled.result.status == RunStatus::Ok && compiled.result.tEnd == t1));
            }
        } else if (stiff) {
            QCOMPARE(compiled.result.status, RunStatus::NonFinite);
            // dop853's 11 stages of growth overflow within its first step on vdpol-testset (hλ ≈ 2000).
            QVERIFY((std::abs(compiled.result.tEnd) > 0 || method == QLatin1String("dop853")) &&
                    std::abs(compiled.result.tEnd) < std::abs(t1));
        } else {
            QVERIFY2(compiled.result.status == RunStatus::Ok, msg(QString::fromStdString(compiled.result.message)));
        }
    }

    /// A typed field of one to four components that one program evaluates has compiled steps on
    /// that program, the same runs bit for bit as its virtual evaluate() (behind WithoutKernel):
    /// every step, frames, clamped frames, the ends; forward and backward; rk4, dopri5 and dop853
    /// fixed, dopri5 and dop853 adaptive (a first try of a tenth of the span: rejections).
    void typedSameRunsWithAndWithout_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("output");
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("direction");
        for (const char *field : kTypedCases)
            for (const char *output : {"every step", "frames", "clamped frames", "ends"})
                for (const double direction : {1.0, -1.0}) {
                    const char *way = direction > 0 ? "" : ", backward";
                    for (const char *method : {"rk4", "dopri5", "dop853"})
                        QTest::addRow("%s %s, %s%s", method, field, output, way)
                            << field << output << method << false << direction;
                    for (const char *method : {"dopri5", "dop853"})
                        QTest::addRow("%s adaptive %s, %s%s", method, field, output, way)
                            << field << output << method << true << direction;
                }
    }
    void typedSameRunsWithAndWithout()
    {
        QFETCH(QString, field);
        QFETCH(QString, output);
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(double, direction);
        const TypedCase c = typedCase(field);
        const ExpressionSystem typed(c.def);
        QVERIFY(typed.evaluatedByProgram());
        QVERIFY(typed.stepKernel() != nullptr);
        const WithoutKernel plain(typed);
        const double t1 = direction * c.t1;
        const InitialValueProblem ivp{0.0, t1, c.x0};
        SolverDef def = fixedDef(method, c.t1 / 997.3); // h does not divide the span: the last step is clipped
        if (adaptive) {
            def = adaptiveDef(method, Tolerance::mixed(1e-9, 1e-9));
            def.h = c.t1 / 10; // too long a first try: rejected, unless a frame cuts it (clamped)
        }
        const OutputDef out = outputOf(output, t1);
        const Outcome compiled = run(typed, def, ivp, out);
        const Outcome general = run(plain, def, ivp, out);
        const QString diff = difference(general, compiled);
        QVERIFY2(diff.isEmpty(), msg(diff));
        QVERIFY2(compiled.result.status == RunStatus::Ok, msg(QString::fromStdString(compiled.result.message)));
        QVERIFY(compiled.result.stats.accepted >= (adaptive ? 10 : 997));
        if (adaptive && output != QLatin1String("clamped frames"))
            QVERIFY(compiled.result.stats.rejected > 0);
    }

    /// A clone's compiled steps are its own, bound to its own variables: they outlive the field
    /// cloned, and clones running at once on two threads (ComputeEngine's workers) give the runs
    /// of one alone.
    void typedClonesHaveTheirOwnSteps()
    {
        const TypedCase c = typedCase(QStringLiteral("arenstorf"));
        const SolverDef def = adaptiveDef("dopri5", Tolerance::mixed(1e-9, 1e-9));
        const InitialValueProblem ivp{0.0, c.t1, c.x0};
        OutputDef out;
        out.kind = OutputDef::Kind::EveryStep;
        auto original = std::make_unique<ExpressionSystem>(c.def);
        const Outcome alone = run(WithoutKernel(*original), def, ivp, out);
        const std::unique_ptr<System> first = original->clone(), second = original->clone();
        QVERIFY(first->stepKernel() != nullptr && second->stepKernel() != nullptr);
        QVERIFY(first->stepKernel() != second->stepKernel() && first->stepKernel() != original->stepKernel());
        original.reset();
        Outcome a, b;
        for (int repeat = 0; repeat < 5; ++repeat) {
            std::thread other([&] { a = run(*first, def, ivp, out); });
            b = run(*second, def, ivp, out);
            other.join();
            QVERIFY2(difference(alone, a).isEmpty(), msg(difference(alone, a)));
            QVERIFY2(difference(alone, b).isEmpty(), msg(difference(alone, b)));
        }
        QVERIFY(alone.result.stats.accepted > 100);
    }

    /// No compiled steps beyond four components (each size is its own instantiation), the field
    /// evaluated by its program still.
    void typedFieldsBeyondFourHaveNone()
    {
        ExpressionDef def;
        def.variables = {"a", "b", "c", "d", "e"};
        def.rhs = {"b", "c", "d", "e", "-a"};
        const ExpressionSystem typed(def);
        QVERIFY(typed.evaluatedByProgram());
        QVERIFY(typed.stepKernel() == nullptr);
    }

    /// The premise of the rows above whose first try overflows: that attempt's end is not finite.
    void firstTryOverflows()
    {
        const std::unique_ptr<System> field = makePreset("van-der-pol");
        const StepKernel *kernel = field->stepKernel();
        QVERIFY(kernel != nullptr);
        const Vector x0 = presetX0("van-der-pol");
        QCOMPARE(x0.size(), Eigen::Index(2));
        std::array<std::array<double, 2>, 7> stages{};
        std::array<double *, 7> k{};
        for (std::size_t j = 0; j < k.size(); ++j)
            k[j] = stages[j].data();
        Vector f0(2);
        field->evaluate(0.0, x0, f0);
        stages[0] = {f0[0], f0[1]};
        double x1[2], err[2];
        QVERIFY(!kernel->dopri5Step(0.0, x0.data(), 1e6, k.data(), x1, err));
    }

    /// rk4Steps is rk4Step applied count times, on the loop's grid t = origin + (first + i)·h.
    void runOfStepsIsTheSteps()
    {
        const std::unique_ptr<System> field = makePreset("van-der-pol", {{"mu", 2.0}});
        const StepKernel *kernel = field->stepKernel();
        QVERIFY(kernel != nullptr);
        const double origin = 0.3, h = 0.0123;
        double one[2] = {2.0, 0.5}, run[2] = {2.0, 0.5}, next[2];
        for (int i = 0; i < 100; ++i) {
            kernel->rk4Step(origin + double(7 + i) * h, one, h, next);
            one[0] = next[0];
            one[1] = next[1];
        }
        QCOMPARE(kernel->rk4Steps(origin, h, 7, 100, run), std::int64_t(100));
        QVERIFY(sameBits(one[0], run[0]) && sameBits(one[1], run[1]));
    }

    /// A run of steps stops before the first step whose end is not finite, the state left at
    /// the last finite one.
    void runStopsBeforeNonFinite()
    {
        const std::unique_ptr<System> field = makePreset("stiff-drift");
        const StepKernel *kernel = field->stepKernel();
        double x[2] = {0.0, 1.0};
        const std::int64_t done = kernel->rk4Steps(0.0, 0.01, 0, 1000, x);
        QVERIFY2(done > 50 && done < 1000, msg(QString::number(done)));
        QVERIFY(std::isfinite(x[0]) && std::isfinite(x[1]));
        QCOMPARE(x[0], 0.01 * double(done)); // x' = 1: exact for RK4
        double next[2];
        kernel->rk4Step(0.01 * double(done), x, 0.01, next);
        QVERIFY(!std::isfinite(next[1]));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestStepKernel)
#include "test_step_kernel.moc"
