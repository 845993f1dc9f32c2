// The integrators panel's stability warning comes from every run's own per-step check, the
// Analysis dock closed: Stiff drift's Euler at h = 0.0021 (|1 − 2.1| = 1.1 > 1) carries the ⚠ and
// its tooltip names t = 0 and λ = −1000; Euler at 0.0019 does not; dopri5 is held at its limit
// by its error control and is not flagged; Arenstorf's accurate dopri5 is not flagged, its tooltip
// says the problem itself grows. The Stability tab shows hλ of the step at the animation time
// (−2.1 at t = 0.001), with the run's other steps as a trail, and moves as the time does.

#include "ui_support.h"

#include "widgets/analysis_dock.h"
#include "widgets/integrators_panel.h"
#include "widgets/plots/stability_region_plot.h"

#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

namespace fieldlab {

using namespace testing;

class TestStabilityWarning : public QObject {
    Q_OBJECT

    static int statusColumn(const QTableWidget &table) { return columnNamed(table, QStringLiteral("Status")); }

    /// The number after "name = " in text (NaN when there is none).
    static double numberAfter(const QString &text, const QString &name)
    {
        const QRegularExpression pattern(QRegularExpression::escape(name + " = ") + "([−-]?[0-9.e+-]+)");
        const QRegularExpressionMatch match = pattern.match(text);
        return match.hasMatch() ? match.captured(1).replace(QStringLiteral("−"), QStringLiteral("-")).toDouble() : NAN;
    }

    /// A window showing the lesson file, its runs done, the Analysis dock never opened.
    static void openLesson(MainWindow &window, const QString &file)
    {
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY2(window.openScene(file, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        QVERIFY(!window.findChild<AnalysisDock *>()->isVisible());
    }

private slots:
    void rowsAreFlaggedWithoutTheDock_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("row");
        QTest::addColumn<bool>("flagged");
        QTest::addColumn<QString>("says"); // what the tooltip must say
        QTest::newRow("stiff drift euler h = 0.0019") << ":/scenes/03-stiff-drift.json" << 0 << false << "";
        QTest::newRow("stiff drift euler h = 0.0021") << ":/scenes/03-stiff-drift.json" << 1 << true << "Unstable steps";
        QTest::newRow("stiff drift implicit-euler") << ":/scenes/03-stiff-drift.json" << 2 << false << "";
        QTest::newRow("stiff drift dopri5") << ":/scenes/03-stiff-drift.json" << 3 << false << "held at the stability limit";
        QTest::newRow("arenstorf dopri5") << ":/scenes/10-arenstorf.json" << 1 << false << "The problem itself grows here";
    }

    void rowsAreFlaggedWithoutTheDock()
    {
        QFETCH(QString, file);
        QFETCH(int, row);
        QFETCH(bool, flagged);
        QFETCH(QString, says);
        MainWindow window;
        openLesson(window, file);
        IntegratorsPanel *panel = window.integratorsPanel();
        QTableWidget *table = panel->table();
        const int status = statusColumn(*table);
        QVERIFY(status >= 0);
        const QString text = table->item(row, status)->text();
        const QString tip = table->item(row, status)->toolTip();
        QCOMPARE(panel->hasStabilityWarning(row), flagged);
        QCOMPARE(text.endsWith(QStringLiteral(" ⚠")), flagged);
        QCOMPARE(panel->stabilityNote(row), tip);
        QVERIFY2(tip.contains(says), qPrintable(tip));
        if (!flagged)
            QVERIFY2(!tip.contains(QStringLiteral("Unstable")), qPrintable(tip));
        if (flagged) {
            // When |R(hλ)| > 1 first held, and for which λ: t = 0, λ = −1000 (±1 %), |R| = 1.1.
            QCOMPARE(numberAfter(tip, QStringLiteral("from t")), 0.0);
            const double lambda = numberAfter(tip, QStringLiteral("λ"));
            QVERIFY2(std::abs(lambda + 1000) <= 10, qPrintable(tip));
            QVERIFY2(std::abs(numberAfter(tip, QStringLiteral("|R(hλ)|")) - 1.1) < 1e-3, qPrintable(tip));
        }
        // A statistics refresh keeps what the checks found.
        panel->showStatistics(window.scene(), *window.engine());
        QCOMPARE(table->item(row, status)->text(), text);
        QCOMPARE(table->item(row, status)->toolTip(), tip);
    }

    void stabilityTabFollowsTheAnimationTime()
    {
        MainWindow window;
        openLesson(window, QStringLiteral(":/scenes/03-stiff-drift.json"));
        auto *dock = window.findChild<AnalysisDock *>();
        dock->show();
        dock->setCurrentTab(AnalysisDock::StabilityTab);
        StabilityRegionPlot *plot = dock->stabilityPlot();
        auto pointsAt = [&](int integrator, double t) {
            dock->setSelectedIntegrator(integrator);
            dock->setAnimationTime(t);
        };
        // Euler at h = 0.0021, t = 0.001: the first step's hλ = 0.0021 · (0, −1000) = 0 and −2.1.
        pointsAt(1, 0.001);
        QTRY_VERIFY_WITH_TIMEOUT(plot->method() == "euler" && plot->points().size() == 2 && !plot->trail().empty(),
                                 kComputeTimeoutMs);
        double mostNegative = 0;
        for (Complex z : plot->points())
            mostNegative = std::min(mostNegative, z.real());
        QVERIFY2(std::abs(mostNegative + 2.1) <= 0.02 * 2.1, qPrintable(QString::number(mostNegative)));
        QVERIFY(plot->anyOutside());
        // dopri5's steps grow from its first: its hλ at t = 0.3 is far from the one at t = 0.0001.
        pointsAt(3, 0.0001);
        QTRY_VERIFY_WITH_TIMEOUT(plot->method() == "dopri5", kComputeTimeoutMs);
        auto stiffest = [&] {
            double z = 0;
            for (Complex p : plot->points())
                z = std::min(z, p.real());
            return z;
        };
        const double early = stiffest();
        pointsAt(3, 0.3);
        const double later = stiffest();
        QVERIFY2(early > -1.0 && later < -2.0, qPrintable(QString("%1 then %2").arg(early).arg(later)));
        QVERIFY(plot->trail().size() > 100);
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
        QVERIFY(!panel->hasStabilityWarning(-1));
        QVERIFY(!panel->hasStabilityWarning(99));
        QVERIFY(panel->stabilityNote(-1).isEmpty());
        QVERIFY(panel->stabilityNote(99).isEmpty());
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestStabilityWarning)
#include "test_stability_warning.moc"
