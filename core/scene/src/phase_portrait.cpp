#include "fieldlab/phase_portrait.h"

#include <algorithm>
#include <cstdio>
#include <exception>

namespace fieldlab {

namespace {

/// The drawn plane of a scene in a definition of the core (equilibria, nullclines): its axes, its
/// view, the hidden components held at the first seed's values, f at t0.
template <class Def> Def planeOf(const Scene &scene, int n)
{
    Def def;
    def.xIndex = scene.view.axes[0];
    def.yIndex = scene.view.axes[1];
    def.xMin = scene.view.x[0];
    def.xMax = scene.view.x[1];
    def.yMin = scene.view.y[0];
    def.yMax = scene.view.y[1];
    if (!scene.seeds.empty() && int(scene.seeds.front().size()) == n)
        def.held = Eigen::Map<const Vector>(scene.seeds.front().data(), n);
    def.t = scene.time.t0;
    return def;
}

bool cancelled(const std::atomic<bool> *cancel) { return cancel != nullptr && cancel->load(); }

std::string compact(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", v);
    return buffer;
}

} // namespace

std::string describeEquilibrium(const Equilibrium &e)
{
    std::string text = std::string(equilibriumKindName(e.kind)) + "  λ = ";
    for (Eigen::Index k = 0; k < e.eigenvalues.size(); ++k) {
        const std::complex<double> l = e.eigenvalues[k];
        if (k > 0)
            text += ", ";
        text += compact(l.real());
        if (l.imag() != 0)
            text += (l.imag() > 0 ? " + " : " - ") + compact(std::abs(l.imag())) + "i";
    }
    if (!e.evidence.empty())
        text += "\n" + e.evidence; // how a kind the eigenvalues leave open was decided
    return text;
}

PhasePortrait computePhasePortrait(const System &field, const Scene &scene, const PhaseRequest &request,
                                   const std::atomic<bool> *cancel)
{
    PhasePortrait portrait;
    if (!request.any())
        return portrait;
    // A particle state is 4N components of which the view draws two positions: its "phase plane"
    // would be a slice through a huge space, and the searches cost N² per evaluation.
    if (std::holds_alternative<ParticlesDef>(scene.field)) {
        portrait.message = "phase-plane layers are not computed for particle scenes";
        return portrait;
    }
    const int n = field.dimension();
    if (n < 2 || std::max(scene.view.axes[0], scene.view.axes[1]) >= n) {
        portrait.message = "the view's axes are not components of the field";
        return portrait;
    }
    std::vector<std::string> problems;
    if (request.nullclines && !cancelled(cancel)) {
        try {
            portrait.nullclines = findNullclines(field, planeOf<NullclineDef>(scene, n));
        } catch (const std::exception &e) {
            problems.push_back(std::string("nullclines: ") + e.what());
        }
    }
    if ((request.equilibria || request.manifolds) && !cancelled(cancel)) {
        try {
            const EquilibriumSearchDef def = planeOf<EquilibriumSearchDef>(scene, n);
            EquilibriumSet set = findEquilibriumSet(field, def);
            portrait.equilibria = std::move(set.isolated);
            portrait.equilibriumCurves = std::move(set.curves);
            if (set.wholeView)
                problems.push_back("equilibria: f vanishes on the whole view");
            else if (set.area)
                problems.push_back("equilibria: f vanishes on a part of the view");
            portrait.equilibriaSearched = true;
        } catch (const std::exception &e) {
            problems.push_back(std::string("equilibria: ") + e.what());
        }
    }
    if (request.manifolds) {
        // Long enough to leave the view from most saddles, bounded so that a slow one cannot hang.
        ManifoldDef def;
        def.duration = std::clamp(std::abs(scene.time.t1 - scene.time.t0), 5.0, 50.0);
        for (const Equilibrium &e : portrait.equilibria)
            if (e.kind == EquilibriumKind::Saddle && !cancelled(cancel))
                portrait.manifolds.push_back(traceManifolds(field, e, def, scene.time.t0));
    }
    if (request.periods) {
        ClosedOrbitDef def;
        def.t0 = scene.time.t0;
        def.maxTime = 200;
        def.maxSteps = 200'000;
        // Crossings of the section beyond the view's size belong to other sheets of the trajectory.
        def.sectionRadius = std::hypot(scene.view.x[1] - scene.view.x[0], scene.view.y[1] - scene.view.y[0]);
        for (const auto &seed : scene.seeds) {
            double period = std::numeric_limits<double>::quiet_NaN();
            if (int(seed.size()) == n && !cancelled(cancel)) {
                const ClosedOrbit orbit = findClosedOrbit(field, Eigen::Map<const Vector>(seed.data(), n), def, cancel);
                if (orbit.found)
                    period = orbit.period;
            }
            portrait.periods.push_back(period);
        }
    }
    for (const std::string &p : problems)
        portrait.message += (portrait.message.empty() ? "" : "; ") + p;
    return portrait;
}

} // namespace fieldlab
