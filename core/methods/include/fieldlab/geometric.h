#pragma once
// The geometric methods of second-order systems X = (x, v), x' = v, v' = a(x, v, t) (METHODS.md §10):
// symplectic Euler and Störmer–Verlet in its velocity form, the game and cloth engines' workhorses.

#include "fieldlab/stepper.h"
#include "fieldlab/system.h"

namespace fieldlab {

/// Symplectic (semi-implicit) Euler: v₁ = v₀ + h a(x₀, v₀, t₀), x₁ = x₀ + h v₁. Order 1, one
/// evaluation of f a step; symplectic when a depends on x only (it then keeps a modified energy:
/// its energy error oscillates, bounded, instead of drifting).
class SymplecticEuler final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static).
    SymplecticEuler(const MethodInfo &info, const SecondOrderStructure &structure)
        : m_info(info), m_m(structure.coordinates)
    {
    }

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override { m_d.resize(n); }
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    const MethodInfo &m_info;
    int m_m;
    Vector m_d;
};

/// Velocity Verlet: v½ = v₀ + (h/2) a(x₀, t₀); x₁ = x₀ + h v½; v₁ = v½ + (h/2) a(x₁, t₁). Order 2,
/// symplectic and time-reversible when a depends on x only, and then one new evaluation a step:
/// a(x₁, t₁) is the next step's a(x₀, t₀) (FSAL).
///
/// When a depends on v (drag, a damped spring) the last half step is implicit in v₁; it is solved
/// by one fixed-point iteration — v* = v½ + (h/2) a(x₁, v½), v₁ = v½ + (h/2) a(x₁, v*) — which keeps
/// order 2 at two evaluations a step (a(x₁, v*) is reused as the next step's first, off by O(h³)).
/// The method is then neither symplectic nor reversible.
class VelocityVerlet final : public Stepper {
public:
    VelocityVerlet(const MethodInfo &info, const SecondOrderStructure &structure)
        : m_info(info), m_m(structure.coordinates), m_velocityDependent(structure.velocityDependent)
    {
    }

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;

private:
    const MethodInfo &m_info;
    int m_m;
    bool m_velocityDependent;
    bool m_haveStart = false; // m_dStart is f at the state the next step starts from
    Vector m_dStart, m_dEnd, m_stage, m_end;
};

} // namespace fieldlab
