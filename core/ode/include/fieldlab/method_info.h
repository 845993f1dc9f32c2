#pragma once
// What a method is, as the CLI's `methods` table and the UI show it.

#include <string>
#include <vector>

namespace fieldlab {

/// A variable-order method's stability, per order from its lowest, computed from the coefficients
/// (boundary locus): the A(α) angle in degrees (BDF: 90, 90, 86.03, 73.35, 51.84), and the
/// real-axis limit (∞ where the whole negative axis is stable).
struct OrderStability {
    std::vector<double> alphaDegrees, realLimits;
};

/// Static facts about an integration method.
struct MethodInfo {
    std::string name;             ///< canonical name used everywhere: "rk4", "dopri5", …
    std::string title;            ///< human name: "classical Runge–Kutta"
    int order = 1;                ///< global order of accuracy
    int errorOrder = 0;           ///< order of the embedded estimate (0: none)
    int stages = 1;               ///< stages per step
    int evalsPerStep = 1;         ///< f evaluations per accepted step (FSAL counted once)
    bool implicit = false;
    /// Linearly implicit (a Rosenbrock method): one linear solve with I − hγJ a stage, no Newton
    /// iteration, so the Newton settings do not apply.
    bool linearlyImplicit = false;
    bool aStable = false;         ///< stable for every hλ with Re(hλ) ≤ 0
    bool lStable = false;         ///< A-stable and R(∞) = 0: damps the stiffest modes
    bool symplectic = false;      ///< preserves quadratic invariants (the rotation radius)
    bool fsal = false;            ///< first stage of a step is the last of the previous one
    bool denseOutput = false;     ///< has its own continuous extension between steps
    bool adaptiveOnly = false;    ///< has no fixed-step mode (radau5)
    bool fixedOnly = false;       ///< has no adaptive mode (the multistep methods: step doubling would break their history)
    bool secondOrder = false;     ///< steps X = (x, v) with x' = v: needs System::secondOrderStructure()
    int multistepSteps = 0;       ///< k of a k-step method (0: one-step); its first k − 1 steps are RK4's
    /// A variable-order method's lowest order (order is the highest); 0: one order.
    int minOrder = 0;
    /// Its OrderStability, computed on the first call (once, thread-safely: a function-local
    /// static): the boundary loci of every order are costly and rarely read, and the registry is
    /// built at every start; null for a method of one order.
    const OrderStability &(*orderStabilityFacts)() = nullptr;
    /// The A(α) angles of orders minOrder … order (empty for a method of one order).
    const std::vector<double> &orderAlphaDegrees() const { return orderFacts().alphaDegrees; }
    /// The real-axis limits of orders minOrder … order (empty for a method of one order).
    const std::vector<double> &orderRealLimits() const { return orderFacts().realLimits; }
    double realStabilityLimit = 0;///< largest |hλ| on the negative real axis that is stable (explicit methods; computed from the tableau)

    /// Whether its steps solve equations by Newton's method, so that NewtonDef applies.
    bool solvesByNewton() const { return implicit && !linearlyImplicit; }

private:
    const OrderStability &orderFacts() const
    {
        static const OrderStability none;
        return orderStabilityFacts != nullptr ? orderStabilityFacts() : none;
    }
};

} // namespace fieldlab
