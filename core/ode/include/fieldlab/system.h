#pragma once
// The system dX/dt = f(X, t): the only thing a stepper knows about the problem.

#include "fieldlab/types.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

class StepKernel;

/// The second-order structure of a state X = (x₁ … x_m, v₁ … v_m), n = 2m: x' = v exactly and
/// v' = a(x, v, t) (METHODS.md §1). What the geometric methods (symplectic Euler, Verlet) step.
struct SecondOrderStructure {
    int coordinates = 0;           ///< m: the positions, the first half of X
    bool velocityDependent = true; ///< whether a depends on v: Verlet is then neither symplectic nor reversible
};

/// A first-order system dX/dt = f(X, t) of fixed dimension n.
///
/// f must be a pure function of its arguments (METHODS.md §2, programming note): multi-stage
/// methods evaluate it at states that are not the current one, in any order, so an implementation
/// keeps no state between calls that changes its results. A System is immutable once built; to
/// integrate on several threads, give each its own clone().
class System {
public:
    virtual ~System() = default;

    /// State dimension n (≥ 1).
    virtual int dimension() const = 0;

    /// dxdt = f(x, t). dxdt is already sized n.
    virtual void evaluate(double t, const Vector &x, Vector &dxdt) const = 0;

    /// Whether jacobian() is analytic; otherwise the Evaluator uses finite differences.
    virtual bool hasJacobian() const { return false; }

    /// J = ∂f/∂X at (x, t), n×n, already sized. Only called when hasJacobian() is true.
    virtual void jacobian(double t, const Vector &x, Matrix &J) const;

    /// Whether sparseJacobian() is available: J is mostly zeros and known without an n×n matrix
    /// (a particle system). Methods that factor n×n systems then use sparse LU (radau5).
    virtual bool hasSparseJacobian() const { return false; }

    /// J = ∂f/∂X at (x, t) as a compressed sparse n×n matrix (the same values as jacobian()).
    /// Only called when hasSparseJacobian() is true.
    virtual void sparseJacobian(double t, const Vector &x, SparseMatrix &J) const;

    /// Whether exactSolution() is available (closed form of the initial value problem).
    virtual bool hasExactSolution() const { return false; }

    /// X(t) for X(t0) = x0, written to out (sized n). Only called when hasExactSolution().
    virtual void exactSolution(double t0, const Vector &x0, double t, Vector &out) const;

    /// Whether the non-negative orthant is invariant: fᵢ(X, t) ≥ 0 wherever Xᵢ = 0 and X ≥ 0
    /// (quasi-positivity), so that a solution starting with X ≥ 0 keeps X ≥ 0 — concentrations,
    /// populations. The adaptive loop then rejects a step that leaves the orthant by more than the
    /// tolerance: no solution is there (after Shampine, Sandu & Thompson, 2005, without their
    /// projection), and a run that cannot stay says so instead of ending "ok" off the orthant.
    virtual bool keepsNonNegative() const { return false; }

    /// Whether f does not depend on t (∂f/∂t ≡ 0): a preset's or typed field's formula without t,
    /// a drawn field. The one place this fact lives: the Rosenbrock methods then skip the difference
    /// in t their stages need (one f a step). False unless shown, which is always safe.
    virtual bool isAutonomous() const { return false; }

    /// The second-order structure, when f is (v, a(x, v, t)) by construction (a particle system) or by
    /// declaration (a typed field's "second_order", a preset whose formula is); nullopt otherwise.
    virtual std::optional<SecondOrderStructure> secondOrderStructure() const { return std::nullopt; }

    /// Names of the state components, e.g. {"x", "y"}; used for CSV headers and the UI.
    virtual std::vector<std::string> variableNames() const;

    /// The field's own compiled steps (step_kernel.h), or null: a preset compiled for its state size
    /// offers them, and the explicit methods then make one call a step instead of one an evaluation.
    virtual const StepKernel *stepKernel() const { return nullptr; }

    /// An independent copy, safe to use on another thread.
    virtual std::unique_ptr<System> clone() const = 0;

    /// Number of event functions gᵢ(X, t): a crossing of gᵢ from positive to non-positive is a
    /// jump of the state (a bounce), located and applied by the integration loop (METHODS.md §7).
    /// Events are one-sided: gᵢ ≥ 0 is the allowed side and gᵢ < 0 is forbidden, so a state can
    /// only meet an event from the allowed side; integrate() refuses an x0 with some gᵢ < 0.
    virtual int eventCount() const { return 0; }

    /// g = (g₁ … g_m) at (x, t); g is already sized eventCount().
    virtual void eventFunctions(double t, const Vector &x, Vector &g) const;

    /// Applies the jump of event i at the crossing (t, x), in place.
    virtual void applyEvent(int i, double t, Vector &x) const;

    /// Why x at t is on the forbidden side of an event (some gᵢ < 0), said with the path of what is
    /// wrong ("particles[2]: starts below the ground effects[0] (y = -1 < 0)"); empty when none is.
    virtual std::string forbiddenSide(double t, const Vector &x) const;
};

} // namespace fieldlab
