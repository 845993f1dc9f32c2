// The integrators panel picks a method's mode by the rule of the scene files and the CLI (issue 15,
// "the same defaults everywhere"): a row switched to bs23, dopri5 or radau5 becomes adaptive, one
// switched to any other method steps at a fixed h (the h shown when the run had chosen its own
// first step); the Adaptive box shows the mode, and toggling it alone keeps the method. The h
// cell's slider is dragged 100 px a decade, and the whole table fits a 1400 px window (issue 13); the
// Tol cell is a logarithmic slider beside an exact entry, each following the other; "End error"
// names the seed it is of.

#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/integrators_panel.h"
#include "widgets/step_size_editor.h"

#include "fieldlab/integrator_style.h"
#include "fieldlab/solver_def.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHeaderView>
#include <QImage>
#include <QLineEdit>
#include <QScrollBar>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>

#include <memory>
#include <vector>

namespace fieldlab {

using namespace testing;

class TestIntegratorsPanel : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_statusWindow; ///< theStatusBarSaysWhereTheRunsEnded's, for all its rows

private slots:
    void cleanupTestCase() { m_statusWindow.reset(); }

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

    void swatchIsTheCurvesColour_data()
    {
        QTest::addColumn<QStringList>("methods");
        QTest::newRow("euler, rk4") << QStringList{"euler", "rk4"};
        QTest::newRow("radau5, dopri5, implicit-euler") << QStringList{"radau5", "dopri5", "implicit-euler"};
    }

    /// The row's swatch, as painted, is the method's colour exactly (not a shaded bevel over it).
    void swatchIsTheCurvesColour()
    {
        QFETCH(QStringList, methods);
        std::vector<IntegratorDef> rows;
        for (const QString &m : methods) {
            IntegratorDef row;
            row.solver.method = m.toStdString();
            row.solver.h = 0.1;
            rows.push_back(row);
        }
        IntegratorsPanel panel;
        panel.setIntegrators(rows);
        panel.resize(1400, 300);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const QTableWidget &table = *panel.table();
        for (int row = 0; row < int(rows.size()); ++row) {
            QWidget *swatch = table.cellWidget(row, columnNamed(table, QStringLiteral("Colour")));
            QVERIFY(swatch != nullptr);
            const QImage image = swatch->grab().toImage();
            const QColor painted = image.pixelColor(image.width() / 2, image.height() / 2);
            QCOMPARE(painted.name(), QString::fromStdString(methodColor(rows[std::size_t(row)].solver.method)));
        }
    }

    void hSliderSpansADecadePer100Pixels()
    {
        IntegratorsPanel panel;
        IntegratorDef fixed, adaptive;
        fixed.solver.method = "rk4";
        fixed.solver.h = 0.05;
        adaptive.solver.method = "dopri5";
        adaptive.solver.adaptive = true;
        panel.setIntegrators({fixed, adaptive});
        panel.show(); // the panel's default size
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const QTableWidget &table = *panel.table();
        for (int row = 0; row < 2; ++row) {
            auto *h = qobject_cast<StepSizeEditor *>(table.cellWidget(row, columnNamed(table, QStringLiteral("h"))));
            auto *tol = qobject_cast<StepSizeEditor *>(table.cellWidget(row, columnNamed(table, QStringLiteral("Tolerance"))));
            QVERIFY(h != nullptr && tol != nullptr);
            QVERIFY2(h->pixelsPerDecade() >= StepSizeEditor::kPixelsPerDecade,
                     qPrintable(QStringLiteral("row %1: h slider %2 px a decade (%3 px wide)").arg(row).arg(h->pixelsPerDecade()).arg(h->slider()->width())));
            QVERIFY2(tol->pixelsPerDecade() >= StepSizeEditor::kTolerancePixelsPerDecade,
                     qPrintable(QStringLiteral("row %1: tolerance slider %2 px a decade").arg(row).arg(tol->pixelsPerDecade())));
            QCOMPARE(tol->isEnabled(), row == 1); // a tolerance only for the adaptive row
        }
    }

    void tableFitsTheWindow_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<QSize>("size");
        QTest::newRow("Euler spiral at 1400 × 900") << QStringLiteral(":/scenes/01-euler-spiral.json") << QSize(1400, 900);
        QTest::newRow("stiff drift at 1400 × 900") << QStringLiteral(":/scenes/03-stiff-drift.json") << QSize(1400, 900);
        QTest::newRow("pendulum at 1400 × 900") << QStringLiteral(":/scenes/06-pendulum.json") << QSize(1400, 900);
    }

    void tableFitsTheWindow()
    {
        QFETCH(QString, scene);
        QFETCH(QSize, size);
        std::unique_ptr<MainWindow> window;
        QVERIFY(showWindow(window, {size, QString()}));
        QString error;
        QVERIFY2(window->openScene(scene, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window->engine(), window->scene()), kComputeTimeoutMs);
        QTableWidget *table = window->integratorsPanel()->table();
        QCoreApplication::processEvents();
        const int last = table->columnCount() - 1;
        const QHeaderView *header = table->horizontalHeader();
        const int right = header->sectionPosition(last) + header->sectionSize(last);
        // Every column, the last ("End error") too, inside the table's view: no horizontal scrolling.
        QVERIFY2(right <= table->viewport()->width() && !table->horizontalScrollBar()->isVisible(),
                 qPrintable(QStringLiteral("the columns end at %1 px, the table shows %2 px (scroll bar %3)")
                                .arg(right).arg(table->viewport()->width()).arg(table->horizontalScrollBar()->isVisible())));
        // And a drag on the h slider still moves a decade per 100 px.
        for (int row = 0; row < table->rowCount(); ++row) {
            auto *h = qobject_cast<StepSizeEditor *>(table->cellWidget(row, columnNamed(*table, QStringLiteral("h"))));
            QVERIFY(h != nullptr);
            QCOMPARE(h->pixelsPerDecade(), double(StepSizeEditor::kPixelsPerDecade));
        }
    }

    /// The Status cell of a row switched off says "off" once the runs are in, not "…" (a run on its
    /// way: none comes for it), and the row left on says how its runs ended.
    void aRowSwitchedOffSaysOff()
    {
        std::unique_ptr<MainWindow> window;
        QVERIFY(showWindow(window));
        Scene scene = resourceScene(QStringLiteral(":/scenes/06-pendulum.json"));
        QVERIFY(scene.integrators.size() >= 2);
        scene.integrators[0].enabled = false;
        window->setScene(scene);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window->engine(), window->scene()), kComputeTimeoutMs);
        QCoreApplication::processEvents();
        const QTableWidget &table = *window->integratorsPanel()->table();
        const int column = columnNamed(table, QStringLiteral("Status"));
        QTRY_COMPARE(table.item(1, column)->text(), QStringLiteral("ok"));
        QCOMPARE(table.item(0, column)->text(), QStringLiteral("off"));
    }

    void theStatusBarSaysWhereTheRunsEnded_data()
    {
        QTest::addColumn<int>("direction");
        QTest::addColumn<QString>("ends"); // lesson 1: t0 = 0, t1 = 2π
        QTest::newRow("one way: t1") << int(TimeDirection::OneWay) << "t = 6.283";
        QTest::newRow("backward: t0 - (t1 - t0)") << int(TimeDirection::Backward) << "t = -6.283";
        QTest::newRow("both ways: both ends") << int(TimeDirection::Both) << "t = -6.283 and t = 6.283";
    }
    /// Where the runs ended, in the status bar: not t1 for a scene run backward (it said so). One
    /// window for the rows (made by the first): each sets its whole scene, and its message differs
    /// from every other row's, so none can pass on the one before it.
    void theStatusBarSaysWhereTheRunsEnded()
    {
        QFETCH(int, direction);
        QFETCH(QString, ends);
        if (!m_statusWindow)
            QVERIFY(showWindow(m_statusWindow));
        MainWindow &window = *m_statusWindow;
        Scene scene = resourceScene(QStringLiteral(":/scenes/01-euler-spiral.json"));
        scene.time.direction = TimeDirection(direction);
        window.setScene(scene);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        const int runs = int(window.engine()->outcomes().size());
        QVERIFY(runs > 1);
        // (No English catalogue in the suite: "run(s)", as the source says it.)
        QTRY_COMPARE(window.statusBar()->currentMessage(), QStringLiteral("%1 run(s) reached %2").arg(runs).arg(ends));
    }

    void endErrorNamesItsSeed_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::newRow("pendulum, four seeds") << QStringLiteral(":/scenes/06-pendulum.json");
        QTest::newRow("Euler spiral, one seed") << QStringLiteral(":/scenes/01-euler-spiral.json");
    }

    void endErrorNamesItsSeed()
    {
        QFETCH(QString, scene);
        std::unique_ptr<MainWindow> window;
        QVERIFY(showWindow(window));
        QString error;
        QVERIFY2(window->openScene(scene, &error), qPrintable(error));
        const ComputeEngine &engine = *window->engine();
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(engine, window->scene()) &&
                                     engine.reference(window->scene().seeds.size() - 1) != nullptr,
                                 kComputeTimeoutMs);
        QCoreApplication::processEvents();
        const QTableWidget &table = *window->integratorsPanel()->table();
        const int column = columnNamed(table, QStringLiteral("End error"));
        const std::size_t seeds = window->scene().seeds.size();
        for (int row = 0; row < table.rowCount(); ++row) {
            // The seed whose run ends farthest from its exact curve, worked out here from the runs.
            double worst = -1;
            std::size_t worstSeed = 0;
            for (std::size_t j = 0; j < seeds; ++j) {
                const auto it = engine.outcomes().find({std::size_t(row), j});
                const Trajectory *exact = engine.reference(j);
                if (it == engine.outcomes().end() || exact == nullptr || exact->size() == 0 ||
                    it->second->result.status != RunStatus::Ok)
                    continue;
                const Trajectory &run = it->second->trajectory;
                const double e = (run.state(run.size() - 1) - exact->state(exact->size() - 1)).norm();
                if (e > worst) {
                    worst = e;
                    worstSeed = j;
                }
            }
            const QString cell = table.item(row, column)->text(), tip = table.item(row, column)->toolTip();
            if (worst < 0) {
                QCOMPARE(cell, QStringLiteral("—"));
                continue;
            }
            const QString value = QString::number(worst, 'g', 3);
            if (seeds > 1) {
                QCOMPARE(cell, QStringLiteral("%1 (seed %2)").arg(value).arg(worstSeed + 1));
                QVERIFY2(tip.startsWith(QStringLiteral("End error at seed %1: %2").arg(worstSeed + 1).arg(value)), qPrintable(tip));
            } else {
                QCOMPARE(cell, value);
                QVERIFY2(tip.startsWith(QStringLiteral("End error: %1").arg(value)), qPrintable(tip));
            }
        }
    }

    void toleranceSliderAndEntryFollowEachOther_data()
    {
        QTest::addColumn<int>("notch");      // the slider moved to it, or −1
        QTest::addColumn<QString>("typed");  // else the entry typed
        QTest::addColumn<bool>("accepted");  // an edit sent
        QTest::addColumn<double>("tol");     // the row's atol = rtol after it
        QTest::addColumn<int>("sliderAt");   // the slider's notch after it
        QTest::addColumn<QString>("shown");  // the entry's text after it
        // The row starts at 1e-6: notch 24 · log10(1e-6 / 1e-12) = 144 of 264.
        QTest::newRow("slider a decade up") << 168 << "" << true << 1e-5 << 168 << "1e-05";
        QTest::newRow("slider 7 notches up: 1e-6 · 10^(7/24) = 1.957e-6") << 151 << "" << true << 1.96e-6 << 151 << "1.96e-06";
        QTest::newRow("slider to the tightest") << 0 << "" << true << 1e-12 << 0 << "1e-12";
        QTest::newRow("entry 1e-8") << -1 << "1e-8" << true << 1e-8 << 96 << "1e-8";
        QTest::newRow("entry 1/1000") << -1 << "1/1000" << true << 1e-3 << 216 << "1/1000";
        QTest::newRow("entry above the slider pins it") << -1 << "0.5" << true << 0.5 << 264 << "0.5";
        QTest::newRow("entry garbage keeps 1e-6") << -1 << "tight" << false << 1e-6 << 144 << "tight";
        QTest::newRow("entry negative keeps 1e-6") << -1 << "-1e-8" << false << 1e-6 << 144 << "-1e-8";
        QTest::newRow("entry zero keeps 1e-6") << -1 << "0" << false << 1e-6 << 144 << "0";
    }

    void toleranceSliderAndEntryFollowEachOther()
    {
        QFETCH(int, notch);
        QFETCH(QString, typed);
        QFETCH(bool, accepted);
        QFETCH(double, tol);
        QFETCH(int, sliderAt);
        QFETCH(QString, shown);
        IntegratorsPanel panel;
        IntegratorDef row;
        row.solver.method = "dopri5";
        row.solver.adaptive = true;
        row.solver.tolerance = Tolerance::mixed(1e-6, 1e-6);
        panel.setIntegrators({row});
        std::vector<IntegratorDef> edited;
        connect(&panel, &IntegratorsPanel::integratorEdited, this,
                [&edited](int, const IntegratorDef &sent) { edited.push_back(sent); });
        const QTableWidget &table = *panel.table();
        auto *editor = qobject_cast<StepSizeEditor *>(table.cellWidget(0, columnNamed(table, QStringLiteral("Tolerance"))));
        QVERIFY(editor != nullptr);
        QCOMPARE(editor->slider()->value(), 144);
        if (notch >= 0) {
            editor->slider()->setValue(notch);
        } else {
            editor->entry()->setText(typed);
            emit editor->entry()->editingFinished();
        }
        QCOMPARE(edited.size(), std::size_t(accepted ? 1 : 0));
        if (accepted) {
            QCOMPARE(edited.front().solver.tolerance.rtol, tol);
            QCOMPARE(edited.front().solver.tolerance.atol, tol);
            QCOMPARE(edited.front().solver.h, row.solver.h); // the tolerance alone changed
        }
        QCOMPARE(editor->value(), tol);
        QCOMPARE(editor->slider()->value(), sliderAt);
        QCOMPARE(editor->entry()->text(), shown);
        QCOMPARE(editor->entry()->property("invalid").toBool(), !accepted);
        if (!accepted)
            QVERIFY2(editor->entry()->toolTip().contains(QStringLiteral("'%1' is not a tolerance").arg(typed)),
                     qPrintable(editor->entry()->toolTip()));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestIntegratorsPanel)
#include "test_integrators_panel.moc"
