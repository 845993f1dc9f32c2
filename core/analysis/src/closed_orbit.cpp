#include "fieldlab/closed_orbit.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace fieldlab {

const char *orbitStabilityName(OrbitStability stability)
{
    switch (stability) {
    case OrbitStability::Attracting: return "attracting";
    case OrbitStability::Repelling: return "repelling";
    case OrbitStability::Neutral: return "neutral";
    }
    return "?";
}

namespace {

std::string formatNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

SolverDef orbitSolver(const ClosedOrbitDef &def)
{
    SolverDef solver;
    solver.method = "dopri5";
    solver.adaptive = true;
    solver.h = 0;
    solver.tolerance = Tolerance::mixed(def.tolerance, def.tolerance);
    solver.maxSteps = def.maxSteps;
    return solver;
}

struct LastSample final : Observer {
    double t = 0;
    Vector x;
    void onSample(double time, const Vector &state) override
    {
        t = time;
        x = state;
    }
};

/// A return to the section, or why there is none.
struct Return {
    double t = 0;
    Vector x;            ///< the crossing; without one, where the run ended
    std::string failure; ///< empty when the return was found
    bool timedOut = false; ///< no crossing within the budget (x, t: the end of the run)
    double extent = 0;     ///< max |X(t) − X(start)| on the way: the size of the loop it made
};

/// The first-return map of the section Σ through the anchor a with normal ν, in the direction
/// σ = ±1 of time: crossings where g(X) = σ (X − a)·ν goes from negative to non-negative.
class ReturnMap {
public:
    ReturnMap(const System &system, const ClosedOrbitDef &def, double sign, const std::atomic<bool> *cancel)
        : m_system(system), m_def(def), m_sign(sign), m_solver(orbitSolver(def)), m_f(system.dimension()),
          m_cancel(cancel)
    {
    }

    /// Puts Σ through a, normal to f there (f(a) ≠ 0), counting crossings within radius of a
    /// (0: any).
    void anchorAt(double t, const Vector &a, double radius)
    {
        m_system.evaluate(t, a, m_f);
        m_anchor = a;
        m_normal = m_f / m_f.norm();
        m_radius = radius;
    }

    bool cancelled() const { return m_cancel != nullptr && m_cancel->load(std::memory_order_relaxed); }
    const Vector &anchor() const { return m_anchor; }
    const Vector &normal() const { return m_normal; }

    double g(const Vector &x) const { return m_sign * (x - m_anchor).dot(m_normal); }

    /// The first crossing after leaving (t, x), at most budget away in |t|.
    Return next(double t, const Vector &x, double budget)
    {
        Return r;
        if (!(budget > 0)) {
            r.failure = "no return to the section within maxTime";
            return r;
        }
        RunControl control;
        Watch watch(*this, control);
        InitialValueProblem ivp{t, t + m_sign * budget, x};
        const RunResult run = budgeted(ivp, watch, &control);
        if (watch.escaped) {
            r.failure = "the trajectory leaves for infinity (|X| > escapeRadius) near t = " + formatNumber(watch.tPrev);
            return r;
        }
        if (!watch.crossed) {
            r.timedOut = run.status == RunStatus::Ok;
            r.failure = r.timedOut ? "no return to the section within maxTime" : "the search run stopped: " + run.message;
            r.t = watch.tPrev;
            r.x = watch.xPrev;
            return r;
        }
        Return found = locate(watch.tPrev, watch.xPrev, std::abs(watch.tCross - watch.tPrev));
        found.extent = watch.extent;
        return found;
    }

private:
    /// Watches a run for the first crossing and stops it there (or on an escape).
    struct Watch final : Observer {
        Watch(const ReturnMap &map, RunControl &control) : map(map), control(control) {}
        const ReturnMap &map;
        RunControl &control;
        bool started = false, armed = false, crossed = false, escaped = false;
        double tPrev = 0, gPrev = 0, tCross = 0, extent = 0;
        Vector xPrev, start;

        void onSample(double t, const Vector &x) override
        {
            if (crossed || escaped)
                return;
            if (map.cancelled()) {
                control.cancel = true;
                return;
            }
            const double gx = map.g(x);
            // The start lies on Σ (g ≈ ±1e-16): only a sample after it can arm the detector.
            if (started && armed && gPrev < 0 && gx >= 0
                && (map.m_radius <= 0 || (0.5 * (x + xPrev) - map.m_anchor).norm() <= map.m_radius)) {
                crossed = true;
                tCross = t;
                control.cancel = true;
                return;
            }
            if (!x.allFinite() || x.norm() > map.m_def.escapeRadius) {
                escaped = true;
                control.cancel = true;
                return;
            }
            if (started && gx < 0)
                armed = true;
            if (!started)
                start = x;
            extent = std::max(extent, (x - start).norm());
            started = true;
            tPrev = t;
            xPrev = x;
            gPrev = gx;
        }
    };

    /// A run that draws on the search's step budget (maxSteps for all runs of one direction).
    RunResult budgeted(const InitialValueProblem &ivp, Observer &observer, RunControl *control = nullptr)
    {
        if (cancelled()) {
            RunResult r;
            r.status = RunStatus::Cancelled;
            r.message = "cancelled";
            return r;
        }
        if (m_stepsLeft <= 0) {
            RunResult r;
            r.status = RunStatus::MaxSteps;
            r.message = "the search used its maxSteps (" + std::to_string(m_def.maxSteps) + " steps)";
            return r;
        }
        m_solver.maxSteps = m_stepsLeft;
        RunResult r = integrate(m_system, m_solver, ivp, OutputDef{}, observer, control);
        m_stepsLeft -= r.stats.accepted + r.stats.rejected;
        if (r.status == RunStatus::MaxSteps)
            r.message = "the search used its maxSteps (" + std::to_string(m_def.maxSteps) + " steps)";
        return r;
    }

    /// X(t + σ s) from (t, x).
    std::optional<Vector> flow(double t, const Vector &x, double s)
    {
        if (t + m_sign * s == t)
            return x;
        LastSample last;
        InitialValueProblem ivp{t, t + m_sign * s, x};
        if (budgeted(ivp, last).status != RunStatus::Ok)
            return std::nullopt;
        return last.x;
    }

    /// The crossing in [t, t + σ span] from the sample (t, x) before it: safeguarded Newton on
    /// g(X(t + σ s)) = 0, whose s-derivative is ν·f.
    Return locate(double t, const Vector &x, double span)
    {
        Return r;
        double lo = 0, hi = span, s = 0.5 * span;
        Vector at = x;
        for (int it = 0; it < 40; ++it) {
            const auto moved = flow(t, x, s);
            if (!moved) {
                r.failure = "the run locating a crossing failed near t = " + formatNumber(t);
                return r;
            }
            at = *moved;
            const double gs = g(at);
            if (gs == 0)
                break;
            (gs < 0 ? lo : hi) = s;
            m_system.evaluate(t + m_sign * s, at, m_f);
            const double slope = m_f.dot(m_normal);
            double next = slope != 0 ? s - gs / slope : 0.5 * (lo + hi);
            if (!(next > lo && next < hi))
                next = 0.5 * (lo + hi);
            const bool done = std::abs(next - s) <= 4e-16 * (std::abs(t) + span) || hi - lo <= 4e-16 * std::abs(t);
            s = next;
            if (done)
                break;
        }
        const auto moved = flow(t, x, s);
        if (!moved) {
            r.failure = "the run locating a crossing failed near t = " + formatNumber(t);
            return r;
        }
        r.t = t + m_sign * s;
        r.x = *moved;
        return r;
    }

    const System &m_system;
    const ClosedOrbitDef &m_def;
    Vector m_anchor, m_normal;
    double m_sign;
    SolverDef m_solver;
    Vector m_f;
    std::int64_t m_stepsLeft = m_def.maxSteps;
    double m_radius = 0;
    const std::atomic<bool> *m_cancel;
};

/// The plane's flow with the divergence integral beside it: (x, y, L)' = (f(x, y), div f(x, y)),
/// div f = tr ∂f/∂X from the analytic Jacobian, else central differences (error ~ε^{2/3}·|f‴|).
class DivergenceFlow final : public System {
public:
    explicit DivergenceFlow(const System &plane) : m_plane(plane), m_x(2), m_f(2), m_plus(2), m_minus(2), m_J(2, 2) {}

    int dimension() const override { return 3; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override
    {
        m_x = x.head(2);
        m_plane.evaluate(t, m_x, m_f);
        dxdt.head(2) = m_f;
        dxdt[2] = divergence(t);
    }
    std::unique_ptr<System> clone() const override { return std::make_unique<DivergenceFlow>(m_plane); }

private:
    double divergence(double t) const
    {
        if (m_plane.hasJacobian()) {
            m_plane.jacobian(t, m_x, m_J);
            return m_J.trace();
        }
        double sum = 0;
        for (int j = 0; j < 2; ++j) {
            const double step = std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(m_x[j]));
            Vector at = m_x;
            at[j] = m_x[j] + step;
            m_plane.evaluate(t, at, m_plus);
            at[j] = m_x[j] - step;
            m_plane.evaluate(t, at, m_minus);
            sum += (m_plus[j] - m_minus[j]) / (2 * step);
        }
        return sum;
    }

    const System &m_plane;
    // Scratch of evaluate(), which is const: a DivergenceFlow is used on one thread (clone()).
    mutable Vector m_x, m_f, m_plus, m_minus;
    mutable Matrix m_J;
};

/// ln m = ∮ div f dt over one period of a planar cycle through point, integrated in the direction
/// sign in which the cycle attracts (so that the run stays on it): −1 gives ∫ from 0 to −T, whose
/// negative is the forward exponent. Nothing when the run fails.
std::optional<double> divergenceExponent(const System &plane, const ClosedOrbitDef &def, const Vector &point,
                                         double period, double sign)
{
    const DivergenceFlow flow(plane);
    Vector start(3);
    start << point[0], point[1], 0;
    LastSample last;
    const RunResult run =
        integrate(flow, orbitSolver(def), InitialValueProblem{def.t0, def.t0 + sign * period, start}, OutputDef{}, last);
    if (run.status != RunStatus::Ok || !std::isfinite(last.x[2]))
        return std::nullopt;
    return sign * last.x[2];
}

/// A unit vector in Σ (orthogonal to ν): the plane's tangent, else the axis least along ν made
/// orthogonal to it.
Vector sectionDirection(const Vector &normal)
{
    if (normal.size() == 2)
        return Vector((Vector(2) << -normal[1], normal[0]).finished());
    Eigen::Index k = 0;
    normal.cwiseAbs().minCoeff(&k);
    Vector d = -normal[k] * normal;
    d[k] += 1;
    return d / d.norm();
}

/// One direction's search: iterate the returns to the fixed point, then the multiplier there.
/// Σ starts through the seed; a run that does not come back to it within its chunk of time puts
/// Σ through where it ended (past the transient: a seed outside a cycle's range has no return).
ClosedOrbit search(const System &system, const Vector &seed, const ClosedOrbitDef &def, double sign,
                   const std::atomic<bool> *cancel)
{
    ClosedOrbit orbit;
    const int n = system.dimension();
    Vector f(n);
    system.evaluate(def.t0, seed, f);
    const double speed = f.norm();
    ReturnMap map(system, def, sign, cancel);
    map.anchorAt(def.t0, seed, def.sectionRadius);

    double t = def.t0, elapsed = 0, chunk = def.maxTime / 16;
    Vector x = seed, previous = seed;
    std::vector<double> along; // section coordinates (X − a)·τ of the plain iterates, for Aitken
    // The last starts (t, X) on this trajectory: a cycle that crosses Σ the same way m times a
    // period (a winding one, or far sheets in n > 2) closes on the start m returns back.
    std::vector<std::pair<double, Vector>> recent;
    while (orbit.returns < def.maxReturns) {
        if (recent.size() == 4)
            recent.erase(recent.begin());
        recent.emplace_back(t, x);
        const Return r = map.next(t, x, std::min(chunk, def.maxTime - elapsed));
        elapsed += std::abs(r.t - t);
        if (r.timedOut) {
            system.evaluate(r.t, r.x, f);
            if (f.norm() <= 1e-6 * speed) {
                orbit.message = "the trajectory converges to an equilibrium";
                return orbit;
            }
            if (elapsed >= def.maxTime * (1 - 1e-12)) {
                orbit.message = r.failure;
                return orbit;
            }
            map.anchorAt(r.t, r.x, def.sectionRadius);
            x = previous = r.x;
            t = r.t;
            along.clear();
            recent.clear();
            chunk *= 2;
            continue;
        }
        if (!r.failure.empty()) {
            orbit.message = r.failure;
            return orbit;
        }
        ++orbit.returns;
        const double distance = (r.x - x).norm();
        // A spiral closing in on a focus also returns ever closer: a closed orbit is a loop of
        // some size that its return misses by a tiny fraction of that size.
        if (r.extent <= 1e-6 * (1 + x.norm())) {
            orbit.message = "the returns converge to an equilibrium";
            return orbit;
        }
        auto closes = [&](const Vector &start, double gap) {
            return gap <= def.returnTolerance * (1 + start.norm()) && gap <= 1e-3 * r.extent;
        };
        for (std::size_t m = 1; m <= recent.size() && !orbit.found; ++m) {
            const auto &[tStart, start] = recent[recent.size() - m];
            const double gap = m == 1 ? distance : (r.x - start).norm();
            if (closes(start, gap)) {
                orbit.found = true;
                orbit.period = std::abs(r.t - tStart);
                orbit.point = r.x;
                orbit.returnDistance = gap;
                orbit.crossings = int(m);
                previous = recent[recent.size() - 1].second;
            }
        }
        if (orbit.found)
            break;
        system.evaluate(r.t, r.x, f);
        if (f.norm() <= 1e-9 * speed) {
            orbit.message = "the returns converge to an equilibrium";
            return orbit;
        }
        previous = x;
        x = r.x;
        t = r.t;
        // Returns that do not settle may hop between far sheets of Σ: put Σ through where the
        // trajectory is now, past its transient, and count only crossings near it (a tenth of
        // the last loop's size), where the cycle comes back and other sheets do not.
        if (orbit.returns % 32 == 0) {
            const double local = 0.1 * r.extent;
            map.anchorAt(t, x, def.sectionRadius > 0 ? std::min(def.sectionRadius, local) : local);
            along.clear();
            recent.clear();
            continue;
        }
        // In the plane Σ is a line and P is monotone: Aitken's Δ² on three iterates jumps to the
        // fixed point of a weakly attracting cycle, and to a repelling one the iterates leave.
        if (n != 2)
            continue;
        const Vector tangent = sectionDirection(map.normal());
        if (along.empty())
            along.push_back((previous - map.anchor()).dot(tangent));
        along.push_back((x - map.anchor()).dot(tangent));
        if (along.size() == 3) {
            const double d1 = along[1] - along[0], d2 = along[2] - along[1];
            const double ratio = d2 / d1;
            if (std::isfinite(ratio) && ratio > 0 && std::abs(1 - ratio) > 1e-3) {
                const Vector jumped = map.anchor() + (along[2] + d2 * ratio / (1 - ratio)) * tangent;
                if (def.sectionRadius <= 0 || (jumped - map.anchor()).norm() <= def.sectionRadius) {
                    x = jumped;
                    recent.clear();
                }
            }
            along.clear();
        }
    }
    if (!orbit.found) {
        orbit.message = "no closed orbit within " + std::to_string(def.maxReturns) + " returns";
        return orbit;
    }

    orbit.message = "closed after " + std::to_string(orbit.returns) + " returns";
    if (n == 2)
        return orbit; // its multiplier is the divergence integral (findClosedOrbit)
    // The multiplier by a central difference of P along Σ through the fixed point.
    const Vector &normal = map.normal();
    Vector d = n == 2 ? sectionDirection(normal) : Vector(orbit.point - previous);
    d -= d.dot(normal) * normal;
    if (!(d.norm() > 0))
        d = sectionDirection(normal);
    d.normalize();
    const double delta = def.multiplierStep * (1 + orbit.point.norm());
    // P^m: the return to the same sheet of Σ, m crossings on.
    auto returned = [&](Vector from) -> std::optional<Vector> {
        for (int k = 0; k < orbit.crossings; ++k) {
            const Return r = map.next(t, from, def.maxTime);
            if (!r.failure.empty())
                return std::nullopt;
            from = r.x;
        }
        return from;
    };
    const auto plus = returned(orbit.point + delta * d);
    const auto minus = returned(orbit.point - delta * d);
    if (!plus || !minus) {
        orbit.message = "closed; its neighbours at " + formatNumber(delta) + " do not return, multiplier unknown";
        orbit.multiplier = std::numeric_limits<double>::quiet_NaN();
        return orbit;
    }
    orbit.multiplier = (*plus - *minus).dot(d) / (2 * delta);
    return orbit;
}

} // namespace

ClosedOrbit findClosedOrbit(const System &system, const Vector &seed, const ClosedOrbitDef &def,
                            const std::atomic<bool> *cancel)
{
    ClosedOrbit orbit;
    const int n = system.dimension();
    if (seed.size() != n) {
        orbit.message = "seed: has " + std::to_string(seed.size()) + " components, the field has " + std::to_string(n);
        return orbit;
    }
    if (!seed.allFinite()) {
        orbit.message = "seed: must be finite";
        return orbit;
    }
    if (!(def.maxTime > 0) || def.maxReturns < 1 || !(def.tolerance > 0) || !(def.returnTolerance > 0)
        || !(def.multiplierStep > 0) || !(def.neutralBand >= 0) || !(def.escapeRadius > 0) || def.maxSteps < 1) {
        orbit.message = "ClosedOrbitDef: maxTime, maxReturns, tolerance, returnTolerance, multiplierStep, "
                        "escapeRadius and maxSteps must be positive";
        return orbit;
    }
    Vector f(n);
    system.evaluate(def.t0, seed, f);
    if (!f.allFinite() || f.norm() <= 1e-14 * (1 + seed.norm())) {
        orbit.message = "the seed is an equilibrium (or f is not finite there): no section through it";
        return orbit;
    }

    orbit = search(system, seed, def, +1, cancel);
    const bool stopped = cancel != nullptr && cancel->load();
    if (!orbit.found && def.backward && !stopped) {
        const std::string forward = orbit.message;
        ClosedOrbit reversed = search(system, seed, def, -1, cancel);
        if (reversed.found) {
            orbit = std::move(reversed);
            orbit.foundBackward = true;
            // The backward return map is the inverse of the forward one.
            orbit.multiplier = 1 / orbit.multiplier;
            orbit.message = "forward: " + forward + "; backward: " + orbit.message;
        } else {
            orbit.message = "forward: " + forward + "; backward: " + reversed.message;
        }
    }
    if (!orbit.found)
        return orbit;
    if (n == 2) {
        // A difference of returns is rounding for a strongly attracting cycle (−8e-12 where m is
        // 2e-17): in the plane m is exp ∮ div f dt, integrated where the cycle attracts.
        if (const auto exponent =
                divergenceExponent(system, def, orbit.point, orbit.period, orbit.foundBackward ? -1 : +1)) {
            orbit.logMultiplier = *exponent;
            orbit.multiplier = std::exp(*exponent);
            orbit.multiplierMethod = "divergence integral";
        } else {
            orbit.multiplier = orbit.logMultiplier = std::numeric_limits<double>::quiet_NaN();
            orbit.multiplierMethod = "divergence integral";
            orbit.message += "; the run along the cycle failed, multiplier unknown";
        }
    }
    if (orbit.multiplierMethod.empty()) {
        orbit.multiplierMethod = "finite difference";
        orbit.logMultiplier = std::log(std::abs(orbit.multiplier));
    }
    const double lm = orbit.logMultiplier;
    orbit.stability = std::isnan(lm)                       ? OrbitStability::Neutral
                      : lm < std::log1p(-def.neutralBand)  ? OrbitStability::Attracting
                      : lm > std::log1p(def.neutralBand)   ? OrbitStability::Repelling
                                                           : OrbitStability::Neutral;

    OutputDef output;
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.frameInterval = orbit.period / 400;
    integrate(system, orbitSolver(def), InitialValueProblem{def.t0, def.t0 + orbit.period, orbit.point}, output, orbit.cycle);
    return orbit;
}

} // namespace fieldlab
