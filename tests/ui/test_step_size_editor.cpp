// The h editor: the exact entry keeps what was typed to the last bit (1/60 is 1.0/60, not
// 0.016667), a bad entry keeps the previous h and marks the field, and the slider is logarithmic:
// 24 notches a decade from 1e-5 to 10, each notch a factor 10^(1/24) ≈ 1.10 apart, and wide:
// a drag of 100 px moves h at most one decade. An h that is exactly 1.0/n (n ≤ 10000) shows as
// "1/n" whoever set it (a scene file's 0.016666666666666666 is 1/60).

#include "widgets/step_size_editor.h"

#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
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
        QTest::newRow("letter in the denominator") << "1/6o" << false << 0.0;
        QTest::newRow("trailing garbage") << "0.01x" << false << 0.0;
        QTest::newRow("decimal comma") << "0,01" << false << 0.0;
        QTest::newRow("quotient of decimals") << "0.5/30" << true << 0.5 / 30;
        QTest::newRow("the shown 1/9999") << "1/9999" << true << 1.0 / 9999;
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

    void showsExactTexts_data()
    {
        QTest::addColumn<double>("h");
        QTest::addColumn<QString>("shown");
        QTest::newRow("1/60 (0.016666666666666666)") << 1.0 / 60 << "1/60";
        QTest::newRow("1/3") << 1.0 / 3 << "1/3";
        QTest::newRow("1/7") << 1.0 / 7 << "1/7";
        QTest::newRow("1/9999") << 1.0 / 9999 << "1/9999";
        QTest::newRow("1/1024: a short decimal wins only when exact") << 1.0 / 1024 << "1/1024";
        QTest::newRow("1/10000 is 0.0001") << 1.0 / 10000 << "0.0001";
        QTest::newRow("0.1") << 0.1 << "0.1";
        QTest::newRow("0.5, not 1/2") << 0.5 << "0.5";
        QTest::newRow("0.0166666 typed as a decimal") << 0.0166666 << "0.0166666";
        QTest::newRow("0.016666666666666 is not 1/60") << 0.016666666666666 << "0.016666666666666";
        QTest::newRow("one ulp above 1/60") << std::nextafter(1.0 / 60, 1.0) << "0.01666666666666667";
        QTest::newRow("2/3 is not 1/n") << 2.0 / 3 << "0.6666666666666666";
        QTest::newRow("1/10007: past the largest denominator") << 1.0 / 10007 << "9.9930048965724e-05";
        QTest::newRow("2.5e-3") << 2.5e-3 << "0.0025";
    }

    void showsExactTexts()
    {
        QFETCH(double, h);
        QFETCH(QString, shown);
        QCOMPARE(StepSizeEditor::text(h), shown);
        StepSizeEditor editor;
        editor.setValue(h);
        QCOMPARE(editor.entry()->text(), shown);
        QCOMPARE(editor.entry()->cursorPosition(), 0); // a narrow entry shows the start, not the last digits
        double back = 0;
        QVERIFY(StepSizeEditor::parse(shown, back));
        QCOMPARE(back, h); // what is shown is exactly the value
    }

    void dragOf100PixelsMovesADecadeAtAnyWidth_data()
    {
        QTest::addColumn<double>("h");
        QTest::addColumn<int>("dx");
        QTest::addColumn<int>("width"); // the editor's width, 0 for its own (the least the table gives it)
        QTest::newRow("from 1e-4 right, own width") << 1e-4 << 100 << 0;
        QTest::newRow("from 0.01 right, own width") << 0.01 << 100 << 0;
        QTest::newRow("from 1 left, own width") << 1.0 << -100 << 0;
        QTest::newRow("from 0.01 right 50 px, own width") << 0.01 << 50 << 0;
        QTest::newRow("from 0.01 right, 900 px wide") << 0.01 << 100 << 900;
        QTest::newRow("from 1 left, 900 px wide") << 1.0 << -100 << 900;
    }

    void dragOf100PixelsMovesADecadeAtAnyWidth()
    {
        QFETCH(double, h);
        QFETCH(int, dx);
        QFETCH(int, width);
        StepSizeEditor editor;
        editor.setValue(h);
        if (width > 0)
            editor.resize(width, editor.sizeHint().height());
        editor.show();
        QVERIFY(QTest::qWaitForWindowExposed(&editor));
        QCOMPARE(editor.pixelsPerDecade(), double(StepSizeEditor::kPixelsPerDecade));
        QSlider *slider = editor.slider();
        QStyleOptionSlider option;
        option.initFrom(slider);
        option.orientation = Qt::Horizontal;
        option.minimum = slider->minimum();
        option.maximum = slider->maximum();
        option.sliderPosition = option.sliderValue = slider->value();
        const QPoint from = slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider).center();
        const int before = slider->value();
        QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 10; ++k)
            QTest::mouseMove(slider, from + QPoint(dx * k / 10, 0));
        QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, from + QPoint(dx, 0));
        // 24 notches a decade at 100 px a decade: dx px move 24 · dx / 100 notches, at any width.
        const int expected = int(std::lround(StepSizeEditor::kNotchesPerDecade * dx / double(StepSizeEditor::kPixelsPerDecade)));
        QVERIFY2(slider->value() - before == expected,
                 qPrintable(QStringLiteral("a drag of %1 px on a %2 px slider moved %3 notches, expected %4")
                                .arg(dx).arg(slider->width()).arg(slider->value() - before).arg(expected)));
        const double decades = std::log10(editor.value() / h);
        QVERIFY2(std::abs(decades - dx / double(StepSizeEditor::kPixelsPerDecade)) <= 0.01,
                 qPrintable(QStringLiteral("h went from %1 to %2: %3 decades for %4 px").arg(h).arg(editor.value()).arg(decades).arg(dx)));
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
