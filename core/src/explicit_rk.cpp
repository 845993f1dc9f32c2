#include "fieldlab/explicit_rk.h"

namespace fieldlab {

namespace {

MethodInfo explicitInfo(const char *name, const char *title, int order, int stages, double limit)
{
    MethodInfo info;
    info.name = name;
    info.title = title;
    info.order = order;
    info.stages = stages;
    info.evalsPerStep = stages;
    info.realStabilityLimit = limit;
    return info;
}

} // namespace

const MethodInfo &Euler::info() const
{
    static const MethodInfo info = explicitInfo("euler", "forward Euler", 1, 1, 2.0);
    return info;
}

void Euler::reset(int n) { m_k1.resize(n); }

StepCode Euler::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    f.f(t, x, m_k1);
    x1 = x + h * m_k1;
    return allFinite(x1) ? StepCode::Ok : StepCode::NonFinite;
}

const MethodInfo &Midpoint::info() const
{
    static const MethodInfo info = explicitInfo("midpoint", "explicit midpoint", 2, 2, 2.0);
    return info;
}

void Midpoint::reset(int n)
{
    m_k1.resize(n);
    m_k2.resize(n);
    m_stage.resize(n);
}

StepCode Midpoint::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    f.f(t, x, m_k1);
    m_stage = x + (0.5 * h) * m_k1;
    f.f(t + 0.5 * h, m_stage, m_k2);
    x1 = x + h * m_k2;
    return allFinite(x1) ? StepCode::Ok : StepCode::NonFinite;
}

const MethodInfo &Trapezoid::info() const
{
    static const MethodInfo info = explicitInfo("trapezoid", "explicit trapezoid (Heun)", 2, 2, 2.0);
    return info;
}

void Trapezoid::reset(int n)
{
    m_k1.resize(n);
    m_k2.resize(n);
    m_stage.resize(n);
}

StepCode Trapezoid::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    f.f(t, x, m_k1);
    m_stage = x + h * m_k1;
    f.f(t + h, m_stage, m_k2);
    x1 = x + (0.5 * h) * (m_k1 + m_k2);
    return allFinite(x1) ? StepCode::Ok : StepCode::NonFinite;
}

const MethodInfo &RungeKutta4::info() const
{
    // Real-axis limit of R(z) = 1 + z + z²/2 + z³/6 + z⁴/24: |R(−2.7853)| = 1.
    static const MethodInfo info = explicitInfo("rk4", "classical Runge–Kutta", 4, 4, 2.785293563405282);
    return info;
}

void RungeKutta4::reset(int n)
{
    m_k1.resize(n);
    m_k2.resize(n);
    m_k3.resize(n);
    m_k4.resize(n);
    m_stage.resize(n);
}

StepCode RungeKutta4::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    const double half = 0.5 * h;
    f.f(t, x, m_k1);
    m_stage = x + half * m_k1;
    f.f(t + half, m_stage, m_k2);
    m_stage = x + half * m_k2;
    f.f(t + half, m_stage, m_k3);
    m_stage = x + h * m_k3;
    f.f(t + h, m_stage, m_k4);
    x1 = x + (h / 6.0) * (m_k1 + 2.0 * m_k2 + 2.0 * m_k3 + m_k4);
    return allFinite(x1) ? StepCode::Ok : StepCode::NonFinite;
}

} // namespace fieldlab
