#pragma once
// The view rectangle of a plane-analysis definition (equilibria, nullclines), and a typed field,
// for the tests.

#include "fieldlab/expression_system.h"

#include <QString>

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

/// The typed field "RHS1, RHS2" in x, y.
inline ExpressionSystem typedField(const QString &rhs)
{
    ExpressionDef def;
    def.rhs = splitComponents(rhs.toStdString());
    return ExpressionSystem(def);
}

} // namespace fieldlab::testing
