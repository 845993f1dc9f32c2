// The Analysis dock opens at a usable size in the window (View ▸ Analysis): its plots at least
// kUsableWidth × kUsableHeight pixels, and every tab's title whole in the tab bar — not a strip
// of the window's side with its tabs cut off.

#include "window_fixture.h"

#include "widgets/analysis_dock.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

constexpr int kUsableWidth = 480, kUsableHeight = 320;

} // namespace

class TestAnalysisDockSize : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

private slots:
    void cleanup() { m_window.reset(); }

    void opensAtAUsableSize_data()
    {
        QTest::addColumn<QSize>("window");
        QTest::newRow("default window") << QSize();
        QTest::newRow("1280 x 800") << QSize(1280, 800);
        QTest::newRow("1920 x 1080") << QSize(1920, 1080);
    }
    void opensAtAUsableSize()
    {
        QFETCH(QSize, window);
        QVERIFY(showWindow(m_window, {window, QString()}));
        auto *dock = m_window->findChild<AnalysisDock *>();
        QVERIFY(dock != nullptr);
        QVERIFY(dock->isHidden());
        dock->toggleViewAction()->trigger();
        QTRY_VERIFY(dock->isVisible());
        QTest::qWait(50);
        auto *tabs = dock->findChild<QTabWidget *>();
        QVERIFY(tabs != nullptr);
        const QWidget *page = tabs->currentWidget();
        qInfo() << "dock" << dock->size() << "plot" << page->size() << "window" << m_window->size();
        QVERIFY2(page->width() >= kUsableWidth, qPrintable(QString::number(page->width())));
        QVERIFY2(page->height() >= kUsableHeight, qPrintable(QString::number(page->height())));
        // Every tab whole: the bar needs no scroll buttons, nor an elided title.
        const QTabBar *bar = tabs->tabBar();
        const int needed = bar->sizeHint().width(); // every tab at its own width, side by side
        QVERIFY2(needed <= tabs->width(), qPrintable(QString("%1 > %2").arg(needed).arg(tabs->width())));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestAnalysisDockSize)
#include "test_analysis_dock_size.moc"
