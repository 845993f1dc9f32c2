#pragma once
// The window's flow mode (View ▸ Flow): the scene's tracer flows (tracer_flow.h), kept in step
// with the scene — rebuilt when the field, the view or show.flow change, given the new step when
// an integrator's h slider moves (the flows whose h follows it) — and advanced with the
// animation's time.

#include "fieldlab/tracer_flow.h"

#include <QString>

#include <string>
#include <vector>

namespace fieldlab {

class FlowController {
public:
    /// Follows scene: the flows again when what they are seeded from changed, the step of each
    /// flow set to sceneFlowStep otherwise (positions kept). Returns the error when the flows
    /// cannot be built ("" when they can or the scene shows none); the flows are then none.
    QString update(const Scene &scene);
    /// Advances the flows to animation time t (NaN: flowStillTime). Behind their time, or more
    /// than a lifetime ahead, they are seeded again a lifetime before t and stepped to it.
    void advanceTo(const Scene &scene, double t);
    /// What the renderer draws (RenderInput::flows).
    std::vector<const TracerFlow *> flows() const;
    bool empty() const { return m_flows.empty(); }

    /// The flow View ▸ Flow turns on in scene: the methods of its enabled fixed-step integrators
    /// that flow mode takes (the first kMaxFlowMethods), rk4 when there is none.
    static FlowDef defaultFlow(const Scene &scene);

private:
    std::vector<TracerFlow> m_flows;
    std::string m_key; ///< what the flows were seeded from (field, view, show.flow, t0) as text
};

} // namespace fieldlab
