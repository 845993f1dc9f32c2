#pragma once
// Step-size selection from an error estimate (METHODS.md §3).

#include <algorithm>
#include <cmath>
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
    /// Gustafsson's predictive control of an accepted step after the first (Hairer's RODAS and
    /// RADAU5): the factor is at most clamp(safety·(h/h_acc)·(err_acc/err²)^α), h_acc and err_acc
    /// those of the previous accepted step (err_acc at least 1e-2). It foresees a growing error
    /// where the plain rule sees only the last one: fewer rejections on stiff transients.
    bool predictive = false;
    double hmin = 1e-12;     ///< |h| never below this; a rejection at hmin is a step-size underflow
    double hmax = std::numeric_limits<double>::infinity();  ///< |h| never above this
};

/// The course's controller: exponent 1/(j+1), safety 0.8, change in [0.1, 2], limits [hmin, hmax].
StepControllerDef defaultStepControllerDef();

/// What a controller decides of an attempt.
struct StepDecision {
    bool accepted;
    double hNext;   ///< signed like h
    bool underflow; ///< rejected with |h| already at hmin: the method cannot meet the tolerance
};

/// What a controller remembers between attempts: the logarithm of Hairer's FACOLD (the last
/// accepted error, at least 1e-4; only PI control reads it), whether the last attempt was rejected,
/// and for the predictive control the last accepted |h| and error (at least 1e-2; |h| 0 before
/// the first acceptance).
struct StepControllerMemory {
    static constexpr double kLogNoPreviousError = -9.210340371976182; ///< ln 1e-4, FACOLD's floor
    static constexpr double kLeastPredictiveError = 1e-2;
    double previousLogError = kLogNoPreviousError;
    bool lastRejected = false;
    double acceptedH = 0, acceptedError = kLeastPredictiveError;
};

/// |h| limited to [def.hmin, def.hmax], sign kept.
inline double limitStep(const StepControllerDef &def, double h)
{
    const double magnitude = std::clamp(std::abs(h), def.hmin, def.hmax);
    return h < 0 ? -magnitude : magnitude;
}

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

    using Decision = StepDecision;

    /// The decision on an attempt of h with scaled error errorNorm: Hairer's DOPRI5 rule
    /// h·clamp(safety·err^(−α)·FACOLD^β, minFactor, maxFactor), no growth right after a rejection,
    /// and a rejection shrinking by clamp(safety·err^(−α), minFactor, 1) (minFactor for a NaN or
    /// infinite error); the predictive control (def.predictive) may lower an accepted step's
    /// factor. An accepted PI step takes one log and one exp, a predictive one two powers, any
    /// other one (see power). Inline: a field's compiled adaptive steps (step_kernel.h) call it
    /// too, so that their steps are the same bit for bit.
    Decision decide(double errorNorm, double h)
    {
        const StepControllerDef &def = m_def;
        const double absH = std::abs(h);
        if (!std::isfinite(errorNorm)) {
            // A NaN or infinite estimate is never a good step: shrink as hard as allowed.
            m_memory.lastRejected = true;
            return {false, limitStep(def, h * def.minFactor), absH <= def.hmin};
        }
        if (errorNorm <= 1.0) {
            double factor;
            double logError = StepControllerMemory::kLogNoPreviousError; // ln err once computed (PI control)
            if (errorNorm == 0.0) {
                factor = def.maxFactor;
            } else {
                if (def.beta > 0) {
                    // err^(−α)·FACOLD^β as exp(β ln FACOLD − α ln err), FACOLD's logarithm kept from
                    // its step: one log and one exp an accepted step instead of two pow.
                    logError = std::log(errorNorm);
                    factor = def.safety * std::exp(def.beta * m_memory.previousLogError - m_alpha * logError);
                } else {
                    factor = def.safety * power(errorNorm, -1);
                }
                factor = std::clamp(factor, def.minFactor, def.maxFactor);
                if (def.predictive && m_memory.acceptedH > 0) {
                    const double predicted = def.safety * (absH / m_memory.acceptedH) *
                                             power(m_memory.acceptedError / (errorNorm * errorNorm), 1);
                    factor = std::min(factor, std::clamp(predicted, def.minFactor, def.maxFactor));
                }
            }
            if (def.predictive) {
                m_memory.acceptedH = absH;
                m_memory.acceptedError = std::max(errorNorm, StepControllerMemory::kLeastPredictiveError);
            }
            // After a rejection, do not grow straight back into the failure (Hairer's rule).
            if (m_memory.lastRejected)
                factor = std::min(factor, 1.0);
            m_memory.previousLogError = std::max(logError, StepControllerMemory::kLogNoPreviousError);
            m_memory.lastRejected = false;
            return {true, limitStep(def, h * factor), false};
        }
        const double factor = std::clamp(def.safety * power(errorNorm, -1), def.minFactor, 1.0);
        m_memory.lastRejected = true;
        return {false, limitStep(def, h * factor), absH <= def.hmin};
    }

    /// A new run: no memory of the errors of the last one (as just constructed).
    void startRun() { m_memory = StepControllerMemory{}; }

    const StepControllerDef &def() const { return m_def; }

    /// |h| limited to [hmin, hmax], sign kept.
    double limit(double h) const { return limitStep(m_def, h); }

private:
    /// x^(sign·α), sign ±1; for α = ¼ (an estimate of order 3 without PI memory: rodas4's) by two
    /// square roots, each correctly rounded and together a fraction of pow's cost, as RADAU5's
    /// controller takes them.
    double power(double x, int sign) const
    {
        if (m_alpha == 0.25) {
            const double root = std::sqrt(std::sqrt(x));
            return sign > 0 ? root : 1.0 / root;
        }
        return std::pow(x, sign > 0 ? m_alpha : -m_alpha);
    }

    StepControllerDef m_def;
    double m_alpha;
    StepControllerMemory m_memory;
};

} // namespace fieldlab
