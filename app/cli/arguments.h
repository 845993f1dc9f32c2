#pragma once
// Command-line options of fieldlab-cli: parsed strictly, refused with a message that names the option.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab::cli {

/// Bad usage: the message names the option and what is wrong; the CLI exits with status 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::string name;        ///< without the dashes: "h", "frame-mode"
    std::string valueName;   ///< "H"; empty for a flag
    std::string help;
    bool repeatable = false; ///< may be given several times (--param)
};

/// The parsed options of one command.
class Arguments {
public:
    /// Parses args (the words after the command name). Accepts "--name value" and "--name=value".
    Arguments(const std::string &command, const std::vector<OptionSpec> &specs,
              const std::vector<std::string> &args);

    bool has(const std::string &name) const;
    /// The value of a single-valued option, or fallback.
    std::string value(const std::string &name, const std::string &fallback = {}) const;
    const std::vector<std::string> &values(const std::string &name) const;
    const std::vector<std::string> &positional() const { return m_positional; }

    /// A finite number; otherwise "--name: 'text' is not a number".
    double number(const std::string &name, double fallback) const;
    /// A whole number in [minimum, maximum].
    long long integer(const std::string &name, long long fallback, long long minimum, long long maximum) const;
    /// Comma-separated finite numbers.
    std::vector<double> numbers(const std::string &name) const;

private:
    std::string m_command;
    std::map<std::string, std::vector<std::string>> m_values;
    std::vector<std::string> m_positional;
};

/// Parses text as a finite double; throws UsageError naming option.
double parseNumber(const std::string &option, const std::string &text);
/// Parses "1, 2.5, -3" into numbers; throws UsageError naming option and the item.
std::vector<double> parseNumberList(const std::string &option, const std::string &text);

/// The help text of a command's options, one line each.
std::string optionsHelp(const std::vector<OptionSpec> &specs);

} // namespace fieldlab::cli
