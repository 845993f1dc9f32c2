#include "fieldlab/work_precision.h"

#include "fieldlab/order_fit.h"
#include "fieldlab/reference_solution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One work–precision run in progress: the reference, every point's samples (to be measured again
/// when the reference is tightened) and the result.
class Sweeper {
public:
    Sweeper(const System &system, const InitialValueProblem &ivp, const WorkPrecisionDef &def)
        : m_system(system), m_ivp(ivp), m_def(def)
    {
        const double span = ivp.t1 - ivp.t0;
        m_interval = def.frameInterval > 0 ? def.frameInterval : std::abs(span) > 0 ? std::abs(span) / 100 : 1.0;
        m_output.kind = OutputDef::Kind::Frames;
        m_output.frameInterval = m_interval;
        m_output.frameMode = FrameMode::Hermite;
        setReference(estimatedReference(system, ivp, m_interval, kReferenceTolerance));
        m_result.referenceSolves = m_level.reference.tolerance > 0 ? 3 : 1;
    }

    WorkPrecisionResult &result() { return m_result; }

    /// Runs method m at value and appends its point.
    const WorkPrecisionPoint &run(int m, double value)
    {
        const SolverDef &base = m_def.methods[std::size_t(m)].solver;
        WorkPrecisionPoint point;
        point.methodIndex = m;
        point.method = base.method;
        point.adaptive = isAdaptive(base);
        point.parameter = value;
        const SolverDef solver = pointSolver(base, value);

        // The warm-up run gives the samples and the counts.
        Trajectory trajectory;
        auto start = std::chrono::steady_clock::now();
        const RunResult run = integrate(m_system, solver, m_ivp, m_output, trajectory);
        const double warmSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        point.status = run.status;
        point.message = run.message;
        point.fEvals = run.stats.fEvals;
        point.jacobianEvals = run.stats.jacobianEvals;
        point.luDecompositions = run.stats.luDecompositions;
        point.accepted = run.stats.accepted;
        point.rejected = run.stats.rejected;

        std::vector<double> times;
        if (run.status == RunStatus::Ok) {
            for (int r = 0; r < std::max(m_def.repeats, 0); ++r) {
                Trajectory again;
                start = std::chrono::steady_clock::now();
                integrate(m_system, solver, m_ivp, m_output, again);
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
        measure(point, trajectory);
        m_runs.push_back(std::move(trajectory));
        m_result.points.push_back(std::move(point));
        return m_result.points.back();
    }

    /// The reference at a tenth of its tolerance, every point measured again; false (nothing
    /// changed) when it is exact, already the tightest, or the tighter solve fails.
    bool tighten()
    {
        const double current = m_level.reference.tolerance;
        if (!(current > 0) || current <= kTightestReferenceTolerance * 1.01)
            return false;
        const double tolerance = std::max(current / 10, kTightestReferenceTolerance);
        EstimatedReference tighter = estimatedReference(m_system, m_ivp, m_interval, tolerance, &m_level);
        m_result.referenceSolves += tighter.check.tolerance == current ? 1 : 3;
        if (!tighter.reference.ok)
            return false;
        setReference(std::move(tighter));
        for (std::size_t i = 0; i < m_runs.size(); ++i)
            measure(m_result.points[i], m_runs[i]);
        return true;
    }

private:
    void setReference(EstimatedReference level)
    {
        m_level = std::move(level);
        const ReferenceSolution &r = m_level.reference;
        m_result.reference = r.source;
        m_result.referenceOk = r.ok;
        m_result.referenceTolerance = r.tolerance;
        m_result.referenceFinalError = r.finalError;
        m_result.referenceMaxError = r.maxError;
        m_result.solutionScale = largestNorm(r.trajectory);
    }

    void measure(WorkPrecisionPoint &point, const Trajectory &trajectory) const
    {
        const ReferenceSolution &reference = m_level.reference;
        if (point.status == RunStatus::Ok && reference.ok) {
            const SampleDifference d = sampleDifference(trajectory, reference.trajectory, m_interval);
            point.finalError = d.finalError;
            point.maxError = d.maxError;
            if (point.message.rfind("reference failed", 0) == 0)
                point.message.clear();
        } else {
            point.finalError = kInf;
            point.maxError = kInf;
            if (point.status == RunStatus::Ok)
                point.message = "reference failed: " + reference.source;
        }
    }

    const System &m_system;
    const InitialValueProblem &m_ivp;
    const WorkPrecisionDef &m_def;
    double m_interval = 1;
    OutputDef m_output;
    EstimatedReference m_level;     ///< the reference and the looser solves of its estimate
    std::vector<Trajectory> m_runs; ///< the samples of m_result.points[i]
    WorkPrecisionResult m_result;
};

/// Continues method m's sweep at ratio (< 1) past its last point until its order shows, the
/// finest point is at round-off or at the reference's accuracy with no tighter reference, or
/// the budget (points, f evaluations) is spent.
void extendSweep(Sweeper &sweeper, const WorkPrecisionDef &def, int m, double ratio, int count, int dimension)
{
    WorkPrecisionResult &result = sweeper.result();
    double spent = 0;
    for (const WorkPrecisionPoint &p : result.points)
        if (p.methodIndex == m)
            spent += pointWork(p, dimension);
    double value = result.points.back().parameter;
    const bool adaptive = result.points.back().adaptive;
    while (count < def.maxPoints) {
        const OrderFit fit = fitOrder(result, m);
        if (fit.asymptotic || fit.verdicts.empty())
            return;
        const FitVerdict finest = fit.verdicts.back();
        if (finest == FitVerdict::AtReference) {
            if (sweeper.tighten())
                continue;
            return;
        }
        if (finest == FitVerdict::AtRoundoff)
            return;
        value *= ratio;
        if (adaptive) {
            // A tolerance the reference is not ten times tighter than measures the reference.
            if (value < 10 * kSmallestRtol)
                return;
            while (result.referenceTolerance > 0 && value < 10 * result.referenceTolerance)
                if (!sweeper.tighten())
                    return;
        }
        // Work grows as 1/h for fixed steps; an adaptive run costs more at a tighter tolerance.
        const double last = std::max(pointWork(result.points.back(), dimension), 1.0);
        const double expected = adaptive ? 2 * last : last / ratio;
        if (spent + expected > def.workBudget)
            return;
        spent += pointWork(sweeper.run(m, value), dimension);
        ++count;
    }
}

} // namespace

double pointWork(const WorkPrecisionPoint &point, int dimension)
{
    const double n = std::max(dimension, 1);
    return n * double(point.fEvals) + n * n * double(point.jacobianEvals) + n * n * n / 3 * double(point.luDecompositions);
}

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
    Sweeper sweeper(system, ivp, def);
    const double span = ivp.t1 - ivp.t0;
    for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const WorkPrecisionMethod &entry = def.methods[m];
        const SweepDef sweep = entry.sweep.count > 0 ? entry.sweep : defaultSweep(entry.solver, span);
        const std::vector<double> values = sweepValues(sweep);
        for (double value : values)
            sweeper.run(int(m), value);
        if (entry.extend && values.size() >= 2 && values.back() < values[values.size() - 2] &&
            sweeper.result().referenceOk)
            extendSweep(sweeper, def, int(m), values.back() / values[values.size() - 2], int(values.size()),
                        int(ivp.x0.size()));
    }
    return std::move(sweeper.result());
}

} // namespace fieldlab
