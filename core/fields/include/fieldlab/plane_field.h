#pragma once
// The system a plane field describes: a preset, a typed field or a drawn one.

#include "fieldlab/field_def.h"
#include "fieldlab/system.h"

#include <memory>

namespace fieldlab {

/// The system of field. Throws std::invalid_argument (an unknown preset or parameter, a drawn field
/// out of bounds) or ExpressionError (a typed field that does not parse), naming what is wrong.
std::unique_ptr<System> buildPlaneField(const PlaneFieldDef &field);

} // namespace fieldlab
