#include "fieldlab/tolerance.h"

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
    const double inf = std::numeric_limits<double>::infinity();
    double norm;
    if (mode == ToleranceMode::Absolute) {
        norm = err.norm() / tol;
    } else {
        double sum = 0;
        const Eigen::Index n = err.size();
        for (Eigen::Index i = 0; i < n; ++i) {
            const double scale = atol + rtol * std::max(std::abs(x0[i]), std::abs(x1[i]));
            const double r = err[i] / scale;
            sum += r * r;
        }
        norm = std::sqrt(sum / double(std::max<Eigen::Index>(n, 1)));
    }
    return std::isfinite(norm) ? norm : inf;
}

Tolerance Tolerance::scaled(double factor, double exponent) const
{
    Tolerance t = *this;
    if (factor == 1 && exponent == 1)
        return t; // exactly this one (atol' = rtol'·atol/rtol could round)
    if (mode == ToleranceMode::Absolute) {
        t.tol = factor * std::pow(tol, exponent);
    } else if (rtol > 0) {
        t.rtol = factor * std::pow(rtol, exponent);
        t.atol = t.rtol * (atol / rtol);
    } else {
        t.atol = factor * std::pow(atol, exponent);
    }
    return t;
}

const char *Tolerance::normName() const
{
    return mode == ToleranceMode::Absolute ? "absolute ‖e‖₂ ≤ tol" : "scaled RMS, atol + rtol·|x|";
}

} // namespace fieldlab
