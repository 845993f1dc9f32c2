#pragma once
// Two runs compared bit for bit: status, message, end, every count, every sample and step record
// (test_built_method, test_step_kernel).

#include "support.h"

#include "fieldlab/integrator.h"

#include <QString>

#include <cstring>
#include <vector>

namespace fieldlab::testing {

/// What a run produced.
struct Outcome {
    RunResult result;
    Trajectory trajectory;
};

inline bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// What differs between two outcomes (everything but the wall time), or "" when nothing does.
inline QString difference(const Outcome &x, const Outcome &y)
{
    const RunResult &a = x.result, &b = y.result;
    if (a.status != b.status)
        return QStringLiteral("status %1 vs %2").arg(runStatusName(a.status), runStatusName(b.status));
    if (a.message != b.message)
        return QStringLiteral("message \"%1\" vs \"%2\"").arg(QString::fromStdString(a.message),
                                                              QString::fromStdString(b.message));
    if (!sameBits(a.tEnd, b.tEnd))
        return QStringLiteral("tEnd %1 vs %2").arg(a.tEnd, 0, 'g', 17).arg(b.tEnd, 0, 'g', 17);
    const RunStats &s = a.stats, &t = b.stats;
    const std::vector<std::int64_t> sc = {s.accepted, s.rejected, s.fEvals, s.outputEvals, s.jacobianEvals,
                                          s.luDecompositions, s.newtonIterations};
    const std::vector<std::int64_t> tc = {t.accepted, t.rejected, t.fEvals, t.outputEvals, t.jacobianEvals,
                                          t.luDecompositions, t.newtonIterations};
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc[i] != tc[i])
            return QStringLiteral("count %1 (accepted, rejected, f, output f, J, LU, Newton): %2 vs %3")
                .arg(i)
                .arg(sc[i])
                .arg(tc[i]);
    if (!sameBits(x.trajectory.times, y.trajectory.times) || !sameBits(x.trajectory.states, y.trajectory.states))
        return QStringLiteral("samples differ (%1 vs %2 of them)").arg(x.trajectory.size()).arg(y.trajectory.size());
    const auto &p = x.trajectory.steps, &q = y.trajectory.steps;
    if (p.size() != q.size())
        return QStringLiteral("%1 vs %2 step records").arg(p.size()).arg(q.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!sameBits(p[i].t, q[i].t) || !sameBits(p[i].h, q[i].h) || p[i].accepted != q[i].accepted ||
            !sameBits(p[i].errorNorm, q[i].errorNorm))
            return QStringLiteral("step record %1 differs").arg(i);
    return {};
}

} // namespace fieldlab::testing
