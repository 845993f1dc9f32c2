#include "fieldlab/explicit_rk.h"
#include "fieldlab/step_kernel.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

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

/// Whether v's N components are finite, loaded one by one (N = 0: any n, by Eigen).
template <int N>
bool finiteN(const Vector &v)
{
    if constexpr (N == 0) {
        return allFinite(v);
    } else {
        const double *p = v.data();
        bool finite = true;
        for (int i = 0; i < N; ++i)
            finite = finite && std::isfinite(p[i]);
        return finite;
    }
}

/// RK4 on a state of N ≤ 4 components: rk4Arithmetic (step_kernel.h), the same arithmetic as the
/// Eigen expressions of RungeKutta4::step, operation for operation (so bit for bit the same
/// steps), on components loaded one by one and stored by storePairs(). The stage buffers are the
/// stepper's own, sized by reset(): nothing is allocated per step.
template <int N>
StepCode rungeKutta4Small(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector &k1, Vector &k2,
                          Vector &k3, Vector &k4, Vector &stage)
{
    x1.resize(N);
    Vector *const k[] = {&k1, &k2, &k3, &k4};
    const auto eval = [&](int i, double ti) { f.f(ti, i == 0 ? x : stage, *k[i]); };
    const auto store = [](double *out, auto value) { storePairs<N>(out, value); };
    rk4Arithmetic<N>(eval, store, t, x.data(), h, x1.data(), k1.data(), k2.data(), k3.data(), k4.data(),
                     stage.data());
    return finiteN<N>(x1) ? StepCode::Ok : StepCode::NonFinite;
}

/// body(std::integral_constant<int, N>{}) with N = n for the small states n ≤ 4, N = 0 (any n) beyond.
template <class Body>
decltype(auto) bySize(Eigen::Index n, Body &&body)
{
    switch (n) {
    case 1: return body(std::integral_constant<int, 1>{});
    case 2: return body(std::integral_constant<int, 2>{});
    case 3: return body(std::integral_constant<int, 3>{});
    case 4: return body(std::integral_constant<int, 4>{});
    default: return body(std::integral_constant<int, 0>{});
    }
}

/// The non-zero terms among the first `count` weights.
template <class Combination, class Weight>
Combination nonZeroTerms(Weight weight, int count)
{
    Combination c;
    for (int j = 0; j < count; ++j)
        if (weight(j) != 0) {
            c.stage.push_back(j);
            c.weight.push_back(weight(j));
        }
    return c;
}

} // namespace

RungeKuttaRows RungeKuttaRows::of(const ButcherTableau &tableau)
{
    RungeKuttaRows prepared;
    const int s = tableau.stages();
    for (int i = 1; i < s; ++i)
        prepared.rows.push_back(nonZeroTerms<RungeKuttaCombination>([&](int j) { return tableau.a(i, j); }, i));
    prepared.rows.push_back(nonZeroTerms<RungeKuttaCombination>([&](int j) { return tableau.b[j]; }, s));
    return prepared;
}

int RungeKuttaRows::add(const Vector &w, int stages)
{
    const int count = std::min(int(w.size()), stages);
    rows.push_back(nonZeroTerms<RungeKuttaCombination>([&](int j) { return w[j]; }, count));
    return int(rows.size()) - 1;
}

ExplicitRungeKutta::ExplicitRungeKutta(const MethodInfo &info, const ButcherTableau &tableau, const RungeKuttaRows &rows)
    : m_info(info), m_tableau(tableau), m_rows(rows.rows)
{
}

void ExplicitRungeKutta::reset(int n)
{
    m_k.resize(std::size_t(m_tableau.stages())); // here, not built: RungeKutta4 has stages of its own
    for (Vector &k : m_k)
        k.resize(n);
    m_stage.resize(n);
}

template <int N>
void ExplicitRungeKutta::combineN(const Vector *x, double h, const Combination &terms, Vector &out)
{
    if constexpr (N > 0) {
        out.resize(N);
        if (x != nullptr)
            combineSmall<N, true>(x->data(), h, terms, out.data());
        else
            combineSmall<N, false>(nullptr, h, terms, out.data());
    } else {
        const std::size_t count = terms.stage.size();
        const auto k = [&](std::size_t m) -> const Vector & { return m_k[std::size_t(terms.stage[m])]; };
        if (count == 0) {
            if (x != nullptr)
                out = *x;
            else
                out.setZero(m_stage.size());
        } else {
            // combineTerms' order (step_kernel.h): ((x + (h·w₀)·k₀) + (h·w₁)·k₁) + …
            if (x != nullptr)
                out.noalias() = *x + (h * terms.weight[0]) * k(0);
            else
                out.noalias() = (h * terms.weight[0]) * k(0);
            for (std::size_t m = 1; m < count; ++m)
                out.noalias() += (h * terms.weight[m]) * k(m);
        }
    }
}

template <int N, bool WithX>
void ExplicitRungeKutta::combineSmall(const double *x, double h, const Combination &terms, double *out) const
{
    const double *w = terms.weight.data();
    combineTerms<N, WithX>(
        x, h, int(terms.stage.size()), [&](int m) { return w[m]; },
        [&](int m) { return m_k[std::size_t(terms.stage[std::size_t(m)])].data(); }, out,
        [](double *to, auto value) { storePairs<N>(to, value); });
}

template <int N>
void ExplicitRungeKutta::stagesN(Evaluator &f, double t, const Vector &x, double h, int first, int last)
{
    for (int i = first; i < last; ++i) {
        combineN<N>(&x, h, m_rows[std::size_t(i - 1)], m_stage);
        f.f(t + m_tableau.c[i] * h, m_stage, m_k[std::size_t(i)]);
    }
}

template <int N>
StepCode ExplicitRungeKutta::stepN(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    const int s = m_tableau.stages();
    f.f(t, x, m_k[0]);
    stagesN<N>(f, t, x, h, 1, s);
    combineN<N>(&x, h, m_rows[std::size_t(s - 1)], x1);
    return finiteN<N>(x1) ? StepCode::Ok : StepCode::NonFinite;
}

StepCode ExplicitRungeKutta::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    return bySize(x.size(), [&](auto n) { return stepN<decltype(n)::value>(f, t, x, h, x1); });
}

void ExplicitRungeKutta::evaluateStages(Evaluator &f, double t, const Vector &x, double h, int last, int first)
{
    bySize(x.size(), [&](auto n) { stagesN<decltype(n)::value>(f, t, x, h, first, last); });
}

void ExplicitRungeKutta::combine(const Vector *x, double h, int index, Vector &out)
{
    const Combination &terms = m_rows[std::size_t(index)];
    bySize(m_stage.size(), [&](auto n) { combineN<decltype(n)::value>(x, h, terms, out); });
}

void ExplicitRungeKutta::copyState(const Vector &from, Vector &to) const
{
    bySize(from.size(), [&](auto n) {
        constexpr int N = decltype(n)::value;
        if constexpr (N == 0) {
            to = from;
        } else {
            to.resize(N);
            const double *p = from.data();
            storePairs<N>(to.data(), [&](int i) { return p[i]; });
        }
    });
}

bool ExplicitRungeKutta::finiteState(const Vector &v) const
{
    return bySize(v.size(), [&](auto n) { return finiteN<decltype(n)::value>(v); });
}

void RungeKutta4::reset(int) {}

void RungeKutta4::sizeStages(Eigen::Index n)
{
    if (m_k1.size() == n)
        return;
    for (Vector *v : {&m_k1, &m_k2, &m_k3, &m_k4, &m_stage})
        v->resize(n);
}

std::int64_t RungeKutta4::gridSteps(Evaluator &f, double origin, double h, std::int64_t first, std::int64_t count,
                                    Vector &x)
{
    const StepKernel *kernel = f.kernel();
    if (kernel == nullptr)
        return 0;
    const std::int64_t done = kernel->rk4Steps(origin, h, first, count, x.data());
    f.countEvaluations(4 * done);
    return done;
}

StepCode RungeKutta4::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *)
{
    if (const StepKernel *kernel = f.kernel()) {
        x1.resize(x.size());
        kernel->rk4Step(t, x.data(), h, x1.data());
        f.countEvaluations(4);
        return finiteState(x1) ? StepCode::Ok : StepCode::NonFinite;
    }
    sizeStages(x.size());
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
    const double sixth = h / 6.0, third = h / 3.0;
    x1 = x + sixth * m_k1 + third * m_k2 + third * m_k3 + sixth * m_k4;
    return allFinite(x1) ? StepCode::Ok : StepCode::NonFinite;
}

} // namespace fieldlab
