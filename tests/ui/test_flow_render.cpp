// Flow mode's picture (render/flow_painter.h): every tracer's head is a square of its method's
// colour exactly where ViewTransform puts the tracer, its trail fades by flowTrailAlpha along its
// points, two flows overlaid keep their two colours, and without a flow no pixel has them.

#include "pixel_colours.h"

#include "render/flow_painter.h"
#include "render/scene_renderer.h"
#include "fieldlab/integrator_style.h"
#include "fieldlab/plane_field.h"
#include "fieldlab/tracer_flow.h"

#include <QImage>
#include <QTest>

#include <cmath>
#include <memory>

namespace fieldlab {

namespace {

Scene emptyRotation()
{
    Scene scene;
    scene.field = PresetFieldDef{"rotation", {}};
    scene.view.x = {-2, 2};
    scene.view.y = {-2, 2};
    scene.show.arrows = false;
    scene.show.exact = false;
    return scene;
}

FlowSetup setup(const std::string &method, int tracers)
{
    FlowSetup s;
    s.method = method;
    s.tracers = tracers;
    s.h = 0.1;
    s.lifetime = 100;
    s.seed = 3;
    return s;
}

struct Picture {
    QImage image;
    ViewTransform view;
};

Picture render(const Scene &scene, const std::vector<const TracerFlow *> &flows, const QSize &size)
{
    const SceneRenderer renderer(testing::bareStyle());
    RenderInput input;
    input.scene = &scene;
    input.flows = flows;
    return {testing::paintedOnWhite(renderer, size, input),
            ViewTransform::ofScene(scene, renderer.plotRect(QRectF(QPointF(0, 0), QSizeF(size))))};
}

using testing::nearColour;

/// The fraction of the flow's tracers whose head pixel (the square's top-left, 2 px dots) is the
/// colour, within 3 per channel: the flow's own trails blended over a head (230 of the colour
/// over the colour) round it down by one.
double headsInColour(const Picture &picture, const TracerFlow &flow, const QColor &colour, int tolerance = 3)
{
    int inColour = 0, drawn = 0;
    const QRectF plot = picture.view.plot();
    for (int i = 0; i < flow.count(); ++i) {
        const QPointF p = picture.view.toPixel(flow.x(i), flow.y(i));
        const int x = int(std::floor(p.x())) - 1, y = int(std::floor(p.y())) - 1;
        if (x < plot.left() + 2 || y < plot.top() + 2 || x > plot.right() - 3 || y > plot.bottom() - 3)
            continue;
        ++drawn;
        inColour += nearColour(picture.image.pixel(x, y), colour, tolerance);
    }
    return drawn == 0 ? 0.0 : double(inColour) / drawn;
}

} // namespace

class TestFlowRender : public QObject {
    Q_OBJECT

private slots:
    void headsInTheMethodColour_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QSize>("size");
        QTest::newRow("rk4 900x700") << "rk4" << QSize(900, 700);
        QTest::newRow("euler 1200x750") << "euler" << QSize(1200, 750);
        QTest::newRow("midpoint 640x640") << "midpoint" << QSize(640, 640);
    }
    /// 500 tracers after 12 steps: at least 95 % of the heads are exactly the method's colour (the
    /// rest are under another tracer's trail, or a grid line's anti-aliasing).
    void headsInTheMethodColour()
    {
        QFETCH(QString, method);
        QFETCH(QSize, size);
        const Scene scene = emptyRotation();
        const auto field = buildPlaneField(PresetFieldDef{});
        TracerFlow flow(*field, setup(method.toStdString(), 500));
        flow.advance(12);
        const Picture picture = render(scene, {&flow}, size);
        const QColor colour = flowColor(method.toStdString());
        QCOMPARE(colour, QColor(QString::fromStdString(methodColor(method.toStdString()))));
        const double fraction = headsInColour(picture, flow, colour);
        QVERIFY2(fraction >= 0.95, qPrintable(QString::number(fraction)));
    }

    /// The trail fades: the pixel at trail point j of a lone tracer is the colour at flowTrailAlpha
    /// over white, within 2 of rounding, and the alpha falls along the trail.
    void trailFades()
    {
        QVERIFY(flowTrailAlpha(0) > flowTrailAlpha(7) && flowTrailAlpha(7) > flowTrailAlpha(kFlowTrail - 2));
        QCOMPARE(flowTrailAlpha(kFlowTrail - 1), 0);
        const Scene scene = emptyRotation();
        const auto field = buildPlaneField(PresetFieldDef{});
        TracerFlow flow(*field, setup("rk4", 1));
        flow.advance(kFlowTrail);
        QCOMPARE(flow.trailLength(0), kFlowTrail);
        const Picture picture = render(scene, {&flow}, QSize(900, 900));
        const QColor c = flowColor("rk4");
        int checked = 0;
        for (int j = 2; j < kFlowTrail - 1; j += 3) {
            // The middle of segment j (from point j − 1 to j): drawn with alpha flowTrailAlpha(j − 1).
            const auto a = flow.trailPoint(0, j - 1), b = flow.trailPoint(0, j);
            const QPointF pa = picture.view.toPixel(a[0], a[1]), pb = picture.view.toPixel(b[0], b[1]);
            if (std::hypot(pb.x() - pa.x(), pb.y() - pa.y()) < 6)
                continue;
            const double alpha = flowTrailAlpha(j - 1) / 255.0;
            const QColor expected(int(std::lround(c.red() * alpha + 255 * (1 - alpha))),
                                  int(std::lround(c.green() * alpha + 255 * (1 - alpha))),
                                  int(std::lround(c.blue() * alpha + 255 * (1 - alpha))));
            // The DDA's pixels near the middle: one of the 3×3 around it is the trail's.
            const QPointF m = (pa + pb) / 2;
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx)
                    found = nearColour(picture.image.pixel(int(std::floor(m.x())) + dx, int(std::floor(m.y())) + dy), expected, 2);
            QVERIFY2(found, qPrintable(QString("segment %1").arg(j)));
            ++checked;
        }
        QVERIFY(checked >= 3);
    }

    /// Euler's and RK4's flows overlaid: after 20 steps each keeps its colour at its heads (RK4's
    /// drawn last, over Euler's).
    void overlaidFlowsKeepTheirColours()
    {
        const Scene scene = emptyRotation();
        const auto field = buildPlaneField(PresetFieldDef{});
        // Seeded apart, so that where RK4's pixels fall says nothing of where Euler's heads are
        // (from one seeding, Euler's inner heads lie on RK4's circles, 1 + h² from them).
        FlowSetup other = setup("rk4", 300);
        other.seed = 4;
        TracerFlow euler(*field, setup("euler", 300)), rk4(*field, other);
        euler.advance(20);
        rk4.advance(20);
        const Picture picture = render(scene, {&euler, &rk4}, QSize(1000, 800));
        QVERIFY(headsInColour(picture, rk4, flowColor("rk4")) >= 0.95);
        // Euler's heads show except where RK4's pixels, drawn over them, are: at least the share
        // of the plot RK4 leaves white, less 5 % for heads that two RK4 pixels half cover.
        const Picture rk4Alone = render(scene, {&rk4}, QSize(1000, 800));
        const QRect plot = rk4Alone.view.plot().toAlignedRect();
        qint64 covered = 0;
        for (int y = plot.top(); y <= plot.bottom(); ++y)
            for (int x = plot.left(); x <= plot.right(); ++x)
                covered += rk4Alone.image.pixel(x, y) != qRgb(255, 255, 255);
        const double free = 1 - double(covered) / (double(plot.width()) * plot.height());
        const double eulerHeads = headsInColour(picture, euler, flowColor("euler"));
        QVERIFY2(eulerHeads >= free - 0.05, qPrintable(QString("%1 of Euler's heads, %2 of the plot free").arg(eulerHeads).arg(free)));
        QVERIFY(free > 0.5);
        QVERIFY(flowColor("euler") != flowColor("rk4"));
    }

    /// Without a flow the picture has no pixel near either method's colour.
    void noFlowNoColour()
    {
        const Scene scene = emptyRotation();
        const Picture picture = render(scene, {}, QSize(600, 500));
        int coloured = 0;
        for (int y = 0; y < picture.image.height(); ++y)
            for (int x = 0; x < picture.image.width(); ++x)
                coloured += nearColour(picture.image.pixel(x, y), flowColor("rk4"), 24) ||
                            nearColour(picture.image.pixel(x, y), flowColor("euler"), 24);
        QCOMPARE(coloured, 0);
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestFlowRender)
#include "test_flow_render.moc"
