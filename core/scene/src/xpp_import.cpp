// Reading XPPAUT's .ode files: the lines are read one statement at a time into declarations, the
// formulas translated (xpp_expression.h), and the scene they make checked by the scene file's own
// loader, its refusals carried back to the line that set the value.

#include "xpp_expression.h"

#include "fieldlab/method_registry.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/xpp_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace fieldlab {

XppError::XppError(int line, const std::string &message)
    : std::runtime_error(line > 0 ? "line " + std::to_string(line) + ": " + message : message), m_line(line),
      m_reason(message)
{
}

// In xpp (and unnamed): the unity build compiles the library's files as one.
namespace xpp {
namespace {

using Json = nlohmann::json;

constexpr const char *kSceneComment = "# fieldlab-scene:";

std::string trim(std::string_view text)
{
    const auto b = text.find_first_not_of(" \t");
    if (b == std::string_view::npos)
        return {};
    const auto e = text.find_last_not_of(" \t");
    return std::string(text.substr(b, e - b + 1));
}

struct Line {
    int number = 0;
    std::string text; ///< trimmed, continuations joined
};

/// The logical lines: control characters refused, `\` at the end of a line joining the next.
std::vector<Line> logicalLines(const std::string &text, const XppLimits &limits)
{
    std::vector<Line> lines;
    // A byte order mark (an editor's on Windows) is no character of the first line.
    std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    int number = 0;
    bool continued = false;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        std::string_view raw(text.data() + start, end - start);
        ++number;
        if (std::size_t(number) > limits.lines)
            throw XppError(number, "more than " + std::to_string(limits.lines) + " lines");
        if (!raw.empty() && raw.back() == '\r')
            raw.remove_suffix(1);
        for (std::size_t i = 0; i < raw.size(); ++i) {
            const auto c = static_cast<unsigned char>(raw[i]);
            if ((c < 0x20 && c != '\t') || c == 0x7f)
                throw XppError(number, "a control character (byte " + std::to_string(int(c)) + ") at column " +
                                           std::to_string(i + 1) + ": an .ode file is text");
        }
        std::string piece = trim(raw);
        const bool continues = !piece.empty() && piece.back() == '\\';
        if (continues)
            piece.pop_back();
        if (continued)
            lines.back().text += piece;
        else
            lines.push_back({number, piece});
        if (lines.back().text.size() > limits.lineBytes)
            throw XppError(lines.back().number, "a line longer than " + std::to_string(limits.lineBytes) + " bytes");
        continued = continues;
        start = end + 1;
    }
    for (Line &line : lines)
        line.text = trim(line.text);
    return lines;
}

double parseValue(const std::string &text, int line, const std::string &what)
{
    double value = 0;
    const char *first = text.data(), *last = text.data() + text.size();
    if (first != last && *first == '+')
        ++first;
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == last && !std::isfinite(value)))
        throw XppError(line, what + "=" + text + ": not a finite number");
    if (ec != std::errc() || end != last || first == last)
        throw XppError(line, what + "=" + text + ": expected a number");
    return value;
}

struct Assignment {
    std::string name, value;
};

/// "a=1, b=2 c=-3": name=value pairs separated by commas or blanks (blanks around '=' allowed).
std::vector<Assignment> assignments(const std::string &text, int line, const std::string &keyword)
{
    std::string joined;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == ' ' || c == '\t') &&
            ((!joined.empty() && joined.back() == '=') || text.find_first_not_of(" \t", i) == text.find('=', i)))
            continue; // a blank beside '='
        joined += c == ',' ? ' ' : c;
    }
    std::vector<Assignment> out;
    std::size_t i = 0;
    while (true) {
        i = joined.find_first_not_of(" \t", i);
        if (i == std::string::npos)
            break;
        const std::size_t e = std::min(joined.find_first_of(" \t", i), joined.size());
        const std::string item = joined.substr(i, e - i);
        i = e;
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw XppError(line, keyword + ": expected name=value, got '" + item + "'");
        out.push_back({item.substr(0, eq), item.substr(eq + 1)});
    }
    if (out.empty())
        throw XppError(line, keyword + ": expected name=value after it");
    return out;
}

void checkName(const std::string &name, int line, const std::string &what)
{
    if (auto problem = nameProblem(name))
        throw XppError(line, what + " '" + name + "': " + *problem);
}

/// An XPPAUT method and the registry's, with what to say when it is not the same method.
struct MethodMap {
    const char *xpp;
    const char *fieldlab; ///< nullptr: refused
    bool adaptive;
    const char *note;     ///< when the method runs differs, or why it is refused
};

const MethodMap kMethods[] = {
    {"euler", "euler", false, nullptr},
    {"modeuler", "trapezoid", false, nullptr}, // Heun's: the explicit trapezoid
    {"rungekutta", "rk4", false, nullptr},
    {"qualrk", "rk4", true, nullptr},          // RK4 with step control
    {"adams", "abm4", false, nullptr},         // Adams–Bashforth–Moulton 4, started by RK4
    {"backeul", "implicit-euler", false, nullptr},
    {"5dp", "dopri5", true, nullptr},
    {"83dp", "dop853", true, nullptr},
    {"stiff", "rodas4", true, "XPPAUT's stiff (a 4th-order Rosenbrock method) becomes rodas4, FieldLab's 4th-order Rosenbrock"},
    {"gear", "bdf", true, "XPPAUT's Gear becomes bdf, FieldLab's variable-step, variable-order BDF (orders 1–5)"},
    {"cvode", "bdf", true, "XPPAUT's CVODE (BDF) becomes bdf, FieldLab's variable-order BDF in CVODE's manner"},
    {"2rb", "rosenbrock23", true, nullptr}, // Rosenbrock 2(3), MATLAB's ode23s
    {"ymp", "implicit-midpoint", false, "XPPAUT's symplectic ymp becomes implicit-midpoint, symplectic for any field"},
    {"discrete", nullptr, false, "meth=discrete iterates a map: a scene integrates a differential equation"},
    {"volterra", nullptr, false, "meth=volterra solves integral equations: a scene integrates a differential equation"},
};

/// What a refused keyword is.
std::optional<std::string> refusedKeyword(const std::string &keyword)
{
    static const std::map<std::string, std::string> refused = {
        {"table", "a table (values read from a file or tabulated): a scene's field is a formula"},
        {"markov", "a Markov process (random jumps): a field is deterministic"},
        {"wiener", "a Wiener process (noise): a field is deterministic"},
        {"global", "a global flag (a reset when a condition is met): a scene's field has no events"},
        {"bdry", "a boundary condition: a scene solves initial value problems"},
        {"bndry", "a boundary condition: a scene solves initial value problems"},
        {"volterra", "a Volterra integral equation: a scene integrates differential equations"},
        {"special", "a special network function: it has no counterpart in FieldLab's formulas"},
        {"group", "a group of lines XPPAUT reads together: a scene has no counterpart"},
        {"vector", "a vector of formulas XPPAUT evaluates at once: write its components out one by one"},
        {"set", "a named set of values: a scene holds one"},
        {"export", "exported C code: a scene runs no code"},
        {"solv", "an algebraic condition solved at each step: a scene's field is explicit"},
        {"option", "an options file: a scene reads no other file"},
        {"options", "an options file: a scene reads no other file"},
        {"opt", "an options file: a scene reads no other file"},
        {"include", "an included file: a scene reads no other file"},
        {"#include", "an included file: a scene reads no other file"},
    };
    const auto it = refused.find(keyword);
    return it == refused.end() ? std::nullopt : std::optional<std::string>(it->second);
}

/// A command word as XPPAUT reads it, by its first letters (form_ode.c: compile_em and
/// do_new_parser test lhs[0] and lhs[1] only): `parameters`, `pars` and `p` are par, `numbers`
/// number, `initial` and `ic` init, `auxiliary` aux, `wien` wiener, `tab` table, `bndry` bdry, …;
/// a word that is not all letters (x', f(x)) is no command.
std::string commandWord(const std::string &word)
{
    const auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
    if (word.empty() || !std::all_of(word.begin(), word.end(), letter))
        return word;
    const auto starts = [&](const char *prefix) { return word.rfind(prefix, 0) == 0; };
    static const std::pair<const char *, const char *> prefixes[] = {
        {"au", "aux"},    {"ma", "markov"}, {"ta", "table"},  {"se", "set"},    {"so", "solv"},
        {"sp", "special"}, {"ex", "export"}, {"on", "only"},   {"gr", "group"},  {"ve", "vector"},
        {"p", "par"},     {"n", "number"},  {"i", "init"},    {"w", "wiener"},  {"g", "global"},
        {"b", "bdry"},    {"o", "option"},  {"v", "volterra"}};
    if (word == "a")
        return "aux"; // not XPPAUT's (it wants AU), but this import has always read it
    for (const auto &[prefix, command] : prefixes)
        if (starts(prefix))
            return command;
    return word;
}

/// The @ options that are settings of XPPAUT's window or of AUTO: no part of a scene.
bool isDisplayOption(const std::string &key)
{
    static const std::set<std::string> keys = {
        "nplot", "xp2", "yp2", "xp3", "yp3", "xp4", "yp4", "xp5", "yp5", "xp6", "yp6", "xp7", "yp7", "xp8",
        "yp8", "zp", "zlo", "zhi", "axes", "lt", "back", "small", "big", "smc", "umc", "xnc", "ync", "bell",
        "phi", "theta", "logfile", "output", "njmp", "trans", "nmesh", "jac_eps", "newt_tol", "newt_iter",
        "bandup", "bandlo", "seed", "ntst", "nmax", "npr", "ds", "dsmin", "dsmax", "parmin", "parmax",
        "normmin", "normmax", "autovar", "autoxmin", "autoxmax", "autoymin", "autoymax", "epsl", "epss",
        "epsu", "delay", "sos", "poimap", "poivar", "poipln", "poisgn", "poistop", "simplot", "fold",
        "rangeover", "rangestep", "rangelow", "rangehigh", "rangereset", "rangeoldic", "range", "tor_per",
        "ploteq", "dfgrid", "dfdraw", "ncdraw", "colormap", "mwcolor", "dwcolor", "forecolor", "backcolor",
        "noout", "transient", "ic", "iwcolor", "ncline"};
    return keys.count(key) != 0;
}

class Importer {
public:
    Importer(const XppLimits &limits) : m_limits(limits) {}

    XppImport run(const std::string &text, const std::string &title)
    {
        if (text.size() > m_limits.fileBytes)
            throw XppError(0, "the file is " + std::to_string(text.size()) + " bytes (at most " +
                                  std::to_string(m_limits.fileBytes) + ")");
        for (const Line &line : logicalLines(text, m_limits)) {
            if (lower(line.text) == "done")
                break;
            statement(line);
        }
        return build(title);
    }

private:
    struct Equation {
        std::string name;
        std::vector<Token> body;
        int line = 0;
    };
    struct Option {
        std::string value;
        int line = 0;
    };

    void declare(const std::string &name, int line, const std::string &what)
    {
        checkName(name, line, what);
        const auto [it, fresh] = m_declared.emplace(lower(name), line);
        if (!fresh)
            throw XppError(line, what + " '" + name + "': the name is already declared on line " +
                                     std::to_string(it->second) + " (XPPAUT's names ignore case)");
        if (m_declared.size() > m_limits.declarations)
            throw XppError(line, "more than " + std::to_string(m_limits.declarations) + " declarations");
    }

    static std::vector<Token> tokens(const std::string &text, int line)
    {
        try {
            return xpp::tokenize(text);
        } catch (const std::invalid_argument &e) {
            throw XppError(line, e.what());
        }
    }

    void statement(const Line &line)
    {
        std::string s = line.text;
        const int n = line.number;
        if (s.empty() || s[0] == '"')
            return;
        if (lower(s.substr(0, 8)) == "#include")
            throw XppError(n, "#include names another file: a scene reads no other file");
        if (s[0] == '#') {
            if (s.rfind(kSceneComment, 0) == 0)
                sceneComment(s.substr(std::char_traits<char>::length(kSceneComment)), n);
            return;
        }
        // Before the tokens: XPPAUT's integrals hold '#', which is no operator.
        const std::string l = lower(s);
        for (std::size_t at = l.find("int"); at != std::string::npos; at = l.find("int", at + 1)) {
            const std::size_t next = l.find_first_not_of(" \t", at + 3);
            if ((at == 0 || !(std::isalnum(static_cast<unsigned char>(l[at - 1])) || l[at - 1] == '_')) &&
                next != std::string::npos && (l[next] == '{' || l[next] == '['))
                throw XppError(n, "int{…} is an integral over the past: a Volterra equation, not an ordinary "
                                  "differential equation");
        }
        s = trim(s.substr(0, s.find('#'))); // a comment after a statement
        arrays(s, n);
        if (s[0] == '@') {
            options(s.substr(1), n);
            return;
        }
        if (s[0] == '!') {
            definition(s.substr(1), n, "the derived parameter");
            return;
        }
        // A keyword is the first word, followed by a blank and something other than '='.
        const std::size_t wordEnd = std::min(s.find_first_of(" \t"), s.size());
        const std::string keyword = lower(s.substr(0, wordEnd)), rest = trim(s.substr(wordEnd));
        if (wordEnd < s.size() && !rest.empty() && rest[0] != '=') {
            // A word this import refuses by its own name keeps it (include is no init).
            const std::string command = refusedKeyword(keyword) ? keyword : commandWord(keyword);
            if (command == "par" || command == "number") {
                const std::string &what = command;
                for (const Assignment &a : assignments(rest, n, what)) {
                    declare(a.name, n, what == "number" ? "the number" : "the parameter");
                    m_parameters.push_back({a.name, parseValue(a.value, n, a.name)});
                    m_parameterLines[a.name] = n;
                }
                return;
            }
            if (command == "only") {
                m_notes.push_back("line " + std::to_string(n) + ": " + keyword +
                                  ": the quantities XPPAUT keeps for its output, not a part of a scene: not used");
                return;
            }
            if (command == "init") {
                for (const Assignment &a : assignments(rest, n, "init"))
                    m_inits.push_back({a.name, a.value, n});
                return;
            }
            if (command == "aux") {
                const auto eq = rest.find('=');
                if (eq == std::string::npos)
                    throw XppError(n, "aux: expected aux name=formula");
                const std::string name = trim(rest.substr(0, eq));
                declare(name, n, "the aux quantity");
                m_aux.push_back({name, tokens(rest.substr(eq + 1), n), n});
                return;
            }
            if (auto why = refusedKeyword(command))
                throw XppError(n, keyword +
                                      (keyword == command ? "" : " (XPPAUT's " + command + ", read by its first letters)") +
                                      " is " + *why + ": a scene cannot hold it");
        }
        if (auto why = refusedKeyword(keyword); why && wordEnd == s.size())
            throw XppError(n, keyword + " is " + *why + ": a scene cannot hold it");
        equation(s, n);
    }

    /// XPPAUT's arrays (x[1..3]'=…, init x[1..3]=…, the %[1..3] … % blocks) are expanded into
    /// numbered names when XPPAUT reads the file: refused, naming the array, rather than misread.
    static void arrays(const std::string &s, int n)
    {
        if (s[0] == '%')
            throw XppError(n, "'" + s + "' opens or closes an array block (%[i..j] … %): write its lines out one "
                              "by one (x1'=…, x2'=…)");
        for (std::size_t at = s.find('['); at != std::string::npos; at = s.find('[', at + 1)) {
            std::size_t e = s.find_last_not_of(" \t", at == 0 ? 0 : at - 1);
            if (at == 0 || e == std::string::npos)
                continue;
            std::size_t b = e + 1;
            while (b > 0 && (std::isalnum(static_cast<unsigned char>(s[b - 1])) || s[b - 1] == '_'))
                --b;
            const std::size_t close = s.find(']', at);
            if (b <= e)
                throw XppError(n, "'" + s.substr(b, close == std::string::npos ? std::string::npos : close + 1 - b) +
                                      "' is an array: XPPAUT expands " + s.substr(b, e + 1 - b) +
                                      "[i..j] into numbered names; write them out one by one (x1'=…, x2'=…)");
        }
    }

    void equation(const std::string &s, int n)
    {
        const std::vector<Token> t = tokens(s, n);
        // Found wherever they are, so that a definition never used is refused too.
        for (std::size_t i = 0; i + 1 < t.size(); ++i) {
            const std::string word = t[i].kind == Token::Kind::Name ? lower(t[i].text) : std::string();
            const Token &next = t[i + 1];
            if ((word == "delay" || word == "ran" || word == "normal" || word == "shift" || word == "del_shft") &&
                next.kind == Token::Kind::Operator && next.text == "(")
                throw XppError(n, word == "delay" || word == "shift" || word == "del_shft"
                                      ? word + "(…) is a delay: FieldLab integrates ordinary differential equations, "
                                               "not delay equations"
                                      : word + "(…) draws random numbers: a field is deterministic, it has no randomness");
        }
        const auto body = [&](std::size_t from) { return std::vector<Token>(t.begin() + long(from), t.end()); };
        const auto is = [&](std::size_t i, const char *text) {
            return i < t.size() && t[i].kind == Token::Kind::Operator && t[i].text == text;
        };
        const auto isName = [&](std::size_t i) { return i < t.size() && t[i].kind == Token::Kind::Name; };
        if (!t.empty() && t[0].kind == Token::Kind::Number && t[0].text == "0" && is(1, "="))
            throw XppError(n, "0=… is an algebraic equation (a DAE): a scene integrates differential equations");
        if (isName(0) && is(1, "'") && is(2, "=")) // x'=…
            return ode(t[0].text, body(3), n);
        if (isName(0) && is(1, "/") && isName(2) && lower(t[2].text) == "dt" && is(3, "=") && t[0].text.size() > 1 &&
            (t[0].text[0] == 'd' || t[0].text[0] == 'D')) // dx/dt=…
            return ode(t[0].text.substr(1), body(4), n);
        if (isName(0) && is(1, "(")) {
            std::size_t close = 2;
            while (close < t.size() && !is(close, ")"))
                ++close;
            if (!is(close + 1, "="))
                throw XppError(n, "cannot read '" + s + "': expected f(x,y)=…, x(0)=…, x'=… or dx/dt=…");
            if (close == 3 && t[2].kind == Token::Kind::Number) { // x(0)=1
                if (parseValue(t[2].text, n, t[0].text + "(…)") != 0)
                    throw XppError(n, t[0].text + "(" + t[2].text + ")=…: only the initial value " + t[0].text +
                                          "(0) is a scene's");
                std::string value;
                for (std::size_t i = close + 2; i < t.size(); ++i)
                    value += t[i].text;
                m_inits.push_back({t[0].text, value, n});
                return;
            }
            std::vector<std::string> formals;
            for (std::size_t i = 2; i < close; ++i) {
                if (i % 2 == 0 && isName(i))
                    formals.push_back(t[i].text);
                else if (i % 2 == 1 && is(i, ","))
                    continue;
                else if (lower(t[2].text) == "t" && (is(3, "+") || is(3, "-")))
                    throw XppError(n, t[0].text + "(t+…)=… is a difference equation (a map): a scene integrates "
                                                  "differential equations");
                else
                    throw XppError(n, "a user function's arguments are names separated by commas: '" + s + "'");
            }
            if (formals.empty() || formals.size() > 9)
                throw XppError(n, "a user function takes 1 to 9 arguments");
            declare(t[0].text, n, "the function");
            xpp::Definition d{t[0].text, {}, body(close + 2), n, true, "the user function"};
            std::set<std::string> seen;
            for (const std::string &f : formals) {
                checkName(f, n, "the argument");
                if (!seen.insert(lower(f)).second)
                    throw XppError(n, "the argument '" + f + "' is given twice");
                d.formals.push_back(lower(f));
            }
            m_names.inlined[lower(d.spelling)] = std::move(d);
            return;
        }
        if (isName(0) && is(1, "=")) // w=…: a fixed quantity
            return definition(s, n, "the fixed quantity");
        throw XppError(n, "cannot read '" + s + "': expected x'=…, dx/dt=…, par, init, aux, !name=…, f(x)=…, @ "
                          "options or done");
    }

    void ode(const std::string &name, std::vector<Token> body, int n)
    {
        declare(name, n, "the variable");
        if (m_equations.size() >= kMaxExpressionComponents)
            throw XppError(n, "more than " + std::to_string(kMaxExpressionComponents) + " equations");
        m_equations.push_back({name, std::move(body), n});
    }

    void definition(const std::string &s, int n, const char *what)
    {
        const auto eq = s.find('=');
        if (eq == std::string::npos)
            throw XppError(n, std::string(what) + ": expected name=formula");
        const std::string name = trim(s.substr(0, eq));
        declare(name, n, what);
        m_names.inlined[lower(name)] = {name, {}, tokens(s.substr(eq + 1), n), n, false, what};
    }

    void sceneComment(const std::string &text, int n)
    {
        if (m_sceneLine != 0)
            throw XppError(n, "a second '# fieldlab-scene:' comment (the first is on line " +
                                  std::to_string(m_sceneLine) + ")");
        m_sceneLine = n;
        try {
            m_extras = Json::parse(text);
        } catch (const Json::exception &) {
            throw XppError(n, "# fieldlab-scene: expected one JSON object of scene keys on the line");
        }
        if (!m_extras.is_object())
            throw XppError(n, "# fieldlab-scene: expected one JSON object of scene keys on the line");
    }

    void options(const std::string &text, int n)
    {
        std::vector<std::string> ignored, unknown;
        for (const Assignment &a : assignments(text, n, "@")) {
            const std::string key = lower(a.name);
            static const std::set<std::string> mapped = {"total", "t0", "dt", "nout", "xlo", "xhi", "ylo", "yhi",
                                                        "xp", "yp", "meth", "method", "maxstor", "tol", "atol",
                                                        "dtmin", "dtmax", "bound"};
            if (mapped.count(key) != 0)
                m_options[key == "method" ? "meth" : key] = {a.value, n};
            else
                (isDisplayOption(key) ? ignored : unknown).push_back(a.name);
        }
        const auto note = [&](const std::vector<std::string> &keys, const char *what) {
            std::string list;
            for (const std::string &k : keys)
                list += (list.empty() ? "" : ", ") + k;
            if (!list.empty())
                m_notes.push_back("line " + std::to_string(n) + ": @ " + list + ": " + what + ": not used");
        };
        note(ignored, "settings of XPPAUT's window, AUTO or output, not a part of a scene");
        note(unknown, "not options this import knows");
    }

    double option(const char *key, double fallback) const
    {
        const auto it = m_options.find(key);
        return it == m_options.end() ? fallback : parseValue(it->second.value, it->second.line, std::string("@ ") + key);
    }
    int optionLine(const char *key) const
    {
        const auto it = m_options.find(key);
        return it == m_options.end() ? 0 : it->second.line;
    }
    double positiveOption(const char *key, double fallback) const
    {
        const double v = option(key, fallback);
        if (!(v > 0))
            throw XppError(optionLine(key), std::string("@ ") + key + ": must be positive");
        return v;
    }

    int axis(const char *key, int fallback)
    {
        const auto it = m_options.find(key);
        if (it == m_options.end())
            return fallback;
        const std::string name = lower(it->second.value);
        if (name == "t") {
            m_notes.push_back("line " + std::to_string(it->second.line) + ": @ " + key +
                              "=t: a scene draws two state components, not time; the view draws " +
                              m_equations[std::size_t(fallback)].name + " instead");
            return fallback;
        }
        for (std::size_t i = 0; i < m_equations.size(); ++i)
            if (lower(m_equations[i].name) == name)
                return int(i);
        throw XppError(it->second.line, std::string("@ ") + key + "=" + it->second.value + ": not a variable");
    }

    IntegratorDef integrator()
    {
        IntegratorDef def;
        SolverDef &s = def.solver;
        const std::string meth = lower(m_options.count("meth") ? m_options.at("meth").value : "rungekutta");
        const int methLine = optionLine("meth");
        // XPPAUT reads a method by its first letter alone (set_option in load_eqn.c: the keys
        // "demragvbqsc582y"), so meth=Runge-Kutta, meth=rk4 and meth=rungekutta are one method;
        // the first letters of kMethods' names are those keys.
        const MethodMap *map = nullptr;
        for (const MethodMap &m : kMethods)
            if (meth[0] == m.xpp[0])
                map = &m;
        if (map == nullptr)
            throw XppError(methLine, "@ meth=" + meth + ": not one of XPPAUT's methods (euler, modeuler, rungekutta, "
                                     "qualrk, adams, backeul, 5dp, 83dp, stiff, gear, cvode, 2rb, ymp; XPPAUT reads "
                                     "the first letter)");
        const std::string readAs = meth == map->xpp ? std::string()
                                                    : "@ meth=" + meth + " is XPPAUT's " + map->xpp +
                                                          " (XPPAUT reads a method by its first letter): ";
        if (map->fieldlab == nullptr)
            throw XppError(methLine, readAs + map->note);
        if (!readAs.empty())
            m_notes.push_back("line " + std::to_string(methLine) + ": " + readAs + map->fieldlab);
        if (findMethodEntry(map->fieldlab) == nullptr)
            throw XppError(methLine, "@ meth=" + meth + ": its counterpart " + map->fieldlab +
                                         " is not in this build's methods");
        if (map->note != nullptr)
            m_notes.push_back("line " + std::to_string(methLine) + ": @ meth=" + meth + ": " + map->note);
        s.method = map->fieldlab;
        s.adaptive = map->adaptive;
        const double dt = option("dt", 0.05);
        if (dt == 0)
            throw XppError(optionLine("dt"), "@ dt: must not be zero");
        s.h = std::abs(dt);
        const bool tol = m_options.count("tol") != 0, atol = m_options.count("atol") != 0;
        if (tol || atol) {
            // XPPAUT's TOL is relative, ATOL absolute; one not given takes the other's value.
            const double r = tol ? positiveOption("tol", 1) : positiveOption("atol", 1);
            const double a = atol ? positiveOption("atol", 1) : r;
            s.tolerance = Tolerance::mixed(a, r);
        }
        s.hmin = positiveOption("dtmin", s.hmin);
        s.hmax = positiveOption("dtmax", s.hmax);
        const double maxstor = positiveOption("maxstor", double(s.maxSteps));
        if (maxstor != std::floor(maxstor) || maxstor > 1e9)
            throw XppError(optionLine("maxstor"), "@ maxstor: must be a whole number up to 1e9");
        s.maxSteps = std::int64_t(maxstor);
        return def;
    }

    XppImport build(const std::string &title)
    {
        if (m_equations.empty())
            throw XppError(0, "no differential equation: an .ode file needs at least one x'=… (or dx/dt=…) line");
        // The names a formula may use.
        m_names.plain["t"] = "t";
        for (const Equation &e : m_equations)
            m_names.plain[lower(e.name)] = e.name;
        for (const auto &p : m_parameters)
            m_names.plain[lower(p.first)] = p.first;
        const std::size_t maxLength = kMaxExpressionLength;
        const auto translate = [&](const std::vector<Token> &body, int line) {
            return xpp::toMuparser(body, m_names, line, maxLength, m_limits.nesting);
        };
        ExpressionDef field;
        field.variables.clear();
        for (const Equation &e : m_equations) {
            field.variables.push_back(e.name);
            field.rhs.push_back(translate(e.body, e.line));
        }
        for (const auto &p : m_parameters)
            field.parameters[p.first] = p.second;
        // Every definition is translated once, so that one never used is still checked (a
        // function's body with its arguments taken as plain names).
        for (const auto &[key, d] : m_names.inlined) {
            if (!d.function) {
                translate({Token{Token::Kind::Name, d.spelling, {}}}, d.line);
                continue;
            }
            xpp::NameTable names = m_names;
            for (const std::string &formal : d.formals)
                names.plain[formal] = formal;
            xpp::toMuparser(d.body, names, d.line, maxLength, m_limits.nesting);
        }

        Scene scene;
        // A file's name need not be UTF-8; a scene's title must be.
        scene.title = Json::parse(Json(title).dump(-1, ' ', false, Json::error_handler_t::replace)).get<std::string>();
        scene.field = field;
        std::vector<double> seed(m_equations.size(), 0.0);
        for (const Init &init : m_inits) {
            const auto it = std::find_if(m_equations.begin(), m_equations.end(),
                                         [&](const Equation &e) { return lower(e.name) == lower(init.name); });
            if (it == m_equations.end())
                throw XppError(init.line, "init " + init.name + ": not a variable (the variables are the names of x'=… lines)");
            seed[std::size_t(it - m_equations.begin())] = parseValue(init.value, init.line, init.name);
        }
        scene.seeds = {seed};

        const double dt = option("dt", 0.05);
        const double total = positiveOption("total", 20);
        const double nout = positiveOption("nout", 1);
        if (nout != std::floor(nout))
            throw XppError(optionLine("nout"), "@ nout: must be a whole number");
        scene.time.t0 = option("t0", 0);
        scene.time.t1 = scene.time.t0 + (dt < 0 ? -total : total);
        if (!std::isfinite(scene.time.t1))
            throw XppError(std::max(optionLine("total"), optionLine("t0")),
                           "@ t0 + total overflows: the end of the runs is not a finite time");
        scene.time.frame = std::abs(dt) * nout;
        scene.integrators = {integrator()};
        if (m_options.count("bound") != 0) {
            positiveOption("bound", 1);
            m_notes.push_back("line " + std::to_string(optionLine("bound")) +
                              ": @ bound: a scene has no bound on |x|; a run that overflows stops as non-finite");
        }
        scene.view.x = {option("xlo", scene.view.x[0]), option("xhi", scene.view.x[1])};
        scene.view.y = {option("ylo", scene.view.y[0]), option("yhi", scene.view.y[1])};
        const int second = m_equations.size() > 1 ? 1 : 0;
        scene.view.axes = {axis("xp", 0), axis("yp", second)};
        if (!m_aux.empty()) {
            scene.invariant = translate(m_aux[0].body, m_aux[0].line);
            m_notes.push_back("line " + std::to_string(m_aux[0].line) + ": aux " + m_aux[0].name +
                              ": the scene's invariant, plotted along the runs (the Analysis dock's Invariant tab)");
            for (std::size_t i = 1; i < m_aux.size(); ++i) {
                translate(m_aux[i].body, m_aux[i].line);
                m_notes.push_back("line " + std::to_string(m_aux[i].line) + ": aux " + m_aux[i].name +
                                  ": a scene plots one quantity along the runs, the first aux (" + m_aux[0].name +
                                  "): this one is not kept");
            }
        }
        return {checked(scene), m_notes};
    }

    /// The scene through the scene file's loader, with the comment's keys; its refusal names the
    /// line that set the value.
    Scene checked(const Scene &scene)
    {
        Json doc = Json::parse(serializeScene(scene));
        if (m_sceneLine != 0)
            applySceneComment(doc);
        try {
            return parseScene(doc.dump(-1, ' ', false, Json::error_handler_t::replace), m_limits.scene);
        } catch (const SceneError &e) {
            throw XppError(lineOf(e.path()), "the scene it makes is refused: " + std::string(e.what()));
        }
    }

    void applySceneComment(Json &doc)
    {
        const auto refuse = [&](const std::string &key, const std::string &why) {
            throw XppError(m_sceneLine, "# fieldlab-scene: " + key + ": " + why);
        };
        const auto merge = [&](const char *key, std::initializer_list<const char *> allowed) {
            const Json &part = m_extras.at(key);
            if (!part.is_object())
                refuse(key, "must be an object");
            for (const auto &item : part.items()) {
                if (std::find_if(allowed.begin(), allowed.end(), [&](const char *a) { return item.key() == a; }) ==
                    allowed.end())
                    refuse(std::string(key) + "." + item.key(), "not a key this comment may set (the .ode lines set it)");
                doc[key][item.key()] = item.value();
            }
        };
        for (const auto &item : m_extras.items()) {
            const std::string &key = item.key();
            if (key == "title" || key == "description" || key == "what_to_do" || key == "what_to_look_for" ||
                key == "marks" || key == "show" || key == "invariant" || key == "seeds" || key == "integrators")
                doc[key] = item.value();
            else if (key == "view")
                merge("view", {"log", "aspect"});
            else if (key == "field")
                merge("field", {"ranges", "exact", "second_order"});
            else if (key == "time") {
                merge("time", {"t1", "frame", "direction", "frames", "first_frame", "frame_count"});
                if (item.value().contains("frames") && !item.value().contains("frame"))
                    doc["time"].erase("frame");
            } else if (key == "integrator") {
                if (!item.value().is_object())
                    refuse(key, "must be an object");
                for (const auto &setting : item.value().items())
                    doc["integrators"][0][setting.key()] = setting.value();
            } else
                refuse(key, "not a key this comment may set");
        }
    }

    int lineOf(const std::string &path) const
    {
        const auto starts = [&](const char *prefix) { return path.rfind(prefix, 0) == 0; };
        if (m_sceneLine != 0 && !starts("field.rhs") && !starts("field.parameters"))
            for (const auto &item : m_extras.items())
                if (path.rfind(item.key(), 0) == 0 && (item.key() != "integrator" || starts("integrators[0]")))
                    return m_sceneLine;
        for (std::size_t i = 0; i < m_equations.size(); ++i)
            if (starts(("field.rhs[" + std::to_string(i) + "]").c_str()))
                return m_equations[i].line;
        if (starts("field.parameters."))
            if (auto it = m_parameterLines.find(path.substr(17)); it != m_parameterLines.end())
                return it->second;
        if (starts("invariant") && !m_aux.empty())
            return m_aux[0].line;
        if (starts("seeds"))
            return m_inits.empty() ? m_equations[0].line : m_inits.back().line;
        const char *keys[] = {"dt", "total", "t0", "nout", "meth", "tol", "atol", "dtmin", "dtmax", "maxstor",
                              "xlo", "xhi", "ylo", "yhi"};
        int line = 0;
        for (const char *k : keys)
            if ((starts("time") || starts("integrators") || starts("view") || starts("(")) && optionLine(k) != 0)
                line = std::max(line, optionLine(k));
        return line != 0 ? line : m_sceneLine;
    }

    struct Init {
        std::string name, value;
        int line = 0;
    };
    struct Aux {
        std::string name;
        std::vector<Token> body;
        int line = 0;
    };

    const XppLimits &m_limits;
    std::vector<Equation> m_equations;
    std::vector<std::pair<std::string, double>> m_parameters; ///< par and number, in the file's order
    std::map<std::string, int> m_parameterLines;
    std::vector<Init> m_inits;
    std::vector<Aux> m_aux;
    xpp::NameTable m_names;
    std::map<std::string, int> m_declared; ///< lowercase name → its line
    std::map<std::string, Option> m_options;
    std::vector<std::string> m_notes;
    Json m_extras;
    int m_sceneLine = 0;
};

} // namespace
} // namespace xpp

XppImport importXpp(const std::string &text, const std::string &title, const XppLimits &limits)
{
    return xpp::Importer(limits).run(text, title);
}

bool isXppFileName(const std::string &fileName)
{
    return fileName.size() > 4 && xpp::lower(std::string_view(fileName).substr(fileName.size() - 4)) == ".ode";
}

XppImport loadXppFile(const std::string &fileName, const XppLimits &limits)
{
    std::string text;
    try {
        text = readInputFile(fileName, limits.fileBytes);
    } catch (const SceneError &e) {
        throw XppError(0, e.reason());
    }
    std::string title = std::filesystem::path(fileName).stem().string();
    return importXpp(text, title.empty() ? "Untitled" : title, limits);
}

} // namespace fieldlab
