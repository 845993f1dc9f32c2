// libFuzzer target: the scene loader, on the bytes of a file. A scene is untrusted input: anything
// may be refused (SceneError, with a path), but nothing may crash, leak, hang or use memory past
// the file's bounds. An accepted scene must write back to text that loads again, must build its
// field, and its first integrator must run a few steps from its first seed.

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

using namespace fieldlab;

namespace {

struct NullObserver final : Observer {
    void onSample(double, const Vector &) override {}
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    Scene scene;
    try {
        scene = parseScene(text);
    } catch (const SceneError &) {
        return 0;
    }
    // Accepted: the round trip must be accepted too (serializeScene writes what parseScene reads).
    const std::string again = serializeScene(scene);
    try {
        (void)parseScene(again);
    } catch (const SceneError &) {
        __builtin_trap(); // a scene that loads but whose saved form does not
    }
    const auto system = buildSystem(scene.field); // throws only for what parseScene refuses
    const auto states = initialStates(scene);
    if (states.empty() || scene.integrators.empty() || system->dimension() > 16)
        return 0;
    for (const auto &x : states)
        if (int(x.size()) != system->dimension())
            __builtin_trap(); // parseScene checks every seed's dimension
    InitialValueProblem ivp;
    ivp.t0 = scene.time.t0;
    ivp.t1 = scene.time.t1;
    ivp.x0 = Eigen::Map<const Vector>(states.front().data(), Eigen::Index(states.front().size()));
    SolverDef def = scene.integrators.front().solver;
    def.maxSteps = std::min<std::int64_t>(def.maxSteps, 50);
    NullObserver observer;
    (void)integrate(*system, def, ivp, {}, observer);
    return 0;
}
