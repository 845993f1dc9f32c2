// Typed fields: a bad expression is refused with the component, the character position and the
// reason a teacher can act on; a good one evaluates exactly the field the compiled preset does.

#include "support.h"

#include "fieldlab/drawn_field.h"

#include <QTest>

#include <random>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

struct Refusal {
    bool thrown = false;
    int component = -2, position = -2;
    QString reason, what;
};

Refusal refusal(const ExpressionDef &def)
{
    Refusal r;
    try {
        ExpressionSystem system(def);
    } catch (const ExpressionError &e) {
        r.thrown = true;
        r.component = e.component();
        r.position = e.position();
        r.reason = QString::fromStdString(e.reason());
        r.what = QString::fromUtf8(e.what());
    }
    return r;
}

ExpressionDef field(std::vector<std::string> variables, std::vector<std::string> rhs)
{
    ExpressionDef def;
    def.variables = std::move(variables);
    def.rhs = std::move(rhs);
    return def;
}

} // namespace

class TestExpressions : public QObject {
    Q_OBJECT

private slots:
    void refused_data()
    {
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QStringList>("rhs");
        QTest::addColumn<int>("component"); // 0-based; −1 the whole field
        QTest::addColumn<int>("position");  // 0-based character in that component; −1 none
        QTest::addColumn<QString>("reason"); // a substring of the reason

        const QStringList xy{"x", "y"};
        QTest::newRow("unknown variable") << xy << QStringList{"-y", "x + z"} << 1 << 4 << "unknown variable 'z'";
        // An error at the end of the text is at position size() — not past it.
        QTest::newRow("syntax: dangling operator") << xy << QStringList{"-y", "x +"} << 1 << 3 << "unexpected end";
        QTest::newRow("syntax: unclosed parenthesis") << xy << QStringList{"-y", "sin(x"} << 1 << 5 << "missing closing parenthesis";
        QTest::newRow("syntax: stray parenthesis") << xy << QStringList{"-y", "x*)"} << 1 << 2 << "unexpected parenthesis";
        QTest::newRow("syntax: implicit product") << xy << QStringList{"-y", "2x"} << 1 << 1 << "unexpected variable 'x'";
        QTest::newRow("unknown function") << xy << QStringList{"foo(x)", "x"} << 0 << 0 << "unknown function 'foo'";
        QTest::newRow("unknown function, later") << xy << QStringList{"-y", "x*blorp (y)"} << 1 << 2 << "unknown function 'blorp'";
        QTest::newRow("too many arguments") << xy << QStringList{"-y", "sin(x, y)"} << 1 << -3 << "too many arguments for 'sin'";
        QTest::newRow("invalid character") << xy << QStringList{"-y", "x $ y"} << 1 << 2 << "unexpected character '$";
        // Arithmetic only (issue 6, security): no random numbers, no strings, no string functions.
        QTest::newRow("no random numbers") << xy << QStringList{"rnd()", "x"} << 0 << 0 << "unknown function 'rnd'";
        QTest::newRow("no string functions") << xy << QStringList{"-y", "strfun1(\"/etc/passwd\")"} << 1 << 0
                                             << "unknown function 'strfun1'";
        QTest::newRow("no strings") << xy << QStringList{"\"abc\"", "x"} << 0 << 5 << "strings must only be used as function arguments";
        QTest::newRow("ternary without else") << QStringList{"x"} << QStringList{"x > 1 ? 1"} << 0 << -3 << "without its ':' part";
        QTest::newRow("empty component") << xy << QStringList{"-y", ""} << 1 << -1 << "is empty";
        QTest::newRow("blank component") << xy << QStringList{" \t", "x"} << 0 << -1 << "is empty";
        QTest::newRow("comma at top level") << xy << QStringList{"-y", "x, 1"} << 1 << -1 << "comma";
        QTest::newRow("too few components") << xy << QStringList{"-y"} << -1 << -1 << "1 components for 2 variables";
        QTest::newRow("too many components") << xy << QStringList{"-y", "x", "1"} << -1 << -1 << "3 components for 2 variables";
        QTest::newRow("no variables") << QStringList{} << QStringList{} << -1 << -1 << "at least one variable";
        QTest::newRow("variable twice") << QStringList{"x", "x"} << QStringList{"1", "2"} << -1 << -1 << "used twice";
        QTest::newRow("variable named t") << QStringList{"x", "t"} << QStringList{"1", "2"} << -1 << -1 << "'t'";
        // A fuzz finding (issue 6, fuzz_expression: "_e\naw"): muparser's constants as variable
        // names threw its ParserError out of the constructor, which is no std::exception: abort.
        QTest::newRow("variable named _e") << QStringList{"_e"} << QStringList{"1"} << -1 << -1 << "'_e' is a built-in constant";
        QTest::newRow("variable named _pi") << QStringList{"x", "_pi"} << QStringList{"1", "2"} << -1 << -1
                                            << "'_pi' is a built-in constant";
        QTest::newRow("invalid variable name") << QStringList{"x", "2y"} << QStringList{"1", "2"} << -1 << -1 << "not a valid name";
        QTest::newRow("too long") << QStringList{"x"} << QStringList{QString(int(kMaxExpressionLength) + 1, QLatin1Char('x'))} << 0
                                  << -1 << "characters long";
    }

    void refused()
    {
        // Position −3 in a row means "any position" (muparser chooses where it notices).
        QFETCH(QStringList, variables);
        QFETCH(QStringList, rhs);
        QFETCH(int, component);
        QFETCH(int, position);
        QFETCH(QString, reason);
        ExpressionDef def;
        def.variables.clear(); // not the default {"x", "y"}
        for (const QString &v : variables)
            def.variables.push_back(v.toStdString());
        for (const QString &r : rhs)
            def.rhs.push_back(r.toStdString());
        const Refusal r = refusal(def);
        QVERIFY2(r.thrown, "accepted a field that should have been refused");
        QVERIFY2(r.reason.contains(reason), msg(QStringLiteral("reason '%1' lacks '%2'").arg(r.reason, reason)));
        QCOMPARE(r.component, component);
        if (position != -3)
            QCOMPARE(r.position, position);
        // Wherever a position is given it points into the component's text (or just past its end).
        if (r.position >= 0 && r.component >= 0)
            QVERIFY2(r.position <= rhs[r.component].size(),
                     msg(QStringLiteral("position %1 beyond '%2' (%3 characters)").arg(r.position).arg(rhs[r.component]).arg(rhs[r.component].size())));
        // what() carries the position for a one-line message: "... at 4".
        if (r.position >= 0)
            QVERIFY2(r.what.endsWith(QStringLiteral(" at %1").arg(r.position)), qPrintable(r.what));
    }

    void parametersAndExactSolution()
    {
        ExpressionDef def = field({"x", "v"}, {"v", "-w^2*x"});
        def.parameters = {{"w", 2.0}};
        def.exact = {"x0*cos(w*(t-t0)) + v0/w*sin(w*(t-t0))", "-x0*w*sin(w*(t-t0)) + v0*cos(w*(t-t0))"};
        const ExpressionSystem system(def);
        QCOMPARE(system.dimension(), 2);
        QVERIFY(system.hasExactSolution());
        QVERIFY2(system.hasJacobian(), system.jacobianProblem().c_str()); // symbolic: ∂(−w²x)/∂x = −w²
        Matrix J(2, 2);
        system.jacobian(0.3, vec({0.5, -1.5}), J);
        QCOMPARE(J(1, 0), -4.0);
        QCOMPARE(J(0, 1), 1.0);
        QCOMPARE(system.variableNames(), (std::vector<std::string>{"x", "v"}));
        Vector d(2);
        system.evaluate(0.3, vec({0.5, -1.5}), d);
        QCOMPARE(d[0], -1.5);
        QCOMPARE(d[1], -2.0);
        const Vector x0 = vec({1.0, 0.5});
        const Vector end = exact(system, 1.0, x0, 2.0);
        QVERIFY(std::abs(end[0] - (std::cos(2.0) + 0.25 * std::sin(2.0))) <= 1e-15);
        QVERIFY(std::abs(end[1] - (-2 * std::sin(2.0) + 0.5 * std::cos(2.0))) <= 1e-15);
        // A parameter may not shadow a variable; the exact solution is checked like the field.
        ExpressionDef clash = def;
        clash.parameters = {{"x", 1.0}};
        QVERIFY(refusal(clash).reason.contains(QLatin1String("name of a variable")));
        ExpressionDef badExact = def;
        badExact.exact = {"x0", "q0 + 1"};
        const Refusal r = refusal(badExact);
        QCOMPARE(r.component, 1);
        QVERIFY2(r.reason.startsWith(QLatin1String("exact solution: unknown variable 'q0'")), qPrintable(r.reason));
    }

    void splitsOnlyTopLevelCommas()
    {
        QCOMPARE(splitComponents("-y, max(x, y), 1"), (std::vector<std::string>{"-y", " max(x, y)", " 1"}));
        QCOMPARE(splitComponents("x"), (std::vector<std::string>{"x"}));
    }

    void autonomy_data()
    {
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QStringList>("rhs");
        QTest::addColumn<bool>("autonomous");
        QTest::newRow("logistic with rate 1 + cos t") << QStringList{"x"} << QStringList{"x*(1-x)*(1+cos(t))"} << false;
        QTest::newRow("t times zero still names t") << QStringList{"x"} << QStringList{"-x + 0*t"} << false;
        QTest::newRow("t in the second component only") << QStringList{"x", "y"} << QStringList{"y", "-x + sin(t)"} << false;
        QTest::newRow("theta is not t") << QStringList{"theta", "omega"} << QStringList{"omega", "-sin(theta)"} << true;
        QTest::newRow("a parameter t0 is not t") << QStringList{"x"} << QStringList{"-t0*x"} << true;
        QTest::newRow("constants only") << QStringList{"x"} << QStringList{"_pi"} << true;
    }

    void autonomy()
    {
        // System::isAutonomous of a typed field: no component names t, as muparser reads the text.
        QFETCH(QStringList, variables);
        QFETCH(QStringList, rhs);
        QFETCH(bool, autonomous);
        ExpressionDef def;
        def.variables.clear();
        for (const QString &v : variables)
            def.variables.push_back(v.toStdString());
        for (const QString &r : rhs)
            def.rhs.push_back(r.toStdString());
        if (rhs.join(",").contains("t0"))
            def.parameters = {{"t0", 2.0}};
        const ExpressionSystem typed(def);
        QCOMPARE(typed.isAutonomous(), autonomous);
        QCOMPARE(typed.clone()->isAutonomous(), autonomous);
        QCOMPARE(formulaUsesTime(def.rhs), !autonomous);
    }

    void presetAutonomy_data()
    {
        QTest::addColumn<QString>("preset");
        for (const PresetInfo &info : presetCatalog())
            QTest::newRow(info.name.c_str()) << QString::fromStdString(info.name);
    }

    void presetAutonomy()
    {
        // A preset's isAutonomous comes from its formula; its compiled f must then not move with t:
        // at 20 random states, f at t = 0 and at t = 3.7 are the same bit for bit.
        QFETCH(QString, preset);
        const std::string name = preset.toStdString();
        const auto compiled = makePreset(name);
        QCOMPARE(compiled->isAutonomous(), !formulaUsesTime(findPreset(name)->formula));
        QCOMPARE(compiled->clone()->isAutonomous(), compiled->isAutonomous());
        if (!compiled->isAutonomous())
            return;
        std::mt19937 random(11);
        std::uniform_real_distribution<double> uniform(0.1, 1.5); // positive: Robertson, Lotka–Volterra
        const int n = compiled->dimension();
        Vector x(n), a(n), b(n);
        for (int trial = 0; trial < 20; ++trial) {
            for (int i = 0; i < n; ++i)
                x[i] = uniform(random);
            compiled->evaluate(0.0, x, a);
            compiled->evaluate(3.7, x, b);
            QVERIFY2(a == b, qPrintable(QStringLiteral("%1 declared autonomous, f moves with t").arg(preset)));
        }
    }

    void drawnFieldIsAutonomous()
    {
        DrawnFieldDef def;
        def.strokes = {{{0.0, 0.0}, {1.0, 0.5}}};
        QVERIFY(DrawnField(def).isAutonomous());
    }

    void sameFieldAsPreset_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QStringList>("rhs");
        QTest::newRow("rotation") << "rotation" << QStringList{"x", "y"} << QStringList{"-y", "x"};
        QTest::newRow("van-der-pol") << "van-der-pol" << QStringList{"x", "y"} << QStringList{"y", "(1 - x^2)*y - x"};
        QTest::newRow("robertson") << "robertson" << QStringList{"a", "b", "c"}
                                   << QStringList{"-0.04*a + 1e4*b*c", "0.04*a - 1e4*b*c - 3e7*b^2", "3e7*b^2"};
        QTest::newRow("arenstorf") << "arenstorf" << QStringList{"x", "y", "u", "v"}
                                   << QStringList{"u", "v",
                                                  "x + 2*v - (1-m)*(x+m)/((x+m)^2+y^2)^1.5 - m*(x-(1-m))/((x-(1-m))^2+y^2)^1.5",
                                                  "y - 2*u - (1-m)*y/((x+m)^2+y^2)^1.5 - m*y/((x-(1-m))^2+y^2)^1.5"};
    }

    void sameFieldAsPreset()
    {
        // Typed and compiled forms of one field agree to rounding at random states: the typed
        // path (variable binding, multi-result evaluation) adds no error of its own.
        QFETCH(QString, preset);
        QFETCH(QStringList, variables);
        QFETCH(QStringList, rhs);
        ExpressionDef def;
        def.variables.clear(); // not the default {"x", "y"}
        for (const QString &v : variables)
            def.variables.push_back(v.toStdString());
        for (const QString &r : rhs)
            def.rhs.push_back(r.toStdString());
        if (preset == QLatin1String("arenstorf"))
            def.parameters = {{"m", 0.012277471}};
        const ExpressionSystem typed(def);
        const auto compiled = makePreset(preset.toStdString());
        QCOMPARE(typed.dimension(), compiled->dimension());
        std::mt19937 random(7);
        std::uniform_real_distribution<double> uniform(-1.5, 1.5);
        const int n = typed.dimension();
        Vector x(n), a(n), b(n);
        for (int trial = 0; trial < 50; ++trial) {
            for (int i = 0; i < n; ++i)
                x[i] = uniform(random);
            const double t = uniform(random);
            typed.evaluate(t, x, a);
            compiled->evaluate(t, x, b);
            QVERIFY2((a - b).norm() <= 1e-13 * (1 + b.norm()),
                     msg(QStringLiteral("%1 at trial %2: typed and compiled differ by %3").arg(preset).arg(trial).arg((a - b).norm())));
        }
        // A clone is independent and equal.
        const auto copy = typed.clone();
        copy->evaluate(0.1, x, a);
        typed.evaluate(0.1, x, b);
        QCOMPARE(a, b);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestExpressions)
#include "test_expressions.moc"
