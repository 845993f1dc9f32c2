// Presentation mode and the keyboard-driven lecture, offscreen: F11 makes the window full screen and
// hides the docks, the menu bar and the mode toolbar, and F11 or Esc restores exactly the docks that
// were visible; the renderer's scale multiplies a curve's stroke width, an arrow's and the axis
// font; Page Down and Page Up walk the gallery (stopping at its ends, asking about unsaved
// changes); '.' and ',' (and the arrows while presenting) move the animation by exactly one frame;
// the lesson overlay (?) shows the scene's title and texts, follows a scene change, hides for a
// scene without texts and stays out of exports; Help ▸ Keyboard Shortcuts lists the keys.

#include "recording_device.h"
#include "ui_support.h"

#include "fieldlab/scene_solution.h"
#include "render/integrator_pen.h"
#include "render/scene_renderer.h"
#include "widgets/animation_clock.h"
#include "widgets/lesson_overlay.h"
#include "widgets/presentation_mode.h"
#include "widgets/scene_document.h"
#include "widgets/shortcuts_dialog.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QSet>
#include <QTemporaryDir>
#include <QLabel>
#include <QTest>
#include <QToolBar>

#include <algorithm>
#include <cmath>

namespace fieldlab {

using namespace testing;

namespace {

/// The names of the window's docks that are shown, sorted.
QStringList visibleDocks(const MainWindow &window)
{
    QStringList names;
    for (const QDockWidget *dock : window.findChildren<QDockWidget *>())
        if (dock->isVisible())
            names << dock->objectName();
    names.sort();
    return names;
}

QStringList allDocks(const MainWindow &window)
{
    QStringList names;
    for (const QDockWidget *dock : window.findChildren<QDockWidget *>())
        names << dock->objectName();
    names.sort();
    return names;
}

/// A window shown and active, so that its shortcuts take keys; no question is ever shown.
struct ShownWindow {
    MainWindow window;
    int asked = 0;
    QMessageBox::StandardButton answer = QMessageBox::Discard;

    ShownWindow()
    {
        window.setAsker([this](const QString &, QMessageBox::StandardButtons) {
            ++asked;
            return answer;
        });
        window.show();
        window.activateWindow();
    }
    /// Active, the canvas holding the focus (a line editor with the focus would take '.' as text).
    bool ready()
    {
        if (!QTest::qWaitForWindowActive(&window))
            return false;
        window.canvas()->setFocus();
        return true;
    }
};

QString titleOf(const QString &path) { return QString::fromStdString(resourceScene(path).title); }

/// The recorded text items' pixel sizes, and the distinct pen widths of Euler's polylines and of
/// the solid lines (arrows, legend swatches), in 1e-9 px.
struct Recorded {
    QList<int> textPixels;
    QSet<qint64> curveWidths;
    QSet<qint64> lineWidths;
};

qint64 nanopixels(double width) { return qRound64(width * 1e9); }

QSet<qint64> scaled(const QSet<qint64> &widths, double scale)
{
    QSet<qint64> out;
    for (qint64 w : widths)
        out.insert(nanopixels(w * 1e-9 * scale));
    return out;
}

Recorded recordAt(double scale, const Scene &scene, const SceneSolution &solution)
{
    RenderStyle style;
    style.scale = scale;
    RecordingDevice device(QSize(1200, 800));
    QPainter painter(&device);
    SceneRenderer(style).paint(painter, QRectF(0, 0, 1200, 800), renderInput(solution, scene, std::nan("")));
    painter.end();
    Recorded r;
    const QColor euler = integratorColor(scene.integrators, 0);
    for (const PaintCall &call : device.calls()) {
        if (call.kind == PaintCall::Text)
            r.textPixels << call.font.pixelSize();
        else if (call.kind == PaintCall::Polyline && call.pen.color() == euler && call.pen.style() == Qt::SolidLine)
            r.curveWidths.insert(nanopixels(call.pen.widthF()));
        else if (call.kind == PaintCall::Lines && call.pen.style() == Qt::SolidLine)
            r.lineWidths.insert(nanopixels(call.pen.widthF()));
    }
    return r;
}

/// A shown 1000 × 700 canvas with a lesson panel over its plot (margins 80, 30, 20, 40).
struct OverlayOnCanvas {
    static inline const QMarginsF margins{80, 30, 20, 40};
    QWidget canvas;
    LessonOverlay overlay{&canvas};
    OverlayOnCanvas()
    {
        canvas.resize(1000, 700);
        canvas.show();
        overlay.setPlotMargins(margins);
    }
    bool exposed() { return QTest::qWaitForWindowExposed(&canvas); }
};

} // namespace

class TestPresentation : public QObject {
    Q_OBJECT

private slots:
    void f11EntersAndRestoresExactlyTheVisibleDocks_data()
    {
        QTest::addColumn<QStringList>("shown");
        QTest::addColumn<int>("leaveKey");
        const QStringList standard{QStringLiteral("integrators"), QStringLiteral("scene"), QStringLiteral("time-series")};
        QTest::newRow("the default docks, F11 leaves") << standard << int(Qt::Key_F11);
        QTest::newRow("the default docks, Esc leaves") << standard << int(Qt::Key_Escape);
        QTest::newRow("the analysis shown too")
            << QStringList{QStringLiteral("analysisDock"), QStringLiteral("integrators"), QStringLiteral("scene"),
                           QStringLiteral("time-series")}
            << int(Qt::Key_F11);
        QTest::newRow("the integrators only") << QStringList{QStringLiteral("integrators")} << int(Qt::Key_F11);
        QTest::newRow("no dock") << QStringList{} << int(Qt::Key_Escape);
    }

    void f11EntersAndRestoresExactlyTheVisibleDocks()
    {
        QFETCH(QStringList, shown);
        QFETCH(int, leaveKey);
        ShownWindow w;
        MainWindow &window = w.window;
        for (QDockWidget *dock : window.findChildren<QDockWidget *>())
            dock->setVisible(shown.contains(dock->objectName()));
        QVERIFY(w.ready());
        QCOMPARE(allDocks(window), (QStringList{QStringLiteral("analysisDock"), QStringLiteral("integrators"),
                                                QStringLiteral("scene"), QStringLiteral("time-series")}));
        QCOMPARE(visibleDocks(window), shown);
        QToolBar *modes = window.findChild<QToolBar *>(QStringLiteral("modes"));
        QToolBar *animation = window.findChild<QToolBar *>(QStringLiteral("animation"));
        QVERIFY(modes != nullptr && animation != nullptr);
        QVERIFY(!window.isFullScreen());
        const double barPoints = animation->font().pointSizeF();

        QTest::keyClick(&window, Qt::Key_F11);
        QVERIFY(window.presentation()->isActive());
        QVERIFY(window.isFullScreen());
        QCOMPARE(visibleDocks(window), QStringList());
        QVERIFY(!window.menuBar()->isVisible());
        QVERIFY(!modes->isVisible());
        QVERIFY(animation->isVisible());
        QCOMPARE(animation->font().pointSizeF(), barPoints * 1.5);
        QCOMPARE(window.canvas()->renderStyle().scale, kPresentationScale);
        QCOMPARE(window.lessonOverlay()->scale(), kPresentationScale);
        QVERIFY(window.findChild<QAction *>(QStringLiteral("presentation-mode"))->isChecked());

        QTest::keyClick(&window, Qt::Key(leaveKey));
        QVERIFY(!window.presentation()->isActive());
        QVERIFY(!window.isFullScreen());
        QCOMPARE(visibleDocks(window), shown);
        QVERIFY(window.menuBar()->isVisible());
        QVERIFY(modes->isVisible());
        QCOMPARE(animation->font().pointSizeF(), barPoints);
        QCOMPARE(window.canvas()->renderStyle().scale, 1.0);
        QCOMPARE(window.lessonOverlay()->scale(), 1.0);
        QVERIFY(!window.findChild<QAction *>(QStringLiteral("presentation-mode"))->isChecked());
    }

    void theRendererScaleMultipliesStrokesAndFonts_data()
    {
        QTest::addColumn<double>("scale");
        QTest::newRow("presentation") << kPresentationScale;
        QTest::newRow("2.5") << 2.5;
        QTest::newRow("0.5") << 0.5;
    }

    /// Against scale 1 on the Euler spiral: Euler's curve 2 px, the arrows 1.3 px, the axis
    /// labels 13 px; at scale s they are 2s, 1.3s and round(13s), and every solid line's width is
    /// multiplied by s.
    void theRendererScaleMultipliesStrokesAndFonts()
    {
        QFETCH(double, scale);
        const Scene scene = loadSceneFile(QStringLiteral(FIELDLAB_SCENES_DIR "/01-euler-spiral.json").toStdString());
        const SceneSolution solution = solveForDisplay(scene);
        const Recorded one = recordAt(1.0, scene, solution), big = recordAt(scale, scene, solution);
        QCOMPARE(one.curveWidths, QSet<qint64>{nanopixels(2.0)});
        QVERIFY(one.lineWidths.contains(nanopixels(1.3)));
        // The tick labels are the most common text size.
        auto mostCommon = [](QList<int> sizes) {
            std::sort(sizes.begin(), sizes.end());
            int best = sizes.front(), bestCount = 0;
            for (int s : sizes)
                if (const int c = int(sizes.count(s)); c > bestCount) {
                    best = s;
                    bestCount = c;
                }
            return best;
        };
        QCOMPARE(mostCommon(one.textPixels), 13);
        QCOMPARE(big.curveWidths, QSet<qint64>{nanopixels(2.0 * scale)});
        QVERIFY(big.lineWidths.contains(nanopixels(1.3 * scale)));
        QCOMPARE(big.lineWidths, scaled(one.lineWidths, scale));
        QCOMPARE(mostCommon(big.textPixels), int(std::round(13 * scale)));
    }

    void pageKeysWalkTheGallery_data()
    {
        QTest::addColumn<int>("start"); // a gallery index, or −1 for a scene that is not in the gallery
        QTest::addColumn<int>("key");
        QTest::addColumn<int>("expected"); // −1: the scene stays
        QTest::addColumn<QString>("message");
        QTest::addColumn<int>("asked"); // questions about unsaved changes (a scene of one's own is unsaved)
        const int last = int(MainWindow::galleryPaths().size()) - 1;
        QTest::newRow("1 → 2") << 0 << int(Qt::Key_PageDown) << 1 << QString() << 0;
        QTest::newRow("2 → 1") << 1 << int(Qt::Key_PageUp) << 0 << QString() << 0;
        QTest::newRow("10 → 11") << 9 << int(Qt::Key_PageDown) << 10 << QString() << 0;
        QTest::newRow("the last but one → the last") << last - 1 << int(Qt::Key_PageDown) << last << QString() << 0;
        QTest::newRow("the first: Page Up stays") << 0 << int(Qt::Key_PageUp) << -1
                                                  << QStringLiteral("This is the first lesson of the gallery.") << 0;
        QTest::newRow("the last: Page Down stays") << last << int(Qt::Key_PageDown) << -1
                                                   << QStringLiteral("This is the last lesson of the gallery.") << 0;
        QTest::newRow("not in the gallery: Page Down opens the first") << -1 << int(Qt::Key_PageDown) << 0 << QString() << 1;
        QTest::newRow("not in the gallery: Page Up opens the last") << -1 << int(Qt::Key_PageUp) << last << QString() << 1;
    }

    void pageKeysWalkTheGallery()
    {
        QFETCH(int, start);
        QFETCH(int, key);
        QFETCH(int, expected);
        QFETCH(QString, message);
        QFETCH(int, asked);
        const QStringList paths = MainWindow::galleryPaths();
        // The window's gallery is the scene files, each once.
        QCOMPARE(paths.size(), QDir(QStringLiteral(FIELDLAB_SCENES_DIR)).entryList({QStringLiteral("*.json")}, QDir::Files).size());
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        if (start >= 0) {
            QVERIFY(window.openScene(paths[start]));
        } else {
            Scene scene = defaultScene();
            scene.title = "A scene of one's own";
            window.setScene(scene);
        }
        const QString before = QString::fromStdString(window.scene().title);
        QTest::keyClick(&window, Qt::Key(key));
        const QString after = QString::fromStdString(window.scene().title);
        if (expected < 0) {
            QCOMPARE(after, before);
            QCOMPARE(window.statusBar()->currentMessage(), message);
        } else {
            QCOMPARE(after, titleOf(paths[expected]));
            QCOMPARE(window.galleryIndex(), expected);
        }
        QCOMPARE(w.asked, asked);
    }

    void pageDownAsksAboutUnsavedChanges()
    {
        const QStringList paths = MainWindow::galleryPaths();
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        QVERIFY(window.openScene(paths[2]));
        window.addSeed(QPointF(0.5, 0.5));
        QVERIFY(window.isModified());
        w.answer = QMessageBox::Cancel;
        QTest::keyClick(&window, Qt::Key_PageDown);
        QCOMPARE(w.asked, 1);
        QCOMPARE(QString::fromStdString(window.scene().title), titleOf(paths[2]));
        w.answer = QMessageBox::Discard;
        QTest::keyClick(&window, Qt::Key_PageDown);
        QCOMPARE(w.asked, 2);
        QCOMPARE(QString::fromStdString(window.scene().title), titleOf(paths[3]));
        QTest::keyClick(&window, Qt::Key_PageUp); // unmodified: no question
        QCOMPARE(w.asked, 2);
        QCOMPARE(QString::fromStdString(window.scene().title), titleOf(paths[2]));
    }

    void stepKeysMoveExactlyOneFrame_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<bool>("backward");   // the scene's direction of time reversed
        QTest::addColumn<bool>("presenting"); // the arrows, bound only while presenting
        QTest::addColumn<int>("steps");
        QTest::newRow("Euler spiral, frame 0.02") << QStringLiteral(":/scenes/01-euler-spiral.json") << false << false << 5;
        QTest::newRow("stiff Van der Pol, frame 2") << QStringLiteral(":/scenes/08-van-der-pol-stiff.json") << false << false << 3;
        QTest::newRow("backward in time") << QStringLiteral(":/scenes/07-van-der-pol.json") << true << false << 4;
        QTest::newRow("presenting, the arrows") << QStringLiteral(":/scenes/01-euler-spiral.json") << false << true << 2;
    }

    void stepKeysMoveExactlyOneFrame()
    {
        QFETCH(QString, path);
        QFETCH(bool, backward);
        QFETCH(bool, presenting);
        QFETCH(int, steps);
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        Scene scene = resourceScene(path);
        if (backward)
            scene.time.direction = TimeDirection::Backward;
        window.setScene(scene);
        if (presenting)
            window.presentation()->setActive(true);
        const Qt::Key forward = presenting ? Qt::Key_Right : Qt::Key_Period;
        const Qt::Key back = presenting ? Qt::Key_Left : Qt::Key_Comma;
        const double t0 = scene.time.t0, frame = scene.time.frame * (backward ? -1 : 1);
        QVERIFY(std::isnan(window.canvas()->time())); // the whole trajectories, until a key moves time
        auto *readout = window.findChild<QLabel *>(QStringLiteral("timeReadout"));
        QVERIFY(readout != nullptr);
        QVERIFY2(readout->text().startsWith(QStringLiteral("whole runs, t = ")), qPrintable(readout->text()));

        for (int n = 1; n <= steps; ++n) {
            QTest::keyClick(&window, forward);
            QCOMPARE(window.canvas()->time(), t0 + n * frame);
            QCOMPARE(readout->text(), QStringLiteral("t = %1").arg(t0 + n * frame, 0, 'g', 4));
        }
        for (int n = steps - 1; n >= 0; --n) {
            QTest::keyClick(&window, back);
            QCOMPARE(window.canvas()->time(), t0 + n * frame);
        }
        QTest::keyClick(&window, back); // the start is the first frame
        QCOMPARE(window.canvas()->time(), t0);

        // A step pauses a playing animation and lands on the next frame after it.
        QTest::keyClick(&window, Qt::Key_Space);
        QVERIFY(window.isPlaying());
        QTest::keyClick(&window, forward);
        QVERIFY(!window.isPlaying());
        const double n = (window.canvas()->time() - t0) / frame;
        QCOMPARE(n, std::round(n));
    }

    void geometricFramesStepOneFrame_data()
    {
        QTest::addColumn<bool>("presenting");
        QTest::addColumn<int>("steps");
        QTest::newRow("Robertson, the frame keys") << false << 25;
        QTest::newRow("Robertson, presenting: the arrows") << true << 3;
    }

    /// Robertson's frames are geometric (issue 13): t0, 1e-6, 1e-6·r, … to 1e11, r = 10^(1/20);
    /// each key moves exactly one of them, both ways.
    void geometricFramesStepOneFrame()
    {
        QFETCH(bool, presenting);
        QFETCH(int, steps);
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        const Scene scene = resourceScene(QStringLiteral(":/scenes/11-robertson.json"));
        QCOMPARE(int(scene.time.frames), int(FrameSpacing::Geometric));
        window.setScene(scene);
        if (presenting)
            window.presentation()->setActive(true);
        const Qt::Key forward = presenting ? Qt::Key_Right : Qt::Key_Period;
        const Qt::Key back = presenting ? Qt::Key_Left : Qt::Key_Comma;
        // The frames stated apart from the code: t_n = 1e-6 · 10^((n − 1)/20) for n ≥ 1.
        auto expected = [](int n) { return n == 0 ? 0.0 : 1e-6 * std::pow(10.0, (n - 1) / 20.0); };
        for (int n = 1; n <= steps; ++n) {
            QTest::keyClick(&window, forward);
            const double t = window.canvas()->time();
            QVERIFY2(std::abs(t / expected(n) - 1) <= 1e-12, qPrintable(QStringLiteral("frame %1 at %2, expected %3")
                                                                            .arg(n).arg(t, 0, 'g', 17).arg(expected(n), 0, 'g', 17)));
        }
        for (int n = steps - 1; n >= 0; --n) {
            QTest::keyClick(&window, back);
            const double t = window.canvas()->time();
            QVERIFY2(n == 0 ? t == 0 : std::abs(t / expected(n) - 1) <= 1e-12,
                     qPrintable(QStringLiteral("back to frame %1 at %2").arg(n).arg(t, 0, 'g', 17)));
        }
    }

    void clockOnGeometricFrames_data()
    {
        QTest::addColumn<double>("fraction");
        QTest::addColumn<double>("time"); // what seek(fraction) gives, stated apart from the code
        // 341 frames after t0 = 0: position p = fraction · 341; t = 1e-6 · 10^((p − 1)/20) for p ≥ 1.
        QTest::newRow("the start") << 0.0 << 0.0;
        QTest::newRow("one frame in: the first frame") << 1.0 / 341 << 1e-6;
        QTest::newRow("half-way: 10^2.5") << 0.5 << 1e-6 * std::pow(10.0, (170.5 - 1) / 20);
        QTest::newRow("three quarters") << 0.75 << 1e-6 * std::pow(10.0, (255.75 - 1) / 20);
        QTest::newRow("the end") << 1.0 << 1e11;
    }

    /// The time slider and playing map the animation's clock to geometric frames: seek and the
    /// slider's fraction are each other's inverse, and playing at 1× goes through 17 decades
    /// in 10 s, 1.7 decades each second wherever it is.
    void clockOnGeometricFrames()
    {
        QFETCH(double, fraction);
        QFETCH(double, time);
        QTemporaryDir dir;
        SceneDocument document(dir.filePath(QStringLiteral("recovery.json")));
        document.setScene(resourceScene(QStringLiteral(":/scenes/11-robertson.json")));
        AnimationClock clock(&document);
        clock.seek(fraction);
        QVERIFY2(time == 0 ? clock.time() == 0 : std::abs(clock.time() / time - 1) <= 1e-12,
                 qPrintable(QStringLiteral("seek(%1) at t = %2, expected %3").arg(fraction).arg(clock.time(), 0, 'g', 17).arg(time, 0, 'g', 17)));
        QVERIFY(std::abs(clock.fraction() - fraction) <= 1e-12);
        if (fraction >= 1.0 / 341 && fraction <= 0.75) {
            const double before = clock.time();
            clock.advanceBy(1.0); // one second of wall time at 1×: 341 frames / 10 s, 20 a decade
            const double decades = std::log10(clock.time() / before);
            QVERIFY2(std::abs(decades - 1.705) <= 1e-9, qPrintable(QStringLiteral("%1 decades in a second").arg(decades, 0, 'g', 17)));
        }
    }

    void clockOnUniformFramesUnchanged()
    {
        // The Euler spiral: frames every 0.02 over [0, 2π]; a second at 1× is a tenth of the span.
        QTemporaryDir dir;
        SceneDocument document(dir.filePath(QStringLiteral("recovery.json")));
        const Scene scene = resourceScene(QStringLiteral(":/scenes/01-euler-spiral.json"));
        document.setScene(scene);
        AnimationClock clock(&document);
        const double span = scene.time.t1 - scene.time.t0;
        clock.seek(0.25);
        QVERIFY(std::abs(clock.time() - (scene.time.t0 + 0.25 * span)) <= 1e-12);
        clock.advanceBy(1.0);
        QVERIFY(std::abs(clock.time() - (scene.time.t0 + 0.35 * span)) <= 1e-12);
        clock.stepFrame(+1);
        const double n = (clock.time() - scene.time.t0) / scene.time.frame;
        QVERIFY2(n == std::round(n) && clock.time() > scene.time.t0 + 0.35 * span, qPrintable(QString::number(n, 'g', 17)));
    }

    void stepForwardStopsAtTheEnd()
    {
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        Scene scene = resourceScene(QStringLiteral(":/scenes/02-decay-stability.json"));
        scene.time.t1 = 0.1; // 2.5 frames of 0.04: the last step lands on t1 itself
        window.setScene(scene);
        for (double expected : {0.04, 0.08, 0.1, 0.1})
        {
            QTest::keyClick(&window, Qt::Key_Period);
            QCOMPARE(window.canvas()->time(), expected);
        }
        QTest::keyClick(&window, Qt::Key_Comma);
        QCOMPARE(window.canvas()->time(), 0.08);
    }

    void theOverlayShowsTheLessonAndFollowsTheScene()
    {
        const QStringList paths = MainWindow::galleryPaths();
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        QVERIFY(window.openScene(paths[0]));
        LessonOverlay *overlay = window.lessonOverlay();
        QAction *toggle = window.findChild<QAction *>(QStringLiteral("lesson-overlay"));
        QVERIFY(toggle != nullptr && toggle->isCheckable() && !toggle->isChecked());
        QVERIFY(!overlay->isVisible());

        QTest::keyClick(&window, Qt::Key_Question);
        QVERIFY(toggle->isChecked());
        QVERIFY(overlay->isVisible());
        for (int i : {0, 1}) {
            const Scene lesson = resourceScene(paths[i]);
            QCOMPARE(overlay->title(), QString::fromStdString(lesson.title));
            QCOMPARE(overlay->whatToDo(), QString::fromStdString(lesson.whatToDo));
            QCOMPARE(overlay->whatToLookFor(), QString::fromStdString(lesson.whatToLookFor));
            QVERIFY(overlay->isVisible());
            // Inside the plot, clear of the axes' labels.
            QVERIFY2(canvasPlot(*window.canvas()).contains(QRectF(overlay->geometry())),
                     qPrintable(QStringLiteral("%1,%2 %3×%4").arg(overlay->x()).arg(overlay->y())
                                    .arg(overlay->width()).arg(overlay->height())));
            QTest::keyClick(&window, Qt::Key_PageDown);
        }

        // Larger text while presenting: 15 px at scale 1, 27 px at 1.8.
        QCOMPARE(overlay->bodyPixelSize(), 15);
        window.presentation()->setActive(true);
        QCOMPARE(overlay->bodyPixelSize(), 27);
        QVERIFY(overlay->isVisible());
        window.presentation()->setActive(false);

        // A scene without texts: nothing to show, and the action says so.
        window.setScene(defaultScene());
        QVERIFY(toggle->isChecked());
        QVERIFY(!overlay->isVisible());
        QCOMPARE(toggle->toolTip(), QStringLiteral("This scene has no lesson texts to show."));
        QVERIFY(window.openScene(paths[4]));
        QVERIFY(overlay->isVisible());
        QCOMPARE(overlay->title(), titleOf(paths[4]));
        QTest::keyClick(&window, Qt::Key_Question);
        QVERIFY(!overlay->isVisible());
    }

    void theOverlayTakesTheEmptiestCorner_data()
    {
        QTest::addColumn<QString>("crowded"); // where the curves are: "left", "bottom", "nowhere", "everywhere"
        QTest::addColumn<int>("corner");
        QTest::newRow("curves on the left") << "left" << int(LessonOverlay::Corner::BottomRight);
        QTest::newRow("curves at the bottom") << "bottom" << int(LessonOverlay::Corner::TopLeft);
        QTest::newRow("no curve") << "nowhere" << int(LessonOverlay::Corner::BottomLeft);
        QTest::newRow("curves everywhere: the first corner stays") << "everywhere" << int(LessonOverlay::Corner::BottomLeft);
    }

    void theOverlayTakesTheEmptiestCorner()
    {
        QFETCH(QString, crowded);
        QFETCH(int, corner);
        QWidget canvas;
        canvas.resize(1000, 700);
        LessonOverlay overlay(&canvas);
        overlay.setPlotMargins(QMarginsF(80, 30, 20, 40));
        overlay.setLesson(QStringLiteral("A lesson"), QStringLiteral("Drag the seed."), QStringLiteral("It spirals out."));
        overlay.setRequested(true);
        overlay.setOccupancy([&](const QRectF &r) {
            if (crowded == QLatin1String("left"))
                return r.left() < 500 ? 100 : 0;
            if (crowded == QLatin1String("bottom"))
                return r.bottom() > 400 ? 100 : 0;
            return crowded == QLatin1String("everywhere") ? 100 : 0;
        });
        QCOMPARE(int(overlay.corner()), corner);
        const QRectF plot = QRectF(canvas.rect()).marginsRemoved(QMarginsF(80, 30, 20, 40));
        QVERIFY(plot.contains(QRectF(overlay.geometry())));
        const bool right = overlay.corner() == LessonOverlay::Corner::BottomRight;
        const bool top = overlay.corner() == LessonOverlay::Corner::TopLeft;
        QCOMPARE(right ? plot.right() - overlay.geometry().right() > 0 && overlay.x() > 500 : overlay.x() < 100, true);
        QCOMPARE(top ? overlay.y() < 100 : overlay.geometry().bottom() > 600, true);
    }

    void theOverlayNeverCoversASeed_data()
    {
        QTest::addColumn<QPointF>("seed"); // where a seed is drawn, in the canvas's pixels
        QTest::addColumn<int>("avoided");  // the corner it is in
        // The plot is 80..980 × 30..660; the panel is about 380 px wide.
        QTest::newRow("seed at the lower left") << QPointF(150, 600) << int(LessonOverlay::Corner::BottomLeft);
        QTest::newRow("seed at the upper left") << QPointF(150, 80) << int(LessonOverlay::Corner::TopLeft);
        QTest::newRow("seed at the lower right") << QPointF(900, 600) << int(LessonOverlay::Corner::BottomRight);
    }

    void theOverlayNeverCoversASeed()
    {
        QFETCH(QPointF, seed);
        QFETCH(int, avoided);
        OverlayOnCanvas shown;
        QVERIFY(shown.exposed());
        LessonOverlay &overlay = shown.overlay;
        overlay.setLesson(QStringLiteral("A lesson"), QStringLiteral("Drag the seed."), QStringLiteral("It spirals out."));
        overlay.setRequested(true);
        // No curve anywhere: without the seed the panel would take its first corner, the lower left.
        overlay.setOccupancy([](const QRectF &) { return 0; });
        overlay.setSeeds([&] { return std::vector<QPointF>{seed}; });
        QVERIFY(overlay.isVisible());
        QVERIFY(int(overlay.corner()) != avoided);
        const QRectF panel = QRectF(overlay.geometry()).adjusted(-8, -8, 8, 8);
        QVERIFY2(!panel.contains(seed), qPrintable(QStringLiteral("the panel %1,%2 %3×%4 covers the seed")
                                                       .arg(panel.x()).arg(panel.y()).arg(panel.width()).arg(panel.height())));
        // A seed weighs more than curves: crowded curves elsewhere do not send the panel onto it.
        overlay.setOccupancy([&](const QRectF &r) { return r.contains(seed) ? 0 : 100; });
        QVERIFY(int(overlay.corner()) != avoided);
    }

    void theOverlayNeverCoversTheLegend_data()
    {
        QTest::addColumn<double>("legendWidth"); // the legend's width, at the plot's upper right
        QTest::newRow("a short legend") << 200.0;
        QTest::newRow("a legend across the plot: the panel goes below it") << 880.0;
    }

    void theOverlayNeverCoversTheLegend()
    {
        QFETCH(double, legendWidth);
        OverlayOnCanvas shown;
        QVERIFY(shown.exposed());
        LessonOverlay &overlay = shown.overlay;
        const QString longText = QStringLiteral("Watch the curve. ").repeated(40);
        overlay.setLesson(QStringLiteral("A lesson"), longText, longText);
        // Curves everywhere but at the upper left: without the legend the panel would go there.
        overlay.setOccupancy([](const QRectF &r) { return r.top() < 200 && r.left() < 300 ? 0 : 100; });
        const QRectF fromCorner(-legendWidth - 8, 8, legendWidth, 150);
        overlay.setLegend([&] { return fromCorner; });
        overlay.setRequested(true);
        const QRectF legend = fromCorner.translated(QPointF(980, 30));
        QVERIFY2(!QRectF(overlay.geometry()).intersects(legend),
                 qPrintable(QStringLiteral("the panel %1,%2 %3×%4 covers the legend").arg(overlay.x()).arg(overlay.y())
                                .arg(overlay.width()).arg(overlay.height())));
        // It stays in the plot and within a quarter of the canvas.
        QVERIFY(QRectF(shown.canvas.rect()).marginsRemoved(OverlayOnCanvas::margins).contains(QRectF(overlay.geometry())));
        QVERIFY(overlay.width() * overlay.height() <= 0.25 * 1000 * 700);
    }

    void theOverlayTakesAtMostAQuarter_data()
    {
        QTest::addColumn<QSize>("canvas");
        QTest::addColumn<double>("scale");
        QTest::addColumn<bool>("paged"); // the text is too long for a quarter even at the smallest size
        QTest::newRow("1400x900") << QSize(1400, 900) << 1.0 << false;
        QTest::newRow("900x560") << QSize(900, 560) << 1.0 << false;
        QTest::newRow("600x400") << QSize(600, 400) << 1.0 << true;
        QTest::newRow("1920x1080 presenting") << QSize(1920, 1080) << kPresentationScale << false;
        QTest::newRow("1000x700 presenting") << QSize(1000, 700) << kPresentationScale << true;
    }

    void theOverlayTakesAtMostAQuarter()
    {
        QFETCH(QSize, canvas);
        QFETCH(double, scale);
        QFETCH(bool, paged);
        // The longest lesson texts of the gallery.
        QString whatToDo, whatToLookFor;
        for (const QString &path : MainWindow::galleryPaths()) {
            const Scene lesson = resourceScene(path);
            whatToDo = std::max(whatToDo, QString::fromStdString(lesson.whatToDo),
                                [](const QString &a, const QString &b) { return a.size() < b.size(); });
            whatToLookFor = std::max(whatToLookFor, QString::fromStdString(lesson.whatToLookFor),
                                     [](const QString &a, const QString &b) { return a.size() < b.size(); });
        }
        QWidget parent;
        parent.resize(canvas);
        parent.show();
        QVERIFY(QTest::qWaitForWindowExposed(&parent));
        LessonOverlay overlay(&parent);
        overlay.setScale(scale);
        overlay.setPlotMargins(SceneRenderer(RenderStyle{scale}).plotMargins());
        overlay.setLesson(QStringLiteral("A stiff spring chain: explicit methods explode"), whatToDo, whatToLookFor);
        overlay.setRequested(true);
        QVERIFY(overlay.isVisible());
        const double share = double(overlay.width()) * overlay.height() / (double(canvas.width()) * canvas.height());
        QVERIFY2(share <= 0.25 + 1e-9, qPrintable(QStringLiteral("the panel covers %1 % of the canvas").arg(100 * share)));
        QVERIFY(overlay.shownBodyPixelSize() >= overlay.minimumBodyPixelSize());
        QVERIFY(overlay.shownBodyPixelSize() <= overlay.bodyPixelSize());
        QCOMPARE(overlay.pageCount() > 1, paged);
        if (!paged) {
            QVERIFY(overlay.moreRect().isEmpty());
            return;
        }
        // Every page keeps within the quarter; a click on "more" turns to the next, the last back
        // to the first; the click goes no further (the canvas adds no seed there).
        QCOMPARE(overlay.page(), 0);
        for (int k = 1; k <= overlay.pageCount(); ++k) {
            const QRectF more = overlay.moreRect();
            QVERIFY(!more.isEmpty() && QRectF(overlay.geometry()).contains(more.center()));
            QTest::mouseClick(&parent, Qt::LeftButton, {}, more.center().toPoint());
            QCOMPARE(overlay.page(), k % overlay.pageCount());
            const double pageShare = double(overlay.width()) * overlay.height() / (double(canvas.width()) * canvas.height());
            QVERIFY2(pageShare <= 0.25 + 1e-9, qPrintable(QString::number(pageShare)));
        }
        // A click elsewhere turns nothing.
        QTest::mouseClick(&parent, Qt::LeftButton, {}, QPoint(canvas.width() - 5, 5));
        QCOMPARE(overlay.page(), 0);
    }

    void theOverlayStaysOutOfExports()
    {
        QTemporaryDir dir;
        ShownWindow w;
        MainWindow &window = w.window;
        QVERIFY(w.ready());
        QVERIFY(window.openScene(MainWindow::galleryPaths()[0]));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
        const QString without = dir.filePath(QStringLiteral("without.png")), with = dir.filePath(QStringLiteral("with.png"));
        QVERIFY(window.exportImage(without, QSize(800, 600)));
        QTest::keyClick(&window, Qt::Key_Question);
        QVERIFY(window.lessonOverlay()->isVisible());
        QVERIFY(window.exportImage(with, QSize(800, 600)));
        QCOMPARE(QImage(with), QImage(without));
        // While the canvas itself shows it.
        const QImage grabbed = window.canvas()->grab().toImage();
        // In the panel's left padding, where no text is: the dark panel over the white plot.
        const QRect panel = window.lessonOverlay()->geometry();
        const QPoint padding(panel.left() + 5, panel.center().y());
        QVERIFY2(qGray(grabbed.pixel(padding * grabbed.devicePixelRatio())) < 80,
                 qPrintable(QString::number(qGray(grabbed.pixel(padding * grabbed.devicePixelRatio())))));
    }

    void theShortcutsDialogListsTheKeys_data()
    {
        QTest::addColumn<QString>("keys");
        QTest::addColumn<QString>("action");
        QTest::newRow("presentation") << QStringLiteral("F11") << QStringLiteral("Presentation Mode");
        QTest::newRow("overlay") << QStringLiteral("?") << QStringLiteral("What to Look For");
        QTest::newRow("step forward") << QStringLiteral(".") << QStringLiteral("Step Forward");
        QTest::newRow("step back") << QStringLiteral(",") << QStringLiteral("Step Back");
        QTest::newRow("next") << QStringLiteral("PgDown") << QStringLiteral("Next Lesson");
        QTest::newRow("previous") << QStringLiteral("PgUp") << QStringLiteral("Previous Lesson");
        QTest::newRow("play") << QStringLiteral("Space") << QStringLiteral("Play");
        QTest::newRow("reset") << QStringLiteral("Home") << QStringLiteral("Reset");
        QTest::newRow("stop") << QStringLiteral("Esc") << QStringLiteral("Stop");
        QTest::newRow("a mouse gesture") << QStringLiteral("Wheel") << QStringLiteral("Zoom about the cursor");
    }

    void theShortcutsDialogListsTheKeys()
    {
        QFETCH(QString, keys);
        QFETCH(QString, action);
        MainWindow window;
        const ShortcutsDialog dialog(window.shortcutActions(), &window);
        const auto rows = dialog.rows();
        QVERIFY2(rows.contains(qMakePair(keys, action)), qPrintable(keys + QStringLiteral(" → ") + action));
        // Each key is listed once.
        QStringList seen;
        for (const auto &row : rows) {
            QVERIFY2(!seen.contains(row.first), qPrintable(row.first + QStringLiteral(" twice")));
            seen << row.first;
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestPresentation)
#include "test_presentation.moc"
