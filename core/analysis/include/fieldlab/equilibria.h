#pragma once
// Equilibria f(X*) = 0 of a field in a view rectangle, their linear type, and saddle manifolds.

#include "fieldlab/integrator.h"
#include "fieldlab/system.h"

#include <Eigen/Core>

#include <vector>

namespace fieldlab {

/// Where and how equilibria are searched: Newton on (f_i, f_j)(X) = 0 over the drawn components
/// X_i, X_j from a grid of starts in [xMin, xMax] × [yMin, yMax], the others held.
struct EquilibriumSearchDef {
    int xIndex = 0;             ///< drawn component i (horizontal)
    int yIndex = 1;             ///< drawn component j (vertical)
    double xMin = -1, xMax = 1; ///< view in X_i
    double yMin = -1, yMax = 1; ///< view in X_j
    Vector held;                ///< full state giving the held components (empty: zeros)
    double t = 0;               ///< time at which f is evaluated (equilibria of f(·, t))
    int gridX = 12, gridY = 12; ///< Newton starts at the cell centres of a gridX × gridY grid
    int maxIterations = 60;     ///< Newton iterations per start
    double maxStepFraction = 0.1;      ///< |ΔX| ≤ maxStepFraction · view diagonal (damping bound)
    double residualTolerance = 1e-11;  ///< accept when |(f_i, f_j)| ≤ this · (1 + |f| scale)
    double duplicateFraction = 1e-6;   ///< two roots closer than this · view diagonal are one
    double eigenTolerance = 1e-8;      ///< relative: |Re λ|, |λ|, |λ₁ − λ₂| ≤ this · max|λ| count as 0
};

/// Linear type of an equilibrium, from the eigenvalues λ of J = ∂f/∂X there (linear sense: a
/// Centre of the linearisation may be a weak focus of the nonlinear field).
enum class EquilibriumKind {
    Saddle,        ///< real λ of both signs
    StableNode,    ///< real λ, all < 0, distinct
    UnstableNode,  ///< real λ, all > 0, distinct
    StableFocus,   ///< complex λ, all Re λ < 0
    UnstableFocus, ///< complex λ, all Re λ > 0
    Centre,        ///< purely imaginary λ (linear sense)
    Degenerate,    ///< a zero λ, or repeated real λ within the tolerance
};

const char *equilibriumKindName(EquilibriumKind kind);

/// One equilibrium X* with f(X*) = 0 in the drawn components.
struct Equilibrium {
    Vector x;                     ///< full state
    Eigen::VectorXcd eigenvalues; ///< of the drawn 2×2 block of J for a plane field, of J for n-D
    Matrix linearisation;         ///< the matrix the eigenvalues are of: J = ∂f/∂X at x, or its block
    std::vector<int> linearisationComponents; ///< the state components its rows and columns are
    EquilibriumKind kind = EquilibriumKind::Degenerate;
    Vector unstableDirection;     ///< saddles: unit eigenvector of the largest λ > 0 (full state)
    Vector stableDirection;       ///< saddles: unit eigenvector of the smallest λ < 0 (full state)
    double residual = 0;          ///< |(f_i, f_j)(X*)|
};

/// Classifies eigenvalues: real parts' signs, imaginary parts, zero or repeated within
/// tol · max|λ| (EquilibriumKind).
EquilibriumKind classifyEigenvalues(const Eigen::VectorXcd &eigenvalues, double tol = 1e-8);

/// Every distinct equilibrium Newton finds from the grid of starts, inside the view, sorted by
/// (X_i, X_j); damped: each Newton step is bounded by maxStepFraction of the view diagonal.
/// Throws std::invalid_argument (denseJacobianProblem) beyond kMaxDenseDimension components.
std::vector<Equilibrium> findEquilibria(const System &system, const EquilibriumSearchDef &def);

/// The linearisation at x: eigenvalues, kind and saddle directions (x is taken as given). Throws
/// like findEquilibria.
Equilibrium analyseEquilibrium(const System &system, const Vector &x, const EquilibriumSearchDef &def);

/// How saddle manifolds are traced: dopri5 at a tight mixed tolerance from X* ± ε v.
struct ManifoldDef {
    double epsilon = 1e-7;        ///< offset along the eigen-direction, in state units
    double duration = 10;         ///< |t| integrated for each branch
    double tolerance = 1e-12;     ///< atol = rtol of dopri5
    double frameInterval = 0.01;  ///< samples also at regular times (steps near a saddle are long)
};

/// The four branches W^u± (forward in time from X* ± ε v_u) and W^s± (backward from X* ± ε v_s).
struct SaddleManifolds {
    Trajectory unstable[2]; ///< [0]: from X* + ε v_u, [1]: from X* − ε v_u
    Trajectory stable[2];   ///< [0]: from X* + ε v_s, [1]: from X* − ε v_s (samples in decreasing t)
    RunStatus status = RunStatus::Ok; ///< the worst status of the four runs (Ok if all reached t)
};

/// Traces the stable and unstable manifolds of a saddle (kind must be Saddle, else all empty
/// with InvalidInput).
SaddleManifolds traceManifolds(const System &system, const Equilibrium &saddle, const ManifoldDef &def = {},
                               double t0 = 0);

} // namespace fieldlab
