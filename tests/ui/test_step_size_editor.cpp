// The h editor: the exact entry keeps what was typed to the last bit (1/60 is 1.0/60, not
// 0.016667), a bad entry keeps the previous h and marks the field, and the slider is logarithmic:
// 24 notches a decade from 1e-5 to 10, each notch a factor 10^(1/24) ≈ 1.10 apart.

#include "widgets/step_size_editor.h"

#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <cmath>

using fieldlab::StepSizeEditor;

class TestStepSizeEditor : public QObject {
    Q_OBJECT

private slots:
    void parsesEntries_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("valid");
        QTest::addColumn<double>("h");
        QTest::newRow("decimal") << "0.01" << true << 0.01;
        QTest::newRow("exponent") << "2.5e-3" << true << 2.5e-3;
        QTest::newRow("quotient, exact") << "1/60" << true << 1.0 / 60;
        QTest::newRow("quotient with spaces") << " 1 / 3 " << true << 1.0 / 3;
        QTest::newRow("spaces around") << "  0.1 " << true << 0.1;
        QTest::newRow("zero") << "0" << false << 0.0;
        QTest::newRow("negative") << "-0.1" << false << 0.0;
        QTest::newRow("division by zero") << "1/0" << false << 0.0;
        QTest::newRow("negative quotient") << "-1/60" << false << 0.0;
        QTest::newRow("word") << "abc" << false << 0.0;
        QTest::newRow("empty") << "" << false << 0.0;
        QTest::newRow("nan") << "nan" << false << 0.0;
        QTest::newRow("infinite") << "inf" << false << 0.0;
        QTest::newRow("two slashes") << "1/2/3" << false << 0.0;
    }

    void parsesEntries()
    {
        QFETCH(QString, text);
        QFETCH(bool, valid);
        QFETCH(double, h);
        double parsed = -1;
        QCOMPARE(StepSizeEditor::parse(text, parsed), valid);
        if (valid)
            QCOMPARE(parsed, h); // exactly: the entry is not rounded
    }

    void sliderIsLogarithmic_data()
    {
        QTest::addColumn<double>("h");
        QTest::addColumn<int>("notch");
        QTest::newRow("smallest") << 1e-5 << 0;
        QTest::newRow("1e-4: one decade up") << 1e-4 << 24;
        QTest::newRow("0.01") << 0.01 << 72;
        QTest::newRow("0.1") << 0.1 << 96;
        QTest::newRow("1") << 1.0 << 120;
        QTest::newRow("largest") << 10.0 << 144;
        QTest::newRow("below the range pins to 0") << 1e-9 << 0;
        QTest::newRow("above the range pins to the end") << 1e3 << 144;
    }

    void sliderIsLogarithmic()
    {
        QFETCH(double, h);
        QFETCH(int, notch);
        QCOMPARE(StepSizeEditor::notchOf(h), notch);
        StepSizeEditor editor;
        editor.setValue(h);
        QCOMPARE(editor.slider()->value(), notch);
        QCOMPARE(editor.value(), h); // an h outside the slider is kept as it is
    }

    void notchesAreATwentyFourthOfADecadeApart()
    {
        const double ratio = std::pow(10.0, 1.0 / 24);
        for (int notch = 1; notch <= 144; ++notch) {
            const double a = StepSizeEditor::valueOfNotch(notch - 1), b = StepSizeEditor::valueOfNotch(notch);
            QVERIFY2(std::abs(b / a - ratio) < 1e-12, qPrintable(QStringLiteral("notch %1: ratio %2").arg(notch).arg(b / a)));
            QCOMPARE(StepSizeEditor::notchOf(b), notch);
        }
    }

    void typingAQuotientKeepsItExactly()
    {
        StepSizeEditor editor;
        QSignalSpy changed(&editor, &StepSizeEditor::valueChanged);
        editor.entry()->setText(QStringLiteral("1/60"));
        emit editor.entry()->editingFinished();
        QCOMPARE(changed.count(), 1);
        QCOMPARE(editor.value(), 1.0 / 60);
        QCOMPARE(changed.first().first().toDouble(), 1.0 / 60);
        QCOMPARE(editor.entry()->text(), QStringLiteral("1/60"));
        // ln(1/60 / 1e-5) · 24 / ln 10 = 77.36…: notch 77.
        QCOMPARE(editor.slider()->value(), 77);
    }

    void aBadEntryKeepsThePreviousH()
    {
        StepSizeEditor editor;
        editor.setValue(0.05);
        QSignalSpy changed(&editor, &StepSizeEditor::valueChanged);
        editor.entry()->setText(QStringLiteral("fast"));
        emit editor.entry()->editingFinished();
        QCOMPARE(changed.count(), 0);
        QCOMPARE(editor.value(), 0.05);
        QVERIFY(editor.entry()->property("invalid").toBool());
        QVERIFY2(editor.entry()->toolTip().contains(QStringLiteral("'fast'")), qPrintable(editor.entry()->toolTip()));
        // A good entry clears the mark.
        editor.entry()->setText(QStringLiteral("0.2"));
        emit editor.entry()->editingFinished();
        QCOMPARE(editor.value(), 0.2);
        QVERIFY(!editor.entry()->property("invalid").toBool());
    }

    void movingTheSliderPicksARoundH()
    {
        StepSizeEditor editor;
        editor.setValue(0.01);
        QSignalSpy changed(&editor, &StepSizeEditor::valueChanged);
        editor.slider()->setValue(96 + 7); // 0.1 · 10^(7/24) = 0.19573…
        QCOMPARE(changed.count(), 1);
        QCOMPARE(editor.value(), 0.196);
        QCOMPARE(editor.entry()->text(), QStringLiteral("0.196"));
    }
};

QTEST_MAIN(TestStepSizeEditor)
#include "test_step_size_editor.moc"
