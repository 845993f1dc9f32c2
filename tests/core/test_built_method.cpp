// A method built once (ControlledStepper) runs as integrate(system, SolverDef) builds it: every
// sample, step record, status, message and count bit for bit, for every method of the catalogue.
// And a built method reused gives each run what a fresh build would: the caches of the last run
// (FSAL derivatives, Newton Jacobians and factorisations, RADAU5's extrapolation) and the
// controller's memory (its last error, its last rejection) do not leak into the next. A warm
// stepper's run allocates nothing (short runs are cheap: the fixed cost of a call is the loop's).
// Each row declares the status its run ends with, asserted by every test: all reach t1 but the
// rows stopped at max_steps, whose warm runs allocate only for their message, never a step.

#include "alloc_counter.h"
#include "run_comparison.h"
#include "support.h"

#include "fieldlab/controlled_stepper.h"
#include "fieldlab/particle_system.h"

#include <QTest>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// The problems a row runs: nonlinear with rejections (van der Pol, μ = 5), stiff (Robertson),
/// and a ball bouncing on a ground (events, a SecondOrderSystem: the reduced implicit form).
std::unique_ptr<System> makeField(const QString &field)
{
    if (field == QLatin1String("bouncing-ball")) {
        ParticlesDef def;
        ParticleDef ball;
        ball.x = {0, 1};
        ball.v = {0.5, 0};
        def.particles = {ball};
        GroundDef ground;
        ground.restitution = 0.8;
        def.effects = {GravityDef{}, ground};
        return std::make_unique<ParticleSystem>(def);
    }
    if (field == QLatin1String("van-der-pol"))
        return makePreset("van-der-pol", {{"mu", 5.0}});
    return makePreset(field.toStdString());
}

/// Two runs of a field: the one compared (b), and another one before it (a) that ends where b
/// starts, from another state, so that a cached derivative of a's end would be wrong for b.
struct Runs {
    InitialValueProblem a, b;
};

Runs runsOf(const QString &field, const System &system)
{
    Runs runs;
    if (field == QLatin1String("bouncing-ball")) {
        const Vector x0 = static_cast<const ParticleSystem &>(system).initialState();
        Vector other = x0;
        other[1] += 0.5; // higher up
        runs.a = {-1.0, 0.0, other};
        runs.b = {0.0, 2.0, x0};
    } else if (field == QLatin1String("robertson")) {
        runs.a = {-0.3, 0.0, vec({0.9, 0.0, 0.1})};
        runs.b = {0.0, 0.4, vec({1.0, 0.0, 0.0})};
    } else {
        runs.a = {-2.0, 0.0, vec({1.0, -1.0})};
        runs.b = {0.0, 6.0, vec({2.0, 0.0})};
    }
    return runs;
}

/// Every step end and every step attempt.
OutputDef everything()
{
    OutputDef output;
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.frameInterval = 0.05;
    output.recordSteps = true;
    return output;
}

Outcome fresh(const System &system, const SolverDef &def, const InitialValueProblem &ivp)
{
    Outcome out;
    out.result = integrate(system, def, ivp, everything(), out.trajectory);
    return out;
}

Outcome withBuilt(const System &system, ControlledStepper &stepper, const InitialValueProblem &ivp)
{
    Outcome out;
    out.result = integrate(system, stepper, ivp, everything(), out.trajectory);
    return out;
}

/// Keeps nothing: what a run allocates is then the loop's and the method's own.
struct DiscardingObserver final : Observer {
    double last = 0;
    void onSample(double, const Vector &x) override { last = x[0]; }
};

/// A built method's second run of ivp (the first one warms it), the heap allocations it made, and
/// whether it took the first run's steps (the same run twice: the same accepted and rejected ones).
struct Warm {
    RunResult result;
    unsigned long long made = 0;
    bool sameSteps = false;
    std::int64_t firstAccepted = 0, firstRejected = 0;
};

Warm warmRun(const System &system, const SolverDef &def, const InitialValueProblem &ivp, const OutputDef &output)
{
    ControlledStepper stepper(def, system);
    DiscardingObserver observer;
    const RunResult first = integrate(system, stepper, ivp, output, observer);
    Warm warm;
    const unsigned long long before = bench::allocationCount();
    warm.result = integrate(system, stepper, ivp, output, observer);
    warm.made = bench::allocationCount() - before;
    warm.firstAccepted = first.stats.accepted;
    warm.firstRejected = first.stats.rejected;
    warm.sameSteps = warm.result.stats.accepted == first.stats.accepted && warm.result.stats.rejected == first.stats.rejected;
    return warm;
}

} // namespace

class TestBuiltMethod : public QObject {
    Q_OBJECT

private:
    /// Every method of the catalogue × its step modes × the three problems.
    static void rows() { rowsBody(false); }
    static SolverDef rowDef()
    {
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(double, h);
        QFETCH(qint64, maxSteps);
        SolverDef def = adaptive ? adaptiveDef(method, Tolerance::mixed(1e-5, 1e-5)) : fixedDef(method, h);
        if (adaptive)
            def.h = h;
        def.maxSteps = maxSteps;
        return def;
    }
    /// The status the row's run ends with, as the data declare it.
    static RunStatus rowStatus()
    {
        QFETCH(int, status);
        return RunStatus(status);
    }
    /// The warm runs that still allocate, by method and field (issue 18, left): bdf's and adams'
    /// Nordsieck history, a vector of q + 1 vectors, grows and shrinks with the order and is copied
    /// whole at each step (to undo a rejected one); an implicit method on a particle system builds
    /// its sparse Jacobian (and the reduced form its pattern and factorisation) at each step.
    static bool stillAllocates(const MethodInfo &info, const char *field)
    {
        if (info.name == "bdf" || info.name == "adams")
            return true;
        return info.implicit && std::strcmp(field, "bouncing-ball") == 0;
    }
    /// withoutAllocating: without the runs stillAllocates names.
    static void rowsBody(bool withoutAllocating)
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("h"); // 0: an automatic first step
        QTest::addColumn<qint64>("maxSteps");
        QTest::addColumn<int>("status"); // the RunStatus the run ends with
        // The heap allocations a warm run makes at most (warmRunAllocatesNothing): none for a run
        // that reaches t1; for one stopped at max_steps, those of its message, measured with the
        // length of the t it names (%g, six digits at most): 4 for "t = 0.2", 6 for "t = 0.273494"
        // or "3.40916e-06", and 16 for rosenbrock23's, which also explains its internal tolerance.
        QTest::addColumn<int>("allocations");
        // Every method reaches t1 on the three problems (Robertson's span, 0.4, ends before it is
        // stiff enough to stop an explicit method at 4000 steps or fixed steps of 1e-4).
        constexpr qint64 kBound = 4000;
        const int ok = int(RunStatus::Ok);
        for (const MethodInfo &info : methodCatalog()) {
            const QString method = QString::fromStdString(info.name);
            for (const char *field : {"van-der-pol", "robertson", "bouncing-ball"}) {
                if (info.secondOrder && std::strcmp(field, "robertson") == 0)
                    continue; // not X = (x, v)
                if (withoutAllocating && stillAllocates(info, field))
                    continue;
                const double fixedH = std::strcmp(field, "robertson") == 0 ? 1e-4 : 0.02;
                if (!info.adaptiveOnly)
                    QTest::addRow("%s fixed %s", info.name.c_str(), field) << field << method << false << fixedH << kBound * 100 << ok << 0;
                if (!info.fixedOnly) {
                    QTest::addRow("%s adaptive %s", info.name.c_str(), field) << field << method << true << 0.0 << kBound << ok << 0;
                    // A first step given: no initial estimate seeds the FSAL derivative at t0.
                    QTest::addRow("%s adaptive h given %s", info.name.c_str(), field) << field << method << true << 1e-3 << kBound << ok << 0;
                    // A first step far too long: rejected at once (RADAU5's first rejection takes 0.1 h).
                    QTest::addRow("%s adaptive h too long %s", info.name.c_str(), field) << field << method << true << 0.5 << kBound << ok << 0;
                }
                // A run stopped by its step bound (van der Pol takes more than 10 steps with every
                // method): the same early end and message from a built method.
                if (std::strcmp(field, "van-der-pol") == 0)
                    QTest::addRow("%s stopped at max_steps %s", info.name.c_str(), field)
                        << field << method << !info.fixedOnly << (info.fixedOnly ? fixedH : 0.0) << qint64(10)
                        << int(RunStatus::MaxSteps) << (info.name == "rosenbrock23" ? 16 : 6);
            }
        }
    }

private slots:
    void builtEqualsDefinition_data() { rows(); }
    /// integrate(system, stepper, …) is integrate(system, stepper.def(), …), bit for bit.
    void builtEqualsDefinition()
    {
        QFETCH(QString, field);
        const SolverDef def = rowDef();
        const std::unique_ptr<System> system = makeField(field);
        const Runs runs = runsOf(field, *system);
        const Outcome expected = fresh(*system, def, runs.b);
        ControlledStepper stepper(def, *system);
        const Outcome built = withBuilt(*system, stepper, runs.b);
        const QString diff = difference(expected, built);
        QVERIFY2(diff.isEmpty(), msg(diff));
        QVERIFY2(expected.result.stats.accepted > 0, msg(QString::fromStdString(expected.result.message)));
        QVERIFY2(expected.result.status == rowStatus(), msg(QString::fromStdString(expected.result.message)));
    }

    void reuseEqualsFreshBuilds_data() { rows(); }
    /// One stepper for run a, then run b, then b again: each b is a fresh build's b.
    void reuseEqualsFreshBuilds()
    {
        QFETCH(QString, field);
        const SolverDef def = rowDef();
        const std::unique_ptr<System> system = makeField(field);
        const Runs runs = runsOf(field, *system);
        const Outcome expectedA = fresh(*system, def, runs.a);
        const Outcome expectedB = fresh(*system, def, runs.b);
        ControlledStepper stepper(def, *system);
        const Outcome a = withBuilt(*system, stepper, runs.a);
        const Outcome b = withBuilt(*system, stepper, runs.b);
        const Outcome again = withBuilt(*system, stepper, runs.b);
        QString diff = difference(expectedA, a);
        QVERIFY2(diff.isEmpty(), msg("run a: " + diff));
        diff = difference(expectedB, b);
        QVERIFY2(diff.isEmpty(), msg("run b after a: " + diff));
        diff = difference(expectedB, again);
        QVERIFY2(diff.isEmpty(), msg("run b after b: " + diff));
        QVERIFY2(expectedA.result.status == rowStatus(), msg(QString::fromStdString(expectedA.result.message)));
        QVERIFY2(expectedB.result.status == rowStatus(), msg(QString::fromStdString(expectedB.result.message)));
    }

    void warmRunAllocatesNothing_data() { rowsBody(true); }
    /// After a first run of the same problem, a run through the stepper makes no heap allocation:
    /// every buffer (the loop's state, the stages, the event search, the first step's estimate)
    /// is kept, and the result's message fits the string's own storage. Every-step output to an
    /// observer that keeps nothing, then steps and frames; counted by replacing malloc
    /// (alloc_counter.cpp; not under a sanitizer). Every method but the runs stillAllocates names:
    /// the implicit ones keep their Jacobians, iteration matrices and factorisations with the stepper.
    void warmRunAllocatesNothing()
    {
        if (!bench::allocationCountAvailable())
            QSKIP("allocations are not counted in this build (a sanitizer's allocator)");
        QFETCH(QString, field);
        QFETCH(int, allocations);
        const SolverDef def = rowDef();
        const std::unique_ptr<System> system = makeField(field);
        const Runs runs = runsOf(field, *system);
        const auto stepsTaken = [](const Warm &warm) {
            return msg(QStringLiteral("the warm run took %1 accepted and %2 rejected steps, the first %3 and %4")
                           .arg(warm.result.stats.accepted).arg(warm.result.stats.rejected)
                           .arg(warm.firstAccepted).arg(warm.firstRejected));
        };
        // Every step, then steps and frames (the frames' sampler is kept with the stepper too).
        for (const OutputDef &output : {OutputDef{}, everything()}) {
            const char *kind = output.kind == OutputDef::Kind::EveryStep ? "every step" : "steps and frames";
            const Warm warm = warmRun(*system, def, runs.b, output);
            QVERIFY2(warm.result.status == rowStatus(), msg(QString::fromStdString(warm.result.message)));
            QVERIFY2(warm.sameSteps, stepsTaken(warm));
            QVERIFY2(warm.made <= static_cast<unsigned long long>(allocations),
                     msg(QStringLiteral("%1 allocations in a warm run of %2 steps (%3), at most %4")
                             .arg(warm.made).arg(warm.result.stats.accepted).arg(kind).arg(allocations)));
            if (warm.result.status == RunStatus::Ok)
                continue;
            // A run stopped early allocates for its message, none a step: stopped at twice the
            // steps, at most 2 more (a longer t), where one a step would make 10 more.
            constexpr unsigned long long kNumberLengths = 2;
            SolverDef longer = def;
            longer.maxSteps *= 2;
            const Warm twice = warmRun(*system, longer, runs.b, output);
            QCOMPARE(twice.result.status, warm.result.status);
            QVERIFY2(twice.sameSteps, stepsTaken(twice));
            QVERIFY2(twice.result.stats.accepted + twice.result.stats.rejected > warm.result.stats.accepted + warm.result.stats.rejected,
                     msg(QString::fromStdString(twice.result.message)));
            QVERIFY2(twice.made <= warm.made + kNumberLengths,
                     msg(QStringLiteral("%1 allocations stopped at %2 steps, %3 at %4 (%5)")
                             .arg(warm.made).arg(def.maxSteps).arg(twice.made).arg(longer.maxSteps).arg(kind)));
        }
    }

    void freshCallAllocatesLittle_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<int>("bound");
        // Measured on the rotation with y(t1) only (issue 18, a call's fixed cost): before the
        // method entries held their prepared rows and the RK4 stages were sized on first use,
        // 11, 25, 45 and 93 allocations.
        QTest::newRow("euler") << QStringLiteral("euler") << false << 8;
        QTest::newRow("rk4") << QStringLiteral("rk4") << false << 5;
        QTest::newRow("bs23") << QStringLiteral("bs23") << true << 19;
        QTest::newRow("dopri5") << QStringLiteral("dopri5") << true << 28;
    }
    /// integrate(system, def, …) builds its method each call, but nothing a method's entry can hold
    /// once (its tableau's combinations) and no stage its path does not use (RK4 on a compiled
    /// field): the stepper, its stage vectors, the loop's state and the frames' sampler remain.
    void freshCallAllocatesLittle()
    {
        if (!bench::allocationCountAvailable())
            QSKIP("allocations are not counted in this build (a sanitizer's allocator)");
        QFETCH(QString, method);
        QFETCH(bool, adaptive);
        QFETCH(int, bound);
        const std::unique_ptr<System> rotation = makePreset("rotation");
        const SolverDef def = adaptive ? adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)) : fixedDef(method, 0.1);
        const InitialValueProblem ivp{0.0, 6.0, vec({1.0, 0.0})};
        OutputDef ends;
        ends.kind = OutputDef::Kind::Frames;
        ends.frameInterval = ivp.t1;
        DiscardingObserver observer;
        const RunResult first = integrate(*rotation, def, ivp, ends, observer);
        QCOMPARE(first.status, RunStatus::Ok);
        const unsigned long long before = bench::allocationCount();
        const RunResult again = integrate(*rotation, def, ivp, ends, observer);
        const unsigned long long made = bench::allocationCount() - before;
        QCOMPARE(again.stats.accepted, first.stats.accepted);
        QVERIFY2(made <= static_cast<unsigned long long>(bound),
                 msg(QStringLiteral("%1 allocations in a call, at most %2").arg(made).arg(bound)));
    }

    /// A stepper is built for one system: another one is refused, by name of the method.
    void anotherSystemRefused()
    {
        const std::unique_ptr<System> rotation = makePreset("rotation");
        const std::unique_ptr<System> other = makePreset("rotation");
        ControlledStepper stepper(fixedDef(QStringLiteral("rk4"), 0.1), *rotation);
        Trajectory trajectory;
        const RunResult r = integrate(*other, stepper, {0.0, 1.0, vec({1.0, 0.0})}, {}, trajectory);
        QCOMPARE(r.status, RunStatus::InvalidInput);
        QCOMPARE(QString::fromStdString(r.message), QStringLiteral("method: rk4 was built for another system"));
        QCOMPARE(trajectory.size(), std::size_t(0));
    }

    /// The overload validates the run as integrate(SolverDef) does, with the same message.
    void invalidRunRefusedAlike()
    {
        const std::unique_ptr<System> rotation = makePreset("rotation");
        const SolverDef def = fixedDef(QStringLiteral("rk4"), 0.1);
        ControlledStepper stepper(def, *rotation);
        const InitialValueProblem ivp{0.0, 0.0, vec({1.0, 0.0})};
        Trajectory t1, t2;
        const RunResult expected = integrate(*rotation, def, ivp, {}, t1);
        const RunResult built = integrate(*rotation, stepper, ivp, {}, t2);
        QCOMPARE(built.status, RunStatus::InvalidInput);
        QCOMPARE(built.message, expected.message);
        QCOMPARE(built.message, std::string("t1: must differ from t0"));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestBuiltMethod)
#include "test_built_method.moc"
