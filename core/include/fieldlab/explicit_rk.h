#pragma once
// The course's explicit fixed-step methods (METHODS.md §2).

#include "fieldlab/stepper.h"

namespace fieldlab {

/// Forward Euler: X1 = X0 + h f(X0, t0). Order 1, 1 evaluation; stable for hλ ∈ [−2, 0] on decay.
class Euler final : public Stepper {
public:
    const MethodInfo &info() const override;
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    Vector m_k1;
};

/// Explicit midpoint: fm = f(X0 + h/2 f0, t0 + h/2); X1 = X0 + h fm. Order 2, 2 evaluations.
class Midpoint final : public Stepper {
public:
    const MethodInfo &info() const override;
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    Vector m_k1, m_k2, m_stage;
};

/// Explicit trapezoid (Heun, improved Euler): f1 = f(X0 + h f0, t1); X1 = X0 + h/2 (f0 + f1).
class Trapezoid final : public Stepper {
public:
    const MethodInfo &info() const override;
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    Vector m_k1, m_k2, m_stage;
};

/// Classical Runge–Kutta: X1 = X0 + h/6 (k1 + 2k2 + 2k3 + k4). Order 4, 4 evaluations;
/// stable on the negative real axis down to hλ ≈ −2.785.
class RungeKutta4 final : public Stepper {
public:
    const MethodInfo &info() const override;
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    Vector m_k1, m_k2, m_k3, m_k4, m_stage;
};

/// Whether every component of v is finite.
inline bool allFinite(const Vector &v) { return v.allFinite(); }

} // namespace fieldlab
