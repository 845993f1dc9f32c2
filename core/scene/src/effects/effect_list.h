#pragma once
// Every effect's registration, one file each (effect_traits.h says what a file gives). An effect
// of EffectDef (particles.h) whose file is not included here fails to compile where it is used.

#include "drag.h"
#include "field_force.h"
#include "gravity.h"
#include "ground.h"
#include "spring.h"
#include "wind.h"

#include <array>
#include <cstddef>
#include <utility>
#include <variant>

namespace fieldlab::effects {

/// The number of effect types.
inline constexpr std::size_t kTypeCount = std::variant_size_v<EffectDef>;

/// Calls f.template operator()<Def>(k) for each effect type Def, k its index in EffectDef.
template <class F>
void forEachType(F &&f)
{
    [&f]<std::size_t... K>(std::index_sequence<K...>) {
        (f.template operator()<std::variant_alternative_t<K, EffectDef>>(K), ...);
    }(std::make_index_sequence<kTypeCount>{});
}

/// The index of Def in EffectDef.
template <class Def>
constexpr std::size_t indexOf()
{
    return []<std::size_t... K>(std::index_sequence<K...>) {
        std::size_t found = kTypeCount;
        ((std::is_same_v<Def, std::variant_alternative_t<K, EffectDef>> ? (found = K) : 0), ...);
        return found;
    }(std::make_index_sequence<kTypeCount>{});
}

/// The scene-file names ("type") in the order of EffectDef.
inline constexpr std::array<const char *, kTypeCount> kNames = []<std::size_t... K>(std::index_sequence<K...>) {
    return std::array<const char *, kTypeCount>{EffectTraits<std::variant_alternative_t<K, EffectDef>>::name...};
}(std::make_index_sequence<kTypeCount>{});

} // namespace fieldlab::effects
