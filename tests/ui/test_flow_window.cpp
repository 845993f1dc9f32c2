// View ▸ Flow in the window (issue 21, part 2): the action puts the tracers on the canvas (pixels
// in the method's colour appear, and go with it), the row's h slider gives the flow its step live
// (the tracers kept where they are), and the scene file keeps show.flow.

#include "ui_support.h"
#include "window_fixture.h"

#include "render/flow_painter.h"
#include "widgets/integrators_panel.h"
#include "widgets/step_size_editor.h"

#include <QAction>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// The rotation with one RK4 row and nothing else drawn in its colour (no seed, arrows or exact
/// curve): the canvas's RK4-coloured pixels are the legend's, or the flow's.
const char *const kScene = R"({
  "fieldlab": 1,
  "title": "Flow",
  "field": {"kind": "preset", "name": "rotation"},
  "view": {"x": [-2, 2], "y": [-2, 2]},
  "seeds": [],
  "time": {"t0": 0, "t1": 10, "frame": 0.04},
  "integrators": [{"method": "rk4", "h": 0.1}],
  "show": {"arrows": false, "exact": false}
})";

/// The canvas's pixels exactly in colour.
int pixelsOf(CanvasWidget &canvas, QRgb colour)
{
    canvas.repaint();
    const QImage image = canvas.grab().toImage().convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += (image.pixel(x, y) | 0xff000000u) == (colour | 0xff000000u);
    return n;
}

} // namespace

class TestFlowWindow : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window, {QSize(720, 480), m_dir.filePath(QStringLiteral("recovery.json"))}));
        const QString path = m_dir.filePath(QStringLiteral("flow.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(kScene);
        file.close();
        QString error;
        QVERIFY2(m_window->openScene(path, &error), qPrintable(error));
    }

    void cleanup() { m_window.reset(); }

    void actionShowsAndHidesTheTracers()
    {
        auto *action = m_window->findChild<QAction *>(QStringLiteral("show-flow"));
        QVERIFY(action != nullptr && action->isCheckable());
        const QRgb rk4 = flowColor("rk4").rgb();
        const int before = pixelsOf(*m_window->canvas(), rk4);
        action->trigger();
        QVERIFY(action->isChecked());
        QVERIFY(m_window->scene().show.flow.has_value());
        QCOMPARE(m_window->canvas()->flows().size(), std::size_t(1));
        // 5,000 heads of 2 × 2 px in the plot, most of them apart: thousands of pixels more.
        const int shown = pixelsOf(*m_window->canvas(), rk4);
        QVERIFY2(shown > before + 5000, qPrintable(QStringLiteral("%1 pixels before, %2 with the flow").arg(before).arg(shown)));
        action->trigger();
        QVERIFY(!action->isChecked());
        QVERIFY(!m_window->scene().show.flow.has_value());
        QVERIFY(m_window->canvas()->flows().empty());
        QCOMPARE(pixelsOf(*m_window->canvas(), rk4), before);
    }

    void stepSliderSetsTheFlowsStep()
    {
        m_window->findChild<QAction *>(QStringLiteral("show-flow"))->trigger();
        QTableWidget *table = m_window->integratorsPanel()->table();
        auto *editor = qobject_cast<StepSizeEditor *>(table->cellWidget(0, columnNamed(*table, QStringLiteral("h"))));
        QVERIFY(editor != nullptr);
        const TracerFlow *flow = m_window->canvas()->flows().at(0);
        QCOMPARE(flow->setup().h, 0.1);
        const double x = flow->x(17), y = flow->y(17);
        // A decade down the slider (kNotchesPerDecade notches): h about 0.01.
        editor->slider()->setValue(editor->slider()->value() - StepSizeEditor::kNotchesPerDecade);
        QVERIFY(std::abs(editor->value() / 0.01 - 1) < 0.05);
        QCOMPARE(m_window->scene().integrators.at(0).solver.h, editor->value());
        const std::vector<const TracerFlow *> flows = m_window->canvas()->flows();
        QCOMPARE(flows.size(), std::size_t(1));
        QCOMPARE(flows[0]->setup().h, editor->value());
        // The same tracers, where they were: the step changed, the flow was not seeded again.
        QCOMPARE(flows[0]->x(17), x);
        QCOMPARE(flows[0]->y(17), y);
    }

    void saveWritesShowFlow()
    {
        m_window->findChild<QAction *>(QStringLiteral("show-flow"))->trigger();
        const QString saved = m_dir.filePath(QStringLiteral("saved.json"));
        QString error;
        QVERIFY2(m_window->saveScene(saved, &error), qPrintable(error));
        QFile file(saved);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject show = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("show")).toObject();
        const QJsonObject flow = show.value(QStringLiteral("flow")).toObject();
        QVERIFY2(!flow.isEmpty(), "show.flow is in the file");
        QCOMPARE(flow.value(QStringLiteral("tracers")).toInt(), 5000);
        QCOMPARE(loadSceneFile(saved.toStdString()).show.flow->methods, std::vector<std::string>{"rk4"});
        // Off again: the key is gone from the file.
        m_window->findChild<QAction *>(QStringLiteral("show-flow"))->trigger();
        QVERIFY2(m_window->saveScene(saved, &error), qPrintable(error));
        QVERIFY(!loadSceneFile(saved.toStdString()).show.flow.has_value());
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestFlowWindow)
#include "test_flow_window.moc"
