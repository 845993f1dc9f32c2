#include "problems.h"

#include "fieldlab/presets.h"
#include "stiff_references.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace fieldlab::bench {

namespace {

/// 10^from … 10^to with perDecade points per decade, both ends included: whole powers come out
/// exact (1e-7 is 1e-7), so that the targets' tolerances are points of the sweeps.
std::vector<double> decades(int from, int to, int perDecade)
{
    std::vector<double> values;
    for (int i = 0; i <= (from - to) * perDecade; ++i)
        values.push_back(std::pow(10.0, from - double(i) / perDecade));
    return values;
}

std::vector<int> doublings(int from, int count)
{
    std::vector<int> values;
    for (int i = 0; i < count; ++i)
        values.push_back(from << i);
    return values;
}

double maxAbsError(const ProblemInfo &p, const double *y)
{
    double e = 0;
    for (int i = 0; i < p.dimension(); ++i)
        e = std::max(e, std::abs(y[i] - p.reference[i]));
    return e;
}

/// The distance between the start and the end point of the orbit in the plane (x, y): what
/// "closing error" means for the Arenstorf orbit.
double closingError(const ProblemInfo &p, const double *y)
{
    return std::hypot(y[0] - p.reference[0], y[1] - p.reference[1]);
}

double maxRelativeError(const ProblemInfo &p, const double *y)
{
    double e = 0;
    for (int i = 0; i < p.dimension(); ++i)
        e = std::max(e, std::abs(y[i] - p.reference[i]) / std::abs(p.reference[i]));
    return e;
}

double relativeErrorOfFirst(const ProblemInfo &p, const double *y)
{
    return std::abs(y[0] - p.reference[0]) / std::abs(p.reference[0]);
}

} // namespace

const ProblemInfo &Rotation::info()
{
    static const ProblemInfo p = [] {
        ProblemInfo i;
        i.id = ProblemId::Rotation;
        i.name = "rotation";
        i.description = "(−y, x) from (1, 0) over one period t = 2π";
        i.presetValues = {{"omega", Rotation::omega}};
        i.y0 = {1, 0};
        i.t1 = 2 * std::numbers::pi;
        i.errorName = "max |y − exact|";
        i.referenceSource = "exact: (cos t, sin t); at t = 2π the start (1, 0)";
        i.reference = {std::cos(i.t1), std::sin(i.t1)};
        i.error = maxAbsError;
        i.rhs = rhs;
        i.jacobian = jacobian;
        i.stepCounts = doublings(32, 12); // 32 … 65536 steps per period
        // A seed's run in the window is often this short: the fixed cost of a call decides.
        i.shortStepCounts = doublings(1, 7); // 1 … 64 steps per period
        i.tolerances = decades(-3, -11, 2);
        return i;
    }();
    return p;
}

const ProblemInfo &Arenstorf::info()
{
    static const ProblemInfo p = [] {
        ProblemInfo i;
        i.id = ProblemId::Arenstorf;
        i.name = "arenstorf";
        i.description = "restricted three-body orbit, μ = 0.012277471, one period T = 17.06521656…";
        i.presetValues = {{"mu", mu}};
        i.y0 = {0.994, 0, 0, -2.00158510637908252240537862224};
        i.t1 = period;
        i.errorName = "closing error ‖(x, y)(T) − (x, y)(0)‖₂";
        i.referenceSource = "the orbit is periodic: y(T) = y0 (Hairer, Nørsett & Wanner, Solving ODE I, §II.0)";
        i.reference = i.y0;
        i.error = closingError;
        i.rhs = rhs;
        i.jacobian = jacobian;
        i.stepCounts = doublings(4000, 8); // 4000 … 512000 steps
        i.tolerances = decades(-3, -12, 2); // to 1e-12: dop853's range
        i.firstStep = 1e-3;
        return i;
    }();
    return p;
}

const ProblemInfo &VdpolTestset::info()
{
    static const ProblemInfo p = [] {
        ProblemInfo i;
        i.id = ProblemId::VdpolTestset;
        i.name = "vdpol-testset";
        i.description = "Van der Pol, y2' = ((1 − y1²) y2 − y1)/ε, ε = 1e-6, from (2, 0) to t = 2";
        i.presetValues = {{"eps", eps}};
        i.y0 = {2, 0};
        i.t1 = 2;
        i.stiff = true;
        i.errorName = "max_i |y_i − ref_i| / |ref_i|";
        // The test set integrates exactly this scaling (not the μ-scaled form with y2' = μ²(…)).
        i.referenceSource = "Test Set for IVP Solvers (Mazzia & Magherini, Bari), problem VDPOL, "
                            "y(2) by RADAU at rtol = atol = h0 = 1.1e-18 in extended precision (uround 1.01e-19)";
        i.reference = {kVdpolTestsetEnd.begin(), kVdpolTestsetEnd.end()};
        i.error = maxRelativeError;
        i.rhs = rhs;
        i.jacobian = jacobian;
        i.tolerances = decades(-2, -10, 2);
        return i;
    }();
    return p;
}

const ProblemInfo &Robertson::info()
{
    static const ProblemInfo p = [] {
        ProblemInfo i;
        i.id = ProblemId::Robertson;
        i.name = "robertson";
        i.description = "Robertson's kinetics (k = 0.04, 3e7, 1e4) from (1, 0, 0) to t = 1e11";
        i.presetValues = {{"k1", k1}, {"k2", k2}, {"k3", k3}};
        i.y0 = {1, 0, 0};
        i.t1 = 1e11;
        i.stiff = true;
        i.errorName = "|y1 − ref1| / ref1";
        i.referenceSource = "Test Set for IVP Solvers (Mazzia & Magherini, Bari), problem ROBER, y(1e11)";
        i.reference = {kRobertsonEnd.begin(), kRobertsonEnd.end()};
        i.error = relativeErrorOfFirst;
        i.rhs = rhs;
        i.jacobian = jacobian;
        i.tolerances = decades(-2, -10, 2);
        i.atolOverRtol = 1e-4; // rtol = 1e-6 goes with atol = 1e-10, as in the issue
        return i;
    }();
    return p;
}

const std::vector<const ProblemInfo *> &allProblems()
{
    static const std::vector<const ProblemInfo *> list = {&Rotation::info(), &Arenstorf::info(),
                                                          &VdpolTestset::info(), &Robertson::info()};
    return list;
}

std::vector<std::string> checkPresets()
{
    std::vector<std::string> lines;
    for (const ProblemInfo *p : allProblems()) {
        const auto preset = makePreset(p->name, p->presetValues);
        const int n = p->dimension();
        Vector x(n), fPreset(n), fOwn(n);
        Matrix jPreset(n, n), jOwn(n, n);
        double worstF = 0, worstJ = 0;
        for (int k = 0; k < 4; ++k) {
            // The initial state, then states off it in every component (Robertson's y2 = 0 included).
            for (int i = 0; i < n; ++i)
                x[i] = p->y0[i] * (1 - 0.07 * k) + 0.013 * k * (i + 1) * (i % 2 == 0 ? 1 : -1);
            preset->evaluate(0, x, fPreset);
            p->rhs(0, x.data(), fOwn.data());
            preset->jacobian(0, x, jPreset);
            p->jacobian(0, x.data(), JacobianView{jOwn.data(), 1, n}); // Eigen is column-major
            auto relative = [](double a, double b) {
                return a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b));
            };
            for (int i = 0; i < n; ++i) {
                worstF = std::max(worstF, relative(fPreset[i], fOwn[i]));
                for (int j = 0; j < n; ++j)
                    worstJ = std::max(worstJ, relative(jPreset(i, j), jOwn(i, j)));
            }
        }
        char line[200];
        if (worstF == 0 && worstJ == 0)
            std::snprintf(line, sizeof line, "%s: f and J identical to the preset's at 4 states", p->name.c_str());
        else
            std::snprintf(line, sizeof line, "%s: DIFFERS from the preset: f by %.2e, J by %.2e (relative)",
                          p->name.c_str(), worstF, worstJ);
        lines.emplace_back(line);
    }
    return lines;
}

} // namespace fieldlab::bench
