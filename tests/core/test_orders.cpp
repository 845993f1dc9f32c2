// Empirical order of every fixed-step method: the global error at t1 against the exact solution,
// over several halvings of h, must fall like h^p with p the method's nominal order
// (METHODS.md §2: halving h halves Euler's error, quarters an order-2 method's, RK4's ÷ 16).

#include "support.h"

#include <QDebug>
#include <QTest>

#include <map>

namespace fieldlab {

using namespace fieldlab::test;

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
        struct Row {
            const char *method;
            const char *newton;
            int order;
            double h0;
        };
        const Row rows[] = {
            {"euler", "full", 1, 0.02},
            {"midpoint", "full", 2, 0.1},
            {"trapezoid", "full", 2, 0.1},
            {"rk4", "full", 4, 0.2},
            {"bs23", "full", 3, 0.2},
            {"dopri5", "full", 5, 0.4},
            {"implicit-euler", "full", 1, 0.02},
            {"implicit-euler", "linearized", 1, 0.02},
            {"implicit-trapezoid", "full", 2, 0.1},
            {"implicit-trapezoid", "linearized", 2, 0.1},
            {"implicit-midpoint", "full", 2, 0.1},
            {"implicit-midpoint", "linearized", 2, 0.1},
        };
        // Two problems: a linear 2-D system with an analytic Jacobian (the damped-spring preset,
        // exact flow exp(A t)), and a typed nonlinear, non-autonomous scalar field with its
        // symbolic Jacobian (so the stage times and the linearised Newton step of
        // the implicit methods are exercised on a genuinely nonlinear f).
        for (const char *problem : {"damped-spring", "logistic"})
            for (const Row &r : rows)
                QTest::newRow(qPrintable(QStringLiteral("%1 %2 %3").arg(problem, r.method, r.newton)))
                    << QString::fromLatin1(problem) << QString::fromLatin1(r.method)
                    << QString::fromLatin1(r.newton) << r.order << r.h0;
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
        QCOMPARE(info->order, order);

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

        std::vector<double> hs, errors;
        for (int k = 0; k < 5; ++k) {
            const double h = h0 / double(1 << k);
            Trajectory trajectory;
            const RunResult result = run(*system, fixedDef(method, h, newtonMode(newton)), 0, t1, x0, trajectory);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            hs.push_back(h);
            errors.push_back((lastState(trajectory) - reference).norm());
        }
        const double slope = logLogSlope(hs, errors);
        std::vector<double> local;
        for (std::size_t i = 1; i < errors.size(); ++i)
            local.push_back(std::log2(errors[i - 1] / errors[i]));

        const QString key = QStringLiteral("%1 (%2)").arg(method, newton);
        if (m_table.count(key) == 0)
            m_rowOrder.push_back(key);
        (problem == QLatin1String("damped-spring") ? m_table[key].dampedSpring : m_table[key].logistic) = slope;

        QVERIFY2(std::abs(slope - order) <= 0.2,
                 msg(QStringLiteral("%1 on %2: measured order %3, nominal %4 (±0.2); errors %5 for h = %6 …/16; "
                                    "per-halving orders %7")
                         .arg(key, problem)
                         .arg(slope, 0, 'f', 3)
                         .arg(order)
                         .arg(list(errors))
                         .arg(h0)
                         .arg(list(local, 2))));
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
