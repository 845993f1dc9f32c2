#include "measure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <time.h>

namespace fieldlab::bench {

namespace {

using Clock = std::chrono::steady_clock;

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

bool sameOutcome(const Outcome &a, const Outcome &b)
{
    return a.y == b.y && a.accepted == b.accepted && a.rejected == b.rejected && a.fEvals == b.fEvals;
}

} // namespace

std::vector<Measurement> measureSideBySide(const ProblemInfo &problem, const std::vector<const Contestant *> &who,
                                           const Setting &setting, const MeasureOptions &options)
{
    std::vector<Measurement> list;
    std::vector<std::size_t> timed;
    for (const Contestant *c : who) {
        Measurement m;
        m.who = c;
        m.setting = setting;
        m.outcome = c->solve(setting);
        m.error = m.outcome.ok ? problem.error(problem, m.outcome.y.data()) : std::numeric_limits<double>::infinity();
        if (m.outcome.ok && !std::isfinite(m.error)) {
            m.outcome.ok = false;
            m.outcome.message = "non-finite error";
        }
        if (m.outcome.ok) {
            // Calibration, which is also the warm-up: batches long enough to read the clock on.
            const auto start = Clock::now();
            const Outcome again = c->solve(setting);
            const double once = std::max(std::chrono::duration<double>(Clock::now() - start).count(), 1e-9);
            m.repeatable = sameOutcome(again, m.outcome);
            m.solvesPerBatch = std::max(1, int(std::ceil(options.minBatchSeconds / once)));
            // A solve of a second or more is timed three times at most: its noise is small anyway.
            m.rounds = once > 1.0 ? std::min(options.rounds, 3) : options.rounds;
            timed.push_back(list.size());
        }
        list.push_back(std::move(m));
    }

    std::vector<std::vector<double>> wall(list.size()), cpu(list.size());
    const int rounds = options.rounds;
    for (int r = 0; r < rounds; ++r) {
        for (std::size_t i : timed) {
            Measurement &m = list[i];
            if (r >= m.rounds)
                continue;
            const double cpuStart = threadCpuSeconds();
            const auto start = Clock::now();
            Outcome last;
            for (int k = 0; k < m.solvesPerBatch; ++k)
                last = m.who->solve(setting);
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            const double cpuSeconds = threadCpuSeconds() - cpuStart;
            m.repeatable = m.repeatable && sameOutcome(last, m.outcome);
            wall[i].push_back(seconds / m.solvesPerBatch);
            cpu[i].push_back(cpuSeconds / m.solvesPerBatch);
        }
    }
    for (std::size_t i : timed) {
        Measurement &m = list[i];
        m.wallSeconds = median(wall[i]);
        m.cpuSeconds = median(cpu[i]);
        const auto [lo, hi] = std::minmax_element(wall[i].begin(), wall[i].end());
        m.spread = m.wallSeconds > 0 ? (*hi - *lo) / m.wallSeconds : 0;
    }
    return list;
}

} // namespace fieldlab::bench
