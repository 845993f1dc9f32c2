// The canvas under the mouse: a click places a seed at the world point under the cursor and its
// runs are computed; a drag moves it and its runs follow; Delete over a seed, or a right click on
// it, removes it. Everything through QTest mouse and key events on the real MainWindow.

#include "ui_support.h"
#include "window_fixture.h"

#include <QLabel>
#include <QSignalSpy>
#include <QTest>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// A pixel of the canvas at fractions (fx, fy) of the plot rectangle, from its top-left corner.
QPoint plotPixel(const CanvasWidget &canvas, double fx, double fy)
{
    const QRectF plot = canvasPlot(canvas);
    return QPointF(plot.left() + fx * plot.width(), plot.top() + fy * plot.height()).toPoint();
}

QPoint seedPixel(const CanvasWidget &canvas, const std::vector<double> &seed)
{
    return canvas.toPixel(QPointF(seed[0], seed[1])).toPoint();
}

QString describe(const std::vector<double> &x)
{
    QStringList parts;
    for (double v : x)
        parts << QString::number(v, 'g', 17);
    return QLatin1Char('(') + parts.join(QStringLiteral(", ")) + QLatin1Char(')');
}

} // namespace

class TestCanvasInteraction : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    CanvasWidget *canvas() const { return m_window->canvas(); }
    ComputeEngine *engine() const { return m_window->engine(); }
    const Scene &scene() const { return m_window->scene(); }

    /// Every run of seed j was computed from the seed as it is now: first sample = the seed.
    bool runsStartAtSeed(std::size_t j, QString *why) const
    {
        const std::vector<double> &seed = scene().seeds[j];
        for (std::size_t i = 0; i < scene().integrators.size(); ++i) {
            if (!scene().integrators[i].enabled)
                continue;
            const auto it = engine()->outcomes().find({i, j});
            if (it == engine()->outcomes().end()) {
                *why = QStringLiteral("no outcome for integrator %1, seed %2").arg(i).arg(j);
                return false;
            }
            const Trajectory &t = it->second->trajectory;
            if (t.size() < 2 || t.dimension != int(seed.size())) {
                *why = QStringLiteral("integrator %1, seed %2: %3 samples of dimension %4")
                           .arg(i).arg(j).arg(t.size()).arg(t.dimension);
                return false;
            }
            for (std::size_t c = 0; c < seed.size(); ++c)
                if (t.states[c] != seed[c]) {
                    *why = QStringLiteral("integrator %1, seed %2: starts at (%3, %4), the seed is %5")
                               .arg(i).arg(j).arg(t.states[0], 0, 'g', 17).arg(t.states[1], 0, 'g', 17)
                               .arg(describe(seed));
                    return false;
                }
        }
        return true;
    }

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window, {QSize(1200, 800), QString()}));
        QString error;
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/01-euler-spiral.json"), &error), qPrintable(error));
        QCOMPARE(scene().seeds.size(), std::size_t(1));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
    }

    void cleanup() { m_window.reset(); }

    void clickAddsSeedAndComputesItsRuns_data()
    {
        QTest::addColumn<double>("fx");
        QTest::addColumn<double>("fy");
        QTest::newRow("upper left") << 0.2 << 0.25;
        QTest::newRow("lower right") << 0.85 << 0.9;
        QTest::newRow("centre") << 0.5 << 0.5;
        QTest::newRow("near the left edge") << 0.01 << 0.6;
    }

    void clickAddsSeedAndComputesItsRuns()
    {
        QFETCH(double, fx);
        QFETCH(double, fy);
        const QPoint pixel = plotPixel(*canvas(), fx, fy);
        QVERIFY2(canvasPlot(*canvas()).contains(pixel), "the pixel is inside the plot");
        QCOMPARE(canvas()->seedAt(pixel), -1);
        const QPointF expected = canvas()->toWorld(QPointF(pixel));
        const std::size_t before = scene().seeds.size();
        const int started = engine()->started();

        QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixel);

        QCOMPARE(scene().seeds.size(), before + 1);
        const std::vector<double> &seed = scene().seeds.back();
        QVERIFY2(distance(expected, seed[0], seed[1]) <= 1e-9,
                 qPrintable(QStringLiteral("seed %1, toWorld(%2, %3) = (%4, %5)")
                                .arg(describe(seed)).arg(pixel.x()).arg(pixel.y())
                                .arg(expected.x(), 0, 'g', 17).arg(expected.y(), 0, 'g', 17)));
        QVERIFY2(engine()->started() - started >= int(enabledIntegrators(scene())),
                 qPrintable(QStringLiteral("%1 runs started for %2 integrators")
                                .arg(engine()->started() - started).arg(enabledIntegrators(scene()))));
        QTRY_VERIFY_WITH_TIMEOUT(seedComplete(*engine(), scene(), before) && engine()->pending() == 0, kComputeTimeoutMs);
        QString why;
        QVERIFY2(runsStartAtSeed(before, &why), qPrintable(why));
        // The first seed's runs are still there.
        QVERIFY(seedComplete(*engine(), scene(), 0));
    }

    void clickOutsideThePlotAddsNothing()
    {
        const QRectF plot = canvasPlot(*canvas());
        const int started = engine()->started();
        // In the left margin, where the tick labels are.
        QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, QPoint(int(plot.left() / 2), int(plot.center().y())));
        QCOMPARE(scene().seeds.size(), std::size_t(1));
        QCOMPARE(engine()->started(), started);
    }

    void dragMovesSeedAndItsRunsFollow_data()
    {
        QTest::addColumn<double>("fx");
        QTest::addColumn<double>("fy");
        QTest::addColumn<int>("steps");
        QTest::newRow("one move") << 0.3 << 0.3 << 1;
        QTest::newRow("ten moves") << 0.7 << 0.15 << 10;
        QTest::newRow("across the plot") << 0.05 << 0.95 << 25;
    }

    void dragMovesSeedAndItsRunsFollow()
    {
        QFETCH(double, fx);
        QFETCH(double, fy);
        QFETCH(int, steps);
        const QPoint from = seedPixel(*canvas(), scene().seeds[0]);
        const QPoint to = plotPixel(*canvas(), fx, fy);
        QCOMPARE(canvas()->seedAt(from), 0);
        const int started = engine()->started();

        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= steps; ++k) {
            QTest::mouseMove(canvas(), from + (to - from) * k / steps);
            // The seed's curves stay on screen until their replacements land (no blink).
            for (std::size_t i = 0; i < scene().integrators.size(); ++i)
                if (scene().integrators[i].enabled)
                    QVERIFY2(engine()->outcomes().count({i, 0}) == 1,
                             qPrintable(QStringLiteral("move %1: integrator %2's curve vanished").arg(k).arg(i)));
        }
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);

        QCOMPARE(scene().seeds.size(), std::size_t(1));
        const QPointF expected = canvas()->toWorld(QPointF(to));
        const std::vector<double> &seed = scene().seeds[0];
        QVERIFY2(distance(expected, seed[0], seed[1]) <= 1e-9,
                 qPrintable(QStringLiteral("seed %1 after the drag, toWorld(release) = (%2, %3)")
                                .arg(describe(seed)).arg(expected.x(), 0, 'g', 17).arg(expected.y(), 0, 'g', 17)));
        QVERIFY2(engine()->started() - started >= int(enabledIntegrators(scene())),
                 qPrintable(QStringLiteral("%1 runs started").arg(engine()->started() - started)));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        QString why;
        QVERIFY2(runsStartAtSeed(0, &why), qPrintable(why));
        // The exact curve was recomputed off the UI thread, from the new seed.
        const Trajectory *exact = engine()->reference(0);
        QVERIFY2(exact != nullptr && exact->size() > 1, "the moved seed has its exact curve");
        QCOMPARE(exact->states[0], seed[0]);
        QCOMPARE(exact->states[1], seed[1]);
        // RK4 (integrator 1) from the new seed stays on the circle through it: a run of the old
        // seed would stay on the unit circle instead.
        const Trajectory &rk4 = engine()->outcomes().at({1, 0})->trajectory;
        QCOMPARE(scene().integrators[1].solver.method, std::string("rk4"));
        const Vector end = rk4.state(rk4.size() - 1);
        const double r0 = std::hypot(seed[0], seed[1]), r1 = end.norm();
        QVERIFY2(std::abs(r1 - r0) <= 1e-4 * r0,
                 qPrintable(QStringLiteral("rk4 ends at radius %1, the moved seed has radius %2").arg(r1, 0, 'g', 12).arg(r0, 0, 'g', 12)));
    }

    void readoutFollowsTheCursorDuringAndAfterADrag_data()
    {
        QTest::addColumn<double>("fx");
        QTest::addColumn<double>("fy");
        QTest::newRow("to the upper left") << 0.2 << 0.2;
        QTest::newRow("to the lower right") << 0.8 << 0.85;
    }

    void readoutFollowsTheCursorDuringAndAfterADrag()
    {
        QFETCH(double, fx);
        QFETCH(double, fy);
        auto readoutAt = [this](const QPoint &pixel) {
            const QPointF w = canvas()->toWorld(QPointF(pixel));
            return QStringLiteral("(%1, %2)").arg(w.x(), 0, 'g', 4).arg(w.y(), 0, 'g', 4);
        };
        QLabel *label = m_window->findChild<QLabel *>(QStringLiteral("hoverReadout"));
        QVERIFY2(label != nullptr, "the status bar has its read-out label");
        const QPoint from = seedPixel(*canvas(), scene().seeds[0]);
        const QPoint to = plotPixel(*canvas(), fx, fy);
        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 5; ++k) {
            const QPoint at = from + (to - from) * k / 5;
            QTest::mouseMove(canvas(), at);
            // While the seed is dragged the read-out says where it goes.
            QVERIFY2(label->text().startsWith(readoutAt(at)),
                     qPrintable(QStringLiteral("move %1 of the drag: read-out '%2', expected '%3…'")
                                    .arg(k).arg(label->text(), readoutAt(at))));
        }
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        // After the drag, every further move of the mouse is read out where the cursor is.
        for (const QPointF &f : {QPointF(0.5, 0.5), QPointF(0.1, 0.9), QPointF(0.9, 0.1)}) {
            const QPoint at = plotPixel(*canvas(), f.x(), f.y());
            QTest::mouseMove(canvas(), at);
            QVERIFY2(label->text().startsWith(readoutAt(at)),
                     qPrintable(QStringLiteral("after the drag, at (%1, %2) of the plot: read-out '%3', expected '%4…'")
                                    .arg(f.x()).arg(f.y()).arg(label->text(), readoutAt(at))));
        }
    }

    void pressOnEmptySpaceThenDragPlacesTheNewSeedWhereReleased()
    {
        const QPoint from = plotPixel(*canvas(), 0.25, 0.25), to = plotPixel(*canvas(), 0.4, 0.7);
        QCOMPARE(canvas()->seedAt(from), -1);
        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
        QCOMPARE(scene().seeds.size(), std::size_t(2));
        for (int k = 1; k <= 5; ++k)
            QTest::mouseMove(canvas(), from + (to - from) * k / 5);
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
        QCOMPARE(scene().seeds.size(), std::size_t(2));
        const QPointF expected = canvas()->toWorld(QPointF(to));
        const std::vector<double> &seed = scene().seeds[1];
        QVERIFY2(distance(expected, seed[0], seed[1]) <= 1e-9,
                 qPrintable(QStringLiteral("the new seed is at %1, the drag ended at (%2, %3)")
                                .arg(describe(seed)).arg(expected.x(), 0, 'g', 17).arg(expected.y(), 0, 'g', 17)));
        QCOMPARE(scene().seeds[0], (std::vector<double>{1, 0}));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        QString why;
        QVERIFY2(runsStartAtSeed(1, &why), qPrintable(why));
        QVERIFY2(runsStartAtSeed(0, &why), qPrintable(why));
    }

    void clickOnSeedWithoutMovingLeavesIt()
    {
        // A click 4 px right and 3 px up of the seed picks it (within 10 px) but does not drag it.
        const QPoint pixel = seedPixel(*canvas(), scene().seeds[0]) + QPoint(4, -3);
        QCOMPARE(canvas()->seedAt(pixel), 0);
        const auto outcomes = engine()->outcomes();
        const int started = engine()->started();
        QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixel);
        QCOMPARE(scene().seeds.size(), std::size_t(1));
        QVERIFY2(scene().seeds[0] == (std::vector<double>{1, 0}),
                 qPrintable(QStringLiteral("the seed jumped to %1").arg(describe(scene().seeds[0]))));
        QCOMPARE(engine()->started(), started);
        QVERIFY(engine()->outcomes() == outcomes);
    }

    void deleteRemovesTheHoveredSeed_data()
    {
        QTest::addColumn<int>("victim");
        QTest::newRow("first of three") << 0;
        QTest::newRow("middle of three") << 1;
        QTest::newRow("last of three") << 2;
    }

    void deleteRemovesTheHoveredSeed()
    {
        QFETCH(int, victim);
        m_window->addSeed(QPointF(-1.2, 0.8));
        m_window->addSeed(QPointF(0.4, -1.5));
        QCOMPARE(scene().seeds.size(), std::size_t(3));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        auto seeds = scene().seeds;
        const QPoint pixel = seedPixel(*canvas(), seeds[std::size_t(victim)]);
        QCOMPARE(canvas()->seedAt(pixel), victim);

        QSignalSpy hovered(canvas(), &CanvasWidget::hovered);
        canvas()->setFocus();
        // Somewhere else first: a move to where the cursor already is sends no event.
        QTest::mouseMove(canvas(), plotPixel(*canvas(), 0.1, 0.1));
        QTest::mouseMove(canvas(), pixel);
        // The read-out of the seed's pixel says the hover reached the canvas there.
        const QPointF w = canvas()->toWorld(QPointF(pixel));
        const QString readout = QStringLiteral("(%1, %2)").arg(w.x(), 0, 'g', 4).arg(w.y(), 0, 'g', 4);
        QTRY_VERIFY2_WITH_TIMEOUT(!hovered.isEmpty() && hovered.last().value(0).toString().startsWith(readout),
                                  qPrintable(QStringLiteral("hover read-out '%1', expected '%2…'")
                                                 .arg(hovered.isEmpty() ? QString() : hovered.last().value(0).toString(), readout)),
                                  5000);
        QTest::keyClick(canvas(), Qt::Key_Delete);

        seeds.erase(seeds.begin() + victim);
        QCOMPARE(scene().seeds, seeds);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        QString why;
        for (std::size_t j = 0; j < seeds.size(); ++j)
            QVERIFY2(runsStartAtSeed(j, &why), qPrintable(why));
        for (const auto &[key, outcome] : engine()->outcomes())
            QVERIFY2(key.second < seeds.size(), qPrintable(QStringLiteral("an outcome for seed %1 of %2").arg(key.second).arg(seeds.size())));

        // Delete again, with nothing under the cursor any more: nothing else goes.
        QTest::keyClick(canvas(), Qt::Key_Delete);
        QCOMPARE(scene().seeds, seeds);
    }

    void rightClickRemovesTheSeed_data()
    {
        QTest::addColumn<int>("victim");
        QTest::newRow("first of two") << 0;
        QTest::newRow("second of two") << 1;
    }

    void rightClickRemovesTheSeed()
    {
        QFETCH(int, victim);
        m_window->addSeed(QPointF(-1.0, -1.0));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        auto seeds = scene().seeds;
        const QPoint pixel = seedPixel(*canvas(), seeds[std::size_t(victim)]) + QPoint(2, 2);
        QCOMPARE(canvas()->seedAt(pixel), victim);

        QTest::mouseClick(canvas(), Qt::RightButton, Qt::NoModifier, pixel);
        seeds.erase(seeds.begin() + victim);
        QCOMPARE(scene().seeds, seeds);
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs);
        QString why;
        QVERIFY2(runsStartAtSeed(0, &why), qPrintable(why));
        QCOMPARE(engine()->outcomes().size(), enabledIntegrators(scene()));

        // A right click on empty space removes nothing.
        QTest::mouseClick(canvas(), Qt::RightButton, Qt::NoModifier, plotPixel(*canvas(), 0.1, 0.9));
        QCOMPARE(scene().seeds, seeds);
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestCanvasInteraction)
#include "test_canvas_interaction.moc"
