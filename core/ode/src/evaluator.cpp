#include "fieldlab/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace fieldlab {

std::string denseMatrixSize(int n)
{
    const double bytes = double(n) * double(n) * double(sizeof(double));
    char size[32];
    if (bytes >= 1e9)
        std::snprintf(size, sizeof size, "%.3g GB", bytes / 1e9);
    else if (bytes >= 1e6)
        std::snprintf(size, sizeof size, "%.3g MB", bytes / 1e6);
    else
        std::snprintf(size, sizeof size, "%.3g kB", bytes / 1e3);
    return size;
}

std::optional<std::string> denseJacobianProblem(int n)
{
    if (n <= kMaxDenseDimension)
        return std::nullopt;
    const std::string count = std::to_string(n);
    return "the field has " + count + " state components: a dense " + count + " × " + count +
           " Jacobian would take " + denseMatrixSize(n) + " (at most " + std::to_string(kMaxDenseDimension) +
           " components without a sparse Jacobian)";
}

double differenceFloor(const Tolerance &tolerance)
{
    if (tolerance.mode != ToleranceMode::Mixed || !(tolerance.rtol > 0) || !(tolerance.atol > 0))
        return 0;
    const double floor = tolerance.atol / tolerance.rtol;
    return std::isfinite(floor) && floor >= 1e-150 ? floor : 0.0;
}

Evaluator::Evaluator(const System &system, RunStats &stats)
    : m_system(system), m_stats(stats), m_n(system.dimension()), m_kernel(system.stepKernel())
{
}

void Evaluator::jacobian(double t, const Vector &x, Matrix &J, const Vector *fx)
{
    if (auto problem = denseJacobianProblem(m_n))
        throw std::length_error(*problem);
    ++m_stats.jacobianEvals;
    J.resize(m_n, m_n);
    if (m_system.hasJacobian()) {
        m_system.jacobian(t, x, J);
        return;
    }
    m_fPerturbed.resize(m_n);
    if (fx == nullptr) {
        m_fBase.resize(m_n);
        f(t, x, m_fBase);
        fx = &m_fBase;
    }
    m_xPerturbed = x;
    for (int j = 0; j < m_n; ++j) {
        const double xj = x[j];
        double delta = differenceIncrement(xj, m_differenceFloor);
        // Make the increment exactly representable so that (x + δ) − x == δ.
        const double shifted = xj + delta;
        delta = shifted - xj;
        m_xPerturbed[j] = shifted;
        f(t, m_xPerturbed, m_fPerturbed);
        J.col(j) = (m_fPerturbed - *fx) / delta;
        m_xPerturbed[j] = xj;
    }
}

} // namespace fieldlab
