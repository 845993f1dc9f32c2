// StrokeList paints what a QPainter given the same calls paints. On a large image its strokes are
// painted band by band on several threads, each band given only the strokes that reach it: every
// case here compares that picture with the same calls made on one painter, pixel for pixel, and
// puts strokes where a band that left one out would show it (wide miters and caps across the
// bands' edges, ellipses on them, dashes, clips, a transformed painter on a 2× image).

#include "render/stroke_list.h"

#include <QImage>
#include <QPainter>
#include <QPicture>
#include <QRandomGenerator>
#include <QTest>

#include <cmath>
#include <functional>
#include <vector>

namespace fieldlab {

namespace {

/// The calls of a case, made on a StrokeList or on a painter.
template <class Target>
struct Calls {
    Target &target;
    void pen(const QPen &p) { target.setPen(p); }
    void brush(const QBrush &b) { target.setBrush(b); }
    void polyline(const std::vector<QPointF> &points)
    {
        if constexpr (std::is_same_v<Target, QPainter>)
            target.drawPolyline(points.data(), int(points.size()));
        else
            target.drawPolyline(points.data(), qsizetype(points.size()));
    }
    void line(QPointF a, QPointF b) { target.drawLine(a, b); }
    void ellipse(QPointF c, double rx, double ry) { target.drawEllipse(c, rx, ry); }
};

/// A case: its calls (the same on both targets), the image, the painter's set-up.
struct Case {
    QSize size{640, 480};
    double ratio = 1;
    QTransform transform;     ///< the painter's world transform
    QRectF clip;              ///< empty: none
    bool antialiased = true;
    std::function<void(QPainter &)> state; ///< more of the painter's state, set after the rest
    std::function<void(Calls<StrokeList> &)> onList;
    std::function<void(Calls<QPainter> &)> onPainter;
};

template <class F>
Case makeCase(F calls)
{
    Case c;
    c.onList = [calls](Calls<StrokeList> &t) { calls(t); };
    c.onPainter = [calls](Calls<QPainter> &t) { calls(t); };
    return c;
}

template <class T>
void walks(Calls<T> &t, int pieces, int points, double step, QSize size, quint32 seed);

/// The case's calls over three thousand thin grey walks (cosmetic, 1 px): enough thin strokes for the list to be painted
/// in bands (StrokeList::paintsInBands), whatever pens the case's own calls use.
template <class F>
Case overThinWalks(F calls)
{
    return makeCase([calls](auto &t) {
        QPen thin(QColor(150, 150, 150), 1.0);
        thin.setCosmetic(true); // a device pixel on a scaled painter too
        t.pen(thin);
        walks(t, 3000, 32, 6.0, QSize(640, 480), 99);
        calls(t);
    });
}

QImage blank(const Case &c)
{
    QImage image(c.size, QImage::Format_ARGB32_Premultiplied);
    image.fill(QColor(250, 248, 240));
    image.setDevicePixelRatio(c.ratio);
    return image;
}

void setUp(QPainter &p, const Case &c)
{
    p.setRenderHint(QPainter::Antialiasing, c.antialiased);
    if (!c.transform.isIdentity())
        p.setWorldTransform(c.transform);
    if (!c.clip.isEmpty())
        p.setClipRect(c.clip);
    if (c.state)
        c.state(p);
}

QImage direct(const Case &c)
{
    QImage image = blank(c);
    QPainter p(&image);
    setUp(p, c);
    Calls<QPainter> calls{p};
    c.onPainter(calls);
    return image;
}

/// The case's calls recorded in a list, given to f with a painter set up on the case's image;
/// returns the image.
template <class F>
QImage onList(const Case &c, F f)
{
    StrokeList list;
    Calls<StrokeList> calls{list};
    c.onList(calls);
    QImage image = blank(c);
    QPainter p(&image);
    setUp(p, c);
    f(p, list);
    return image;
}

QImage listed(const Case &c)
{
    return onList(c, [&](QPainter &p, const StrokeList &list) { list.paint(p, c.clip); });
}

/// Whether the case's list is painted in bands on its image.
bool inBands(const Case &c)
{
    bool banded = false;
    onList(c, [&](QPainter &p, const StrokeList &list) { banded = StrokeList::paintsInBands(p, c.clip, std::span(&list, 1)); });
    return banded;
}

/// Random walks of `pieces` polylines of `points` points over the image, each crossing many bands.
template <class T>
void walks(Calls<T> &t, int pieces, int points, double step, QSize size, quint32 seed)
{
    QRandomGenerator random(seed);
    std::vector<QPointF> line;
    for (int k = 0; k < pieces; ++k) {
        line.clear();
        QPointF at(random.bounded(double(size.width())), random.bounded(double(size.height())));
        double heading = random.bounded(2 * M_PI);
        for (int i = 0; i < points; ++i) {
            line.push_back(at);
            heading += random.bounded(1.0) - 0.5;
            at += step * QPointF(std::cos(heading), std::sin(heading));
        }
        t.polyline(line);
    }
}

/// Zig-zags across the rows where bands meet (96, 192, …): sharp corners, whose miters reach far.
template <class T>
void zigzags(Calls<T> &t, int height, double amplitude)
{
    std::vector<QPointF> line;
    for (int edge = StrokeList::kBandRows; edge < height; edge += StrokeList::kBandRows)
        for (int k = 0; k < 6; ++k) {
            line.clear();
            for (int i = 0; i < 60; ++i)
                line.emplace_back(5 + 10.5 * i + 0.37 * k, edge + (i % 2 ? amplitude : -amplitude) + 0.11 * k);
            t.polyline(line);
        }
}

} // namespace

} // namespace fieldlab

Q_DECLARE_METATYPE(fieldlab::Case)

namespace fieldlab {

class TestStrokeList : public QObject {
    Q_OBJECT
private slots:
    void bandsPaintWhatOnePainterPaints_data();
    void bandsPaintWhatOnePainterPaints();
    void stateTheBandsDoNotRepeatIsPaintedDirectly_data();
    void stateTheBandsDoNotRepeatIsPaintedDirectly();
    void smallListsAndOtherDevicesArePaintedDirectly();
};

void TestStrokeList::bandsPaintWhatOnePainterPaints_data()
{
    QTest::addColumn<Case>("c");
    auto thin = [](auto &t) {
        t.pen(QPen(QColor(0, 114, 178), 1.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 400, 32, 6.0, QSize(640, 480), 1);
    };
    QTest::newRow("1 px antialiased walks") << makeCase(thin);
    Case aliased = makeCase(thin);
    aliased.antialiased = false;
    QTest::newRow("1 px aliased walks") << aliased;
    QTest::newRow("2 px round-joined walks") << overThinWalks([](auto &t) {
        t.pen(QPen(QColor(213, 94, 0), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 60, 32, 7.0, QSize(640, 480), 2);
    });
    QTest::newRow("translucent dashed walks, pens alternating") << overThinWalks([](auto &t) {
        QPen dashed(QColor(20, 20, 20, 160), 1.5, Qt::DashLine, Qt::FlatCap, Qt::RoundJoin);
        dashed.setDashPattern({5, 4});
        for (int k = 0; k < 6; ++k) {
            t.pen(k % 2 ? dashed : QPen(QColor(0, 158, 115, 200), 3.0));
            walks(t, 10, 40, 5.0, QSize(640, 480), 10 + quint32(k));
        }
    });
    QTest::newRow("12 px miter zig-zags across the bands' edges") << overThinWalks([](auto &t) {
        QPen pen(QColor(204, 121, 167), 12.0, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin);
        pen.setMiterLimit(8);
        t.pen(pen);
        zigzags(t, 480, 3.0);
    });
    QTest::newRow("a 50 px pen whose points stay 20 rows off a band") << overThinWalks([](auto &t) {
        QPen pen(QColor(230, 159, 0, 180), 50.0, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin);
        pen.setMiterLimit(3);
        t.pen(pen);
        std::vector<QPointF> line;
        for (int edge = StrokeList::kBandRows; edge < 480; edge += StrokeList::kBandRows) {
            line = {{40, edge - 20.0}, {200, edge - 24.0}, {260, edge - 20.5}, {600, edge - 21.0}};
            t.polyline(line);
        }
    });
    QTest::newRow("ellipses and crosses on the bands' edges") << overThinWalks([](auto &t) {
        for (int edge = StrokeList::kBandRows; edge < 480; edge += StrokeList::kBandRows)
            for (int i = 0; i < 60; ++i) {
                const QPointF c(8 + 10.3 * i, edge + 0.5 * (i % 7) - 1.5);
                t.pen(Qt::NoPen);
                t.brush(QColor(230, 159, 0));
                t.ellipse(c, 2.2 + 0.1 * (i % 5), 2.2 + 0.2 * (i % 3));
                t.pen(QPen(QColor(86, 180, 233), 1.4));
                t.line(c + QPointF(-3.5, -3.5), c + QPointF(3.5, 3.5));
                t.line(c + QPointF(-3.5, 3.5), c + QPointF(3.5, -3.5));
            }
    });
    QTest::newRow("sharp miters whose tips cross into a band") << overThinWalks([](auto &t) {
        QPen pen(QColor(86, 180, 233), 5.0, Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin);
        pen.setMiterLimit(8);
        t.pen(pen);
        std::vector<QPointF> line;
        for (int edge = StrokeList::kBandRows; edge < 480; edge += StrokeList::kBandRows)
            for (int i = 0; i < 40; ++i) { // a 33° corner 5 rows above the edge: its miter reaches 8.8 px
                const double x = 10 + 15.5 * i;
                line = {{x, edge - 15.0}, {x + 3, edge - 5.0}, {x + 6, edge - 15.0}};
                t.polyline(line);
            }
    });
    // Stretched 2,500 times more across the rows than along them: a 2-unit pen is 50 rows tall.
    Case stretched = makeCase([](auto &t) {
        QPen thin(QColor(150, 150, 150), 1.0);
        thin.setCosmetic(true);
        t.pen(thin);
        std::vector<QPointF> line;
        for (int k = 0; k < 400; ++k) {
            line.clear();
            for (int i = 0; i < 32; ++i)
                line.emplace_back(1000.0 + 1900.0 * i, 0.01 + 0.047 * k + 0.2 * std::sin(0.7 * i + k));
            t.polyline(line);
        }
        t.pen(QPen(QColor(213, 94, 0), 2.0, Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin));
        for (int edge = StrokeList::kBandRows; edge < 480; edge += StrokeList::kBandRows) {
            line = {{3000, (edge - 15) / 25.0}, {60000, (edge - 15) / 25.0}};
            t.polyline(line);
        }
    });
    stretched.transform = QTransform::fromScale(0.01, 25);
    QTest::newRow("a transform that stretches the rows 2,500 times more") << stretched;
    // The painter then maps without its world transform; the bands must too.
    Case disabled = overThinWalks([](auto &t) {
        t.pen(QPen(QColor(0, 114, 178), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 40, 32, 7.0, QSize(640, 480), 22);
    });
    disabled.transform = QTransform::fromTranslate(30, 20).scale(1.5, 1.5);
    disabled.state = [](QPainter &p) { p.setWorldMatrixEnabled(false); };
    QTest::newRow("a world transform set, then disabled") << disabled;
    Case unset = overThinWalks([](auto &t) {
        t.pen(QPen(QColor(0, 114, 178), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 40, 32, 7.0, QSize(640, 480), 23);
    });
    unset.state = [](QPainter &p) { p.resetTransform(); }; // as the renderer's painters: none ever set
    QTest::newRow("no world transform ever set") << unset;
    QTest::newRow("a translucent grid of long lines, off the pixel grid") << makeCase([](auto &t) {
        t.pen(QPen(QColor(0, 0, 0, 22), 1.0));
        for (int i = 0; i < 12; ++i) {
            t.line(QPointF(20.3 + 50.7 * i, 10), QPointF(20.3 + 50.7 * i, 470));
            t.line(QPointF(10, 15.6 + 38.9 * i), QPointF(630, 15.6 + 38.9 * i));
        }
    });
    QTest::newRow("a thousand heads, no thin stroke") << makeCase([](auto &t) {
        QRandomGenerator random(12);
        for (int i = 0; i < 1000; ++i) {
            t.pen(QPen(Qt::white, 1.5));
            t.brush(QColor::fromHsv(int(random.bounded(360)), 200, 200));
            t.ellipse(QPointF(random.bounded(640.0), random.bounded(480.0)), 4.5, 4.5);
        }
    });
    Case clipped = overThinWalks([](auto &t) {
        t.pen(QPen(QColor(0, 114, 178), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 60, 32, 7.0, QSize(640, 480), 4);
    });
    clipped.clip = QRectF(40.5, 30.25, 520.75, 401.5);
    QTest::newRow("a clip rectangle off the pixel grid") << clipped;
    // A hidpi canvas: logical coordinates, the image twice as many pixels, a painter scaled and moved.
    Case hidpi = overThinWalks([](auto &t) {
        t.pen(QPen(QColor(213, 94, 0), 1.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 100, 32, 4.0, QSize(320, 240), 5);
        QPen cosmetic(QColor(0, 0, 0), 0);
        t.pen(cosmetic);
        walks(t, 100, 32, 4.0, QSize(320, 240), 6);
    });
    hidpi.ratio = 2;
    hidpi.transform = QTransform::fromTranslate(7.25, -3.5).scale(1.1, 0.9);
    hidpi.clip = QRectF(10, 10, 290, 200);
    QTest::newRow("2× image, transformed painter") << hidpi;
    Case tall = makeCase(thin);
    tall.size = QSize(640, 1000); // the last band shorter than the others
    QTest::newRow("a last band of 40 rows") << tall;
}

void TestStrokeList::bandsPaintWhatOnePainterPaints()
{
    QFETCH(Case, c);
    QVERIFY2(inBands(c), "the case must be painted in bands");
    const QImage banded = listed(c);
    const QImage expected = direct(c);
    int differing = 0, worst = 0;
    QPoint first(-1, -1);
    for (int y = 0; y < expected.height(); ++y)
        for (int x = 0; x < expected.width(); ++x) {
            const QRgb a = banded.pixel(x, y), b = expected.pixel(x, y);
            if (a == b)
                continue;
            if (differing++ == 0)
                first = QPoint(x, y);
            worst = std::max({worst, std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b)), std::abs(qAlpha(a) - qAlpha(b))});
        }
    QVERIFY2(differing == 0, qPrintable(QStringLiteral("%1 pixels differ (the first at %2, %3), by up to %4 levels")
                                            .arg(differing).arg(first.x()).arg(first.y()).arg(worst)));
}

void TestStrokeList::stateTheBandsDoNotRepeatIsPaintedDirectly_data()
{
    QTest::addColumn<Case>("c");
    // A list that would be banded, under painter state the bands do not repeat.
    auto under = [](std::function<void(QPainter &)> state) {
        Case c = overThinWalks([](auto &t) {
            QPen dashed(QColor(0, 114, 178), 2.0, Qt::DashLine);
            t.pen(dashed);
            t.brush(QBrush(QColor(230, 159, 0), Qt::Dense4Pattern));
            walks(t, 20, 32, 7.0, QSize(640, 480), 21);
            t.ellipse(QPointF(300, 200), 60, 40);
        });
        c.state = std::move(state);
        return c;
    };
    QTest::newRow("a brush origin") << under([](QPainter &p) { p.setBrushOrigin(1, 0); });
    QTest::newRow("an opaque background") << under([](QPainter &p) {
        p.setBackgroundMode(Qt::OpaqueMode);
        p.setBackground(QColor(255, 255, 0));
    });
    QTest::newRow("a clip set before a translation") << under([](QPainter &p) {
        p.setClipRect(QRectF(50, 40, 400, 300));
        p.translate(25, 10);
    });
    QTest::newRow("a perspective transform") << under([](QPainter &p) {
        p.setWorldTransform(QTransform(1, 0, 0.0005, 0, 1, 0.0002, 0, 0, 1));
    });
}

void TestStrokeList::stateTheBandsDoNotRepeatIsPaintedDirectly()
{
    QFETCH(Case, c);
    QVERIFY(!inBands(c));
    QCOMPARE(listed(c), direct(c));
}

void TestStrokeList::smallListsAndOtherDevicesArePaintedDirectly()
{
    // Below kBandedWork, and on a device that is not an image, the calls go to the painter as
    // they were recorded: the same picture, the painter's clip kept.
    Case c = makeCase([](auto &t) {
        t.pen(QPen(QColor(0, 114, 178), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 10, 32, 7.0, QSize(640, 480), 7);
    });
    c.clip = QRectF(100, 100, 300, 200);
    QVERIFY(!inBands(c));
    QCOMPARE(listed(c), direct(c));
    // Mostly wide strokes (a hundred 2 px curves): painted on the painter, their outlines made once.
    const Case wide = makeCase([](auto &t) {
        t.pen(QPen(QColor(213, 94, 0), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        walks(t, 400, 32, 7.0, QSize(640, 480), 9);
        t.pen(QPen(QColor(0, 114, 178), 1.0));
        walks(t, 400, 32, 7.0, QSize(640, 480), 10);
    });
    QVERIFY(!inBands(wide));
    QCOMPARE(listed(wide), direct(wide));
    // A picture records what the list replays on it.
    StrokeList list;
    Calls<StrokeList> calls{list};
    c.onList(calls);
    QPicture picture;
    {
        QPainter p(&picture);
        setUp(p, c);
        list.paint(p, c.clip);
    }
    QImage played = blank(c);
    {
        QPainter p(&played);
        picture.play(&p);
    }
    QCOMPARE(played, direct(c));
}

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestStrokeList)
#include "test_stroke_list.moc"
