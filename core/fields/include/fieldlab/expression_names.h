#pragma once
// The names of a typed field's texts: which names a variable may take, and renaming a name
// token-wise in the texts that use it (the window's "rename a variable" calls this, not its own).

#include "fieldlab/expression_def.h"

#include <map>
#include <string>

namespace fieldlab {

/// True for a name muparser reads as one identifier and a typed field accepts: a letter or `_`,
/// then letters, digits or `_`, at most 64 characters.
bool isExpressionName(const std::string &name);

/// text with every name token of renames' keys replaced by its value, in one pass. A token is a
/// whole identifier as muparser reads it, so `x` in `exp(x)+xx` is only the first, and the `e` of
/// the number `2e-3` is no token. Everything else (spaces, numbers, operators) is kept as written.
std::string renameTokens(const std::string &text, const std::map<std::string, std::string> &renames);

/// Why name cannot be a new name in def ("" when it can): not an identifier, `t`, a variable or a
/// parameter already, a muparser constant (`_pi`, `_e`) or function (`sin`, `min`, …), or with a
/// closed form an initial value's name (`y0`) or one whose initial value `name0` is taken.
std::string newNameProblem(const ExpressionDef &def, const std::string &name);

/// def with its variable from renamed to to: in variables, in every right-hand side, and in the
/// exact solution, where the initial value from0 becomes to0 as well. Parameters and their ranges
/// are unchanged. Throws std::invalid_argument with newNameProblem()'s reason, or when from is no
/// variable; to == from returns def as it is.
ExpressionDef renameVariable(const ExpressionDef &def, const std::string &from, const std::string &to);

} // namespace fieldlab
