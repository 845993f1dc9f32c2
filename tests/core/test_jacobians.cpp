// A typed field is differentiated exactly (symbolic_jacobian.h): its Jacobian is the compiled
// preset's to rounding, agrees with high-order differences for every function of the language,
// follows the documented convention at kinks, and falls back on differences — scaled by the
// tolerance — only where the symbolic form cannot say. Stiff problems typed by hand then run as
// their compiled presets do and reach the published references (test_orthant: and stay ≥ 0).

#include "difference_jacobian.h"
#include "support.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/symbolic_jacobian.h"

#include <QDir>
#include <QTest>

#include <optional>
#include <random>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

ExpressionDef typedDef(const QStringList &variables, const QString &rhs, std::map<std::string, double> parameters = {})
{
    ExpressionDef def;
    def.variables.clear();
    for (const QString &v : variables)
        def.variables.push_back(v.toStdString());
    def.rhs = splitComponents(rhs.toStdString());
    def.parameters = std::move(parameters);
    return def;
}

Matrix jacobianOf(const System &system, double t, const Vector &x)
{
    Matrix J(system.dimension(), system.dimension());
    system.jacobian(t, x, J);
    return J;
}

} // namespace

class TestJacobians : public QObject {
    Q_OBJECT

private slots:
    void presetFormulas_data()
    {
        QTest::addColumn<QString>("preset");
        for (const PresetInfo &info : presetCatalog())
            QTest::newRow(info.name.c_str()) << QString::fromStdString(info.name);
    }

    void presetFormulas()
    {
        // Every preset's formula is the preset: the same f to rounding at random states, and its
        // symbolic Jacobian the preset's hand-written one to 1e-12 of ‖J‖ (both are exact; what
        // differs is the order of the floating-point operations).
        QFETCH(QString, preset);
        const std::string name = preset.toStdString();
        const auto compiled = makePreset(name);
        const ExpressionSystem typed(expressionOfPreset(name));
        QVERIFY2(typed.hasJacobian(), typed.jacobianProblem().c_str());
        QCOMPARE(typed.dimension(), compiled->dimension());
        QCOMPARE(typed.variableNames(), compiled->variableNames());
        const int n = typed.dimension();
        std::mt19937 random(5);
        std::uniform_real_distribution<double> uniform(-1.5, 1.5);
        Vector x(n), a(n), b(n);
        for (int trial = 0; trial < 30; ++trial) {
            for (int i = 0; i < n; ++i)
                x[i] = uniform(random);
            if (name == "arenstorf" && (std::hypot(x[0] + 0.012277471, x[1]) < 0.2 ||
                                        std::hypot(x[0] - 0.987722529, x[1]) < 0.2))
                continue;
            const double t = uniform(random);
            typed.evaluate(t, x, a);
            compiled->evaluate(t, x, b);
            QVERIFY2((a - b).norm() <= 1e-13 * (1 + b.norm()),
                     msg(QStringLiteral("%1: f differs by %2").arg(preset).arg((a - b).norm())));
            const Matrix symbolic = jacobianOf(typed, t, x), analytic = jacobianOf(*compiled, t, x);
            QVERIFY2((symbolic - analytic).norm() <= 1e-12 * (1 + analytic.norm()),
                     msg(QStringLiteral("%1 at trial %2: J differs by %3 (‖J‖ = %4)")
                             .arg(preset).arg(trial).arg((symbolic - analytic).norm()).arg(analytic.norm())));
        }
    }

    void galleryFields_data()
    {
        QTest::addColumn<QString>("file");
        const QDir dir(QStringLiteral(FIELDLAB_SCENES_DIR));
        for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(name)) << dir.filePath(name);
    }

    void galleryFields()
    {
        // Every plane field of the gallery typed (a preset through its formula at the scene's
        // parameters, an expression as written): symbolic J against Richardson differences at random
        // states of the scene's view (held components at the first seed), to 1e-7 of ‖J‖ + 1.
        QFETCH(QString, file);
        const Scene scene = loadSceneFile(file.toStdString());
        std::optional<ExpressionDef> def;
        if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field))
            def = expressionOfPreset(preset->name, preset->parameters);
        else if (const auto *typed = std::get_if<ExpressionDef>(&scene.field))
            def = *typed;
        if (!def)
            QSKIP("a drawn or particle field: no formula to differentiate");
        const ExpressionSystem system(*def);
        QVERIFY2(system.hasJacobian(), system.jacobianProblem().c_str());
        const int n = system.dimension();
        std::mt19937 random(23);
        std::uniform_real_distribution<double> unit(0, 1);
        const ViewDef &view = scene.view;
        for (int trial = 0; trial < 20; ++trial) {
            Vector x = Vector::Constant(n, 0.5);
            if (!scene.seeds.empty() && int(scene.seeds[0].size()) == n)
                for (int i = 0; i < n; ++i)
                    x[i] = scene.seeds[0][std::size_t(i)];
            for (int a = 0; a < 2; ++a) {
                const auto range = a == 0 ? view.x : view.y;
                const double u = unit(random);
                x[view.axes[std::size_t(a)]] = view.logScale[std::size_t(a)]
                                                   ? range[0] * std::pow(range[1] / range[0], u)
                                                   : range[0] + u * (range[1] - range[0]);
            }
            const double t = scene.time.t0 + unit(random) * (scene.time.t1 - scene.time.t0);
            const Matrix symbolic = jacobianOf(system, t, x), differences = testing::richardsonJacobian(system, t, x);
            if (!differences.allFinite())
                continue; // outside the field's domain
            QVERIFY2((symbolic - differences).norm() <= 1e-7 * (1 + differences.norm()),
                     msg(QStringLiteral("%1 at trial %2: symbolic and differences differ by %3 (‖J‖ = %4)")
                             .arg(file).arg(trial).arg((symbolic - differences).norm()).arg(differences.norm())));
        }
    }

    void matchesDifferences_data()
    {
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QString>("rhs");
        const QStringList xy{"x", "y"};
        QTest::newRow("trigonometric") << xy << "sin(x*y) + cos(x)^2, tan(y/3) - x*cos(2*y)";
        QTest::newRow("inverse trigonometric") << xy << "asin(x/4) + acos(y/5), atan(x*y) + atan2(y, x)";
        QTest::newRow("hyperbolic") << xy << "sinh(x) - cosh(y/2), tanh(x - y)";
        QTest::newRow("inverse hyperbolic") << xy << "asinh(x*y), acosh(2 + x^2) + atanh(y/4)";
        QTest::newRow("logarithms") << xy << "ln(1 + x^2) + log(2 + y^2), log2(3 + x) - log10(3 + y)";
        QTest::newRow("powers and roots") << xy << "sqrt(1 + x^2 + y^2) + x^3/3, (1 + x^2)^1.5 - 2^y + (2 + y)^x";
        QTest::newRow("exp and division") << xy << "exp(-x^2)/(1 + y^2), x/(y^2 + 0.5) - 1/(1 + x^4)";
        QTest::newRow("signs and precedence") << xy << "-x^2 + 2^-y^2, -(x - y)^3 - -x*y";
        QTest::newRow("sum avg") << xy << "sum(x, x*y, y^2), avg(x^2, y, 1)";
        QTest::newRow("time and parameters") << xy << "a*x*cos(t) - b*y, b*x*sin(t) + a*t*y^2";
        QTest::newRow("three components") << QStringList{"u", "v", "w"} << "v*w, -u*w + sin(v), u*v - w^3";
        QTest::newRow("Lorenz") << QStringList{"x", "y", "z"} << "10*(y - x), x*(28 - z) - y, x*y - 8/3*z";
        QTest::newRow("constants") << xy << "_pi*x*y, _e^x - y";
        QTest::newRow("abs away from 0") << xy << "abs(x - 5)*y, abs(y + 5)*x^2";
        QTest::newRow("conditional away from the edge") << xy << "x < 10 ? x*y^2 : -y, (y > -10 && x < 10) ? exp(x) : y";
        QTest::newRow("min max away from ties") << xy << "min(x, y + 10, 20)*y, max(x^2, -5, y - 10)";
    }

    void matchesDifferences()
    {
        // At random states (|x|, |y| ≤ 1.5, away from every kink of these fields) the symbolic
        // Jacobian agrees with extrapolated central differences to 1e-7 of ‖J‖ + 1: the
        // differences are good to ~1e-10 here, a wrong derivative is off by O(1).
        QFETCH(QStringList, variables);
        QFETCH(QString, rhs);
        const ExpressionSystem typed(typedDef(variables, rhs, {{"a", 0.7}, {"b", 1.3}}));
        QVERIFY2(typed.hasJacobian(), typed.jacobianProblem().c_str());
        const int n = typed.dimension();
        std::mt19937 random(17);
        std::uniform_real_distribution<double> uniform(-1.5, 1.5);
        Vector x(n);
        for (int trial = 0; trial < 25; ++trial) {
            for (int i = 0; i < n; ++i)
                x[i] = uniform(random);
            const double t = uniform(random);
            const Matrix symbolic = jacobianOf(typed, t, x), differences = testing::richardsonJacobian(typed, t, x);
            QVERIFY2(symbolic.allFinite(), msg(QStringLiteral("%1: J not finite at trial %2").arg(rhs).arg(trial)));
            QVERIFY2((symbolic - differences).norm() <= 1e-7 * (1 + differences.norm()),
                     msg(QStringLiteral("%1 at trial %2: symbolic and differences differ by %3 (‖J‖ = %4)")
                             .arg(rhs).arg(trial).arg((symbolic - differences).norm()).arg(differences.norm())));
        }
    }

    void kinks_data()
    {
        // The documented convention (symbolic_jacobian.h): the derivative of the branch the value
        // comes from; flat functions have derivative 0.
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("dfdx");
        QTest::addColumn<double>("dfdy");
        QTest::newRow("abs at 0") << "abs(x), 0" << 0.0 << 0.0 << 0.0 << 0.0;
        QTest::newRow("abs left") << "abs(x), 0" << -2.0 << 0.0 << -1.0 << 0.0;
        QTest::newRow("abs right") << "abs(x)*y, 0" << 2.0 << 3.0 << 3.0 << 2.0;
        QTest::newRow("sign") << "sign(x)*y, 0" << -0.5 << 4.0 << 0.0 << -1.0;
        QTest::newRow("rint") << "rint(x) + y, 0" << 0.3 << 0.0 << 0.0 << 1.0;
        QTest::newRow("min tie: the first") << "min(x, y), 0" << 1.0 << 1.0 << 1.0 << 0.0;
        QTest::newRow("min second") << "min(x, y), 0" << 2.0 << 1.0 << 0.0 << 1.0;
        QTest::newRow("max tie: the first") << "max(x, y), 0" << 1.0 << 1.0 << 1.0 << 0.0;
        QTest::newRow("max second") << "max(x, y), 0" << 1.0 << 2.0 << 0.0 << 1.0;
        QTest::newRow("conditional at its edge") << "x > 0 ? x^2 : -3*x, 0" << 0.0 << 0.0 << -3.0 << 0.0;
        QTest::newRow("conditional then") << "x > 0 ? x^2*y : -3*x, 0" << 2.0 << 5.0 << 20.0 << 4.0;
        QTest::newRow("comparison") << "(x < y) + (x == y), 0" << 1.0 << 1.0 << 0.0 << 0.0;
    }

    void kinks()
    {
        QFETCH(QString, rhs);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, dfdx);
        QFETCH(double, dfdy);
        const ExpressionSystem typed(typedDef({"x", "y"}, rhs));
        QVERIFY2(typed.hasJacobian(), typed.jacobianProblem().c_str());
        const Matrix J = jacobianOf(typed, 0, vec({x, y}));
        QCOMPARE(J(0, 0), dfdx);
        QCOMPARE(J(0, 1), dfdy);
    }

    void symbolicTexts()
    {
        // The entries are the derivatives as a teacher writes them (GiNaC's canonical order).
        const ExpressionSystem typed(expressionOfPreset("robertson"));
        const SymbolicJacobian *s = typed.symbolicJacobian();
        QVERIFY(s != nullptr);
        QCOMPARE(s->n, 3);
        QCOMPARE(QString::fromStdString(s->entries[0]), QStringLiteral("-k1"));
        QCOMPARE(QString::fromStdString(s->entries[6]), QStringLiteral("0"));
        QCOMPARE(QString::fromStdString(s->entries[8]), QStringLiteral("0"));
        const ExpressionSystem rotation(typedDef({"x", "y"}, "-y, x"));
        QCOMPARE(QString::fromStdString(rotation.symbolicJacobian()->entries[1]), QStringLiteral("-1"));
        QCOMPARE(QString::fromStdString(rotation.symbolicJacobian()->entries[2]), QStringLiteral("1"));
    }

    void fallsBackOnDifferences_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<QString>("problem");
        QTest::newRow("log(0) written out") << "log(0)*x + y, x" << "log(0)";
        QTest::newRow("a number below double's normal range") << "1e-320*x + y, x" << "range";
        QString deep = QStringLiteral("x");
        for (int i = 0; i < 250; ++i)
            deep = QStringLiteral("sin(%1)").arg(deep);
        QTest::newRow("nested 250 deep") << deep + ", x" << "nested";
        // GiNaC would raise the coefficient exactly: 2^-387420489 (a fuzzer's input hung on it).
        QTest::newRow("(y/2)^9^9") << "x <= 1 ? y : 3*(y/2)^9^9 - 1, x" << "degree";
        QTest::newRow("a power of a power past 4096") << "((y/2)^100)^100 + y, x" << "degree";
    }

    void fallsBackOnDifferences()
    {
        // What the symbolic form cannot write leaves the field as it was: evaluated by muparser,
        // differenced by the Evaluator, and the reason is kept for the window to show.
        QFETCH(QString, rhs);
        QFETCH(QString, problem);
        const ExpressionSystem typed(typedDef({"x", "y"}, rhs));
        QVERIFY(!typed.hasJacobian());
        QVERIFY(typed.symbolicJacobian() == nullptr);
        QVERIFY2(QString::fromStdString(typed.jacobianProblem()).contains(problem),
                 typed.jacobianProblem().c_str());
        RunStats stats;
        Evaluator f(typed, stats);
        Matrix J;
        f.jacobian(0, vec({0.5, 0.25}), J);
        QCOMPARE(stats.fEvals, std::int64_t(3)); // f at x and one difference per component
        QVERIFY(std::abs(J(1, 0) - 1) < 1e-7 && std::abs(J(1, 1)) < 1e-7);
    }

    void longFieldsAreSplitAcrossParsers()
    {
        // muparser refuses a text beyond 20,000 characters; six components of 3,900 characters
        // (23,400 in all) and their derivatives still evaluate, in several parsers.
        std::vector<std::string> rhs;
        ExpressionDef def;
        def.variables = {"a", "b", "c", "d", "e", "f"};
        for (int i = 0; i < 6; ++i) {
            std::string text = def.variables[std::size_t((i + 1) % 6)];
            while (text.size() < 3900)
                text += " + 0*" + def.variables[std::size_t(i)];
            def.rhs.push_back(text);
        }
        const ExpressionSystem typed(def);
        QVERIFY2(typed.hasJacobian(), typed.jacobianProblem().c_str());
        const Vector x = vec({1, 2, 3, 4, 5, 6});
        Vector dx(6);
        typed.evaluate(0, x, dx);
        QCOMPARE(dx, vec({2, 3, 4, 5, 6, 1}));
        const Matrix J = jacobianOf(typed, 0, x);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                QCOMPARE(J(i, j), j == (i + 1) % 6 ? 1.0 : 0.0);
    }

    void clonesShareTheDerivatives()
    {
        const ExpressionSystem typed(expressionOfPreset("van-der-pol", {{"mu", 3.0}}));
        const auto copy = typed.clone();
        QVERIFY(copy->hasJacobian());
        const Vector x = vec({0.3, -1.1});
        QCOMPARE(jacobianOf(*copy, 0, x), jacobianOf(typed, 0, x));
        QCOMPARE(jacobianOf(typed, 0, x)(1, 1), 3.0 * (1 - 0.09));
    }

    void typedStiffMatchesPreset_data()
    {
        // The measurement of the issue: Robertson typed by hand took 316 + 223 steps and ended 1.8e-2
        // off y1 with differences of increment 4.7e-11 against y2 ≈ 1e-13.
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("rtol");
        QTest::addColumn<double>("atol");
        QTest::newRow("robertson 1e-6/1e-10") << "robertson" << 1e11 << 1e-6 << 1e-10;
        QTest::newRow("robertson 1e-4/1e-8") << "robertson" << 1e11 << 1e-4 << 1e-8;
        QTest::newRow("vdpol-testset 1e-6") << "vdpol-testset" << 2.0 << 1e-6 << 1e-6;
        QTest::newRow("vdpol-testset 1e-8") << "vdpol-testset" << 2.0 << 1e-8 << 1e-8;
    }

    void typedStiffMatchesPreset()
    {
        // Typed (symbolic J) takes the preset's steps ±10 % and ends within twice its error of a
        // tight reference run; typed without J (differences at the tolerance's scale) takes the
        // steps ±10 % and ends within the tolerance (error ≤ 1 in its terms) — with the fixed
        // increment of before, Robertson took 316 + 223 steps and ended 1.8e-2 off y1.
        QFETCH(QString, preset);
        QFETCH(double, t1);
        QFETCH(double, rtol);
        QFETCH(double, atol);
        const std::string name = preset.toStdString();
        const Vector x0 = presetX0(name);
        const auto compiled = makePreset(name);
        Trajectory referenceTraj;
        const RunResult reference =
            run(*compiled, adaptiveDef("radau5", Tolerance::mixed(1e-14 * std::max(1.0, atol / rtol), 1e-12)), 0, t1, x0,
                referenceTraj);
        QVERIFY2(reference.status == RunStatus::Ok, reference.message.c_str());
        const Vector exactEnd = lastState(referenceTraj);
        const auto errorOf = [&](const Vector &end) {
            double worst = 0; // in the tolerance's terms: |e_i| / (atol + rtol |ref_i|)
            for (int i = 0; i < end.size(); ++i)
                worst = std::max(worst, std::abs(end[i] - exactEnd[i]) / (atol + rtol * std::abs(exactEnd[i])));
            return worst;
        };
        const SolverDef def = adaptiveDef("radau5", Tolerance::mixed(atol, rtol));
        Trajectory presetTraj;
        const RunResult presetRun = run(*compiled, def, 0, t1, x0, presetTraj);
        QVERIFY2(presetRun.status == RunStatus::Ok, presetRun.message.c_str());
        const double presetError = errorOf(lastState(presetTraj));
        auto typed = std::make_unique<ExpressionSystem>(expressionOfPreset(name));
        QVERIFY(typed->hasJacobian());
        const WithoutJacobian differenced(typed->clone());
        for (const System *system : {static_cast<const System *>(typed.get()), static_cast<const System *>(&differenced)}) {
            const QString which = system->hasJacobian() ? QStringLiteral("symbolic J") : QStringLiteral("differences");
            Trajectory traj;
            const RunResult result = run(*system, def, 0, t1, x0, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            const double error = errorOf(lastState(traj));
            qInfo().noquote() << QStringLiteral("%1 %2: preset %3 + %4 steps, error %5; typed (%6) %7 + %8 steps, error %9")
                                     .arg(preset, -14).arg(rtol).arg(presetRun.stats.accepted).arg(presetRun.stats.rejected)
                                     .arg(presetError, 0, 'e', 2).arg(which).arg(result.stats.accepted)
                                     .arg(result.stats.rejected).arg(error, 0, 'e', 2);
            const double steps = double(result.stats.accepted + result.stats.rejected);
            const double presetSteps = double(presetRun.stats.accepted + presetRun.stats.rejected);
            QVERIFY2(std::abs(steps - presetSteps) <= 0.1 * presetSteps,
                     msg(QStringLiteral("%1: %2 steps against the preset's %3").arg(which).arg(steps).arg(presetSteps)));
            const double allowed = system->hasJacobian() ? 2 * std::max(presetError, 1e-3) : 1.0;
            QVERIFY2(error <= allowed, msg(QStringLiteral("%1: error %2 against the preset's %3 (at most %4)")
                                               .arg(which).arg(error).arg(presetError).arg(allowed)));
        }
    }

    void testSetReferences_data()
    {
        // Hairer & Wanner's stiff test set, typed as a student would (reference solutions of the
        // IVP test set of Mazzia et al., computed by RADAU5 at tolerance 1e-14).
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<QVector<double>>("x0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<QVector<double>>("reference");
        QTest::newRow("HIRES") << QStringList{"y1", "y2", "y3", "y4", "y5", "y6", "y7", "y8"}
                               << "-1.71*y1 + 0.43*y2 + 8.32*y3 + 0.0007, 1.71*y1 - 8.75*y2,"
                                  "-10.03*y3 + 0.43*y4 + 0.035*y5, 8.32*y2 + 1.71*y3 - 1.12*y4,"
                                  "-1.745*y5 + 0.43*y6 + 0.43*y7,"
                                  "-280*y6*y8 + 0.69*y4 + 1.71*y5 - 0.43*y6 + 0.69*y7,"
                                  "280*y6*y8 - 1.81*y7, -280*y6*y8 + 1.81*y7"
                               << QVector<double>{1, 0, 0, 0, 0, 0, 0, 0.0057} << 321.8122
                               << QVector<double>{0.7371312573325668e-3, 0.1442485726316185e-3, 0.5888729740967575e-4,
                                                  0.1175651343283149e-2, 0.2386356198831331e-2, 0.6238968252742796e-2,
                                                  0.2849998395185769e-2, 0.2850001604814231e-2};
        QTest::newRow("OREGO") << QStringList{"y1", "y2", "y3"}
                               << "77.27*(y2 + y1*(1 - 8.375e-6*y1 - y2)), (y3 - (1 + y1)*y2)/77.27, 0.161*(y1 - y3)"
                               << QVector<double>{1, 2, 3} << 360.0
                               << QVector<double>{0.1000814870318523e1, 0.1228178521549917e4, 0.1320554942846706e3};
    }

    void testSetReferences()
    {
        // radau5 at rtol = atol = 1e-8 (HIRES: atol 1e-10, its components are 1e-3): every
        // component within 10·(atol + rtol|ref|) of the reference — the global error of a
        // long stiff run is a small multiple of the local tolerance.
        QFETCH(QStringList, variables);
        QFETCH(QString, rhs);
        QFETCH(QVector<double>, x0);
        QFETCH(double, t1);
        QFETCH(QVector<double>, reference);
        const ExpressionSystem typed(typedDef(variables, rhs));
        QVERIFY2(typed.hasJacobian(), typed.jacobianProblem().c_str());
        const double rtol = 1e-8, atol = variables.size() == 8 ? 1e-10 : 1e-8;
        Vector start(x0.size());
        for (int i = 0; i < x0.size(); ++i)
            start[i] = x0[i];
        Trajectory traj;
        const RunResult result = run(typed, adaptiveDef("radau5", Tolerance::mixed(atol, rtol)), 0, t1, start, traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const Vector end = lastState(traj);
        qInfo().noquote() << QStringLiteral("%1 components: %2 + %3 steps, %4 f, %5 Jacobians")
                                 .arg(variables.size()).arg(result.stats.accepted).arg(result.stats.rejected)
                                 .arg(result.stats.fEvals).arg(result.stats.jacobianEvals);
        for (int i = 0; i < end.size(); ++i) {
            const double allowed = 10 * (atol + rtol * std::abs(reference[i]));
            QVERIFY2(std::abs(end[i] - reference[i]) <= allowed,
                     msg(QStringLiteral("y%1 = %2, reference %3: error %4 > %5")
                             .arg(i + 1).arg(end[i], 0, 'g', 16).arg(reference[i], 0, 'g', 16)
                             .arg(std::abs(end[i] - reference[i])).arg(allowed)));
        }
    }

    void differenceFloorFollowsTheTolerance()
    {
        QCOMPARE(differenceFloor(Tolerance::mixed(1e-10, 1e-6)), 1e-4);
        QCOMPARE(differenceFloor(Tolerance::absolute(1e-6)), 0.0);
        QCOMPARE(Evaluator::differenceIncrement(1e-13, 1e-4), std::sqrt(std::numeric_limits<double>::epsilon()) * 1e-4);
        QCOMPARE(Evaluator::differenceIncrement(-3.0, 1e-4), std::sqrt(std::numeric_limits<double>::epsilon()) * 3);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestJacobians)
#include "test_jacobians.moc"
