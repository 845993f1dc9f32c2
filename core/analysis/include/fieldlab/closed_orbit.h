#pragma once
// Closed orbits of an autonomous field: the returns of a trajectory to a Poincaré section through
// its seed, iterated (and, in the plane, accelerated) to the cycle's fixed point; its period and
// its multiplier, which says whether it attracts or repels.

#include "fieldlab/integrator.h"
#include "fieldlab/system.h"

#include <atomic>
#include <cstdint>
#include <string>

namespace fieldlab {

/// What a cycle does to its neighbours, from the multiplier m of the forward return map.
enum class OrbitStability {
    Attracting, ///< |m| < 1 − neutralBand: a stable limit cycle
    Repelling,  ///< |m| > 1 + neutralBand: an unstable limit cycle
    Neutral,    ///< |m| ≈ 1: one of a family of closed orbits (a centre's), or too weak to tell
};

const char *orbitStabilityName(OrbitStability stability);

/// How a closed orbit is searched from a seed X₀: the section Σ = {X : (X − X₀)·f(X₀) = 0}, its
/// returns P(X) found by dopri5, iterated Xₖ₊₁ = P(Xₖ) until |Xₖ₊₁ − Xₖ| ≤ returnTolerance·(1 + |Xₖ|).
struct ClosedOrbitDef {
    double t0 = 0;                 ///< time of the seed (the field is taken autonomous)
    double maxTime = 500;          ///< |t| integrated in each direction before giving up
    int maxReturns = 400;          ///< returns to Σ in each direction before giving up
    bool backward = true;          ///< if none is found forward, search in −t (repelling cycles)
    double tolerance = 1e-12;      ///< atol = rtol of dopri5; the period is good to about 1e3 · this
    double returnTolerance = 1e-9; ///< relative return distance at which the orbit counts as closed
    /// Crossings of Σ farther than this from X₀ are not returns (0: any distance). A limit of about
    /// the view's size keeps far sheets of a winding orbit out.
    double sectionRadius = 0;
    double escapeRadius = 1e8;     ///< |X| beyond which the trajectory has left for infinity
    double neutralBand = 1e-3;     ///< |m| within 1 ± this is Neutral
    double multiplierStep = 1e-5;  ///< finite-difference offset along Σ for m in n > 2, times (1 + |X|)
    std::int64_t maxSteps = 1'000'000; ///< dopri5 step attempts of all runs in one direction
};

/// A closed orbit through the section, or why none was found.
struct ClosedOrbit {
    bool found = false;
    double period = 0;             ///< T > 0, in units of t
    /// m = ∂P/∂s of the forward return map along Σ (the Floquet multiplier). In the plane m =
    /// exp ∮ div f dt > 0 (Liouville), from the integral along one period, so that a strongly
    /// attracting cycle's m (10⁻¹⁷) is not the rounding of a difference; in n > 2 a central
    /// difference of P along one direction of Σ, finite only while |m| ≫ 1e-9.
    double multiplier = 0;
    /// ln m, the exponent of the forward return map: in the plane ∮ div f dt exactly as integrated
    /// (finite where m underflows to 0), in n > 2 ln |m|. Negative: the cycle attracts.
    double logMultiplier = 0;
    /// "divergence integral" (the plane) or "finite difference" (n > 2): how multiplier was found.
    std::string multiplierMethod;
    OrbitStability stability = OrbitStability::Neutral;
    bool foundBackward = false;    ///< found by integrating in −t (the cycle repels forward)
    Vector point;                  ///< on the cycle and on Σ
    double returnDistance = 0;     ///< |P(point) − point|
    int returns = 0;               ///< returns to Σ computed, in the direction that found it
    int crossings = 1;             ///< crossings of Σ (the same way) per period: 1, or up to 4 for a winding cycle
    Trajectory cycle;              ///< one forward period from point, for drawing (steps and frames)
    std::string message;           ///< how it was found, or why not ("converges to an equilibrium")
};

/// Searches a closed orbit from seed: forward, then (def.backward) in −t. Bounded by maxTime,
/// maxReturns and maxSteps; never throws for bad input (found = false, message says what).
/// Setting *cancel (e.g. &RunControl::cancel) from another thread ends the search soon after,
/// with found = false and "cancelled" in the message.
ClosedOrbit findClosedOrbit(const System &system, const Vector &seed, const ClosedOrbitDef &def = {},
                            const std::atomic<bool> *cancel = nullptr);

} // namespace fieldlab
