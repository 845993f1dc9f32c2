// Renaming a typed field's variable (issue 15, "variables cannot be renamed"): names are replaced
// as whole tokens, never inside a longer name or a number's exponent; the renamed field computes
// exactly the numbers of the original, f and its closed form alike; and a new name that muparser
// would read as something else (t, a constant, a function, a taken name) is refused with why.

#include "fieldlab/expression_names.h"
#include "fieldlab/expression_system.h"

#include <QRandomGenerator>
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab {

namespace {

/// A damped oscillator in x, v with its closed form (underdamped, c² < 4k) and a ring of names
/// that begin with or contain the variables' (xx, vx, x_1, exp) to be left alone.
ExpressionDef dampedOscillator()
{
    ExpressionDef def;
    def.variables = {"x", "v"};
    def.rhs = {"v + 0*(xx + x_1 + vx)", "-k*x - c*v + 0*exp(x)*2e-3"};
    def.parameters = {{"k", 4}, {"c", 0.5}, {"xx", 1}, {"x_1", 2}, {"vx", 3}};
    def.ranges = {{"k", {0, 10}}};
    // ω = √(k − c²/4); x(t) = e^{−cτ/2}(x0 cos ωτ + (v0 + c x0/2)/ω sin ωτ), τ = t − t0, and v = x'.
    const std::string w = "sqrt(k - c^2/4)", tau = "(t-t0)";
    const std::string a = "(v0 + c*x0/2)/" + w;
    def.exact = {"exp(-c*" + tau + "/2)*(x0*cos(" + w + "*" + tau + ") + " + a + "*sin(" + w + "*" + tau + "))",
                 "exp(-c*" + tau + "/2)*((" + a + "*" + w + " - c*x0/2)*cos(" + w + "*" + tau + ") - (x0*" + w +
                     " + c*" + a + "/2)*sin(" + w + "*" + tau + "))"};
    return def;
}

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

} // namespace

class TestExpressionNames : public QObject {
    Q_OBJECT

private slots:
    void renamesWholeTokensOnly_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("expected");
        QTest::newRow("the issue's example") << "exp(x)+xx" << "x" << "q" << "exp(q)+xx";
        QTest::newRow("longer names kept") << "x*x - x_1 + _x + x2 + ax" << "x" << "u" << "u*u - x_1 + _x + x2 + ax";
        QTest::newRow("an exponent is no name") << "2e3*e + 1e-3 - e + 1.5E+2" << "e" << "k" << "2e3*k + 1e-3 - k + 1.5E+2";
        QTest::newRow("a number from its point") << ".5e2*e" << "e" << "k" << ".5e2*k";
        QTest::newRow("e as a name beside numbers") << "2*e^e" << "e" << "k" << "2*k^k";
        QTest::newRow("case matters") << "E*e" << "E" << "k" << "k*e";
        QTest::newRow("spaces kept") << "  x  +\tx " << "x" << "p" << "  p  +\tp ";
        QTest::newRow("inside calls and ternaries") << "x<0?max(x,y):-sin(x)^2" << "x" << "s" << "s<0?max(s,y):-sin(s)^2";
        QTest::newRow("digits inside a name") << "x1*x12 + 3x1" << "x1" << "p" << "p*x12 + 3p";
        QTest::newRow("empty") << "" << "x" << "q" << "";
        QTest::newRow("nothing to rename") << "y + 1" << "x" << "q" << "y + 1";
    }

    void renamesWholeTokensOnly()
    {
        QFETCH(QString, text);
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, expected);
        const std::string out = renameTokens(text.toStdString(), {{from.toStdString(), to.toStdString()}});
        QCOMPARE(QString::fromStdString(out), expected);
    }

    /// One pass: x → y and y → x swap, rather than both ending as x.
    void renamesInOnePass()
    {
        QCOMPARE(renameTokens("x - 2*y", {{"x", "y"}, {"y", "x"}}), std::string("y - 2*x"));
    }

    void renamedFieldComputesTheSameNumbers_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::newRow("x to position") << "x" << "position";
        QTest::newRow("v to x2 (x is taken, x2 not)") << "v" << "x2";
        QTest::newRow("x to _y") << "x" << "_y";
    }

    /// f and the closed form of the renamed field equal the original's bit for bit at random
    /// states and times: the same texts up to the names, so the same operations.
    void renamedFieldComputesTheSameNumbers()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        const ExpressionDef def = dampedOscillator();
        const ExpressionDef renamed = renameVariable(def, from.toStdString(), to.toStdString());
        const std::size_t k = from == QStringLiteral("x") ? 0 : 1;
        QCOMPARE(renamed.variables[k], to.toStdString());
        QCOMPARE(renamed.variables[1 - k], def.variables[1 - k]);
        QVERIFY(renamed.parameters == def.parameters);
        QVERIFY(renamed.ranges == def.ranges);
        // No use of the old name is left, nor of its initial value in the closed form.
        const std::map<std::string, std::string> old{{from.toStdString(), "@"}, {from.toStdString() + "0", "@"}};
        for (const std::vector<std::string> *texts : {&renamed.rhs, &renamed.exact})
            for (const std::string &text : *texts)
                QVERIFY2(renameTokens(text, old) == text, text.c_str());
        const ExpressionSystem a(def), b(renamed);
        QCOMPARE(b.variableNames(), renamed.variables);
        QRandomGenerator random(15);
        const auto uniform = [&random](double a, double b) { return a + (b - a) * random.generateDouble(); };
        Vector x(2), fa(2), fb(2), ea(2), eb(2);
        for (int trial = 0; trial < 200; ++trial) {
            x[0] = uniform(-4, 4);
            x[1] = uniform(-4, 4);
            const double t = uniform(0, 10), t0 = uniform(-1, 1);
            a.evaluate(t, x, fa);
            b.evaluate(t, x, fb);
            a.exactSolution(t0, x, t, ea);
            b.exactSolution(t0, x, t, eb);
            for (int i = 0; i < 2; ++i) {
                QCOMPARE(bits(fb[i]), bits(fa[i]));
                QCOMPARE(bits(eb[i]), bits(ea[i]));
            }
        }
        // The closed form is the solution: at t0 it is the seed, whatever the names.
        x << 0.7, -0.3;
        b.exactSolution(1.5, x, 1.5, eb);
        QVERIFY(std::abs(eb[0] - 0.7) <= 1e-15 && std::abs(eb[1] + 0.3) <= 1e-15);
    }

    void newNamesAreRefusedWithTheReason_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<bool>("withExact");
        QTest::addColumn<QString>("problem");
        const QString notAName = QStringLiteral("'%1' is not a name: a letter or _, then letters, digits or _ (at most 64)");
        QTest::newRow("free") << "q" << true << "";
        QTest::newRow("free, with digits and _") << "q_2" << true << "";
        QTest::newRow("a variable") << "v" << true << "'v' is a variable already";
        QTest::newRow("a parameter") << "k" << true << "'k' is a parameter";
        QTest::newRow("time") << "t" << false << "'t' is the time";
        QTest::newRow("pi") << "_pi" << false << "'_pi' is a muparser constant";
        QTest::newRow("e") << "_e" << false << "'_e' is a muparser constant";
        QTest::newRow("sin") << "sin" << false << "'sin' is a function";
        QTest::newRow("min") << "min" << false << "'min' is a function";
        QTest::newRow("sum") << "sum" << false << "'sum' is a function";
        QTest::newRow("ln") << "ln" << false << "'ln' is a function";
        QTest::newRow("a digit first") << "2x" << false << notAName.arg("2x");
        QTest::newRow("empty") << "" << false << notAName.arg("");
        QTest::newRow("an operator") << "a-b" << false << notAName.arg("a-b");
        QTest::newRow("a space") << "a b" << false << notAName.arg("a b");
        QTest::newRow("not ASCII") << QStringLiteral("\u00e9") << false << notAName.arg(QStringLiteral("\u00e9"));
        QTest::newRow("65 characters") << QString(65, 'a') << false << notAName.arg(QString(65, 'a'));
        QTest::newRow("64 characters") << QString(64, 'a') << true << "";
        QTest::newRow("an initial value's name") << "v0" << true << "'v0' is the initial value of v in the exact solution";
        QTest::newRow("without a closed form, v0 is free") << "v0" << false << "";
        QTest::newRow("the start time") << "t0" << true << "'t0' is the start time of the exact solution";
        QTest::newRow("its initial value is a parameter") << "vx" << true << "'vx' is a parameter";
    }

    void newNamesAreRefusedWithTheReason()
    {
        QFETCH(QString, name);
        QFETCH(bool, withExact);
        QFETCH(QString, problem);
        ExpressionDef def = dampedOscillator();
        if (!withExact)
            def.exact.clear();
        QCOMPARE(QString::fromStdString(newNameProblem(def, name.toStdString())), problem);
        if (problem.isEmpty())
            return;
        try {
            renameVariable(def, "x", name.toStdString());
            QFAIL("renamed to a refused name");
        } catch (const std::invalid_argument &e) {
            QCOMPARE(QString::fromUtf8(e.what()), problem);
        }
    }

    /// A name whose initial value (name0) is taken cannot be a variable's with a closed form.
    void initialValueNameTaken()
    {
        ExpressionDef def = dampedOscillator();
        def.parameters["q0"] = 1;
        QCOMPARE(newNameProblem(def, "q"), std::string("'q' would name its initial value 'q0', which is taken"));
        def.exact.clear();
        QCOMPARE(newNameProblem(def, "q"), std::string());
    }

    void renamingOnlyRenamesAVariable()
    {
        const ExpressionDef def = dampedOscillator();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, renameVariable(def, "k", "q"));
        const ExpressionDef same = renameVariable(def, "x", "x");
        QVERIFY(same.rhs == def.rhs && same.exact == def.exact && same.variables == def.variables);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestExpressionNames)
#include "test_expression_names.moc"
