#pragma once

#include "fieldlab/integrator_style.h"

#include <QColor>
#include <QPen>
#include <QVector>

namespace fieldlab {

/// The colour integrator row `index` is drawn in: its chosen colour, else its method's
/// (integratorStyle()); the run table's swatch and every plot use this same colour.
QColor integratorColor(const std::vector<IntegratorDef> &integrators, std::size_t index);

/// The colour `method` is drawn in when no colour is chosen (methodColor()).
QColor methodQColor(std::string_view method);

/// A variant's dash pattern, in pen widths: empty (solid) for the first row of a colour, then
/// dashes, dots, dash-dots and long dashes.
QVector<qreal> variantDashes(int variant);

/// The pen of integrator row `index`'s curve: its colour, `width` pixels, dashed by its variant.
QPen integratorPen(const std::vector<IntegratorDef> &integrators, std::size_t index, double width);

} // namespace fieldlab
