#pragma once
// Compiled fields with analytic Jacobians and, where one exists, their exact solution.

#include "fieldlab/parameter_values.h"
#include "fieldlab/system.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fieldlab {

struct ParameterInfo {
    std::string name;
    double value;            ///< default
    std::string description; ///< "decay rate, 1/s"
};

/// A named field of the gallery: `rotation`, `van-der-pol`, `robertson`, …
struct PresetInfo {
    std::string name;
    std::string description;             ///< one line
    std::vector<std::string> variables;  ///< component names, also fixes the dimension
    std::vector<ParameterInfo> parameters;
    std::vector<double> x0;              ///< a sensible initial state
    double t1 = 10;                      ///< a sensible end time (from t0 = 0)
    bool exact = false;                  ///< has a closed-form solution
    /// f typed in the expression language, one text per component, in the preset's own variable
    /// and parameter names ("-omega*y", "omega*x"): what a typed copy of the preset starts from.
    std::vector<std::string> formula;
};

/// Every preset, in the order `fieldlab-cli presets` lists them.
const std::vector<PresetInfo> &presetCatalog();

const PresetInfo *findPreset(const std::string &name);

/// The preset's parameters at their defaults, overridden by values. Throws std::invalid_argument
/// for an unknown preset or parameter name, or a value that is not finite, naming it.
ParameterValues presetParameters(const std::string &name, const ParameterValues &values = {});

/// Builds a preset with its defaults overridden by values. Throws std::invalid_argument for an
/// unknown preset or parameter name, naming it.
std::unique_ptr<System> makePreset(const std::string &name, const ParameterValues &values = {});

} // namespace fieldlab
