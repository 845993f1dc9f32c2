#pragma once
// A compiled field's own steps: a method's arithmetic instantiated with the field's f inline, on a
// state of compile-time size. One indirect call a step instead of one per evaluation, and the
// stages stay in registers (the steppers reach it through System::stepKernel()).

#include <array>
#include <cmath>
#include <cstdint>

namespace fieldlab {

/// Whole steps of the explicit methods on a field compiled into them. The results are bit for
/// bit those of the general steppers (explicit_rk.cpp): the same operations in the same order.
class StepKernel {
public:
    virtual ~StepKernel() = default;

    /// One classical RK4 step from (t, x) to x1, both n doubles (4 evaluations of f).
    virtual void rk4Step(double t, const double *x, double h, double *x1) const = 0;

    /// RK4 steps of h in place on x, step i from t = origin + (first + i)·h for i < count (the
    /// integration loop's grid, StepGrid): rk4Step's steps one after the other, the state kept in
    /// registers between them. Stops before a step whose end is not finite, x left at the last
    /// finite state; returns the steps made (4 evaluations each).
    virtual std::int64_t rk4Steps(double origin, double h, std::int64_t first, std::int64_t count, double *x) const = 0;
};

/// Classical RK4 on N components: k₁ = f(t, x), k₂ = f(t + h/2, x + h/2·k₁), k₃ = f(t + h/2,
/// x + h/2·k₂), k₄ = f(t + h, x + h·k₃), x₁ = (((x + h/6·k₁) + h/3·k₂) + h/3·k₃) + h/6·k₄,
/// component by component in this order (RungeKutta4's Eigen expressions compute the same): all
/// of x₁ but its last term is summed while k₄ is evaluated. eval(i, t) writes
/// stage kᵢ₊₁ = f(t, input) where the input of stage 0 is x and of the others `stage`, which store(s, v)
/// fills with v(j) for j < N before each; store(x1, v) writes the result.
template <int N, class Eval, class Store>
inline void rk4Arithmetic(Eval &&eval, Store &&store, double t, const double *x, double h, double *x1,
                          const double *k1, const double *k2, const double *k3, const double *k4, double *stage)
{
    const double half = 0.5 * h, sixth = h / 6.0, third = h / 3.0;
    eval(0, t);
    store(stage, [&](int i) { return x[i] + half * k1[i]; });
    eval(1, t + half);
    store(stage, [&](int i) { return x[i] + half * k2[i]; });
    eval(2, t + half);
    store(stage, [&](int i) { return x[i] + h * k3[i]; });
    eval(3, t + h);
    store(x1, [&](int i) { return x[i] + sixth * k1[i] + third * k2[i] + third * k3[i] + sixth * k4[i]; });
}

/// The steps of a field f(t, const S &x, S &dxdt) with S = std::array<double, N>: what a compiled
/// preset inherits to offer them (f a generic lambda, equally callable on Vector).
template <int N, class F>
class CompiledSteps : public StepKernel {
public:
    using State = std::array<double, N>;

    explicit CompiledSteps(const F &f) : m_field(f) {}

    void rk4Step(double t, const double *x, double h, double *x1) const override
    {
        State in;
        for (int i = 0; i < N; ++i)
            in[std::size_t(i)] = x[i];
        State out = rk4(t, in, h);
        for (int i = 0; i < N; ++i)
            x1[i] = out[std::size_t(i)];
    }

    std::int64_t rk4Steps(double origin, double h, std::int64_t first, std::int64_t count, double *x) const override
    {
        State state;
        for (int i = 0; i < N; ++i)
            state[std::size_t(i)] = x[i];
        std::int64_t done = 0;
        for (; done < count; ++done) {
            const State next = rk4(origin + double(first + done) * h, state, h);
            bool finite = true;
            for (int i = 0; i < N; ++i)
                finite = finite && std::isfinite(next[std::size_t(i)]);
            if (!finite)
                break;
            state = next;
        }
        for (int i = 0; i < N; ++i)
            x[i] = state[std::size_t(i)];
        return done;
    }

private:
    State rk4(double t, const State &x, double h) const
    {
        State stage{}, k[4]{}, x1{}; // zeros the compiler drops: every entry is written before it is read
        const auto eval = [&](int i, double ti) { m_field(ti, i == 0 ? x : stage, k[i]); };
        const auto store = [](double *out, auto value) {
            for (int i = 0; i < N; ++i)
                out[i] = value(i);
        };
        rk4Arithmetic<N>(eval, store, t, x.data(), h, x1.data(), k[0].data(), k[1].data(), k[2].data(), k[3].data(),
                         stage.data());
        return x1;
    }

    F m_field;
};

} // namespace fieldlab
