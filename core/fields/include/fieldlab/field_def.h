#pragma once
// The kinds of plane field a scene (or a field force) can name, as data (plane_field.h builds them).

#include "fieldlab/expression_def.h"
#include "fieldlab/parameter_values.h"

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace fieldlab {

/// A compiled field by name: {"kind": "preset", "name": "van-der-pol", "parameters": {"mu": 1}}.
struct PresetFieldDef {
    std::string name = "rotation";
    ParameterValues parameters; ///< only the ones that differ from the preset's defaults, or all
};

/// A field painted as strokes: each says "the flow goes this way here" (drawn_field.h).
struct DrawnFieldDef {
    using Point = std::array<double, 2>;
    std::vector<std::vector<Point>> strokes;
    double radius = 0.5; ///< influence radius of a stroke, world units
    double speed = 1.0;  ///< magnitude of the field on a stroke, world units per unit time
};

/// A field of the plane, or of a state: what a scene or a field force names.
using PlaneFieldDef = std::variant<PresetFieldDef, ExpressionDef, DrawnFieldDef>;

} // namespace fieldlab
