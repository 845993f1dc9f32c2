#pragma once
// A Runge–Kutta method's coefficients: the one statement of a method that its stepper, its
// stability function and its stability limit are derived from.

#include "fieldlab/types.h"

#include <initializer_list>

namespace fieldlab {

/// Butcher tableau (A, b, c) of an s-stage method: kᵢ = f(t + cᵢh, X0 + h Σⱼ aᵢⱼ kⱼ),
/// X1 = X0 + h Σᵢ bᵢ kᵢ. For an embedded pair b are the weights the solution advances with.
struct ButcherTableau {
    Matrix a;  ///< s × s; strictly lower triangular for an explicit method
    Vector b;  ///< s weights of the solution
    Vector c;  ///< s nodes, cᵢ = Σⱼ aᵢⱼ

    int stages() const { return int(b.size()); }
    /// Whether every stage uses only earlier ones (A strictly lower triangular).
    bool isExplicit() const;
    /// Whether the tableau holds no method (the default of a non-Runge–Kutta entry).
    bool empty() const { return b.size() == 0; }
};

/// The tableau of rows a (each row may be shorter than s: the rest is 0) and weights b; c is
/// taken as the row sums of A (the usual simplifying condition every method here satisfies).
ButcherTableau butcherTableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> b);

} // namespace fieldlab
