// A circle is a circle (issue 13): at equal scales one unit across spans as many pixels as one unit
// up, in the window's canvas, in presentation mode, in an export and in fieldlab-cli render, for a
// wide, a tall and a square picture. Measured on the pixels: the unit circle x² + y² = 1 (RK4 at
// h = 0.005 from (1, 0), alone on the canvas in a colour nothing else has) spans as many pixels
// across as up, within 1 px, and its diameter is 2/s with s = max(Δx/W, Δy/H) units per pixel
// (the view grown on its short side). At free aspect the old stretched picture: 2W/Δx across and
// 2H/Δy up. A log-axis scene stays free, a click at equal scales lands where it was made, and
// View ▸ Equal Scales switches the scene's view.aspect.

#include "cli_process.h"
#include "lone_curve.h"
#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/phase_analysis.h"
#include "widgets/presentation_mode.h"

#include <QAction>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// The circle's colour (magenta).
const QColor kCircle(QString::fromLatin1(kLoneCurveColour));

/// Lesson 1's view ([-2.5, 2.5] × [-2, 2]) and the unit circle, at the given aspect.
Scene circleScene(ViewAspect aspect)
{
    Scene scene = defaultScene();
    scene.view.x = {-2.5, 2.5};
    scene.view.y = {-2, 2};
    scene.view.aspect = aspect;
    scene.seeds = {{1.0, 0.0}};
    scene.time.t1 = 2 * M_PI;
    showOneCurveAlone(scene, 0.005);
    return scene;
}

/// The pixel extent (width, height) of the pixels within 100 (summed over r, g, b) of colour, in
/// the plot only (the legend's swatch is outside the circle but inside the plot: its box is
/// excluded). Empty when there is none.
QSizeF extentOf(const QImage &image, const QColor &colour, const QRect &within, const QRect &excluded = {})
{
    int left = INT_MAX, right = INT_MIN, top = INT_MAX, bottom = INT_MIN;
    for (int y = within.top(); y <= within.bottom(); ++y)
        for (int x = within.left(); x <= within.right(); ++x) {
            if (excluded.contains(x, y))
                continue;
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) + std::abs(c.blue() - colour.blue()) >= 100)
                continue;
            left = std::min(left, x);
            right = std::max(right, x);
            top = std::min(top, y);
            bottom = std::max(bottom, y);
        }
    if (left > right)
        return {};
    return QSizeF(right - left + 1, bottom - top + 1);
}

/// The legend's box: top right of the plot, as wide as the longest label can be (generous).
QRect legendBox(const QRectF &plot) { return QRectF(plot.right() - 260, plot.top(), 260, 60).toRect(); }

/// Pixels per unit across and up that a picture of the view on plot must have.
std::pair<double, double> pixelsPerUnit(const ViewDef &view, const QSizeF &plot, bool equal)
{
    const double across = plot.width() / (view.x[1] - view.x[0]), up = plot.height() / (view.y[1] - view.y[0]);
    if (!equal)
        return {across, up};
    const double unit = std::min(across, up); // the long side keeps its range: s = max(Δx/W, Δy/H)
    return {unit, unit};
}

/// Checks the circle's extent in image against theory, drawn with a pen pen pixels wide; "" when
/// it agrees.
QString checkCircle(const QImage &image, const QRectF &plot, const ViewDef &view, bool equal, double pen)
{
    const QSizeF extent = extentOf(image, kCircle, plot.toRect().adjusted(2, 2, -2, -2), legendBox(plot));
    if (extent.isEmpty())
        return QStringLiteral("no pixel of the circle's colour in the plot");
    const auto [across, up] = pixelsPerUnit(view, plot.size(), equal);
    // The extent is the diameter and a pen's width, less the antialiased fringe the colour test
    // leaves out (up to a pixel each side).
    const double tolerance = 2;
    QString problem;
    if (std::abs(extent.width() - (2 * across + pen)) > tolerance || std::abs(extent.height() - (2 * up + pen)) > tolerance)
        problem = QStringLiteral("extent %1 × %2 px, expected %3 × %4 (±%5)")
                      .arg(extent.width()).arg(extent.height()).arg(2 * across + pen, 0, 'f', 1).arg(2 * up + pen, 0, 'f', 1).arg(tolerance);
    else if (equal && std::abs(extent.width() - extent.height()) > 1)
        problem = QStringLiteral("extent %1 × %2 px: not round within 1 px").arg(extent.width()).arg(extent.height());
    qInfo("%s", qPrintable(QStringLiteral("plot %1 × %2: circle %3 × %4 px (theory %5 × %6)")
                               .arg(plot.width()).arg(plot.height()).arg(extent.width()).arg(extent.height())
                               .arg(2 * across, 0, 'f', 1).arg(2 * up, 0, 'f', 1)));
    return problem;
}

void addShapes()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<int>("aspect");
    const std::pair<const char *, QSize> shapes[] = {
        {"wide", QSize(900, 480)}, {"tall", QSize(480, 820)}, {"square", QSize(640, 640)}};
    for (const auto &[name, size] : shapes) {
        QTest::newRow(qPrintable(QStringLiteral("%1, equal").arg(QLatin1String(name)))) << size << int(ViewAspect::Equal);
        QTest::newRow(qPrintable(QStringLiteral("%1, not said").arg(QLatin1String(name)))) << size << int(ViewAspect::Auto);
        QTest::newRow(qPrintable(QStringLiteral("%1, free").arg(QLatin1String(name)))) << size << int(ViewAspect::Free);
    }
}

} // namespace

class TestEqualAspect : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    CanvasWidget *canvas() const { return m_window->canvas(); }

    /// The window showing scene with its canvas exactly size, the runs delivered.
    bool showScene(const Scene &scene, const QSize &size)
    {
        if (!m_window && !showWindow(m_window, {QSize(1900, 1300), QString()}))
            return false;
        m_window->setScene(scene);
        canvas()->setFixedSize(size);
        QTest::qWait(0);
        return QTest::qWaitFor([this] { return allComplete(*m_window->engine(), m_window->scene()); }, kComputeTimeoutMs) &&
               canvas()->size() == size;
    }

    /// The circle on the canvas as it is now, against theory.
    QString canvasCircleProblem(const Scene &scene) const
    {
        return checkCircle(canvas()->grab().toImage(), canvasPlot(*canvas()), scene.view, scene.view.aspect != ViewAspect::Free,
                           SceneRenderer(canvas()->renderStyle()).curveWidth(1));
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void cleanupTestCase() { m_window.reset(); }

    void theWindowsCanvasDrawsACircleRound_data() { addShapes(); }

    void theWindowsCanvasDrawsACircleRound()
    {
        QFETCH(QSize, size);
        QFETCH(int, aspect);
        const Scene scene = circleScene(ViewAspect(aspect));
        QVERIFY2(showScene(scene, size), qPrintable(QStringLiteral("canvas %1 × %2").arg(canvas()->width()).arg(canvas()->height())));
        const QString problem = canvasCircleProblem(scene);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void presentationModeDrawsACircleRound_data() { addShapes(); }

    void presentationModeDrawsACircleRound()
    {
        QFETCH(QSize, size);
        QFETCH(int, aspect);
        const Scene scene = circleScene(ViewAspect(aspect));
        QVERIFY(showScene(scene, size));
        m_window->presentation()->setActive(true);
        QCOMPARE(canvas()->renderStyle().scale, kPresentationScale);
        QTest::qWait(0);
        const QString problem = canvasCircleProblem(scene);
        m_window->presentation()->setActive(false);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void anExportDrawsACircleRound_data() { addShapes(); }

    void anExportDrawsACircleRound()
    {
        QFETCH(QSize, size);
        QFETCH(int, aspect);
        const Scene scene = circleScene(ViewAspect(aspect));
        QVERIFY(showScene(scene, QSize(700, 500))); // the canvas's shape is not the picture's
        const QString file = m_dir.filePath(QStringLiteral("export.png"));
        QString error;
        QVERIFY2(m_window->exportImage(file, size, &error), qPrintable(error));
        const QImage image(file);
        QCOMPARE(image.size(), size);
        RenderStyle style = canvas()->renderStyle();
        style.scale *= std::max(1.0, size.height() / 1000.0);
        const QRectF plot = SceneRenderer(style).plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        const QString problem = checkCircle(image, plot, scene.view, ViewAspect(aspect) != ViewAspect::Free,
                                            SceneRenderer(style).curveWidth(1));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void theCliDrawsACircleRound_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("option"); // --aspect, "" for none
        QTest::addColumn<bool>("equal");
        QTest::newRow("1600x1000") << QSize(1600, 1000) << QString() << true;
        QTest::newRow("1000x1600") << QSize(1000, 1600) << QString() << true;
        QTest::newRow("1000x1000") << QSize(1000, 1000) << QString() << true;
        QTest::newRow("1600x1000, --aspect free") << QSize(1600, 1000) << QStringLiteral("free") << false;
        QTest::newRow("1000x1600, --aspect free") << QSize(1000, 1600) << QStringLiteral("free") << false;
        QTest::newRow("1000x1000, --aspect free") << QSize(1000, 1000) << QStringLiteral("free") << false;
        QTest::newRow("640x400, --aspect equal") << QSize(640, 400) << QStringLiteral("equal") << true;
    }

    void theCliDrawsACircleRound()
    {
        QFETCH(QSize, size);
        QFETCH(QString, option);
        QFETCH(bool, equal);
        // Said free in the file, so that --aspect equal overrides something.
        const Scene scene = circleScene(option == QLatin1String("equal") ? ViewAspect::Free : ViewAspect::Auto);
        const QString sceneFile = m_dir.filePath(QStringLiteral("circle.json"));
        QFile out(sceneFile);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(QByteArray::fromStdString(serializeScene(scene)));
        out.close();
        const QString picture = m_dir.filePath(QStringLiteral("circle.png"));
        QStringList args{QStringLiteral("render"), sceneFile, QStringLiteral("-o"), picture, QStringLiteral("--size"),
                         QStringLiteral("%1x%2").arg(size.width()).arg(size.height())};
        if (!option.isEmpty())
            args << QStringLiteral("--aspect") << option;
        const CliOutcome o = runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 120000);
        QVERIFY2(o.exitCode == 0, o.err.constData());
        const QImage image(picture);
        QCOMPARE(image.size(), size);
        RenderStyle style;
        style.scale = std::max(1.0, size.height() / 1000.0);
        const QRectF plot = SceneRenderer(style).plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        const QString problem = checkCircle(image, plot, scene.view, equal, SceneRenderer(style).curveWidth(1));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void theCliRefusesAnAspectThatCannotBe_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("aspect");
        QTest::addColumn<QString>("message");
        QTest::newRow("not a word it knows") << "01-euler-spiral.json" << "round" << "--aspect: must be 'equal' or 'free', got 'round'";
        QTest::newRow("equal on log axes")
            << "11-robertson.json" << "equal" << "--aspect equal: equal scales need two linear axes (this view has a log axis)";
        QTest::newRow("free for particles")
            << "21-bouncing-ball.json" << "free"
            << "--aspect free: a particle scene is always drawn at equal scales (its axes are space)";
    }

    void theCliRefusesAnAspectThatCannotBe()
    {
        QFETCH(QString, file);
        QFETCH(QString, aspect);
        QFETCH(QString, message);
        const QString picture = m_dir.filePath(QStringLiteral("refused.png"));
        const CliOutcome o = runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH),
                                           {QStringLiteral("render"), QDir(QStringLiteral(FIELDLAB_SCENES_DIR)).filePath(file),
                                            QStringLiteral("-o"), picture, QStringLiteral("--aspect"), aspect},
                                           120000);
        QCOMPARE(o.exitCode, 2);
        QVERIFY2(QString::fromUtf8(o.err).contains(message), o.err.constData());
        QVERIFY(!QFile::exists(picture));
    }

    void aLogAxisSceneStaysFree_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("wide") << QSize(900, 480);
        QTest::newRow("tall") << QSize(480, 820);
    }

    /// Robertson's log axes: each range on its side, whatever the canvas; Equal Scales unchecked
    /// and disabled.
    void aLogAxisSceneStaysFree()
    {
        QFETCH(QSize, size);
        const Scene robertson = resourceScene(QStringLiteral(":/scenes/11-robertson.json"));
        QVERIFY(showScene(robertson, size));
        const QRectF plot = canvasPlot(*canvas());
        const ViewDef &v = robertson.view;
        const QPointF low = canvas()->toPixel(QPointF(v.x[0], v.y[0])), high = canvas()->toPixel(QPointF(v.x[1], v.y[1]));
        QVERIFY2(std::abs(low.x() - plot.left()) < 1e-6 && std::abs(high.x() - plot.right()) < 1e-6 &&
                     std::abs(low.y() - plot.bottom()) < 1e-6 && std::abs(high.y() - plot.top()) < 1e-6,
                 qPrintable(QStringLiteral("corners at (%1, %2), (%3, %4)").arg(low.x()).arg(low.y()).arg(high.x()).arg(high.y())));
        auto *action = m_window->findChild<QAction *>(QStringLiteral("equal-scales"));
        QVERIFY(action != nullptr);
        QVERIFY(!action->isChecked());
        QVERIFY(!action->isEnabled());
    }

    void aClickLandsWhereItWasMade_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<double>("fx"); // fractions of the plot from its top-left corner
        QTest::addColumn<double>("fy");
        QTest::newRow("wide, in the grown left margin") << QSize(900, 480) << 0.03 << 0.4;
        QTest::newRow("wide, right of centre") << QSize(900, 480) << 0.7 << 0.8;
        QTest::newRow("tall, in the grown top") << QSize(480, 820) << 0.6 << 0.04;
        QTest::newRow("tall, low left") << QSize(480, 820) << 0.2 << 0.9;
        QTest::newRow("square") << QSize(640, 640) << 0.35 << 0.55;
    }

    /// pixel → state → pixel: the seed a click drops is the world point under the mouse by the
    /// closed form (centre + (pixel − plot centre)·s, y upward), and it is drawn at that pixel.
    void aClickLandsWhereItWasMade()
    {
        QFETCH(QSize, size);
        QFETCH(double, fx);
        QFETCH(double, fy);
        Scene scene = circleScene(ViewAspect::Auto);
        QVERIFY(showScene(scene, size));
        const QRectF plot = canvasPlot(*canvas());
        const QPoint pixel = QPointF(plot.left() + fx * plot.width(), plot.top() + fy * plot.height()).toPoint();
        const double s = std::max(5.0 / plot.width(), 4.0 / plot.height()); // units per pixel
        const double wx = (pixel.x() - plot.center().x()) * s, wy = -(pixel.y() - plot.center().y()) * s;
        const std::size_t before = m_window->scene().seeds.size();
        QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixel);
        QCOMPARE(m_window->scene().seeds.size(), before + 1);
        const std::vector<double> seed = m_window->scene().seeds.back();
        QVERIFY2(std::abs(seed[0] - wx) < 1e-9 && std::abs(seed[1] - wy) < 1e-9,
                 qPrintable(QStringLiteral("seed (%1, %2), expected (%3, %4)").arg(seed[0], 0, 'g', 17).arg(seed[1], 0, 'g', 17)
                                .arg(wx, 0, 'g', 17).arg(wy, 0, 'g', 17)));
        const QPointF back = canvas()->toPixel(QPointF(seed[0], seed[1]));
        QVERIFY2(std::hypot(back.x() - pixel.x(), back.y() - pixel.y()) < 1e-6,
                 qPrintable(QStringLiteral("drawn at (%1, %2), clicked at (%3, %4)").arg(back.x()).arg(back.y()).arg(pixel.x()).arg(pixel.y())));
        // And the status bar's read-out says the same point.
        QCOMPARE(canvas()->toWorld(QPointF(pixel)), QPointF(seed[0], seed[1]));
    }

    void thePhaseLayersCoverWhatIsShown_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("wide: x grows") << QSize(900, 480);
        QTest::newRow("tall: y grows") << QSize(480, 820);
    }

    /// The nullclines of (0.3 − y, x − 0.2) are the lines y = 0.3 and x = 0.2: searched over the
    /// region drawn, they run from edge to edge of the plot, past the scene's view on the side that
    /// grew (x = ±2.5 grows to about ±4.9 on the wide canvas, y = ±2 to about ±4.9 on the tall one).
    void thePhaseLayersCoverWhatIsShown()
    {
        QFETCH(QSize, size);
        Scene scene = circleScene(ViewAspect::Auto);
        ExpressionDef lines;
        lines.rhs = {"0.3 - y", "x - 0.2"};
        scene.field = lines;
        scene.show.nullclines = true;
        QVERIFY(showScene(scene, size));
        QTRY_VERIFY_WITH_TIMEOUT(m_window->phaseAnalysis()->portrait() != nullptr && !m_window->phaseAnalysis()->busy() &&
                                     m_window->phaseAnalysis()->portrait()->nullclines.has_value(),
                                 kComputeTimeoutMs);
        const auto &nullclines = *m_window->phaseAnalysis()->portrait()->nullclines;
        const QRectF plot = canvasPlot(*canvas());
        const QPointF topLeft = canvas()->toWorld(plot.topLeft()), bottomRight = canvas()->toWorld(plot.bottomRight());
        // The extent of each nullcline along its own line, against the plot's corners in the world.
        for (int k = 0; k < 2; ++k) {
            double lo = INFINITY, hi = -INFINITY;
            for (const Polyline &branch : nullclines[std::size_t(k)].branches)
                for (const auto &p : branch.points) {
                    lo = std::min(lo, p[k == 0 ? 0 : 1]);
                    hi = std::max(hi, p[k == 0 ? 0 : 1]);
                }
            const double from = k == 0 ? topLeft.x() : bottomRight.y(), to = k == 0 ? bottomRight.x() : topLeft.y();
            QVERIFY2(std::abs(lo - from) < 1e-6 && std::abs(hi - to) < 1e-6,
                     qPrintable(QStringLiteral("nullcline %1 spans [%2, %3], the plot [%4, %5]").arg(k).arg(lo).arg(hi).arg(from).arg(to)));
        }
    }

    void theViewMenuSwitchesEqualScales()
    {
        QVERIFY(showScene(circleScene(ViewAspect::Auto), QSize(900, 480)));
        auto *action = m_window->findChild<QAction *>(QStringLiteral("equal-scales"));
        QVERIFY(action != nullptr);
        QVERIFY(action->isEnabled());
        QVERIFY(action->isChecked());
        const QRectF plot = canvasPlot(*canvas());
        // Equal on a wide canvas: x = ±2.5 lies inside the plot, y = ±2 on its edges.
        QVERIFY(canvas()->toPixel(QPointF(-2.5, 0)).x() > plot.left() + 10);
        action->trigger();
        QCOMPARE(int(m_window->scene().view.aspect), int(ViewAspect::Free));
        QVERIFY(!action->isChecked());
        QVERIFY(std::abs(canvas()->toPixel(QPointF(-2.5, 0)).x() - plot.left()) < 1e-6);
        action->trigger();
        QCOMPARE(int(m_window->scene().view.aspect), int(ViewAspect::Equal));
        QVERIFY(action->isChecked());
        QVERIFY(canvas()->toPixel(QPointF(-2.5, 0)).x() > plot.left() + 10);
        // The view's ranges themselves are the scene's: equal scales grow only what is drawn.
        QCOMPARE(m_window->scene().view.x[0], -2.5);
        QCOMPARE(m_window->scene().view.y[1], 2.0);
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestEqualAspect)
#include "test_equal_aspect.moc"
