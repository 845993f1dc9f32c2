#pragma once
// Nullclines f_c = 0 of the two drawn components of a field, as polylines in world coordinates:
// marching squares on a grid over the view (and one cell beyond it, so that a nullcline on the
// border is seen), each crossing located on its cell edge by regula falsi, clipped to the view.

#include "fieldlab/contour.h"
#include "fieldlab/system.h"

#include <array>
#include <vector>

namespace fieldlab {

/// Where and how finely nullclines are traced: f over the drawn components X_i, X_j on the nodes
/// of a gridX × gridY grid of [xMin, xMax] × [yMin, yMax], the other components held.
struct NullclineDef {
    int xIndex = 0;             ///< drawn component i (horizontal)
    int yIndex = 1;             ///< drawn component j (vertical)
    double xMin = -1, xMax = 1; ///< view in X_i
    double yMin = -1, yMax = 1; ///< view in X_j
    Vector held;                ///< full state giving the held components (empty: zeros)
    double t = 0;               ///< time at which f is evaluated
    /// Cells per axis (2 … 2000, gridX · gridY ≤ 4e6); a branch's polyline is a chain of chords
    /// no longer than the cell diagonal d, short of the curve by ≤ κ²d²/24 of its length (κ: curvature).
    int gridX = 200, gridY = 200;
    int maxIterations = 60;     ///< regula falsi (Illinois) iterations per cell edge
    /// A sign change whose |f| at the located point exceeds this · max(|f| at the edge's ends) is a
    /// jump of a discontinuous field, not a root, and is left out (typical 1e-3).
    double jumpFraction = 1e-3;
};

/// The branches of f_c = 0 in the view.
struct Nullcline {
    int component = 0;             ///< c: the state component whose f vanishes
    std::vector<Polyline> branches; ///< in (X_i, X_j); open ones end on the view's border (or at an undefined f)
    int jumps = 0;                 ///< sign changes refused as discontinuities (jumpFraction)
};

/// The nullclines of f_i and f_j (in that order) from one sampling of the grid. Throws
/// std::invalid_argument naming the NullclineDef member that is out of range.
std::array<Nullcline, 2> findNullclines(const System &system, const NullclineDef &def);

} // namespace fieldlab
