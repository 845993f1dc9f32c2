// A run against its reference: the error at the times both have, and the samples that end steps,
// on trajectories built by hand (known answers) and on real runs of integrate().

#include "fieldlab/methods.h"
#include "fieldlab/presets.h"
#include "fieldlab/trajectory_error.h"

#include "run_support.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

using testing::vec;

/// x(t) = value(t) sampled at the given times (one component).
Trajectory sampled(const std::vector<double> &times, const std::function<double(double)> &value)
{
    Trajectory trajectory;
    for (double t : times)
        trajectory.onSample(t, vec({value(t)}));
    return trajectory;
}

std::vector<double> grid(double t0, double step, int count)
{
    std::vector<double> times;
    for (int i = 0; i < count; ++i)
        times.push_back(t0 + step * i);
    return times;
}

} // namespace

class TestTrajectoryError : public QObject {
    Q_OBJECT

private slots:
    /// The run at frames 0.1 apart, the reference twice as dense and 1e-9 off the run's times
    /// (within 10⁻⁶ Δ): the error is |run − ref| at each of the run's frames, forward and backward.
    void errorAtTheCommonTimes_data()
    {
        QTest::addColumn<double>("direction");
        QTest::newRow("forward") << 1.0;
        QTest::newRow("backward") << -1.0;
    }
    void errorAtTheCommonTimes()
    {
        QFETCH(double, direction);
        const Trajectory run = sampled(grid(0, direction * 0.1, 11), [](double t) { return t * t; });
        std::vector<double> times = grid(0, direction * 0.05, 21);
        for (double &t : times)
            t += 1e-9;
        const Trajectory reference = sampled(times, [](double t) { return t; });
        const ErrorSeries e = errorAlong(run, reference, 0.1);
        QCOMPARE(e.t.size(), std::size_t(11));
        for (std::size_t i = 0; i < e.t.size(); ++i) {
            const double t = direction * 0.1 * double(i);
            QVERIFY(std::abs(e.t[i] - t) < 1e-15);
            QVERIFY2(std::abs(e.error[i] - std::abs(t * t - t - 1e-9)) < 1e-14, qPrintable(QString::number(i)));
        }
    }

    /// Times further apart than 10⁻⁶ Δ are not compared; a reference that stops early ends the series.
    void onlyMatchingTimes()
    {
        const Trajectory run = sampled(grid(0, 0.1, 11), [](double) { return 1.0; });
        const Trajectory shifted = sampled(grid(0.05, 0.1, 11), [](double) { return 0.0; });
        QCOMPARE(errorAlong(run, shifted, 0.1).t.size(), std::size_t(0));
        const Trajectory shorter = sampled(grid(0, 0.1, 4), [](double) { return 0.0; });
        const ErrorSeries e = errorAlong(run, shorter, 0.1);
        QCOMPARE(e.t.size(), std::size_t(4));
        QCOMPARE(e.error.back(), 1.0);
        QCOMPARE(errorAlong(Trajectory{}, shorter, 0.1).t.size(), std::size_t(0));
    }

    /// Steps of 0.25 recorded with frames every 0.1: the samples 0, 0.1, 0.2, 0.25, 0.3, 0.4,
    /// 0.5, ... end steps at indices 0, 3 (0.25) and 6 (0.5); a rejected attempt ends none.
    void stepEndsAmongFrames()
    {
        Trajectory run = sampled({0, 0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6}, [](double t) { return t; });
        run.onStep({0, 0.5, false, 2.0});
        run.onStep({0, 0.25, true, 0.5});
        run.onStep({0.25, 0.25, true, 0.5});
        QCOMPARE(stepEnds(run), (std::vector<std::size_t>{0, 3, 6}));
        QCOMPARE(stepEnds(Trajectory{}), std::vector<std::size_t>{});
    }

    /// A real adaptive run with frames and steps: one step end per accepted step, at its end time.
    void stepEndsOfARun_data()
    {
        QTest::addColumn<double>("t1");
        QTest::newRow("forward") << 6.0;
        QTest::newRow("backward") << -6.0;
    }
    void stepEndsOfARun()
    {
        QFETCH(double, t1);
        const auto system = makePreset("van-der-pol");
        OutputDef output;
        output.kind = OutputDef::Kind::StepsAndFrames;
        output.frameInterval = 0.1;
        output.recordSteps = true;
        Trajectory run;
        const RunResult result = integrate(*system, testing::adaptiveDef("dopri5", 1e-6), {0, t1, vec({2, 0})}, output, run);
        QCOMPARE(result.status, RunStatus::Ok);
        std::vector<double> ends{0};
        for (const StepRecord &s : run.steps)
            if (s.accepted)
                ends.push_back(s.t + s.h);
        const std::vector<std::size_t> found = stepEnds(run);
        QCOMPARE(found.size(), ends.size());
        for (std::size_t k = 0; k < ends.size(); ++k)
            QVERIFY(std::abs(run.times[found[k]] - ends[k]) <= 1e-12 * std::abs(t1));
        QVERIFY(run.size() > found.size()); // the frames between are not step ends
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestTrajectoryError)
#include "test_trajectory_error.moc"
