// A scene's landmarks (Scene::marks) on the picture: Arenstorf's Earth and Moon stand where the
// preset's mass ratio puts them, (−μ, 0) and (1 − μ, 0), each a dark disc at its pixel with its
// label beside it, in the window's language ("Terre", "Lune" in French); a scene without marks has
// neither. The picture is rendered without arrows, seeds, runs or the exact curve, so that only
// the marks are dark inside the plot.

#include "render/gallery_text.h"
#include "render/scene_renderer.h"
#include "render/view_transform.h"
#include "widgets/translations.h"

#include "fieldlab/presets.h"
#include "fieldlab/scene_file.h"

#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

Scene arenstorf()
{
    Scene scene = loadSceneFile(FIELDLAB_SCENES_DIR "/10-arenstorf.json");
    scene.show.arrows = scene.show.exact = scene.show.streamlines = false;
    scene.seeds.clear(); // the seed's ring is dark too, 0.006 from the Moon
    return scene;
}

/// The preset's mass ratio μ, from its catalogue entry.
double arenstorfMu()
{
    for (const PresetInfo &p : presetCatalog())
        if (p.name == "arenstorf")
            for (const ParameterInfo &parameter : p.parameters)
                if (parameter.name == "mu")
                    return parameter.value;
    return NAN;
}

bool dark(QRgb p) { return qRed(p) < 90 && qGreen(p) < 90 && qBlue(p) < 90; }

/// The dark pixels of image inside rect.
int darkPixels(const QImage &image, const QRect &rect)
{
    int n = 0;
    for (int y = std::max(0, rect.top()); y <= std::min(image.height() - 1, rect.bottom()); ++y)
        for (int x = std::max(0, rect.left()); x <= std::min(image.width() - 1, rect.right()); ++x)
            n += dark(image.pixel(x, y));
    return n;
}

} // namespace

class TestSceneMarks : public QObject {
    Q_OBJECT

private slots:
    void cleanup() { installTranslations(QStringLiteral("en")); }

    void arenstorfMarksTheEarthAndTheMoon()
    {
        const Scene scene = arenstorf();
        const double mu = arenstorfMu();
        QCOMPARE(scene.marks.size(), std::size_t(2));
        QCOMPARE(scene.marks[0].label, std::string("Earth"));
        QCOMPARE(scene.marks[1].label, std::string("Moon"));
        QVERIFY2(std::abs(scene.marks[0].at[0] + mu) <= 1e-12 && scene.marks[0].at[1] == 0,
                 qPrintable(QStringLiteral("the Earth at (%1, %2), −μ = %3").arg(scene.marks[0].at[0]).arg(scene.marks[0].at[1]).arg(-mu)));
        QVERIFY2(std::abs(scene.marks[1].at[0] - (1 - mu)) <= 1e-12 && scene.marks[1].at[1] == 0,
                 qPrintable(QStringLiteral("the Moon at (%1, %2), 1 − μ = %3").arg(scene.marks[1].at[0]).arg(scene.marks[1].at[1]).arg(1 - mu)));
    }

    void marksDrawnAtTheirPixels_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<double>("scale");
        QTest::addColumn<bool>("withMarks");
        QTest::newRow("1200 × 750") << QSize(1200, 750) << 1.0 << true;
        QTest::newRow("700 × 900") << QSize(700, 900) << 1.0 << true;
        QTest::newRow("presentation, 1920 × 1080") << QSize(1920, 1080) << kPresentationScale << true;
        QTest::newRow("the marks removed: nothing there") << QSize(1200, 750) << 1.0 << false;
    }

    void marksDrawnAtTheirPixels()
    {
        QFETCH(QSize, size);
        QFETCH(double, scale);
        QFETCH(bool, withMarks);
        Scene scene = arenstorf();
        const std::vector<MarkDef> marks = scene.marks;
        if (!withMarks)
            scene.marks.clear();
        RenderStyle style;
        style.scale = scale;
        style.legend = style.title = false;
        const SceneRenderer renderer(style);
        QImage image(size, QImage::Format_ARGB32);
        image.fill(Qt::white);
        RenderInput input;
        input.scene = &scene;
        {
            QPainter painter(&image);
            renderer.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
        }
        const QRectF plot = renderer.plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        const ViewTransform view = ViewTransform::ofScene(scene, plot);
        for (const MarkDef &mark : marks) {
            const QPoint c = view.toPixel(mark.at[0], mark.at[1]).toPoint();
            // The disc: radius 4 · scale px in a white ring of 0.6 · scale, dark within 2 · scale of its centre.
            const int r = int(std::floor(2 * scale));
            int disc = 0, inside = 0;
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx)
                    if (dx * dx + dy * dy <= r * r) {
                        ++inside;
                        disc += dark(image.pixel(c + QPoint(dx, dy)));
                    }
            // The label: above and to the right of the disc (the Moon's is left of it only near the plot's right edge).
            const int text = darkPixels(image, QRect(c + QPoint(int(6 * scale), int(-24 * scale)), c + QPoint(int(80 * scale), 0)));
            const QString where = QStringLiteral("%1 at pixel (%2, %3)").arg(QString::fromStdString(mark.label)).arg(c.x()).arg(c.y());
            if (withMarks) {
                QVERIFY2(disc == inside, qPrintable(where + QStringLiteral(": %1 of %2 pixels of the disc dark").arg(disc).arg(inside)));
                QVERIFY2(text >= 20, qPrintable(where + QStringLiteral(": %1 dark pixels where its label goes").arg(text)));
            } else {
                QVERIFY2(disc == 0 && text == 0, qPrintable(where + QStringLiteral(": %1 + %2 dark pixels without marks").arg(disc).arg(text)));
            }
        }
    }

    void labelsTranslated_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("earth");
        QTest::addColumn<QString>("moon");
        QTest::newRow("en") << QStringLiteral("en") << QStringLiteral("Earth") << QStringLiteral("Moon");
        QTest::newRow("fr") << QStringLiteral("fr") << QStringLiteral("Terre") << QStringLiteral("Lune");
    }

    void labelsTranslated()
    {
        QFETCH(QString, language);
        QFETCH(QString, earth);
        QFETCH(QString, moon);
        QVERIFY(installTranslations(language).ok);
        const Scene scene = arenstorf();
        QCOMPARE(galleryText(scene.marks[0].label), earth);
        QCOMPARE(galleryText(scene.marks[1].label), moon);
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestSceneMarks)
#include "test_scene_marks.moc"
