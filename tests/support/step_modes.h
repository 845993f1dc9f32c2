#pragma once
// The course's table of step modes (issue 15, "the same defaults everywhere"), for the suites that
// hold the scene files and the CLI to it: bs23, dopri5 and radau5 are adaptive unless told
// otherwise, the others fixed; radau5, bdf and adams have no fixed-step mode, the multistep ab4 and abm4 no adaptive one. Stated here, not taken from the
// code under test, so that a changed rule fails.

#include "method_theory.h"

#include <string>
#include <vector>

namespace fieldlab::testing {

/// What a row expects: loaded, or refused for one of the reasons of the one rule.
enum class StepExpect { Loads, StepMissing, ToleranceWithoutStep, NoFixedMode, FixedWithoutStep, NoAdaptiveMode };

/// One method × what the integrator says about its step, in both spellings.
struct StepCase {
    std::string method;
    std::string what;      ///< the row's name: "tolerance only"
    std::string sceneKeys; ///< members after "method": `, "h": 0.05`
    std::string options;   ///< the same on the command line: "--h 0.05"; "-" where it has no spelling
    std::string toleranceOption; ///< the tolerance option given first ("--tol", "--atol"), for messages
    StepExpect expect = StepExpect::Loads;
    bool adaptive = false; ///< when it loads
    double h = 0;          ///< when it loads
};

inline std::vector<StepCase> stepCases()
{
    struct Mode {
        std::string method;
        bool adaptiveByDefault;
        bool hasFixedMode;
        bool hasAdaptiveMode;
    };
    // Every method of method_theory.h (which test_stability_function holds to the catalogue): the
    // embedded estimates are adaptive by default.
    std::vector<Mode> modes;
    for (const MethodTheory &t : methodTheories())
        // A method without a fixed-step mode (radau5, the variable-order bdf and adams) is adaptive
        // only; the fixed-step multistep methods (ab4, abm4) have no adaptive mode.
        modes.push_back({t.name, t.embedded || !t.fixedMode, t.fixedMode,
                         t.kind != MethodTheory::Kind::Multistep || !t.fixedMode});
    std::vector<StepCase> cases;
    for (const Mode &m : modes) {
        const bool byDefault = m.adaptiveByDefault;
        const StepExpect fixedFails = m.hasFixedMode ? StepExpect::Loads : StepExpect::NoFixedMode;
        const StepExpect fixedNoStep = m.hasFixedMode ? StepExpect::FixedWithoutStep : StepExpect::NoFixedMode;
        const StepExpect adaptiveAsked = m.hasAdaptiveMode ? StepExpect::Loads : StepExpect::NoAdaptiveMode;
        auto add = [&](const char *what, const char *keys, const char *options, const char *tolerance,
                       StepExpect expect, bool adaptive, double h) {
            cases.push_back({m.method, what, keys, options, tolerance, expect, adaptive, h});
        };
        add("no h, no tolerance", "", "", "", byDefault ? StepExpect::Loads : StepExpect::StepMissing, byDefault, 0);
        add("mixed tolerance only", R"(, "atol": 1e-8, "rtol": 1e-8)", "--atol 1e-8 --rtol 1e-8", "--atol",
            byDefault ? StepExpect::Loads : StepExpect::ToleranceWithoutStep, byDefault, 0);
        add("absolute tolerance only", R"(, "tol": 1e-6)", "--tol 1e-6", "--tol",
            byDefault ? StepExpect::Loads : StepExpect::ToleranceWithoutStep, byDefault, 0);
        add("h only", R"(, "h": 0.05)", "--h 0.05", "", StepExpect::Loads, byDefault, 0.05);
        add("h and a tolerance", R"(, "h": 0.05, "tol": 1e-6)", "--h 0.05 --tol 1e-6", "", StepExpect::Loads,
            byDefault, 0.05);
        add("h, fixed asked for", R"(, "h": 0.05, "adaptive": false)", "--h 0.05 --fixed", "", fixedFails, false, 0.05);
        add("fixed asked for, no h", R"(, "adaptive": false)", "--fixed", "", fixedNoStep, false, 0);
        add("fixed asked for, a tolerance, no h", R"(, "adaptive": false, "tol": 1e-6)", "--fixed --tol 1e-6", "",
            fixedNoStep, false, 0);
        add("adaptive asked for, no h", R"(, "adaptive": true, "tol": 1e-6)", "--adaptive --tol 1e-6", "",
            adaptiveAsked, true, 0);
        add("adaptive asked for, h the first try", R"(, "adaptive": true, "h": 0.05)", "--adaptive --h 0.05", "",
            adaptiveAsked, true, 0.05);
        add("adaptive asked for, h 0: automatic", R"(, "adaptive": true, "h": 0)", "-", "", adaptiveAsked, true, 0);
    }
    return cases;
}

} // namespace fieldlab::testing
