#pragma once
// Dense LU with partial pivoting for the small systems of the lessons (2 to 8 equations), after
// Hairer's DEC and SOL: in place, unblocked, no permutation object. Eigen's PartialPivLU and its
// solve are built for large matrices; on 2 and 3 equations their set-up was 15 % of a radau5 step.
// Inline: radau5 calls them every Newton iteration. Shared by radau5's real system and
// IterationMatrix (the Rosenbrock and one-stage implicit methods; BDF asks for Eigen's).

#include "fieldlab/types.h"

#include <cmath>
#include <utility>

namespace fieldlab {

/// Largest n that IterationMatrix factors with factorSmallLu; above it Eigen's blocked,
/// vectorised PartialPivLU. Measured only on n ≤ 3 (the peer problems); 8 keeps the unmeasured
/// sizes on Eigen's side.
inline constexpr int kSmallLuMaxDimension = 8;

/// Partial pivoting of column k: the row of the largest score(a(i, k)), i ≥ k, swapped into row k
/// and recorded in pivots[k]. False when the column is zero or not finite below the diagonal.
template <class M, class Score>
bool pivotInto(M &a, int k, Eigen::VectorXi &pivots, Score score)
{
    int p = k;
    double best = score(a(k, k));
    for (int i = k + 1; i < int(a.rows()); ++i) {
        const double s = score(a(i, k));
        if (s > best) {
            best = s;
            p = i;
        }
    }
    pivots[k] = p;
    if (best == 0 || !std::isfinite(best))
        return false;
    if (p != k)
        a.row(k).swap(a.row(p));
    return true;
}

/// a = P L U in place (L unit lower, U upper, both in a; P by the row swaps in pivots, sized here).
/// False when a column has no usable pivot.
inline bool factorSmallLu(Matrix &a, Eigen::VectorXi &pivots)
{
    const int n = int(a.rows());
    pivots.resize(n);
    for (int k = 0; k < n; ++k) {
        if (!pivotInto(a, k, pivots, [](double v) { return std::abs(v); }))
            return false;
        const double pivot = a(k, k);
        for (int i = k + 1; i < n; ++i)
            a(i, k) /= pivot;
        for (int j = k + 1; j < n; ++j) {
            const double u = a(k, j);
            if (u == 0)
                continue;
            for (int i = k + 1; i < n; ++i)
                a(i, j) -= a(i, k) * u;
        }
    }
    return true;
}

namespace detail {

/// solveSmallLu's substitutions on n = N components (N > 0: known to the compiler, the loops
/// unrolled into one chain of arithmetic; N = 0: n), in the same order of operations.
template <int N>
inline void substituteLu(const Matrix &lu, const Eigen::VectorXi &pivots, double *b, const double *inverseDiagonal)
{
    const int n = N > 0 ? N : int(lu.rows());
    const double *a = lu.data();
    const Eigen::Index stride = lu.outerStride(); // column-major: a(i, j) = a[i + j·stride]
    for (int k = 0; k < n; ++k)
        if (pivots[k] != k)
            std::swap(b[k], b[pivots[k]]);
    for (int i = 1; i < n; ++i) { // L y = b, unit diagonal
        double s = b[i];
        for (int j = 0; j < i; ++j)
            s -= a[i + j * stride] * b[j];
        b[i] = s;
    }
    for (int i = n - 1; i >= 0; --i) { // U x = y
        double s = b[i];
        for (int j = i + 1; j < n; ++j)
            s -= a[i + j * stride] * b[j];
        b[i] = inverseDiagonal != nullptr ? s * inverseDiagonal[i] : s / a[i + i * stride];
    }
}

} // namespace detail

/// b ← A⁻¹ b with the factors of factorSmallLu(). With inverseDiagonal (1/uᵢᵢ, made once per
/// factorisation) the back substitution multiplies instead of dividing: a division's latency on
/// each of its n dependent steps was the largest single cost of a Rosenbrock step on n = 2. The
/// lessons' 2 to 4 equations take a substitution unrolled for their n, the same arithmetic: the
/// loops' control is a large share of so short a chain of dependent operations.
inline void solveSmallLu(const Matrix &lu, const Eigen::VectorXi &pivots, Vector &b,
                         const Vector *inverseDiagonal = nullptr)
{
    const double *inverse = inverseDiagonal != nullptr ? inverseDiagonal->data() : nullptr;
    switch (lu.rows()) {
    case 2:
        detail::substituteLu<2>(lu, pivots, b.data(), inverse);
        break;
    case 3:
        detail::substituteLu<3>(lu, pivots, b.data(), inverse);
        break;
    case 4:
        detail::substituteLu<4>(lu, pivots, b.data(), inverse);
        break;
    default:
        detail::substituteLu<0>(lu, pivots, b.data(), inverse);
    }
}

} // namespace fieldlab
