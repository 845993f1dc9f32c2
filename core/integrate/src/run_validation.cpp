#include "fieldlab/controlled_stepper.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "run_report.h"

#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// Largest number of frames a run may ask for (bounds memory: 10⁷ frames of a 2-D state ≈ 240 MB).
constexpr double kMaxFrames = 1e7;

} // namespace

using detail::formatNumber;

namespace {

std::optional<std::string> validateGeometricFrames(double t0, double t1, const OutputDef &output)
{
    const double first = output.firstFrame;
    if (!(t0 >= 0) || !(t1 > t0))
        return "frames: geometric frames need 0 ≤ t0 < t1 (t0 = " + formatNumber(t0) + ", t1 = " + formatNumber(t1) + ")";
    if (!(first > t0 && first < t1))
        return "frames: the first geometric frame " + formatNumber(first) + " must lie between t0 = " + formatNumber(t0) +
               " and t1 = " + formatNumber(t1);
    if (output.frameCount < 2 || double(output.frameCount) > kMaxFrames)
        return "frames: " + std::to_string(output.frameCount) + " geometric frames: from 2 to " + formatNumber(kMaxFrames);
    // The first gap t_first − t0 and each ratio r = t_{k+1}/t_k must leave the frames distinct doubles.
    if (first - t0 < 4 * timeResolution(first))
        return "frames: the first geometric frame " + formatNumber(first) + " is too close to t0 = " + formatNumber(t0);
    const double growth = std::expm1(std::log(t1 / first) / double(output.frameCount - 1)); // r − 1
    if (!(growth >= 1e-9))
        return "frames: " + std::to_string(output.frameCount) + " geometric frames from the first to t1 are too many: " +
               "their ratio would be 1 + " + formatNumber(growth) + " (at least 1 + 1e-9)";
    return std::nullopt;
}

} // namespace

double timeResolution(double t, double direction)
{
    return std::abs(std::nextafter(t, direction * std::numeric_limits<double>::infinity()) - t);
}

std::optional<std::string> validateTimeSpan(double t0, double t1)
{
    if (!std::isfinite(t0))
        return std::string("t0: must be a finite number");
    if (!std::isfinite(t1))
        return std::string("t1: must be a finite number");
    if (t1 == t0)
        return std::string("t1: must differ from t0");
    if (!std::isfinite(t1 - t0))
        return "t1: the span t1 − t0 overflows a double (t0 = " + formatNumber(t0) + ", t1 = " + formatNumber(t1) + ")";
    return std::nullopt;
}

std::optional<std::string> validateFrames(double t0, double t1, const OutputDef &output)
{
    if (output.kind == OutputDef::Kind::EveryStep)
        return std::nullopt;
    if (output.frameSpacing == FrameSpacing::Geometric)
        return validateGeometricFrames(t0, t1, output);
    const double interval = output.frameInterval;
    if (!(std::isfinite(interval) && interval > 0))
        return std::string("frames: the frame interval must be a positive number");
    if (std::abs(t1 - t0) / interval > kMaxFrames)
        return "frames: " + formatNumber(std::abs(t1 - t0) / interval) + " frames is too many (at most " +
               formatNumber(kMaxFrames) + ")";
    // Frame times t0 + kΔ are rounded to the doubles near t: below a few of their spacings, two
    // frames would round to one time (or out of order).
    const double resolution = timeResolution(std::max(std::abs(t0), std::abs(t1)));
    if (interval < 4 * resolution)
        return "frames: the interval " + formatNumber(interval) + " is too short for times near " +
               formatNumber(std::max(std::abs(t0), std::abs(t1))) + ", whose resolution is " + formatNumber(resolution) +
               " (at least " + formatNumber(4 * resolution) + ")";
    return std::nullopt;
}

std::optional<std::string> validateMethodFor(const System &system, const SolverDef &def)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    return entry != nullptr ? validateMethodFor(system, def, *entry) : validateSolverDef(def);
}

std::optional<std::string> validateMethodFor(const System &system, const SolverDef &def, const MethodEntry &entry)
{
    if (auto problem = validateSolverDef(def, entry))
        return problem;
    if (auto problem = denseMethodProblem(def, entry, system))
        return problem;
    return secondOrderProblem(def, entry, system);
}

std::optional<std::string> validateRun(const System &system, const SolverDef &def, const InitialValueProblem &ivp,
                                       const OutputDef &output)
{
    if (auto problem = validateMethodFor(system, def))
        return problem;
    return validateProblem(system, ivp, output);
}

std::optional<std::string> validateProblem(const System &system, const InitialValueProblem &ivp, const OutputDef &output)
{
    const int n = system.dimension();
    if (ivp.x0.size() != n)
        return "x0: has " + std::to_string(ivp.x0.size()) + " components, the field has " + std::to_string(n);
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(ivp.x0[i]))
            return "x0[" + std::to_string(i) + "]: must be a finite number";
    if (auto problem = validateTimeSpan(ivp.t0, ivp.t1))
        return problem;
    return validateFrames(ivp.t0, ivp.t1, output);
}

} // namespace fieldlab
