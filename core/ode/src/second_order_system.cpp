#include "fieldlab/second_order_system.h"

#include <vector>

namespace fieldlab {

void SecondOrderSystem::sparseJacobian(double t, const Vector &x, SparseMatrix &J) const
{
    const int m = coordinates();
    SparseMatrix dFdx, dFdv;
    forceJacobians(t, x, dFdx, dFdv);
    const Vector &mass = masses();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(std::size_t(m) + std::size_t(dFdx.nonZeros() + dFdv.nonZeros()));
    for (int i = 0; i < m; ++i)
        if (!isFixed(i))
            entries.emplace_back(i, m + i, 1.0); // x' = v
    // v' = M⁻¹ F: row m + i is row i of the force Jacobians over mᵢ.
    auto add = [&](const SparseMatrix &dF, int column0) {
        for (int k = 0; k < dF.outerSize(); ++k)
            for (SparseMatrix::InnerIterator it(dF, k); it; ++it)
                if (!isFixed(int(it.row())))
                    entries.emplace_back(m + int(it.row()), column0 + int(it.col()), it.value() / mass[it.row()]);
    };
    add(dFdx, 0);
    add(dFdv, m);
    J.resize(2 * m, 2 * m);
    J.setFromTriplets(entries.begin(), entries.end());
    J.makeCompressed();
}

void SecondOrderSystem::jacobian(double t, const Vector &x, Matrix &J) const
{
    SparseMatrix sparse;
    sparseJacobian(t, x, sparse);
    J = Matrix(sparse);
}

} // namespace fieldlab
