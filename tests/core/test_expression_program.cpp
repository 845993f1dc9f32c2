// FieldLab's own evaluator of typed fields (core/fields/src/expression_program.h) against muparser:
// every expression, hand-written or generated, evaluated by a muparser parser of its own and
// through ExpressionSystem at many points, must give the same double bit for bit (or NaN for both).
// f, the symbolic Jacobian's entries and the exact solution are compared.

#include "support.h"

#include "expression_program.h"

#include <muParser.h>

#include <QTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Where the two evaluators are compared: ordinary values, signed zeros, the edges of the domains
/// of sqrt, log and the inverse functions, huge and tiny values, infinities and NaN.
const std::vector<double> &specialPoints()
{
    static const std::vector<double> points{0.0,  -0.0, 1.0,    -1.0,   0.5,   -0.5,  2.5,  -2.5,   3.0,  1e-300,
                                            -1e-300, 1e300, -1e300, 700.0, -745.0, kInf, -kInf, kNaN, 0.999, 1.001};
    return points;
}

bool same(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

QString describe(double v) { return QString::number(v, 'g', 17); }

/// The same names as the system under test: variables x, y, z, time t, parameters a and b.
const std::map<std::string, double> kParameters{{"a", 2.5}, {"b", -0.75}};

/// An expression evaluated by a muparser parser of its own, as ExpressionSystem binds it.
class DirectParser {
public:
    explicit DirectParser(const std::string &text)
    {
        m_parser.DefineVar("x", &m_x);
        m_parser.DefineVar("y", &m_y);
        m_parser.DefineVar("z", &m_z);
        m_parser.DefineVar("t", &m_t);
        for (const auto &[name, value] : kParameters)
            m_parser.DefineConst(name, value);
        m_parser.SetExpr(text);
    }

    double operator()(double t, const Vector &state)
    {
        m_x = state[0];
        m_y = state[1];
        m_z = state[2];
        m_t = t;
        return m_parser.Eval();
    }

    const mu::Parser &parser() const { return m_parser; }

private:
    mu::Parser m_parser;
    double m_x = 0, m_y = 0, m_z = 0, m_t = 0;
};

ExpressionDef fieldOf(const std::vector<std::string> &rhs)
{
    ExpressionDef def;
    def.variables = {"x", "y", "z"};
    def.rhs = rhs;
    def.parameters = kParameters;
    return def;
}

/// The states of one comparison: every pair of special values in x, y with z and t cycling, plus
/// uniformly random ones.
std::vector<std::pair<double, Vector>> states(std::uint64_t seed, int randomCount)
{
    std::vector<std::pair<double, Vector>> list;
    const std::vector<double> &p = specialPoints();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); j += 3) {
            Vector x(3);
            x << p[i], p[j], p[(i + j) % p.size()];
            list.emplace_back(p[(3 * i + j) % p.size()], x);
        }
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> value(-3, 3);
    for (int k = 0; k < randomCount; ++k) {
        Vector x(3);
        x << value(random), value(random), value(random);
        list.emplace_back(value(random), x);
    }
    return list;
}

/// Compares f (every component) and the symbolic Jacobian's entries of system with muparser
/// parsers of their own at the states; the first difference fails the test with its values.
void compareWithMuparser(const ExpressionSystem &system, const std::vector<std::string> &rhs,
                         const std::vector<std::pair<double, Vector>> &points)
{
    QVERIFY2(system.evaluatedByProgram(), "the field is not evaluated by FieldLab's program");
    // Parsers read their own members through DefineVar: they stay where they are built.
    std::vector<std::unique_ptr<DirectParser>> direct, entries;
    for (const std::string &text : rhs)
        direct.push_back(std::make_unique<DirectParser>(text));
    const SymbolicJacobian *symbolic = system.symbolicJacobian();
    if (symbolic != nullptr)
        for (const std::string &entry : symbolic->entries)
            entries.push_back(entry == "0" ? nullptr : std::make_unique<DirectParser>(entry));
    const int n = system.dimension();
    Vector f(n);
    Matrix J(n, n);
    for (const auto &[t, x] : points) {
        system.evaluate(t, x, f);
        for (int i = 0; i < n; ++i) {
            const double expected = (*direct[std::size_t(i)])(t, x);
            if (!same(f[i], expected))
                QFAIL(qPrintable(QString("f%1 = %2 at t = %3, x = (%4, %5, %6): %7, muparser %8")
                                     .arg(i + 1)
                                     .arg(QString::fromStdString(rhs[std::size_t(i)]), describe(t), describe(x[0]),
                                          describe(x[1]), describe(x[2]), describe(f[i]), describe(expected))));
        }
        if (symbolic == nullptr)
            continue;
        system.jacobian(t, x, J);
        for (int k = 0; k < n * n; ++k) {
            const auto &entry = entries[std::size_t(k)];
            const double expected = entry ? (*entry)(t, x) : 0.0;
            if (!same(J(k / n, k % n), expected))
                QFAIL(qPrintable(QString("J entry %1 = %2 at t = %3, x = (%4, %5, %6): %7, muparser %8")
                                     .arg(k)
                                     .arg(QString::fromStdString(symbolic->entries[std::size_t(k)]), describe(t),
                                          describe(x[0]), describe(x[1]), describe(x[2]), describe(J(k / n, k % n)),
                                          describe(expected))));
        }
    }
}

/// A random expression in the language: variables, parameters, constants, numbers at the edges
/// of the domains, every operator (with and without parentheses, so that precedence matters),
/// the conditional, and every function muparser defines with its arities.
class ExpressionGenerator {
public:
    /// With repeats, a quarter of the subexpressions are one generated before in the same field,
    /// so that the program's shared values are compared too.
    explicit ExpressionGenerator(std::uint64_t seed, bool repeats = false) : m_random(seed), m_repeats(repeats)
    {
        const mu::Parser parser;
        for (const auto &[name, callback] : parser.GetFunDef())
            m_functions.emplace_back(name, callback.GetArgc());
    }

    /// Starts a field: whether ?: may be generated in it (a field with one computes every value as
    /// often as written), and with repeats, its own list of subexpressions to repeat.
    void startField(bool conditionals)
    {
        m_conditionals = conditionals;
        m_written.clear();
    }

    std::string expression(int depth)
    {
        if (depth == 0 || pick(5) == 0)
            return leaf();
        if (m_repeats && !m_written.empty() && pick(4) == 0)
            return "(" + m_written[std::size_t(pick(int(m_written.size())))] + ")";
        std::string e;
        switch (pick(6)) {
        case 0: e = unary(depth); break;
        case 1: e = call(depth); break;
        case 2:
            if (m_conditionals) {
                e = "(" + expression(depth - 1) + " ? " + expression(depth - 1) + " : " + expression(depth - 1) + ")";
                break;
            }
            [[fallthrough]];
        default: e = binary(depth); break;
        }
        if (m_repeats) {
            if (m_written.size() == 24)
                m_written.erase(m_written.begin());
            m_written.push_back(e);
        }
        return e;
    }

private:
    std::mt19937_64 m_random;
    bool m_repeats = false;
    bool m_conditionals = true;
    std::vector<std::string> m_written; ///< the last subexpressions generated, for repeats
    std::vector<std::pair<std::string, int>> m_functions;

    int pick(int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(m_random)); }

    std::string leaf()
    {
        static const char *const leaves[] = {"x", "y", "z", "t", "a", "b", "_pi", "_e", "0", "1", "2", "3",
                                             "0.5", "1e300", "1e-300", "700", "10", "0.25", "1.5e3", "4"};
        return leaves[pick(int(std::size(leaves)))];
    }

    std::string unary(int depth)
    {
        const std::string operand = pick(2) ? expression(depth - 1) : leaf();
        return (pick(3) ? "-" : "+") + std::string(pick(2) ? "(" + operand + ")" : operand);
    }

    std::string binary(int depth)
    {
        static const char *const operators[] = {"+", "-", "*", "/", "^", "^", "<", ">", "<=", ">=", "==", "!=",
                                                "&&", "||", "+", "*", "-", "/"};
        const std::string op = operators[pick(int(std::size(operators)))];
        const auto side = [&] {
            std::string e = expression(depth - 1);
            return pick(2) ? "(" + e + ")" : e;
        };
        const std::string left = side();
        return left + " " + op + " " + side();
    }

    std::string call(int depth)
    {
        const auto &[name, argc] = m_functions[std::size_t(pick(int(m_functions.size())))];
        const int count = argc >= 0 ? argc : 1 + pick(4); // sum, avg, min, max: one to four arguments
        std::string text = name + "(";
        for (int k = 0; k < count; ++k)
            text += (k ? ", " : "") + expression(depth - 1);
        return text + ")";
    }
};

} // namespace

class TestExpressionProgram : public QObject {
    Q_OBJECT

private slots:
    /// Each operator, precedence and associativity case, the conditional, every constant, the
    /// functions of several arguments, the domain edges: f and its symbolic Jacobian match muparser.
    void handWritten_data()
    {
        QTest::addColumn<QString>("expression");
        const char *const rows[] = {
            "x + y*z", "x - y - z", "x/y/z", "x*y/z", "x - y + z", "2^3^2", "x^y^z", "-x^2", "-2^2", "2^-3^2",
            "-x^-y", "x^0.5", "(-x)^0.5", "x^2", "x^3", "x^4", "x^5", "x^-1", "x^0", "0^0", "x^1e300",
            "10^400", "(y/2)^9^9", "-x", "+x", "-(-x)", "- x * y", "3*x + 2", "x*3 - 2", "2 - x", "x/4",
            "a*x + b", "x*a^2", "-a*y", "a*x*b", "(x + a)*(y - b)", "x < y", "x <= y", "x > y", "x >= y",
            "x == y", "x != y", "x && y", "x || y", "x < y && y < z || z == 0", "x + y < z*2",
            "x > 0 ? y : z", "x > 0 ? y > 0 ? 1 : 2 : 3", "x > 0 ? 1 : y > 0 ? 2 : 3", "(x > 0 ? y : z) + 1",
            "x ? 1 : 0", "1 ? x : y", "0 ? x : y", "x > 0 ? sin(y) : cos(z) + y^2", "sin(x)", "cos(x)",
            "tan(x)", "asin(x)", "acos(x)", "atan(x)", "sinh(x)", "cosh(x)", "tanh(x)", "asinh(x)",
            "acosh(x)", "atanh(x)", "log2(x)", "log10(x)", "log(x)", "ln(x)", "exp(x)", "sqrt(x)",
            "sign(x)", "rint(x)", "abs(x)", "sum(x, y, z)", "sum(x)", "avg(x, y, z, 1)", "min(x, y)",
            "max(x, y, z, 2, -1)", "min(x)", "max(x, -x)", "sum(x, y) * min(y, z, 1)", "_pi*x", "_e^x",
            "sqrt(-1)", "log(0)", "0/0", "1/0", "-1/0", "exp(1000)", "1e308*10", "t*x", "sin(t) + t^2",
            "x*(x > 0)", "abs(x) + abs(y - 1)", "((1 - x^2)*y - x)/a", "-a*x + b*y*z", "a*x - b*y*z - a*y^2",
        };
        for (const char *row : rows)
            QTest::newRow(row) << QString(row);
    }

    void handWritten()
    {
        QFETCH(QString, expression);
        const std::string text = expression.toStdString();
        std::optional<ExpressionSystem> system;
        try {
            system.emplace(fieldOf({text, "y*x", "z - t"}));
        } catch (const ExpressionError &e) {
            QFAIL(e.what()); // every row is an expression FieldLab accepts
        }
        compareWithMuparser(*system, system->definition().rhs, states(17, 40));
    }

    /// Every function muparser defines, at every arity it takes (a function FieldLab's program
    /// would not know would fail the evaluatedByProgram() check).
    void everyFunction()
    {
        const mu::Parser parser;
        int functions = 0;
        for (const auto &[name, callback] : parser.GetFunDef()) {
            const int argc = callback.GetArgc();
            std::vector<int> arities = argc >= 0 ? std::vector<int>{argc} : std::vector<int>{1, 2, 3, 7};
            for (int count : arities) {
                std::string text = name + "(";
                static const char *const arguments[] = {"x", "y", "z", "t", "a", "x*y", "-z"};
                for (int k = 0; k < count; ++k)
                    text += (k ? ", " : "") + std::string(arguments[k % 7]);
                text += ")";
                const ExpressionSystem system(fieldOf({text, "x", "y"}));
                compareWithMuparser(system, system.definition().rhs, states(5, 20));
                if (QTest::currentTestFailed())
                    QFAIL(qPrintable(QString::fromStdString(text)));
            }
            ++functions;
        }
        // sin … abs, sum, avg, min, max: muparser 2.3.3 defines 26. Another count means another
        // muparser, whose functions the translator must be checked against.
        QCOMPARE(functions, 26);
    }

    /// The exact solution is evaluated by the program too, with t, t0 and x0, y0, z0.
    void exactSolution()
    {
        ExpressionDef def = fieldOf({"-a*y", "a*x", "0"});
        def.exact = {"x0*cos(a*(t - t0)) - y0*sin(a*(t - t0))", "x0*sin(a*(t - t0)) + y0*cos(a*(t - t0))",
                     "z0 > 0 ? z0 : -z0^2"};
        const ExpressionSystem system(def);
        QVERIFY(system.evaluatedByProgram());
        mu::Parser parsers[3];
        double t = 0, t0 = 0, x0 = 0, y0 = 0, z0 = 0;
        for (int i = 0; i < 3; ++i) {
            parsers[i].DefineVar("t", &t);
            parsers[i].DefineVar("t0", &t0);
            parsers[i].DefineVar("x0", &x0);
            parsers[i].DefineVar("y0", &y0);
            parsers[i].DefineVar("z0", &z0);
            for (const auto &[name, value] : kParameters)
                parsers[i].DefineConst(name, value);
            parsers[i].SetExpr(def.exact[std::size_t(i)]);
        }
        Vector out(3);
        for (const auto &[time, x] : states(3, 30)) {
            t = time;
            t0 = x[2] * 0.5;
            x0 = x[0];
            y0 = x[1];
            z0 = x[2];
            system.exactSolution(t0, x, t, out);
            for (int i = 0; i < 3; ++i)
                QVERIFY2(same(out[i], parsers[i].Eval()), qPrintable(QString("component %1 at t = %2").arg(i).arg(t)));
        }
    }

    /// A field longer than one muparser parser takes is split over several programs, in order.
    void longFieldOverSeveralPrograms()
    {
        std::vector<std::string> rhs(3);
        for (int i = 0; i < 3; ++i) {
            std::string text = std::to_string(i + 1);
            while (text.size() < kMaxExpressionLength - 40) // three components of ~4 kB: one parser
                text += " + x*" + std::to_string(i + 1) + " - y/3";
            rhs[std::size_t(i)] = text;
        }
        ExpressionDef def = fieldOf(rhs);
        def.variables = {"x", "y", "z", "u", "v", "w"};
        def.rhs = {rhs[0], rhs[1], rhs[2], rhs[2] + " + z", rhs[1] + " - z", rhs[0] + " * u"};
        const ExpressionSystem system(def);
        QVERIFY(system.evaluatedByProgram());
        Vector x(6), f(6), reference(6);
        x << 0.3, -1.7, 2.9, 0.1, 0.2, -0.4;
        system.evaluate(0.5, x, f);
        system.evaluateByParser(0.5, x, reference);
        for (int i = 0; i < 6; ++i)
            QVERIFY2(same(f[i], reference[i]), qPrintable(QString("component %1: %2 vs %3").arg(i).arg(f[i]).arg(reference[i])));
        QVERIFY(std::abs(f[0] - reference[0]) == 0 && f[0] != 0); // a value, not an untouched zero
    }

    /// A few thousand generated expressions (seeded: the same ones on every run), three per field.
    void generated_data()
    {
        QTest::addColumn<quint64>("seed");
        for (quint64 seed = 1; seed <= 10; ++seed)
            QTest::newRow(qPrintable(QString("seed %1").arg(seed))) << seed;
    }

    void generated()
    {
        QFETCH(quint64, seed);
        compareGenerated(seed, false);
    }

    /// The same with repeated subexpressions, within a component and across the three, which a
    /// program without ?: computes once.
    void generatedWithRepeats_data() { generated_data(); }

    void generatedWithRepeats()
    {
        QFETCH(quint64, seed);
        compareGenerated(seed, true);
    }

    /// A function the caller defines is called as often as written, though muparser lets it be
    /// optimised (DefineFun's default): it may count, as this one does. muparser's own sin is
    /// computed once.
    void callersFunctionsAreCalledAsWritten()
    {
        static int calls = 0;
        mu::Parser parser;
        double x = 0.5;
        parser.DefineVar("x", &x);
        parser.DefineFun("counted", +[](double v) { return v + ++calls; });
        parser.SetExpr("counted(x) + counted(x), sin(x)*sin(x)");
        int results = 0;
        parser.Eval(results); // muparser builds its bytecode on the first evaluation
        QCOMPARE(results, 2);
        const auto program = ExpressionProgram::translate(parser, 2);
        QVERIFY(program != nullptr);
        QCOMPARE(program->operations(), 5); // counted, counted, +, sin, × (the second sin shared)
        calls = 0;
        double out[2];
        program->evaluate(out);
        QCOMPARE(calls, 2);
        calls = 0;
        const double *expected = parser.Eval(results);
        QCOMPARE(calls, 2);
        QVERIFY2(same(out[0], expected[0]) && same(out[1], expected[1]),
                 qPrintable(QString("%1, %2 against muparser's %3, %4").arg(out[0]).arg(out[1]).arg(expected[0]).arg(expected[1])));
        QCOMPARE(out[0], 0.5 + 1 + 0.5 + 2);
    }

    /// A repeated subexpression S costs its operations once in a program without ?:. Each row's
    /// field writes S where its reference writes the variable z, so the field's operations are
    /// the reference's plus S's own (counted in {S, x, y}); and f still equals muparser's bit for
    /// bit. With ?: nothing is shared, so there S counts as often as it is written.
    void repeatedSubexpressionsComputedOnce_data()
    {
        QTest::addColumn<QStringList>("field");
        QTest::addColumn<QStringList>("reference");
        QTest::addColumn<int>("timesS");
        const QString S = "((x + a)^2 + y^2)^1.5";
        const auto row = [&S](const char *name, QStringList field, QStringList reference, int times) {
            for (QString &text : field)
                text.replace("S", S);
            QTest::newRow(name) << field << reference << times;
        };
        row("the same component twice", {"S", "S", "x"}, {"z", "z", "x"}, 1);
        row("twice in one component", {"sin(x)*S - S", "y", "x"}, {"sin(x)*z - z", "y", "x"}, 1);
        row("in every component", {"x/S", "y/S", "cos(t)*S"}, {"x/z", "y/z", "cos(t)*z"}, 1);
        row("a component read by another", {"S", "S/x", "y"}, {"z", "z/x", "y"}, 1);
        row("with ?: computed as written", {"x > 0 ? S : -S", "S", "x"}, {"x > 0 ? z : -z", "z", "x"}, 3);
        row("a function's value", {"sin(S)*cos(S)", "sin(S)", "min(S, x, y, S)"},
            {"sin(z)*cos(z)", "sin(z)", "min(z, x, y, z)"}, 1);
    }

    void repeatedSubexpressionsComputedOnce()
    {
        QFETCH(QStringList, field);
        QFETCH(QStringList, reference);
        QFETCH(int, timesS);
        const auto texts = [](const QStringList &list) {
            std::vector<std::string> out;
            for (const QString &text : list)
                out.push_back(text.toStdString());
            return out;
        };
        const ExpressionSystem system(fieldOf(texts(field)));
        const ExpressionSystem withoutS(fieldOf(texts(reference)));
        const ExpressionSystem alone(fieldOf({"((x + a)^2 + y^2)^1.5", "x", "y"}));
        QVERIFY(alone.fieldOperations() >= 4);
        QCOMPARE(system.fieldOperations(), withoutS.fieldOperations() + timesS * alone.fieldOperations());
        compareWithMuparser(system, system.definition().rhs, states(23, 40));
    }

private:
    /// The operations the program of f computes once, translated from a parser bound as
    /// ExpressionSystem binds f.
    static int sharedOperations(const std::vector<std::string> &rhs)
    {
        const DirectParser direct(rhs[0] + "," + rhs[1] + "," + rhs[2]);
        int results = 0;
        direct.parser().Eval(results); // muparser builds its bytecode on the first evaluation
        const auto program = ExpressionProgram::translate(direct.parser(), results);
        return program ? program->sharedOperations() : -1;
    }

    /// A hundred generated fields of three components, each compared with muparser.
    void compareGenerated(quint64 seed, bool repeats)
    {
        ExpressionGenerator generator(seed, repeats);
        int accepted = 0, fields = 0, straight = 0, shared = 0;
        const auto points = states(seed, 12);
        for (int k = 0; k < 100; ++k) {
            // With repeats every other field has no ?:, so that its repeated values are shared.
            generator.startField(!repeats || k % 2 == 0);
            std::vector<std::string> rhs{generator.expression(4), generator.expression(3), generator.expression(5)};
            ++fields;
            std::optional<ExpressionSystem> system;
            try {
                system.emplace(fieldOf(rhs));
            } catch (const ExpressionError &) {
                continue; // e.g. "x - -y": muparser allows one sign in a row only
            }
            ++accepted;
            compareWithMuparser(*system, rhs, points);
            if (QTest::currentTestFailed())
                return;
            if (repeats && k % 2 == 1) {
                ++straight;
                shared += sharedOperations(rhs) > 0 ? 1 : 0;
            }
        }
        // Most generated fields are valid, so that the comparison covers thousands of expressions.
        QVERIFY2(accepted * 10 >= fields * 6, qPrintable(QString("%1 of %2 accepted").arg(accepted).arg(fields)));
        // And with repeats, many fields without ?: have a value computed once: a third to half of
        // them (the others repeat nothing, or only what muparser folds into a constant).
        if (repeats)
            qInfo("%d of %d fields without ?: compute a value once", shared, straight);
        QVERIFY2(!repeats || shared * 4 >= straight, qPrintable(QString("%1 of %2 fields without ?: share").arg(shared).arg(straight)));
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestExpressionProgram)
#include "test_expression_program.moc"
