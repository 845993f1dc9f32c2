#pragma once
// Jacobi-preconditioned conjugate gradients on a symmetric sparse matrix, from a zero start.

#include "fieldlab/types.h"

#include <Eigen/IterativeLinearSolvers>

namespace fieldlab {

/// Solves S x = b for a symmetric positive definite S (both triangles stored) by conjugate
/// gradients with the Jacobi preconditioner diag(S)⁻¹, starting from x = 0 and stopping when
/// ‖b − S x‖ < tolerance·‖b‖: Eigen's `ConjugateGradient<SparseMatrix, Lower | Upper>` step for
/// step, the same numbers, iterations and verdict bit for bit for a finite b (its vector
/// expressions, its row-wise product), without what that costs a caller who solves many times on
/// one S:
/// - the start's residual b − S·0, a sparse product whose result is b: a fifth of the products of
///   an inexact Newton correction solved to 10⁻² (four iterations);
/// - four vectors of the matrix's size allocated at each solve, and a fifth for the answer.
class JacobiConjugateGradient {
public:
    /// Takes S (kept by reference: it must outlive the solves and not move) and makes diag(S)⁻¹
    /// (1 where the diagonal is zero or absent, as Eigen's DiagonalPreconditioner).
    void compute(const SparseMatrix &S);

    /// ‖b − S x‖/‖b‖ below which a solve stops (typical: 1e-2 for an inexact Newton step, 1e-14
    /// to round-off).
    void setTolerance(double tolerance) { m_tolerance = tolerance; }
    /// Iterations a solve may take before it counts as not converging (each one product with S).
    void setMaxIterations(int iterations) { m_maxIterations = iterations; }

    /// x = S⁻¹ b to the tolerance. False when it did not get there within the iterations: x then
    /// holds the last iterate. A b that is not finite is refused at once (x = 0), and an S that is
    /// not finite ends the solve at the first NaN residual, where Eigen's would run to its cap:
    /// the same verdict, sooner. compute() again after S changes.
    bool solve(const Vector &b, Vector &x);

    /// The iterations and the relative residual ‖b − S x‖/‖b‖ of the last solve.
    int iterations() const { return m_iterations; }
    double error() const { return m_error; }

private:
    const SparseMatrix *m_S = nullptr;
    Eigen::DiagonalPreconditioner<double> m_preconditioner;
    double m_tolerance = 1e-14;
    int m_maxIterations = 100;
    int m_iterations = 0;
    double m_error = 0;
    Vector m_residual, m_direction, m_preconditioned, m_product; ///< r, p, z, S p
};

} // namespace fieldlab
