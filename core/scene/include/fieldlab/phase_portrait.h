#pragma once
// The phase-plane layers of a scene: nullclines, equilibria, saddle manifolds and the periods of
// closed orbits through the seeds. Computed once for a scene's field and view (off the UI thread in
// the window, in solveForDisplay for the CLI) and drawn by SceneRenderer over the trajectories.

#include "fieldlab/closed_orbit.h"
#include "fieldlab/equilibria.h"
#include "fieldlab/nullclines.h"
#include "fieldlab/scene.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

/// Which layers to compute.
struct PhaseRequest {
    bool nullclines = false;
    bool equilibria = false;
    bool manifolds = false; ///< implies the equilibria (the saddles)
    bool periods = false;

    /// The layers a scene shows (ShowDef).
    static PhaseRequest shownBy(const ShowDef &show) { return {show.nullclines, show.equilibria, show.manifolds, show.periods}; }
    bool any() const { return nullclines || equilibria || manifolds || periods; }
};

struct PhasePortrait {
    std::optional<std::array<Nullcline, 2>> nullclines; ///< f_i = 0, f_j = 0 of the drawn components
    std::vector<Equilibrium> equilibria;                ///< in the view, isolated
    std::vector<Polyline> equilibriumCurves;            ///< curves of equilibria in (X_i, X_j)
    bool equilibriaSearched = false;
    std::vector<SaddleManifolds> manifolds;             ///< one per saddle of equilibria
    /// Per seed: the period of the closed orbit its trajectory settles on, NaN where none was found.
    std::vector<double> periods;
    std::string message; ///< what could not be computed, in words ("" when all went well)
};

/// Computes the requested layers of scene's field in its view. Never throws: a failure leaves that
/// layer empty and says why in message. Particle scenes get nothing (and a message). *cancel set
/// from another thread ends the work soon after (the result is then incomplete).
PhasePortrait computePhasePortrait(const System &field, const Scene &scene, const PhaseRequest &request,
                                   const std::atomic<bool> *cancel = nullptr);

/// "saddle  λ = 1, −1" for a tooltip: the kind and the eigenvalues (3 significant digits), then on a
/// second line the evidence of a kind decided by the nonlinear terms.
std::string describeEquilibrium(const Equilibrium &e);

} // namespace fieldlab
