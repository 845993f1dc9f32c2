#pragma once
// Everything that picks and tunes a method for a run; the names are those of the CLI, the scene
// files and the UI.

#include "fieldlab/newton.h"
#include "fieldlab/tolerance.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace fieldlab {

struct SolverDef {
    std::string method = "rk4"; ///< euler, midpoint, trapezoid, rk4, bs23, dopri5,
                                ///< implicit-euler, implicit-trapezoid, implicit-midpoint, radau5
    double h = 0.01;            ///< fixed step; for adaptive methods the first try (0: automatic)
    bool adaptive = false;      ///< step doubling for fixed-step methods; always on for radau5
    Tolerance tolerance;        ///< what the adaptive error is measured against
    double hmin = 1e-12;        ///< smallest |h| of an adaptive run
    double hmax = std::numeric_limits<double>::infinity(); ///< largest |h| of an adaptive run
    NewtonDef newton;           ///< implicit methods only
    std::int64_t maxSteps = 1'000'000; ///< bound on accepted + rejected steps
};

/// Smallest positive rtol, 100 ε ≈ 2.2e-14: round-off alone is a relative error of ε a step, so a
/// relative tolerance below this cannot be met (rtol = 0, a purely absolute mixed norm, is allowed).
constexpr double kSmallestRtol = 100 * std::numeric_limits<double>::epsilon();

/// rk4 at h = 0.01, mixed tolerance 1e-6, full Newton, a million steps at most.
SolverDef defaultSolverDef();

/// Whether the run uses step-size control (asked for, or the method has no fixed mode).
bool isAdaptive(const SolverDef &def);

/// Why def cannot run, naming the setting ("h: must be a positive number"), or nothing.
std::optional<std::string> validateSolverDef(const SolverDef &def);

} // namespace fieldlab
