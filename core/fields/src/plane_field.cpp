#include "fieldlab/plane_field.h"

#include "fieldlab/drawn_field.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/presets.h"

#include <type_traits>
#include <variant>

namespace fieldlab {

std::unique_ptr<System> buildPlaneField(const PlaneFieldDef &field)
{
    return std::visit(
        [](const auto &def) -> std::unique_ptr<System> {
            using T = std::decay_t<decltype(def)>;
            if constexpr (std::is_same_v<T, PresetFieldDef>)
                return makePreset(def.name, def.parameters);
            else if constexpr (std::is_same_v<T, ExpressionDef>)
                return std::make_unique<ExpressionSystem>(def);
            else
                return std::make_unique<DrawnField>(def);
        },
        field);
}

} // namespace fieldlab
