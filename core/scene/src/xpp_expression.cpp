#include "xpp_expression.h"

#include "fieldlab/xpp_file.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>
#include <utility>

namespace fieldlab::xpp {

namespace {

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// XPPAUT's functions that are muparser's too, by the number of their arguments.
const std::map<std::string, int> &sharedFunctions()
{
    static const std::map<std::string, int> functions = {
        {"sin", 1},  {"cos", 1},  {"tan", 1},   {"asin", 1}, {"acos", 1}, {"atan", 1},
        {"sinh", 1}, {"cosh", 1}, {"tanh", 1},  {"exp", 1},  {"ln", 1},   {"log", 1},
        {"log10", 1}, {"sqrt", 1}, {"abs", 1},  {"sign", 1}, {"atan2", 2}, {"max", 2}, {"min", 2},
    };
    return functions;
}

/// XPPAUT's functions a field cannot have, and why.
std::string refusedFunction(const std::string &name)
{
    if (name == "ran" || name == "normal")
        return name + "(…) draws random numbers: a field is deterministic, it has no randomness";
    if (name == "delay" || name == "shift" || name == "ishift" || name == "del_shft" || name == "delshft")
        return name + "(…) is a delay: FieldLab integrates ordinary differential equations, not delay equations";
    if (name == "sum")
        return "sum(…)of(…), a sum over an index, has no counterpart in FieldLab's formulas";
    if (name == "erf" || name == "erfc" || name == "besselj" || name == "bessely" || name == "besseli" ||
        name == "lgamma" || name == "hom_bcs" || name == "arg1")
        return "the function " + name + " has no counterpart in FieldLab's formulas";
    return {};
}

/// Whether text is one name or one unsigned number: it needs no parentheses where it is inlined.
bool isAtom(const std::string &text)
{
    try {
        const std::vector<Token> tokens = tokenize(text);
        return tokens.size() == 1 && tokens[0].kind != Token::Kind::Operator;
    } catch (const std::invalid_argument &) {
        return false;
    }
}

std::string wrap(const std::string &text) { return isAtom(text) ? text : "(" + text + ")"; }

/// floor(x) in muparser's functions (it has rint, not floor): rint(x) − 1 where rint rounded up.
std::string floorOf(const std::string &x)
{
    const std::string w = wrap(x);
    return "(rint(" + x + ")>" + w + "?rint(" + x + ")-1:rint(" + x + "))";
}

bool isOperator(const Token &t, const char *text) { return t.kind == Token::Kind::Operator && t.text == text; }

/// The index of the ')' closing the '(' at open, within [open, end); throws at line.
std::size_t closing(const std::vector<Token> &tokens, std::size_t open, std::size_t end, int line,
                    std::size_t maxNesting)
{
    std::size_t depth = 0;
    for (std::size_t i = open; i < end; ++i) {
        if (isOperator(tokens[i], "(")) {
            if (++depth > maxNesting)
                throw XppError(line, "parentheses nested more than " + std::to_string(maxNesting) + " deep");
        } else if (isOperator(tokens[i], ")") && --depth == 0) {
            return i;
        }
    }
    throw XppError(line, "a '(' is not closed");
}

class Translator {
public:
    Translator(const NameTable &names, int line, std::size_t maxLength, std::size_t maxNesting)
        : m_names(names), m_line(line), m_maxLength(maxLength), m_maxNesting(maxNesting)
    {
    }

    using Formals = std::map<std::string, std::string>; // lowercase formal → its argument, translated

    std::string range(const std::vector<Token> &tokens, std::size_t begin, std::size_t end,
                      const Formals &formals, int line)
    {
        std::string out;
        for (std::size_t i = begin; i < end; ++i) {
            const Token &tok = tokens[i];
            switch (tok.kind) {
            case Token::Kind::Number:
                out += tok.space + tok.text;
                break;
            case Token::Kind::Name:
                if (i + 1 < end && isOperator(tokens[i + 1], "("))
                    out += tok.space + call(tokens, i, end, formals, line);
                else
                    out += tok.space + name(tok.text, formals, line);
                break;
            case Token::Kind::Operator:
                out += tok.space + op(tok.text, line);
                break;
            }
            if (out.size() > m_maxLength)
                throw XppError(m_line, "the formula is longer than " + std::to_string(m_maxLength) +
                                         " characters once its functions and derived quantities are written out");
        }
        return out;
    }

private:
    std::string op(const std::string &text, int line) const
    {
        if (text == "**")
            return "^";
        if (text == "&")
            return "&&";
        if (text == "|")
            return "||";
        static const std::set<std::string> kept = {"+", "-", "*", "/", "^", "(", ")", ",", "<", ">",
                                                   "<=", ">=", "==", "!=", "&&", "||"};
        if (kept.count(text) != 0)
            return text;
        if (text == "=")
            throw XppError(line, "'=' inside a formula: a comparison is written '=='");
        throw XppError(line, "unexpected '" + text + "' in a formula");
    }

    std::string name(const std::string &spelling, const Formals &formals, int line)
    {
        const std::string key = lower(spelling);
        if (auto f = formals.find(key); f != formals.end())
            return wrap(f->second);
        if (auto p = m_names.plain.find(key); p != m_names.plain.end())
            return p->second;
        if (auto d = m_names.inlined.find(key); d != m_names.inlined.end()) {
            if (d->second.function)
                throw XppError(line, "'" + spelling + "' is a function: give its arguments, " + spelling + "(…)");
            return wrap(definition(d->second, {}, line));
        }
        if (key == "pi")
            return "_pi";
        const std::string refused = refusedFunction(key);
        throw XppError(line, refused.empty() ? "unknown name '" + spelling + "'" : refused);
    }

    /// The body of a definition with its formals bound, guarded against loops and depth.
    std::string definition(const Definition &d, const Formals &bound, int line)
    {
        const std::string key = lower(d.spelling);
        if (std::find(m_active.begin(), m_active.end(), key) != m_active.end())
            throw XppError(d.line, d.what + " " + d.spelling + " uses itself: XPPAUT's definitions cannot recurse");
        if (m_active.size() >= m_maxNesting)
            throw XppError(line, "definitions use each other more than " + std::to_string(m_maxNesting) + " deep");
        m_active.push_back(key);
        std::string body = range(d.body, 0, d.body.size(), bound, d.line);
        m_active.pop_back();
        // The body's own leading blank is the definition's, not the formula's.
        body.erase(0, body.find_first_not_of(" \t"));
        return body;
    }

    std::string call(const std::vector<Token> &tokens, std::size_t &i, std::size_t end, const Formals &formals,
                     int line)
    {
        const std::string spelling = tokens[i].text, key = lower(spelling);
        const std::size_t open = i + 1, close = closing(tokens, open, end, line, m_maxNesting);
        // The arguments, translated in the caller's scope, with the blanks around them.
        std::vector<std::string> args, commaSpaces;
        std::size_t depth = 0, start = open + 1;
        for (std::size_t k = open + 1; k < close; ++k) {
            if (isOperator(tokens[k], "("))
                ++depth;
            else if (isOperator(tokens[k], ")"))
                --depth;
            else if (depth == 0 && isOperator(tokens[k], ",")) {
                args.push_back(range(tokens, start, k, formals, line));
                commaSpaces.push_back(tokens[k].space);
                start = k + 1;
            }
        }
        if (start < close || !args.empty())
            args.push_back(range(tokens, start, close, formals, line));
        const std::string closeSpace = tokens[close].space, openSpace = tokens[open].space;
        i = close;
        const auto arity = [&](std::size_t n) {
            if (args.size() != n)
                throw XppError(line, spelling + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                                         ", not " + std::to_string(args.size()));
        };
        if (key == "if")
            return conditional(tokens, i, end, args, formals, line);
        if (auto d = m_names.inlined.find(key); d != m_names.inlined.end() && d->second.function) {
            arity(d->second.formals.size());
            Formals bound;
            for (std::size_t k = 0; k < args.size(); ++k)
                bound[d->second.formals[k]] = args[k];
            return wrap(definition(d->second, bound, line));
        }
        if (m_names.plain.count(key) != 0 || m_names.inlined.count(key) != 0)
            throw XppError(line, "'" + spelling + "' is not a function: " + spelling +
                                     "(…) is a delay or a lookup XPPAUT has and FieldLab does not");
        if (auto f = sharedFunctions().find(key); f != sharedFunctions().end()) {
            arity(std::size_t(f->second));
            std::string out = key + openSpace + "(";
            for (std::size_t k = 0; k < args.size(); ++k)
                out += (k == 0 ? "" : commaSpaces[k - 1] + ",") + args[k];
            return out + closeSpace + ")";
        }
        if (key == "heav") { // XPPAUT: 0 below zero, 1 from zero on
            arity(1);
            return "(" + wrap(args[0]) + "<0?0:1)";
        }
        if (key == "flr") {
            arity(1);
            return floorOf(args[0]);
        }
        if (key == "mod") { // XPPAUT's: x − y·floor(x/y), in [0, y) for y > 0
            arity(2);
            return "(" + wrap(args[0]) + "-" + wrap(args[1]) + "*" + floorOf(wrap(args[0]) + "/" + wrap(args[1])) + ")";
        }
        if (key == "not") {
            arity(1);
            return "(" + wrap(args[0]) + "==0)";
        }
        const std::string refused = refusedFunction(key);
        throw XppError(line, refused.empty() ? "unknown function '" + spelling + "'" : refused);
    }

    /// if(c)then(a)else(b), the '(' of then at i + 1.
    std::string conditional(const std::vector<Token> &tokens, std::size_t &i, std::size_t end,
                            const std::vector<std::string> &condition, const Formals &formals, int line)
    {
        if (condition.size() != 1)
            throw XppError(line, "if(…) takes one condition");
        std::string parts[2];
        const char *words[2] = {"then", "else"};
        for (int p = 0; p < 2; ++p) {
            if (i + 2 >= end || tokens[i + 1].kind != Token::Kind::Name || lower(tokens[i + 1].text) != words[p] ||
                !isOperator(tokens[i + 2], "("))
                throw XppError(line, std::string("if(…) must be followed by ") + words[p] + "(…)");
            const std::size_t open = i + 2, close = closing(tokens, open, end, line, m_maxNesting);
            parts[p] = range(tokens, open + 1, close, formals, line);
            i = close;
        }
        return "(" + wrap(condition[0]) + "?" + wrap(parts[0]) + ":" + wrap(parts[1]) + ")";
    }

    const NameTable &m_names;
    int m_line; ///< of the formula being translated: where a length is too long
    std::size_t m_maxLength, m_maxNesting;
    std::vector<std::string> m_active; ///< the definitions being written out, for loops
};

} // namespace

std::string lower(std::string_view text)
{
    std::string out(text);
    for (char &c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::vector<Token> tokenize(std::string_view text)
{
    std::vector<Token> tokens;
    std::string space;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == ' ' || c == '\t') {
            space += c;
            ++i;
            continue;
        }
        Token tok;
        tok.space = std::exchange(space, {});
        const std::size_t start = i;
        if (isDigit(c) || (c == '.' && i + 1 < text.size() && isDigit(text[i + 1]))) {
            tok.kind = Token::Kind::Number;
            while (i < text.size() && isDigit(text[i]))
                ++i;
            if (i < text.size() && text[i] == '.')
                for (++i; i < text.size() && isDigit(text[i]);)
                    ++i;
            if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
                std::size_t k = i + 1;
                if (k < text.size() && (text[k] == '+' || text[k] == '-'))
                    ++k;
                if (k < text.size() && isDigit(text[k]))
                    for (i = k; i < text.size() && isDigit(text[i]);)
                        ++i;
            }
        } else if (isNameStart(c)) {
            tok.kind = Token::Kind::Name;
            while (i < text.size() && isNameChar(text[i]))
                ++i;
        } else {
            static const char *twoCharacter[] = {"**", "<=", ">=", "==", "!=", "&&", "||"};
            tok.kind = Token::Kind::Operator;
            for (const char *two : twoCharacter)
                if (text.substr(i, 2) == two)
                    i += 2;
            if (i == start) {
                if (std::string_view("+-*/^(),<>&|?:!='{}[]").find(c) == std::string_view::npos)
                    throw std::invalid_argument(
                        (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f
                             ? std::string("unexpected byte ") + std::to_string(int(static_cast<unsigned char>(c)))
                             : std::string("unexpected character '") + c + "'") +
                        " at " + std::to_string(i));
                ++i;
            }
        }
        tok.text = std::string(text.substr(start, i - start));
        tokens.push_back(std::move(tok));
    }
    return tokens;
}

std::string toMuparser(const std::vector<Token> &tokens, const NameTable &names, int line, std::size_t maxLength,
                       std::size_t maxNesting)
{
    long depth = 0;
    for (const Token &tok : tokens) {
        depth += isOperator(tok, "(") - isOperator(tok, ")");
        if (depth < 0)
            throw XppError(line, "a ')' without its '('");
        if (std::size_t(depth) > maxNesting)
            throw XppError(line, "parentheses nested more than " + std::to_string(maxNesting) + " deep");
    }
    if (depth != 0)
        throw XppError(line, "a '(' is not closed");
    Translator translator(names, line, maxLength, maxNesting);
    std::string out = translator.range(tokens, 0, tokens.size(), {}, line);
    out.erase(0, out.find_first_not_of(" \t"));
    if (out.empty())
        throw XppError(line, "the formula is empty");
    return out;
}

namespace {

bool isReserved(std::string_view name)
{
    static const std::set<std::string, std::less<>> words = {
        "t", "pi", "if", "then", "else", "heav", "flr", "mod", "not", "int", "par", "param", "init",
        "aux", "number", "done", "table", "markov", "wiener", "global", "bdry", "set", "ran", "normal",
        "delay", "shift", "ishift", "del_shft", "sum", "of", "erf", "erfc", "besselj", "bessely",
        "besseli", "lgamma", "hom_bcs", "arg1"};
    return words.count(name) != 0 || sharedFunctions().count(std::string(name)) != 0;
}

} // namespace

std::optional<std::string> nameProblem(const std::string &name)
{
    const bool ok = !name.empty() && std::isalpha(static_cast<unsigned char>(name[0])) &&
                    std::all_of(name.begin(), name.end(), isNameChar);
    if (!ok)
        return "a name is letters, digits and _, beginning with a letter";
    if (isReserved(lower(name)))
        return "the name is XPPAUT's own (a function, a keyword, t or pi)";
    return std::nullopt;
}


std::string toXpp(const std::string &formula)
{
    std::vector<Token> tokens;
    try {
        tokens = tokenize(formula);
    } catch (const std::invalid_argument &e) {
        throw std::invalid_argument(std::string(e.what()) + ": XPPAUT cannot say it");
    }
    std::string out;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const Token &tok = tokens[i];
        std::string text = tok.text;
        if (tok.kind == Token::Kind::Name) {
            const bool call = i + 1 < tokens.size() && isOperator(tokens[i + 1], "(");
            if (text == "_pi")
                text = "pi";
            else if (text == "_e")
                throw std::invalid_argument("_e: XPPAUT has no constant e (write exp(1))");
            else if (call) {
                const auto f = sharedFunctions().find(text);
                if (f == sharedFunctions().end())
                    throw std::invalid_argument("the function " + text + " has no counterpart in XPPAUT");
                if (f->second == 2) { // muparser's min and max take any number of arguments
                    std::size_t depth = 0, commas = 0, k = i + 1;
                    for (; k < tokens.size(); ++k) {
                        depth += isOperator(tokens[k], "(");
                        depth -= isOperator(tokens[k], ")");
                        commas += depth == 1 && isOperator(tokens[k], ",");
                        if (depth == 0)
                            break;
                    }
                    if (commas != 1)
                        throw std::invalid_argument(text + " of " + std::to_string(commas + 1) +
                                                    " arguments: XPPAUT's takes two");
                }
            }
        } else if (tok.kind == Token::Kind::Operator) {
            if (text == "&&")
                text = "&";
            else if (text == "||")
                text = "|";
            else if (text == "?" || text == ":")
                throw std::invalid_argument("the conditional c ? a : b is not written to XPPAUT by this version "
                                            "(XPPAUT's if(c)then(a)else(b) reads back as one)");
            else if (text == "=" || text == "!" || text == "'" || text == "{" || text == "}" || text == "[" ||
                     text == "]" || text == "**" || text == "&" || text == "|")
                throw std::invalid_argument("'" + text + "' is not an operator of FieldLab's formulas");
        }
        out += tok.space + text;
    }
    return out;
}

} // namespace fieldlab::xpp
