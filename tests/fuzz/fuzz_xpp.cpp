// libFuzzer target: the .ode reader, on the bytes of a file. An .ode file is untrusted input like a
// scene: anything may be refused (XppError, naming a line), but nothing may crash, leak or hang.
// An accepted file's scene must load again from its JSON, and where it can be written back as .ode
// the text must import to the same scene (the round trip is exact) and its field must run.

#include "fuzz_run.h"

#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/xpp_file.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

using namespace fieldlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    Scene scene;
    try {
        scene = importXpp(text).scene;
    } catch (const XppError &) {
        return 0;
    }
    const std::string json = serializeScene(scene);
    try {
        (void)parseScene(json);
    } catch (const SceneError &) {
        __builtin_trap(); // importXpp returns only what parseScene accepts
    }
    std::string ode;
    try {
        ode = exportXpp(scene);
    } catch (const std::invalid_argument &) {
        ode.clear(); // a formula XPPAUT cannot say (?:, rint): refused, said why
    }
    if (!ode.empty()) {
        try {
            if (serializeScene(importXpp(ode).scene) != json)
                __builtin_trap(); // the round trip must be exact
        } catch (const XppError &) {
            __builtin_trap(); // what exportXpp writes, importXpp reads
        }
    }
    const auto system = buildSystem(scene.field);
    if (scene.seeds.empty() || scene.integrators.empty() || system->dimension() > 16)
        return 0;
    fuzz::runAFewSteps(*system, scene, scene.seeds.front());
    return 0;
}
