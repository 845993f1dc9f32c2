#pragma once

#include "fieldlab/scene.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fieldlab {

/// The colour a method is drawn in, "#rrggbb", the same in every lesson, plot and export: Euler
/// always vermillion, RK4 always blue. Okabe & Ito's colour-blind-safe set first, then Tol's
/// muted set; a method missing from the table gets a colour of the leftover set by its name.
std::string methodColor(std::string_view method);

/// How one integrator row is drawn.
struct IntegratorStyle {
    std::string color; ///< "#rrggbb": the row's chosen colour, else its method's
    /// 0 for the first row drawn in this colour; 1, 2, 3… for the later ones, which are dashed
    /// (each with its own pattern) so two rows of one method never look alike.
    int variant = 0;
};

/// The style of integrators[index]: an explicit `color` wins, else methodColor(); the variant
/// counts the earlier rows that end up in the same colour.
IntegratorStyle integratorStyle(const std::vector<IntegratorDef> &integrators, std::size_t index);

} // namespace fieldlab
