#pragma once
// XPPAUT's formula language and muparser's, token by token (private to the scene library): the
// translation both ways keeps every token's leading spaces, so a formula the two languages share
// comes back character for character.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldlab::xpp {

struct Token {
    enum class Kind { Number, Name, Operator };
    Kind kind = Kind::Operator;
    std::string text;
    std::string space; ///< the blanks before it, kept for the way back
};

/// The tokens of a formula; throws std::invalid_argument("unexpected character '$' at 4") (0-based).
std::vector<Token> tokenize(std::string_view text);

/// Lowercase ASCII: XPPAUT's names and keywords are case-insensitive.
std::string lower(std::string_view text);

/// A name of the file that is inlined where it is used: a user function f(a, b) = body, a derived
/// parameter !d = body or a fixed quantity w = body (no formals).
struct Definition {
    std::string spelling;
    std::vector<std::string> formals; ///< lowercased
    std::vector<Token> body;
    int line = 0;
    bool function = false;
    std::string what; ///< "the user function", "the derived parameter", "the fixed quantity"
};

/// Every name a formula of the file may use, keyed by its lowercase form.
struct NameTable {
    std::map<std::string, std::string> plain;   ///< variables, parameters, t: lowercase → spelling
    std::map<std::string, Definition> inlined;  ///< functions, derived parameters, fixed quantities
};

/// XPPAUT → muparser: functions, derived parameters and fixed quantities inlined (parenthesised),
/// `**` → `^`, `&`/`|` → `&&`/`||`, `pi` → `_pi`, `if(c)then(a)else(b)` → `(c ? a : b)`, `heav`,
/// `mod`, `flr` and `not` spelled in muparser's functions. Throws XppError at `line` (or at the
/// line of the definition whose body is wrong) for an unknown name, a refused function (`ran`,
/// `delay`, …), a formula longer than maxLength once inlined, or deeper than maxNesting.
std::string toMuparser(const std::vector<Token> &tokens, const NameTable &names, int line,
                       std::size_t maxLength, std::size_t maxNesting);

/// muparser → XPPAUT, for a formula of a scene; throws std::invalid_argument saying what XPPAUT
/// cannot say (`?:`, `rint`, `_e`, …).
std::string toXpp(const std::string &formula);

/// Why name cannot name a variable, parameter or function of a file (letters, digits and '_',
/// beginning with a letter, not one of XPPAUT's own words), or nothing.
std::optional<std::string> nameProblem(const std::string &name);

} // namespace fieldlab::xpp
