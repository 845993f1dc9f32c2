// The 3-D view's camera and picture (render/camera3d.h, scene_renderer_3d.cpp). Known points land
// on the pixels the closed forms of Camera3d::project give, computed here by hand for three camera
// settings; a rotation by 90° about an axis maps the axes as it should; the three axes keep equal
// scales at two picture sizes; a click's point lies on the plane through the centre, a dragged
// point on the plane through where it was; an offscreen
// render of a 3-D scene has the method's colour where the projected trajectory is, and its SVG
// export draws it.

#include "camera_planes.h"
#include "lone_curve.h"
#include "render/camera3d.h"
#include "render/render_input.h"
#include "render/scene_export.h"
#include "render/scene_renderer.h"

#include "fieldlab/scene_solution.h"

#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

using Projection = Camera3d::Projection;
using testing::offCentrePlane;

/// The plot of these tests, 800 × 600 at (0, 0): centre (400, 300), f = 0.9 · 300 · √8.
const QRectF kPlot(0, 0, 800, 600);
const double kFocal = 0.9 * 300 * std::sqrt(8.0);
const double kRoot3 = std::sqrt(3.0); ///< R of the cube [−1, 1]³

Camera3d cube(double yaw, double pitch, double distance, Projection projection, const QRectF &plot = kPlot)
{
    return Camera3d({-1, -1, -1}, {1, 1, 1}, yaw, pitch, distance, plot, projection);
}

double distanceBetween(const QPointF &a, const QPointF &b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

/// A 3-D scene: the helix x' = −y, y' = x, z' = 0.2 from (1, 0, 0), RK4 in magenta.
Scene helixScene()
{
    Scene scene = defaultScene();
    ExpressionDef field;
    field.variables = {"x", "y", "z"};
    field.rhs = {"-y", "x", "0.2"};
    scene.field = field;
    scene.seeds = {{1, 0, 0}};
    scene.time.t1 = 4 * M_PI;
    testing::showOneCurveAlone(scene, 0.01);
    scene.view.view3d = View3dDef{};
    return scene;
}

} // namespace

class TestCamera3d : public QObject {
    Q_OBJECT

private slots:
    void knownPointsLandOnKnownPixels_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<double>("distance");
        QTest::addColumn<bool>("perspective");
        QTest::addColumn<QList<double>>("point");
        QTest::addColumn<QPointF>("pixel");
        const double ortho3 = kFocal / (3 * kRoot3); // pixels per unit at D = 3, R = √3
        // ψ = θ = 0: r = i, υ = k, e = −j. Orthographic: pixel = m + f (x, −y)/(D R).
        QTest::newRow("front, orthographic: +i to the right") << 0.0 << 0.0 << 3.0 << false << QList<double>{1, 0, 0}
                                                             << QPointF(400 + ortho3, 300);
        QTest::newRow("front, orthographic: +k up") << 0.0 << 0.0 << 3.0 << false << QList<double>{0, 0, 1}
                                                   << QPointF(400, 300 - ortho3);
        QTest::newRow("front, orthographic: depth does not move a point") << 0.0 << 0.0 << 3.0 << false
                                                                         << QList<double>{0.5, -1, 0.5}
                                                                         << QPointF(400 + 0.5 * ortho3, 300 - 0.5 * ortho3);
        // Perspective: (1, −1, 0) has z = u·e = 1, so d = D R − 1 = 3√3 − 1.
        QTest::newRow("front, perspective: a point toward the eye spreads") << 0.0 << 0.0 << 3.0 << true
                                                                           << QList<double>{1, -1, 0}
                                                                           << QPointF(400 + kFocal / (3 * kRoot3 - 1), 300);
        QTest::newRow("front, perspective: one away from it closes in") << 0.0 << 0.0 << 3.0 << true
                                                                       << QList<double>{1, 1, 0}
                                                                       << QPointF(400 + kFocal / (3 * kRoot3 + 1), 300);
        // θ = 90°: r = i, υ = j, e = k; (0, 1, 1) has y = 1, z = 1: d = 2√3 − 1 at D = 2.
        QTest::newRow("top, perspective D = 2: (0, 1, 1)") << 0.0 << 90.0 << 2.0 << true << QList<double>{0, 1, 1}
                                                          << QPointF(400, 300 - kFocal / (2 * kRoot3 - 1));
        // ψ = 45°, θ = 30°: r = (1, 1, 0)/√2, υ = (−1/4 √2, 1/4 √2, √3/2); (1, 1, 0): x = √2, y = 0;
        // (0, 0, 1): x = 0, y = √3/2, so 300 − f (√3/2)/(3√3) = 300 − f/6.
        QTest::newRow("oblique 45°, 30°, orthographic: (1, 1, 0)") << 45.0 << 30.0 << 3.0 << false
                                                                  << QList<double>{1, 1, 0}
                                                                  << QPointF(400 + std::sqrt(2.0) * ortho3, 300);
        QTest::newRow("oblique 45°, 30°, orthographic: (0, 0, 1)") << 45.0 << 30.0 << 3.0 << false
                                                                  << QList<double>{0, 0, 1}
                                                                  << QPointF(400, 300 - kFocal / 6);
        QTest::newRow("any camera: the centre at the plot's centre") << 123.0 << -40.0 << 5.0 << true
                                                                    << QList<double>{0, 0, 0} << QPointF(400, 300);
    }
    void knownPointsLandOnKnownPixels()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(double, distance);
        QFETCH(bool, perspective);
        QFETCH(QList<double>, point);
        QFETCH(QPointF, pixel);
        const Camera3d camera = cube(yaw, pitch, distance, perspective ? Projection::Perspective : Projection::Orthographic);
        const QPointF got = camera.project({point[0], point[1], point[2]});
        QVERIFY2(distanceBetween(got, pixel) < 1e-9,
                 qPrintable(QStringLiteral("(%1, %2) instead of (%3, %4)").arg(got.x(), 0, 'g', 15).arg(got.y(), 0, 'g', 15)
                                .arg(pixel.x(), 0, 'g', 15).arg(pixel.y(), 0, 'g', 15)));
    }

    void aQuarterTurnMapsTheAxes_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<double>("dYaw");
        QTest::addColumn<double>("dPitch");
        QTest::addColumn<QList<double>>("before"); ///< an axis direction at the first camera
        QTest::addColumn<QList<double>>("after");  ///< the axis that takes its pixel after the turn
        QTest::newRow("yaw +90° about k: +j takes +i's place") << 0.0 << 0.0 << 90.0 << 0.0 << QList<double>{1, 0, 0}
                                                              << QList<double>{0, 1, 0};
        QTest::newRow("yaw +90° again: −i takes +j's place") << 90.0 << 0.0 << 90.0 << 0.0 << QList<double>{0, 1, 0}
                                                            << QList<double>{-1, 0, 0};
        QTest::newRow("pitch +90° about the screen's right: +j takes +k's place") << 0.0 << 0.0 << 0.0 << 90.0
                                                                                 << QList<double>{0, 0, 1}
                                                                                 << QList<double>{0, 1, 0};
        QTest::newRow("pitch −90°: −j takes +k's place") << 0.0 << 0.0 << 0.0 << -90.0 << QList<double>{0, 0, 1}
                                                        << QList<double>{0, -1, 0};
        QTest::newRow("the right axis stays under a pitch") << 0.0 << 0.0 << 0.0 << 90.0 << QList<double>{1, 0, 0}
                                                           << QList<double>{1, 0, 0};
    }
    void aQuarterTurnMapsTheAxes()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(double, dYaw);
        QFETCH(double, dPitch);
        QFETCH(QList<double>, before);
        QFETCH(QList<double>, after);
        for (const auto projection : {View3dDef::Projection::Perspective, View3dDef::Projection::Orthographic}) {
            View3dDef view;
            view.yaw = yaw;
            view.pitch = pitch;
            view.projection = projection; // the scene's key: the camera takes it
            const View3dDef turned = rotated(view, dYaw, dPitch);
            const Camera3d a = Camera3d::ofView(view, {-1, -1, -1}, {1, 1, 1}, kPlot);
            const Camera3d b = Camera3d::ofView(turned, {-1, -1, -1}, {1, 1, 1}, kPlot);
            QCOMPARE(a.projection() == Projection::Orthographic, projection == View3dDef::Projection::Orthographic);
            const QPointF pa = a.project({before[0], before[1], before[2]});
            const QPointF pb = b.project({after[0], after[1], after[2]});
            QVERIFY2(distanceBetween(pa, pb) < 1e-9, qPrintable(QStringLiteral("(%1, %2) vs (%3, %4)")
                                                                    .arg(pa.x()).arg(pa.y()).arg(pb.x()).arg(pb.y())));
            // And the pixel moved: the turn did something.
            QVERIFY(distanceBetween(pa, b.project({before[0], before[1], before[2]})) > 10 ||
                    QList<double>(before) == after);
        }
    }

    void theThreeAxesKeepEqualScalesAtTwoSizes_data()
    {
        QTest::addColumn<QSizeF>("size");
        QTest::newRow("800 × 600") << QSizeF(800, 600);
        QTest::newRow("1600 × 500 (wide)") << QSizeF(1600, 500);
        QTest::newRow("400 × 900 (tall)") << QSizeF(400, 900);
    }
    void theThreeAxesKeepEqualScalesAtTwoSizes()
    {
        QFETCH(QSizeF, size);
        // A box far from a cube: 10 × 1 × 2 units. Seen head-on (orthographic), a unit along each
        // axis spans the same pixels: f/(D R), f = 0.9 · min(W, H)/2 · √8, R = √(100 + 1 + 4)/2.
        const QRectF plot(QPointF(0, 0), size);
        const double r = std::sqrt(105.0) / 2, expected = 0.9 * std::min(size.width(), size.height()) / 2 * std::sqrt(8.0) / (3 * r);
        const Camera3d front({0, 0, 0}, {10, 1, 2}, 0, 0, 3, plot, Projection::Orthographic);   // i and k on the screen
        const Camera3d top({0, 0, 0}, {10, 1, 2}, 0, 90, 3, plot, Projection::Orthographic);    // i and j
        const Camera3d side({0, 0, 0}, {10, 1, 2}, 90, 0, 3, plot, Projection::Orthographic);   // j and k
        auto unit = [](const Camera3d &c, const Point3 &d) {
            const Point3 m = c.centre();
            return distanceBetween(c.project(m), c.project({m[0] + d[0], m[1] + d[1], m[2] + d[2]}));
        };
        const double lengths[] = {unit(front, {1, 0, 0}), unit(front, {0, 0, 1}), unit(top, {1, 0, 0}),
                                  unit(top, {0, 1, 0}),   unit(side, {0, 1, 0}),  unit(side, {0, 0, 1})};
        for (const double length : lengths)
            QVERIFY2(std::abs(length - expected) < 1e-9 * expected,
                     qPrintable(QStringLiteral("%1 px a unit instead of %2").arg(length, 0, 'g', 12).arg(expected, 0, 'g', 12)));
        QCOMPARE(front.pixelsPerUnit(), top.pixelsPerUnit());
        // An oblique camera keeps lengths on the centre's plane equal in every direction of it.
        const Camera3d oblique({0, 0, 0}, {10, 1, 2}, 37, 21, 3, plot, Projection::Perspective);
        const double along = unit(oblique, oblique.right()), up = unit(oblique, oblique.up());
        QVERIFY(std::abs(along - up) < 1e-9 * along);
        QVERIFY(std::abs(along - oblique.pixelsPerUnit()) < 1e-9 * along);
    }

    void aClickLiesOnTheCentresPlane_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<QPointF>("pixel");
        QTest::newRow("front") << 0.0 << 0.0 << QPointF(500, 250);
        QTest::newRow("oblique") << -35.0 << 20.0 << QPointF(123, 456);
        QTest::newRow("from below") << 150.0 << -70.0 << QPointF(700, 20);
    }
    void aClickLiesOnTheCentresPlane()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(QPointF, pixel);
        for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
            const Camera3d camera({-2, 0, 1}, {4, 3, 5}, yaw, pitch, 2.5, kPlot, projection);
            const Point3 p = camera.unproject(pixel);
            QVERIFY(std::abs(offCentrePlane(camera, p)) < 1e-12);
            QVERIFY(distanceBetween(camera.project(p), pixel) < 1e-9); // and it is drawn under the click
        }
        // The front view's closed form: (500, 250) is 100 px right, 50 px up of the centre.
        const Camera3d front = cube(0, 0, 3, Projection::Perspective);
        const Point3 p = front.unproject(QPointF(500, 250));
        const double s = 3 * kRoot3 / kFocal; // units per pixel
        QVERIFY(std::abs(p[0] - 100 * s) < 1e-12 && std::abs(p[1]) < 1e-12 && std::abs(p[2] - 50 * s) < 1e-12);
    }

    void aPointUnprojectedThroughAnotherKeepsItsDepth_data() { aClickLiesOnTheCentresPlane_data(); }
    /// unproject(pixel, q): on the plane through q facing the camera (a dragged seed keeps its
    /// depth), drawn under the pixel, in both projections.
    void aPointUnprojectedThroughAnotherKeepsItsDepth()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(QPointF, pixel);
        for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
            const Camera3d camera({-2, 0, 1}, {4, 3, 5}, yaw, pitch, 2.5, kPlot, projection);
            const Point3 c = camera.centre(), e = camera.toEye(), r = camera.right(), u = camera.up();
            // Half a radius toward the eye and aside, and 0.4 of one behind the centre and up.
            const double big = 0.5 * camera.radius(), small = -0.4 * camera.radius();
            for (const Point3 &q : {Point3{c[0] + big * (e[0] + r[0]), c[1] + big * (e[1] + r[1]), c[2] + big * (e[2] + r[2])},
                                    Point3{c[0] + small * (e[0] - u[0]), c[1] + small * (e[1] - u[1]), c[2] + small * (e[2] - u[2])}}) {
                const Point3 p = camera.unproject(pixel, q);
                QVERIFY(std::abs(offCentrePlane(camera, q)) > 0.3 * camera.radius()); // off the centre's plane
                QVERIFY(std::abs(offCentrePlane(camera, p) - offCentrePlane(camera, q)) < 1e-12);
                QVERIFY(distanceBetween(camera.project(p), pixel) < 1e-9);
            }
        }
        // The front view's closed form: a point 1 toward the eye (−j) is at D R − 1 from it in
        // perspective, so a pixel spans (D R − 1)/f there: (500, 250) is 100 px right, 50 up.
        const Camera3d front = cube(0, 0, 3, Projection::Perspective);
        const Point3 p = front.unproject(QPointF(500, 250), {0, -1, 0});
        const double s = (3 * kRoot3 - 1) / kFocal;
        QVERIFY(std::abs(p[0] - 100 * s) < 1e-12 && std::abs(p[1] + 1) < 1e-12 && std::abs(p[2] - 50 * s) < 1e-12);
    }

    void rotatedKeepsThePitchInRange()
    {
        View3dDef view;
        view.yaw = 170;
        view.pitch = 80;
        const View3dDef turned = rotated(view, 20, 30);
        QCOMPARE(turned.yaw, -170.0);
        QCOMPARE(turned.pitch, 90.0);
        QCOMPARE(rotated(turned, 0, -200).pitch, -90.0);
    }

    void theRenderHasTheMethodsColourOnTheProjectedTrajectory_data()
    {
        QTest::addColumn<bool>("draft");
        QTest::newRow("antialiased") << false;
        QTest::newRow("draft (aliased curves, while the camera turns)") << true;
    }
    void theRenderHasTheMethodsColourOnTheProjectedTrajectory()
    {
        QFETCH(bool, draft);
        const Scene scene = helixScene();
        QVERIFY(view3dActive(scene));
        const SceneSolution solution = solveForDisplay(scene);
        QCOMPARE(solution.runs.size(), std::size_t(1));
        const RenderInput input = renderInput(solution, scene, std::nan(""));
        QImage image(1000, 700, QImage::Format_ARGB32_Premultiplied);
        RenderStyle style;
        style.draft = draft;
        const SceneRenderer renderer(style);
        {
            QPainter painter(&image);
            renderer.paint(painter, QRectF(image.rect()), input);
        }
        const Camera3d camera = renderer.camera3d(input, QRectF(image.rect()));
        // Magenta (mixed with white by the fog, at most 0.65 of it): green well below red and blue.
        auto magentaNear = [&](const QPointF &at) {
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const QColor c = image.pixelColor(int(at.x()) + dx, int(at.y()) + dy);
                    if (c.green() < c.red() - 40 && c.green() < c.blue() - 40)
                        return true;
                }
            return false;
        };
        const Trajectory &t = solution.runs.front().trajectory;
        int checked = 0;
        for (std::size_t i = 5; i < t.size(); i += t.size() / 25) {
            const Vector x = t.state(i);
            const QPointF at = camera.project({x[0], x[1], x[2]});
            QVERIFY2(magentaNear(at), qPrintable(QStringLiteral("no magenta near (%1, %2), sample %3").arg(at.x()).arg(at.y()).arg(i)));
            ++checked;
        }
        QVERIFY(checked >= 20);
        // Off the box (which takes at most 0.9 of the plot's short side about its centre): white.
        const QRectF plot = renderer.plotRect(QRectF(image.rect()));
        QCOMPARE(image.pixelColor((plot.bottomLeft() + QPointF(4, -4)).toPoint()), QColor(Qt::white));
    }

    void theBoxIsTheRunsExtentsWorkedOutOnce()
    {
        const Scene scene = helixScene();
        const SceneSolution solution = solveForDisplay(scene);
        const Trajectory &t = solution.runs.front().trajectory;
        // The extents of the samples, grown by 4 % on each side (z rises 0.2 a unit of time: 0 to 0.8π).
        Point3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (std::size_t i = 0; i < t.size(); ++i)
            for (std::size_t k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], t.state(i)[Eigen::Index(k)]);
                hi[k] = std::max(hi[k], t.state(i)[Eigen::Index(k)]);
            }
        QVERIFY(std::abs(lo[2]) < 1e-12 && std::abs(hi[2] - 0.8 * M_PI) < 1e-9);
        const long before = SceneRenderer::box3dScans();
        const RenderInput input = renderInput(solution, scene, std::nan(""));
        QCOMPARE(SceneRenderer::box3dScans(), before + 1); // once, when the runs arrive
        QVERIFY(input.box3d.has_value());
        for (std::size_t k = 0; k < 3; ++k) {
            const double w = hi[k] - lo[k];
            QVERIFY(std::abs((*input.box3d)[0][k] - (lo[k] - 0.04 * w)) < 1e-12);
            QVERIFY(std::abs((*input.box3d)[1][k] - (hi[k] + 0.04 * w)) < 1e-12);
        }
        // Painting and making cameras take the box handed in: no scan more.
        const SceneRenderer renderer;
        QImage image(300, 200, QImage::Format_ARGB32_Premultiplied);
        {
            QPainter painter(&image);
            renderer.paint(painter, QRectF(image.rect()), input);
        }
        for (int k = 0; k < 10; ++k)
            QCOMPARE(renderer.camera3d(input, QRectF(image.rect())).lo(), (*input.box3d)[0]);
        QCOMPARE(SceneRenderer::box3dScans(), before + 1);
        // The camera is made on the box given, whatever the runs say.
        RenderInput given = input;
        given.box3d = Box3d{Point3{-5, -6, -7}, Point3{5, 6, 7}};
        QCOMPARE(renderer.camera3d(given, QRectF(image.rect())).hi(), (Point3{5, 6, 7}));
        // Without one (an input made by hand), the renderer scans: the same box.
        RenderInput bare = input;
        bare.box3d.reset();
        QCOMPARE(SceneRenderer::box3d(bare), *input.box3d);
        QCOMPARE(SceneRenderer::box3dScans(), before + 2);
    }

    void theSvgExportDrawsTheView()
    {
        const Scene scene = helixScene();
        const SceneSolution solution = solveForDisplay(scene);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("helix.svg"));
        QString error;
        QVERIFY2(exportPicture(renderInput(solution, scene, 2.0), RenderStyle{}, path, QSize(900, 600), &error),
                 qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray svg = file.readAll();
        QVERIFY(svg.contains(testing::kLoneCurveColour)); // the run (and its head at t = 2)
        QVERIFY(svg.contains("<polyline"));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestCamera3d)
#include "test_camera3d.moc"
