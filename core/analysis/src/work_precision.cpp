#include "fieldlab/work_precision.h"

#include "fieldlab/reference_solution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

// Errors of a run's frames against the reference's frames, matched by time.
void measureErrors(const Trajectory &run, const Trajectory &reference, double interval,
                   WorkPrecisionPoint &point)
{
    double maxError = 0;
    const double slack = 1e-6 * interval;
    std::size_t j = 0;
    for (std::size_t i = 0; i < run.size(); ++i) {
        const double t = run.times[i];
        while (j < reference.size() && std::abs(reference.times[j] - t) > slack &&
               std::abs(reference.times[j] - reference.times.front()) < std::abs(t - reference.times.front()))
            ++j;
        if (j >= reference.size())
            break;
        if (std::abs(reference.times[j] - t) <= slack)
            maxError = std::max(maxError, maxAbsDifference(run.state(i), reference.state(j)));
    }
    double finalError = kInf;
    if (run.size() > 0 && reference.size() > 0 &&
        std::abs(run.times.back() - reference.times.back()) <= slack)
        finalError = maxAbsDifference(run.state(run.size() - 1), reference.state(reference.size() - 1));
    point.finalError = finalError;
    point.maxError = std::max(maxError, finalError);
}

} // namespace

SolverDef pointSolver(const SolverDef &base, double value)
{
    SolverDef def = base;
    if (isAdaptive(def)) {
        if (def.tolerance.mode == ToleranceMode::Absolute)
            def.tolerance.tol = value;
        else
            def.tolerance = Tolerance::mixed(value, value);
    } else {
        def.h = value;
    }
    return def;
}

std::vector<double> sweepValues(const SweepDef &sweep)
{
    std::vector<double> values;
    if (sweep.count <= 0 || !(sweep.from > 0) || !(sweep.to > 0))
        return values;
    if (sweep.count == 1) {
        values.push_back(sweep.from);
        return values;
    }
    const double ratio = std::log(sweep.to / sweep.from) / double(sweep.count - 1);
    for (int i = 0; i < sweep.count; ++i)
        values.push_back(i == sweep.count - 1 ? sweep.to : sweep.from * std::exp(ratio * double(i)));
    return values;
}

SweepDef defaultSweep(const SolverDef &solver, double span)
{
    if (isAdaptive(solver))
        return {1e-3, 1e-9, 7};
    const double from = std::abs(span) > 0 ? std::abs(span) / 20 : 0.05;
    return {from, from / 32, 6};
}

double currentSetting(const SolverDef &solver)
{
    if (!isAdaptive(solver))
        return solver.h;
    const Tolerance &t = solver.tolerance;
    return t.mode == ToleranceMode::Absolute ? t.tol : t.rtol > 0 ? t.rtol : t.atol;
}

SweepDef sweepAround(const SolverDef &solver)
{
    const double value = currentSetting(solver);
    if (!(value > 0))
        return {};
    if (!isAdaptive(solver))
        return {value * 4, value / 8, 6};
    // No tighter than 1e-9: the reference solve runs at 1e-10, and a point at it measures nothing.
    const double tightest = std::max(value * 1e-3, 1e-9);
    return {tightest * 1e6, tightest, 7};
}

WorkPrecisionResult runWorkPrecision(const System &system, const InitialValueProblem &ivp,
                                     const WorkPrecisionDef &def)
{
    WorkPrecisionResult result;
    const double span = ivp.t1 - ivp.t0;
    const double interval = def.frameInterval > 0 ? def.frameInterval
                            : std::abs(span) > 0   ? std::abs(span) / 100
                                                   : 1.0;

    // The reference: computed once, reused by every point.
    const ReferenceSolution reference = referenceSolution(system, ivp, interval);
    result.referenceSolves = 1;
    result.reference = reference.source;
    result.referenceOk = reference.ok;

    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = interval;
    output.frameMode = FrameMode::Hermite;
    const int repeats = std::max(def.repeats, 0);

    for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const WorkPrecisionMethod &entry = def.methods[m];
        const SweepDef sweep = entry.sweep.count > 0 ? entry.sweep : defaultSweep(entry.solver, span);
        for (double value : sweepValues(sweep)) {
            WorkPrecisionPoint point;
            point.methodIndex = int(m);
            point.method = entry.solver.method;
            point.adaptive = isAdaptive(entry.solver);
            point.parameter = value;
            const SolverDef solver = pointSolver(entry.solver, value);

            // The warm-up run gives the samples and the counts.
            Trajectory trajectory;
            auto start = std::chrono::steady_clock::now();
            const RunResult run = integrate(system, solver, ivp, output, trajectory);
            double warmSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            point.status = run.status;
            point.message = run.message;
            point.fEvals = run.stats.fEvals;
            point.jacobianEvals = run.stats.jacobianEvals;
            point.luDecompositions = run.stats.luDecompositions;
            point.accepted = run.stats.accepted;
            point.rejected = run.stats.rejected;
            if (run.status == RunStatus::Ok && reference.ok) {
                measureErrors(trajectory, reference.trajectory, interval, point);
            } else {
                point.finalError = kInf;
                point.maxError = kInf;
                if (run.status == RunStatus::Ok)
                    point.message = "reference failed: " + reference.source;
            }

            std::vector<double> times;
            if (run.status == RunStatus::Ok) {
                for (int r = 0; r < repeats; ++r) {
                    Trajectory again;
                    start = std::chrono::steady_clock::now();
                    integrate(system, solver, ivp, output, again);
                    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
                }
            }
            if (times.empty()) {
                point.wallSeconds = warmSeconds;
            } else {
                std::sort(times.begin(), times.end());
                const std::size_t n = times.size();
                point.wallSeconds = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
            }
            result.points.push_back(std::move(point));
        }
    }
    return result;
}

std::vector<OrderFit> fitOrders(const WorkPrecisionResult &result)
{
    std::vector<OrderFit> fits;
    for (const WorkPrecisionPoint &point : result.points) {
        if (point.adaptive)
            continue;
        auto it = std::find_if(fits.begin(), fits.end(),
                               [&](const OrderFit &f) { return f.methodIndex == point.methodIndex; });
        if (it == fits.end()) {
            OrderFit fit;
            fit.methodIndex = point.methodIndex;
            fit.method = point.method;
            fits.push_back(fit);
        }
    }
    for (OrderFit &fit : fits) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (const WorkPrecisionPoint &point : result.points) {
            if (point.methodIndex != fit.methodIndex || !point.ok() || !(point.parameter > 0) ||
                !(point.finalError > 0) || !std::isfinite(point.finalError))
                continue;
            const double x = std::log(point.parameter);
            const double y = std::log(point.finalError);
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            ++n;
        }
        fit.pointsUsed = n;
        const double denominator = double(n) * sxx - sx * sx;
        fit.slope = n >= 2 && denominator != 0 ? (double(n) * sxy - sx * sy) / denominator
                                               : std::numeric_limits<double>::quiet_NaN();
    }
    return fits;
}

} // namespace fieldlab
