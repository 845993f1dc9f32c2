#include "fieldlab/newton.h"

#include <cmath>
#include <limits>

namespace fieldlab {

const char *newtonModeName(NewtonMode mode)
{
    return mode == NewtonMode::Full ? "full" : "linearized";
}

bool parseNewtonMode(std::string_view text, NewtonMode &mode)
{
    if (text == "full") {
        mode = NewtonMode::Full;
        return true;
    }
    if (text == "linearized" || text == "linearised") {
        mode = NewtonMode::Linearized;
        return true;
    }
    return false;
}

bool IterationMatrix::factor(const Matrix &J, double gamma)
{
    m_m = -gamma * J;
    m_m.diagonal().array() += 1.0;
    m_gamma = gamma;
    m_valid = false;
    if (!m_m.allFinite())
        return false;
    m_small = m_allowSmall && m_m.rows() <= kSmallLuMaxDimension;
    if (m_small) {
        if (!factorSmallLu(m_m, m_pivots) || !pivotsRegular(m_m.diagonal()))
            return false;
        m_inverseDiagonal = m_m.diagonal().cwiseInverse();
    } else {
        m_lu.compute(m_m);
        if (!pivotsRegular(m_lu.matrixLU().diagonal()))
            return false;
    }
    m_valid = true;
    return true;
}

} // namespace fieldlab
