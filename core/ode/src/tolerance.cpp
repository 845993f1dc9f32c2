#include "fieldlab/tolerance.h"

#include "fieldlab/solver_def.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

Tolerance Tolerance::absolute(double tol)
{
    Tolerance t;
    t.mode = ToleranceMode::Absolute;
    t.tol = tol;
    return t;
}

Tolerance Tolerance::mixed(double atol, double rtol)
{
    Tolerance t;
    t.mode = ToleranceMode::Mixed;
    t.atol = atol;
    t.rtol = rtol;
    return t;
}

double Tolerance::weight(double xi) const
{
    return mode == ToleranceMode::Absolute ? 1.0 / tol : 1.0 / (atol + rtol * std::abs(xi));
}

double Tolerance::errorNorm(const Vector &err, const Vector &x0, const Vector &x1) const
{
    if (mode == ToleranceMode::Mixed)
        return mixedNorm(err.data(), x0.data(), x1.data(), err.size());
    const double norm = err.norm() / tol;
    return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
}

Tolerance Tolerance::scaled(double factor, double exponent) const
{
    Tolerance t = *this;
    if (factor == 1 && exponent == 1)
        return t; // exactly this one (atol' = rtol'·atol/rtol could round)
    // A tightening exponent never loosens: a tolerance above 1 (tol = 10 in units of x) raised
    // to 3/2 would grow. RADAU5's exponent 2/3 loosens tight tolerances on purpose.
    const auto power = [&](double v) {
        const double w = factor * std::pow(v, exponent);
        return exponent > 1 ? std::min(v, w) : w;
    };
    if (mode == ToleranceMode::Absolute) {
        t.tol = power(tol);
    } else if (rtol > 0) {
        // Never below the 100 ε a double can resolve (the user's rtol is refused below it).
        t.rtol = std::max(power(rtol), std::min(rtol, kSmallestRtol));
        t.atol = t.rtol * (atol / rtol);
    } else {
        t.atol = power(atol);
    }
    return t;
}

const char *Tolerance::normName() const
{
    return mode == ToleranceMode::Absolute ? "absolute ‖e‖₂ ≤ tol" : "scaled RMS, atol + rtol·|x|";
}

} // namespace fieldlab
