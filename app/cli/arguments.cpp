#include "arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>

namespace fieldlab::cli {

namespace {

std::string trimmed(const std::string &s)
{
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos)
        return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

const std::vector<std::string> kNone;

} // namespace

namespace {

/// The number text says, or why it is none: "is not a number", "is not a finite number" (past the
/// largest double), "is below the smallest normal double (2.2e-308)". Subnormal values (and those
/// that round to 0) are refused for every option: they carry fewer than 53 bits, and a step, a
/// tolerance or a state that small is a typing error, not a setting (give 0 for zero).
std::optional<std::string> numberProblem(const std::string &t, double &v)
{
    if (t.empty())
        return std::string("a number is missing");
    char *end = nullptr;
    errno = 0;
    v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0')
        return std::string("is not a number");
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
        return std::string("is not a finite number");
    if (errno == ERANGE || (v != 0 && std::abs(v) < std::numeric_limits<double>::min()))
        return std::string("is below the smallest normal double (2.2e-308)");
    return std::nullopt;
}

} // namespace

double parseNumber(const std::string &option, const std::string &text)
{
    const std::string t = trimmed(text);
    double v = 0;
    if (auto problem = numberProblem(t, v))
        throw UsageError("--" + option + ": " + (t.empty() ? *problem : "'" + text + "' " + *problem));
    return v;
}

std::vector<double> parseNumberList(const std::string &option, const std::string &text)
{
    std::vector<double> list;
    std::stringstream stream(text);
    std::string item;
    int index = 0;
    while (std::getline(stream, item, ',')) {
        double v = 0;
        if (auto problem = numberProblem(trimmed(item), v)) {
            // An empty item or a word is not a number; past the largest double, not a finite one.
            const std::string why = *problem == "a number is missing" || *problem == "is not a number"
                                        ? "is not a finite number"
                                        : *problem;
            throw UsageError("--" + option + ": item " + std::to_string(index + 1) + ", '" + trimmed(item) + "', " + why);
        }
        list.push_back(v);
        ++index;
    }
    if (list.empty() || (!text.empty() && text.back() == ','))
        throw UsageError("--" + option + ": expected comma-separated numbers, got '" + text + "'");
    return list;
}

Arguments::Arguments(const std::string &command, const std::vector<OptionSpec> &specs,
                     const std::vector<std::string> &args)
    : m_command(command)
{
    auto find = [&specs](const std::string &name) -> const OptionSpec * {
        for (const OptionSpec &s : specs)
            if (s.name == name)
                return &s;
        return nullptr;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &word = args[i];
        if (word.size() < 3 || word.compare(0, 2, "--") != 0) {
            if (!word.empty() && word[0] == '-' && word != "-" && word.size() > 1 && !std::isdigit(static_cast<unsigned char>(word[1])))
                throw UsageError("unknown option '" + word + "' for '" + command + "' (options start with --)");
            m_positional.push_back(word);
            continue;
        }
        std::string name = word.substr(2);
        std::string inlineValue;
        bool hasInline = false;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name.resize(eq);
            hasInline = true;
        }
        const OptionSpec *spec = find(name);
        if (spec == nullptr)
            throw UsageError("unknown option '--" + name + "' for '" + command + "' (see 'fieldlab-cli " + command +
                             " --help')");
        if (!spec->repeatable && m_values.count(name) != 0)
            throw UsageError("--" + name + ": given more than once");
        if (spec->valueName.empty()) {
            if (hasInline)
                throw UsageError("--" + name + ": takes no value");
            m_values[name].push_back({});
            continue;
        }
        if (!hasInline) {
            if (i + 1 >= args.size())
                throw UsageError("--" + name + ": needs a value (" + spec->valueName + ")");
            inlineValue = args[++i];
        }
        m_values[name].push_back(inlineValue);
    }
}

bool Arguments::has(const std::string &name) const { return m_values.count(name) != 0; }

std::string Arguments::value(const std::string &name, const std::string &fallback) const
{
    const auto it = m_values.find(name);
    return it == m_values.end() ? fallback : it->second.back();
}

const std::vector<std::string> &Arguments::values(const std::string &name) const
{
    const auto it = m_values.find(name);
    return it == m_values.end() ? kNone : it->second;
}

double Arguments::number(const std::string &name, double fallback) const
{
    return has(name) ? parseNumber(name, value(name)) : fallback;
}

long long Arguments::integer(const std::string &name, long long fallback, long long minimum, long long maximum) const
{
    if (!has(name))
        return fallback;
    const std::string text = trimmed(value(name));
    char *end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE)
        throw UsageError("--" + name + ": '" + value(name) + "' is not a whole number");
    if (v < minimum || v > maximum)
        throw UsageError("--" + name + ": must be between " + std::to_string(minimum) + " and " +
                         std::to_string(maximum) + ", got " + text);
    return v;
}

std::vector<double> Arguments::numbers(const std::string &name) const
{
    return parseNumberList(name, value(name));
}

std::string optionsHelp(const std::vector<OptionSpec> &specs)
{
    std::string text;
    for (const OptionSpec &s : specs) {
        std::string left = "  --" + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
        if (left.size() < 28)
            left.resize(28, ' ');
        else
            left += "  ";
        text += left + s.help + "\n";
    }
    return text;
}

} // namespace fieldlab::cli
