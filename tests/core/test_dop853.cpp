// DOP853, Dormand–Prince 8(5,3) as in Hairer's dop853.f (METHODS.md §10): its coefficients meet
// the order conditions they are published for, the fixed-step formula has order 8, the adaptive
// error follows the tolerance, the order-7 dense output converges as promised and costs its 3
// extra evaluations only on a step that is interpolated, Hairer's combined error norm, and on the
// Arenstorf orbit at tight tolerances it needs fewer evaluations of f than dopri5.

#include "fieldlab/dormand_prince.h"
#include "fieldlab/embedded_rk.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include "support.h"

#include <QtTest/QtTest>

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

OutputDef frames(double interval)
{
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = interval;
    output.frameMode = FrameMode::Hermite; // the method's own dense output where it has one
    return output;
}

/// The errors of errorOf(h) at h = h0, h0/2, … h0/8 (four: order 8 leaves no more between the
/// pre-asymptotic range and round-off) and their log–log slope.
template <class ErrorOf>
std::pair<double, std::vector<double>> slopeOverHalvings(double h0, ErrorOf errorOf)
{
    std::vector<double> hs, errors;
    for (int k = 0; k < 4; ++k) {
        hs.push_back(h0 / double(1 << k));
        errors.push_back(errorOf(hs.back()));
    }
    return {logLogSlope(hs, errors), errors};
}

constexpr double kArenstorfPeriod = 17.0652165601579625588917206249;

/// One closed Arenstorf orbit under method at atol = rtol = tol: the evaluations of f and the
/// distance of the end from the start in (x, y).
struct OrbitRun {
    RunResult result;
    double error = NAN;
};

OrbitRun arenstorfOrbit(const char *method, double tol)
{
    const auto system = makePreset("arenstorf");
    const Vector x0 = presetX0("arenstorf");
    Trajectory traj;
    OrbitRun run;
    run.result = testing::run(*system, adaptiveDef(method, tol), 0, kArenstorfPeriod, x0, traj);
    if (run.result.status == RunStatus::Ok)
        run.error = (lastState(traj).head(2) - x0.head(2)).norm();
    return run;
}

} // namespace

class TestDop853 : public QObject {
    Q_OBJECT

private slots:
    void orderConditions_data()
    {
        QTest::addColumn<int>("k");
        for (int k = 1; k <= 8; ++k)
            QTest::newRow(qPrintable(QStringLiteral("b·c^%1 = 1/%2").arg(k - 1).arg(k))) << k;
    }

    void orderConditions()
    {
        // The bushy trees of order k ≤ 8: Σ bᵢ cᵢ^{k−1} = 1/k; and every row of A sums to its
        // node (the dense stages' too), so a mistyped coefficient shows here first.
        QFETCH(int, k);
        using P = DormandPrince853;
        double sum = 0;
        for (int i = 0; i < 12; ++i)
            sum += P::a[12][std::size_t(i)] * std::pow(P::c[std::size_t(i)], k - 1);
        QVERIFY2(std::abs(sum - 1.0 / k) <= 1e-14, msg(QStringLiteral("Σ b c^%1 = %2, expected 1/%3").arg(k - 1).arg(sum, 0, 'g', 17).arg(k)));
        for (int i = 1; i < P::stages; ++i) {
            double row = 0;
            for (double aij : P::a[std::size_t(i)])
                row += aij;
            QVERIFY2(std::abs(row - P::c[std::size_t(i)]) <= 1e-14,
                     msg(QStringLiteral("row %1 sums to %2, c = %3").arg(i + 1).arg(row, 0, 'g', 17).arg(P::c[std::size_t(i)], 0, 'g', 17)));
        }
        // Both estimates are differences of two solutions of order ≥ 1: their weights sum to 0.
        const MethodEntry *entry = findMethodEntry("dop853");
        QVERIFY(entry != nullptr);
        QVERIFY(std::abs(entry->embedded.e.sum()) <= 1e-14);
        QVERIFY(std::abs(entry->embedded.e3.sum()) <= 1e-14);
    }

    void catalogue()
    {
        const MethodInfo *info = findMethod("dop853");
        QVERIFY(info != nullptr);
        QCOMPARE(info->order, 8);
        QCOMPARE(info->errorOrder, 5);
        QCOMPARE(info->stages, 13); // 12 and the FSAL stage, counted as dopri5's 7
        QCOMPARE(info->evalsPerStep, 12);
        QVERIFY(info->fsal && info->denseOutput && !info->implicit);
        QVERIFY(adaptiveByDefault(*info));
        // From its tableau: the real root of |R(−x)| = 1 (method_theory.h's row, mpmath).
        QVERIFY2(std::abs(info->realStabilityLimit - 6.3936515228510649) <= 1e-9,
                 msg(QStringLiteral("real-axis limit %1").arg(info->realStabilityLimit, 0, 'g', 17)));
    }

    void combinedNorm_data()
    {
        QTest::addColumn<double>("e5");
        QTest::addColumn<double>("e3");
        QTest::addColumn<double>("expected");
        const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
        // err = e5² / √(e5² + 0.01 e3²): e3 = 0 leaves e5; a large 3rd-order estimate lowers it.
        QTest::newRow("e3 = 0") << 0.5 << 0.0 << 0.5;
        QTest::newRow("e5 = e3 / 10") << 1.0 << 10.0 << 1.0 / std::sqrt(2.0);
        QTest::newRow("both 0 (Hairer's DENO ≤ 0)") << 0.0 << 0.0 << 0.0;
        QTest::newRow("no overflow of the squares") << 1e200 << 1e201 << 1e200 / std::sqrt(2.0);
        QTest::newRow("e5 NaN") << nan << 1.0 << inf;
        QTest::newRow("e3 infinite") << 1.0 << inf << inf;
    }

    void combinedNorm()
    {
        QFETCH(double, e5);
        QFETCH(double, e3);
        QFETCH(double, expected);
        const double value = combinedErrorNorm(e5, e3);
        if (std::isinf(expected))
            QVERIFY2(std::isinf(value) && value > 0, msg(QStringLiteral("%1, expected +inf").arg(value)));
        else
            QVERIFY2(std::abs(value - expected) <= 1e-15 * std::max(1.0, expected),
                     msg(QStringLiteral("%1, expected %2").arg(value, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    }

    void estimates_data()
    {
        QTest::addColumn<int>("which"); // 5: h Σ (b − b̂₅) k; 3: h Σ (b − b̂₃) k
        QTest::newRow("5th-order estimate (ER1 … ER12)") << 5;
        QTest::newRow("3rd-order estimate (BHH1, BHH2, BHH3)") << 3;
    }

    void estimates()
    {
        // Single steps of h = 0.4 … 0.05 on the damped spring from t0 = 0.7: x1 is of order 8, so
        // x1 − err is the embedded solution of order q, whose true local error must be err
        // itself to leading order (‖x̂ − exact‖ / ‖err‖ → 1; a flipped sign makes it → 2), and
        // shrink like h^{q+1}. Then Hairer's combination of the two is O(h⁸), the 1/8 of his
        // controller.
        QFETCH(int, which);
        const auto system = makePreset("damped-spring");
        const Vector x0 = vec({1.0, 0.0});
        const double t0 = 0.7;
        std::vector<double> hs, sizes, combined;
        for (int k = 0; k < 4; ++k) {
            const double h = 0.4 / double(1 << k);
            RunStats stats;
            Evaluator f(*system, stats);
            auto stepper = makeStepper("dop853");
            stepper->reset(2);
            Vector x1(2), err(2);
            QVERIFY(stepper->step(f, t0, x0, h, x1, &err) == StepCode::Ok);
            QCOMPARE(stats.fEvals, std::int64_t(12)); // f(X1) waits for accept()
            const auto *pair = dynamic_cast<const EmbeddedRungeKutta *>(stepper.get());
            QVERIFY(pair != nullptr && pair->secondEstimate() != nullptr);
            const Vector &estimate = which == 5 ? err : *pair->secondEstimate();
            const double trueError = (x1 - estimate - exact(*system, t0, x0, t0 + h)).norm();
            QVERIFY2(std::abs(trueError / estimate.norm() - 1) <= 0.1,
                     msg(QStringLiteral("h = %1: ‖x̂ − exact‖ = %2, ‖err‖ = %3").arg(h).arg(trueError).arg(estimate.norm())));
            hs.push_back(h);
            sizes.push_back(estimate.norm());
            combined.push_back(combinedErrorNorm(err.norm(), pair->secondEstimate()->norm()));
        }
        const double slope = logLogSlope(hs, sizes);
        QVERIFY2(std::abs(slope - (which + 1)) <= 0.2,
                 msg(QStringLiteral("‖err‖ ∝ h^%1, expected h^%2; %3").arg(slope, 0, 'f', 3).arg(which + 1).arg(list(sizes))));
        const double combinedSlope = logLogSlope(hs, combined);
        QVERIFY2(std::abs(combinedSlope - 8) <= 0.3,
                 msg(QStringLiteral("combined ∝ h^%1, expected h^8; %2").arg(combinedSlope, 0, 'f', 3).arg(list(combined))));
    }

    void fixedStepOrder_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<double>("h0");
        // h0 … h0/8: the errors fall by 2⁸ a halving, from about 1e-7 to 1e-14, above round-off.
        // (Five halvings span 2⁴⁰: no problem keeps them all between the pre-asymptotic range
        // and round-off; the typed logistic field goes from a per-halving 9.5 at h = 1 to 2e-16
        // at h = 1/16.)
        QTest::newRow("harmonic ω = 1, t1 = 10") << "harmonic" << 1.0;
        QTest::newRow("damped spring k = 1, c = 0.5, t1 = 4") << "damped-spring" << 1.0;

    }

    void fixedStepOrder()
    {
        QFETCH(QString, problem);
        QFETCH(double, h0);
        std::unique_ptr<System> system;
        Vector x0;
        double t1;
        if (problem == QLatin1String("harmonic")) {
            system = makePreset("harmonic");
            x0 = vec({1, 0});
            t1 = 10;
        } else {
            system = makePreset("damped-spring"); // underdamped: x = e^{−t/4}(cos ωt + sin ωt/(4ω))
            x0 = vec({1, 0});
            t1 = 4;
        }
        const Vector reference = exact(*system, 0, x0, t1);
        bool counted = true; // 12 evaluations a step, the first step's k1 once more (FSAL)
        const auto [slope, errors] = slopeOverHalvings(h0, [&](double h) {
            Trajectory traj;
            const RunResult result = run(*system, fixedDef("dop853", h), 0, t1, x0, traj);
            counted = counted && result.status == RunStatus::Ok && result.stats.fEvals == 12 * result.stats.accepted + 1;
            return (lastState(traj) - reference).norm();
        });
        QVERIFY(counted);
        qInfo().noquote() << QStringLiteral("dop853 fixed on %1: order %2, errors %3").arg(problem).arg(slope, 0, 'f', 3).arg(list(errors));
        QVERIFY2(std::abs(slope - 8) <= 0.2, msg(QStringLiteral("order %1 (8 ± 0.2); errors %2").arg(slope, 0, 'f', 3).arg(list(errors))));
    }

    void denseOutputOrder()
    {
        // Fixed steps h = 0.8 … 0.1 on the harmonic oscillator, frames every 0.01 (most strictly
        // inside steps): the continuous extension has local error O(h⁸), so the largest frame
        // error falls like h⁷ at least (h⁸ where the steps' global error dominates). A dense
        // output that lost its extra stages or its FSAL derivative would fall like h³ or h.
        const auto system = makePreset("harmonic");
        const Vector x0 = vec({1.0, 0.0});
        bool counted = true; // every step holds frames: 12 a step, 3 for its interpolant, the first k1
        const auto [slope, errors] = slopeOverHalvings(0.8, [&](double h) {
            Trajectory traj;
            const RunResult result = run(*system, fixedDef("dop853", h), 0, 6.4, x0, traj, frames(0.01));
            counted = counted && result.status == RunStatus::Ok && traj.size() == 641 &&
                      result.stats.fEvals == 15 * result.stats.accepted + 1;
            double worst = 0;
            for (std::size_t i = 0; i < traj.size(); ++i)
                worst = std::max(worst, (traj.state(i) - exact(*system, 0, x0, traj.times[i])).norm());
            return worst;
        });
        QVERIFY(counted);
        qInfo().noquote() << QStringLiteral("dop853 dense output: order %1, errors %2").arg(slope, 0, 'f', 3).arg(list(errors));
        QVERIFY2(slope >= 6.8 && slope <= 8.3, msg(QStringLiteral("frame error ∝ h^%1, expected within [6.8, 8.3]; errors %2")
                                                        .arg(slope, 0, 'f', 3).arg(list(errors))));
    }

    void denseStagesOnlyWhenInterpolated()
    {
        // Frames every 1 with steps of 0.1: 10 of the 100 steps hold a frame inside (the others
        // end on one or hold none), and only those pay the 3 extra stages.
        const auto system = makePreset("harmonic");
        Trajectory plain, framed;
        const RunResult a = run(*system, fixedDef("dop853", 0.1), 0, 10, vec({1, 0}), plain);
        const RunResult b = run(*system, fixedDef("dop853", 0.13), 0, 10, vec({1, 0}), framed, frames(1.0));
        QVERIFY(a.status == RunStatus::Ok && b.status == RunStatus::Ok);
        QCOMPARE(a.stats.fEvals, 12 * a.stats.accepted + 1);
        // h = 0.13 puts 9 of the frames 1 … 9 strictly inside a step and frame 10 at t1.
        QCOMPARE(b.stats.fEvals, 12 * b.stats.accepted + 1 + 3 * 9);
    }

    void toleranceProportionality_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<double>("t1");
        QTest::newRow("harmonic, t1 = 20") << "harmonic" << 20.0;
        QTest::newRow("logistic, t1 = 8") << "logistic" << 8.0;
    }

    void toleranceProportionality()
    {
        // Tolerances 1e-5 … 1e-11: the global error follows the tolerance, within a few decades
        // of it and with a log-log slope near 1 (a controller of exponent 1/8 aims the local
        // error per step at tol).
        QFETCH(QString, problem);
        QFETCH(double, t1);
        std::unique_ptr<System> system;
        Vector x0;
        if (problem == QLatin1String("harmonic")) {
            system = makePreset("harmonic");
            x0 = vec({1, 0});
        } else {
            system = logisticField();
            x0 = vec({0.001});
        }
        const Vector reference = exact(*system, 0, x0, t1);
        std::vector<double> tols, errors;
        for (double tol = 1e-5; tol >= 1e-11 * 0.99; tol /= 10) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef("dop853", tol), 0, t1, x0, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            const double error = (lastState(traj) - reference).norm();
            tols.push_back(tol);
            errors.push_back(error);
            QVERIFY2(error <= 100 * tol && error >= 1e-4 * tol,
                     msg(QStringLiteral("tol %1: error %2, not within [1e-4, 100]·tol").arg(tol).arg(error, 0, 'e', 3)));
        }
        const double slope = logLogSlope(tols, errors);
        qInfo().noquote() << QStringLiteral("dop853 on %1: error ∝ tol^%2, errors %3").arg(problem).arg(slope, 0, 'f', 3).arg(list(errors));
        QVERIFY2(slope >= 0.8 && slope <= 1.2, msg(QStringLiteral("error ∝ tol^%1, expected 0.8 … 1.2; errors %2").arg(slope, 0, 'f', 3).arg(list(errors))));
    }

    void arenstorf_data()
    {
        QTest::addColumn<double>("tol");
        for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12})
            QTest::newRow(qPrintable(QStringLiteral("tol %1").arg(tol))) << tol;
    }

    void arenstorf()
    {
        // One period of the Arenstorf orbit: both pairs close it to about their tolerance's
        // scale; from 1e-9 down the 8th-order pair needs fewer evaluations of f than dopri5
        // (METHODS.md §10), its 12 a step bought back by far longer steps.
        QFETCH(double, tol);
        const OrbitRun high = arenstorfOrbit("dop853", tol);
        const OrbitRun low = arenstorfOrbit("dopri5", tol);
        QVERIFY2(high.result.status == RunStatus::Ok, high.result.message.c_str());
        QVERIFY2(low.result.status == RunStatus::Ok, low.result.message.c_str());
        qInfo().noquote() << QStringLiteral("arenstorf tol %1: dop853 %2 f (%3 accepted, %4 rejected), error %5; "
                                            "dopri5 %6 f, error %7")
                                 .arg(tol).arg(high.result.stats.fEvals).arg(high.result.stats.accepted)
                                 .arg(high.result.stats.rejected).arg(high.error, 0, 'e', 2)
                                 .arg(low.result.stats.fEvals).arg(low.error, 0, 'e', 2);
        // As dop853.f counts them: 11 an attempt, f(X1) once accepted, HINIT's two (its first is
        // the first k1), none for output.
        QCOMPARE(high.result.stats.fEvals, 12 * high.result.stats.accepted + 11 * high.result.stats.rejected + 2);
        QVERIFY2(high.error <= 1e4 * tol, msg(QStringLiteral("dop853 closes the orbit to %1").arg(high.error)));
        if (tol <= 1e-9)
            QVERIFY2(high.result.stats.fEvals < low.result.stats.fEvals,
                     msg(QStringLiteral("dop853 %1 f, dopri5 %2 f").arg(high.result.stats.fEvals).arg(low.result.stats.fEvals)));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestDop853)
#include "test_dop853.moc"
