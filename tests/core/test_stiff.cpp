// Stiffness (METHODS.md §5): on the stiff drift (1, −ky) nothing happens in y, yet every explicit
// method blows up at h ≫ 2/k while every implicit one stays bounded; adaptive explicit methods
// survive only by crawling at their stability limit; Radau IIA reaches the published reference
// values of the Hairer–Wanner test set within the tolerance asked for.

#include "support.h"

#include "method_theory.h"

#include <QDebug>
#include <QTest>

#include <complex>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// R(z) of each method on y' = λy, z = hλ (real here), in closed form (method_theory.h); NaN for
/// a method without its row there, which fails the comparison.
double stability(const QString &method, double z)
{
    const testing::MethodTheory *theory = testing::methodTheory(method.toStdString());
    return theory == nullptr || theory->stability == nullptr ? NAN : theory->stability(z).real();
}

} // namespace

class TestStiff : public QObject {
    Q_OBJECT

private slots:
    void stiffDrift_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::addColumn<bool>("explodes");
        // Every fixed-step method of the catalogue: the explicit ones explode, the implicit ones
        // (in both Newton modes) stay bounded.
        for (const MethodInfo &info : methodCatalog()) {
            const QString m = QString::fromStdString(info.name);
            if (info.adaptiveOnly || info.secondOrder) // stiff-drift is not X = (x, v)
                continue;
            if (!info.implicit)
                QTest::newRow(qPrintable(m)) << m << "full" << true;
            else if (!info.solvesByNewton()) // a Rosenbrock method: no Newton mode to choose
                QTest::newRow(qPrintable(m)) << m << "full" << false;
            else
                for (const char *newton : {"full", "linearized"})
                    QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(m, newton))) << m << QString::fromLatin1(newton)
                                                                                       << false;
        }
    }

    void stiffDrift()
    {
        // k = 1e6, h = 0.1: z = −1e5, fifty thousand times past Euler's limit. The x component
        // (x' = 1) is integrated exactly by every consistent method; y is multiplied by R(z) at
        // every step: |R| ≫ 1 for every explicit method (a polynomial), |R| < 1 for the A-stable
        // implicit ones. Ten time units (100 steps) are more than enough to overflow a double
        // from 1e-5 with |R| ≥ 1e5.
        QFETCH(QString, method);
        QFETCH(QString, newton);
        QFETCH(bool, explodes);
        const double k = 1e6, h = 0.1, t1 = 10;
        const auto system = makePreset("stiff-drift", {{"k", k}});
        Trajectory traj;
        const RunResult result = run(*system, fixedDef(method, h, newtonMode(newton)), 0, t1, vec({0, 1e-5}), traj);
        QVERIFY2(traj.size() >= 2, result.message.c_str());

        // The first step's amplification of y is the stability function, to rounding.
        // A multistep method's first step is its RK4 starter's.
        const double R = stability(findMethod(method.toStdString())->multistepSteps > 0 ? QStringLiteral("rk4") : method, -h * k);
        const double ratio = traj.states[3] / traj.states[1];
        // A Rosenbrock step sums its stages with coefficients up to 34 (RODAS's C) where hγk is
        // 2.5·10⁴ and R only 10⁻⁴: its rounding is 10⁻¹¹ of R (measured 2·10⁻¹¹), not 10⁻¹².
        const double rounding = findMethod(method.toStdString())->linearlyImplicit ? 1e-10 : 1e-12;
        QVERIFY2(std::abs(ratio - R) <= rounding * std::abs(R),
                 msg(QStringLiteral("%1: y1/y0 = %2, R(-1e5) = %3").arg(method).arg(ratio, 0, 'g', 16).arg(R, 0, 'g', 16)));
        for (std::size_t i = 0; i < traj.size(); ++i)
            QVERIFY2(std::abs(traj.states[2 * i] - traj.times[i]) <= 1e-12 * (1 + traj.times[i]),
                     msg(QStringLiteral("x(%1) = %2, exact %1").arg(traj.times[i]).arg(traj.states[2 * i], 0, 'g', 16)));

        if (explodes) {
            QVERIFY2(result.status == RunStatus::NonFinite,
                     msg(QStringLiteral("%1 ended %2 (%3), expected non-finite").arg(method, runStatusName(result.status), result.message.c_str())));
            QVERIFY2(result.tEnd < t1, msg(QStringLiteral("tEnd = %1").arg(result.tEnd)));
            // Diverged: not "the field is not finite" (f only overflows at the state's size).
            QVERIFY2(QString::fromStdString(result.message).startsWith(QLatin1String("diverged (non-finite) at t = ")),
                     result.message.c_str());
            // A genuine overflow, not a spurious stop: the last sample kept is astronomically large.
            const double lastY = std::abs(lastState(traj)[1]);
            QVERIFY2(lastY > 1e250 && std::isfinite(lastY), msg(QStringLiteral("last finite |y| = %1").arg(lastY)));
        } else {
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            QCOMPARE(result.stats.accepted, std::int64_t(100));
            const Vector end = lastState(traj);
            QVERIFY2(std::abs(end[1]) <= 1e-5, msg(QStringLiteral("|y(t1)| = %1 > |y0|").arg(end[1])));
            QVERIFY2(std::abs(end[1] - 1e-5 * std::pow(R, 100)) <= 1e-12 * 1e-5,
                     msg(QStringLiteral("y(t1) = %1, y0·R^100 = %2").arg(end[1]).arg(1e-5 * std::pow(R, 100))));
        }
    }

    void adaptiveExplicitCrawls_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("bound"); // largest stable h·k of one accepted step
        // Embedded pairs advance with the stepper itself: h·k ≤ its real stability limit.
        // Step doubling keeps two half steps: h/2 must be stable, so h·k ≤ 2× the limit.
        QTest::newRow("dopri5") << "dopri5" << findMethod("dopri5")->realStabilityLimit;
        QTest::newRow("bs23") << "bs23" << findMethod("bs23")->realStabilityLimit;
        QTest::newRow("rk4 (step doubling)") << "rk4" << 2 * findMethod("rk4")->realStabilityLimit;
        QTest::newRow("euler (step doubling)") << "euler" << 2 * findMethod("euler")->realStabilityLimit;
        // Implicit methods are not limited at all: a bound of +∞, checked by the step count.
        QTest::newRow("radau5") << "radau5" << qInf();
        QTest::newRow("implicit-euler (step doubling)") << "implicit-euler" << qInf();
    }

    void adaptiveExplicitCrawls()
    {
        // "adaptive explicit methods survive but crawl" (METHODS.md §5): the error controller
        // hovers at the stability boundary, so the mean step cannot exceed it (10 % slack for the
        // first steps, which resolve the real transient at smaller h anyway).
        QFETCH(QString, method);
        QFETCH(double, bound);
        const double k = 1e4, t1 = 1;
        const auto system = makePreset("stiff-drift", {{"k", k}});
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6)), 0, t1, vec({0, 1e-5}), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const double meanHk = t1 / double(result.stats.accepted) * k;
        qInfo().noquote() << QStringLiteral("%1 on stiff drift k = 1e4: %2 accepted, %3 rejected, mean h·k = %4")
                                 .arg(method, -16).arg(result.stats.accepted).arg(result.stats.rejected).arg(meanHk, 0, 'g', 4);
        if (std::isfinite(bound))
            QVERIFY2(meanHk <= 1.1 * bound, msg(QStringLiteral("%1: mean h·k = %2 beyond the stability bound %3")
                                                    .arg(method).arg(meanHk).arg(bound)));
        else
            QVERIFY2(result.stats.accepted <= 50, msg(QStringLiteral("%1 took %2 steps: stiffness should not limit it")
                                                          .arg(method).arg(result.stats.accepted)));
        QVERIFY2(std::abs(lastState(traj)[1]) <= 1e-6, "y decays to within the tolerance");
    }

    void radau5References_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("rtol");
        QTest::addColumn<double>("atol");
        QTest::addColumn<QVector<double>>("reference");
        const QVector<double> &vdpol = kVdpolTestsetReference;
        const QVector<double> &rober = kRobertsonReference;
        QTest::newRow("vdpol-testset 1e-6") << "vdpol-testset" << 2.0 << 1e-6 << 1e-6 << vdpol;
        QTest::newRow("vdpol-testset 1e-8") << "vdpol-testset" << 2.0 << 1e-8 << 1e-8 << vdpol;
        QTest::newRow("robertson 1e-6/1e-10") << "robertson" << 1e11 << 1e-6 << 1e-10 << rober;
        // atol far below y1 ≈ 2e-8 makes the relative part govern y1 and y3: a sharper test.
        QTest::newRow("robertson 1e-6/1e-14") << "robertson" << 1e11 << 1e-6 << 1e-14 << rober;
    }

    void radau5References()
    {
        // Within the requested tolerance, in the tolerance's own terms: the mixed tolerance allows
        // component i an error of atol + rtol·|yᵢ| (the per-component scale of its norm), so we
        // require |yᵢ − refᵢ| ≤ atol + rtol·|refᵢ| for every component. Where |yᵢ| ≫ atol/rtol
        // this is a relative error ≤ rtol; where |yᵢ| ≪ atol/rtol (y2 of Robertson, 8e-14) it is
        // an absolute error ≤ atol. The factor is 1, not a "small multiple": these are global
        // errors and RADAU5's tolerance rescaling (rtol' = 0.1 rtol^{2/3}) is meant to deliver that.
        QFETCH(QString, preset);
        QFETCH(double, t1);
        QFETCH(double, rtol);
        QFETCH(double, atol);
        QFETCH(QVector<double>, reference);
        const auto system = makePreset(preset.toStdString());
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef("radau5", Tolerance::mixed(atol, rtol)), 0, t1, presetX0(preset.toStdString()), traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const Vector end = lastState(traj);
        QString table;
        for (int i = 0; i < end.size(); ++i) {
            const double allowed = atol + rtol * std::abs(reference[i]);
            const double error = std::abs(end[i] - reference[i]);
            table += QStringLiteral(" y%1 = %2 (ref %3, |error| %4 = %5 of the allowance)")
                         .arg(i + 1).arg(end[i], 0, 'g', 16).arg(reference[i], 0, 'g', 16)
                         .arg(error, 0, 'e', 2).arg(error / allowed, 0, 'f', 3);
        }
        qInfo().noquote() << QStringLiteral("radau5 %1 to t = %2, rtol %3, atol %4: %5 accepted, %6 rejected, %7 f, "
                                            "%8 Jacobians, %9 LU;")
                                 .arg(preset).arg(t1).arg(rtol).arg(atol).arg(result.stats.accepted).arg(result.stats.rejected)
                                 .arg(result.stats.fEvals).arg(result.stats.jacobianEvals).arg(result.stats.luDecompositions)
                          << table;
        for (int i = 0; i < end.size(); ++i) {
            const double allowed = atol + rtol * std::abs(reference[i]);
            QVERIFY2(std::abs(end[i] - reference[i]) <= allowed,
                     msg(QStringLiteral("y%1(%2) = %3, reference %4: error %5 > atol + rtol|ref| = %6")
                             .arg(i + 1).arg(t1).arg(end[i], 0, 'g', 16).arg(reference[i], 0, 'g', 16)
                             .arg(std::abs(end[i] - reference[i])).arg(allowed)));
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestStiff)
#include "test_stiff.moc"
