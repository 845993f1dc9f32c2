// The export size: a preset fills the boxes, typing a size no preset has shows Custom, the last
// size exported is offered again, and the window's export writes a PNG of exactly that size.

#include "ui_support.h"

#include "widgets/export_size_dialog.h"

#include <QComboBox>
#include <QImage>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

namespace fieldlab {

using namespace testing;

class TestExportSizeDialog : public QObject {
    Q_OBJECT

private slots:
    void presetsFillTheBoxes_data()
    {
        QTest::addColumn<int>("index");
        QTest::addColumn<QSize>("size");
        QTest::newRow("as the canvas") << 0 << QSize(900, 640);
        QTest::newRow("slide") << 1 << QSize(1280, 720);
        QTest::newRow("full hd") << 2 << QSize(1920, 1080);
        QTest::newRow("4k") << 4 << QSize(3840, 2160);
        QTest::newRow("a4 at 300 dpi") << 5 << QSize(3508, 2480);
    }

    void presetsFillTheBoxes()
    {
        QFETCH(int, index);
        QFETCH(QSize, size);
        ExportSizeDialog dialog(QSize(900, 640), QSize());
        dialog.presets()->setCurrentIndex(index);
        QCOMPARE(dialog.chosenSize(), size);
    }

    void typedSizeIsCustomAndKept()
    {
        ExportSizeDialog dialog(QSize(900, 640), QSize(1920, 1080));
        QCOMPARE(dialog.presets()->currentIndex(), 2); // the last size, recognised as Full HD
        dialog.widthBox()->setValue(1000);
        QCOMPARE(dialog.presets()->currentText(), QStringLiteral("Custom"));
        QCOMPARE(dialog.chosenSize(), QSize(1000, 1080));
        dialog.heightBox()->setValue(720);
        dialog.widthBox()->setValue(1280);
        QCOMPARE(dialog.presets()->currentIndex(), 1); // that is the slide preset again
    }

    void sidesAreBounded()
    {
        ExportSizeDialog dialog(QSize(900, 640), QSize());
        dialog.widthBox()->setValue(100000);
        dialog.heightBox()->setValue(1);
        QCOMPARE(dialog.chosenSize(), QSize(ExportSizeDialog::kMaximumSide, ExportSizeDialog::kMinimumSide));
    }

    void theWindowExportsTheChosenSize()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        ExportSizeDialog dialog(window.canvas()->size(), QSize());
        dialog.presets()->setCurrentIndex(6); // course-notes figure
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("figure.png"));
        QString error;
        QVERIFY2(window.exportImage(path, dialog.chosenSize(), &error), qPrintable(error));
        QCOMPARE(QImage(path).size(), QSize(1200, 900));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestExportSizeDialog)
#include "test_export_size_dialog.moc"
