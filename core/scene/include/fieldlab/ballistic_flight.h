#pragma once
// The closed form of particles under uniform gravity bouncing on one floor (the bouncing ball).
// Between impacts each free particle flies a parabola, x(τ) = x_b + v_b τ + g τ²/2. Meeting the
// floor y = h going down, its vertical velocity becomes −e v_y (the ground effect's impact), so
// that each flight lasts e times the last and rises e² times as high: from a drop of height H under
// g = |g_y|, t_1 = √(2H/g) and t_k = t_1 + 2 t_1 (e + e² + … + e^(k−1)). The impacts accumulate at
// t∞ = t_b + f / (1 − e) (f the flight after the impact t_b); from there the particle rests on the
// floor. Horizontal motion never changes at an impact. Nothing else may act (no drag, spring…).

#include "fieldlab/integrator.h"
#include "fieldlab/particles.h"

#include <vector>

namespace fieldlab {

/// Whether def's motion has this closed form: its effects are gravity (any number, summed) and
/// at most one ground, and it has at least one particle, in the plane (dimension 2).
bool hasBallisticClosedForm(const ParticlesDef &def);

/// The impact times of every free particle of def from the state x0 (positions then velocities,
/// 4N components), in (t0, t1], in order per particle; at most kMaxImpacts each.
std::vector<std::vector<double>> ballisticImpacts(const ParticlesDef &def, const std::vector<double> &x0, double t0, double t1);

/// The closed form from x0 at t0 sampled at t0, t0 + interval, …, t1 and at every impact (the
/// state just after it), for a display curve. Empty unless hasBallisticClosedForm(def), x0 has 4N
/// components and t0 < t1, interval > 0.
Trajectory ballisticFlight(const ParticlesDef &def, const std::vector<double> &x0, double t0, double t1, double interval);

/// The most impacts followed per particle; a flight shorter than 1e-12 of the span counts as rest.
constexpr std::size_t kMaxImpacts = 100000;

} // namespace fieldlab
