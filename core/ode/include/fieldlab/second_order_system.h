#pragma once
// Systems of the form x'' = a(x, v, t), stored as X = (x, v): what particle scenes are.

#include "fieldlab/system.h"

#include <vector>

namespace fieldlab {

/// X = (x₁ … x_m, v₁ … v_m), n = 2m: x' = v, v' = a(x, v, t) = M⁻¹ F(x, v, t).
///
/// Implicit methods use the reduced m×m form of METHODS.md §6 through forceJacobians(): the
/// sparse ∂F/∂x and ∂F/∂v (one block per interacting pair) and the diagonal mass matrix.
class SecondOrderSystem : public System {
public:
    /// m: position coordinates (half the dimension).
    int coordinates() const { return dimension() / 2; }

    /// Mass of each coordinate, kg (m entries).
    virtual const Vector &masses() const = 0;

    /// Whether coordinate i is pinned (never moves; its rows of the reduced system are identity).
    virtual bool isFixed(int coordinate) const = 0;

    /// dFdx = ∂F/∂x and dFdv = ∂F/∂v at (x, t), both m×m and sparse.
    virtual void forceJacobians(double t, const Vector &x, SparseMatrix &dFdx, SparseMatrix &dFdv) const = 0;

    /// Whether both force Jacobians are symmetric (then the reduced matrix is, and LDLᵀ applies).
    virtual bool symmetricJacobians() const = 0;

    /// J = [[0, I], [M⁻¹∂F/∂x, M⁻¹∂F/∂v]] from forceJacobians(), pinned coordinates' rows zero
    /// (their x' = v' = 0): 2m + nnz(∂F/∂x) + nnz(∂F/∂v) entries at most.
    bool hasSparseJacobian() const override { return true; }
    void sparseJacobian(double t, const Vector &x, SparseMatrix &J) const override;
    /// Whether F depends on v (drag, damped springs): Verlet is then not symplectic.
    virtual bool forceDependsOnVelocity() const { return true; }
    std::optional<SecondOrderStructure> secondOrderStructure() const override
    {
        return SecondOrderStructure{coordinates(), forceDependsOnVelocity()};
    }

    /// The same J, dense (n×n: for small systems only).
    bool hasJacobian() const override { return true; }
    void jacobian(double t, const Vector &x, Matrix &J) const override;
};

} // namespace fieldlab
