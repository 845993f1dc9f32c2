#include "fieldlab/reference_solution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fieldlab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ‖a − b‖∞, +∞ when either is non-finite.
double maxAbsDifference(const Vector &a, const Vector &b)
{
    if (a.size() != b.size())
        return kInf;
    const double d = (a - b).cwiseAbs().maxCoeff();
    return std::isfinite(d) ? d : kInf;
}

std::string toleranceText(double tolerance)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", tolerance);
    return buffer;
}

} // namespace

SampleDifference sampleDifference(const Trajectory &run, const Trajectory &reference, double interval)
{
    SampleDifference d;
    const double slack = 1e-6 * std::abs(interval);
    std::size_t j = 0;
    for (std::size_t i = 0; i < run.size(); ++i) {
        const double t = run.times[i];
        while (j < reference.size() && std::abs(reference.times[j] - t) > slack &&
               std::abs(reference.times[j] - reference.times.front()) < std::abs(t - reference.times.front()))
            ++j;
        if (j >= reference.size())
            break;
        if (std::abs(reference.times[j] - t) <= slack)
            d.maxError = std::max(d.maxError, maxAbsDifference(run.state(i), reference.state(j)));
    }
    d.finalError = kInf;
    if (run.size() > 0 && reference.size() > 0 && std::abs(run.times.back() - reference.times.back()) <= slack)
        d.finalError = maxAbsDifference(run.state(run.size() - 1), reference.state(reference.size() - 1));
    d.maxError = std::max(d.maxError, d.finalError);
    return d;
}

double largestNorm(const Trajectory &trajectory)
{
    double largest = 0;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const double n = trajectory.state(i).cwiseAbs().maxCoeff();
        if (std::isfinite(n))
            largest = std::max(largest, n);
    }
    return largest;
}

namespace {

/// dopri5, or radau5 where it cannot finish, at tolerance, sampled at output's frames.
ReferenceSolution solvedReference(const System &system, const InitialValueProblem &ivp, OutputDef output,
                                  RunControl *control, double tolerance)
{
    ReferenceSolution reference;
    output.kind = OutputDef::Kind::Frames;
    output.frameMode = FrameMode::Hermite;
    for (const char *method : {"dopri5", "radau5"}) {
        SolverDef def;
        def.method = method;
        def.adaptive = true;
        def.h = 0;
        def.tolerance = Tolerance::mixed(tolerance, tolerance);
        // The explicit try is bounded so that a stiff problem falls through to radau5 quickly.
        def.maxSteps = def.method == "dopri5" ? 200000 : 1000000;
        Trajectory trajectory;
        const RunResult result = integrate(system, def, ivp, output, trajectory, control);
        reference.trajectory = std::move(trajectory);
        reference.source = std::string(method) + " at " + toleranceText(tolerance);
        reference.tolerance = tolerance;
        reference.ok = result.status == RunStatus::Ok;
        if (reference.ok || result.status == RunStatus::Cancelled)
            break;
    }
    return reference;
}

} // namespace

ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, double interval,
                                    RunControl *control, double tolerance)
{
    ReferenceSolution reference;
    const double span = ivp.t1 - ivp.t0;
    const double step = std::abs(interval) > 0 ? std::abs(interval) : std::abs(span) / 400;
    if (system.hasExactSolution()) {
        const auto count = std::size_t(std::floor(std::abs(span) / step + 1e-9));
        Vector x(system.dimension());
        for (std::size_t i = 0; i <= count; ++i) {
            const double t = ivp.t0 + std::copysign(double(i) * step, span);
            system.exactSolution(ivp.t0, ivp.x0, t, x);
            reference.trajectory.onSample(t, x);
        }
        if (reference.trajectory.times.back() != ivp.t1) {
            system.exactSolution(ivp.t0, ivp.x0, ivp.t1, x);
            reference.trajectory.onSample(ivp.t1, x);
        }
        reference.source = "exact";
        reference.ok = true;
        return reference;
    }
    OutputDef output;
    output.frameInterval = step;
    return solvedReference(system, ivp, output, control, tolerance);
}

ReferenceSolution referenceSolution(const System &system, const InitialValueProblem &ivp, const OutputDef &frames,
                                    RunControl *control, double tolerance)
{
    if (frames.frameSpacing == FrameSpacing::Uniform)
        return referenceSolution(system, ivp, frames.frameInterval, control, tolerance);
    if (!system.hasExactSolution())
        return solvedReference(system, ivp, frames, control, tolerance);
    ReferenceSolution reference;
    const FrameTimes times = frameTimes(frames, ivp.t0, ivp.t1);
    Vector x(system.dimension());
    for (std::int64_t k = 0; k < times.size(); ++k) {
        system.exactSolution(ivp.t0, ivp.x0, times.at(k), x);
        reference.trajectory.onSample(times.at(k), x);
    }
    reference.source = "exact";
    reference.ok = true;
    return reference;
}

EstimatedReference estimatedReference(const System &system, const InitialValueProblem &ivp, double interval,
                                      double tolerance, const EstimatedReference *previous, RunControl *control)
{
    EstimatedReference level;
    level.reference = referenceSolution(system, ivp, interval, control, tolerance);
    ReferenceSolution &reference = level.reference;
    if (!reference.ok || reference.tolerance == 0)
        return level;
    // The checks must be the same method (a dopri5 check of a radau5 reference measures dopri5).
    auto method = [](const ReferenceSolution &r) { return r.source.substr(0, r.source.find(' ')); };
    if (previous != nullptr && previous->reference.ok && previous->check.ok &&
        method(previous->reference) == method(reference) && method(previous->check) == method(reference) &&
        std::abs(previous->reference.tolerance / tolerance - 10) < 1e-6) {
        level.check = previous->reference;
        level.looser = previous->check;
    } else {
        level.check = referenceSolution(system, ivp, interval, control, 10 * tolerance);
        level.looser = referenceSolution(system, ivp, interval, control, 100 * tolerance);
    }
    const double floor = std::numeric_limits<double>::epsilon() * largestNorm(reference.trajectory);
    if (!level.check.ok) {
        reference.finalError = reference.maxError = kInf;
        return level;
    }
    const SampleDifference d1 = sampleDifference(level.check.trajectory, reference.trajectory, interval);
    SampleDifference d2{kInf, kInf};
    if (level.looser.ok)
        d2 = sampleDifference(level.looser.trajectory, level.check.trajectory, interval);
    auto estimate = [&](double near, double far) {
        const double q = std::min(far / near, 10.0);
        return std::max(q >= 2 && std::isfinite(q) ? near / (q - 1) : near, floor);
    };
    reference.finalError = estimate(d1.finalError, d2.finalError);
    reference.maxError = std::max(estimate(d1.maxError, d2.maxError), reference.finalError);
    return level;
}

} // namespace fieldlab
