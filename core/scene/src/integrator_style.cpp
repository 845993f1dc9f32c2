#include "fieldlab/integrator_style.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <utility>

namespace fieldlab {

namespace {

// Chosen so that the methods a lesson races against each other differ most (Euler against RK4,
// the implicit methods and the adaptive pairs), Okabe & Ito's set for the common ones.
constexpr std::array<std::pair<std::string_view, std::string_view>, 21> kMethodColors{{
    {"euler", "#d55e00"},              // vermillion (Okabe–Ito)
    {"rk4", "#0072b2"},                // blue (Okabe–Ito)
    {"implicit-euler", "#009e73"},     // bluish green (Okabe–Ito)
    {"dopri5", "#cc79a7"},             // reddish purple (Okabe–Ito)
    {"radau5", "#56b4e9"},             // sky blue (Okabe–Ito)
    {"bs23", "#e69f00"},               // orange (Okabe–Ito)
    {"midpoint", "#999933"},           // olive (Tol muted)
    {"trapezoid", "#332288"},          // indigo (Tol muted)
    {"rk3", "#44aa99"},                // teal (Tol muted)
    {"implicit-midpoint", "#882255"},  // wine (Tol muted)
    {"implicit-trapezoid", "#cc6677"}, // rose (Tol muted)
    {"symplectic-euler", "#117733"},   // green (Tol muted)
    {"verlet", "#aa4499"},             // purple (Tol muted)
    {"gauss4", "#ddcc77"},             // sand (Tol muted)
    {"ab4", "#88ccee"},                // cyan (Tol muted)
    {"abm4", "#661100"},               // brown (Tol's dark set)
    {"dop853", "#004488"},             // dark blue (Tol high contrast), beside dopri5's purple
    {"rosenbrock23", "#997700"},       // mustard (Tol medium contrast)
    {"rodas4", "#994455"},             // dark red (Tol medium contrast), beside radau5's sky blue
    {"bdf", "#222255"},                // dark blue (Tol's dark set)
    {"adams", "#225555"},              // dark cyan (Tol's dark set)
}};

// For a method the table does not name yet: still its own colour in every scene.
constexpr std::array<std::string_view, 5> kLeftover{"#117733", "#aa4499", "#ddcc77", "#88ccee", "#000000"};

} // namespace

std::string methodColor(std::string_view method)
{
    for (const auto &[name, color] : kMethodColors)
        if (name == method)
            return std::string(color);
    // FNV-1a: a stable hash, the same on every run and machine.
    std::uint32_t hash = 2166136261u;
    for (const char c : method)
        hash = (hash ^ std::uint8_t(c)) * 16777619u;
    return std::string(kLeftover[hash % kLeftover.size()]);
}

IntegratorStyle integratorStyle(const std::vector<IntegratorDef> &integrators, std::size_t index)
{
    auto colorOf = [&](std::size_t i) {
        const IntegratorDef &def = integrators[i];
        std::string color = def.color.empty() ? methodColor(def.solver.method) : def.color;
        for (char &c : color) // "#ABCDEF" and "#abcdef" are one colour
            c = char(std::tolower(static_cast<unsigned char>(c)));
        return color;
    };
    IntegratorStyle style;
    if (index >= integrators.size())
        return style;
    style.color = colorOf(index);
    for (std::size_t i = 0; i < index; ++i)
        style.variant += colorOf(i) == style.color ? 1 : 0;
    return style;
}

} // namespace fieldlab
