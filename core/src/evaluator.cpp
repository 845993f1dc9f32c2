#include "fieldlab/evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

Evaluator::Evaluator(const System &system, RunStats &stats)
    : m_system(system), m_stats(stats), m_n(system.dimension())
{
}

void Evaluator::jacobian(double t, const Vector &x, Matrix &J, const Vector *fx)
{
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
        double delta = differenceIncrement(xj);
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
