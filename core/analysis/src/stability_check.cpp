#include "fieldlab/stability_check.h"

#include "fieldlab/method_registry.h"
#include "fieldlab/methods.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// isStable's slack: the trapezoid's |R(iy)| = 1 and Euler's |R(−2)| = 1 are inside.
constexpr double kStableSlack = 1e-12;

bool stepDoubling(const SolverDef &solver)
{
    const MethodInfo *info = findMethod(solver.method);
    return solver.adaptive && info != nullptr && !info->adaptiveOnly && info->errorOrder == 0;
}

/// log|R| − 2·max(0, Re z): > 0 where the step grows a perturbation faster than the exact flow's
/// e^{Re z} squared (for Re z ≤ 0: where |R| > 1 at all).
double excess(double amplification, Complex z) { return std::log(amplification) - 2 * std::max(0.0, z.real()); }

/// stepAmplification with the method looked up once, for the many steps and eigenvalues of one run.
class Amplification {
public:
    explicit Amplification(const SolverDef &solver) : m_solver(solver), m_doubling(stepDoubling(solver))
    {
        if (hasStabilityRegion(solver.method))
            m_growth.emplace(solver.method);
    }

    /// |R(z)|, |R(z/2)|² for step doubling; a multistep method's largest characteristic root.
    double operator()(Complex z) const { return m_doubling ? std::pow(growth(0.5 * z), 2) : growth(z); }
    /// Whether the answer at z̄ is the answer at z (StepGrowth::conjugateSymmetric).
    bool conjugateSymmetric() const { return m_growth && m_growth->conjugateSymmetric(); }

private:
    /// stepGrowth's answer; stepGrowth itself (and its refusal) for a method that has none.
    double growth(Complex z) const { return m_growth ? (*m_growth)(z) : stepGrowth(m_solver.method, z); }

    const SolverDef &m_solver;
    bool m_doubling;
    std::optional<StepGrowth> m_growth;
};

/// classifyStep's rule, given the step's amplification at z.
StepStability verdictOf(double amplification, Complex z)
{
    if (!(amplification > 1 + kStableSlack))
        return StepStability::Inside;
    return excess(amplification, z) > 0 ? StepStability::MethodUnstable : StepStability::ProblemGrows;
}

/// The index of the last sample at time t (the state a step starting at t started from), or −1.
/// times is monotone, increasing or decreasing. hint: where the previous step's start was found
/// (−1: none); the next one is usually a few samples on (the frames inside a step between them).
/// The backward half of a both-ways run, whose steps go down in t through increasing samples,
/// misses the hint and takes the search.
std::ptrdiff_t sampleAt(const std::vector<double> &times, double t, std::ptrdiff_t hint)
{
    if (times.empty())
        return -1;
    const auto size = std::ptrdiff_t(times.size());
    constexpr std::ptrdiff_t kNear = 8;
    if (hint >= 0)
        for (std::ptrdiff_t i = hint; i < std::min(size, hint + kNear); ++i)
            if (times[std::size_t(i)] == t && (i + 1 == size || times[std::size_t(i + 1)] != t))
                return i; // the last sample at t, as the search below finds it
    const bool increasing = times.back() >= times.front();
    const auto end = increasing ? std::upper_bound(times.begin(), times.end(), t)
                                : std::upper_bound(times.begin(), times.end(), t, std::greater<double>());
    if (end == times.begin() || *(end - 1) != t)
        return -1;
    return (end - times.begin()) - 1;
}

StabilityFinding finding(const StabilityStep &step, Complex lambda, double amplification)
{
    return {step.t, step.h, lambda, amplification, std::exp((step.h * lambda).real())};
}

/// A mode followed from step to step for the adaptive rule: its last λ and the log of the growth
/// accumulated since it last stood at 1, with the step where that began.
struct Mode {
    Complex lambda;
    double logGrowth = 0;
    StabilityFinding start;
};

} // namespace

std::int64_t checkedStepBudget(int n)
{
    const double cube = 10.0 * std::pow(double(std::max(n, 1)), 3);
    return std::clamp<std::int64_t>(std::int64_t(1e8 / cube), 1, 20000);
}

double stepAmplification(const SolverDef &solver, Complex z) { return Amplification(solver)(z); }

StepStability classifyStep(const SolverDef &solver, Complex z) { return verdictOf(stepAmplification(solver, z), z); }

Complex regionPoint(const SolverDef &solver, Complex z) { return stepDoubling(solver) ? 0.5 * z : z; }

const StabilityStep *StabilityReport::stepAt(double time) const
{
    const StabilityStep *nearest = nullptr;
    double distance = std::numeric_limits<double>::infinity();
    for (const StabilityStep &s : history) {
        const double lo = std::min(s.t, s.t + s.h), hi = std::max(s.t, s.t + s.h);
        if (lo <= time && time < hi)
            return &s;
        const double d = time < lo ? lo - time : time - hi;
        if (d < distance) {
            distance = d;
            nearest = &s;
        }
    }
    return nearest;
}

StabilityReport checkStability(const System &system, const SolverDef &solver, const Trajectory &run)
{
    StabilityReport report;
    report.adaptive = isAdaptive(solver);
    const int n = system.dimension();
    for (const StepRecord &s : run.steps)
        report.steps += s.accepted ? 1 : 0;
    if (!hasStabilityRegion(solver.method)) {
        report.notChecked = solver.method + " has no stability function";
        return report;
    }
    if (n > kMaxCheckedDimension) {
        report.notChecked = std::to_string(n) + " components: the eigenvalues of the " + std::to_string(n) + "×" +
                            std::to_string(n) + " Jacobian at every step are not computed (at most " +
                            std::to_string(kMaxCheckedDimension) + ")";
        return report;
    }
    if (report.steps == 0) {
        report.notChecked = "the run took no step";
        return report;
    }
    const std::int64_t budget = checkedStepBudget(n);
    report.stride = (report.steps + budget - 1) / budget;
    const double logBound = std::log(kAdaptiveGrowthBound);
    const Amplification amplificationAt(solver);
    const bool conjugateSymmetric = amplificationAt.conjugateSymmetric();
    // What every checked step needs, made once: a run checks up to checkedStepBudget(n) steps, and
    // these allocations were most of a small system's check.
    RunStats stats;
    Evaluator evaluator(system, stats);
    Matrix jacobian(n, n);
    Vector x(n);
    std::vector<Complex> eigenvalues;
    std::vector<Mode> modes, next;
    std::vector<bool> taken;
    report.history.reserve(std::size_t((report.steps + report.stride - 1) / report.stride));
    report.eigenvalues.reserve(report.history.capacity() * std::size_t(n));
    std::int64_t accepted = -1;
    std::ptrdiff_t found = -1; // the sample of the last checked step's start
    for (const StepRecord &record : run.steps) {
        if (!record.accepted || ++accepted % report.stride != 0)
            continue;
        const std::ptrdiff_t i = sampleAt(run.times, record.t, found);
        if (i < 0)
            continue;
        found = i;
        x = Eigen::Map<const Vector>(run.states.data() + std::size_t(i) * std::size_t(run.dimension), run.dimension);
        if (!x.allFinite())
            continue;
        jacobianEigenvalues(evaluator, record.t, x, jacobian, eigenvalues);
        if (eigenvalues.empty())
            continue;
        StabilityStep step{record.t, record.h, report.eigenvalues.size(), eigenvalues.size()};
        report.eigenvalues.insert(report.eigenvalues.end(), eigenvalues.begin(), eigenvalues.end());
        ++report.checkedSteps;
        // The worst λ of each kind at this step (its finding made only where it is kept).
        double worstExcess = -std::numeric_limits<double>::infinity(), worstGrowth = 0;
        std::optional<std::pair<Complex, double>> method, growth; // λ and its amplification
        if (report.adaptive) {
            next.clear();
            taken.assign(modes.size(), false);
        }
        Complex previousZ(0, 0);
        double previousAmplification = NAN;
        for (Complex lambda : eigenvalues) {
            const Complex z = step.h * lambda;
            // A real J's complex eigenvalues come in conjugate pairs, side by side: one growth each pair.
            const double amplification = conjugateSymmetric && z.imag() != 0 && z == std::conj(previousZ)
                                             ? previousAmplification
                                             : amplificationAt(z);
            previousZ = z;
            previousAmplification = amplification;
            // verdictOf's rule, its logarithm taken once (the adaptive rule needs it inside too).
            const bool outside = amplification > 1 + kStableSlack;
            const double stepExcess = outside || report.adaptive ? excess(amplification, z) : 0.0;
            const StepStability verdict = !outside          ? StepStability::Inside
                                          : stepExcess > 0 ? StepStability::MethodUnstable
                                                           : StepStability::ProblemGrows;
            if (verdict == StepStability::MethodUnstable && stepExcess > worstExcess) {
                worstExcess = stepExcess;
                method.emplace(lambda, amplification);
            } else if (verdict == StepStability::ProblemGrows && amplification > worstGrowth) {
                worstGrowth = amplification;
                growth.emplace(lambda, amplification);
            }
            if (!report.adaptive)
                continue;
            // The adaptive rule follows each mode: the nearest λ of the previous step not yet taken.
            std::ptrdiff_t match = -1;
            for (std::size_t k = 0; k < modes.size(); ++k)
                if (!taken[k] && (match < 0 || std::abs(modes[k].lambda - lambda) <
                                                   std::abs(modes[std::size_t(match)].lambda - lambda)))
                    match = std::ptrdiff_t(k);
            Mode mode = match >= 0 ? modes[std::size_t(match)] : Mode{};
            if (match >= 0)
                taken[std::size_t(match)] = true;
            const double s = std::max(stepExcess, -std::numeric_limits<double>::max());
            if (mode.logGrowth <= 0 && s > 0)
                mode.start = finding(step, lambda, amplification); // an episode begins
            mode.lambda = lambda;
            mode.logGrowth = std::max(0.0, mode.logGrowth + s);
            report.peakGrowth = std::max(report.peakGrowth, std::exp(std::min(mode.logGrowth, 700.0)));
            if (!report.unstable && mode.logGrowth > logBound)
                report.unstable = mode.start;
            next.push_back(mode);
        }
        if (report.adaptive)
            modes.swap(next);
        if (method) {
            ++report.outsideSteps;
            if (!report.adaptive && !report.unstable)
                report.unstable = finding(step, method->first, method->second);
            if (report.adaptive && !report.heldAtLimit)
                report.heldAtLimit = finding(step, method->first, method->second);
        }
        if (growth && !report.grows)
            report.grows = finding(step, growth->first, growth->second);
        report.history.push_back(step);
    }
    report.checked = report.checkedSteps > 0;
    if (!report.checked)
        report.notChecked = "no step had a finite Jacobian at its start";
    if (report.unstable)
        report.heldAtLimit.reset();
    return report;
}

} // namespace fieldlab
