// The view editor of the scene panel: typed ranges, the drawn components and log axes go into
// the scene's view and the canvas maps world to pixels by them; a bad entry names what is wrong,
// marks the entry and keeps the view; a pan on the canvas shows up in the entries.

#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/scene_panel.h"
#include "widgets/view_range_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QTest>

#include <memory>

namespace fieldlab {

using namespace testing;

class TestViewRangeEditor : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    ViewRangeEditor *editor() const { return m_window->scenePanel()->viewEditor(); }

    void type(int entry, const QString &text)
    {
        QLineEdit *edit = editor()->rangeEdit(entry);
        edit->setText(text);
        emit edit->editingFinished();
    }

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window));
    }

    void cleanup() { m_window.reset(); }

    void parsesViews_data()
    {
        QTest::addColumn<QStringList>("ranges");
        QTest::addColumn<bool>("logX");
        QTest::addColumn<int>("yAxis");
        QTest::addColumn<bool>("valid");
        QTest::addColumn<int>("badEntry");
        QTest::addColumn<QString>("error");
        QTest::newRow("plain") << QStringList{"-3", "3", "-2", "2.5"} << false << 1 << true << -1 << "";
        QTest::newRow("exponents") << QStringList{"1e-6", "1e2", "-1", "1"} << true << 1 << true << -1 << "";
        QTest::newRow("not a number") << QStringList{"-3", "three", "-2", "2"} << false << 1 << false << 1
                                      << "x to: 'three' is not a number";
        QTest::newRow("reversed x") << QStringList{"3", "-3", "-2", "2"} << false << 1 << false << 1
                                    << "x: the range must end above where it starts (3 to -3)";
        QTest::newRow("empty y range") << QStringList{"-3", "3", "2", "2"} << false << 1 << false << 3
                                       << "y: the range must end above where it starts (2 to 2)";
        QTest::newRow("log of a negative range") << QStringList{"-1", "3", "-2", "2"} << true << 1 << false << 0
                                                 << "x: a logarithmic axis needs a positive range (it starts at -1)";
        QTest::newRow("infinite") << QStringList{"-inf", "3", "-2", "2"} << false << 1 << false << 0
                                  << "x from: '-inf' is not a number";
        QTest::newRow("missing component") << QStringList{"-3", "3", "-2", "2"} << false << 4 << false << -1
                                           << "y: component 4 does not exist (the state has 3)";
    }

    void parsesViews()
    {
        QFETCH(QStringList, ranges);
        QFETCH(bool, logX);
        QFETCH(int, yAxis);
        QFETCH(bool, valid);
        QFETCH(int, badEntry);
        QFETCH(QString, error);
        const ViewDef base;
        ViewDef out;
        QString message;
        int bad = -2;
        QCOMPARE(ViewRangeEditor::parseView(base, {ranges[0], ranges[1], ranges[2], ranges[3]}, {0, yAxis}, {logX, false}, 3,
                                            out, message, &bad),
                 valid);
        QCOMPARE(message, error);
        QCOMPARE(bad, badEntry);
        if (valid) {
            QCOMPARE(out.x[0], ranges[0].toDouble());
            QCOMPARE(out.x[1], ranges[1].toDouble());
            QCOMPARE(out.y[0], ranges[2].toDouble());
            QCOMPARE(out.y[1], ranges[3].toDouble());
            QCOMPARE(out.logScale[0], logX);
        }
    }

    void typedRangeMovesTheCanvas()
    {
        type(0, QStringLiteral("-4"));
        type(1, QStringLiteral("6"));
        QCOMPARE(m_window->scene().view.x[0], -4.0);
        QCOMPARE(m_window->scene().view.x[1], 6.0);
        // The canvas maps world to pixels by the new range: x = −4 on the plot's left edge.
        const QRectF plot = canvasPlot(*m_window->canvas());
        QVERIFY(std::abs(m_window->canvas()->toPixel(QPointF(-4, 0)).x() - plot.left()) < 1e-6);
        QVERIFY(std::abs(m_window->canvas()->toPixel(QPointF(6, 0)).x() - plot.right()) < 1e-6);
        QVERIFY(editor()->error().isEmpty());
    }

    void badRangeKeepsTheView()
    {
        const ViewDef before = m_window->scene().view;
        type(2, QStringLiteral("5"));
        type(3, QStringLiteral("1")); // 5 to 1: reversed
        QCOMPARE(m_window->scene().view.y, before.y);
        QVERIFY2(editor()->error().startsWith(QStringLiteral("y: the range must end above")), qPrintable(editor()->error()));
        QVERIFY(!editor()->rangeEdit(3)->styleSheet().isEmpty());
        // Fixing it takes the view and clears the message.
        type(3, QStringLiteral("9"));
        QCOMPARE(m_window->scene().view.y[0], 5.0);
        QCOMPARE(m_window->scene().view.y[1], 9.0);
        QVERIFY(editor()->error().isEmpty());
    }

    void panShowsInTheEntries()
    {
        ViewDef view = m_window->scene().view;
        view.x = {0.5, 2.5};
        emit m_window->canvas()->viewChangeRequested(view);
        QCOMPARE(editor()->rangeEdit(0)->text(), QStringLiteral("0.5"));
        QCOMPARE(editor()->rangeEdit(1)->text(), QStringLiteral("2.5"));
    }

    void axesOfAHigherDimensionalSceneCanBeChosen()
    {
        QString error;
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/10-arenstorf.json"), &error), qPrintable(error));
        QComboBox *vertical = editor()->axisCombo(1);
        QVERIFY(vertical->isEnabled());
        QCOMPARE(vertical->count(), 4); // x, y, vx, vy
        vertical->setCurrentIndex(3);
        QCOMPARE(m_window->scene().view.axes[1], 3);
        // A plane scene has nothing to choose.
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/01-euler-spiral.json"), &error), qPrintable(error));
        QVERIFY(!editor()->axisCombo(0)->isEnabled());
        QCOMPARE(editor()->axisCombo(0)->count(), 2);
    }

    void logAxisNeedsAPositiveRange()
    {
        const ViewDef before = m_window->scene().view;
        QVERIFY(before.x[0] <= 0);
        editor()->logCheck(0)->setChecked(true);
        QCOMPARE(m_window->scene().view.logScale[0], false);
        QVERIFY2(editor()->error().contains(QStringLiteral("positive range")), qPrintable(editor()->error()));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestViewRangeEditor)
#include "test_view_range_editor.moc"
