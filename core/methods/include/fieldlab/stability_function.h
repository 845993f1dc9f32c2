#pragma once
// Linear stability of the catalogue's methods: on x' = λx one step multiplies the state by the
// stability function R(z), z = hλ (METHODS.md §2, §5). A step is stable where |R(z)| ≤ 1; the
// eigenvalues of the Jacobian times h, placed on that region, say why Euler flies off.

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/system.h"

#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace fieldlab {

using Complex = std::complex<double>;

/// Whether the method has a stability function here (every method of methodCatalog() has one).
bool hasStabilityFunction(const std::string &method);

/// R(z) = 1 + z bᵀ (I − zA)⁻¹ 1 from the method's Butcher tableau (A, b) in the registry. Infinite at a pole
/// (z = 1 for implicit Euler). Throws std::invalid_argument for an unknown method.
Complex stabilityFunction(const std::string &method, Complex z);
/// The same from a tableau itself.
Complex stabilityFunction(const ButcherTableau &tableau, Complex z);

/// Whether the method has a stability region: a stability function, or (a multistep method) the
/// growth factor of its characteristic polynomial. The geometric methods of x'' = a(x) have none.
bool hasStabilityRegion(const std::string &method);

/// The growth of one step on x' = λx at z = hλ: |R(z)|, or for a multistep method the largest |ζ|
/// among the roots of ρ(ζ) − zσ(ζ) (of its PECE polynomial for abm4). Throws like stabilityFunction.
double stepGrowth(const std::string &method, Complex z);
/// stepGrowth of one method, looked up and prepared once for the many z of a run (the stability
/// check evaluates it at every eigenvalue of every step; stepGrowth(method, z) prepares it anew at
/// each call). An explicit or diagonally implicit tableau's R is P(z)/Q(z): P a real polynomial
/// made once from the substitution (R = Σ γₖ zᵏ, γₖ = bᵀAᵏ⁻¹𝟙, when explicit) and evaluated by
/// Horner's rule, Q = Π(1 − z aᵢᵢ) as the product of its factors, both in long double: s complex
/// products where the substitution takes s(s − 1)/2 and a complex division per implicit stage
/// (dopri5: 7 against 21). A fully implicit tableau (radau5, gauss4) keeps the substitution.
/// Throws like stepGrowth for a method without a region (hasStabilityRegion).
class StepGrowth {
public:
    explicit StepGrowth(const std::string &method);
    double operator()(Complex z) const;
    /// Whether the growth at z̄ is the growth at z, bit for bit: a one-step method's R has real
    /// coefficients, and IEEE arithmetic on conjugates gives conjugates (a multistep method's
    /// roots come from an eigensolver, which promises no such symmetry).
    bool conjugateSymmetric() const { return m_amplification == nullptr; }
    /// P's coefficients from z⁰ up, the highest zero ones left out; empty for a fully implicit
    /// tableau and a multistep method.
    const std::vector<long double> &numerator() const { return m_numerator; }
    /// The aᵢᵢ ≠ 0 of Q = Π(1 − z aᵢᵢ), in stage order; empty for an explicit method (Q = 1).
    const std::vector<long double> &implicitDiagonal() const { return m_diagonal; }

private:
    double (*m_amplification)(Complex) = nullptr; ///< a multistep method's growth, else null
    const ButcherTableau *m_tableau = nullptr;    ///< the registry's, which outlives every run
    bool m_lowerTriangular = false;               ///< explicit or diagonally implicit
    std::vector<long double> m_numerator;         ///< P's coefficients
    std::vector<long double> m_diagonal;          ///< Q's aᵢᵢ ≠ 0
};

/// AB4's growth: the largest root of ζ⁴ − ζ³ − (z/24)(55ζ³ − 59ζ² + 37ζ − 9).
double adamsBashforth4Amplification(Complex z);
/// ABM4 PECE's: the largest root of ζ⁴ − (1 + 28w + 495w²)ζ³ + (5w + 531w²)ζ² − (w + 333w²)ζ + 81w², w = z/24.
double adamsMoulton4PeceAmplification(Complex z);

/// The fixed-step linear multistep formulas of the variable-order methods, ρ(ζ) − zσ(ζ) = 0.
enum class LinearMultistepFormula {
    Bdf,          ///< BDF k: ρ(ζ) = Σⱼ₌₁ᵏ (1/j) ζ^{k−j} (ζ − 1)ʲ, σ(ζ) = ζᵏ
    AdamsMoulton, ///< order q: ρ(ζ) = ζ^q − ζ^{q−1}, σ(ζ) = Σⱼ<q γ*ⱼ ζ^{q−j} (ζ − 1)ʲ
};
/// Adams–Moulton's γ*₀ … γ*_{count−1} (Hairer–Nørsett–Wanner I, III.1): Σ γ*ⱼ xʲ = −x/ln(1 − x),
/// i.e. Σᵢ₌₀ʲ γ*ᵢ/(j − i + 1) = 0 for j ≥ 1, γ*₀ = 1: 1, −1/2, −1/12, −1/24, −19/720, … (count ≥ 1).
std::vector<double> adamsMoultonGammas(int count);
/// The largest |ζ| among the roots of ρ(ζ) − zσ(ζ) for the formula of that order (+∞ at a pole).
double multistepGrowth(LinearMultistepFormula formula, int order, Complex z);
/// The A(α) angle in degrees by the boundary locus z(θ) = ρ(e^{iθ})/σ(e^{iθ}), θ ∈ (0, π]: the
/// smallest angle between the locus and the negative real axis, at most 90 (BDF 3: 86.03°); 0 when
/// the locus crosses the negative real axis (a bounded region).
double alphaAngleDegrees(LinearMultistepFormula formula, int order);
/// The real-axis limit of that order's formula, as realAxisStabilityLimit.
double realAxisStabilityLimit(LinearMultistepFormula formula, int order);

/// |R(z)| ≤ 1 (with a relative slack of 1e-12, so that the trapezoid's |R(iy)| = 1 counts as stable).
bool isStable(const std::string &method, Complex z);

/// The largest x with |R(−s)| ≤ 1 for every s in [0, x]: 2 for Euler, ≈ 2.785 for RK4 (explicit
/// fixed steps must keep h|λ| ≤ x on stiff decay); +∞ when the whole negative real axis is stable.
double realAxisStabilityLimit(const std::string &method);
/// The same from a tableau: where the registry takes MethodInfo::realStabilityLimit from.
double realAxisStabilityLimit(const ButcherTableau &tableau);
/// The same from a multistep method's growth factor (AB4 ≈ 0.3, ABM4 PECE ≈ 1.28).
double realAxisStabilityLimit(double (*amplification)(Complex));

/// Whether the method of a diagonally implicit (or explicit) tableau is A-stable, computed: no pole
/// in Re z ≤ 0 (the poles are 1/aᵢᵢ) and |R(iy)| ≤ 1 on the imaginary axis, sampled from 10⁻³ to
/// 10⁸ at 100 points a decade (R is analytic in the left half-plane, so the axis bounds it there).
bool isAStable(const ButcherTableau &tableau);

/// What the stability view draws: |R| sampled on a grid and the contour |R| = 1.
struct StabilityRegionDef {
    std::array<double, 2> re{-5.0, 3.0}; ///< range of Re z
    std::array<double, 2> im{-4.0, 4.0}; ///< range of Im z
    int columns = 241;                   ///< grid nodes along Re z (≥ 2)
    int rows = 241;                      ///< grid nodes along Im z (≥ 2)
};

struct StabilityRegion {
    StabilityRegionDef def;
    /// |R| at node (i, j) = (re[0] + i·Δre, im[0] + j·Δim), stored row by row: modulus[j·columns + i].
    std::vector<double> modulus;
    /// The contour |R(z)| = 1 as polylines (traceZeroContour); a closed curve repeats its first
    /// point at the end, so that it is drawn closed.
    std::vector<std::vector<Complex>> boundary;
    bool stableAt(int i, int j) const { return modulus[std::size_t(j * def.columns + i)] <= 1.0; }
};

/// Samples the growth (stepGrowth: |R|, or a multistep method's largest root) over def's window
/// and traces its boundary. A method without a region (hasStabilityRegion: verlet, symplectic-euler)
/// gives an empty one, no modulus and no boundary; an unknown method throws.
StabilityRegion stabilityRegion(const std::string &method, const StabilityRegionDef &def = {});

/// The eigenvalues of ∂f/∂X at (t, x) (analytic Jacobian, else forward differences), in Eigen's order;
/// empty when J is not finite or the dimension exceeds kMaxDenseDimension (evaluator.h).
std::vector<Complex> jacobianEigenvalues(const System &system, double t, const Vector &x);
/// The same into lambda, with J made in jacobian (n × n) by f: for a run's many steps, which then
/// allocate nothing once lambda has grown to n. The caller refuses a dimension beyond
/// kMaxDenseDimension first (Evaluator::jacobian throws std::length_error there).
void jacobianEigenvalues(Evaluator &f, double t, const Vector &x, Matrix &jacobian, std::vector<Complex> &lambda);

} // namespace fieldlab
