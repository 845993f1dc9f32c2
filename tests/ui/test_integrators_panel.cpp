// The integrators panel picks a method's mode by the rule of the scene files and the CLI (issue 15,
// "the same defaults everywhere"): a row switched to bs23, dopri5 or radau5 becomes adaptive, one
// switched to any other method steps at a fixed h (the h shown when the run had chosen its own
// first step); the Adaptive box shows the mode, and toggling it alone keeps the method.

#include "ui_support.h"

#include "widgets/integrators_panel.h"

#include "fieldlab/solver_def.h"

#include <QCheckBox>
#include <QComboBox>
#include <QTableWidget>
#include <QTest>

#include <vector>

namespace fieldlab {

using namespace testing;

class TestIntegratorsPanel : public QObject {
    Q_OBJECT

private slots:
    void pickedMethodTakesItsDefaultMode_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<bool>("fromAdaptive");
        QTest::addColumn<double>("fromH");
        QTest::addColumn<QString>("to");
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("h");
        QTest::newRow("rk4 to dopri5: adaptive, h the first try") << "rk4" << false << 0.05 << "dopri5" << true << 0.05;
        QTest::newRow("rk4 to bs23: adaptive") << "rk4" << false << 0.05 << "bs23" << true << 0.05;
        QTest::newRow("euler to radau5: adaptive") << "euler" << false << 0.1 << "radau5" << true << 0.1;
        QTest::newRow("dopri5 automatic to rk4: fixed at the h shown") << "dopri5" << true << 0.0 << "rk4" << false << 0.01;
        QTest::newRow("dopri5 to euler: fixed at its h") << "dopri5" << true << 0.05 << "euler" << false << 0.05;
        QTest::newRow("rk4 doubling to midpoint: fixed") << "rk4" << true << 0.05 << "midpoint" << false << 0.05;
        QTest::newRow("radau5 to implicit-euler: fixed") << "radau5" << true << 0.0 << "implicit-euler" << false << 0.01;
        QTest::newRow("bs23 fixed to dopri5: adaptive") << "bs23" << false << 0.05 << "dopri5" << true << 0.05;
    }

    void pickedMethodTakesItsDefaultMode()
    {
        QFETCH(QString, from);
        QFETCH(bool, fromAdaptive);
        QFETCH(double, fromH);
        QFETCH(QString, to);
        QFETCH(bool, adaptive);
        QFETCH(double, h);
        IntegratorsPanel panel;
        IntegratorDef row;
        row.solver.method = from.toStdString();
        row.solver.adaptive = fromAdaptive;
        row.solver.h = fromH;
        row.color = "#d55e00";
        panel.setIntegrators({row});
        std::vector<IntegratorDef> edited;
        connect(&panel, &IntegratorsPanel::integratorEdited, this,
                [&edited](int, const IntegratorDef &sent) { edited.push_back(sent); });
        const QTableWidget &table = *panel.table();
        auto *method = qobject_cast<QComboBox *>(table.cellWidget(0, columnNamed(table, QStringLiteral("Method"))));
        auto *box = qobject_cast<QCheckBox *>(table.cellWidget(0, columnNamed(table, QStringLiteral("Adaptive"))));
        QVERIFY(method != nullptr && box != nullptr);
        method->setCurrentText(to);
        QCOMPARE(edited.size(), std::size_t(1));
        const IntegratorDef sent = edited.front();
        QCOMPARE(QString::fromStdString(sent.solver.method), to);
        QCOMPARE(sent.solver.adaptive, adaptive);
        QCOMPARE(sent.solver.h, h);
        QCOMPARE(box->isChecked(), adaptive);
        QVERIFY2(!validateSolverDef(sent.solver), validateSolverDef(sent.solver).value_or("").c_str());
    }

    void toggledBoxKeepsTheMethod()
    {
        IntegratorsPanel panel;
        IntegratorDef row;
        row.solver.method = "dopri5";
        row.solver.adaptive = true;
        row.solver.h = 0.05;
        panel.setIntegrators({row});
        std::vector<IntegratorDef> edited;
        connect(&panel, &IntegratorsPanel::integratorEdited, this,
                [&edited](int, const IntegratorDef &sent) { edited.push_back(sent); });
        const QTableWidget &table = *panel.table();
        auto *box = qobject_cast<QCheckBox *>(table.cellWidget(0, columnNamed(table, QStringLiteral("Adaptive"))));
        box->setChecked(false); // dopri5 at a fixed step: asked for, kept
        QCOMPARE(edited.size(), std::size_t(1));
        const IntegratorDef sent = edited.front();
        QCOMPARE(sent.solver.method, std::string("dopri5"));
        QVERIFY(!sent.solver.adaptive);
        QCOMPARE(sent.solver.h, 0.05);
        QVERIFY(!box->isChecked());
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestIntegratorsPanel)
#include "test_integrators_panel.moc"
