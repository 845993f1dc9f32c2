// The empirical order of a sweep (order_fit.h) never states a false one: on gallery scenes where
// nothing converges (Stiff drift) or converges late (Arenstorf) and on fields of our own with closed
// forms, every fitted order is the method's nominal one within kOrderTolerance, or there is none;
// synthetic sweeps with known errors show each exclusion (diverged, large, at the reference, at
// round-off) and the stretch's choice; the reference's own error estimate is compared with its
// true error against the closed form, computed here.

#include "fieldlab/expression_system.h"
#include "fieldlab/methods.h"
#include "fieldlab/order_fit.h"
#include "fieldlab/presets.h"
#include "fieldlab/reference_solution.h"
#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/work_precision.h"

#include <QDebug>
#include <QTest>

#include <cmath>
#include <functional>
#include <limits>

namespace fieldlab {

namespace {

/// How far a fitted order may be from the nominal one (the rule: ±0.3).
constexpr double kOrderTolerance = 0.3;

std::unique_ptr<System> typed(const std::vector<std::string> &variables, const std::vector<std::string> &rhs)
{
    ExpressionDef def;
    def.variables = variables;
    def.rhs = rhs;
    return std::make_unique<ExpressionSystem>(def);
}

Vector vec(std::initializer_list<double> values)
{
    Vector v(Eigen::Index(values.size()));
    Eigen::Index i = 0;
    for (double x : values)
        v[i++] = x;
    return v;
}

WorkPrecisionMethod named(const std::string &name)
{
    WorkPrecisionMethod m;
    m.solver = defaultSolverDef();
    m.solver.method = name;
    m.solver.adaptive = adaptiveByDefault(*findMethod(name));
    if (m.solver.adaptive)
        m.solver.h = 0;
    return m;
}

/// A synthetic point: fixed step h, error e, n steps.
WorkPrecisionPoint point(double h, double e, std::int64_t steps = 100)
{
    WorkPrecisionPoint p;
    p.method = "rk4";
    p.parameter = h;
    p.finalError = p.maxError = e;
    p.accepted = steps;
    p.fEvals = 4 * steps;
    return p;
}

using Errors = std::vector<double>;

} // namespace

class TestOrderFit : public QObject {
    Q_OBJECT

    /// Every method's fit on result is nominal ± kOrderTolerance, or none.
    static void checkHonest(const WorkPrecisionResult &result, const QString &what)
    {
        for (const OrderFit &fit : fitOrders(result)) {
            qInfo().noquote() << what << QString::fromStdString(fit.method)
                              << (fit.asymptotic ? QString::number(fit.order, 'f', 3) : QString("none"))
                              << "over" << fit.pointsUsed << "of" << fit.points.size() << "points";
            QVERIFY(fit.nominalOrder > 0);
            if (fit.asymptotic) {
                QVERIFY2(std::abs(fit.order - fit.nominalOrder) <= kOrderTolerance,
                         qPrintable(QString("%1 %2: %3").arg(what, QString::fromStdString(fit.method)).arg(fit.order)));
                QVERIFY(fit.pointsUsed >= kMinimumStretch);
            } else {
                QVERIFY(std::isnan(fit.order));
                QCOMPARE(fit.pointsUsed, 0);
            }
            for (std::size_t k = 0; k < fit.points.size(); ++k) {
                const WorkPrecisionPoint &p = result.points[std::size_t(fit.points[k])];
                // No point at the reference's accuracy, failed or diverged is ever fitted.
                if (fit.verdicts[k] == FitVerdict::Used) {
                    QVERIFY(p.ok());
                    QVERIFY(p.finalError > kReferenceMargin * result.referenceFinalError);
                    QVERIFY(p.finalError <= kSmallErrorFactor * (1 + result.solutionScale));
                }
            }
        }
    }

private slots:
    void galleryScenes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QStringList>("methods"); // empty: the scene's integrators
        QTest::newRow("stiff drift") << "03-stiff-drift.json" << QStringList();
        QTest::newRow("stiff drift, explicit") << "03-stiff-drift.json" << QStringList{"euler", "midpoint", "rk4"};
        QTest::newRow("arenstorf") << "10-arenstorf.json" << QStringList();
        QTest::newRow("arenstorf, euler and midpoint") << "10-arenstorf.json" << QStringList{"euler", "midpoint"};
    }
    void galleryScenes()
    {
        QFETCH(QString, file);
        QFETCH(QStringList, methods);
        Scene scene;
        try {
            scene = loadSceneFile(FIELDLAB_SCENES_DIR "/" + file.toStdString());
        } catch (const std::exception &e) {
            QFAIL(e.what());
        }
        const auto system = buildSystem(scene.field);
        const std::vector<std::vector<double>> states = initialStates(scene);
        const std::vector<double> &x0 = states.front();
        const InitialValueProblem ivp{scene.time.t0, scene.time.t1,
                                      Eigen::Map<const Vector>(x0.data(), Eigen::Index(x0.size()))};
        WorkPrecisionDef def;
        if (methods.isEmpty()) {
            for (const IntegratorDef &integrator : scene.integrators)
                def.methods.push_back({integrator.solver, sweepAround(integrator.solver)});
        } else {
            for (const QString &m : methods)
                def.methods.push_back(named(m.toStdString()));
        }
        const WorkPrecisionResult result = runWorkPrecision(*system, ivp, def);
        QVERIFY(result.referenceOk);
        checkHonest(result, file);
        if (file.startsWith("03")) // Stiff drift: nothing in it shows an order (errors at round-off)
            for (const OrderFit &fit : fitOrders(result))
                QVERIFY2(!fit.asymptotic, fit.method.c_str());
    }

    void fieldsWithClosedForms_data()
    {
        QTest::addColumn<QStringList>("variables");
        QTest::addColumn<QStringList>("rhs");
        QTest::addColumn<QVector<double>>("x0");
        QTest::addColumn<double>("t1");
        // x = exp(−t²); logistic x = 1/(1 + 9e^(−t)); x'' = −4x: (cos 2t, −2 sin 2t);
        // x' = x² from 1/2 blows up at t = 2: on [0, 1.9] x = 1/(2 − t) grows to 10.
        QTest::newRow("gaussian") << QStringList{"x"} << QStringList{"-2*t*x"} << QVector<double>{1} << 2.0;
        QTest::newRow("logistic") << QStringList{"x"} << QStringList{"x*(1-x)"} << QVector<double>{0.1} << 6.0;
        QTest::newRow("oscillator") << QStringList{"x", "v"} << QStringList{"v", "-4*x"} << QVector<double>{1, 0} << 5.0;
        QTest::newRow("near blow-up") << QStringList{"x"} << QStringList{"x^2"} << QVector<double>{0.5} << 1.9;
    }
    void fieldsWithClosedForms()
    {
        QFETCH(QStringList, variables);
        QFETCH(QStringList, rhs);
        QFETCH(QVector<double>, x0);
        QFETCH(double, t1);
        std::vector<std::string> vars, fs;
        for (const QString &v : variables)
            vars.push_back(v.toStdString());
        for (const QString &f : rhs)
            fs.push_back(f.toStdString());
        const auto system = typed(vars, fs);
        WorkPrecisionDef def;
        for (const char *m : {"euler", "midpoint", "rk3", "rk4", "implicit-euler", "implicit-midpoint", "bs23",
                              "dopri5", "radau5"})
            def.methods.push_back(named(m));
        const WorkPrecisionResult result =
            runWorkPrecision(*system, {0, t1, Eigen::Map<const Vector>(x0.data(), x0.size())}, def);
        QVERIFY(result.referenceOk);
        checkHonest(result, QTest::currentDataTag());
        // The fixed-step methods do converge here: each shows its order.
        for (const OrderFit &fit : fitOrders(result))
            if (!fit.adaptive)
                QVERIFY2(fit.asymptotic, fit.method.c_str());
    }

    // The case: dopri5 at 1e-10 is off by 2e-11 at t = 2; rk4's finest points were
    // misread and its slope said 3.88.
    void gaussianRk4WithinATenth()
    {
        const auto system = typed({"x"}, {"-2*t*x"});
        WorkPrecisionDef def;
        def.methods = {named("rk4")};
        const WorkPrecisionResult result = runWorkPrecision(*system, {0, 2, vec({1})}, def);
        const OrderFit fit = fitOrder(result, 0);
        qInfo() << "rk4 on -2tx:" << fit.order << "against" << result.reference.c_str() << "estimated error"
                << result.referenceFinalError;
        QVERIFY(fit.asymptotic);
        QVERIFY2(std::abs(fit.order - 4) <= 0.1, qPrintable(QString::number(fit.order)));
    }

    void referenceKnowsItsError_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("tolerance");
        QTest::addColumn<double>("exact"); // x(t1), the closed form
        QTest::newRow("gaussian 1e-10") << "-2*t*x" << 1.0 << 2.0 << 1e-10 << std::exp(-4.0);
        QTest::newRow("gaussian 1e-8") << "-2*t*x" << 1.0 << 2.0 << 1e-8 << std::exp(-4.0);
        QTest::newRow("logistic 1e-10") << "x*(1-x)" << 0.1 << 6.0 << 1e-10 << 1 / (1 + 9 * std::exp(-6.0));
        QTest::newRow("logistic 1e-8") << "x*(1-x)" << 0.1 << 6.0 << 1e-8 << 1 / (1 + 9 * std::exp(-6.0));
        QTest::newRow("blow-up 1e-10") << "x^2" << 0.5 << 1.9 << 1e-10 << 1 / (2 - 1.9);
    }
    void referenceKnowsItsError()
    {
        QFETCH(QString, rhs);
        QFETCH(double, x0);
        QFETCH(double, t1);
        QFETCH(double, tolerance);
        QFETCH(double, exact);
        const auto system = typed({"x"}, {rhs.toStdString()});
        const ReferenceSolution reference = estimatedReference(*system, {0, t1, vec({x0})}, t1 / 100, tolerance).reference;
        QVERIFY(reference.ok);
        QCOMPARE(reference.tolerance, tolerance);
        const double truth = std::abs(reference.trajectory.state(reference.trajectory.size() - 1)[0] - exact);
        qInfo() << rhs << tolerance << "estimated" << reference.finalError << "true" << truth;
        // The estimate is the right size: within a factor 5 either way of the true error (or at
        // round-off when the truth is).
        const double floor = 10 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(exact));
        QVERIFY2(reference.finalError <= 5 * std::max(truth, floor), qPrintable(QString::number(reference.finalError)));
        QVERIFY2(truth <= 5 * reference.finalError, qPrintable(QString::number(truth)));
        QVERIFY(reference.maxError >= reference.finalError);
    }

    void verdicts_data()
    {
        QTest::addColumn<Errors>("errors");       // at h = 2⁻¹ … 2⁻ⁿ, 100·2^k steps
        QTest::addColumn<double>("referenceError");
        QTest::addColumn<QVector<int>>("verdicts"); // FitVerdict per point
        QTest::addColumn<double>("order");          // NaN: none
        const int U = int(FitVerdict::Used), O = int(FitVerdict::OffStretch), D = int(FitVerdict::Diverged),
                  L = int(FitVerdict::LargeError), R = int(FitVerdict::AtReference),
                  F = int(FitVerdict::AtRoundoff);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        auto power = [](double c, int p, int n) {
            Errors e;
            for (int k = 1; k <= n; ++k)
                e.push_back(c * std::pow(0.5, p * k));
            return e;
        };
        QTest::newRow("clean order 3") << power(1e-2, 3, 6) << 0.0 << QVector<int>{U, U, U, U, U, U} << 3.0;
        QTest::newRow("three points only") << power(1e-2, 3, 3) << 0.0 << QVector<int>{O, O, O} << nan;
        // Stiff drift's euler: 1e102 and 1e112 diverged, then round-off.
        QTest::newRow("diverged then round-off") << Errors{7.8e102, 1.6e112, 5.8e-15, 6.2e-15, 6.7e-15}
                                                 << 0.0 << QVector<int>{D, D, F, F, F} << nan;
        // Arenstorf's rk4 at h ≥ 0.00125: errors of the solution's size with slopes about 0.45.
        QTest::newRow("large errors agree") << Errors{2.75, 2.03, 1.48, 1.09, 0.80} << 0.0
                                            << QVector<int>{L, L, L, L, L} << nan;
        // The finest two within 10 × the reference's 1e-11: left out, the rest fitted.
        QTest::newRow("at the reference") << Errors{1e-4, 1.25e-5, 1.5625e-6, 1.953125e-7, 9e-11, 2e-11}
                                          << 1e-11 << QVector<int>{U, U, U, U, R, R} << 3.0;
        // Preasymptotic slopes 5.0, 4.3 then 4.0, 4.0, 4.0: the stretch is the agreeing end.
        QTest::newRow("preasymptotic start")
            << Errors{1e-2, 1e-2 / 32, 1e-2 / 32 / std::pow(2, 4.3), 1e-2 / 32 / std::pow(2, 8.3),
                      1e-2 / 32 / std::pow(2, 12.3), 1e-2 / 32 / std::pow(2, 16.3)}
            << 0.0 << QVector<int>{O, O, U, U, U, U} << 4.0;
        // Slopes that drift (1, 2, 3, 4): never two within 0.1, no order.
        QTest::newRow("drifting slopes") << Errors{1e-2, 5e-3, 1.25e-3, 1.5625e-4, 9.765625e-6} << 0.0
                                         << QVector<int>{O, O, O, O, O} << nan;
    }
    void verdicts()
    {
        QFETCH(Errors, errors);
        QFETCH(double, referenceError);
        QFETCH(QVector<int>, verdicts);
        QFETCH(double, order);
        WorkPrecisionResult result;
        result.referenceFinalError = referenceError;
        result.solutionScale = 1;
        for (std::size_t k = 0; k < errors.size(); ++k)
            result.points.push_back(point(std::pow(0.5, double(k + 1)), errors[k], 100 << k));
        const OrderFit fit = fitOrder(result, 0);
        QCOMPARE(fit.nominalOrder, 4);
        QCOMPARE(int(fit.verdicts.size()), verdicts.size());
        for (int k = 0; k < verdicts.size(); ++k)
            QVERIFY2(int(fit.verdicts[std::size_t(k)]) == verdicts[k],
                     qPrintable(QString("point %1: %2").arg(k).arg(fitVerdictText(fit.verdicts[std::size_t(k)]))));
        QCOMPARE(fit.asymptotic, !std::isnan(order));
        if (fit.asymptotic) {
            QVERIFY2(std::abs(fit.order - order) < 1e-3, qPrintable(QString::number(fit.order)));
            // The line passes through the fitted points' errors and spans exactly the stretch.
            QCOMPARE(fit.coarsestUsed, int(verdicts.indexOf(int(FitVerdict::Used))));
            QCOMPARE(fit.finestUsed, int(verdicts.lastIndexOf(int(FitVerdict::Used))));
            const WorkPrecisionPoint &p = result.points[std::size_t(fit.finestUsed)];
            QVERIFY(std::abs(fit.fittedError(p) / p.finalError - 1) < 1e-2);
        }
    }

    // A point's work: n per f evaluation, n² per Jacobian, n³/3 per LU.
    void pointWorkCountsComponents()
    {
        WorkPrecisionPoint p;
        p.fEvals = 10;
        p.jacobianEvals = 2;
        p.luDecompositions = 3;
        QCOMPARE(pointWork(p, 6), 6.0 * 10 + 36 * 2 + 216.0 / 3 * 3);
        QCOMPARE(pointWork(p, 1), 10.0 + 2 + 1);
    }

    // The sweep goes on past its last value until the order shows, and no further.
    void sweepExtendsUntilTheOrderShows()
    {
        // Arenstorf's rk4 from the scene's h = 0.01: six points say nothing; the extension halves
        // h until the fit has its four points. Work: 4 components an f evaluation, 4 per stage.
        auto system = makePreset("arenstorf");
        WorkPrecisionDef def;
        WorkPrecisionMethod rk4 = named("rk4");
        rk4.solver.h = 0.01;
        rk4.sweep = sweepAround(rk4.solver);
        def.methods = {rk4};
        const WorkPrecisionResult result =
            runWorkPrecision(*system, {0, 17.065216560157964, vec({0.994, 0, 0, -2.0015851063790824})}, def);
        const OrderFit fit = fitOrder(result, 0);
        QVERIFY(int(result.points.size()) > 6);
        QVERIFY(int(result.points.size()) <= def.maxPoints);
        QVERIFY(fit.asymptotic);
        QCOMPARE(fit.finestUsed, int(result.points.size()) - 1); // it stopped as soon as the order showed
        double spent = 0;
        for (const WorkPrecisionPoint &p : result.points)
            spent += pointWork(p, 4);
        QVERIFY(spent <= def.workBudget);
        // A budget too small for that: the sweep stops within it and says "none".
        def.workBudget = 800000;
        const WorkPrecisionResult small =
            runWorkPrecision(*system, {0, 17.065216560157964, vec({0.994, 0, 0, -2.0015851063790824})}, def);
        spent = 0;
        for (const WorkPrecisionPoint &p : small.points)
            spent += pointWork(p, 4);
        QVERIFY(spent <= def.workBudget);
        QVERIFY(!fitOrder(small, 0).asymptotic);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestOrderFit)
#include "test_order_fit.moc"
