#pragma once
// Equilibria f(X*) = 0 of a field in a view rectangle, their linear type, and saddle manifolds.

#include "fieldlab/contour.h"
#include "fieldlab/integrator.h"
#include "fieldlab/system.h"

#include <Eigen/Core>

#include <limits>
#include <string>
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
    double rankTolerance = 1e-8;       ///< σ_min ≤ this · σ_max of the drawn block of J: singular (curves)
    /// The same in the search's Newton steps: tighter, so that Newton reaches a multiple root (x³ = 0)
    /// instead of stopping where J's small singular value is dropped.
    double searchRankTolerance = 1e-12;
    double curveStepFraction = 1e-3;   ///< chord of a traced curve of equilibria: this · view diagonal
    double returnMapTolerance = 1e-9;  ///< centre confirmed when |r(2π) − r| ≤ this · r at every radius
};

/// Type of an equilibrium: from the eigenvalues λ of J = ∂f/∂X there, and where the linearisation
/// does not decide (a zero λ, purely imaginary λ) from the nonlinear terms of the drawn plane.
enum class EquilibriumKind {
    Saddle,                 ///< real λ of both signs
    StableNode,             ///< real λ, all < 0, distinct
    UnstableNode,           ///< real λ, all > 0, distinct
    StableFocus,            ///< complex λ, all Re λ < 0
    UnstableFocus,          ///< complex λ, all Re λ > 0
    Centre,                 ///< λ = ±iω and a nonlinear centre: the return map closes to returnMapTolerance
    StableStarNode,         ///< repeated λ < 0, J = λ I (every direction an eigenvector)
    UnstableStarNode,       ///< repeated λ > 0, J = λ I
    StableDegenerateNode,   ///< repeated λ < 0, J a Jordan block (one eigen-direction)
    UnstableDegenerateNode, ///< repeated λ > 0, J a Jordan block
    StableWeakFocus,        ///< λ = ±iω, orbits spiral in: first Lyapunov coefficient < 0 or the return map
    UnstableWeakFocus,      ///< λ = ±iω, orbits spiral out: first Lyapunov coefficient > 0 or the return map
    LinearCentre,           ///< λ = ±iω, the nonlinear terms undecided (a centre or a weak focus)
    SaddleNode,             ///< one zero λ, the centre-manifold flow u' = a u² with a ≠ 0
    NonIsolated,            ///< a zero λ along a curve of equilibria through the point
    DegenerateHigherOrder,  ///< one zero λ, isolated, a = 0: the type is of higher order
    DegenerateDoubleZero,   ///< both λ zero (J nilpotent or 0), isolated
    NonHyperbolic,          ///< n > 2: imaginary λ together with hyperbolic ones
};
inline constexpr int kEquilibriumKindCount = int(EquilibriumKind::NonHyperbolic) + 1;

/// "saddle", "stable star node", "linear centre: undecided", "degenerate: double zero eigenvalue", …
const char *equilibriumKindName(EquilibriumKind kind);

/// Attracting kinds (all nearby orbits tend to the point): the stable nodes and foci.
bool isStableKind(EquilibriumKind kind);

/// One equilibrium X* with f(X*) = 0 in the drawn components.
struct Equilibrium {
    Vector x;                     ///< full state
    Eigen::VectorXcd eigenvalues; ///< of the drawn 2×2 block of J for a plane field, of J for n-D
    Matrix linearisation;         ///< the matrix the eigenvalues are of: J = ∂f/∂X at x, or its block
    std::vector<int> linearisationComponents; ///< the state components its rows and columns are
    EquilibriumKind kind = EquilibriumKind::DegenerateDoubleZero;
    /// How a kind the eigenvalues alone do not decide was decided ("first Lyapunov coefficient
    /// a = 1 ± 1e-12", "return map: |Δr|/r ≤ 1e-12 at r = …", "a = 0 and no curve: …"); "" otherwise.
    std::string evidence;
    /// Guckenheimer–Holmes a = (1/16)[f_uuu + f_uvv + g_uuv + g_vvv + (f_uv(f_uu + f_vv) − g_uv(g_uu + g_vv)
    /// − f_uu g_uu + f_vv g_vv)/ω] in coordinates u, v of unit length where J = [[0, −ω], [ω, 0]];
    /// NaN unless the linearisation is a centre.
    double lyapunovCoefficient = std::numeric_limits<double>::quiet_NaN();
    Vector unstableDirection;     ///< saddles: unit eigenvector of the largest λ > 0 (full state)
    Vector stableDirection;       ///< saddles: unit eigenvector of the smallest λ < 0 (full state)
    double residual = 0;          ///< |(f_i, f_j)(X*)|
};

/// The linear kind of a matrix A with eigenvalues λ: real parts' signs, imaginary parts, zero or
/// repeated within tol · max(max|λ|, scale) (scale: the field's rates nearby, 0 for A alone); repeated real λ: a star node when ‖A − λI‖ ≤ tol · max|λ|, else a
/// degenerate (Jordan) node. A zero λ gives DegenerateHigherOrder (one) or DegenerateDoubleZero
/// (all), purely imaginary λ LinearCentre: analyseEquilibrium refines those with the nonlinear terms.
EquilibriumKind classifyLinearisation(const Matrix &a, const Eigen::VectorXcd &eigenvalues, double tol = 1e-8,
                                     double scale = 0);

/// The equilibria in a view: the isolated points and the curves of equilibria (continua).
struct EquilibriumSet {
    std::vector<Equilibrium> isolated; ///< sorted by (X_i, X_j); none within ½ chord of a curve
    std::vector<Polyline> curves;      ///< in (X_i, X_j), chords ≤ curveStepFraction · view diagonal
    bool wholeView = false;            ///< f_i = f_j = 0 on the whole view: nothing is isolated
    /// f_i = f_j = 0 on a part of the view of positive area (a drawn field far from its strokes):
    /// its points are neither isolated nor traced as curves.
    bool area = false;
    bool continuum() const { return wholeView || area || !curves.empty(); }
};

/// Every distinct equilibrium Newton finds from the grid of starts, inside the view: damped Newton
/// (each step bounded by maxStepFraction of the view diagonal), a least-squares minimum-norm step where
/// the drawn block of J is singular, so that starts also land on curves of equilibria; such points
/// (NonIsolated) are traced into polylines by continuation along the null vector of J. A view of more
/// than 10 units is also searched on nested grids around its centre, each a tenth of the last, down to
/// 10 units: equilibria at unit scale are found in a view of ±1e300. Throws std::invalid_argument for a
/// view whose width or height overflows (naming it), and (denseJacobianProblem) beyond
/// kMaxDenseDimension components.
EquilibriumSet findEquilibriumSet(const System &system, const EquilibriumSearchDef &def);

/// The isolated equilibria of findEquilibriumSet.
std::vector<Equilibrium> findEquilibria(const System &system, const EquilibriumSearchDef &def);

/// The equilibrium at x (taken as given): eigenvalues, kind (linear, refined by the nonlinear terms
/// of the drawn plane where the linearisation does not decide) and saddle directions. Throws like
/// findEquilibria.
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
