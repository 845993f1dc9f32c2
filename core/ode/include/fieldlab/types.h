#pragma once
// Basic numeric types of the FieldLab core.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace fieldlab {

/// A state X ∈ Rⁿ (n = 2 for a plane field, 6N for N particles in 3-D).
using Vector = Eigen::VectorXd;
/// A dense n×n matrix (Jacobians, Newton iteration matrices).
using Matrix = Eigen::MatrixXd;
/// A sparse matrix, column-major (force Jacobians, the Jacobian of a particle system).
using SparseMatrix = Eigen::SparseMatrix<double>;

} // namespace fieldlab
