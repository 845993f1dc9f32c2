#pragma once
// The comparison table: raw rows, FieldLab against each peer at matched accuracy, and the issue's
// targets with a verdict each. Markdown on the given stream.

#include "measure.h"

#include <iosfwd>
#include <vector>

namespace fieldlab::bench {

/// Everything measured on one problem.
struct ProblemResults {
    const ProblemInfo *problem = nullptr;
    std::vector<Measurement> measurements;
};

/// Errors below this are round-off, not method error: such points are shown but not matched.
constexpr double kErrorFloor = 1e-12;
/// Errors from this up are no solution at all (Robertson's y1 off by 100 %, an orbit that does not
/// close): shown, not matched.
constexpr double kErrorCeiling = 1;

void printRawRows(std::ostream &out, const ProblemResults &results, RunKind kind);

/// For each FieldLab contestant of kind: at each of its points, every peer's cost interpolated at
/// the same error (log f and log time linear in log error between the peer's two neighbouring
/// points), and the ratios FieldLab ÷ peer.
void printMatched(std::ostream &out, const ProblemResults &results, RunKind kind);

/// One line per (problem, kind, FieldLab contestant, peer): the geometric means of the ratios.
void printSummary(std::ostream &out, const std::vector<ProblemResults> &all);

/// The four targets of the issue, measured figures next to the quoted ones, and a verdict each.
void printTargets(std::ostream &out, const std::vector<ProblemResults> &all);

/// Issue 18's solver targets, one row each with its measured ratio and verdict: RK4 and dopri5
/// through integrate() at or below Boost.Odeint's CPU time at matched error (rotation, Arenstorf),
/// the short runs (1 … 64 steps, a reused stepper) likewise, and a typed field within 1.5× the
/// compiled preset's CPU time per step. Returns whether every target measured was met; a target
/// whose rows were not measured is printed as such and counts as missed.
bool printIssue18Targets(std::ostream &out, const std::vector<ProblemResults> &all);

/// Whether printIssue18Targets reads c's rows (--check-targets measures only those).
bool issue18Contestant(const Contestant &c);

} // namespace fieldlab::bench
