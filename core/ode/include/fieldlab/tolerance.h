#pragma once
// How a local error estimate is measured against what the user asked for (METHODS.md §3).

#include "fieldlab/types.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

    /// The Mixed mode's norm of errorNorm on n doubles each (+∞ when not finite): the one copy of
    /// its arithmetic, inline so that a field's compiled steps (step_kernel.h) unroll it on their
    /// fixed n and still match errorNorm bit for bit. Always inlined: GCC calls it out of a
    /// kernel's adaptive loop otherwise, and the loop then runs on a variable n.
    [[gnu::always_inline]] double mixedNorm(const double *err, const double *x0, const double *x1, Eigen::Index n) const
    {
        double sum = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const double scale = atol + rtol * std::max(std::abs(x0[i]), std::abs(x1[i]));
            const double r = err[i] / scale;
            sum += r * r;
        }
        const double norm = std::sqrt(sum / double(std::max<Eigen::Index>(n, 1)));
        return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
    }

    /// The Mixed mode's error of a step with two estimates e5 and e3 (n doubles each), Hairer's
    /// DOP853 form (combinedNorm) with wᵢ = 1/(atol + rtol·max(|x0ᵢ|, |x1ᵢ|)) and c = n. Inline for
    /// the compiled steps, as mixedNorm.
    double mixedCombinedNorm(const double *e5, const double *e3, const double *x0, const double *x1,
                             Eigen::Index n) const
    {
        const auto weight = [&](Eigen::Index i) {
            return 1.0 / (atol + rtol * std::max(std::abs(x0[i]), std::abs(x1[i])));
        };
        return combinedNorm(e5, e3, n, weight, double(std::max<Eigen::Index>(n, 1)));
    }

    /// Hairer's DOP853 error in one pass: S₅ = Σ (e5ᵢwᵢ)², S₃ = Σ (e3ᵢwᵢ)², err = S₅/√(c (S₅ +
    /// 0.01 S₃)), 0 when both vanish and +∞ when the sums overflow (a rejection).
    template <class Weight>
    static double combinedNorm(const double *e5, const double *e3, Eigen::Index n, Weight &&weight, double c)
    {
        double s5 = 0, s3 = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const double w = weight(i);
            const double a = e5[i] * w, b = e3[i] * w;
            s5 += a * a;
            s3 += b * b;
        }
        const double denominator = s5 + 0.01 * s3;
        if (!std::isfinite(denominator))
            return std::numeric_limits<double>::infinity();
        return denominator > 0 ? s5 / std::sqrt(c * denominator) : 0.0;
    }

    /// Weight of component i for the scaled norms: 1/(atol + rtol|xᵢ|), or 1/tol.
    double weight(double xi) const;

    /// The tolerance a method's local error control works to so that the global error follows
    /// this one (∝ tol): rtol' = factor·rtol^exponent and atol' = rtol'·atol/rtol (the ratio kept), or
    /// factor·a^exponent for the one absolute tolerance a (the Absolute mode's tol, a Mixed atol
    /// with rtol = 0). A control of local errors of order q̂ + 1 (error ∝ h^{q̂+1}) takes h ∝
    /// tol^{1/(q̂+1)}, so a method of order p ends with a global error ∝ tol^{p/(q̂+1)}; the
    /// exponent (q̂ + 1)/p makes that ∝ tol (RADAU5's own choice is factor 0.1, exponent 2/3).
    /// An exponent above 1 never loosens (a ≥ 1 stays a); rtol' stays ≥ kSmallestRtol (100 ε).
    Tolerance scaled(double factor, double exponent) const;

    /// Name of the norm for the UI: "absolute ‖e‖₂ ≤ tol" or "scaled RMS (atol + rtol·|x|)".
    const char *normName() const;
};

} // namespace fieldlab
