#pragma once
// What theory says of each method of the catalogue, written down independently of the code under
// test (METHODS.md): the suites generate their rows by iterating methodCatalog() and take the
// expected numbers from here, so a method added to the registry without its row here fails
// (methodTheory() of an unknown name is a failure, not a skip).

#include "fieldlab/methods.h"

#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace fieldlab::testing {

using Complex = std::complex<double>;

/// One method as the course states it.
struct MethodTheory {
    const char *name;
    int order;                   ///< global order
    /// R(z) in closed form: the amplification of one step on x' = λx, z = hλ.
    Complex (*stability)(Complex z);
    /// Largest x with |R(−s)| ≤ 1 on [0, x] (the root of |R(−x)| = 1; +∞ for an A-stable method).
    double realLimit;
    int evalsPerStep;            ///< f evaluations per fixed step (FSAL counted once; implicit: 0, they vary)
    bool fsal;                   ///< first stage = last of the previous step: one evaluation more in a run
    bool embedded;               ///< an embedded error estimate: adaptive unless told otherwise
    bool fixedMode;              ///< has a fixed-step mode (radau5 has none)
    double orderH0;              ///< largest of five halvings of h in the asymptotic range (test_orders)
    /// How it is applied beyond x' = f(X): a method of X = (x, v) only (no R(z): stability null,
    /// realLimit NaN), or a multistep method (stability null: its growth is the largest root of
    /// ρ(ζ) − zσ(ζ); realLimit where that root leaves the unit disc on the negative real axis).
    enum class Kind { OneStep, SecondOrder, Multistep } kind = Kind::OneStep;
    /// How many step sizes test_orders measures, h0 … h0/2^(orderSteps − 1): fewer for a method
    /// of order 8, whose five would span 2⁴⁰ in error, past round-off.
    int orderSteps = 5;
};

/// The Taylor polynomial of eᶻ of degree p: R of every explicit method of p stages and order p ≤ 4.
inline Complex taylor(Complex z, int p)
{
    Complex sum = 1, term = 1;
    for (int k = 1; k <= p; ++k) {
        term *= z / double(k);
        sum += term;
    }
    return sum;
}

inline const std::vector<MethodTheory> &methodTheories()
{
    const double inf = std::numeric_limits<double>::infinity();
    static const std::vector<MethodTheory> theories = {
        {"euler", 1, [](Complex z) { return taylor(z, 1); }, 2.0, 1, false, false, true, 0.02},
        {"midpoint", 2, [](Complex z) { return taylor(z, 2); }, 2.0, 2, false, false, true, 0.1},
        {"trapezoid", 2, [](Complex z) { return taylor(z, 2); }, 2.0, 2, false, false, true, 0.1},
        // Kutta's third order: three stages of order 3, R the cubic Taylor polynomial, whose
        // |R(−x)| = 1 at x = 2.5127453266183286 (the real root of x³ − 3x² + 6x − 12 = 0).
        {"rk3", 3, [](Complex z) { return taylor(z, 3); }, 2.512745326618329, 3, false, false, true, 0.2},
        {"rk4", 4, [](Complex z) { return taylor(z, 4); }, 2.785293563405282, 4, false, false, true, 0.2},
        {"bs23", 3, [](Complex z) { return taylor(z, 3); }, 2.512745326618329, 3, true, true, true, 0.2},
        // Six stages of order 5: Taylor to z⁵ plus z⁶/600.
        {"dopri5", 5, [](Complex z) { return taylor(z, 5) + std::pow(z, 6) / 600.0; }, 3.3065678926349458, 6, true,
         true, true, 0.4},
        // Twelve stages of order 8: Taylor to z⁸, then bᵀA^{k−1}1 z^k for k = 9 … 12, computed in
        // exact rational arithmetic from dop853.f's decimal coefficients (|R(−x)| = 1 at x =
        // 6.3936515228510649, found by mpmath at 40 digits).
        {"dop853", 8,
         [](Complex z) {
             return taylor(z, 8) + std::pow(z, 9) * 2.6916922001690861e-6 + std::pow(z, 10) * 2.34134510820978e-7 +
                    std::pow(z, 11) * 1.4947364854591543e-8 + std::pow(z, 12) * 3.6133245781282443e-10;
         },
         6.3936515228510649, 12, true, true, true, 1.0, MethodTheory::Kind::OneStep, 4},
        {"implicit-euler", 1, [](Complex z) { return 1.0 / (1.0 - z); }, inf, 0, false, false, true, 0.02},
        {"implicit-trapezoid", 2, [](Complex z) { return (1.0 + z / 2.0) / (1.0 - z / 2.0); }, inf, 0, false, false, true, 0.1},
        {"implicit-midpoint", 2, [](Complex z) { return (1.0 + z / 2.0) / (1.0 - z / 2.0); }, inf, 0, false, false, true, 0.1},
        // The (2, 3) Padé approximant of eᶻ.
        {"radau5", 5,
         [](Complex z) {
             return (1.0 + 2.0 * z / 5.0 + z * z / 20.0) / (1.0 - 3.0 * z / 5.0 + 3.0 * z * z / 20.0 - z * z * z / 60.0);
         },
         inf, 0, false, true, false, 0},
        // Rosenbrock 2(3) of ode23s: (1 + (1 − 2d)z)/(1 − dz)², d = 1 − 1/√2 (the root of
        // d² − 2d + ½ = 0 that kills the z² term: R(∞) = 0, L-stable). FSAL: f(t1, X1) is its third stage.
        {"rosenbrock23", 2,
         [](Complex z) {
             const double d = 1.0 - 1.0 / std::sqrt(2.0);
             return (1.0 + (1.0 - 2.0 * d) * z) / ((1.0 - d * z) * (1.0 - d * z));
         },
         inf, 0, true, true, true, 0.1},
        // RODAS: P(z)/(1 − z/4)⁶ with P the degree-4 Taylor part of (1 − z/4)⁶eᶻ (order 4) plus p₅z⁵, the
        // one coefficient order 4 leaves free (−0.00215865480626, from its coefficients in exact arithmetic);
        // no z⁶ term: R(∞) = 0.
        {"rodas4", 4,
         [](Complex z) {
             const Complex p = 1.0 + z * (-0.5 + z * (-1.0 / 16 + z * (1.0 / 24 + z * (5.0 / 768 - 0.00215865480626 * z))));
             return p / std::pow(1.0 - z / 4.0, 6);
         },
         inf, 0, false, true, true, 0.2},
        // The geometric methods of x'' = a(x): no R(z) of x' = λx; one evaluation a step (verlet: FSAL).
        {"symplectic-euler", 1, nullptr, NAN, 1, false, false, true, 0.02, MethodTheory::Kind::SecondOrder},
        {"verlet", 2, nullptr, NAN, 1, true, false, true, 0.1, MethodTheory::Kind::SecondOrder},
        // Gauss–Legendre 2: the (2, 2) Padé approximant of eᶻ, A-stable.
        {"gauss4", 4, [](Complex z) { return (1.0 + z / 2.0 + z * z / 12.0) / (1.0 - z / 2.0 + z * z / 12.0); }, inf, 0,
         false, false, true, 0.4},
        // AB4 leaves the unit disc at ζ = −1: z = ρ(−1)/σ(−1) = 2 / (−160/24) = −3/10. ABM4 PECE
        // leaves it at a complex ζ: its limit is the boundary locus's, ≈ 1.285 (test_multistep).
        {"ab4", 4, nullptr, 0.3, 1, false, false, true, 0.1, MethodTheory::Kind::Multistep},
        {"abm4", 4, nullptr, 1.2848, 2, false, false, true, 0.05, MethodTheory::Kind::Multistep},
        // Variable order (orders 1 to 5, 1 to 12): the facts of the highest order, the region the
        // Stability tab draws. BDF 5 is stable on the whole negative real axis (A(51.84°));
        // Adams–Moulton 12 only on (−0.0676, 0) (its growth by Durand–Kerner roots, outside the code).
        // Adaptive only, no embedded pair, f evaluations per step varying with the iterations.
        {"bdf", 5, nullptr, inf, 0, false, false, false, 0, MethodTheory::Kind::Multistep},
        {"adams", 12, nullptr, 0.06762563955, 0, false, false, false, 0, MethodTheory::Kind::Multistep},
    };
    return theories;
}

/// The theory of a method, or nullptr: a catalogue method without one is a missing test row.
inline const MethodTheory *methodTheory(const std::string &name)
{
    for (const MethodTheory &t : methodTheories())
        if (name == t.name)
            return &t;
    return nullptr;
}

/// The catalogue's method names for which keep(info) holds, in catalogue order.
template <class Keep>
std::vector<std::string> catalogMethods(Keep keep)
{
    std::vector<std::string> names;
    for (const MethodInfo &info : methodCatalog())
        if (keep(info))
            names.push_back(info.name);
    return names;
}

inline std::vector<std::string> catalogMethods()
{
    return catalogMethods([](const MethodInfo &) { return true; });
}

} // namespace fieldlab::testing
