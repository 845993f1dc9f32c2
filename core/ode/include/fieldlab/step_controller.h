#pragma once
// Step-size selection from an error estimate (METHODS.md §3).

#include <limits>

namespace fieldlab {

/// Settings of the step-size controller. h_new = h · clamp(safety · (1/err)^α · err_prev^β, min, max).
struct StepControllerDef {
    double safety = 0.8;     ///< the course's 0.8 (Hairer uses 0.9)
    double minFactor = 0.1;  ///< h_new ≥ 0.1 h_old
    double maxFactor = 2.0;  ///< h_new ≤ 2 h_old
    double beta = 0.0;       ///< PI memory exponent (0: plain controller; DOPRI5 uses 0.04)
    /// α = α₀ − betaWeight·β: Hairer's DOPRI5 takes 0.75, his DOP853 0.2.
    double betaWeight = 0.75;
    /// α₀, the exponent of 1/err; 0: 1/(j+1) from the estimate's order j. DOP853's combined
    /// estimate ‖e₅‖²/√(‖e₅‖² + 0.01‖e₃‖²) is O(h⁸): Hairer takes 1/8.
    double exponent = 0.0;
    double hmin = 1e-12;     ///< |h| never below this; a rejection at hmin is a step-size underflow
    double hmax = std::numeric_limits<double>::infinity();  ///< |h| never above this
};

/// The course's controller: exponent 1/(j+1), safety 0.8, change in [0.1, 2], limits [hmin, hmax].
StepControllerDef defaultStepControllerDef();

/// Decides acceptance and the next step size from a scaled error norm.
///
/// The PI memory (the previous accepted error) survives restarts within a run (an event's reset)
/// on purpose: resetting it on every restart made OrdinaryDiffEq's h oscillate with period two
/// (METHODS.md §9, #4371). A new run starts as a freshly built controller does (startRun).
class StepController {
public:
    /// errorOrder j: the estimate is O(h^{j+1}), so α = 1/(j+1) unless def.exponent says otherwise
    /// (minus betaWeight·β for PI control).
    StepController(const StepControllerDef &def, int errorOrder);

    struct Decision {
        bool accepted;
        double hNext;  ///< signed like h
        bool underflow;///< rejected with |h| already at hmin: the method cannot meet the tolerance
    };

    Decision decide(double errorNorm, double h);

    /// A new run: no memory of the errors of the last one (as just constructed).
    void startRun()
    {
        m_previousError = kNoPreviousError;
        m_lastRejected = false;
    }

    const StepControllerDef &def() const { return m_def; }

    /// |h| limited to [hmin, hmax], sign kept.
    double limit(double h) const;

private:
    StepControllerDef m_def;
    double m_alpha;
    static constexpr double kNoPreviousError = 1e-4;
    double m_previousError = kNoPreviousError;
    bool m_lastRejected = false;
};

} // namespace fieldlab
