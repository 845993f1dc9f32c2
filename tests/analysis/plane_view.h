#pragma once
// The view rectangle of a plane-analysis definition (equilibria, nullclines), for the tests.

namespace fieldlab::testing {

/// A Def (EquilibriumSearchDef, NullclineDef) over [xMin, xMax] × [yMin, yMax], the rest default.
template <class Def> Def planeView(double xMin, double xMax, double yMin, double yMax)
{
    Def def;
    def.xMin = xMin;
    def.xMax = xMax;
    def.yMin = yMin;
    def.yMax = yMax;
    return def;
}

} // namespace fieldlab::testing
