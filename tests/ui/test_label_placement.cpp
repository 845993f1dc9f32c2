// Labels on the plot never collide (render/label_placement.h): the placer on made-up anchors
// (labels at one anchor fan out around it, each inside the bounds and off what it must avoid; a
// label with no free place is dropped), and the pendulum with its period labels shown, whose seeds
// at θ = 2.5 and 3.1 beside the saddle put "T = 3.296" over "T = 6.717" before: at two render
// sizes no two label boxes intersect, none leaves the plot or covers the legend — also with
// landmarks on the seeds, whose names share the placer with the periods.

#include "recording_device.h"

#include "render/label_placement.h"
#include "render/scene_renderer.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solution.h"

#include <QDir>
#include <QFontMetricsF>
#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace testing;

namespace {

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

/// Whether any two of boxes overlap (touching edges do not).
bool anyOverlap(const std::vector<QRectF> &boxes, QString &which)
{
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j)
            if (boxes[i].intersects(boxes[j])) {
                which = QStringLiteral("boxes %1 and %2").arg(i).arg(j);
                return true;
            }
    return false;
}

} // namespace

class TestLabelPlacement : public QObject {
    Q_OBJECT

private slots:
    void labelsAtOneAnchorFanOut_data()
    {
        QTest::addColumn<int>("count");   // labels asked for at the same anchor
        QTest::addColumn<int>("atLeast"); // of which at least so many are placed
        // Sixteen candidates (eight at the gap, eight further out) around an anchor in the middle:
        // the four corners at the gap never overlap, so up to four are always placed; past
        // sixteen some must be dropped.
        QTest::newRow("two") << 2 << 2;
        QTest::newRow("four") << 4 << 4;
        QTest::newRow("twenty: some dropped") << 20 << 4;
    }

    void labelsAtOneAnchorFanOut()
    {
        QFETCH(int, count);
        QFETCH(int, atLeast);
        const QRectF bounds(0, 0, 400, 300);
        LabelPlacer placer(bounds);
        const QRectF legend(300, 0, 100, 60);
        placer.avoid(legend);
        int drawn = 0;
        for (int k = 0; k < count; ++k)
            drawn += placer.place(QPointF(200, 150), QSizeF(60, 16), 8).has_value();
        QVERIFY2(drawn >= atLeast && drawn <= std::min(count, 16), qPrintable(QString::number(drawn)));
        QCOMPARE(int(placer.placed().size()), drawn);
        QString which;
        QVERIFY2(!anyOverlap(placer.placed(), which), qPrintable(which));
        for (const QRectF &box : placer.placed()) {
            QVERIFY(bounds.contains(box));
            QVERIFY(!box.intersects(legend));
        }
    }

    void aLabelWithNoRoomIsDropped()
    {
        // The bounds are smaller than the label: nothing fits, nothing is drawn.
        LabelPlacer placer(QRectF(0, 0, 50, 50));
        QVERIFY(!placer.place(QPointF(25, 25), QSizeF(80, 16), 4).has_value());
        // At a corner of the bounds, the label goes to the side that stays inside.
        LabelPlacer corner(QRectF(0, 0, 400, 300));
        const auto box = corner.place(QPointF(395, 5), QSizeF(60, 16), 8);
        QVERIFY(box.has_value());
        QVERIFY(box->right() <= 400 && box->top() >= 0);
        QCOMPARE(box->left(), 395.0 - 8 - 60); // below left: the first candidate inside
    }

    void pendulumPeriodLabelsApart_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<double>("scale");
        QTest::addColumn<bool>("marks");
        QTest::newRow("1600x1000") << QSize(1600, 1000) << 1.0 << false;
        QTest::newRow("800x500") << QSize(800, 500) << 1.0 << false;
        QTest::newRow("1600x1000 presenting") << QSize(1600, 1000) << kPresentationScale << false;
        QTest::newRow("1600x1000, marks on the seeds") << QSize(1600, 1000) << 1.0 << true;
        QTest::newRow("800x500, marks on the seeds") << QSize(800, 500) << 1.0 << true;
    }

    void pendulumPeriodLabelsApart()
    {
        QFETCH(QSize, size);
        QFETCH(double, scale);
        QFETCH(bool, marks);
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("06-pendulum.json")).toStdString());
        scene.show.periods = scene.show.equilibria = scene.show.manifolds = scene.show.nullclines = true;
        // Landmarks on the seeds themselves: their names want the very spots the periods want.
        if (marks)
            for (const auto &seed : scene.seeds)
                scene.marks.push_back({{seed[0], seed[1]}, "Landmark"});
        const SceneSolution solution = solveForDisplay(scene);
        RenderStyle style;
        style.scale = scale;
        const SceneRenderer renderer(style);
        const QRectF target(QPointF(0, 0), QSizeF(size));
        RecordingDevice device(size);
        QPainter painter(&device);
        renderer.paint(painter, target, renderInput(solution, scene, std::nan("")));
        painter.end();
        const QRectF plot = renderer.plotRect(target);

        // Each drawn text's box from its baseline and font; the period labels apart from the rest.
        // The marks' names are glyph paths on a halo (scene_marks.cpp): their dark fill's bounds.
        std::vector<QRectF> labels, others;
        int markNames = 0;
        for (const PaintCall &call : device.calls()) {
            if (call.kind == PaintCall::Path && call.brush.style() != Qt::NoBrush && call.brush.color() == QColor(30, 30, 30)) {
                labels.push_back(call.points.boundingRect());
                ++markNames;
            }
            if (call.kind != PaintCall::Text)
                continue;
            const QFontMetricsF metrics(call.font);
            const QPointF at = call.points.first();
            const QRectF box(at.x(), at.y() - metrics.ascent(), metrics.horizontalAdvance(call.text), metrics.height());
            (call.text.startsWith(QStringLiteral("T = ")) ? labels : others).push_back(box);
        }
        // Seeds at θ = 0.5, 2.5 and 3.1 are on closed orbits (the fourth runs over the top).
        QVERIFY2(int(labels.size()) - markNames >= 3, qPrintable(QString::number(labels.size())));
        if (marks)
            QVERIFY2(markNames >= 3, qPrintable(QString::number(markNames)));
        QString which;
        QVERIFY2(!anyOverlap(labels, which), qPrintable(which));
        for (const QRectF &label : labels) {
            QVERIFY(plot.contains(label));
            for (const QRectF &other : others) // the legend's rows, the ticks, the title
                QVERIFY2(!label.intersects(other), qPrintable(QStringLiteral("a label over a text at %1, %2").arg(other.x()).arg(other.y())));
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestLabelPlacement)
#include "test_label_placement.moc"
