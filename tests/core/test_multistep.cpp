// The variable-step, variable-order multistep methods bdf and adams (multistep.h): their
// coefficients and stability facts against the literature, tolerance proportionality on closed
// forms, the stiff references, Robertson's positivity, and the restarts at a bounce and a clamped frame.
#include "support.h"
#include "fieldlab/multistep.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/stability_function.h"

#include <QDebug>
#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

namespace fieldlab {

using namespace fieldlab::testing;

class TestMultistep : public QObject {
    Q_OBJECT

    /// The rows bdf and adams, in a column "method".
    static void bothMethods()
    {
        QTest::addColumn<QString>("method");
        QTest::newRow("bdf") << "bdf";
        QTest::newRow("adams") << "adams";
    }

private slots:
    void orderFactsCoverEveryOrder()
    {
        // A variable-order method has a fact for each of its orders minOrder … order (their values
        // against the literature in stabilityFacts); a method of one order has none.
        for (const char *name : {"bdf", "adams"}) {
            const MethodInfo *info = findMethod(name);
            QVERIFY(info != nullptr && info->orderStabilityFacts != nullptr);
            QCOMPARE(int(info->orderRealLimits().size()), info->order - info->minOrder + 1);
            QCOMPARE(int(info->orderAlphaDegrees().size()), info->order - info->minOrder + 1);
        }
        QVERIFY(findMethod("rk4")->orderRealLimits().empty());
        QVERIFY(findMethod("rk4")->orderAlphaDegrees().empty());
    }

    void coefficients_data()
    {
        QTest::addColumn<QString>("family");
        QTest::addColumn<int>("order");
        QTest::addColumn<QVector<double>>("l");
        QTest::addColumn<double>("errorConstant");
        // Byrne–Hindmarsh (1975) table 1, in CVODE's normalisation l₀ = 1: BDF 2 is
        // (1, 3/2, 1/2), error constant 2/9; Adams 2 (the trapezoid) (1, 2, 1), 1/12.
        QTest::newRow("bdf 1") << "bdf" << 1 << QVector<double>{1, 1} << 0.5;
        QTest::newRow("bdf 2") << "bdf" << 2 << QVector<double>{1, 1.5, 0.5} << 2.0 / 9;
        QTest::newRow("bdf 3") << "bdf" << 3 << QVector<double>{1, 11.0 / 6, 1, 1.0 / 6} << 3.0 / 22;
        QTest::newRow("adams 1") << "adams" << 1 << QVector<double>{1, 1} << 0.5;
        QTest::newRow("adams 2") << "adams" << 2 << QVector<double>{1, 2, 1} << 1.0 / 12;
        QTest::newRow("adams 4") << "adams" << 4 << QVector<double>{1, 24.0 / 9, 22.0 / 9, 8.0 / 9, 1.0 / 9} << 19.0 / 720;
    }

    void coefficients()
    {
        QFETCH(QString, family);
        QFETCH(int, order);
        QFETCH(QVector<double>, l);
        QFETCH(double, errorConstant);
        const NordsieckCoefficients c =
            nordsieckCoefficients(family == "bdf" ? MultistepFamily::Bdf : MultistepFamily::Adams, order);
        QCOMPARE(int(c.l.size()), l.size());
        for (int j = 0; j < l.size(); ++j)
            QVERIFY2(std::abs(c.l[std::size_t(j)] - l[j]) < 1e-14,
                     msg(QStringLiteral("l%1 = %2, expected %3").arg(j).arg(c.l[std::size_t(j)], 0, 'g', 16).arg(l[j])));
        QVERIFY(std::abs(c.errorConstant - errorConstant) < 1e-14);
    }

    void stabilityFacts_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("alpha");
        QTest::addColumn<double>("realLimit");
        const double inf = std::numeric_limits<double>::infinity();
        // Hairer–Wanner II, table V.2.1: A(α) of BDF 3, 4, 5 = 86.03°, 73.35°, 51.84°; BDF 1, 2
        // A-stable. Adams–Moulton 3 and 4 (orders): real intervals (−6, 0) and (−3, 0) (HW I, III.3).
        QTest::newRow("bdf 1") << "bdf" << 1 << 90.0 << inf;
        QTest::newRow("bdf 2") << "bdf" << 2 << 90.0 << inf;
        QTest::newRow("bdf 3") << "bdf" << 3 << 86.03 << inf;
        QTest::newRow("bdf 4") << "bdf" << 4 << 73.35 << inf;
        QTest::newRow("bdf 5") << "bdf" << 5 << 51.84 << inf;
        // adams iterates its corrector by fixed point, which converges only while h|λ| < l₁ = 1/β₀
        // (1, 2, 12/5, 8/3 at orders 1–4): its limit is the smaller of that and the formula's own
        // (Adams–Moulton 5: 1.84 < 720/251).
        QTest::newRow("adams 1") << "adams" << 1 << 0.0 << 1.0;
        QTest::newRow("adams 2") << "adams" << 2 << 0.0 << 2.0;
        QTest::newRow("adams 3") << "adams" << 3 << 0.0 << 12.0 / 5;
        QTest::newRow("adams 4") << "adams" << 4 << 0.0 << 8.0 / 3;
        QTest::newRow("adams 5") << "adams" << 5 << 0.0 << realAxisStabilityLimit(LinearMultistepFormula::AdamsMoulton, 5);
    }

    void adamsMoultonFormulaLimits_data()
    {
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("realLimit");
        const double inf = std::numeric_limits<double>::infinity();
        // The formulas themselves, solved exactly: Adams–Moulton 1, 2 A-stable (implicit Euler,
        // the trapezoid); 3 and 4 (orders) real intervals (−6, 0) and (−3, 0) (HW I, III.3).
        QTest::newRow("AM 1") << 1 << inf;
        QTest::newRow("AM 2") << 2 << inf;
        QTest::newRow("AM 3") << 3 << 6.0;
        QTest::newRow("AM 4") << 4 << 3.0;
    }

    void adamsMoultonFormulaLimits()
    {
        QFETCH(int, order);
        QFETCH(double, realLimit);
        const double r = realAxisStabilityLimit(LinearMultistepFormula::AdamsMoulton, order);
        if (std::isinf(realLimit))
            QVERIFY2(std::isinf(r), msg(QStringLiteral("limit %1, expected ∞").arg(r)));
        else
            QVERIFY2(std::abs(r - realLimit) < 1e-6 * realLimit, msg(QStringLiteral("limit %1, expected %2").arg(r).arg(realLimit)));
    }

    void stabilityFacts()
    {
        // What `methods` prints is computed (boundary locus, growth of ρ − zσ), not typed.
        QFETCH(QString, method);
        QFETCH(int, order);
        QFETCH(double, alpha);
        QFETCH(double, realLimit);
        const MethodInfo *info = findMethod(method.toStdString());
        QVERIFY(info != nullptr);
        QCOMPARE(info->minOrder, 1);
        const double a = info->orderAlphaDegrees()[std::size_t(order - 1)];
        const double r = info->orderRealLimits()[std::size_t(order - 1)];
        qInfo().noquote() << QStringLiteral("%1 order %2: A(α) α = %3°, real axis limit %4").arg(method).arg(order).arg(a, 0, 'f', 3).arg(r);
        QVERIFY2(std::abs(a - alpha) < 0.01, msg(QStringLiteral("α = %1°, expected %2°").arg(a).arg(alpha)));
        if (std::isinf(realLimit))
            QVERIFY(std::isinf(r));
        else
            QVERIFY2(std::abs(r - realLimit) < 1e-6 * realLimit, msg(QStringLiteral("limit %1, expected %2").arg(r).arg(realLimit)));
    }

    void toleranceProportionality_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        // Global error ∝ tol^{slope}: an adaptive method whose error follows its tolerance
        // (slope near 1; a variable-order method a little below, its order rising as tol falls),
        // and no more than 500 tol (BDF damps the oscillator: 221 tol at 1e-9 over 1.6 periods).
        QTest::newRow("bdf harmonic") << "bdf" << "harmonic" << 10.0 << 0.7 << 1.2;
        QTest::newRow("bdf decay") << "bdf" << "decay" << 5.0 << 0.7 << 1.2;
        QTest::newRow("adams harmonic") << "adams" << "harmonic" << 10.0 << 0.7 << 1.2;
        QTest::newRow("adams decay") << "adams" << "decay" << 5.0 << 0.7 << 1.2;
    }

    void toleranceProportionality()
    {
        QFETCH(QString, method);
        QFETCH(QString, preset);
        QFETCH(double, t1);
        QFETCH(double, low);
        QFETCH(double, high);
        const auto system = makePreset(preset.toStdString());
        const Vector x0 = presetX0(preset.toStdString());
        const Vector truth = exact(*system, 0, x0, t1);
        std::vector<double> tols, errors;
        QString table;
        for (double tol = 1e-4; tol >= 1e-10; tol /= 10) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef(method, tol), 0, t1, x0, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            const double error = (lastState(traj) - truth).norm();
            tols.push_back(tol);
            errors.push_back(error);
            table += QStringLiteral(" tol %1: error %2, %3 steps, %4 f, %5 order changes;")
                         .arg(tol).arg(error, 0, 'e', 2).arg(result.stats.accepted).arg(result.stats.fEvals)
                         .arg(result.stats.orderChanges);
        }
        const double slope = logLogSlope(tols, errors);
        qInfo().noquote() << QStringLiteral("%1 on %2: slope %3;").arg(method, preset).arg(slope, 0, 'f', 3) << table;
        QVERIFY2(slope >= low && slope <= high, msg(QStringLiteral("slope %1 outside [%2, %3]").arg(slope).arg(low).arg(high)));
        for (std::size_t i = 0; i < tols.size(); ++i)
            QVERIFY2(errors[i] <= 500 * tols[i], msg(QStringLiteral("error %1 at tol %2").arg(errors[i]).arg(tols[i])));
    }

    void stiffReferences_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("rtol");
        QTest::addColumn<double>("atol");
        QTest::addColumn<QVector<double>>("reference");
        QTest::addColumn<double>("factor");
        // The references of test_stiff (Hairer–Wanner test set, METHODS.md §8), from support.h.
        const QVector<double> &vdpol = kVdpolTestsetReference;
        const QVector<double> &rober = kRobertsonReference;
        QTest::newRow("vdpol-testset 1e-6") << "vdpol-testset" << 2.0 << 1e-6 << 1e-6 << vdpol << 1.0;
        QTest::newRow("vdpol-testset 1e-8") << "vdpol-testset" << 2.0 << 1e-8 << 1e-8 << vdpol << 1.0;
        QTest::newRow("robertson 1e-6/1e-10") << "robertson" << 1e11 << 1e-6 << 1e-10 << rober << 1.0;
        QTest::newRow("robertson 1e-8/1e-14") << "robertson" << 1e11 << 1e-8 << 1e-14 << rober << 1.0;
    }

    void stiffReferences()
    {
        // bdf within the tolerance as test_stiff holds radau5 to it: |yᵢ − refᵢ| ≤ K (atol + rtol|refᵢ|)
        // with K = 1. bdf's error test (CVODE's ‖Δ‖·β_q/(q + 1) ≤ 1) controls the local error per
        // step; it works to rtol' = rtol^{4/3} (MethodEntry::toleranceExponent) so that the global
        // error is the user's tolerance. Measured: 0.27 and 0.10 on vdpol (ε = 10⁻⁶), 0.05 and 0.025
        // on Robertson (at the user's own tolerance they were 14.5, 35.3, 0.5 and 3.2). On Robertson,
        // every component stays ≥ −atol over the whole run (every step's end is seen).
        QFETCH(QString, preset);
        QFETCH(double, t1);
        QFETCH(double, rtol);
        QFETCH(double, atol);
        QFETCH(QVector<double>, reference);
        QFETCH(double, factor);
        const auto system = makePreset(preset.toStdString());
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef("bdf", Tolerance::mixed(atol, rtol)), 0, t1,
                                     presetX0(preset.toStdString()), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const Vector end = lastState(traj);
        const std::vector<double> shares = allowanceShares(end, reference, atol, rtol);
        QString table;
        double worst = 0;
        for (int i = 0; i < end.size(); ++i) {
            worst = std::max(worst, shares[std::size_t(i)]);
            table += QStringLiteral(" y%1 = %2 (|error| %3 = %4 of the allowance)")
                         .arg(i + 1).arg(end[i], 0, 'g', 16).arg(std::abs(end[i] - reference[i]), 0, 'e', 2)
                         .arg(shares[std::size_t(i)], 0, 'f', 3);
        }
        double lowest = 0;
        for (std::size_t s = 0; s < traj.size(); ++s)
            lowest = std::min(lowest, traj.state(s).minCoeff());
        qInfo().noquote() << QStringLiteral("bdf %1, rtol %2, atol %3: %4 accepted, %5 rejected, %6 f, %7 Jacobians, "
                                            "%8 LU, %9 Newton iterations, %10 order changes; lowest component %11;")
                                 .arg(preset).arg(rtol).arg(atol).arg(result.stats.accepted).arg(result.stats.rejected)
                                 .arg(result.stats.fEvals).arg(result.stats.jacobianEvals).arg(result.stats.luDecompositions)
                                 .arg(result.stats.newtonIterations).arg(result.stats.orderChanges).arg(lowest)
                          << table;
        QVERIFY2(worst <= factor, msg(QStringLiteral("error %1 × the allowance").arg(worst)));
        if (preset == "robertson")
            QVERIFY2(lowest >= -atol, msg(QStringLiteral("a component went down to %1 < −atol").arg(lowest)));
        QVERIFY(result.stats.orderChanges > 0);
        QVERIFY(result.stats.jacobianEvals > 0 && result.stats.jacobianEvals < result.stats.accepted);
        QVERIFY(result.stats.luDecompositions < result.stats.accepted);
    }

    void adamsOnArenstorf()
    {
        // A non-stiff orbit that needs adaptive steps: one period back to the start within 10⁴ tol
        // (the orbit amplifies the local errors: measured 920, 300, 670 and 2,470 tol at 1e-8, 1e-10,
        // 1e-11 and 1e-12), at high order (the order climbs past 4). At 1e-11 and 1e-12 it used to
        // end at hmin near t = 0.0056 (order 8, the estimate 1.8 tol whatever h): LSODE's lowering
        // of the order after a failed error test is what lets it through.
        const auto system = makePreset("arenstorf");
        const Vector x0 = presetX0("arenstorf");
        const double period = 17.0652165601579625588917206249;
        for (double tol : {1e-8, 1e-10, 1e-11, 1e-12}) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef("adams", tol), 0, period, x0, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            const double error = (lastState(traj) - x0).head(2).norm();
            qInfo().noquote() << QStringLiteral("adams on Arenstorf, tol %1: position error %2 after one period, %3 "
                                                "steps, %4 rejected, %5 f, %6 order changes")
                                     .arg(tol).arg(error, 0, 'e', 2).arg(result.stats.accepted).arg(result.stats.rejected)
                                     .arg(result.stats.fEvals).arg(result.stats.orderChanges);
            QVERIFY2(error < 1e4 * tol, msg(QStringLiteral("error %1").arg(error)));
            QCOMPARE(result.stats.jacobianEvals, std::int64_t(0));
        }
    }

    void restartAtBounce_data() { bothMethods(); }

    void restartAtBounce()
    {
        // Free fall from 1 m, restitution 0.8: bounces at t = √(2/g) and 2·0.8·√(2g)/g later. Each
        // bounce starts the history again at order 1 (restarts = 1 + bounces), the step records show
        // the step falling back at the bounce, and the end state is the closed form within tolerance.
        QFETCH(QString, method);
        const ParticleSystem particles(droppedBall());
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(particles, adaptiveDef(method, 1e-8), 0, 1.5, particles.initialState(), traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(result.stats.restarts, std::int64_t(3));
        Trajectory byRk4;
        run(particles, fixedDef("rk4", 0.001), 0, 1.5, particles.initialState(), byRk4);
        const double difference = (lastState(traj) - lastState(byRk4)).norm();
        // At the first bounce the step the history had grown to (cut by the event) falls back to
        // what order 1 allows: the first rejected attempt is the restart's.
        double bounce = -1, before = 0, after = 0;
        for (const StepRecord &s : traj.steps) {
            if (!s.accepted && bounce < 0)
                bounce = s.t;
            if (s.accepted && bounce < 0)
                before = std::max(before, s.h);
            else if (s.accepted && after == 0)
                after = s.h;
        }
        const double g = 9.81;
        QVERIFY2(std::abs(bounce - std::sqrt(2 / g)) < 1e-3, msg(QStringLiteral("first rejection at t = %1").arg(bounce)));
        qInfo().noquote() << QStringLiteral("%1 on a bouncing ball: %2 restarts, %3 steps, last step before the "
                                            "bounce %4, first after %5, |x − rk4| = %6")
                                 .arg(method).arg(result.stats.restarts).arg(result.stats.accepted).arg(before)
                                 .arg(after).arg(difference, 0, 'e', 2);
        QVERIFY2(after < 1e-3 * before, msg(QStringLiteral("step %1 after the bounce, %2 before").arg(after).arg(before)));
        QVERIFY2(difference < 1e-5, msg(QStringLiteral("|x − rk4| = %1").arg(difference)));
    }

    void clampedFramesRestartTheHistory_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("allowance"); // the worst frame's error stays below it, in tolerances (atol + rtol·|x|)
        // bdf works to rtol^{4/3} (MethodEntry::toleranceExponent) so that its global error is the
        // user's tolerance: every frame within it (measured 0.30). adams' global error follows its
        // tolerance without being bounded by it (exponent 1; the unclamped run ends 91 tolerances
        // off): its worst frame measured 25.8 tolerances, bounded at 40.
        QTest::newRow("bdf") << "bdf" << 1.0;
        QTest::newRow("adams") << "adams" << 40.0;
    }

    void clampedFramesRestartTheHistory()
    {
        // A frame the step is clamped to (FrameMode::Clamp) is a step end the method did not
        // choose: the history restarts there at order 1, as at a bounce (restarts = 1 + the 39
        // frames inside (0, 10)); the step records show the step falling back after every frame,
        // and every frame is within the row's allowance of the closed form. The cost is the
        // restarts': bdf 1,600 steps against 449, adams 680 against 145.
        QFETCH(QString, method);
        QFETCH(double, allowance);
        const auto harmonic = makePreset("harmonic");
        const double tol = 1e-8, interval = 0.25;
        Trajectory plain, framed;
        const RunResult a = run(*harmonic, adaptiveDef(method, tol), 0, 10, vec({1, 0}), plain);
        OutputDef clamp;
        clamp.kind = OutputDef::Kind::Frames;
        clamp.frameInterval = interval;
        clamp.frameMode = FrameMode::Clamp;
        clamp.recordSteps = true;
        const RunResult b = run(*harmonic, adaptiveDef(method, tol), 0, 10, vec({1, 0}), framed, clamp);
        QVERIFY2(b.status == RunStatus::Ok, b.message.c_str());
        QCOMPARE(a.stats.restarts, std::int64_t(1));
        QCOMPARE(b.stats.restarts, std::int64_t(40));
        // The worst frame's error in units of the tolerance, atol + rtol·|x| of the closed form.
        double worst = 0;
        for (std::size_t i = 0; i < framed.times.size(); ++i)
            for (double share : allowanceShares(framed.state(i), exact(*harmonic, 0, vec({1, 0}), framed.times[i]), tol, tol))
                worst = std::max(worst, share);
        const double plainError = (lastState(plain) - exact(*harmonic, 0, vec({1, 0}), 10)).norm();
        // The first step after each frame against the longest of the interval before it.
        double worstRatio = 0, longest = 0, frame = interval;
        bool seek = false;
        for (const StepRecord &s : framed.steps) {
            if (!s.accepted)
                continue;
            if (seek && std::abs(s.t - frame) <= 1e-12) {
                worstRatio = std::max(worstRatio, s.h / longest);
                seek = false;
                longest = 0;
                frame += interval;
            } else {
                longest = std::max(longest, s.h);
                seek = s.t + s.h >= frame - 1e-12;
            }
        }
        qInfo().noquote() << QStringLiteral("%1, clamped frames every 0.25: %2 steps (%3 unclamped), %4 restarts, "
                                            "worst frame %5 of the tolerance, end error %6 (%7 unclamped), first "
                                            "step after a frame at most %8 of the interval's longest")
                                 .arg(method).arg(b.stats.accepted).arg(a.stats.accepted).arg(b.stats.restarts)
                                 .arg(worst, 0, 'f', 3)
                                 .arg((lastState(framed) - exact(*harmonic, 0, vec({1, 0}), 10)).norm(), 0, 'e', 2)
                                 .arg(plainError, 0, 'e', 2).arg(worstRatio, 0, 'e', 2);
        QVERIFY2(worst < allowance, msg(QStringLiteral("worst frame %1 of the tolerance, allowed %2").arg(worst).arg(allowance)));
        QVERIFY2(worstRatio > 0 && worstRatio < 0.1,
                 msg(QStringLiteral("first step after a frame %1 of the longest before").arg(worstRatio)));
        QCOMPARE(frame, 10.0);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestMultistep)
#include "test_multistep.moc"
