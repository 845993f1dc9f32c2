#pragma once
// The published end states of the stiff benchmarks (METHODS.md §8), typed once for every test and
// benchmark: Test Set for IVP Solvers (Mazzia & Magherini, Bari).

#include <array>

namespace fieldlab {

/// VDPOL (ε = 1e-6, y2' = ((1 − y1²) y2 − y1)/ε) from (2, 0): y(2), computed by RADAU at
/// rtol = atol = h0 = 1.1e-18 in extended precision.
inline constexpr std::array<double, 2> kVdpolTestsetEnd{1.706167732170483, -0.8928097010247975};

/// ROBER (k = 0.04, 3e7, 1e4) from (1, 0, 0): y(1e11).
inline constexpr std::array<double, 3> kRobertsonEnd{2.083340149701255e-8, 8.333360770334713e-14, 0.9999999791665050};

} // namespace fieldlab
