// The time-series dock in the 1400 × 900 window, offscreen, on the lessons where it used to fail:
// Robertson (log t and log values: every tick positive), the spring chain, the cloth and the ball
// (one particle's x, y, vx and vy against t in seconds, a panel each), the pendulum (θ and ω, whose
// legend entries were cut), and a scene without seeds (a centred "click a seed", not an empty
// plot). Each panel has labelled axes whose ranges hold every sample of the runs that ended well,
// tick labels that do not overlap, a usable size, and a legend whose entries are whole inside the
// widget; a title too long for the dock is elided rather than widening the plot, and with no
// integrator enabled the panels keep their width. A click picks the particle nearest to it.

#include "ui_support.h"

#include "widgets/plots/time_series_plot.h"
#include "widgets/time_series_dock.h"

#include <qcustomplot.h>

#include <QFontMetrics>
#include <QTest>

namespace fieldlab {

using namespace testing;

namespace {

/// The smallest panel a reader can use: three tick labels up, a few across.
constexpr int kMinimumPanelHeight = 50, kMinimumPanelWidth = 250;

/// The plot's title (the first element of its layout).
QString plotTitle(QCustomPlot *plot)
{
    auto *title = qobject_cast<QCPTextElement *>(plot->plotLayout()->element(0, 0));
    return title != nullptr ? title->text() : QString();
}

/// The graphs that hold samples (the legend's swatches are empty graphs kept out of the fit).
QList<QCPGraph *> dataGraphs(QCustomPlot *plot, const QCPAxisRect *panel)
{
    QList<QCPGraph *> graphs;
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->keyAxis()->axisRect() == panel && !plot->graph(i)->property("notFitted").toBool())
            graphs << plot->graph(i);
    return graphs;
}

/// The window laid out at its size, the runs done, the plot drawn at the dock's size.
void settle(MainWindow &window)
{
    QTRY_VERIFY_WITH_TIMEOUT(window.engine()->pending() == 0 && allComplete(*window.engine(), window.scene()), kComputeTimeoutMs);
    QCoreApplication::processEvents();
    window.timeSeriesDock()->plot()->plot()->replot(QCustomPlot::rpImmediateRefresh);
}

/// Adjacent tick labels of axis are apart by more than half their widths (across) or their height (up).
void checkTicksApart(const QCPAxis *axis)
{
    const QVector<double> ticks = axis->tickVector();
    const QVector<QString> labels = axis->tickVectorLabels();
    const QFontMetrics metrics(axis->tickLabelFont());
    const bool across = axis->orientation() == Qt::Horizontal;
    double lastPixel = 0, lastHalf = 0;
    bool first = true;
    for (int k = 0; k < ticks.size(); ++k) {
        if (!axis->range().contains(ticks[k]))
            continue;
        const double pixel = axis->coordToPixel(ticks[k]);
        // A power of ten is drawn as base and superscript: its plain text is wider, so this errs safe.
        const double half = across ? 0.5 * metrics.horizontalAdvance(labels.value(k)) : 0.5 * metrics.height();
        if (!first)
            QVERIFY2(std::abs(pixel - lastPixel) >= half + lastHalf,
                     qPrintable(QStringLiteral("tick labels '%1' and '%2' overlap: %3 px apart, %4 px needed")
                                    .arg(labels.value(k - 1), labels.value(k))
                                    .arg(std::abs(pixel - lastPixel))
                                    .arg(half + lastHalf)));
        first = false;
        lastPixel = pixel;
        lastHalf = half;
    }
}

/// The legend names each enabled integrator once, and every entry is whole inside the widget: its
/// rectangle holds the swatch, the padding and the text's full width.
void checkLegendWhole(TimeSeriesPlot *series, const Scene &scene)
{
    QCustomPlot *plot = series->plot();
    QCPLegend *legend = plot->legend;
    QCOMPARE(series->seriesNames().size(), int(enabledIntegrators(scene)));
    const QRect viewport = plot->viewport();
    QVERIFY2(viewport.contains(legend->outerRect()), qPrintable(QStringLiteral("legend %1,%2 %3×%4 in %5×%6")
                                                               .arg(legend->outerRect().x())
                                                               .arg(legend->outerRect().y())
                                                               .arg(legend->outerRect().width())
                                                               .arg(legend->outerRect().height())
                                                               .arg(viewport.width())
                                                               .arg(viewport.height())));
    const QFontMetrics metrics(legend->font());
    for (int i = 0; i < legend->itemCount(); ++i) {
        auto *item = qobject_cast<QCPPlottableLegendItem *>(legend->item(i));
        if (item == nullptr)
            continue;
        const QString text = item->plottable()->name();
        const int needed = legend->iconSize().width() + legend->iconTextPadding() + metrics.horizontalAdvance(text);
        QVERIFY2(item->rect().width() >= needed && item->rect().height() >= metrics.height(),
                 qPrintable(QStringLiteral("'%1': %2 × %3 px for %4 × %5").arg(text).arg(item->rect().width())
                                .arg(item->rect().height()).arg(needed).arg(metrics.height())));
        QVERIFY2(viewport.contains(item->outerRect()), qPrintable(text));
    }
}

} // namespace

class TestTimeSeriesDock : public QObject {
    Q_OBJECT

private slots:
    void eachLessonHasLabelledAxesThatHoldItsRuns_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<int>("panels");
        QTest::addColumn<bool>("logT");
        QTest::addColumn<bool>("logValues");
        QTest::addColumn<QString>("title");
        QTest::addColumn<QString>("timeLabel");
        QTest::newRow("robertson") << "11-robertson" << 2 << true << true << "Seed 1 against t" << "t";
        // The chain's first particle is pinned: the first free one is particle 2.
        QTest::newRow("spring chain") << "19-stiff-spring-chain" << 4 << false << false << "Particle 2 against t" << "t (s)";
        QTest::newRow("cloth") << "20-cloth" << 4 << false << false << "Particle 2 against t" << "t (s)";
        // In 3-D all six: x, y, z, vx, vy, vz.
        QTest::newRow("cloth 3-D") << "28-cloth-3d" << 6 << false << false << "Particle 2 against t" << "t (s)";
        QTest::newRow("ball") << "21-bouncing-ball" << 4 << false << false << "Particle 1 against t" << "t (s)";
        QTest::newRow("pendulum") << "06-pendulum" << 2 << false << false << "Seed 1 against t" << "t";
    }

    void eachLessonHasLabelledAxesThatHoldItsRuns()
    {
        QFETCH(QString, scene);
        QFETCH(int, panels);
        QFETCH(bool, logT);
        QFETCH(bool, logValues);
        QFETCH(QString, title);
        QFETCH(QString, timeLabel);
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/%1.json").arg(scene)));
        window.show();
        settle(window);
        TimeSeriesDock *dock = window.timeSeriesDock();
        QVERIFY(dock->isVisible());
        TimeSeriesPlot *series = dock->plot();
        QVERIFY2(series->message().isEmpty(), qPrintable(series->message()));
        QCustomPlot *plot = series->plot();
        QVERIFY(plot->isVisible());
        QCOMPARE(plotTitle(plot), title);
        QCOMPARE(series->panelCount(), panels);
        QCOMPARE(logTimeAxis(window.scene()), logT);
        for (int k = 0; k < panels; ++k) {
            QCPAxisRect *panel = series->panel(k);
            const QString at = QStringLiteral("panel %1").arg(k);
            QVERIFY2(panel->height() >= kMinimumPanelHeight && panel->width() >= kMinimumPanelWidth,
                     qPrintable(at + QStringLiteral(": %1 × %2 px").arg(panel->width()).arg(panel->height())));
            QCPAxis *t = panel->axis(QCPAxis::atBottom), *value = panel->axis(QCPAxis::atLeft);
            QVERIFY2(!value->label().isEmpty(), qPrintable(at));
            if (k + 1 == panels)
                QCOMPARE(t->label(), timeLabel);
            QCOMPARE(t->scaleType() == QCPAxis::stLogarithmic, logT);
            QCOMPARE(value->scaleType() == QCPAxis::stLogarithmic, logValues);
            // A log axis ticks only powers that exist: every tick positive, the range too.
            for (QCPAxis *axis : {t, value}) {
                if (axis->scaleType() != QCPAxis::stLogarithmic)
                    continue;
                QVERIFY2(axis->range().lower > 0, qPrintable(at + QStringLiteral(": range from %1").arg(axis->range().lower)));
                QVERIFY(axis->tickVector().size() >= 2);
                for (double tick : axis->tickVector())
                    QVERIFY2(tick > 0, qPrintable(at + QStringLiteral(": tick %1").arg(tick)));
            }
            if (k + 1 == panels)
                checkTicksApart(t);
            checkTicksApart(value);
            // Non-empty: each enabled integrator's run draws here, inside the ranges (the runs
            // that ended well; a diverged one is clipped at the edge, its t still inside).
            const QList<QCPGraph *> graphs = dataGraphs(plot, panel);
            QCOMPARE(graphs.size(), int(enabledIntegrators(window.scene())));
            int samples = 0;
            for (QCPGraph *graph : graphs) {
                const bool diverged = graph->property("diverged").toBool();
                for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it, ++samples) {
                    QVERIFY2(t->range().contains(it->key),
                             qPrintable(graph->name() + QStringLiteral(": t = %1 outside").arg(it->key)));
                    if (!diverged)
                        QVERIFY2(value->range().contains(it->value),
                                 qPrintable(graph->name() + QStringLiteral(": %1 outside [%2, %3]")
                                                                .arg(it->value)
                                                                .arg(value->range().lower)
                                                                .arg(value->range().upper)));
                }
            }
            QVERIFY2(samples > 10, qPrintable(at + QStringLiteral(": %1 samples").arg(samples)));
        }
        checkLegendWhole(series, window.scene());
    }

    void aSceneWithoutSeedsSaysClickASeed_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::newRow("new scene") << QString();
        QTest::newRow("pendulum without seeds") << "06-pendulum";
    }

    void aSceneWithoutSeedsSaysClickASeed()
    {
        QFETCH(QString, scene);
        MainWindow window;
        Scene s = scene.isEmpty() ? defaultScene() : resourceScene(QStringLiteral(":/scenes/%1.json").arg(scene));
        s.seeds.clear();
        window.setScene(s);
        window.show();
        QCoreApplication::processEvents();
        TimeSeriesPlot *series = window.timeSeriesDock()->plot();
        QVERIFY2(series->message().startsWith(QStringLiteral("Click a seed")), qPrintable(series->message()));
        QVERIFY(!series->plot()->isVisible());
        auto *label = series->findChild<QLabel *>();
        QVERIFY(label != nullptr && label->isVisible() && label->text() == series->message());
        QCOMPARE(label->alignment(), Qt::AlignCenter);
        // Not squeezed: the message has the dock's room, at least the plot's minimum.
        QVERIFY2(label->width() >= 300 && label->height() >= 200, qPrintable(QStringLiteral("%1 × %2").arg(label->width()).arg(label->height())));
        // A click places a seed, and the dock plots it.
        CanvasWidget *canvas = window.canvas();
        const QPoint centre = canvasPlot(*canvas).center().toPoint();
        QTest::mouseClick(canvas, Qt::LeftButton, {}, centre);
        QCOMPARE(window.scene().seeds.size(), std::size_t(1));
        settle(window);
        QVERIFY2(series->message().isEmpty(), qPrintable(series->message()));
        QVERIFY(series->plot()->isVisible());
        QCOMPARE(series->panelCount(), 2);
        QCOMPARE(dataGraphs(series->plot(), series->panel(0)).size(), int(enabledIntegrators(window.scene())));
        checkLegendWhole(series, window.scene());
    }

    /// t is read on a log axis for geometric frames, not for a long span (the guide said past 1000).
    void tIsLogarithmicForGeometricFramesOnly()
    {
        Scene scene = defaultScene();
        scene.time.t0 = 0;
        scene.time.t1 = 2000;
        QVERIFY(!logTimeAxis(scene));
        scene.time.frames = FrameSpacing::Geometric;
        QVERIFY(logTimeAxis(scene));
    }

    /// No integrator enabled: no legend, and the panels keep the dock's width (a legend of no
    /// entries squeezed them to 99 of the 420 px).
    void withNoIntegratorEnabledThePanelsKeepTheirWidth()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/06-pendulum.json")));
        window.show();
        settle(window);
        TimeSeriesPlot *series = window.timeSeriesDock()->plot();
        const int dockWidth = window.timeSeriesDock()->width(), panelWidth = series->panel(0)->width();
        Scene none = window.scene();
        for (IntegratorDef &integrator : none.integrators)
            integrator.enabled = false;
        window.setScene(none);
        settle(window);
        QCOMPARE(window.timeSeriesDock()->width(), dockWidth);
        // The plot still shows, its panels without curves: no message in its place, not shrunk away.
        QVERIFY2(series->message().isEmpty(), qPrintable(series->message()));
        QVERIFY(series->plot()->isVisible());
        QVERIFY2(series->plot()->width() > 0 && series->plot()->height() > 0,
                 qPrintable(QStringLiteral("%1 × %2").arg(series->plot()->width()).arg(series->plot()->height())));
        QVERIFY(!series->plot()->legend->visible());
        for (int k = 0; k < series->panelCount(); ++k)
            QVERIFY2(series->panel(k)->width() >= panelWidth,
                     qPrintable(QStringLiteral("panel %1: %2 px, %3 with integrators").arg(k).arg(series->panel(k)->width()).arg(panelWidth)));
        // Enabled again: the legend is back under the panels, whole, and the panels as wide as before.
        window.setScene(resourceScene(QStringLiteral(":/scenes/06-pendulum.json")));
        settle(window);
        QCOMPARE(series->panel(0)->width(), panelWidth);
        checkLegendWhole(series, window.scene());
    }

    void aLongTitleIsElidedAndLeavesThePanelsTheirWidth()
    {
        TimeSeriesPlot series;
        TimeSeriesContent content;
        content.title = QStringLiteral("Particle 1 (pinned) against t, in a language whose words are long, very long");
        content.panels = {{QStringLiteral("x (m)"), false, {0, 1}}};
        TimeSeriesCurve curve;
        curve.name = QStringLiteral("rk4: x");
        curve.pen = QPen(Qt::blue, 2);
        curve.t = {0, 1, 2};
        curve.value = {0, 0.5, 1};
        content.curves = {curve};
        series.resize(420, 400);
        series.show();
        series.setContent(content);
        QCoreApplication::processEvents();
        series.plot()->replot(QCustomPlot::rpImmediateRefresh);
        auto *title = qobject_cast<QCPTextElement *>(series.plot()->plotLayout()->element(0, 0));
        QVERIFY(title != nullptr);
        QVERIFY2(title->text().endsWith(QChar(0x2026)), qPrintable(title->text()));
        QVERIFY(QFontMetrics(title->font()).horizontalAdvance(title->text()) <= series.plot()->width());
        QVERIFY2(series.panel(0)->width() >= kMinimumPanelWidth && series.panel(0)->outerRect().right() <= series.plot()->width(),
                 qPrintable(QStringLiteral("%1 px").arg(series.panel(0)->width())));
    }

    void aClickPicksTheNearestParticle()
    {
        MainWindow window;
        window.setScene(resourceScene(QStringLiteral(":/scenes/19-stiff-spring-chain.json")));
        window.show();
        settle(window);
        TimeSeriesDock *dock = window.timeSeriesDock();
        QCOMPARE(dock->particle(), 1);
        // At t = 0 the particles are where the scene puts them: the last one at (3.5, 0).
        window.canvas()->setTime(0);
        const QPoint last = window.canvas()->toPixel(QPointF(3.45, 0.05)).toPoint();
        QTest::mouseClick(window.canvas(), Qt::LeftButton, {}, last);
        QCOMPARE(dock->particle(), 7);
        QCOMPARE(plotTitle(dock->plot()->plot()), QStringLiteral("Particle 8 against t"));
        // Its x starts at 3.5 m in every run.
        for (QCPGraph *graph : dataGraphs(dock->plot()->plot(), dock->plot()->panel(0)))
            QCOMPARE(graph->data()->constBegin()->value, 3.5);
        // The pinned first particle is shown as pinned.
        QTest::mouseClick(window.canvas(), Qt::LeftButton, {}, window.canvas()->toPixel(QPointF(0.02, 0.02)).toPoint());
        QCOMPARE(dock->particle(), 0);
        QCOMPARE(plotTitle(dock->plot()->plot()), QStringLiteral("Particle 1 (pinned) against t"));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestTimeSeriesDock)
#include "test_time_series_dock.moc"
