// The picture says what the numbers say: the rotation field rendered into a QImage, every pixel
// of RK4's colour mapped back to the world (ViewTransform::ofScene on SceneRenderer::plotRect) lies on the
// unit circle, and every pixel of Euler's colour past the first quarter turn lies outside it, on
// Euler's spiral r = (1 + h²)^(n/2).
//
// Settings that keep the colours apart: no arrows, no streamlines, no exact curve, no legend and
// no title, only Euler and RK4. A pixel "is" a colour when every channel is within kColourTolerance
// of it: an anti-aliased edge pixel (mixed with the white background) is not counted.
//
// Tolerances: RK4 pixels within 3 pixels' worth of world units of radius 1 (half the 2 px line,
// plus the pixel's own half-diagonal, plus the chord sag of the 0.1 rad steps < 0.3 px); Euler
// pixels within 3 pixels of the spiral through their angle and at least 3 pixels beyond r = 1.

#include "pixel_colours.h"

#include "render/integrator_pen.h"
#include "render/scene_renderer.h"
#include "fieldlab/scene_solution.h"
#include "render/view_transform.h"

#include <QImage>
#include <QTest>

#include <cmath>
#include <numbers>

namespace fieldlab {

namespace {

constexpr int kColourTolerance = 24;
constexpr double kPixelTolerance = 3.0;

bool near(QRgb pixel, const QColor &c) { return testing::nearColour(pixel, c, kColourTolerance); }

Scene rotationScene(double h)
{
    Scene scene;
    scene.title = "rotation";
    scene.field = PresetFieldDef{"rotation", {}};
    scene.view.x = {-2.5, 2.5};
    scene.view.y = {-2.0, 2.0};
    scene.seeds = {{1.0, 0.0}};
    scene.time = {0.0, 2 * std::numbers::pi, 0.02};
    IntegratorDef euler, rk4;
    euler.solver.method = "euler";
    euler.solver.h = h;
    euler.color = "#d55e00";
    rk4.solver.method = "rk4";
    rk4.solver.h = h;
    rk4.color = "#0072b2";
    scene.integrators = {euler, rk4};
    scene.show.arrows = false;
    scene.show.streamlines = false;
    scene.show.exact = false;
    scene.show.steps = false;
    return scene;
}

struct Sample {
    double r, theta; ///< world polar coordinates of a pixel centre; theta in [0, 2π)
};

} // namespace

class TestRenderPixels : public QObject {
    Q_OBJECT

private slots:
    void rk4OnTheCircleEulerOutside_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<double>("h");
        QTest::newRow("900x760, h = 0.1") << QSize(900, 760) << 0.1;
        QTest::newRow("1600x1000, h = 0.1") << QSize(1600, 1000) << 0.1;
        QTest::newRow("700x700, h = 0.2") << QSize(700, 700) << 0.2;
    }

    void rk4OnTheCircleEulerOutside()
    {
        QFETCH(QSize, size);
        QFETCH(double, h);
        const Scene scene = rotationScene(h);
        const SceneSolution solution = solveForDisplay(scene);
        QCOMPARE(solution.runs.size(), std::size_t(2));
        for (const SceneRun &run : solution.runs)
            QCOMPARE(run.result.status, RunStatus::Ok);

        const SceneRenderer renderer(testing::bareStyle());
        const QImage image = testing::paintedOnWhite(renderer, size, renderInput(solution, scene, std::nan("")), QImage::Format_ARGB32);
        const QRectF plot = renderer.plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        const ViewTransform view = ViewTransform::ofScene(scene, plot);
        const double pixelWorld = std::max(view.worldPerPixelX(), view.worldPerPixelY());
        const double tolerance = kPixelTolerance * pixelWorld;

        const QColor eulerColour = integratorColor(scene.integrators, 0);
        const QColor rk4Colour = integratorColor(scene.integrators, 1);
        std::vector<Sample> euler, rk4;
        for (int y = 0; y < size.height(); ++y)
            for (int x = 0; x < size.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                const bool isEuler = near(p, eulerColour), isRk4 = near(p, rk4Colour);
                if (!isEuler && !isRk4)
                    continue;
                QVERIFY2(plot.contains(QPointF(x + 0.5, y + 0.5)),
                         qPrintable(QStringLiteral("a trajectory pixel at (%1, %2) outside the plot").arg(x).arg(y)));
                const QPointF w = view.toWorld(QPointF(x + 0.5, y + 0.5));
                double theta = std::atan2(w.y(), w.x());
                if (theta < 0)
                    theta += 2 * std::numbers::pi;
                (isEuler ? euler : rk4).push_back({std::hypot(w.x(), w.y()), theta});
            }

        // Enough pixels to mean something: the unit circle is 2π/pixelWorld ≈ 900+ px long.
        const double circumference = 2 * std::numbers::pi / pixelWorld;
        QVERIFY2(double(rk4.size()) >= circumference,
                 qPrintable(QStringLiteral("%1 RK4 pixels for a circle %2 px long").arg(rk4.size()).arg(circumference)));

        double worstRk4 = 0;
        std::vector<int> rk4Sectors(36, 0);
        for (const Sample &s : rk4) {
            worstRk4 = std::max(worstRk4, std::abs(s.r - 1));
            ++rk4Sectors[std::size_t(std::min(35, int(s.theta / (2 * std::numbers::pi) * 36)))];
        }
        QVERIFY2(worstRk4 <= tolerance,
                 qPrintable(QStringLiteral("an RK4 pixel at radius 1 ± %1, tolerance %2 (%3 px)")
                                .arg(worstRk4).arg(tolerance).arg(kPixelTolerance)));
        for (std::size_t k = 0; k < rk4Sectors.size(); ++k)
            QVERIFY2(rk4Sectors[k] > 0, qPrintable(QStringLiteral("no RK4 pixel between %1° and %2°").arg(10 * k).arg(10 * k + 10)));

        // Euler turns by atan(h) per step and grows by √(1 + h²): r(θ) = (1 + h²)^(θ / (2 atan h)).
        const double quarter = std::numbers::pi / 2, perStep = std::atan(h);
        const double endAngle = perStep * std::round((scene.time.t1 - scene.time.t0) / h);
        int beyondQuarter = 0;
        double worstSpiral = 0, smallestR = INFINITY;
        std::vector<int> eulerSectors(36, 0);
        for (const Sample &s : euler) {
            if (s.theta <= quarter)
                continue;
            ++beyondQuarter;
            ++eulerSectors[std::size_t(std::min(35, int(s.theta / (2 * std::numbers::pi) * 36)))];
            const double spiral = std::pow(1 + h * h, s.theta / (2 * perStep));
            worstSpiral = std::max(worstSpiral, std::abs(s.r - spiral));
            smallestR = std::min(smallestR, s.r);
        }
        QVERIFY2(beyondQuarter >= int(circumference / 2),
                 qPrintable(QStringLiteral("only %1 Euler pixels past the first quarter turn").arg(beyondQuarter)));
        QVERIFY2(smallestR > 1 + tolerance,
                 qPrintable(QStringLiteral("an Euler pixel past a quarter turn at radius %1 (must exceed 1 + %2)")
                                .arg(smallestR).arg(tolerance)));
        QVERIFY2(worstSpiral <= tolerance,
                 qPrintable(QStringLiteral("an Euler pixel %1 from the spiral (tolerance %2)").arg(worstSpiral).arg(tolerance)));
        // The spiral is drawn all the way round, up to where Euler's last step ends.
        for (int k = 10; k < int(endAngle / (2 * std::numbers::pi) * 36); ++k)
            QVERIFY2(eulerSectors[std::size_t(k)] > 0,
                     qPrintable(QStringLiteral("no Euler pixel between %1° and %2°").arg(10 * k).arg(10 * k + 10)));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestRenderPixels)
#include "test_render_pixels.moc"
