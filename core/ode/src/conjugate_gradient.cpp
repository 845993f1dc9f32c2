#include "fieldlab/conjugate_gradient.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

void JacobiConjugateGradient::compute(const SparseMatrix &S)
{
    m_S = &S;
    m_preconditioner.compute(S);
    const Eigen::Index m = S.rows();
    for (Vector *v : {&m_residual, &m_direction, &m_preconditioned, &m_product})
        v->resize(m);
}

bool JacobiConjugateGradient::solve(const Vector &b, Vector &x)
{
    // Eigen's internal::conjugate_gradient (3.4) with x₀ = 0, expression for expression, so that
    // the iterates round as its do; S's product row by row (S is symmetric: Sᵀ's columns are its
    // rows), as Eigen's ConjugateGradient hands it a full symmetric matrix.
    const auto S = m_S->transpose();
    x.setZero(m_S->cols());
    m_iterations = 0;
    const double rhsNorm2 = b.squaredNorm();
    if (rhsNorm2 == 0) {
        m_error = 0;
        return true;
    }
    if (!b.allFinite()) {
        m_error = std::numeric_limits<double>::quiet_NaN();
        return false; // where Eigen's would run to its cap on NaN
    }
    const double threshold = std::max(m_tolerance * m_tolerance * rhsNorm2, std::numeric_limits<double>::min());
    m_residual = b; // b − S·0
    double residualNorm2 = rhsNorm2;
    if (residualNorm2 < threshold) {
        m_error = std::sqrt(residualNorm2 / rhsNorm2);
        return m_error <= m_tolerance; // false for a b below √DBL_MIN, whose threshold is DBL_MIN
    }
    m_direction = m_preconditioner.solve(m_residual);
    double absNew = m_residual.dot(m_direction);
    int i = 0;
    while (i < m_maxIterations) {
        m_product.noalias() = S * m_direction;
        const double alpha = absNew / m_direction.dot(m_product);
        x += alpha * m_direction;
        m_residual -= alpha * m_product;
        residualNorm2 = m_residual.squaredNorm();
        if (residualNorm2 < threshold)
            break;
        if (std::isnan(residualNorm2))
            break; // S is not finite: every later iterate is NaN too
        m_preconditioned = m_preconditioner.solve(m_residual);
        const double absOld = absNew;
        absNew = m_residual.dot(m_preconditioned);
        const double beta = absNew / absOld;
        m_direction = m_preconditioned + beta * m_direction;
        ++i;
    }
    m_iterations = i;
    m_error = std::sqrt(residualNorm2 / rhsNorm2);
    return m_error <= m_tolerance;
}

} // namespace fieldlab
