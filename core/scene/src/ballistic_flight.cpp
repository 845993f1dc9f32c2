#include "fieldlab/ballistic_flight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

/// One flight of one particle's height: from time t at height y with vertical velocity vy; or,
/// resting, on the floor from t on.
struct Flight {
    double t, y, vy;
    bool resting = false;
};

/// The time until height d above the floor (d ≥ 0) falls to 0 under gy, moving at vy: the first
/// root τ ≥ 0 of d + vy τ + gy τ²/2 = 0, or kNever. Written without cancellation: for vy < 0,
/// τ = 2d / (√(vy² − 2 gy d) − vy); for vy ≥ 0, τ = (vy + √(vy² − 2 gy d)) / (−gy).
double timeToFloor(double d, double vy, double gy)
{
    const double discriminant = vy * vy - 2 * gy * d;
    if (discriminant < 0)
        return kNever; // pushed back up before it reaches the floor (gy > 0)
    if (vy < 0)
        return 2 * d / (std::sqrt(discriminant) - vy);
    return gy < 0 ? (vy + std::sqrt(discriminant)) / -gy : kNever;
}

struct Gravity {
    double gx = 0, gy = 0;
    const GroundDef *ground = nullptr;
};

Gravity gravityOf(const ParticlesDef &def)
{
    Gravity g;
    for (const EffectDef &effect : def.effects) {
        if (const auto *gravity = std::get_if<GravityDef>(&effect)) {
            g.gx += gravity->g[0];
            g.gy += gravity->g[1];
        } else if (const auto *ground = std::get_if<GroundDef>(&effect)) {
            g.ground = ground;
        }
    }
    return g;
}

/// The flights of one particle starting at height y, vertical velocity vy, at t0, up to t1.
std::vector<Flight> flightsOf(double y, double vy, const Gravity &g, double t0, double t1)
{
    std::vector<Flight> flights{{t0, y, vy}};
    if (g.ground == nullptr)
        return flights;
    const double floor = g.ground->y, e = g.ground->restitution;
    const double shortest = 1e-12 * (t1 - t0);
    double t = t0;
    for (std::size_t k = 0; k < kMaxImpacts; ++k) {
        const double tau = timeToFloor(std::max(0.0, y - floor), vy, g.gy);
        if (!(t + tau <= t1))
            break;
        const double tb = t + tau;
        const double vb = vy + g.gy * tau; // ≤ 0: it meets the floor going down
        const double up = vb < 0 ? -e * vb : vb;
        // The next flight, if it falls back (gy < 0), lasts f = 2 up / |gy|; those after it e f,
        // e² f, …: the impacts accumulate at tb + f / (1 − e), and the particle rests from there.
        const double f = g.gy < 0 ? 2 * up / -g.gy : kNever;
        if (f <= shortest || (e < 1 && f / (1 - e) <= shortest)) {
            const double rest = e < 1 ? tb + f / (1 - e) : tb;
            if (rest <= t1)
                flights.push_back({rest, floor, 0, true});
            break;
        }
        flights.push_back({tb, floor, up});
        t = tb;
        y = floor;
        vy = up;
    }
    return flights;
}

/// Height and vertical velocity at t on its flights (t within them).
void heightAt(const std::vector<Flight> &flights, const Gravity &g, double t, double &y, double &vy)
{
    auto it = std::upper_bound(flights.begin(), flights.end(), t, [](double a, const Flight &f) { return a < f.t; });
    const Flight &f = it == flights.begin() ? flights.front() : *(it - 1);
    if (f.resting) {
        y = f.y;
        vy = 0;
        return;
    }
    const double tau = t - f.t;
    y = f.y + f.vy * tau + 0.5 * g.gy * tau * tau;
    vy = f.vy + g.gy * tau;
    if (g.ground != nullptr)
        y = std::max(y, g.ground->y); // rounding just before an impact
}

} // namespace

bool hasBallisticClosedForm(const ParticlesDef &def)
{
    int grounds = 0;
    for (const EffectDef &effect : def.effects) {
        if (std::holds_alternative<GroundDef>(effect))
            ++grounds;
        else if (!std::holds_alternative<GravityDef>(effect))
            return false;
    }
    return grounds <= 1 && !def.particles.empty() && def.dimension == 2; // the plane's closed form only
}

std::vector<std::vector<double>> ballisticImpacts(const ParticlesDef &def, const std::vector<double> &x0, double t0, double t1)
{
    const std::size_t n = def.particles.size();
    std::vector<std::vector<double>> impacts(n);
    if (!hasBallisticClosedForm(def) || x0.size() != 4 * n || !(t0 < t1))
        return impacts;
    const Gravity g = gravityOf(def);
    for (std::size_t i = 0; i < n; ++i) {
        if (def.particles[i].fixed)
            continue;
        const std::vector<Flight> flights = flightsOf(x0[2 * i + 1], x0[2 * n + 2 * i + 1], g, t0, t1);
        for (std::size_t k = 1; k < flights.size(); ++k)
            impacts[i].push_back(flights[k].t);
    }
    return impacts;
}

Trajectory ballisticFlight(const ParticlesDef &def, const std::vector<double> &x0, double t0, double t1, double interval)
{
    const std::size_t n = def.particles.size();
    if (!hasBallisticClosedForm(def) || x0.size() != 4 * n || !(t0 < t1) || !(interval > 0))
        return {};
    const Gravity g = gravityOf(def);
    std::vector<std::vector<Flight>> flights(n);
    std::vector<double> times;
    const auto frames = std::size_t(std::ceil((t1 - t0) / interval));
    for (std::size_t k = 0; k < frames; ++k)
        times.push_back(t0 + double(k) * interval);
    times.push_back(t1);
    for (std::size_t i = 0; i < n; ++i)
        if (!def.particles[i].fixed) {
            flights[i] = flightsOf(x0[2 * i + 1], x0[2 * n + 2 * i + 1], g, t0, t1);
            for (std::size_t k = 1; k < flights[i].size(); ++k)
                times.push_back(flights[i][k].t); // the corners of the curve
        }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());

    Trajectory curve;
    curve.dimension = int(4 * n);
    Vector state(Eigen::Index(4 * n));
    for (const double t : times) {
        const double tau = t - t0;
        for (std::size_t i = 0; i < n; ++i) {
            const auto px = Eigen::Index(2 * i), vx = Eigen::Index(2 * n + 2 * i);
            if (def.particles[i].fixed) { // pinned: the state it was given
                state[px] = x0[2 * i];
                state[px + 1] = x0[2 * i + 1];
                state[vx] = x0[2 * n + 2 * i];
                state[vx + 1] = x0[2 * n + 2 * i + 1];
                continue;
            }
            // Across: no impact changes it, a parabola under gx alone.
            state[px] = x0[2 * i] + x0[2 * n + 2 * i] * tau + 0.5 * g.gx * tau * tau;
            state[vx] = x0[2 * n + 2 * i] + g.gx * tau;
            double y = 0, vy = 0;
            heightAt(flights[i], g, t, y, vy);
            state[px + 1] = y;
            state[vx + 1] = vy;
        }
        curve.onSample(t, state);
    }
    return curve;
}

} // namespace fieldlab
