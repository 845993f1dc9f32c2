#pragma once
// The method registry: one entry per method, holding every fact about it that the rest of the
// program used to keep in step by hand — its catalogue line, its Butcher tableau (so its stability
// function, region and real-axis limit), how it is built, and how an adaptive run controls it.
// Adding an explicit Runge–Kutta method is one entry in method_registry.cpp (docs/guide.md,
// "For developers").

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/embedded_rk.h"
#include "fieldlab/method_info.h"
#include "fieldlab/methods.h"
#include "fieldlab/rosenbrock.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/step_controller.h"
#include "fieldlab/stepper.h"

#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace fieldlab {

class SecondOrderSystem;

/// Everything FieldLab knows about one method.
struct MethodEntry {
    MethodInfo info;
    /// The coefficients its steps follow (the advancing weights of an embedded pair); its
    /// stability function R(z) = 1 + z bᵀ(I − zA)⁻¹1 and info.realStabilityLimit come from it.
    ButcherTableau tableau;
    /// An embedded pair's full tableau (its FSAL stage, error weights, dense output); empty otherwise.
    EmbeddedTableau embedded;
    /// The combinations an explicit method's steps sum (RungeKuttaRows::of(tableau)), or an embedded
    /// pair's (EmbeddedRows::of(embedded)), prepared once: its steppers share them. Empty otherwise.
    RungeKuttaRows rows;
    EmbeddedRows pairRows;
    // The factories are given the entry itself: the steppers refer to its info and tableau.
    /// A fixed-step stepper; null for a method without a fixed-step mode (info.adaptiveOnly).
    std::unique_ptr<Stepper> (*fixed)(const MethodEntry &, const NewtonDef &) = nullptr;
    /// Its reduced sparse form on a SecondOrderSystem (METHODS.md §6); null where it has none.
    std::unique_ptr<Stepper> (*reduced)(const MethodEntry &, const SecondOrderSystem &, const NewtonDef &) = nullptr;
    /// Its stepper on X = (x, v) (symplectic Euler, Verlet), for a system with a second-order
    /// structure; such a method has no `fixed` and is refused elsewhere (secondOrderProblem).
    std::unique_ptr<Stepper> (*secondOrder)(const MethodEntry &, const SecondOrderStructure &) = nullptr;
    /// A Rosenbrock method's coefficients (rosenbrock.h; `tableau` is then the DIRK of its R(z));
    /// empty otherwise.
    RosenbrockTableau rosenbrock;
    /// A multistep method's growth factor on x' = λx at z = hλ: the largest |ζ| among the roots of
    /// its characteristic polynomial (it has no R(z) of one-step form, so no tableau); null otherwise.
    double (*amplification)(std::complex<double> z) = nullptr;
    /// How many stages the Newton matrix couples: it is (coupledStages·n)² (gauss4: 2).
    int coupledStages = 1;
    /// Its own adaptive method (radau5). Null: `fixed` (or `reduced`) under `controller`, by the
    /// embedded estimate when info.errorOrder > 0, by step doubling otherwise.
    std::unique_ptr<AdaptiveStepper> (*adaptive)(const MethodEntry &, const SolverDef &) = nullptr;
    /// The exponent of the internal tolerance its error control works to (internalTolerance):
    /// (q̂ + 1)/p for a pair that advances with its order-p solution and estimates an error ∝
    /// h^{q̂+1}, so that the global error follows the user's tolerance (∝ tol). 1 for the pairs with
    /// local extrapolation (q̂ + 1 = p); 3/2 for rosenbrock23 (p = q̂ = 2); 4/3 for bdf ((q + 1)/q at
    /// q = 3); RADAU5's own 2/3.
    double toleranceExponent = 1;
    /// The factor of the internal tolerance (RADAU5's 0.1; 1 elsewhere).
    double toleranceFactor = 1;
    /// The tolerance its error test, and the first step's estimate (HINIT), work to: the user's
    /// scaled by factor and exponent (Tolerance::scaled), the one place the scaling is applied. The
    /// difference quotients' floor atol/rtol (differenceFloor) is the same for both: scaled() keeps
    /// the ratio.
    Tolerance internalTolerance(const Tolerance &user) const { return user.scaled(toleranceFactor, toleranceExponent); }
    /// The step-size controller of an adaptive run (its hmin and hmax are the run's).
    StepControllerDef controller = defaultStepControllerDef();
    /// |h| of an automatic first step; 0: estimated from f at the start (Hairer's HINIT), which
    /// says nothing about a stiff problem, so the implicit methods start at RADAU5's 1e-6.
    double firstStep = 0;
    /// Whether it factors sparse matrices when the system gives a sparse Jacobian (radau5); a
    /// method with a `reduced` form is sparse on a SecondOrderSystem instead.
    bool sparseJacobian = false;

    MethodEntry() = default;
    /// Not copyable: the steppers it makes refer to its info, tableau and rows, so a copy's
    /// steppers would outlive it. The registry builds each entry once and moves it into place.
    MethodEntry(const MethodEntry &) = delete;
    MethodEntry &operator=(const MethodEntry &) = delete;
    MethodEntry(MethodEntry &&) = default;
    MethodEntry &operator=(MethodEntry &&) = default;
};

/// Every method, in the order the UI, the CLI's `methods` and methodCatalog() list them.
const std::vector<MethodEntry> &methodRegistry();

/// The entry of a method name, or nullptr.
const MethodEntry *findMethodEntry(const std::string &name);

// The same questions as methods.h's, of a method already looked up by name (def.method names
// entry): a built method answers them once, without a lookup each.

/// isAdaptive(def): def.adaptive, or a method without a fixed-step mode.
bool isAdaptive(const SolverDef &def, const MethodEntry &entry);
/// validateSolverDef(def) of a known method.
std::optional<std::string> validateSolverDef(const SolverDef &def, const MethodEntry &entry);
/// denseMethodProblem(def, system) and secondOrderProblem(def, system) of a known method.
std::optional<std::string> denseMethodProblem(const SolverDef &def, const MethodEntry &entry, const System &system);
std::optional<std::string> secondOrderProblem(const SolverDef &def, const MethodEntry &entry, const System &system);
/// makeMethod(def, system) for a def that validateSolverDef(def, entry) accepts (not checked again);
/// throws std::invalid_argument for a method of X = (x, v) without its system.
MethodInstance makeMethod(const SolverDef &def, const MethodEntry &entry, const System *system);

} // namespace fieldlab
