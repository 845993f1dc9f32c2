#pragma once
// A typed field as data: its variables, right-hand sides, parameters (with their sliders' ranges)
// and closed form, as texts (expression_system.h checks and evaluates them).

#include "fieldlab/parameter_values.h"

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace fieldlab {

/// What a typed field is made of.
struct ExpressionDef {
    std::vector<std::string> variables{"x", "y"}; ///< state names, one per component
    std::vector<std::string> rhs;                 ///< f components, one per variable
    ParameterValues parameters;                   ///< named constants
    /// The window's slider of a parameter, [min, max] with min < max around its value (file key
    /// "ranges"); a parameter not named here has the window's default range.
    std::map<std::string, std::array<double, 2>> ranges;
    /// Optional closed form in t and the initial values named <variable>0 (x0, y0, …) and t0.
    std::vector<std::string> exact;
    /// Declared second order (file key "second_order"): variables the positions then their
    /// velocities, the first half of rhs the velocities' names; checked (checkSecondOrder).
    bool secondOrder = false;
};

/// Limits that keep a typed field harmless and fast.
inline constexpr std::size_t kMaxExpressionLength = 4096;
inline constexpr std::size_t kMaxExpressionComponents = 64;

} // namespace fieldlab
