// libFuzzer target: the scene loader, on the bytes of a file. A scene is untrusted input: anything
// may be refused (SceneError, with a path), but nothing may crash, leak, hang or use memory past
// the file's bounds. An accepted scene must write back to text that loads again, must build its
// field, and its first integrator must run a few steps from its first seed.

#include "fuzz_run.h"

#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"

#include <cstddef>
#include <cstdint>
#include <string>

using namespace fieldlab;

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
    fuzz::runAFewSteps(*system, scene, states.front());
    return 0;
}
