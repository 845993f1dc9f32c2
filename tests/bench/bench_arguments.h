#pragma once
// The benchmark programs' command lines, read one way: `--flag`, `--name VALUE`, ranges and
// choices checked, and every refusal printed as "PROGRAM: --name must be …" on stderr.

#include <cerrno>
#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <string>

namespace fieldlab::bench {

class BenchArguments {
public:
    BenchArguments(std::string program, int argc, char **argv)
        : m_program(std::move(program)), m_argc(argc), m_argv(argv)
    {
    }

    /// Moves to the next option; false after the last one.
    bool next()
    {
        if (++m_index >= m_argc)
            return false;
        m_option = m_argv[m_index];
        return true;
    }

    /// Whether the current option is name.
    bool is(const char *name) const { return m_option == name; }
    bool isHelp() const { return is("--help") || is("-h"); }
    const std::string &option() const { return m_option; }

    /// The value after the current option, or false (and the message) when there is none.
    bool value(std::string &out)
    {
        if (m_index + 1 >= m_argc)
            return fail(m_option + " needs a value");
        out = m_argv[++m_index];
        return true;
    }

    /// An integer value in [min, max].
    bool integer(int &out, int min, int max)
    {
        std::string text;
        if (!value(text))
            return false;
        char *end = nullptr;
        errno = 0;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (end == text.c_str() || *end != '\0' || errno != 0 || v < min || v > max)
            return fail(m_option + " must be between " + std::to_string(min) + " and " + std::to_string(max));
        out = int(v);
        return true;
    }

    /// A number in [min, max].
    bool number(double &out, double min, double max)
    {
        std::string text;
        if (!value(text))
            return false;
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(v >= min && v <= max))
            return fail(m_option + " must be between " + shortNumber(min) + " and " + shortNumber(max));
        out = v;
        return true;
    }

    /// One of choices: "--format must be table or csv".
    bool choice(std::string &out, std::initializer_list<const char *> choices)
    {
        std::string text;
        if (!value(text))
            return false;
        std::string listed;
        std::size_t i = 0;
        for (const char *c : choices) {
            if (text == c) {
                out = text;
                return true;
            }
            listed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + std::string(c);
            ++i;
        }
        return fail(m_option + " must be " + listed);
    }

    /// Prints "PROGRAM: message" on stderr; false, for `return args.fail(…)`.
    bool fail(const std::string &message) const
    {
        std::cerr << m_program << ": " << message << '\n';
        return false;
    }

    /// The refusal of an option nobody reads, followed by the usage when one is given.
    bool unknown(void (*usage)(std::ostream &) = nullptr) const
    {
        fail("unknown option " + m_option + (usage ? "" : " (try --help)"));
        if (usage)
            usage(std::cerr);
        return false;
    }

private:
    static std::string shortNumber(double v)
    {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.')
            s.pop_back();
        return s;
    }

    std::string m_program;
    int m_argc;
    char **m_argv;
    int m_index = 0;
    std::string m_option;
};

} // namespace fieldlab::bench
