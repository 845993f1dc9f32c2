#pragma once
// Reference Jacobians by differences, for the suites that check an analytic or symbolic one.

#include "fieldlab/system.h"

#include <algorithm>
#include <cmath>

namespace fieldlab::testing {

/// ∂f/∂X at (t, X) by central differences of increment δⱼ = relative·max(1, |Xⱼ|): error
/// O(δ²·|f'''|) + O(ε·|f|/δ), about 1e-10 relative at the default 1e-6 for O(1) data.
inline Matrix centralDifferenceJacobian(const System &system, double t, const Vector &X, double relative = 1e-6)
{
    const int n = system.dimension();
    Matrix J(n, n);
    Vector plus(n), minus(n), fp(n), fm(n);
    for (int j = 0; j < n; ++j) {
        const double delta = relative * std::max(1.0, std::abs(X[j]));
        plus = X;
        minus = X;
        plus[j] += delta;
        minus[j] -= delta;
        system.evaluate(t, plus, fp);
        system.evaluate(t, minus, fm);
        J.col(j) = (fp - fm) / (plus[j] - minus[j]);
    }
    return J;
}

/// Central differences at δ and δ/2 extrapolated (Richardson): error O(δ⁴), about 1e-12 relative
/// at δ = 1e-3 for smooth O(1) data, with little cancellation.
inline Matrix richardsonJacobian(const System &system, double t, const Vector &X, double relative = 1e-3)
{
    return (4 * centralDifferenceJacobian(system, t, X, relative / 2) - centralDifferenceJacobian(system, t, X, relative)) / 3;
}

/// The largest |entry| of m (0 for an empty matrix).
inline double maxAbs(const Matrix &m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

/// max |J − J_fd| / max(1, max |J|): how far an analytic J at (t, X) is from central differences.
inline double differenceFromCentral(const System &system, double t, const Vector &X, const Matrix &J)
{
    return maxAbs(J - centralDifferenceJacobian(system, t, X)) / std::max(1.0, maxAbs(J));
}

} // namespace fieldlab::testing
