#include "fieldlab/adams.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

void AdamsFourth::reset(int n)
{
    for (Vector &p : m_past)
        p.resize(n);
    m_fn.resize(n);
    m_end.resize(n);
    m_stage.resize(n);
    m_k2.resize(n);
    m_k3.resize(n);
    m_k4.resize(n);
    m_count = 0;
}

void AdamsFourth::rk4(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    // k₁ = fₙ, already evaluated.
    m_stage = x + (0.5 * h) * m_fn;
    f.f(t + 0.5 * h, m_stage, m_k2);
    m_stage = x + (0.5 * h) * m_k2;
    f.f(t + 0.5 * h, m_stage, m_k3);
    m_stage = x + h * m_k3;
    f.f(t + h, m_stage, m_k4);
    x1 = x + (h / 6) * (m_fn + 2 * (m_k2 + m_k3) + m_k4);
}

StepCode AdamsFourth::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    // The same step up to the rounding of the grid's times (t0 + k h − t), from where the last ended.
    const bool sameStep = std::abs(h - m_h) <= 1e-9 * std::abs(m_h);
    if (m_count > 0 && !(sameStep && x == m_end))
        m_count = 0;
    if (m_count == 0)
        m_h = h;
    m_hStep = h;
    f.f(t, x, m_fn);
    if (!m_fn.allFinite())
        return StepCode::NonFinite;
    if (m_count < 3) {
        ++f.stats().starterSteps;
        rk4(f, t, x, h, x1);
    } else {
        const Vector &f1 = m_past[0], &f2 = m_past[1], &f3 = m_past[2];
        x1 = x + (h / 24) * (55 * m_fn - 59 * f1 + 37 * f2 - 9 * f3);
        if (m_corrector) {
            f.f(t + h, x1, m_k2); // f*
            x1 = x + (h / 24) * (9 * m_k2 + 19 * m_fn - 5 * f1 + f2);
        }
    }
    if (!x1.allFinite())
        return StepCode::NonFinite;
    m_end = x1;
    return StepCode::Ok;
}

void AdamsFourth::accept()
{
    // fₙ becomes the next step's fₙ₋₁; the oldest derivative leaves.
    m_past[2].swap(m_past[1]);
    m_past[1].swap(m_past[0]);
    m_past[0].swap(m_fn);
    m_count = std::min(m_count + 1, 3);
    // A starter step of another size (the clamped one) leaves a history of that size only.
    m_h = m_hStep;
}

} // namespace fieldlab
