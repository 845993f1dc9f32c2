#include "fieldlab/expression_names.h"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace fieldlab {

namespace {

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// The end of the number literal that starts at i: digits and points, then an exponent
/// e[+-]digits only when digits follow (as muparser's reader takes it), so that in `2e3` the
/// `e` is part of the number, while in `2*e` it is a name.
std::size_t numberEnd(const std::string &text, std::size_t i)
{
    while (i < text.size() && (isDigit(text[i]) || text[i] == '.'))
        ++i;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t k = i + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-'))
            ++k;
        if (k < text.size() && isDigit(text[k])) {
            while (k < text.size() && isDigit(text[k]))
                ++k;
            i = k;
        }
    }
    return i;
}

bool contains(const std::vector<std::string> &names, const std::string &name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

bool isExpressionName(const std::string &name)
{
    return !name.empty() && name.size() <= 64 && isNameStart(name[0]) && std::all_of(name.begin(), name.end(), isNameChar);
}

std::string renameTokens(const std::string &text, const std::map<std::string, std::string> &renames)
{
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        std::size_t end = i + 1;
        if (isNameStart(c)) {
            while (end < text.size() && isNameChar(text[end]))
                ++end;
            const auto it = renames.find(text.substr(i, end - i));
            if (it != renames.end()) {
                out += it->second;
                i = end;
                continue;
            }
        } else if (isDigit(c) || (c == '.' && i + 1 < text.size() && isDigit(text[i + 1]))) {
            end = numberEnd(text, i);
        }
        out.append(text, i, end - i);
        i = end;
    }
    return out;
}

std::string newNameProblem(const ExpressionDef &def, const std::string &name)
{
    const std::string quoted = "'" + name + "'";
    if (!isExpressionName(name))
        return quoted + " is not a name: a letter or _, then letters, digits or _ (at most 64)";
    if (name == "t")
        return "'t' is the time";
    if (contains(def.variables, name))
        return quoted + " is a variable already";
    if (def.parameters.count(name) != 0)
        return quoted + " is a parameter";
    const mu::Parser builtins;
    if (builtins.GetConst().count(name) != 0)
        return quoted + " is a muparser constant";
    if (builtins.GetFunDef().count(name) != 0)
        return quoted + " is a function";
    if (!def.exact.empty()) {
        // The closed form names each variable's initial value <variable>0 and the start time t0.
        const std::string initial = name + "0";
        if (name == "t0")
            return "'t0' is the start time of the exact solution";
        for (const std::string &v : def.variables)
            if (v + "0" == name)
                return quoted + " is the initial value of " + v + " in the exact solution";
        if (contains(def.variables, initial) || def.parameters.count(initial) != 0)
            return quoted + " would name its initial value '" + initial + "', which is taken";
    }
    return {};
}

ExpressionDef renameVariable(const ExpressionDef &def, const std::string &from, const std::string &to)
{
    const auto it = std::find(def.variables.begin(), def.variables.end(), from);
    if (it == def.variables.end())
        throw std::invalid_argument("'" + from + "' is not a variable");
    if (to == from)
        return def;
    if (const std::string problem = newNameProblem(def, to); !problem.empty())
        throw std::invalid_argument(problem);
    ExpressionDef renamed = def;
    renamed.variables[std::size_t(it - def.variables.begin())] = to;
    const std::map<std::string, std::string> inField{{from, to}};
    for (std::string &text : renamed.rhs)
        text = renameTokens(text, inField);
    // The closed form reads the initial values, not the state: x0 is x's.
    const std::map<std::string, std::string> inExact{{from, to}, {from + "0", to + "0"}};
    for (std::string &text : renamed.exact)
        text = renameTokens(text, inExact);
    return renamed;
}

} // namespace fieldlab
