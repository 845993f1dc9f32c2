// Output at animation frames (METHODS.md §4): samples exactly at t0 + kΔ and at t1, in clamp,
// linear and hermite modes, forward and backward; linear frames are the chord of their step;
// the interpolants have the order theory gives them (the dense-output pitfall of §9); and a
// backward run is the forward run of the time-reversed field; a frame stays within what its
// step's ends say (monotone ends: their hull) on diverging, stiff and oscillating runs.
// Geometric frames (a logarithmic time axis): t0, then t_first·r^k with a constant ratio up to t1
// exactly; runs sample at them in every mode; bad settings are refused with the setting named.

#include "support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <set>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

FrameMode frameMode(const QString &name)
{
    FrameMode mode = FrameMode::Hermite;
    parseFrameMode(name.toStdString(), mode);
    return mode;
}

SolverDef definition(const QString &method)
{
    // Fixed steps that are not commensurate with the frames (so frames fall inside steps), or
    // adaptive runs with their own steps.
    if (method == QLatin1String("dopri5") || method == QLatin1String("radau5") || method == QLatin1String("bs23"))
        return adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8));
    if (method == QLatin1String("euler"))
        return fixedDef(method, 0.3); // steps longer than frames: several frames per step
    return fixedDef(method, 0.07);
}

OutputDef frames(double interval, FrameMode mode)
{
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = interval;
    output.frameMode = mode;
    return output;
}

} // namespace

class TestFrames : public QObject {
    Q_OBJECT

private slots:
    void framesLandOnTheirTimes_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<double>("t0");
        QTest::addColumn<double>("t1");
        for (const char *method : {"rk4", "euler", "implicit-midpoint", "dopri5", "bs23", "radau5"})
            for (const char *mode : {"clamp", "linear", "hermite"})
                for (const auto &[t0, t1] : {std::pair{0.3, 2.05}, std::pair{2.05, 0.3}})
                    QTest::newRow(qPrintable(QStringLiteral("%1 %2 %3→%4").arg(method, mode).arg(t0).arg(t1)))
                        << QString::fromLatin1(method) << QString::fromLatin1(mode) << t0 << t1;
    }

    void framesLandOnTheirTimes()
    {
        // Δ = 0.1 from t0 = 0.3 to 2.05: 18 regular frames t0 ± kΔ (k = 0…17), then t1 itself
        // (2.05 is not t0 + kΔ). The times are computed as t0 + k·Δ, never accumulated, so
        // they are exactly what a reader computes; the last one is exactly t1.
        QFETCH(QString, method);
        QFETCH(QString, mode);
        QFETCH(double, t0);
        QFETCH(double, t1);
        const double interval = 0.1, direction = t1 > t0 ? 1.0 : -1.0;
        const auto system = makePreset("harmonic");
        const Vector x0 = vec({1.0, 0.0});
        Trajectory traj;
        OutputDef output = frames(interval, frameMode(mode));
        output.recordSteps = true;
        const RunResult result = run(*system, definition(method), t0, t1, x0, traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(int(traj.size()), 19);
        for (int k = 0; k < 18; ++k)
            QVERIFY2(traj.times[std::size_t(k)] == t0 + direction * double(k) * interval,
                     msg(QStringLiteral("frame %1 at %2, expected %3").arg(k).arg(traj.times[std::size_t(k)], 0, 'g', 17)
                             .arg(t0 + direction * double(k) * interval, 0, 'g', 17)));
        QVERIFY2(traj.times.back() == t1, msg(QStringLiteral("last frame at %1").arg(traj.times.back(), 0, 'g', 17)));
        QCOMPARE(traj.state(0), x0);

        if (mode == QLatin1String("clamp")) {
            // Clamp never steps past a frame: every frame is the end of an accepted step.
            std::set<double> ends;
            for (const StepRecord &s : traj.steps)
                if (s.accepted)
                    ends.insert(s.t + s.h);
            for (std::size_t k = 1; k < traj.size(); ++k) {
                const double tf = traj.times[k];
                const auto near = ends.lower_bound(tf - 1e-12);
                QVERIFY2(near != ends.end() && std::abs(*near - tf) <= 1e-12,
                         msg(QStringLiteral("frame %1 is not a step end").arg(tf, 0, 'g', 17)));
            }
            for (const StepRecord &s : traj.steps) {
                // No step starts before a frame and ends after it.
                for (double tf : traj.times)
                    QVERIFY2(!(direction * (tf - s.t) > 1e-12 && direction * (s.t + s.h - tf) > 1e-12),
                             msg(QStringLiteral("step [%1, %2] jumps over frame %3").arg(s.t).arg(s.t + s.h).arg(tf)));
            }
        } else if (mode == QLatin1String("linear")) {
            // Linear frames are the chord of their step: X(tA) + (tf − tA)/h (X(tB) − X(tA)),
            // with the steps of an EveryStep run of the same settings (frames do not alter them).
            Trajectory steps;
            run(*system, definition(method), t0, t1, x0, steps);
            std::size_t i = 0;
            for (std::size_t k = 0; k < traj.size(); ++k) {
                const double tf = traj.times[k];
                while (i + 1 < steps.size() && direction * (steps.times[i + 1] - tf) < 0)
                    ++i;
                const std::size_t j = std::min(i + 1, steps.size() - 1);
                const double tA = steps.times[i], tB = steps.times[j];
                const double theta = tB == tA ? 0.0 : (tf - tA) / (tB - tA);
                const Vector chord = steps.state(i) + theta * (steps.state(j) - steps.state(i));
                QVERIFY2((traj.state(k) - chord).norm() <= 1e-14,
                         msg(QStringLiteral("frame %1: off its chord by %2").arg(tf).arg((traj.state(k) - chord).norm())));
            }
        }
        // Every mode stays close to the solution: within the method's own global error over
        // the span plus, between step ends, the chord's h²/8·max|x''| (max|x''| = 1 on this
        // oscillator), which also bounds any cubic interpolant worth the name.
        double chord = 0;
        if (mode != QLatin1String("clamp")) {
            Trajectory steps;
            run(*system, definition(method), t0, t1, x0, steps);
            for (std::size_t i = 1; i < steps.size(); ++i)
                chord = std::max(chord, std::pow(steps.times[i] - steps.times[i - 1], 2) / 8);
        }
        double global = 1e-6;                      // adaptive at tol 1e-8, RK4 at h = 0.07
        if (method == QLatin1String("euler"))
            global = 0.3;                          // ~ h·|t1 − t0|/2 at h = 0.3
        else if (method == QLatin1String("implicit-midpoint"))
            global = 1e-3;                         // phase error ~ |t1 − t0|·h²/12 at h = 0.07
        for (std::size_t k = 0; k < traj.size(); ++k) {
            const double error = (traj.state(k) - exact(*system, t0, x0, traj.times[k])).norm();
            QVERIFY2(error <= global + chord, msg(QStringLiteral("frame at %1: error %2 > %3 + %4")
                                                      .arg(traj.times[k]).arg(error).arg(global).arg(chord)));
        }
    }

    void geometricFrameTimes_data()
    {
        QTest::addColumn<double>("t0");
        QTest::addColumn<double>("first");
        QTest::addColumn<double>("t1");
        QTest::addColumn<int>("count");
        QTest::newRow("Robertson: 1e-6 to 1e11, 20 a decade") << 0.0 << 1e-6 << 1e11 << 341;
        QTest::newRow("t0 = 0.5, 1 to 1000") << 0.5 << 1.0 << 1e3 << 61;
        QTest::newRow("two frames: first and t1") << 0.0 << 0.01 << 10.0 << 2;
        QTest::newRow("a thousand frames over 3 to 7") << 2.0 << 3.0 << 7.0 << 1000;
    }

    void geometricFrameTimes()
    {
        QFETCH(double, t0);
        QFETCH(double, first);
        QFETCH(double, t1);
        QFETCH(int, count);
        const FrameTimes times = FrameTimes::geometric(t0, t1, first, count);
        QCOMPARE(times.size(), std::int64_t(count) + 1);
        QVERIFY(times.at(0) == t0);
        QVERIFY2(times.at(1) == first, msg(QStringLiteral("first frame %1").arg(times.at(1), 0, 'g', 17)));
        QVERIFY2(times.at(count) == t1, msg(QStringLiteral("last frame %1").arg(times.at(count), 0, 'g', 17)));
        // r = (t1/t_first)^(1/(count − 1)), computed here apart from the code.
        const double r = std::pow(t1 / first, 1.0 / (count - 1));
        QVERIFY2(std::abs(times.ratio() / r - 1) <= 1e-12, msg(QStringLiteral("ratio %1, expected %2").arg(times.ratio()).arg(r)));
        for (int k = 1; k < count; ++k) {
            const double ratio = times.at(k + 1) / times.at(k);
            QVERIFY2(std::abs(ratio / r - 1) <= 1e-12,
                     msg(QStringLiteral("t_%1/t_%2 = %3, expected %4").arg(k + 1).arg(k).arg(ratio, 0, 'g', 17).arg(r, 0, 'g', 17)));
        }
        // Positions count frames: k at frame k, log-linear between them; timeAt is its inverse.
        for (int k = 0; k <= count; ++k) {
            QVERIFY2(std::abs(times.position(times.at(k)) - k) <= 1e-9,
                     msg(QStringLiteral("position of frame %1: %2").arg(k).arg(times.position(times.at(k)), 0, 'g', 17)));
            QVERIFY(times.timeAt(k) == times.at(k));
        }
        QCOMPARE(times.length(), double(count));
        const double half = times.timeAt(count - 0.5); // halfway in log t between the last two frames
        QVERIFY2(std::abs(half / std::sqrt(times.at(count - 1) * t1) - 1) <= 1e-12, msg(QString::number(half, 'g', 17)));
    }

    void uniformFrameTimesUnchanged()
    {
        // 0.3 to 2.05 every 0.1: t0 + kΔ for k = 0…17, then t1; positions in units of Δ.
        const FrameTimes times = FrameTimes::uniform(0.3, 2.05, 0.1);
        QCOMPARE(times.size(), std::int64_t(19));
        for (int k = 0; k < 18; ++k)
            QVERIFY(times.at(k) == 0.3 + double(k) * 0.1);
        QVERIFY(times.at(18) == 2.05);
        QVERIFY(std::abs(times.length() - 17.5) <= 1e-12);
        QVERIFY(std::abs(times.position(1.0) - 7) <= 1e-12);
        QVERIFY(times.timeAt(times.length()) == 2.05);
        QCOMPARE(times.ratio(), 1.0);
    }

    void runsSampleAtGeometricFrames_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("mode");
        for (const char *method : {"rk4", "dopri5", "radau5"})
            for (const char *mode : {"clamp", "linear", "hermite"})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(method, mode)))
                    << QString::fromLatin1(method) << QString::fromLatin1(mode);
    }

    void runsSampleAtGeometricFrames()
    {
        // The oscillator from t0 = 0 with 60 frames from 0.01 to 20: every sample is a frame
        // time of FrameTimes::geometric, bit for bit, and close to the solution there.
        QFETCH(QString, method);
        QFETCH(QString, mode);
        const auto system = makePreset("harmonic");
        const Vector x0 = vec({1.0, 0.0});
        OutputDef output = frames(0, frameMode(mode));
        output.frameSpacing = FrameSpacing::Geometric;
        output.firstFrame = 0.01;
        output.frameCount = 60;
        Trajectory traj;
        const RunResult result = run(*system, definition(method), 0, 20, x0, traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const FrameTimes times = FrameTimes::geometric(0, 20, 0.01, 60);
        QCOMPARE(std::int64_t(traj.size()), times.size());
        // The method's global error over t ≤ 20 (RK4 at h = 0.07: ≈ 20 h⁴/120 = 4e-6; the pairs at
        // 1e-8), plus for linear frames the chord's h²/8·max|x''| (= 1) of the longest step.
        double chord = 0;
        if (mode == QLatin1String("linear")) {
            Trajectory steps;
            run(*system, definition(method), 0, 20, x0, steps);
            for (std::size_t i = 1; i < steps.size(); ++i)
                chord = std::max(chord, std::pow(steps.times[i] - steps.times[i - 1], 2) / 8);
        }
        for (std::size_t k = 0; k < traj.size(); ++k) {
            QVERIFY2(traj.times[k] == times.at(std::int64_t(k)),
                     msg(QStringLiteral("sample %1 at %2, frame at %3").arg(k).arg(traj.times[k], 0, 'g', 17)
                             .arg(times.at(std::int64_t(k)), 0, 'g', 17)));
            const double error = (traj.state(k) - exact(*system, 0, x0, traj.times[k])).norm();
            QVERIFY2(error <= 1e-5 + chord, msg(QStringLiteral("frame at %1: error %2 > 1e-5 + %3").arg(traj.times[k]).arg(error).arg(chord)));
        }
    }

    void badGeometricFramesRefused_data()
    {
        QTest::addColumn<double>("t0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("first");
        QTest::addColumn<int>("count");
        QTest::addColumn<QString>("message");
        QTest::newRow("t0 < 0") << -1.0 << 10.0 << 1.0 << 10 << "frames: geometric frames need 0 ≤ t0 < t1 (t0 = -1, t1 = 10)";
        QTest::newRow("backward") << 10.0 << 1.0 << 2.0 << 10 << "frames: geometric frames need 0 ≤ t0 < t1 (t0 = 10, t1 = 1)";
        QTest::newRow("first at t0") << 0.0 << 10.0 << 0.0 << 10
                                     << "frames: the first geometric frame 0 must lie between t0 = 0 and t1 = 10";
        QTest::newRow("first past t1") << 0.0 << 10.0 << 20.0 << 10
                                       << "frames: the first geometric frame 20 must lie between t0 = 0 and t1 = 10";
        QTest::newRow("one frame") << 0.0 << 10.0 << 1.0 << 1 << "frames: 1 geometric frames: from 2 to 1e+07";
        QTest::newRow("frames that round together") << 0.0 << 1.000001 << 1.0 << 9000000
                                                    << "frames: 9000000 geometric frames from the first to t1 are too many: their ratio would be 1 + 1.11111e-13 (at least 1 + 1e-9)";
    }

    void badGeometricFramesRefused()
    {
        QFETCH(double, t0);
        QFETCH(double, t1);
        QFETCH(double, first);
        QFETCH(int, count);
        QFETCH(QString, message);
        OutputDef output = frames(0, FrameMode::Hermite);
        output.frameSpacing = FrameSpacing::Geometric;
        output.firstFrame = first;
        output.frameCount = count;
        const auto problem = validateFrames(t0, t1, output);
        QVERIFY2(problem.has_value(), "accepted");
        QVERIFY2(QString::fromStdString(*problem).startsWith(message), problem->c_str());
        // integrate() refuses it the same way, before a first step.
        const auto system = makePreset("harmonic");
        Trajectory traj;
        const RunResult result = run(*system, definition("rk4"), t0, t1, vec({1.0, 0.0}), traj, output);
        QCOMPARE(int(result.status), int(RunStatus::InvalidInput));
        QCOMPARE(traj.size(), std::size_t(0));
    }

    void interpolantOrder_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<double>("lowest");  // the slope must be at least this …
        QTest::addColumn<double>("highest"); // … and at most this
        // dopri5's own continuous extension: local error O(h⁵), global O(h⁵) at the steps, so
        // frames converge like h⁴ or better. OrdinaryDiffEq #4139: with the FSAL derivative not
        // filled, it silently drops to order 1; 3.8 is the floor.
        QTest::newRow("dopri5 hermite (dense output)") << "dopri5" << "hermite" << 3.8 << 5.2;
        // A chord between step ends: error h²/8·|x''|, whatever the method's order.
        QTest::newRow("dopri5 linear") << "dopri5" << "linear" << 1.8 << 2.2;
        QTest::newRow("rk4 linear") << "rk4" << "linear" << 1.8 << 2.2;
        // No dense output: the cubic Hermite from f at both ends, local error O(h⁴); RK4's
        // global error is O(h⁴) too.
        QTest::newRow("rk4 hermite (cubic Hermite)") << "rk4" << "hermite" << 3.8 << 4.2;
        // BS23's interpolant is the same cubic Hermite (FSAL derivatives): the method's global
        // O(h³) dominates.
        QTest::newRow("bs23 hermite (dense output)") << "bs23" << "hermite" << 2.8 << 3.2;
        QTest::newRow("implicit-midpoint hermite") << "implicit-midpoint" << "hermite" << 1.8 << 2.2;
    }

    void interpolantOrder()
    {
        // Fixed steps h = 0.32 … 0.02 on the harmonic oscillator; frames every 0.01, so most
        // frames fall strictly inside steps. The error is the largest over all frames.
        QFETCH(QString, method);
        QFETCH(QString, mode);
        QFETCH(double, lowest);
        QFETCH(double, highest);
        const auto system = makePreset("harmonic");
        const Vector x0 = vec({1.0, 0.0});
        std::vector<double> hs, errors;
        for (int k = 0; k < 5; ++k) {
            const double h = 0.32 / double(1 << k);
            Trajectory traj;
            const RunResult result = run(*system, fixedDef(method, h), 0, 6.4, x0, traj, frames(0.01, frameMode(mode)));
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            QCOMPARE(int(traj.size()), 641);
            double worst = 0;
            for (std::size_t i = 0; i < traj.size(); ++i)
                worst = std::max(worst, (traj.state(i) - exact(*system, 0, x0, traj.times[i])).norm());
            hs.push_back(h);
            errors.push_back(worst);
        }
        const double slope = logLogSlope(hs, errors);
        QVERIFY2(slope >= lowest && slope <= highest,
                 msg(QStringLiteral("%1 %2 frames: error ∝ h^%3, expected within [%4, %5]; errors %6")
                         .arg(method, mode).arg(slope, 0, 'f', 3).arg(lowest).arg(highest).arg(list(errors))));
    }

    void backwardIsForwardOfTheReversedField_data()
    {
        QTest::addColumn<QString>("method");
        for (const char *m : {"rk4", "implicit-midpoint", "dopri5", "bs23", "radau5"})
            QTest::newRow(m) << QString::fromLatin1(m);
    }

    void backwardIsForwardOfTheReversedField()
    {
        // Integrating f backward from t0 to t0 − T is integrating g(x, s) = −f(x, −s) forward
        // from −t0: with negated h every product and sum is negated exactly, so the two runs must
        // agree sample for sample (times negated). A nonlinear, non-autonomous f makes sure the
        // stage times are mirrored too. Then integrating back forward returns to the seed.
        QFETCH(QString, method);
        ExpressionDef def;
        def.variables = {"x"};
        def.rhs = {"x*(1-x)*(1+cos(t))"};
        const ExpressionSystem f(def);
        def.rhs = {"-(x*(1-x)*(1+cos(-t)))"};
        const ExpressionSystem g(def);
        const Vector x0 = vec({0.6});
        const SolverDef solver = definition(method);
        Trajectory backward, mirrored;
        const RunResult rb = run(f, solver, 1.0, -3.0, x0, backward);
        const RunResult rm = run(g, solver, -1.0, 3.0, x0, mirrored);
        QVERIFY2(rb.status == RunStatus::Ok, rb.message.c_str());
        QVERIFY2(rm.status == RunStatus::Ok, rm.message.c_str());
        QCOMPARE(backward.size(), mirrored.size());
        QCOMPARE(rb.stats.fEvals, rm.stats.fEvals);
        for (std::size_t i = 0; i < backward.size(); ++i) {
            QVERIFY2(backward.times[i] == -mirrored.times[i],
                     msg(QStringLiteral("sample %1: t = %2 vs %3").arg(i).arg(backward.times[i], 0, 'g', 17).arg(mirrored.times[i], 0, 'g', 17)));
            QVERIFY2(std::abs(backward.states[i] - mirrored.states[i]) <= 1e-15,
                     msg(QStringLiteral("sample %1: x = %2 vs %3").arg(i).arg(backward.states[i], 0, 'g', 17).arg(mirrored.states[i], 0, 'g', 17)));
        }
        QCOMPARE(rb.tEnd, -3.0);

        // Back to the seed: the round trip costs two global errors, each well below 1e-6 here
        // (RK4 at h = 0.07 over 4 units: ~1e-7; the adaptive runs at tol 1e-8).
        Trajectory forward;
        const RunResult rf = run(f, solver, -3.0, 1.0, lastState(backward), forward);
        QVERIFY2(rf.status == RunStatus::Ok, rf.message.c_str());
        const double roundTrip = std::abs(forward.states.back() - x0[0]);
        const double allowed = method == QLatin1String("implicit-midpoint") ? 1e-3 : 2e-6; // order 2 at h = 0.07
        QVERIFY2(roundTrip <= allowed, msg(QStringLiteral("%1: back at t0 with error %2").arg(method).arg(roundTrip)));
    }

    void fixedStepsOnTheirGrid_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("t0");
        QTest::addColumn<double>("h");
        QTest::addColumn<int>("steps"); // whole steps of h before the last one
        QTest::addColumn<double>("t1");
        // t1 = t0 ± N·h as the double a reader computes: the last step is whole. 0.1 and 1/60
        // are not binary fractions, so a sum of N steps drifts off i·h within the first hundred.
        for (const char *method : {"euler", "rk4", "implicit-midpoint"}) {
            const QString m = QString::fromLatin1(method);
            QTest::newRow(qPrintable(m + QStringLiteral(" 0.1 × 1000 from 0.3"))) << m << 0.3 << 0.1 << 999 << 0.3 + 1000 * 0.1;
            QTest::newRow(qPrintable(m + QStringLiteral(" 1/60 × 600 from 0"))) << m << 0.0 << 1.0 / 60 << 599 << 600 * (1.0 / 60);
            QTest::newRow(qPrintable(m + QStringLiteral(" −0.01 × 700 from 2"))) << m << 2.0 << -0.01 << 699 << 2.0 - 700 * 0.01;
            // 0.3 does not divide [0, 10]: 33 whole steps, then the last one of 0.1 to t1.
            QTest::newRow(qPrintable(m + QStringLiteral(" 0.3 into [0, 10]"))) << m << 0.0 << 0.3 << 33 << 10.0;
        }
    }

    void fixedStepsOnTheirGrid()
    {
        // A fixed-step run puts step i at t0 + i·h, computed, never accumulated (t += h drifts by
        // N·ε·t: the rotation's RK4 error over 65,536 steps was 6.5e-12 instead of 1.1e-14), and its
        // last step lands on t1 exactly.
        QFETCH(QString, method);
        QFETCH(double, t0);
        QFETCH(double, h);
        QFETCH(int, steps);
        QFETCH(double, t1);
        const auto system = makePreset("harmonic");
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(*system, fixedDef(method, std::abs(h)), t0, t1, vec({1.0, 0.0}), traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        QCOMPARE(int(traj.steps.size()), steps + 1);
        QCOMPARE(int(traj.size()), steps + 2);
        for (int i = 0; i <= steps; ++i) {
            const double expected = t0 + double(i) * h;
            QVERIFY2(traj.times[std::size_t(i)] == expected && traj.steps[std::size_t(i)].t == expected,
                     msg(QStringLiteral("step %1 at t = %2, expected t0 + %1·h = %3")
                             .arg(i).arg(traj.steps[std::size_t(i)].t, 0, 'g', 17).arg(expected, 0, 'g', 17)));
            if (i < steps)
                QVERIFY2(traj.steps[std::size_t(i)].h == h, msg(QStringLiteral("step %1 of h = %2").arg(i).arg(traj.steps[std::size_t(i)].h, 0, 'g', 17)));
        }
        QVERIFY2(traj.times.back() == t1 && result.tEnd == t1,
                 msg(QStringLiteral("the last sample at %1, t1 = %2").arg(traj.times.back(), 0, 'g', 17).arg(t1, 0, 'g', 17)));
        QVERIFY2(traj.steps.back().h == t1 - traj.steps.back().t,
                 msg(QStringLiteral("the last step is h = %1, not t1 − t").arg(traj.steps.back().h, 0, 'g', 17)));
    }

    void lastSampleIsTheEndTime_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<bool>("withSteps"); // StepsAndFrames, or frames only
        for (const char *method : {"rk4", "dopri5"})
            for (const char *mode : {"clamp", "linear", "hermite"})
                for (bool withSteps : {false, true})
                    QTest::newRow(qPrintable(QStringLiteral("%1 %2%3").arg(method, mode, withSteps ? " with steps" : "")))
                        << QString::fromLatin1(method) << QString::fromLatin1(mode) << withSteps;
    }

    void lastSampleIsTheEndTime()
    {
        // A property over many spans: whatever t0 (0, tiny, 1e17, 7e300), the span (1e-300 …
        // 1e300), the direction and the frame interval Δ (1e-3 of the span … 1e300 times it, not
        // dividing it, within 1e-12 of dividing it; 1e-8 of it is refused: 1e8 frames), an ok run's samples start at t0, are strictly
        // monotone in the direction of t1 and end at t1 exactly; frames are t0 + kΔ, none
        // missing (the gap before t1 is at most Δ). A Δ the validation refuses ends InvalidInput
        // with validateFrames' message. (Issue 14: Δ ≥ 1e9 × the span dropped the t1 sample.)
        QFETCH(QString, method);
        QFETCH(QString, mode);
        QFETCH(bool, withSteps);
        const auto system = [] {
            ExpressionDef def;
            def.variables = {"x"};
            def.rhs = {"1"};
            return std::make_unique<ExpressionSystem>(def);
        }();
        int runs = 0, refused = 0;
        for (double t0 : {0.0, -3.5, 1e-300, 1e17, -1e17, 7e300})
            for (double span : {1e-300, 1e-10, 1.0, 7.3, 1e3, 1e20, 1e300})
                for (double direction : {1.0, -1.0})
                    for (double ratio : {1e-8, 1e-3, 0.013, 0.1, 1.0 / 3, 1 - 1e-12, 1.0, 1 + 1e-12, 1.0000001, 3.0, 1e9, 1e12, 1e300}) {
                        const double t1 = t0 + direction * span, interval = ratio * span;
                        // Spans the doubles near t0 cannot resolve are another test's (time too large).
                        if (!std::isfinite(t1) || !std::isfinite(interval) || interval < std::numeric_limits<double>::min() ||
                            std::abs(t1 - t0) < 1e4 * timeResolution(std::max(std::abs(t0), std::abs(t1))))
                            continue;
                        SolverDef def = method == QLatin1String("rk4") ? fixedDef(method, std::abs(t1 - t0) / 3.7)
                                                                       : adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8));
                        OutputDef output = frames(interval, frameMode(mode));
                        if (withSteps)
                            output.kind = OutputDef::Kind::StepsAndFrames;
                        InitialValueProblem ivp;
                        ivp.t0 = t0;
                        ivp.t1 = t1;
                        ivp.x0 = vec({0.0});
                        Trajectory traj;
                        const RunResult result = integrate(*system, def, ivp, output, traj);
                        const QString where = QStringLiteral("t0 = %1, t1 = %2, Δ = %3")
                                                  .arg(t0, 0, 'g', 17).arg(t1, 0, 'g', 17).arg(interval, 0, 'g', 17);
                        if (const auto problem = validateFrames(t0, t1, output)) {
                            ++refused;
                            QVERIFY2(result.status == RunStatus::InvalidInput && result.message == *problem,
                                     msg(where + ": " + QString::fromStdString(result.message)));
                            continue;
                        }
                        ++runs;
                        QVERIFY2(result.status == RunStatus::Ok, msg(where + ": " + QString::fromStdString(result.message)));
                        QVERIFY2(traj.size() >= 2 && traj.times.front() == t0, msg(where));
                        QVERIFY2(traj.times.back() == t1,
                                 msg(where + QStringLiteral(": the last sample is at %1").arg(traj.times.back(), 0, 'g', 17)));
                        for (std::size_t i = 1; i < traj.size(); ++i)
                            QVERIFY2(direction * (traj.times[i] - traj.times[i - 1]) > 0,
                                     msg(where + QStringLiteral(": sample %1 at %2 after %3")
                                                     .arg(i).arg(traj.times[i], 0, 'g', 17).arg(traj.times[i - 1], 0, 'g', 17)));
                        if (withSteps)
                            continue;
                        for (std::size_t k = 0; k + 1 < traj.size(); ++k)
                            QVERIFY2(traj.times[k] == t0 + direction * (double(k) * interval),
                                     msg(where + QStringLiteral(": frame %1 at %2").arg(k).arg(traj.times[k], 0, 'g', 17)));
                        // Δ, give or take the rounding of t0 + kΔ to the doubles near t.
                        const double gap = direction * (t1 - traj.times[traj.size() - 2]);
                        const double rounding = 2 * timeResolution(std::max(std::abs(t0), std::abs(t1)));
                        QVERIFY2(gap > 0 && gap <= interval * (1 + 1e-9) + rounding,
                                 msg(where + QStringLiteral(": a gap of %1 before t1").arg(gap, 0, 'g', 17)));
                    }
        QVERIFY2(runs > 400 && refused > 0, msg(QStringLiteral("%1 runs, %2 refused").arg(runs).arg(refused)));
    }

    void framesStayWithinTheirSteps_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h"); // fixed step; 0: adaptive at 1e-8
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("frame");
        QTest::addColumn<bool>("limits"); // whether the hull rule must change some frame
        // x' = x² from 1 blows up at t = 1; rk4's steps stay positive (1.43, 2.49, 8.93, 1.4e5,
        // 1.2e70) but the cubic through the last ones, with h f_B = 4e139, gave −4.3e8 at t = 1.
        QTest::newRow("diverging x², rk4 h = 0.3") << "x^2" << "rk4" << 0.3 << 1.0 << 2.0 << 0.25 << true;
        QTest::newRow("diverging x², dopri5 fixed h = 0.3 (dense output)") << "x^2" << "dopri5" << 0.3 << 1.0 << 2.0 << 0.05 << true;
        QTest::newRow("diverging eˣ, rk4 h = 0.15") << "exp(x)" << "rk4" << 0.15 << 0.0 << 2.0 << 0.04 << true;
        // x' = −50(x − cos t): Euler at λh = 1.95 flips the error's sign every step (turning points:
        // the cubic may go out by its slope bound); rk4 at λh = 2.5 decays monotonically, R = 0.65,
        // but with end slopes h f ≈ 7 Δ in the transient, where the cubic overshoots its steps.
        QTest::newRow("stiff, euler λh = 1.95") << "-50*(x - cos(t))" << "euler" << 0.039 << 0.0 << 1.0 << 0.01 << false;
        QTest::newRow("stiff, rk4 λh = 2.5") << "-50*(x - cos(t))" << "rk4" << 0.05 << 0.0 << 1.0 << 0.01 << true;
        // Resolved oscillations: the frames are the plain interpolant, untouched.
        QTest::newRow("oscillating, rk4 h = 0.5") << "cos(3*t) - 0.1*x" << "rk4" << 0.5 << 1.0 << 10.0 << 0.1 << false;
        QTest::newRow("oscillating, dopri5 adaptive") << "cos(3*t) - 0.1*x" << "dopri5" << 0.0 << 1.0 << 10.0 << 0.1 << false;
    }

    void framesStayWithinTheirSteps()
    {
        QFETCH(QString, rhs);
        QFETCH(QString, method);
        QFETCH(double, h);
        QFETCH(double, x0);
        QFETCH(double, t1);
        QFETCH(double, frame);
        QFETCH(bool, limits);
        ExpressionDef def;
        def.variables = {"x"};
        def.rhs = {rhs.toStdString()};
        const ExpressionSystem system(def);
        const SolverDef solver = h > 0 ? fixedDef(method, h) : adaptiveDef(method, Tolerance::mixed(1e-8, 1e-8));
        const InitialValueProblem ivp{0, t1, vec({x0})};
        Trajectory steps, shown;
        const RunResult stepRun = integrate(system, solver, ivp, OutputDef{}, steps);
        const RunResult frameRun = integrate(system, solver, ivp, frames(frame, FrameMode::Hermite), shown);
        QCOMPARE(frameRun.status, stepRun.status);
        QCOMPARE(frameRun.tEnd, stepRun.tEnd);
        qInfo("%lld of %zu frames kept to their steps", static_cast<long long>(frameRun.limitedFrames), shown.size());
        QCOMPARE(frameRun.limitedFrames > 0, limits);
        Vector fa(1), fb(1);
        for (std::size_t k = 0; k < shown.size(); ++k) {
            const double tf = shown.times[k], xf = shown.states[k];
            // No frame past the last finite step, and none that is not finite.
            QVERIFY2(tf <= steps.times.back() && std::isfinite(xf), msg(QStringLiteral("frame at t = %1").arg(tf)));
            const auto after = std::lower_bound(steps.times.begin(), steps.times.end(), tf);
            if (*after == tf)
                continue; // a step end
            const std::size_t b = std::size_t(after - steps.times.begin());
            const double tA = steps.times[b - 1], tB = steps.times[b], xA = steps.states[b - 1], xB = steps.states[b];
            system.evaluate(tA, steps.state(b - 1), fa);
            system.evaluate(tB, steps.state(b), fb);
            const double step = tB - tA, delta = xB - xA;
            const bool monotone = delta != 0 && step * fa[0] * delta >= 0 && step * fb[0] * delta >= 0;
            // Monotone ends: inside their hull; a turning point: out by at most h·max|f|/4.
            const double slack = (monotone ? 0 : 0.25 * step * std::max(std::abs(fa[0]), std::abs(fb[0]))) +
                                 1e-14 * std::max(std::abs(xA), std::abs(xB));
            QVERIFY2(xf >= std::min(xA, xB) - slack && xf <= std::max(xA, xB) + slack,
                     msg(QStringLiteral("frame x(%1) = %2 outside [%3, %4] by more than %5")
                             .arg(tf).arg(xf, 0, 'g', 17).arg(std::min(xA, xB), 0, 'g', 17).arg(std::max(xA, xB), 0, 'g', 17).arg(slack)));
            if (!limits && method == QLatin1String("rk4")) {
                // Untouched: the cubic Hermite through both ends, as written here.
                const double th = (tf - tA) / step, t2 = th * th, t3 = t2 * th;
                const double cubic = (2 * t3 - 3 * t2 + 1) * xA + (t3 - 2 * t2 + th) * step * fa[0] +
                                     (-2 * t3 + 3 * t2) * xB + (t3 - t2) * step * fb[0];
                QVERIFY2(std::abs(xf - cubic) <= 1e-13 * (1 + std::abs(cubic)),
                         msg(QStringLiteral("frame x(%1) = %2, the cubic %3").arg(tf).arg(xf, 0, 'g', 17).arg(cubic, 0, 'g', 17)));
            }
        }
    }

    // A Hermite frame needs f at both ends of its step; a step that starts where the last one
    // ended (the same t and x, bit for bit) takes f there from it: N + 1 evaluations for N steps
    // in a row, and frames identical to those of an interpolant that evaluated both ends afresh.
    // A step that starts elsewhere evaluates its start again: a jump in x (as an event's), a gap
    // in t (the field is forced: f depends on t), −0 where the last step ended at +0 (atan2
    // tells them apart), a new run after start(). Steps of 0.07 (Euler's: any ends will do) with
    // frames every 0.05.
    void hermiteFramesShareTheirStepsEnds_data()
    {
        QTest::addColumn<QString>("break_"); // what separates step 5 from step 4
        QTest::addColumn<int>("evaluations");
        const int steps = 12;
        QTest::newRow("steps in a row") << "none" << steps + 1;
        QTest::newRow("a jump in x") << "x" << steps + 2;
        QTest::newRow("a gap in t") << "t" << steps + 2;
        QTest::newRow("-0 after +0") << "zero" << steps + 2;
        QTest::newRow("a new run") << "start" << steps + 2;
    }

    void hermiteFramesShareTheirStepsEnds()
    {
        QFETCH(QString, break_);
        QFETCH(int, evaluations);
        ExpressionDef def;
        def.variables = {"x", "y"};
        def.rhs = {"y + 0.1*atan2(y, -1)", "(1 - x^2)*y - x + 2*cos(3*t)"};
        const ExpressionSystem field(def);
        int calls = 0;
        auto derivative = [&](double t, const Vector &x, Vector &d) {
            ++calls;
            field.evaluate(t, x, d);
        };
        std::vector<std::pair<double, Vector>> frames;
        FrameSampler sampler(0, 1, 0.05, FrameMode::Hermite, [&](double t, const Vector &x) { frames.emplace_back(t, x); });
        const double h = 0.07;
        Vector x = vec({2, 0.5}), next(2), fx(2);
        sampler.start(x);
        int expectedFrames = 1;
        double t = 0;
        for (int k = 0; k < 12; ++k) {
            if (k == 5 && break_ == QLatin1String("x"))
                x[1] += 0.125;
            if (k == 5 && break_ == QLatin1String("t"))
                t += 0.01;
            if (k == 5 && break_ == QLatin1String("zero")) {
                QVERIFY(x[1] == 0.0 && !std::signbit(x[1]));
                x[1] = -0.0;
            }
            if (k == 5 && break_ == QLatin1String("start")) {
                sampler.restart(FrameTimes::uniform(t, 1 + t, 0.05), FrameMode::Hermite, [&](double tf, const Vector &xf) {
                    frames.emplace_back(tf, xf);
                });
                sampler.start(x);
                ++expectedFrames;
            }
            field.evaluate(t, x, fx);
            next = x + h * fx;
            if (k == 4 && break_ == QLatin1String("zero"))
                next[1] = 0.0; // step 4 ends on y = +0
            const StepSpan span{t, t + h, x, next, {}, derivative};
            const std::size_t before = frames.size();
            sampler.onStep(span);
            QVERIFY2(frames.size() > before, "every step of 0.07 holds a frame of 0.05");
            // Each frame is what an interpolant of this step alone gives, to the bit.
            Vector fA, fB, expected(2);
            const StepSpan alone{t, t + h, x, next, {}, [&](double tt, const Vector &xx, Vector &d) { field.evaluate(tt, xx, d); }};
            StepInterpolant fresh(alone, fA, fB);
            const double length = span.tB - span.tA; // as the sampler takes θ
            for (std::size_t i = before; i < frames.size(); ++i) {
                if (std::abs(frames[i].first - span.tB) <= 1e-12 * length)
                    expected = next; // a frame on the step's end is that end
                else
                    fresh.smooth((frames[i].first - span.tA) / length, expected);
                QVERIFY2(frames[i].second == expected,
                         qPrintable(QStringLiteral("step %1, frame at t = %2: (%3, %4), alone (%5, %6)")
                                        .arg(k).arg(frames[i].first).arg(frames[i].second[0], 0, 'g', 17).arg(frames[i].second[1], 0, 'g', 17)
                                        .arg(expected[0], 0, 'g', 17).arg(expected[1], 0, 'g', 17)));
            }
            expectedFrames += int(frames.size() - before);
            t += h;
            x = next;
        }
        QCOMPARE(int(frames.size()), expectedFrames);
        QCOMPARE(calls, evaluations);
    }

    void framesOfAStepWhoseEndHasNoDerivative()
    {
        // A soak finding (issue 6): f = (1, t > 0 ? -y : 1/t) is infinite at t0 = 0 only, where
        // the implicit midpoint never evaluates it; its steps are finite and the run ends ok, but
        // the cubic Hermite frames of the first step took f(t0) and came out NaN. Frames of such
        // a step fall back to the chord: an ok run is finite everywhere.
        ExpressionDef def;
        def.rhs = {"1", "t > 0 ? -y : 1/t"};
        const ExpressionSystem f(def);
        const SolverDef solver = fixedDef("implicit-midpoint", 0.1);
        InitialValueProblem ivp;
        ivp.t0 = 0;
        ivp.t1 = 1;
        ivp.x0 = vec({0, 1});
        Trajectory traj;
        const RunResult r = integrate(f, solver, ivp, frames(0.01, FrameMode::Hermite), traj);
        QVERIFY2(r.status == RunStatus::Ok, r.message.c_str());
        QCOMPARE(int(traj.size()), 101);
        for (std::size_t i = 0; i < traj.states.size(); ++i)
            QVERIFY2(std::isfinite(traj.states[i]), msg(QStringLiteral("frame %1 (t = %2) is not finite").arg(i / 2).arg(traj.times[i / 2])));
        // Past the first step the Hermite frames are back: y = e^{-t} to the method's accuracy.
        QVERIFY(std::abs(traj.states.back() - std::exp(-1.0)) < 1e-2);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestFrames)
#include "test_frames.moc"
