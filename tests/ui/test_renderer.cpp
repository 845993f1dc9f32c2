// SceneRenderer through a recording paint device (recording_device.h): what it asks QPainter to
// draw, primitive by primitive. Each enabled integrator's runs are polylines in its scene colour
// that start at their seed and pass through the run's samples; the legend has one entry per
// enabled integrator, labelled by SceneRenderer::integratorLabel; a disabled integrator draws
// nothing; a diverged run (Euler on stiff drift, k = 1e6, h = 0.1: ×1e5 a step up to overflow) is
// drawn only as segments clipped to the plot's 20 px margin — no coordinate anywhere beyond ±1e5 —
// and painting it, recorded or rasterised, is quick.

#include "recording_device.h"

#include "render/integrator_pen.h"
#include "render/scene_renderer.h"
#include "fieldlab/scene_solution.h"

#include "fieldlab/scene_file.h"

#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QSet>
#include <QTest>

#include <cmath>

namespace fieldlab {

using namespace testing;

namespace {

/// Pixels of a recorded point against a computed one: both come from the same double arithmetic.
constexpr double kPixelEpsilon = 1e-6;
/// Painting the diverged run: a few milliseconds normally; a stroker fed 1e300 takes much longer.
constexpr qint64 kQuickMs = 2000;

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

double pixelDistance(const QPointF &a, const QPointF &b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

/// A stroke in `pen`'s colour and dash pattern (integratorPen of a row).
bool samePenLook(const QPen &drawn, const QPen &pen)
{
    return drawn.color() == pen.color() && drawn.style() == pen.style() && drawn.dashPattern() == pen.dashPattern();
}

/// A trajectory's polyline in `pen`'s look, at the style's line width (half of it for a run
/// that failed: drawn thin).
bool isTrajectoryPen(const PaintCall &call, const QPen &pen, const RenderStyle &style, bool failed = false)
{
    return call.kind == PaintCall::Polyline && samePenLook(call.pen, pen) &&
           std::abs(call.pen.widthF() - (failed ? 0.5 : 1.0) * style.lineWidth * style.scale) < 1e-9;
}

struct Painted {
    std::vector<PaintCall> calls;
    QRectF plot;
};

/// The strings drawn: consecutive text items on one baseline are one drawText call split by
/// script (a title with a μ is three items), joined back; each with where it starts.
struct DrawnText {
    QString text;
    QPointF at;
};

std::vector<DrawnText> drawnTexts(const std::vector<PaintCall> &calls)
{
    std::vector<DrawnText> texts;
    bool previousWasText = false;
    for (const PaintCall &call : calls) {
        const bool isText = call.kind == PaintCall::Text;
        if (isText && previousWasText && texts.back().at.y() == call.points.first().y())
            texts.back().text += call.text;
        else if (isText)
            texts.push_back({call.text, call.points.first()});
        previousWasText = isText;
    }
    return texts;
}

Painted record(const Scene &scene, const SceneSolution &solution, const RenderStyle &style, QSize size)
{
    RecordingDevice device(size);
    const SceneRenderer renderer(style);
    const QRectF target(QPointF(0, 0), QSizeF(size));
    QPainter painter(&device);
    renderer.paint(painter, target, renderInput(solution, scene, std::nan("")));
    painter.end();
    return {device.calls(), renderer.plotRect(target)};
}

/// The legend's label of row i; note: what the row says of where its runs lie (coincidenceNote).
QString legendLabel(const Scene &scene, const SceneSolution &solution, std::size_t i, const QString &note = {})
{
    QString label = SceneRenderer::integratorLabel(scene.integrators[i]);
    if (!note.isEmpty())
        label += QStringLiteral("  ") + note;
    for (const SceneRun &run : solution.runs)
        if (run.integrator == i && run.result.status != RunStatus::Ok)
            return label + QStringLiteral("  (%1)").arg(QString::fromLatin1(runStatusName(run.result.status)));
    return label;
}

/// x' = 1, y' = −k y with k = 1e6 from (0, 1e-5): Euler at h = 0.1 multiplies y by 1 − 1e5.
Scene divergedScene()
{
    Scene scene;
    scene.title = "Euler past 2/k";
    scene.field = PresetFieldDef{"stiff-drift", {{"k", 1e6}}};
    scene.view.x = {0, 10};
    scene.view.y = {-2e-5, 2e-5};
    scene.seeds = {{0, 1e-5}};
    scene.time = {0, 10, 0.01};
    IntegratorDef euler, implicitEuler;
    euler.solver.method = "euler";
    euler.solver.h = 0.1;
    euler.color = "#d55e00";
    implicitEuler.solver.method = "implicit-euler";
    implicitEuler.solver.h = 0.1;
    implicitEuler.color = "#009e73";
    scene.integrators = {euler, implicitEuler};
    return scene;
}

} // namespace

class TestRenderer : public QObject {
    Q_OBJECT

private slots:
    void runsLegendAndColours_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("disabled"); // an integrator switched off, or −1
        QTest::addColumn<double>("scale");
        for (const char *name : {"01-euler-spiral.json", "02-decay-stability.json", "04-harmonic-energy.json",
                                 "07-van-der-pol.json", "09-lotka-volterra.json", "13-spiral-sink.json",
                                 "16-discontinuous.json"})
            QTest::newRow(name) << QDir(scenesDir()).filePath(QLatin1String(name)) << -1 << 1.0;
        QTest::newRow("01, implicit euler off") << QDir(scenesDir()).filePath(QStringLiteral("01-euler-spiral.json")) << 2 << 1.0;
        QTest::newRow("01, euler off, projector scale")
            << QDir(scenesDir()).filePath(QStringLiteral("01-euler-spiral.json")) << 0 << 1.6;
    }

    void runsLegendAndColours()
    {
        QFETCH(QString, file);
        QFETCH(int, disabled);
        QFETCH(double, scale);
        Scene scene = loadSceneFile(file.toStdString());
        if (disabled >= 0)
            scene.integrators[std::size_t(disabled)].enabled = false;
        // Each row its own look: a colour, or the same colour with its own dashes.
        QSet<QPair<QRgb, int>> looks;
        for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
            const IntegratorStyle look = integratorStyle(scene.integrators, i);
            QCOMPARE(integratorColor(scene.integrators, i), QColor(QString::fromStdString(methodColor(scene.integrators[i].solver.method))));
            looks.insert({integratorColor(scene.integrators, i).rgb(), look.variant});
        }
        QVERIFY2(looks.size() == int(scene.integrators.size()), "the scene's integrators look distinct");

        const SceneSolution solution = solveForDisplay(scene);
        RenderStyle style;
        style.scale = scale;
        const QSize size(1200, 800);
        const Painted painted = record(scene, solution, style, size);
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        const int ax = scene.view.axes[0], ay = scene.view.axes[1];
        // A run drawn over another it lies on is dashed, and its legend row says so
        // (test_ui_curve_coincidence tests which ones).
        const RenderInput input = renderInput(solution, scene, std::nan(""));
        const std::vector<RunCoincidence> coincident = runCoincidences(view, input, SceneRenderer::kDenseRuns);

        std::size_t enabledRuns = 0;
        for (std::size_t k = 0; k < solution.runs.size(); ++k) {
            const SceneRun &run = solution.runs[k];
            QVERIFY2(scene.integrators[run.integrator].enabled, "only enabled integrators run");
            ++enabledRuns;
            QPen colour = integratorPen(scene.integrators, run.integrator, 1.0);
            if (coincident[k].under >= 0)
                dashOverCoincident(colour);
            const std::vector<double> &seed = scene.seeds[run.seed];
            const QPointF seedPixel = view.toPixel(seed[std::size_t(ax)], seed[std::size_t(ay)]);
            QVERIFY2(painted.plot.contains(seedPixel), "the seed is inside the plot");
            // Its polyline: the integrator's colour and line width, starting at the seed.
            const PaintCall *line = nullptr;
            for (const PaintCall &call : painted.calls)
                if (isTrajectoryPen(call, colour, style, run.result.status != RunStatus::Ok) &&
                    pixelDistance(call.points.first(), seedPixel) <= kPixelEpsilon) {
                    line = &call;
                    break;
                }
            QVERIFY2(line != nullptr,
                     qPrintable(QStringLiteral("no %1 polyline of %2 starts at seed %3 (pixel %4, %5)")
                                    .arg(colour.color().name(), QString::fromStdString(scene.integrators[run.integrator].solver.method))
                                    .arg(run.seed).arg(seedPixel.x()).arg(seedPixel.y())));
            const QPointF first = view.toWorld(line->points.first());
            const double scaleX = std::abs(scene.view.x[1] - scene.view.x[0]), scaleY = std::abs(scene.view.y[1] - scene.view.y[0]);
            QVERIFY2(std::abs(first.x() - seed[std::size_t(ax)]) <= 1e-9 * scaleX && std::abs(first.y() - seed[std::size_t(ay)]) <= 1e-9 * scaleY,
                     qPrintable(QStringLiteral("the polyline starts at world (%1, %2), the seed is (%3, %4)")
                                    .arg(first.x(), 0, 'g', 17).arg(first.y(), 0, 'g', 17)
                                    .arg(seed[std::size_t(ax)], 0, 'g', 17).arg(seed[std::size_t(ay)], 0, 'g', 17)));
            // … and passes through the run's samples, in order, until it ends or leaves the margin.
            // A long curve is stroked in consecutive pieces that share their end points: chained
            // back together they are the whole curve.
            QPolygonF chain = line->points;
            for (const PaintCall *next = line + 1; next < painted.calls.data() + painted.calls.size() &&
                                                   isTrajectoryPen(*next, colour, style, run.result.status != RunStatus::Ok) &&
                                                   next->points.first() == chain.last();
                 ++next)
                chain += next->points.mid(1);
            const Trajectory &t = run.trajectory;
            QVERIFY2(chain.size() >= 2 && std::size_t(chain.size()) <= t.size(),
                     qPrintable(QStringLiteral("%1 points for %2 samples").arg(chain.size()).arg(t.size())));
            bool inside = true;
            for (std::size_t k = 0; k < t.size(); ++k) {
                const QPointF w = SceneRenderer::worldPoint(t, k, scene.view);
                inside = inside && painted.plot.contains(view.toPixel(w.x(), w.y()));
            }
            if (inside)
                QVERIFY2(std::size_t(chain.size()) == t.size(),
                         qPrintable(QStringLiteral("the pieces join into %1 points of the %2 samples").arg(chain.size()).arg(t.size())));
            for (int k = 0; k + 1 < chain.size(); ++k) {
                const QPointF w = SceneRenderer::worldPoint(t, std::size_t(k), scene.view);
                const QPointF expected = view.toPixel(w.x(), w.y());
                QVERIFY2(pixelDistance(chain[k], expected) <= kPixelEpsilon,
                         qPrintable(QStringLiteral("point %1 at (%2, %3), sample %1 at (%4, %5)")
                                        .arg(k).arg(chain[k].x()).arg(chain[k].y()).arg(expected.x()).arg(expected.y())));
            }
        }
        QCOMPARE(enabledRuns, scene.seeds.size() * [&] {
            std::size_t n = 0;
            for (const IntegratorDef &i : scene.integrators)
                n += i.enabled;
            return n;
        }());

        // The legend: one entry per enabled integrator, with its swatch; none for a disabled one.
        for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
            QPen pen = integratorPen(scene.integrators, i, 1.0);
            const CoincidenceNote note = coincidenceNote(input, coincident, i);
            if (note.dashed)
                dashOverCoincident(pen);
            const QColor colour = pen.color();
            const QString label = legendLabel(scene, solution, i, note.text);
            std::vector<DrawnText> texts;
            for (const DrawnText &text : drawnTexts(painted.calls))
                if (text.text == label)
                    texts.push_back(text);
            if (!scene.integrators[i].enabled) {
                QVERIFY2(texts.empty(), qPrintable(QStringLiteral("a legend entry '%1' for a disabled integrator").arg(label)));
                for (const PaintCall &call : painted.calls)
                    QVERIFY2(!(samePenLook(call.pen, pen) &&
                               (call.kind == PaintCall::Polyline || call.kind == PaintCall::Lines)),
                             qPrintable(QStringLiteral("something is stroked in the disabled integrator's colour %1").arg(colour.name())));
                continue;
            }
            QVERIFY2(texts.size() == 1, qPrintable(QStringLiteral("%1 legend entries '%2'").arg(texts.size()).arg(label)));
            const QPointF at = texts.front().at;
            QVERIFY2(painted.plot.contains(at), "the legend is inside the plot");
            bool swatch = false;
            for (const PaintCall &call : painted.calls)
                if (call.kind == PaintCall::Lines && samePenLook(call.pen, pen) &&
                    std::abs(call.pen.widthF() - 3.0 * style.scale) < 1e-9 && call.points.size() == 2) {
                    const QPointF a = call.points[0], b = call.points[1];
                    swatch |= a.y() == b.y() && b.x() < at.x() && std::abs(a.y() - at.y()) < style.fontPixels * scale;
                }
            QVERIFY2(swatch, qPrintable(QStringLiteral("no %1 swatch beside '%2'").arg(colour.name(), label)));
        }
        bool title = false;
        for (const DrawnText &text : drawnTexts(painted.calls))
            title |= text.text == QString::fromStdString(scene.title);
        QVERIFY2(title, "the title is drawn");
    }

    void noLegendWithoutTheLegendStyle()
    {
        const Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("01-euler-spiral.json")).toStdString());
        const SceneSolution solution = solveForDisplay(scene);
        RenderStyle style;
        style.legend = false;
        const Painted painted = record(scene, solution, style, QSize(800, 600));
        const std::vector<DrawnText> texts = drawnTexts(painted.calls);
        QVERIFY2(texts.size() > 2, "the axes are labelled");
        for (const DrawnText &text : texts)
            for (std::size_t i = 0; i < scene.integrators.size(); ++i)
                QVERIFY2(text.text != legendLabel(scene, solution, i),
                         qPrintable(QStringLiteral("legend entry '%1' without a legend").arg(text.text)));
    }

    void unsolvedParticlesDrawnWhereTheyStart_data()
    {
        QTest::addColumn<QString>("file");
        for (const char *name : {"19-stiff-spring-chain.json", "20-cloth.json", "21-bouncing-ball.json"})
            QTest::newRow(name) << QDir(scenesDir()).filePath(QLatin1String(name));
    }

    /// Before anything is solved (a gallery thumbnail), a particle scene shows its particles at
    /// their initial positions: one disc per particle, centred on it.
    void unsolvedParticlesDrawnWhereTheyStart()
    {
        QFETCH(QString, file);
        const Scene scene = loadSceneFile(file.toStdString());
        const std::vector<double> start = initialStates(scene).front();
        const std::size_t count = start.size() / 4;
        RecordingDevice device(QSize(600, 400));
        const SceneRenderer renderer{RenderStyle{}};
        const QRectF target(0, 0, 600, 400);
        QPainter painter(&device);
        RenderInput input;
        input.scene = &scene;
        renderer.paint(painter, target, input);
        painter.end();
        const ViewTransform view = ViewTransform::ofScene(scene, renderer.plotRect(target));
        std::size_t discs = 0;
        for (const PaintCall &call : device.calls())
            if (call.kind == PaintCall::Ellipse)
                for (std::size_t i = 0; i < count; ++i) {
                    const QPointF centre = view.toPixel(start[2 * i], start[2 * i + 1]);
                    if (pixelDistance(call.points.boundingRect().center(), centre) < 1e-6) {
                        ++discs;
                        break;
                    }
                }
        QCOMPARE(discs, count);
    }

    void leavingRunEndsWhereItLeaves_data()
    {
        QTest::addColumn<double>("h");
        QTest::addColumn<QSize>("size");
        // Stiff drift, k = 1000, y0 = 1e-5, view |y| ≤ 2e-5: Euler multiplies y by 1 − hk.
        QTest::newRow("h = 0.0021 (×−1.1), wide") << 0.0021 << QSize(1000, 700);
        QTest::newRow("h = 0.0021, tall") << 0.0021 << QSize(500, 900);
        QTest::newRow("h = 0.0025 (×−1.5)") << 0.0025 << QSize(1000, 700);
        QTest::newRow("h = 0.003 (×−2)") << 0.003 << QSize(800, 800);
    }

    /// A run that grows out of the view is drawn up to where it leaves for good, not as a zig-zag
    /// across the canvas between points outside it (the frames interpolated on those crossings
    /// inside the view are not visits).
    void leavingRunEndsWhereItLeaves()
    {
        QFETCH(double, h);
        QFETCH(QSize, size);
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("03-stiff-drift.json")).toStdString());
        scene.integrators.resize(1);
        scene.integrators[0].solver.method = "euler";
        scene.integrators[0].solver.h = h;
        scene.integrators[0].solver.adaptive = false;
        const SceneSolution solution = solveForDisplay(scene);
        RenderStyle style;
        const Painted painted = record(scene, solution, style, size);
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        // The closed form y_k = y0 (1 − hk)^k: the first step end beyond the plot's 20 px margin.
        const double k = 1000, y0 = scene.seeds[0][1];
        int leaves = 0;
        while (painted.plot.adjusted(0, -20, 0, 20).contains(QPointF(painted.plot.center().x(), view.toPixel(0, y0 * std::pow(1 - h * k, leaves)).y())))
            ++leaves;
        QVERIFY(leaves > 1);
        double right = -1e300;
        const QPen pen = integratorPen(scene.integrators, 0, 1.0);
        for (const PaintCall &call : painted.calls)
            if (isTrajectoryPen(call, pen, style))
                for (const QPointF &p : call.points)
                    right = std::max(right, p.x());
        // Drawn through step `leaves − 1` (inside) to step `leaves` (outside, clipped), no further.
        const double last = view.toPixel(leaves * h, 0).x(), before = view.toPixel((leaves - 1) * h, 0).x();
        QVERIFY2(right >= before - 1e-6 && right <= last + 1e-6,
                 qPrintable(QStringLiteral("drawn to x = %1 px; it leaves between %2 and %3 px (step %4)").arg(right).arg(before).arg(last).arg(leaves)));
    }

    void divergedRunIsClippedAndQuick_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1600x1000") << QSize(1600, 1000);
        QTest::newRow("400x300") << QSize(400, 300);
    }

    void divergedRunIsClippedAndQuick()
    {
        QFETCH(QSize, size);
        const Scene scene = divergedScene();
        const SceneSolution solution = solveForDisplay(scene);
        QCOMPARE(solution.runs.size(), std::size_t(2));
        const SceneRun &euler = solution.runs[0];
        QCOMPARE(euler.integrator, std::size_t(0));
        QCOMPARE(euler.result.status, RunStatus::NonFinite);
        double largest = 0;
        for (double v : euler.trajectory.states)
            if (std::isfinite(v))
                largest = std::max(largest, std::abs(v));
        QVERIFY2(largest > 1e250, qPrintable(QStringLiteral("Euler reached only |y| = %1").arg(largest)));
        QCOMPARE(solution.runs[1].result.status, RunStatus::Ok);

        RenderStyle style;
        QElapsedTimer clock;
        clock.start();
        const Painted painted = record(scene, solution, style, size);
        const qint64 recordedMs = clock.elapsed();
        QVERIFY2(recordedMs < kQuickMs, qPrintable(QStringLiteral("recording took %1 ms").arg(recordedMs)));

        // Nothing anywhere beyond ±1e5, nothing non-finite.
        for (const PaintCall &call : painted.calls)
            for (const QPointF &p : call.points)
                QVERIFY2(std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= 1e5 && std::abs(p.y()) <= 1e5,
                         qPrintable(QStringLiteral("a primitive (kind %1, pen %2, %3 points) at (%4, %5)")
                                        .arg(call.kind).arg(call.pen.color().name()).arg(call.points.size()).arg(p.x()).arg(p.y())));
        // Euler's strokes are clipped to the plot and its 20 px margin, and thin (it failed).
        // Its first step multiplies y by 1 − hk = −99 999: it leaves the plot at once and never
        // comes back, so all that is drawn is that one step, from the seed to the margin; not
        // the zig-zag across the canvas of the 99 steps after it.
        const QRectF margin = painted.plot.adjusted(-20 - kPixelEpsilon, -20 - kPixelEpsilon, 20 + kPixelEpsilon, 20 + kPixelEpsilon);
        const QPen colour = integratorPen(scene.integrators, 0, 1.0);
        std::vector<const PaintCall *> lines;
        for (const PaintCall &call : painted.calls) {
            QVERIFY2(!isTrajectoryPen(call, colour, style, false), "the failed run is drawn at full width");
            if (!isTrajectoryPen(call, colour, style, true))
                continue;
            lines.push_back(&call);
            for (const QPointF &p : call.points)
                QVERIFY2(margin.contains(p), qPrintable(QStringLiteral("Euler drawn at (%1, %2), the plot is (%3, %4)–(%5, %6)")
                                                            .arg(p.x()).arg(p.y()).arg(painted.plot.left()).arg(painted.plot.top())
                                                            .arg(painted.plot.right()).arg(painted.plot.bottom())));
        }
        QCOMPARE(lines.size(), std::size_t(1));
        QCOMPARE(lines.front()->points.size(), qsizetype(2));
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        QVERIFY(pixelDistance(lines.front()->points[0], view.toPixel(0, 1e-5)) <= kPixelEpsilon);
        const double endY = lines.front()->points[1].y();
        QVERIFY2(std::min(std::abs(endY - (painted.plot.top() - 20)), std::abs(endY - (painted.plot.bottom() + 20))) < 1e-6,
                 qPrintable(QStringLiteral("the step ends at y = %1 px, not on the margin").arg(endY)));
        // The legend says how it ended.
        bool legend = false;
        for (const DrawnText &text : drawnTexts(painted.calls))
            legend |= text.text == legendLabel(scene, solution, 0);
        QVERIFY2(legend, qPrintable(QStringLiteral("no legend entry '%1'").arg(legendLabel(scene, solution, 0))));
        QVERIFY(legendLabel(scene, solution, 0).endsWith(QStringLiteral("(non-finite)")));

        // Rasterised, it is as quick, and Euler's colour is on the picture.
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        clock.restart();
        {
            QPainter painter(&image);
            SceneRenderer(style).paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), renderInput(solution, scene, std::nan("")));
        }
        const qint64 rasterMs = clock.elapsed();
        QVERIFY2(rasterMs < kQuickMs, qPrintable(QStringLiteral("painting took %1 ms").arg(rasterMs)));
        int eulerPixels = 0;
        for (int y = 0; y < size.height(); ++y)
            for (int x = 0; x < size.width(); ++x)
            {
                const QRgb p = image.pixel(x, y);
                eulerPixels += std::abs(qRed(p) - colour.color().red()) <= 24 && std::abs(qGreen(p) - colour.color().green()) <= 24 &&
                                       std::abs(qBlue(p) - colour.color().blue()) <= 24
                                   ? 1
                                   : 0;
            }
        QVERIFY2(eulerPixels > 0, "Euler's zig-zag shows on the picture");
    }
    // While a recompute delivers its runs, those in so far are drawn as the finished picture draws
    // them: the width and the coincidence marks follow the scene's number of runs (its seeds × its
    // enabled integrators, RenderInput::shownRunCount), not the number that has arrived. Two rk4
    // rows at one step coincide, so a picture of few runs marks the second as lying on the first.
    void runsInSoFarAreDrawnAsTheFinishedPicture_data()
    {
        QTest::addColumn<int>("seeds");
        QTest::addColumn<bool>("bothEnabled");
        QTest::addColumn<int>("given"); // runs in so far (of seeds × enabled integrators)
        QTest::addColumn<bool>("dense"); // past SceneRenderer::kDenseRuns when all are in
        QTest::newRow("150 seeds × 2 (300 runs), 4 in") << 150 << true << 4 << false;
        QTest::newRow("151 seeds × 2 (302 runs), 4 in") << 151 << true << 4 << true;
        QTest::newRow("151 seeds × 2 (302 runs), all in") << 151 << true << 302 << true;
        QTest::newRow("151 seeds × 2, the second row off (151 runs), 4 in") << 151 << false << 4 << false;
        QTest::newRow("301 seeds × 2, the second row off (301 runs), 4 in") << 301 << false << 4 << true;
    }

    void runsInSoFarAreDrawnAsTheFinishedPicture()
    {
        QFETCH(int, seeds);
        QFETCH(bool, bothEnabled);
        QFETCH(int, given);
        QFETCH(bool, dense);
        Scene scene;
        scene.field = PresetFieldDef{"rotation", {}};
        scene.view.x = {-2, 2};
        scene.view.y = {-2, 2};
        scene.time = {0, 1, 0.1};
        for (int j = 0; j < seeds; ++j)
            scene.seeds.push_back({0.5 + 1.0 * j / seeds, 0});
        IntegratorDef rk4;
        rk4.solver.method = "rk4";
        rk4.solver.h = 0.1;
        scene.integrators = {rk4, rk4};
        scene.integrators[1].enabled = bothEnabled;
        const SceneSolution solution = solveForDisplay(scene);
        RenderInput input = renderInput(solution, scene, std::nan(""));
        const std::size_t all = std::size_t(seeds) * (bothEnabled ? 2 : 1);
        QCOMPARE(input.runs.size(), all);
        // In so far: the first seeds' runs of every row, as a recompute delivers them.
        const std::size_t rows = bothEnabled ? 2 : 1;
        std::vector<RenderRun> inSoFar;
        for (const RenderRun &run : input.runs)
            if (run.seed < std::size_t(given) / rows)
                inSoFar.push_back(run);
        input.runs = inSoFar;
        QCOMPARE(input.runs.size(), std::size_t(given));

        const RenderStyle style;
        const SceneRenderer renderer(style);
        const double width = dense ? 1.0 : style.lineWidth;
        RecordingDevice device(QSize(800, 800));
        const QRectF target(0, 0, 800, 800);
        {
            QPainter painter(&device);
            renderer.paint(painter, target, input);
        }
        const QColor colour = integratorPen(scene.integrators, 0, 1.0).color();
        int strokes = 0;
        for (const PaintCall &call : device.calls())
            if (call.kind == PaintCall::Polyline && call.pen.color() == colour && call.pen.style() == Qt::SolidLine) {
                ++strokes;
                QVERIFY2(std::abs(call.pen.widthF() - width) < 1e-9,
                         qPrintable(QStringLiteral("a run drawn %1 px wide, the finished picture's are %2 px")
                                        .arg(call.pen.widthF()).arg(width)));
            }
        QVERIFY2(strokes >= given / int(rows), qPrintable(QStringLiteral("%1 strokes of %2 runs").arg(strokes).arg(given)));

        const std::vector<RunCoincidence> marks =
            runCoincidences(ViewTransform::ofScene(scene, renderer.plotRect(target)), input, SceneRenderer::kDenseRuns);
        int under = 0;
        for (const RunCoincidence &mark : marks)
            under += mark.under >= 0 ? 1 : 0;
        // Sparse, the second row's runs lie on the first's and are marked; dense, none is compared.
        QCOMPARE(under, !dense && bothEnabled ? given / 2 : 0);
        QCOMPARE(input.shownRunCount(), all);
    }

    // The same in 3-D: up to kDenseRuns curves nearer the camera are drawn wider (the depth cue),
    // past it every curve is 1 px, and the runs in so far already are. Lorenz, one rk4 row.
    void runsInSoFarIn3dAreDrawnAsTheFinishedPicture_data()
    {
        QTest::addColumn<int>("seeds");
        QTest::addColumn<bool>("dense");
        QTest::newRow("150 seeds, 4 in") << 150 << false;
        QTest::newRow("301 seeds, 4 in") << 301 << true;
    }

    void runsInSoFarIn3dAreDrawnAsTheFinishedPicture()
    {
        QFETCH(int, seeds);
        QFETCH(bool, dense);
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("26-lorenz-3d.json")).toStdString());
        QVERIFY(view3dActive(scene));
        scene.show.exact = false;
        for (IntegratorDef &i : scene.integrators)
            i.enabled = &i == &scene.integrators.front();
        scene.time.t1 = scene.time.t0 + 0.5;
        const std::vector<double> first = scene.seeds.front();
        scene.seeds.clear();
        for (int j = 0; j < seeds; ++j)
            scene.seeds.push_back({first[0] + 0.01 * j, first[1], first[2]});
        const SceneSolution solution = solveForDisplay(scene);
        RenderInput input = renderInput(solution, scene, std::nan(""));
        QCOMPARE(input.runs.size(), std::size_t(seeds));
        input.runs.resize(4);
        QCOMPARE(input.shownRunCount(), std::size_t(seeds));

        const RenderStyle style;
        RecordingDevice device(QSize(800, 800));
        {
            QPainter painter(&device);
            SceneRenderer(style).paint(painter, QRectF(0, 0, 800, 800), input);
        }
        int curves = 0;
        double widest = 0, thinnest = 1e9;
        for (const PaintCall &call : device.calls())
            if (call.kind == PaintCall::Polyline) { // only the curves are polylines in 3-D
                ++curves;
                widest = std::max(widest, call.pen.widthF());
                thinnest = std::min(thinnest, call.pen.widthF());
            }
        QVERIFY2(curves >= 4, qPrintable(QStringLiteral("%1 pieces of curve").arg(curves)));
        if (dense) {
            QCOMPARE(widest, 1.0);
            QCOMPARE(thinnest, 1.0);
        } else {
            QVERIFY2(widest > 1.5, qPrintable(QStringLiteral("the widest curve is %1 px").arg(widest)));
        }
    }

    // A particle scene's runs are one per enabled integrator, whatever seeds it lists.
    void shownRunCountOfAParticleScene()
    {
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("21-bouncing-ball.json")).toStdString());
        QVERIFY(std::holds_alternative<ParticlesDef>(scene.field));
        scene.seeds = {{0, 0}, {1, 1}, {2, 2}};
        std::size_t enabled = 0;
        for (const IntegratorDef &i : scene.integrators)
            enabled += i.enabled ? 1 : 0;
        QVERIFY(enabled > 0);
        QCOMPARE(initialStateCount(scene), std::size_t(1));
        RenderInput input;
        input.scene = &scene;
        QCOMPARE(input.shownRunCount(), enabled);
        const bool wasEnabled = scene.integrators.front().enabled;
        scene.integrators.front().enabled = !wasEnabled;
        QCOMPARE(input.shownRunCount(), wasEnabled ? enabled - 1 : enabled + 1);
        RenderInput none;
        QCOMPARE(none.shownRunCount(), std::size_t(0));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestRenderer)
#include "test_renderer.moc"
