#pragma once
// The zero set of a function of two variables as polylines: marching squares on a grid of its
// values, each crossing located on its cell edge by regula falsi on the function itself.

#include <array>
#include <functional>
#include <vector>

namespace fieldlab {

/// A curve: points in order along it, in the function's coordinates.
struct Polyline {
    std::vector<std::array<double, 2>> points;
    bool closed = false;   ///< a loop: the last point joins the first (which is not repeated)
    double length() const; ///< sum of the chords, the closing one included
};

/// The grid: nodes (xMin + i·Δx, yMin + j·Δy) for i ≤ cellsX, j ≤ cellsY.
struct ContourGrid {
    double xMin = -1, xMax = 1;
    double yMin = -1, yMax = 1;
    int cellsX = 200, cellsY = 200; ///< a branch's chords are at most a cell diagonal d long
    int maxIterations = 60;         ///< regula falsi (Illinois) iterations per cell edge
    /// A sign change whose |f| at the located point exceeds this · max(|f| at the edge's ends) is a
    /// jump of a discontinuous function, not a root (typical 1e-3).
    double jumpFraction = 1e-3;
    /// Two branches cross where f has a saddle (∇f = 0, det ∂²f < 0) with |f| ≤ this · |λ|max · d²
    /// (λ: the Hessian's eigenvalues, d: the cell diagonal): they are joined straight through it.
    /// A hyperbola whose branches pass within about 0.1 d of each other counts as crossing lines.
    double crossingFraction = 1e-3;
};

/// The branches of f = 0 on the grid.
struct Contour {
    std::vector<Polyline> branches; ///< open ones end on the grid's border or where f is undefined
    std::vector<std::array<double, 2>> jumps; ///< where sign changes were refused as discontinuities
};

/// Traces f = 0 from its values at the nodes (row by row from (xMin, yMin): values[j·(cellsX+1) + i];
/// non-finite: undefined, its cells left out) and f itself, which locates the crossings and decides
/// saddle cells by their centres. Nodes with f = 0 count as positive. The grid is taken as valid.
Contour traceZeroContour(const std::vector<double> &values, const std::function<double(double, double)> &f,
                         const ContourGrid &grid);

} // namespace fieldlab
