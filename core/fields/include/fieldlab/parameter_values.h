#pragma once
// Values given to a field's named parameters: a preset's, a typed field's.

#include <map>
#include <string>

namespace fieldlab {

/// Parameter name → value ({"mu": 1000}); a preset's defaults fill what is not given.
using ParameterValues = std::map<std::string, double>;

} // namespace fieldlab
