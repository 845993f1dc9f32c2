// Empirical order of every fixed-step method: the global error at t1 against the exact solution,
// over several halvings of h, must fall like h^p with p the method's nominal order
// (METHODS.md §2: halving h halves Euler's error, quarters an order-2 method's, RK4's ÷ 16).

#include "support.h"

#include "method_theory.h"

#include "fieldlab/explicit_rk.h"
#include "fieldlab/method_registry.h"

#include <QDebug>
#include <QTest>

#include <map>

namespace fieldlab {

using namespace fieldlab::testing;

class TestOrders : public QObject {
    Q_OBJECT

private:
    struct Measured {
        double dampedSpring = NAN;
        double logistic = NAN;
    };
    // Measured slopes, keyed "method (newton)", printed as one table at the end.
    std::map<QString, Measured> m_table;
    std::vector<QString> m_rowOrder;

private slots:
    void empiricalOrder_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("h0");

        // h0 is the largest step of five (h0, h0/2, … h0/16). It is chosen per method so that the
        // five errors sit in the asymptotic range: small enough that the next term of the error
        // expansion is negligible, large enough that round-off (~1e-15 per step) stays ≥ 100×
        // below the smallest error. Dormand–Prince has tiny principal error constants, so it needs
        // the largest h0 (METHODS.md's "dopri5: larger h").
        // Every method of the catalogue with a fixed-step mode (the implicit ones in both Newton
        // modes); the order and h0 are its row of method_theory.h.
        struct Row {
            std::string method;
            const char *newton;
            int order;
            double h0;
        };
        std::vector<Row> rows;
        for (const MethodInfo &info : methodCatalog()) {
            if (info.adaptiveOnly)
                continue;
            const testing::MethodTheory *theory = testing::methodTheory(info.name);
            QVERIFY2(theory != nullptr, qPrintable(QStringLiteral("%1: no row in method_theory.h")
                                                       .arg(QString::fromStdString(info.name))));
            for (const char *newton : {"full", "linearized"})
                if (info.solvesByNewton() || newton == std::string("full"))
                    rows.push_back({info.name, newton, theory->order, theory->orderH0});
        }
        // Two problems: a linear 2-D system with an analytic Jacobian (the damped-spring preset,
        // exact flow exp(A t)), and a typed nonlinear, non-autonomous scalar field with its
        // symbolic Jacobian (so the stage times and the linearised Newton step of
        // the implicit methods are exercised on a genuinely nonlinear f).
        // A method of X = (x, v) runs on the damped spring only (logistic is first order): its
        // order on a problem of x'' = a(x) and another closed form are test_geometric's.
        // gauss4's single linearised Newton step is a W-method of order 2 on a nonlinear field
        // (test_geometric); on the linear damped spring it is the collocation's 4.
        for (const char *problem : {"damped-spring", "logistic"})
            for (const Row &r : rows)
                // dop853 on logistic: from pre-asymptotic (9.5 a halving at h = 1) to round-off
                // (2e-16 at h = 1/16) with no range of order 8 between; test_dop853 measures its
                // order on the harmonic oscillator and the damped spring.
                if ((problem == std::string("damped-spring") || !findMethod(r.method)->secondOrder) &&
                    !(problem == std::string("logistic") && r.method == "dop853"))
                    QTest::newRow(qPrintable(QStringLiteral("%1 %2 %3").arg(problem, QString::fromStdString(r.method), r.newton)))
                        << QString::fromLatin1(problem) << QString::fromStdString(r.method)
                        << QString::fromLatin1(r.newton)
                        << (r.method == "gauss4" && r.newton == std::string("linearized") && problem == std::string("logistic")
                                ? 2
                                : r.order)
                        << r.h0;
    }

    void empiricalOrder()
    {
        QFETCH(QString, problem);
        QFETCH(QString, method);
        QFETCH(QString, newton);
        QFETCH(int, order);
        QFETCH(double, h0);

        // The catalogue must claim the order we are about to measure.
        const MethodInfo *info = findMethod(method.toStdString());
        QVERIFY(info != nullptr);
        QVERIFY(info->order == order || (method == QLatin1String("gauss4") && newton == QLatin1String("linearized")));

        std::unique_ptr<System> system;
        Vector x0;
        double t1;
        if (problem == QLatin1String("damped-spring")) {
            system = makePreset("damped-spring"); // k = 1, c = 0.5, m = 1: underdamped
            x0 = vec({1, 0});
            t1 = 4;
        } else {
            system = logisticField();
            x0 = vec({0.001});
            t1 = 8;
        }
        const Vector reference = exact(*system, 0, x0, t1);

        const int steps = testing::methodTheory(method.toStdString())->orderSteps;
        const OrderMeasurement measured =
            measureOrder(*system, method.toStdString(), newtonMode(newton), h0, t1, x0, reference, steps);
        QVERIFY2(measured.failure.empty(), measured.failure.c_str());
        const std::vector<double> &errors = measured.errors;
        const double slope = measured.slope;
        std::vector<double> local;
        for (std::size_t i = 1; i < errors.size(); ++i)
            local.push_back(std::log2(errors[i - 1] / errors[i]));

        const QString key = QStringLiteral("%1 (%2)").arg(method, newton);
        if (m_table.count(key) == 0)
            m_rowOrder.push_back(key);
        (problem == QLatin1String("damped-spring") ? m_table[key].dampedSpring : m_table[key].logistic) = slope;

        QVERIFY2(std::abs(slope - order) <= 0.2,
                 msg(QStringLiteral("%1 on %2: measured order %3, nominal %4 (±0.2); errors %5 for h = %6 …/%8; "
                                    "per-halving orders %7")
                         .arg(key, problem)
                         .arg(slope, 0, 'f', 3)
                         .arg(order)
                         .arg(list(errors))
                         .arg(h0)
                         .arg(list(local, 2))
                         .arg(1 << (steps - 1))));
    }

    void stepsFollowTheTableau_data()
    {
        QTest::addColumn<QString>("method");
        for (const std::string &m : testing::catalogMethods(
                 [](const MethodInfo &i) { return !i.implicit && !i.secondOrder && i.multistepSteps == 0 && i.minOrder == 0; }))
            QTest::newRow(m.c_str()) << QString::fromStdString(m);
    }

    void stepsFollowTheTableau()
    {
        // Each explicit stepper (RK4's written-out specialisation, the embedded pairs' own code,
        // the generic one and its path for small states) takes the step the registry's tableau
        // says, to rounding: the generic ExplicitRungeKutta over the same tableau, on a 6-D state
        // (past the small-state path) whose first two components are the 2-D state.
        QFETCH(QString, method);
        const MethodEntry *entry = findMethodEntry(method.toStdString());
        QVERIFY(entry != nullptr && entry->tableau.isExplicit());
        ExpressionDef def2, def6;
        def2.variables = {"x", "y"};
        def2.rhs = {"-y + sin(t)*x", "x - y*y/4"};
        def6.variables = {"x", "y", "a", "b", "c", "d"};
        def6.rhs = {"-y + sin(t)*x", "x - y*y/4", "a", "b", "c", "d"};
        const ExpressionSystem small(def2), large(def6);
        RunStats stats;
        Evaluator f2(small, stats), f6(large, stats);
        auto stepper = makeStepper(method.toStdString());
        const RungeKuttaRows rows = RungeKuttaRows::of(entry->tableau);
        ExplicitRungeKutta generic(entry->info, entry->tableau, rows);
        stepper->reset(2);
        generic.reset(6);
        Vector x2 = vec({0.7, -0.3}), x6 = vec({0.7, -0.3, 0, 0, 0, 0}), y2(2), y6(6);
        const double h = 0.05;
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(stepper->step(f2, i * h, x2, h, y2, nullptr), StepCode::Ok);
            stepper->accept();
            QCOMPARE(generic.step(f6, i * h, x6, h, y6, nullptr), StepCode::Ok);
            QVERIFY2((y2 - y6.head(2)).norm() <= 1e-15 * y2.norm(),
                     msg(QStringLiteral("step %1: %2 against the tableau's %3").arg(i).arg(list({y2[0], y2[1]}))
                             .arg(list({y6[0], y6[1]}))));
            x2 = y2;
            x6 = y6;
        }
    }

    void cleanupTestCase()
    {
        // The table of measured orders (least-squares slope of log error vs log h).
        qInfo().noquote() << "measured order: method (newton)      damped-spring  logistic  nominal";
        for (const QString &key : m_rowOrder) {
            const Measured &m = m_table[key];
            const MethodInfo *info = findMethod(key.section(QLatin1Char(' '), 0, 0).toStdString());
            qInfo().noquote() << QStringLiteral("  %1 %2 %3 %4")
                                     .arg(key, -32)
                                     .arg(m.dampedSpring, 13, 'f', 3)
                                     .arg(m.logistic, 9, 'f', 3)
                                     .arg(info ? info->order : 0, 8);
        }
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestOrders)
#include "test_orders.moc"
