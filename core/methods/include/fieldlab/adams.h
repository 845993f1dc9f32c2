#pragma once
// The fixed-step Adams methods of order 4 (METHODS.md §10): Adams–Bashforth 4 and its PECE
// predictor–corrector with the 3-step Adams–Moulton corrector.

#include "fieldlab/stepper.h"

#include <array>

namespace fieldlab {

/// AB4: x₊ = x + h/24 (55fₙ − 59fₙ₋₁ + 37fₙ₋₂ − 9fₙ₋₃), one evaluation a step. With the corrector
/// (ABM4 PECE): that is the prediction x*, f* = f(x*, t₊), then x₊ = x + h/24 (9f* + 19fₙ − 5fₙ₋₁ + fₙ₋₂),
/// two evaluations a step (f₊ is the next step's fₙ).
///
/// No self-start: the three derivatives before fₙ come from RK4 steps of the same h (4
/// evaluations each, counted in RunStats::starterSteps). The history holds only for equal steps
/// from the state the last kept step ended at, so it restarts — three RK4 steps again — after a
/// reset() (an event's jump), on a step of another size (a step clamped to a frame or to t1,
/// and the one after it) and from any other state.
class AdamsFourth final : public Stepper {
public:
    /// info outlives the stepper (the registry's entries are static); corrector: ABM4 PECE.
    AdamsFourth(const MethodInfo &info, bool corrector) : m_info(info), m_corrector(corrector) {}

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;
    void accept() override;

private:
    void rk4(Evaluator &f, double t, const Vector &x, double h, Vector &x1);

    const MethodInfo &m_info;
    bool m_corrector;
    std::array<Vector, 3> m_past; // fₙ₋₁, fₙ₋₂, fₙ₋₃ of the next step
    int m_count = 0;              // how many of m_past hold
    double m_h = 0;               // the step of the history
    double m_hStep = 0;           // the step of the last step()
    Vector m_fn, m_end, m_stage, m_k2, m_k3, m_k4;
};

} // namespace fieldlab
