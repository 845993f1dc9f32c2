#include "widgets/flow_controller.h"

#include "fieldlab/scene_file.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// The parts of scene the flows are seeded from, as its file: equal texts, the same flows.
std::string seedingKey(const Scene &scene)
{
    Scene key;
    key.field = scene.field;
    key.view = scene.view;
    key.time.t0 = scene.time.t0;
    key.show.flow = scene.show.flow;
    if (key.show.flow)
        key.show.flow->h = 0; // a new step keeps the tracers (setStep)
    try {
        return serializeScene(key);
    } catch (const std::exception &) {
        return {};
    }
}

} // namespace

QString FlowController::update(const Scene &scene)
{
    if (!scene.show.flow) {
        m_flows.clear();
        m_key.clear();
        return {};
    }
    const std::string key = seedingKey(scene);
    if (key == m_key && !key.empty() && m_flows.size() == scene.show.flow->methods.size()) {
        for (TracerFlow &flow : m_flows) {
            const double h = sceneFlowStep(scene, flow.setup().method);
            if (h != flow.setup().h)
                flow.setStep(h);
        }
        return {};
    }
    m_key = key;
    try {
        m_flows = sceneFlows(scene);
    } catch (const std::exception &e) {
        m_flows.clear();
        return QString::fromUtf8(e.what());
    }
    return {};
}

void FlowController::advanceTo(const Scene &scene, double t)
{
    if (std::isnan(t))
        t = flowStillTime(scene);
    for (TracerFlow &flow : m_flows) {
        const double h = flow.setup().h;
        const double lifetime = double(flow.lifetimeSteps()) * h;
        if (t < flow.time() - 0.5 * h || t - flow.time() > lifetime)
            flow.restartAt(std::max(scene.time.t0, t - lifetime));
        flow.advanceTo(t);
    }
}

std::vector<const TracerFlow *> FlowController::flows() const
{
    std::vector<const TracerFlow *> out;
    for (const TracerFlow &flow : m_flows)
        out.push_back(&flow);
    return out;
}

FlowDef FlowController::defaultFlow(const Scene &scene)
{
    FlowDef def;
    def.methods.clear();
    for (const IntegratorDef &row : scene.integrators) {
        const std::string &m = row.solver.method;
        if (row.enabled && !isAdaptive(row.solver) && !flowMethodProblem(m) &&
            std::find(def.methods.begin(), def.methods.end(), m) == def.methods.end() &&
            def.methods.size() < kMaxFlowMethods)
            def.methods.push_back(m);
    }
    if (def.methods.empty())
        def.methods = {"rk4"};
    return def;
}

} // namespace fieldlab
