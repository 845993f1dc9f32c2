#include "fieldlab/explicit_rk.h"

#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace fieldlab {

namespace {

/// out[i] = value(i) for i < N. A load is forwarded from an earlier store only when that one
/// store covers it: a packet load of two 8-byte stores stalls (45 % of a rotation step's time
/// went to that stall, Eigen's vectorised stage sums reading the k the field had written
/// component by component). So the components are loaded one by one, and stored one by one on
/// n ≤ 2, where a field reads its state component by component, or two at a time as one 16-byte
/// packet on n = 3, 4, where a compiled field may copy a pair as a packet (Arenstorf's
/// (x, y)' = (u, v): 1.24 → 1.82× Boost's time with single stores, 1.28× with pairs).
template <int N, class Value>
inline void storePairs(double *out, Value value)
{
    int i = 0;
#ifdef __SSE2__
    for (; N > 2 && i + 1 < N; i += 2) {
        const double lo = value(i), hi = value(i + 1);
        _mm_storeu_pd(out + i, _mm_set_pd(hi, lo));
    }
#endif
    for (; i < N; ++i)
        out[i] = value(i);
}

/// RK4 on a state of N ≤ 4 components: the same arithmetic as the Eigen expressions of
/// RungeKutta4::step, operation for operation (so bit for bit the same steps), on components
/// loaded one by one and stored by storePairs(). The stage buffers are the stepper's own, sized
/// by reset(): nothing is allocated per step.
template <int N>
StepCode rungeKutta4Small(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector &k1, Vector &k2,
                          Vector &k3, Vector &k4, Vector &stage)
{
    const double half = 0.5 * h, sixth = h / 6.0;
    const double *x0 = x.data();
    double *s = stage.data();
    const double *a = k1.data(), *b = k2.data(), *c = k3.data(), *d = k4.data();
    f.f(t, x, k1);
    storePairs<N>(s, [&](int i) { return x0[i] + half * a[i]; });
    f.f(t + half, stage, k2);
    storePairs<N>(s, [&](int i) { return x0[i] + half * b[i]; });
    f.f(t + half, stage, k3);
    storePairs<N>(s, [&](int i) { return x0[i] + h * c[i]; });
    f.f(t + h, stage, k4);
    x1.resize(N);
    double *out = x1.data();
    storePairs<N>(out, [&](int i) { return x0[i] + sixth * (((a[i] + 2.0 * b[i]) + 2.0 * c[i]) + d[i]); });
    bool finite = true;
    for (int i = 0; i < N; ++i)
        finite = finite && std::isfinite(out[i]);
    return finite ? StepCode::Ok : StepCode::NonFinite;
}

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
    switch (x.size()) {
    case 1: return rungeKutta4Small<1>(f, t, x, h, x1, m_k1, m_k2, m_k3, m_k4, m_stage);
    case 2: return rungeKutta4Small<2>(f, t, x, h, x1, m_k1, m_k2, m_k3, m_k4, m_stage);
    case 3: return rungeKutta4Small<3>(f, t, x, h, x1, m_k1, m_k2, m_k3, m_k4, m_stage);
    case 4: return rungeKutta4Small<4>(f, t, x, h, x1, m_k1, m_k2, m_k3, m_k4, m_stage);
    default: break;
    }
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
