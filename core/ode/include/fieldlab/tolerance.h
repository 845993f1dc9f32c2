#pragma once
// How a local error estimate is measured against what the user asked for (METHODS.md §3).

#include "fieldlab/types.h"

namespace fieldlab {

/// The error norm, named as the UI names it.
enum class ToleranceMode {
    Absolute,  ///< ‖e‖₂ / tol: the course's |Xa − Xb| ≤ tol
    Mixed,     ///< scaled RMS: √(Σ (eᵢ / (atol + rtol·max(|x0ᵢ|, |x1ᵢ|)))² / n) ≤ 1 (Hairer)
};

struct Tolerance {
    ToleranceMode mode = ToleranceMode::Mixed;
    double tol = 1e-6;   ///< absolute tolerance of the Absolute mode
    double atol = 1e-6;  ///< absolute part of the Mixed mode
    double rtol = 1e-6;  ///< relative part of the Mixed mode

    static Tolerance absolute(double tol);
    static Tolerance mixed(double atol, double rtol);

    /// The scaled norm of err for a step from x0 to x1: ≤ 1 is within tolerance. NaN or infinite
    /// estimates give +∞ so that they are always rejected (METHODS.md §9, odeint-v2#79).
    double errorNorm(const Vector &err, const Vector &x0, const Vector &x1) const;

    /// Weight of component i for the scaled norms: 1/(atol + rtol|xᵢ|), or 1/tol.
    double weight(double xi) const;

    /// Name of the norm for the UI: "absolute ‖e‖₂ ≤ tol" or "scaled RMS (atol + rtol·|x|)".
    const char *normName() const;
};

} // namespace fieldlab
