#include "fieldlab/symbolic_jacobian.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <list>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace fieldlab {

namespace {

// The non-smooth functions of the expression language, as GiNaC functions with the derivative
// convention of symbolic_jacobian.h. GiNaC's own abs is complex-valued (its derivative involves
// conjugates), so abs, sign and rint are FieldLab's; min, max, the conditional, the comparisons and
// the logic operators have no GiNaC counterpart.
DECLARE_FUNCTION_1P(fl_abs)
DECLARE_FUNCTION_1P(fl_sign)
DECLARE_FUNCTION_1P(fl_rint)
DECLARE_FUNCTION_2P(fl_min)
DECLARE_FUNCTION_2P(fl_max)
DECLARE_FUNCTION_3P(fl_if)
DECLARE_FUNCTION_2P(fl_lt)
DECLARE_FUNCTION_2P(fl_le)
DECLARE_FUNCTION_2P(fl_gt)
DECLARE_FUNCTION_2P(fl_ge)
DECLARE_FUNCTION_2P(fl_eq)
DECLARE_FUNCTION_2P(fl_ne)
DECLARE_FUNCTION_2P(fl_and)
DECLARE_FUNCTION_2P(fl_or)

GiNaC::ex absDerivative(const GiNaC::ex &u, unsigned) { return fl_sign(u); }
GiNaC::ex flatDerivative1(const GiNaC::ex &, unsigned) { return 0; }
GiNaC::ex flatDerivative2(const GiNaC::ex &, const GiNaC::ex &, unsigned) { return 0; }
GiNaC::ex minDerivative(const GiNaC::ex &a, const GiNaC::ex &b, unsigned k)
{
    return k == 0 ? fl_if(fl_le(a, b), 1, 0) : fl_if(fl_le(a, b), 0, 1);
}
GiNaC::ex maxDerivative(const GiNaC::ex &a, const GiNaC::ex &b, unsigned k)
{
    return k == 0 ? fl_if(fl_ge(a, b), 1, 0) : fl_if(fl_ge(a, b), 0, 1);
}
GiNaC::ex ifDerivative(const GiNaC::ex &c, const GiNaC::ex &, const GiNaC::ex &, unsigned k)
{
    if (k == 0)
        return 0;
    return k == 1 ? fl_if(c, 1, 0) : fl_if(c, 0, 1);
}

REGISTER_FUNCTION(fl_abs, derivative_func(absDerivative))
REGISTER_FUNCTION(fl_sign, derivative_func(flatDerivative1))
REGISTER_FUNCTION(fl_rint, derivative_func(flatDerivative1))
REGISTER_FUNCTION(fl_min, derivative_func(minDerivative))
REGISTER_FUNCTION(fl_max, derivative_func(maxDerivative))
REGISTER_FUNCTION(fl_if, derivative_func(ifDerivative))
REGISTER_FUNCTION(fl_lt, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_le, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_gt, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_ge, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_eq, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_ne, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_and, derivative_func(flatDerivative2))
REGISTER_FUNCTION(fl_or, derivative_func(flatDerivative2))

/// What the symbolic form cannot express; differentiateField reports it as its problem.
struct Unsupported : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Largest degree a power may reach in the symbolic form. GiNaC expands (y/2)^n into y^n·2^-n with
/// 2^-n exact, so (y/2)^9^9 would compute an integer of 387 million bits; well before that the
/// coefficients leave double's range anyway, and differences take over.
constexpr double kMaxExponent = 4096;

/// The largest product of numeric exponents along a path of e: y^3 gives 3, (y^3 + 1)^5 gives 15.
double exponentBound(const GiNaC::ex &e)
{
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)))
        return std::abs(GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double()) * exponentBound(e.op(0));
    double bound = 1;
    for (std::size_t i = 0; i < e.nops(); ++i)
        bound = std::max(bound, exponentBound(e.op(i)));
    return bound;
}

/// Deepest nesting the recursive reader follows (an expression of 4096 characters can nest 2000
/// parentheses; the evaluator handles that, the symbolic form gives up and differences take over).
constexpr int kMaxDepth = 200;

/// Reads one right-hand side in muparser's grammar (as probed on muparser 2.3.3):
///   conditional := or ['?' conditional ':' conditional]      (right-associative, lowest)
///   or := and {'||' and};  and := comparison {'&&' comparison}
///   comparison := sum {('<' | '<=' | '>' | '>=' | '==' | '!=') sum}
///   sum := product {('+' | '-') product};  product := signed {('*' | '/') signed}
///   signed := ['-' | '+'] power                                  (-2^2 = -4, one sign at most)
///   power := primary ['^' signed]                                (right-associative: 2^-3^2 = 2^-9)
///   primary := number | name | name '(' arguments ')' | '(' conditional ')'
/// Numbers become exact rationals (0.04 is 1/25), so that the derivatives are exact too.
class Reader {
public:
    Reader(const std::string &text, const std::map<std::string, GiNaC::realsymbol> &symbols)
        : m_text(text), m_symbols(symbols)
    {
    }

    GiNaC::ex read()
    {
        GiNaC::ex e = conditional();
        skipBlank();
        if (m_pos != m_text.size())
            throw Unsupported("unexpected text at " + std::to_string(m_pos));
        return e;
    }

private:
    const std::string &m_text;
    const std::map<std::string, GiNaC::realsymbol> &m_symbols;
    std::size_t m_pos = 0;
    int m_depth = 0;

    struct Nest {
        explicit Nest(int &depth) : m_depth(depth)
        {
            if (++m_depth > kMaxDepth)
                throw Unsupported("nested deeper than " + std::to_string(kMaxDepth));
        }
        ~Nest() { --m_depth; }
        int &m_depth;
    };

    void skipBlank()
    {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t'))
            ++m_pos;
    }

    bool accept(const char *token)
    {
        skipBlank();
        const std::size_t length = std::char_traits<char>::length(token);
        if (m_text.compare(m_pos, length, token) != 0)
            return false;
        m_pos += length;
        return true;
    }

    void expect(const char *token)
    {
        if (!accept(token))
            throw Unsupported(std::string("expected '") + token + "' at " + std::to_string(m_pos));
    }

    GiNaC::ex conditional()
    {
        Nest nest(m_depth);
        GiNaC::ex c = logicalOr();
        if (!accept("?"))
            return c;
        GiNaC::ex a = conditional();
        expect(":");
        GiNaC::ex b = conditional();
        return fl_if(c, a, b);
    }

    GiNaC::ex logicalOr()
    {
        GiNaC::ex e = logicalAnd();
        while (accept("||"))
            e = fl_or(e, logicalAnd());
        return e;
    }

    GiNaC::ex logicalAnd()
    {
        GiNaC::ex e = comparison();
        while (accept("&&"))
            e = fl_and(e, comparison());
        return e;
    }

    GiNaC::ex comparison()
    {
        GiNaC::ex e = sum();
        for (;;) {
            if (accept("<="))
                e = fl_le(e, sum());
            else if (accept(">="))
                e = fl_ge(e, sum());
            else if (accept("=="))
                e = fl_eq(e, sum());
            else if (accept("!="))
                e = fl_ne(e, sum());
            else if (accept("<"))
                e = fl_lt(e, sum());
            else if (accept(">"))
                e = fl_gt(e, sum());
            else
                return e;
        }
    }

    GiNaC::ex sum()
    {
        GiNaC::ex e = product();
        for (;;) {
            skipBlank();
            // '+' and '-' but not the start of '+=' or '-=' (refused before this reader runs).
            if (accept("+"))
                e = e + product();
            else if (accept("-"))
                e = e - product();
            else
                return e;
        }
    }

    GiNaC::ex product()
    {
        GiNaC::ex e = signedPower();
        for (;;) {
            if (accept("*"))
                e = e * signedPower();
            else if (accept("/"))
                e = e / signedPower();
            else
                return e;
        }
    }

    GiNaC::ex signedPower()
    {
        if (accept("-"))
            return -power();
        accept("+");
        return power();
    }

    GiNaC::ex power()
    {
        Nest nest(m_depth);
        GiNaC::ex base = primary();
        if (!accept("^"))
            return base;
        GiNaC::ex exponent = signedPower();
        // GiNaC raises numbers exactly: 2^2^2^2^2^2 would be an integer of 2^65536 bits. Past
        // double's range the field's value is infinite anyway; leave it to differences.
        if (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::is_a<GiNaC::numeric>(exponent)) {
            const GiNaC::numeric b = GiNaC::ex_to<GiNaC::numeric>(base), k = GiNaC::ex_to<GiNaC::numeric>(exponent);
            const double bits = std::abs(k.to_double()) * std::abs(std::log2(std::abs(b.to_double())));
            if (!b.is_zero() && !(bits < 2100))
                throw Unsupported("a number beyond double's range");
        } else if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
                   !(std::abs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_double()) * exponentBound(base) <= kMaxExponent)) {
            throw Unsupported("a power of degree beyond 4096");
        }
        return GiNaC::pow(base, exponent);
    }

    GiNaC::ex primary()
    {
        skipBlank();
        if (m_pos >= m_text.size())
            throw Unsupported("unexpected end");
        const char c = m_text[m_pos];
        if (c == '(') {
            ++m_pos;
            GiNaC::ex e = conditional();
            expect(")");
            return e;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
            return number();
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
            return nameOrCall();
        throw Unsupported(std::string("unexpected '") + c + "'");
    }

    /// digits [. digits] [e [±] digits], as an exact rational.
    GiNaC::ex number()
    {
        std::string digits;
        long scale = 0;
        while (m_pos < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[m_pos])))
            digits += m_text[m_pos++];
        if (m_pos < m_text.size() && m_text[m_pos] == '.') {
            ++m_pos;
            while (m_pos < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[m_pos]))) {
                digits += m_text[m_pos++];
                --scale;
            }
        }
        if (digits.empty())
            throw Unsupported("a lone '.'");
        if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
            std::size_t i = m_pos + 1;
            int sign = 1;
            if (i < m_text.size() && (m_text[i] == '+' || m_text[i] == '-'))
                sign = m_text[i++] == '-' ? -1 : 1;
            long exponent = 0;
            std::size_t first = i;
            while (i < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[i])) && i - first < 6)
                exponent = exponent * 10 + (m_text[i++] - '0');
            if (i == first)
                throw Unsupported("an exponent without digits");
            m_pos = i;
            scale += sign * exponent;
        }
        const std::size_t nonZero = digits.find_first_not_of('0');
        if (nonZero == std::string::npos)
            return 0;
        digits.erase(0, nonZero);
        // Past double's normal range the typed number is not the rational (it reads as 0, a
        // subnormal or infinity): leave such fields to differences.
        if (std::abs(scale + long(digits.size())) > 300)
            throw Unsupported("a number beyond double's range");
        GiNaC::numeric value(digits.c_str());
        const GiNaC::numeric ten(10);
        return scale >= 0 ? value * GiNaC::pow(ten, scale) : value / GiNaC::pow(ten, -scale);
    }

    std::vector<GiNaC::ex> arguments()
    {
        std::vector<GiNaC::ex> args;
        if (accept(")"))
            return args;
        do
            args.push_back(conditional());
        while (accept(","));
        expect(")");
        return args;
    }

    GiNaC::ex nameOrCall()
    {
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() &&
               (std::isalnum(static_cast<unsigned char>(m_text[m_pos])) || m_text[m_pos] == '_'))
            ++m_pos;
        const std::string name = m_text.substr(start, m_pos - start);
        if (!accept("(")) {
            const auto symbol = m_symbols.find(name);
            if (symbol == m_symbols.end())
                throw Unsupported("unknown name '" + name + "'");
            return symbol->second;
        }
        const std::vector<GiNaC::ex> args = arguments();
        return call(name, args);
    }

    static GiNaC::ex call(const std::string &name, const std::vector<GiNaC::ex> &a)
    {
        using Unary = GiNaC::ex (*)(const GiNaC::ex &);
        static const std::map<std::string, Unary> unary = {
            {"sin", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::sin(u); }},
            {"cos", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::cos(u); }},
            {"tan", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::tan(u); }},
            {"asin", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::asin(u); }},
            {"acos", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::acos(u); }},
            {"atan", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::atan(u); }},
            {"sinh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::sinh(u); }},
            {"cosh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::cosh(u); }},
            {"tanh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::tanh(u); }},
            {"asinh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::asinh(u); }},
            {"acosh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::acosh(u); }},
            {"atanh", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::atanh(u); }},
            {"exp", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::exp(u); }},
            {"sqrt", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::sqrt(u); }},
            {"ln", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::log(u); }},
            {"log", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::log(u); }}, // muparser's log is ln
            {"log2", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::log(u) / GiNaC::log(GiNaC::ex(2)); }},
            {"log10", [](const GiNaC::ex &u) -> GiNaC::ex { return GiNaC::log(u) / GiNaC::log(GiNaC::ex(10)); }},
            {"abs", [](const GiNaC::ex &u) -> GiNaC::ex { return fl_abs(u); }},
            {"sign", [](const GiNaC::ex &u) -> GiNaC::ex { return fl_sign(u); }},
            {"rint", [](const GiNaC::ex &u) -> GiNaC::ex { return fl_rint(u); }},
        };
        if (const auto f = unary.find(name); f != unary.end()) {
            if (a.size() != 1)
                throw Unsupported("'" + name + "' takes one argument");
            return f->second(a[0]);
        }
        if (name == "atan2") {
            if (a.size() != 2)
                throw Unsupported("'atan2' takes two arguments");
            return GiNaC::atan2(a[0], a[1]);
        }
        if (a.empty())
            throw Unsupported("'" + name + "' without arguments");
        if (name == "sum" || name == "avg") {
            GiNaC::ex total = 0;
            for (const GiNaC::ex &u : a)
                total += u;
            return name == "sum" ? total : total / GiNaC::numeric(long(a.size()));
        }
        if (name == "min" || name == "max") {
            GiNaC::ex folded = a[0];
            for (std::size_t i = 1; i < a.size(); ++i)
                folded = name == "min" ? fl_min(folded, a[i]) : fl_max(folded, a[i]);
            return folded;
        }
        throw Unsupported("function '" + name + "'");
    }
};

/// Prints a GiNaC expression back in muparser's grammar with the fewest parentheses the grammar
/// needs. Levels, loosest first: 0 conditional, 1 ||, 2 &&, 3 comparison, 4 sum, 5 product (and a
/// leading minus), 7 power, 8 primary (a name, a call, a non-negative integer, anything in parentheses).
class Printer {
public:
    explicit Printer(std::size_t budget) : m_budget(budget) {}

    std::string print(const GiNaC::ex &e) { return text(e, 0); }

private:
    std::size_t m_budget;

    struct Piece {
        std::string text;
        int level;
    };

    std::string text(const GiNaC::ex &e, int needed)
    {
        Piece p = piece(e);
        if (p.level < needed)
            p.text = "(" + p.text + ")";
        if (p.text.size() > m_budget)
            throw Unsupported("a derivative longer than " + std::to_string(m_budget) + " characters");
        return p.text;
    }

    static std::string decimal(double v)
    {
        if (!std::isfinite(v))
            throw Unsupported("a coefficient beyond double's range");
        char buffer[64];
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
        return std::string(buffer, end);
    }

    /// A number: an integer or a ratio of integers below 2⁵³ stays exact, anything else is printed
    /// as the nearest double (shortest text that reads back to it).
    static Piece number(const GiNaC::numeric &n)
    {
        if (!n.is_rational())
            throw Unsupported(n.is_real() ? "an irrational number" : "a complex number");
        const GiNaC::numeric limit(9007199254740992L); // 2⁵³
        const GiNaC::numeric p = n.numer(), q = n.denom();
        const bool small = GiNaC::abs(p) < limit && q < limit;
        std::string s;
        if (small && q == 1)
            s = std::to_string(p.to_long());
        else if (small)
            s = std::to_string(p.to_long()) + "/" + std::to_string(q.to_long());
        else
            s = decimal(n.to_double());
        const bool plainInteger = q == 1 && !n.is_negative() && s.find_first_of("e.") == std::string::npos;
        return {s, plainInteger ? 8 : 5};
    }

    /// Splits a term into sign and magnitude: -3*x is (true, 3*x).
    static bool isNegative(const GiNaC::ex &e)
    {
        if (GiNaC::is_a<GiNaC::numeric>(e))
            return GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
        if (GiNaC::is_a<GiNaC::mul>(e))
            for (std::size_t i = 0; i < e.nops(); ++i)
                if (GiNaC::is_a<GiNaC::numeric>(e.op(i)))
                    return GiNaC::ex_to<GiNaC::numeric>(e.op(i)).is_negative();
        return false;
    }

    Piece piece(const GiNaC::ex &e)
    {
        if (GiNaC::is_a<GiNaC::numeric>(e))
            return number(GiNaC::ex_to<GiNaC::numeric>(e));
        if (GiNaC::is_a<GiNaC::symbol>(e))
            return {GiNaC::ex_to<GiNaC::symbol>(e).get_name(), 8};
        if (GiNaC::is_a<GiNaC::add>(e))
            return sum(e);
        if (GiNaC::is_a<GiNaC::mul>(e))
            return product(e);
        if (GiNaC::is_a<GiNaC::power>(e))
            return power(e);
        if (GiNaC::is_a<GiNaC::function>(e))
            return call(GiNaC::ex_to<GiNaC::function>(e));
        throw Unsupported("a form the expression language cannot write");
    }

    /// A term of a sum: its sign and the text of its magnitude.
    struct Term {
        bool negative;
        std::string magnitude;
    };

    Term term(const GiNaC::ex &e)
    {
        const bool negative = isNegative(e);
        return {negative, text(negative ? -e : e, 5)};
    }

    Piece sum(const GiNaC::ex &e)
    {
        // GiNaC orders a sum's terms and a product's factors by hash values that follow addresses,
        // so they change from run to run, and a sum added in another order rounds to another
        // double. Ordered by their text, the same field always has the same Jacobian, and a run
        // the same steps. The constant goes last, or first when it is positive and the first term
        // is not (1 - 3*x^2 rather than -3*x^2 + 1).
        std::vector<Term> terms;
        GiNaC::ex constant = 0;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            if (GiNaC::is_a<GiNaC::numeric>(e.op(i)))
                constant = e.op(i);
            else
                terms.push_back(term(e.op(i)));
        }
        std::sort(terms.begin(), terms.end(), [](const Term &a, const Term &b) {
            return std::tie(a.magnitude, a.negative) < std::tie(b.magnitude, b.negative);
        });
        if (!constant.is_zero()) {
            if (!isNegative(constant) && !terms.empty() && terms.front().negative)
                terms.insert(terms.begin(), term(constant));
            else
                terms.push_back(term(constant));
        }
        std::string s;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            if (i == 0)
                s = terms[i].negative ? "-" + terms[i].magnitude : terms[i].magnitude;
            else
                s += (terms[i].negative ? " - " : " + ") + terms[i].magnitude;
        }
        return {s, 4};
    }

    Piece product(const GiNaC::ex &e)
    {
        GiNaC::numeric coefficient = 1;
        std::vector<GiNaC::ex> over, under;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const GiNaC::ex &f = e.op(i);
            if (GiNaC::is_a<GiNaC::numeric>(f)) {
                coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
            } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                       GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
                under.push_back(GiNaC::pow(f.op(0), -f.op(1)));
            } else {
                over.push_back(f);
            }
        }
        if (!coefficient.is_rational())
            throw Unsupported("a complex coefficient");
        const bool negative = coefficient.is_negative();
        const GiNaC::numeric magnitude = negative ? -coefficient : coefficient;
        const GiNaC::numeric p = magnitude.numer(), q = magnitude.denom();
        const GiNaC::numeric limit(9007199254740992L); // 2⁵³
        std::vector<std::string> top, bottom;
        if (p < limit && q < limit) {
            if (p != 1 || over.empty())
                top.push_back(number(p).text);
            if (q != 1)
                bottom.push_back(number(q).text);
        } else {
            top.push_back(number(magnitude).text);
        }
        // The factors in the order of their text, as a sum's terms (sum()).
        const auto factors = [this](const std::vector<GiNaC::ex> &list, std::vector<std::string> &out) {
            const std::size_t first = out.size();
            for (const GiNaC::ex &f : list)
                out.push_back(text(f, 7));
            std::sort(out.begin() + std::ptrdiff_t(first), out.end());
        };
        factors(over, top);
        factors(under, bottom);
        std::string s = join(top, "*");
        if (!bottom.empty())
            s += "/" + (bottom.size() == 1 ? bottom[0] : "(" + join(bottom, "*") + ")");
        if (negative)
            s = "-" + s;
        return {s, 5};
    }

    static std::string join(const std::vector<std::string> &parts, const char *separator)
    {
        std::string s;
        for (std::size_t i = 0; i < parts.size(); ++i)
            s += (i ? separator : "") + parts[i];
        return s;
    }

    Piece power(const GiNaC::ex &e)
    {
        const GiNaC::ex base = e.op(0), exponent = e.op(1);
        if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
            const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(exponent);
            if (k.is_negative())
                return {"1/" + text(GiNaC::pow(base, -exponent), 7), 5};
            if (k == GiNaC::numeric(1, 2))
                return {"sqrt(" + text(base, 1) + ")", 8};
        }
        return {text(base, 8) + "^" + text(exponent, 8), 7};
    }

    Piece call(const GiNaC::function &f)
    {
        const std::string name = f.get_name();
        static const std::map<std::string, std::string> plain = {
            {"sin", "sin"},   {"cos", "cos"},     {"tan", "tan"},     {"asin", "asin"},   {"acos", "acos"},
            {"atan", "atan"}, {"sinh", "sinh"},   {"cosh", "cosh"},   {"tanh", "tanh"},   {"asinh", "asinh"},
            {"acosh", "acosh"}, {"atanh", "atanh"}, {"exp", "exp"},   {"log", "ln"},      {"atan2", "atan2"},
            {"fl_abs", "abs"}, {"fl_sign", "sign"}, {"fl_rint", "rint"}, {"fl_min", "min"}, {"fl_max", "max"},
        };
        if (const auto p = plain.find(name); p != plain.end()) {
            std::string s = p->second + "(";
            for (std::size_t i = 0; i < f.nops(); ++i)
                s += (i ? ", " : "") + text(f.op(i), 1);
            return {s + ")", 8};
        }
        static const std::map<std::string, std::pair<std::string, int>> infix = {
            {"fl_lt", {" < ", 3}},  {"fl_le", {" <= ", 3}}, {"fl_gt", {" > ", 3}}, {"fl_ge", {" >= ", 3}},
            {"fl_eq", {" == ", 3}}, {"fl_ne", {" != ", 3}}, {"fl_and", {" && ", 2}}, {"fl_or", {" || ", 1}},
        };
        if (const auto op = infix.find(name); op != infix.end()) {
            const int level = op->second.second;
            return {text(f.op(0), level + 1) + op->second.first + text(f.op(1), level + 1), level};
        }
        if (name == "fl_if")
            return {text(f.op(0), 1) + " ? " + text(f.op(1), 1) + " : " + text(f.op(2), 1), 0};
        throw Unsupported("function '" + name + "' in a derivative");
    }
};

/// The symbols of the state variables, and of every other name the texts read (constants of the
/// differentiation: t, the parameters, _pi, _e; muparser has already refused unknown names).
struct Symbols {
    std::map<std::string, GiNaC::realsymbol> byName;
    std::vector<GiNaC::realsymbol> state;
};

Symbols collectSymbols(const std::vector<std::string> &rhs, const std::vector<std::string> &variables)
{
    Symbols symbols;
    for (const std::string &v : variables) {
        symbols.state.emplace_back(v);
        symbols.byName.emplace(v, symbols.state.back());
    }
    for (const std::string &text : rhs)
        for (std::size_t i = 0; i < text.size();) {
            const auto c = static_cast<unsigned char>(text[i]);
            if (std::isalpha(c) || c == '_') {
                std::size_t j = i;
                while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
                    ++j;
                const std::string name = text.substr(i, j - i);
                if (symbols.byName.count(name) == 0)
                    symbols.byName.emplace(name, GiNaC::realsymbol(name));
                i = j;
            } else if (std::isdigit(c) || c == '.') {
                // Skip a number with its exponent, so that 1e5 is not read as the name e5.
                while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'))
                    ++i;
                if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
                    ++i;
                    if (i < text.size() && (text[i] == '+' || text[i] == '-'))
                        ++i;
                    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
                        ++i;
                }
            } else {
                ++i;
            }
        }
    return symbols;
}

SymbolicJacobian differentiate(const std::vector<std::string> &rhs, const std::vector<std::string> &variables)
{
    const Symbols symbols = collectSymbols(rhs, variables);
    const std::map<std::string, GiNaC::realsymbol> &byName = symbols.byName;
    const std::vector<GiNaC::realsymbol> &state = symbols.state;
    const int n = int(variables.size());
    SymbolicJacobian result;
    result.n = n;
    Printer printer(kMaxDerivativeLength);
    std::size_t total = 0;
    for (const std::string &text : rhs) {
        const GiNaC::ex f = Reader(text, byName).read();
        result.field.push_back(printer.print(f));
        for (int j = 0; j < n; ++j) {
            std::string entry = printer.print(f.diff(state[std::size_t(j)]));
            total += entry.size();
            if (total > 64 * kMaxDerivativeLength)
                throw Unsupported("derivatives longer than " + std::to_string(64 * kMaxDerivativeLength) +
                                  " characters in all");
            result.entries.push_back(std::move(entry));
        }
    }
    return result;
}

/// GiNaC is not thread-safe (its reference counts are plain integers): every use goes through
/// this lock, and nothing of GiNaC outlives differentiateField.
std::mutex &symbolicLock()
{
    static std::mutex lock;
    return lock;
}

/// An upper bound of the number of terms e expands to (a sum adds, a product and an integer
/// power multiply), so that (a + b + c)^1000 is never expanded.
double expandedTerms(const GiNaC::ex &e)
{
    if (GiNaC::is_a<GiNaC::add>(e)) {
        double terms = 0;
        for (std::size_t i = 0; i < e.nops(); ++i)
            terms += expandedTerms(e.op(i));
        return terms;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        double terms = 1;
        for (std::size_t i = 0; i < e.nops(); ++i)
            terms *= expandedTerms(e.op(i));
        return terms;
    }
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
        GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer())
        return std::pow(expandedTerms(e.op(0)), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
    return 1;
}

/// Whether polynomial p (expanded) has only non-negative numeric coefficients and no symbol but
/// the state's.
bool nonNegativeCoefficients(const GiNaC::ex &p, const GiNaC::lst &state)
{
    if (!p.is_polynomial(state))
        return false;
    const auto termIsNonNegative = [&state](const GiNaC::ex &term) {
        GiNaC::ex rest = term;
        for (const GiNaC::ex &v : state)
            rest = rest.subs(v == 1);
        return GiNaC::is_a<GiNaC::numeric>(rest) && GiNaC::ex_to<GiNaC::numeric>(rest).is_real() &&
               !GiNaC::ex_to<GiNaC::numeric>(rest).is_negative();
    };
    if (!GiNaC::is_a<GiNaC::add>(p))
        return termIsNonNegative(p);
    for (std::size_t i = 0; i < p.nops(); ++i)
        if (!termIsNonNegative(p.op(i)))
            return false;
    return true;
}

/// The last results of a symbolic computation, by the text of its inputs: a parameter sweep, a
/// clone per run and the checks of a scene panel build the same field again and again.
template <class Value>
class RecentResults {
public:
    const Value *find(const std::string &key)
    {
        for (auto it = m_entries.begin(); it != m_entries.end(); ++it)
            if (it->first == key) {
                m_entries.splice(m_entries.begin(), m_entries, it);
                return &m_entries.front().second;
            }
        return nullptr;
    }

    void insert(const std::string &key, const Value &value)
    {
        m_entries.emplace_front(key, value);
        if (m_entries.size() > 32)
            m_entries.pop_back();
    }

private:
    std::list<std::pair<std::string, Value>> m_entries;
};

std::string cacheKey(const std::vector<std::string> &rhs, const std::vector<std::string> &variables)
{
    std::string key;
    for (const std::string &v : variables)
        key += v + ',';
    for (const std::string &r : rhs)
        key += '\n' + r;
    return key;
}

bool provesNonNegativeOrthant(const std::vector<std::string> &rhs, const std::vector<std::string> &variables,
                              const std::map<std::string, double> &constants)
{
    try {
        const Symbols symbols = collectSymbols(rhs, variables);
        GiNaC::lst values, state;
        for (const GiNaC::realsymbol &v : symbols.state)
            state.append(v);
        const std::map<std::string, double> builtins = {{"_pi", 3.141592653589793}, {"_e", 2.718281828459045}};
        for (const auto &[name, symbol] : symbols.byName) {
            if (const auto c = constants.find(name); c != constants.end())
                values.append(symbol == GiNaC::numeric(c->second));
            else if (const auto b = builtins.find(name); b != builtins.end())
                values.append(symbol == GiNaC::numeric(b->second));
        }
        for (std::size_t i = 0; i < rhs.size(); ++i) {
            const GiNaC::ex f = Reader(rhs[i], symbols.byName).read().subs(values);
            // Only a polynomial in the state can pass, and substituting 0 in anything else (1/x)
            // may throw.
            if (!f.is_polynomial(state))
                return false;
            const GiNaC::ex face = f.subs(symbols.state[i] == 0);
            if (expandedTerms(face) > 1e4 || !nonNegativeCoefficients(face.expand(), state))
                return false;
        }
        return true;
    } catch (const std::exception &) {
        return false; // not shown (Unsupported, or GiNaC refusing a value)
    }
}

} // namespace

SymbolicJacobianResult differentiateField(const std::vector<std::string> &rhs, const std::vector<std::string> &variables)
{
    const std::string key = cacheKey(rhs, variables);
    static RecentResults<SymbolicJacobianResult> cache;
    const std::lock_guard<std::mutex> guard(symbolicLock());
    if (const SymbolicJacobianResult *known = cache.find(key))
        return *known;
    SymbolicJacobianResult result;
    try {
        result.jacobian = std::make_shared<const SymbolicJacobian>(differentiate(rhs, variables));
    } catch (const Unsupported &e) {
        result.problem = e.what();
    } catch (const std::exception &e) {
        // GiNaC refuses what has no value (log(0), 1/0 written out): the field's evaluator says NaN
        // or infinity there, and differences are the honest fallback.
        result.problem = std::string("the symbolic form was refused: ") + e.what();
    }
    cache.insert(key, result);
    return result;
}


bool keepsNonNegativeOrthant(const std::vector<std::string> &rhs, const std::vector<std::string> &variables,
                             const std::map<std::string, double> &constants)
{
    if (rhs.size() != variables.size())
        return false;
    std::string key = cacheKey(rhs, variables);
    for (const auto &[name, value] : constants) {
        char number[32];
        std::snprintf(number, sizeof number, "%a", value); // exact: the sign test depends on the value
        key += '\n' + name + '=' + number;
    }
    static RecentResults<bool> cache;
    const std::lock_guard<std::mutex> guard(symbolicLock());
    if (const bool *known = cache.find(key))
        return *known;
    const bool keeps = provesNonNegativeOrthant(rhs, variables, constants);
    cache.insert(key, keeps);
    return keeps;
}

SecondOrderCheck checkSecondOrder(const std::vector<std::string> &rhs, const std::vector<std::string> &variables)
{
    SecondOrderCheck check;
    const std::size_t n = variables.size();
    if (n == 0 || n % 2 != 0 || rhs.size() != n) {
        check.problem = "a second-order field has an even number of variables, the positions then their velocities (it has " +
                        std::to_string(n) + ")";
        return check;
    }
    const std::size_t m = n / 2;
    auto trimmed = [](const std::string &text) {
        const auto first = text.find_first_not_of(" \t");
        const auto last = text.find_last_not_of(" \t");
        return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
    };
    for (std::size_t i = 0; i < m; ++i)
        if (trimmed(rhs[i]) != variables[m + i]) {
            check.component = int(i);
            check.problem = "a second-order field's " + variables[i] + "' must be its velocity '" + variables[m + i] +
                            "' (positions first, then velocities), not '" + rhs[i] + "'";
            return check;
        }
    bool velocityDependent = true;
    const SymbolicJacobianResult derivatives = differentiateField(rhs, variables);
    if (derivatives.jacobian) {
        velocityDependent = false;
        for (std::size_t i = m; i < n; ++i)
            for (std::size_t j = m; j < n; ++j)
                velocityDependent = velocityDependent || derivatives.jacobian->entries[i * n + j] != "0";
    }
    check.structure = SecondOrderStructure{int(m), velocityDependent};
    return check;
}

} // namespace fieldlab
