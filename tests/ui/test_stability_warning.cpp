// The integrators panel's stability warning: a row whose hλ leaves the method's region is marked
// (⚠ and a tooltip) and stays marked across statistics refreshes until the analysis clears it;
// selecting a row names it to the analysis dock. In the window the dock's signal reaches the panel.

#include "ui_support.h"

#include "widgets/analysis_dock.h"
#include "widgets/integrators_panel.h"

#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

namespace fieldlab {

using namespace testing;

class TestStabilityWarning : public QObject {
    Q_OBJECT

    static int statusColumn(const QTableWidget &table) { return columnNamed(table, QStringLiteral("Status")); }

private slots:
    void warningMarksTheRow_data()
    {
        QTest::addColumn<int>("row");
        QTest::newRow("first") << 0;
        QTest::newRow("last") << 3;
    }

    void warningMarksTheRow()
    {
        QFETCH(int, row);
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        IntegratorsPanel *panel = window.integratorsPanel();
        QTableWidget *table = panel->table();
        const int status = statusColumn(*table);
        QVERIFY(status >= 0);
        const QString before = table->item(row, status)->text();
        QVERIFY(!before.contains(QStringLiteral("⚠")));

        // As the analysis dock says it (its signal is connected to the panel).
        auto *dock = window.findChild<AnalysisDock *>();
        QVERIFY(dock != nullptr);
        emit dock->stabilityWarningChanged(row, true);
        QVERIFY(panel->hasStabilityWarning(row));
        QCOMPARE(table->item(row, status)->text(), before + QStringLiteral(" ⚠"));
        QVERIFY2(table->item(row, status)->toolTip().contains(QStringLiteral("stability")),
                 qPrintable(table->item(row, status)->toolTip()));
        for (int other = 0; other < table->rowCount(); ++other)
            if (other != row)
                QVERIFY(!panel->hasStabilityWarning(other));
        // A statistics refresh keeps the mark.
        panel->showStatistics(window.scene(), *window.engine());
        QCOMPARE(table->item(row, status)->text(), before + QStringLiteral(" ⚠"));
        // Cleared by the analysis, it goes.
        emit dock->stabilityWarningChanged(row, false);
        QVERIFY(!panel->hasStabilityWarning(row));
        QCOMPARE(table->item(row, status)->text(), before);
        QVERIFY(table->item(row, status)->toolTip().isEmpty());
    }

    void selectingARowNamesIt()
    {
        MainWindow window;
        IntegratorsPanel *panel = window.integratorsPanel();
        QSignalSpy selected(panel, &IntegratorsPanel::integratorSelected);
        panel->table()->setCurrentCell(2, 0);
        QCOMPARE(selected.count(), 1);
        QCOMPARE(selected.first().first().toInt(), 2);
    }

    void badRowsAreIgnored()
    {
        MainWindow window;
        IntegratorsPanel *panel = window.integratorsPanel();
        panel->showStabilityWarning(-1, true);
        panel->showStabilityWarning(99, true);
        for (int row = 0; row < panel->table()->rowCount(); ++row)
            QVERIFY(!panel->hasStabilityWarning(row));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestStabilityWarning)
#include "test_stability_warning.moc"
