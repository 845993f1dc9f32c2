#include "fieldlab/geometric.h"

namespace fieldlab {

StepCode SymplecticEuler::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    const int m = m_m;
    f.f(t, x, m_d);
    x1.resize(x.size());
    // The velocity first, then the position with the new velocity: what makes it symplectic.
    x1.tail(m) = x.tail(m) + h * m_d.tail(m);
    x1.head(m) = x.head(m) + h * x1.tail(m);
    return x1.allFinite() ? StepCode::Ok : StepCode::NonFinite;
}

void VelocityVerlet::reset(int n)
{
    m_dStart.resize(n);
    m_dEnd.resize(n);
    m_stage.resize(n);
    m_end.resize(n);
    m_haveStart = false;
}

StepCode VelocityVerlet::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    const int m = m_m;
    // The cached a(x₁) is the start's only if this step starts where the last kept one ended.
    if (!m_haveStart || x != m_end)
        f.f(t, x, m_dStart);
    m_haveStart = false;
    x1.resize(x.size());
    x1.tail(m) = x.tail(m) + (0.5 * h) * m_dStart.tail(m); // v½
    x1.head(m) = x.head(m) + h * x1.tail(m);
    f.f(t + h, x1, m_dEnd); // a(x₁, v½)
    if (m_velocityDependent) {
        m_stage = x1;
        m_stage.tail(m) += (0.5 * h) * m_dEnd.tail(m); // v*
        f.f(t + h, m_stage, m_dEnd);                   // a(x₁, v*)
    }
    x1.tail(m) += (0.5 * h) * m_dEnd.tail(m);
    if (!x1.allFinite())
        return StepCode::NonFinite;
    m_end = x1;
    return StepCode::Ok;
}

void VelocityVerlet::accept()
{
    m_dStart.swap(m_dEnd);
    m_haveStart = true;
}

} // namespace fieldlab
