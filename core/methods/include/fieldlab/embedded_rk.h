#pragma once
// Embedded Runge–Kutta pairs: the error estimate comes for free from shared stages (METHODS.md §3).

#include "fieldlab/butcher_tableau.h"
#include "fieldlab/step_controller.h"
#include "fieldlab/stepper.h"
#include "fieldlab/tolerance.h"

#include <memory>

namespace fieldlab {

/// Bogacki–Shampine 3(2): order 3 with an order-2 estimate; FSAL, 3 new evaluations per step.
class BogackiShampine32 final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static).
    explicit BogackiShampine32(const MethodInfo &info) : m_info(info) {}
    /// The coefficients step() is written with (A, the advancing weights b, c).
    static ButcherTableau tableau();

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override;
    bool hasDenseOutput() const override { return true; }
    /// Cubic Hermite from the FSAL end derivatives: O(h³), the method's own order.
    void denseOutput(double theta, Vector &out) const override;

private:
    const MethodInfo &m_info;
    Vector m_k1, m_k2, m_k3, m_k4, m_stage;
    Vector m_x0, m_x1;
    double m_h = 0, m_tStep = 0;
    double m_tFsal = 0;     // m_k1 = f at (m_tFsal, the state the next step starts from)
    bool m_haveFsal = false;
};

/// Dormand–Prince 5(4) as in Hairer's DOPRI5: order 5, order-4 estimate, FSAL (6 new evaluations
/// per accepted step), and its order-4 continuous extension for dense output.
class DormandPrince54 final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static).
    explicit DormandPrince54(const MethodInfo &info) : m_info(info) {}
    /// The coefficients step() is written with (A, the advancing weights b, c).
    static ButcherTableau tableau();

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override;
    bool hasDenseOutput() const override { return true; }
    void denseOutput(double theta, Vector &out) const override;

private:
    const MethodInfo &m_info;
    Vector m_k1, m_k2, m_k3, m_k4, m_k5, m_k6, m_k7, m_stage;
    Vector m_x0, m_x1;
    // Coefficients of the continuous extension of the last accepted step.
    Vector m_r1, m_r2, m_r3, m_r4, m_r5;
    double m_h = 0, m_tStep = 0;
    double m_tFsal = 0;     // m_k1 = f at (m_tFsal, the state the next step starts from)
    bool m_haveFsal = false;
};

/// An embedded pair driven by a StepController: one attempt, accepted or rejected.
class EmbeddedAdaptive final : public AdaptiveStepper {
public:
    EmbeddedAdaptive(std::unique_ptr<Stepper> pair, const Tolerance &tolerance,
                     const StepControllerDef &controller);

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    void startRun(int n) override
    {
        reset(n);
        m_controller.startRun();
    }
    TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) override;
    void seedDerivative(double t, const Vector &x, const Vector &fx) override { m_pair->seedDerivative(t, x, fx); }
    bool hasDenseOutput() const override { return m_pair->hasDenseOutput(); }
    void denseOutput(double theta, Vector &out) const override { m_pair->denseOutput(theta, out); }

private:
    std::unique_ptr<Stepper> m_pair;
    Tolerance m_tolerance;
    StepController m_controller;
    MethodInfo m_info;
    Vector m_err;
};

} // namespace fieldlab
