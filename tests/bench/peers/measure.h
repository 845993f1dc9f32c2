#pragma once
// Side-by-side timing: the contestants of one setting are measured in interleaved rounds, so that
// whatever else the machine does meanwhile falls on all of them alike.

#include "contestants.h"

#include <vector>

namespace fieldlab::bench {

struct MeasureOptions {
    int rounds = 7;               ///< timed rounds; the median is reported
    double minBatchSeconds = 5e-3; ///< a timed batch repeats the solve until it lasts this long
};

/// One contestant at one setting.
struct Measurement {
    const Contestant *who = nullptr;
    Setting setting;
    Outcome outcome;        ///< of the checked (first) solve; every timed solve must repeat it exactly
    double error = 0;       ///< the problem's error of outcome.y (+∞ when the solve failed)
    double wallSeconds = 0; ///< median over the rounds of one solve's wall time
    double cpuSeconds = 0;  ///< the same for the thread's CPU time
    double spread = 0;      ///< (max − min) / median of the rounds' wall times
    int solvesPerBatch = 0;
    int rounds = 0;
    bool repeatable = true; ///< every timed solve gave the checked solve's final state and counts
};

/// Solves once (checked), warms up and calibrates, then times `rounds` rounds in which every
/// contestant runs one batch in turn. Failed contestants are not timed.
std::vector<Measurement> measureSideBySide(const ProblemInfo &problem, const std::vector<const Contestant *> &who,
                                           const Setting &setting, const MeasureOptions &options);

} // namespace fieldlab::bench
