// The canvas on a 3-D view (lesson 26, Lorenz): a drag turns the camera 0.4° a pixel, the wheel
// moves it 15 % a notch, 0 resets it and 1, 2, 3 look at the axis planes, and a click drops a seed
// on the plane through the box's centre perpendicular to the view direction, under the click; a
// dragged seed moves under the cursor keeping its depth, whatever the camera.
// Through QTest mouse and key events on the real MainWindow.

#include "camera_planes.h"
#include "ui_support.h"
#include "window_fixture.h"

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <memory>

namespace fieldlab {

using namespace testing;

class TestCanvas3d : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    CanvasWidget *canvas() const { return m_window->canvas(); }
    const Scene &scene() const { return m_window->scene(); }
    const View3dDef &camera() const { return *scene().view.view3d; }
    QPoint middle() const { return canvasPlot(*canvas()).center().toPoint(); }

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window, {QSize(1200, 800), QString()}));
        QString error;
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/26-lorenz-3d.json"), &error), qPrintable(error));
        QVERIFY(canvas()->is3d());
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*m_window->engine(), scene()), kComputeTimeoutMs);
    }

    void cleanup() { m_window.reset(); }

    void hoveringAndClickingDoNotScanTheRuns()
    {
        // The box is worked out once when the runs arrive (ComputeEngine::renderInput): a paint,
        // a mouse move (the read-out's camera), a seed look-up or a camera does not scan again.
        canvas()->repaint();
        const long before = SceneRenderer::box3dScans();
        const QPoint from = middle();
        for (int k = 0; k < 20; ++k)
            QTest::mouseMove(canvas(), from + QPoint(7 * k, 3 * k));
        for (int k = 0; k < 5; ++k) {
            (void)canvas()->seedAt(QPointF(from + QPoint(k, k)));
            (void)canvas()->camera3d();
            canvas()->repaint();
        }
        QCOMPARE(SceneRenderer::box3dScans(), before);
        // Other axes make another box: scanned once, then kept again.
        ViewDef view = scene().view;
        std::swap(view.view3d->axes[0], view.view3d->axes[1]);
        m_window->changeView(view);
        (void)canvas()->camera3d();
        (void)canvas()->camera3d();
        QCOMPARE(SceneRenderer::box3dScans(), before + 1);
    }

    void aDragTurnsTheCamera_data()
    {
        QTest::addColumn<QPoint>("move");
        QTest::addColumn<double>("yaw");   ///< expected, from the lesson's 45°
        QTest::addColumn<double>("pitch"); ///< expected, from the lesson's 15°
        QTest::newRow("50 px right: yaw −20°") << QPoint(50, 0) << 25.0 << 15.0;
        QTest::newRow("100 px left: yaw +40°") << QPoint(-100, 0) << 85.0 << 15.0;
        QTest::newRow("50 px down: pitch +20°") << QPoint(0, 50) << 45.0 << 35.0;
        QTest::newRow("300 px down: pitch stops at 90°") << QPoint(0, 300) << 45.0 << 90.0;
        QTest::newRow("diagonal") << QPoint(-25, -25) << 55.0 << 5.0;
    }
    void aDragTurnsTheCamera()
    {
        QFETCH(QPoint, move);
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        const std::size_t seeds = scene().seeds.size();
        const QPoint from = middle();
        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 5; ++k)
            QTest::mouseMove(canvas(), from + move * k / 5);
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, from + move);
        QVERIFY2(std::abs(camera().yaw - yaw) < 1e-9 && std::abs(camera().pitch - pitch) < 1e-9,
                 qPrintable(QStringLiteral("yaw %1, pitch %2").arg(camera().yaw).arg(camera().pitch)));
        QCOMPARE(scene().seeds.size(), seeds); // a drag places no seed
    }

    void theWheelMovesTheCamera_data()
    {
        QTest::addColumn<int>("notches");
        QTest::addColumn<double>("distance");
        QTest::newRow("one notch nearer") << 1 << 2.6 * 0.85;
        QTest::newRow("two notches further") << -2 << 2.6 / (0.85 * 0.85);
        QTest::newRow("nearer than the box allows") << 20 << 1.05;
    }
    void theWheelMovesTheCamera()
    {
        QFETCH(int, notches);
        QFETCH(double, distance);
        const QPointF at = QPointF(middle());
        QWheelEvent wheel(at, canvas()->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas(), &wheel);
        QVERIFY2(std::abs(camera().distance - distance) < 1e-9, qPrintable(QString::number(camera().distance)));
    }

    void keysSnapAndReset_data()
    {
        QTest::addColumn<int>("key");
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<double>("distance");
        QTest::newRow("1: down the third axis") << int(Qt::Key_1) << 0.0 << 90.0 << 2.6;
        QTest::newRow("2: along the second") << int(Qt::Key_2) << 0.0 << 0.0 << 2.6;
        QTest::newRow("3: along the first") << int(Qt::Key_3) << 90.0 << 0.0 << 2.6;
        QTest::newRow("0: the default camera") << int(Qt::Key_0) << -35.0 << 20.0 << 3.0;
    }
    void keysSnapAndReset()
    {
        QFETCH(int, key);
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(double, distance);
        canvas()->setFocus();
        QTest::keyClick(canvas(), Qt::Key(key));
        QCOMPARE(camera().yaw, yaw);
        QCOMPARE(camera().pitch, pitch);
        QCOMPARE(camera().distance, distance);
    }

    void oSwitchesTheProjection()
    {
        // Lesson 26 does not say its projection: perspective. O switches it, a scene edit (saved).
        QVERIFY(!camera().projection.has_value());
        QCOMPARE(canvas()->camera3d().projection(), Camera3d::Projection::Perspective);
        canvas()->setFocus();
        QTest::keyClick(canvas(), Qt::Key_O);
        QVERIFY(camera().orthographic());
        QCOMPARE(canvas()->camera3d().projection(), Camera3d::Projection::Orthographic);
        QVERIFY(QString::fromStdString(serializeScene(scene())).contains(QStringLiteral("\"orthographic\"")));
        QTest::keyClick(canvas(), Qt::Key_O);
        QCOMPARE(camera().projection, std::optional(View3dDef::Projection::Perspective));
        QCOMPARE(canvas()->camera3d().projection(), Camera3d::Projection::Perspective);
    }

    void aSeedIsDraggedKeepingItsDepth_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<bool>("orthographic");
        // A camera turned from the lesson's (the press takes the canvas's camera, not the file's),
        // in each projection: perspective from below, where a plane's scale is d/f with d = D R − z,
        // and orthographic from above, with d = D R (test_camera3d checks the formulas themselves).
        QTest::newRow("turned 130°, from below") << 130.0 << -35.0 << false;
        QTest::newRow("turned −60°, orthographic") << -60.0 << 50.0 << true;
    }
    /// A dragged seed moves on the plane through it facing the camera: its depth (z = (p − c)·e)
    /// is kept, and it is drawn under the cursor.
    void aSeedIsDraggedKeepingItsDepth()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(bool, orthographic);
        QVERIFY(!scene().seeds.empty());
        ViewDef view = scene().view;
        view.view3d->yaw = yaw;
        view.view3d->pitch = pitch;
        view.view3d->projection = orthographic ? View3dDef::Projection::Orthographic : View3dDef::Projection::Perspective;
        m_window->changeView(view);
        const std::vector<double> start = scene().seeds.front();
        const Camera3d before = canvas()->camera3d();
        const Point3 s{start[0], start[1], start[2]};
        const double depth = offCentrePlane(before, s);
        // Off the centre's plane, so that a drag onto that plane would be seen.
        QVERIFY2(std::abs(depth) > 0.05 * before.radius(), qPrintable(QString::number(depth / before.radius())));
        const QPointF from = before.project(s);
        QVERIFY(canvasPlot(*canvas()).contains(from));
        const QPoint to = (from + QPointF(60, -40)).toPoint();
        const int undoBefore = m_window->undoStack()->count();
        QSignalSpy readOuts(canvas(), &CanvasWidget::hovered);
        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from.toPoint());
        for (int k = 1; k <= 4; ++k)
            QTest::mouseMove(canvas(), from.toPoint() + (to - from.toPoint()) * k / 4);
        QVERIFY(!readOuts.isEmpty());
        const QString readOut = readOuts.last().at(0).toString();
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
        // Where the press's camera puts the release on the seed's plane, and drawn under it.
        const std::vector<double> &moved = scene().seeds.front();
        const Point3 p{moved[0], moved[1], moved[2]};
        const double movedDepth = offCentrePlane(before, p);
        QVERIFY2(std::abs(movedDepth - depth) < 1e-9 * before.radius(),
                 qPrintable(QStringLiteral("depth %1 R, was %2 R").arg(movedDepth / before.radius()).arg(depth / before.radius())));
        const QPointF drawn = before.project(p);
        QVERIFY2(std::hypot(drawn.x() - to.x(), drawn.y() - to.y()) < 1e-6,
                 qPrintable(QStringLiteral("drawn at (%1, %2)").arg(drawn.x()).arg(drawn.y())));
        // The read-out follows the seed on its plane, not the centre's plane under the cursor.
        auto text = [](const Point3 &w) {
            return QStringLiteral("(%1, %2, %3)").arg(w[0], 0, 'g', 4).arg(w[1], 0, 'g', 4).arg(w[2], 0, 'g', 4);
        };
        QVERIFY(text(before.unproject(QPointF(to))) != text(p));
        QCOMPARE(readOut, text(p));
        QCOMPARE(camera().yaw, yaw); // a drag of a seed does not turn the camera
        // One step to undo, back to where the seed was.
        QCOMPARE(m_window->undoStack()->count(), undoBefore + 1);
        m_window->undoStack()->undo();
        QCOMPARE(scene().seeds.front(), start);
    }

    void aClickDropsASeedOnTheCentresPlane_data()
    {
        QTest::addColumn<QPointF>("offset"); ///< from the plot's centre, in fractions of its width and height
        QTest::newRow("right and up") << QPointF(0.25, -0.2);
        QTest::newRow("left and down") << QPointF(-0.35, 0.3);
    }
    void aClickDropsASeedOnTheCentresPlane()
    {
        QFETCH(QPointF, offset);
        const QRectF plot = canvasPlot(*canvas());
        const QPoint pixel = (plot.center() + QPointF(offset.x() * plot.width(), offset.y() * plot.height())).toPoint();
        const Camera3d before = canvas()->camera3d();
        const std::size_t seeds = scene().seeds.size();
        QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixel);
        QCOMPARE(scene().seeds.size(), seeds + 1);
        const std::vector<double> &seed = scene().seeds.back();
        const Point3 p{seed[0], seed[1], seed[2]};
        const double offPlane = offCentrePlane(before, p);
        QVERIFY2(std::abs(offPlane) < 1e-9 * before.radius(), qPrintable(QString::number(offPlane)));
        const QPointF drawn = before.project(p);
        QVERIFY2(std::hypot(drawn.x() - pixel.x(), drawn.y() - pixel.y()) < 1e-6,
                 qPrintable(QStringLiteral("drawn at (%1, %2)").arg(drawn.x()).arg(drawn.y())));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestCanvas3d)
#include "test_canvas3d.moc"
