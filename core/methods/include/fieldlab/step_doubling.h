#pragma once
// The course's adaptive step: do it two ways and compare (METHODS.md §3).

#include "fieldlab/step_controller.h"
#include "fieldlab/stepper.h"
#include "fieldlab/tolerance.h"

#include <memory>

namespace fieldlab {

/// Step doubling around any fixed-step method of order j: Xa = one step of h, Xb = two steps of
/// h/2, err = Xb − Xa, and Xb is kept. h_new = h (0.8 / err)^{1/(j+1)}, change in [0.1, 2].
///
/// A Newton failure or a singular iteration matrix of an implicit inner method is a rejection:
/// the step is halved and retried.
class StepDoubling final : public AdaptiveStepper {
public:
    StepDoubling(std::unique_ptr<Stepper> inner, const Tolerance &tolerance,
                 const StepControllerDef &controller);

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    void startRun(int n) override
    {
        reset(n);
        m_controller.startRun();
    }
    TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) override;

private:
    std::unique_ptr<Stepper> m_inner;
    Tolerance m_tolerance;
    StepController m_controller;
    MethodInfo m_info;
    Vector m_whole, m_half, m_err;
};

} // namespace fieldlab
