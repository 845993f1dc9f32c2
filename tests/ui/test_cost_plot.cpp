// The renderer's accuracy-vs-cost picture (render/cost_plot.h), which fieldlab-cli bench --plot
// draws without Qt Widgets: curves of known points painted into a QImage, each point found at the
// pixel its (cost, error) maps to on log–log axes of whole decades, in its curve's colour; failed
// points (non-finite error) nowhere and not in the axes' span; the current point ringed; the
// legend naming each curve; and the PNG, SVG and PDF files written through exportPainting.
//
// The expected pixel is computed here from the decades and the axes' rectangle, not through
// ViewTransform: x = left + width·(log₁₀ c − log₁₀ c_lo)/(log₁₀ c_hi − log₁₀ c_lo), y likewise
// from the bottom. A pixel "is" a colour when every channel is within kColourTolerance of it;
// a point "is there" when its marker's centre is within kPixelTolerance (2 px) of where it maps.

#include "recording_device.h"

#include "render/axis_ticks.h"
#include "render/cost_plot.h"
#include "render/integrator_pen.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

/// An axis' range, as ViewDef holds it.
using Decades = std::array<double, 2>;
Q_DECLARE_METATYPE(Decades)

namespace fieldlab {

namespace {

constexpr int kColourTolerance = 24;
constexpr int kPixelTolerance = 2;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool near(QRgb pixel, const QColor &c)
{
    return std::abs(qRed(pixel) - c.red()) <= kColourTolerance && std::abs(qGreen(pixel) - c.green()) <= kColourTolerance &&
           std::abs(qBlue(pixel) - c.blue()) <= kColourTolerance;
}

/// Whether a pixel of colour c lies within `radius` pixels of p.
bool colourNear(const QImage &image, const QPointF &p, const QColor &c, int radius)
{
    const int cx = int(std::round(p.x())), cy = int(std::round(p.y()));
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x)
            if (image.valid(x, y) && near(image.pixel(x, y), c))
                return true;
    return false;
}

/// Whether a marker of colour c is centred within `radius` pixels of p: its disc (radius 3.5 px)
/// covers a solid 3×3 block of pixels around its centre, which a 2.5 px line or its round joins do
/// not. A block within 1 px of p puts the disc's centre within 2 px of it.
bool markerNear(const QImage &image, const QPointF &p, const QColor &c, int radius)
{
    const int cx = int(std::round(p.x())), cy = int(std::round(p.y()));
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x) {
            bool solid = true;
            for (int dy = -1; dy <= 1 && solid; ++dy)
                for (int dx = -1; dx <= 1 && solid; ++dx)
                    solid = image.valid(x + dx, y + dy) && near(image.pixel(x + dx, y + dy), c);
            if (solid)
                return true;
        }
    return false;
}

/// A curve with costs f·(2^k) and errors e0·(2^k)^(−slope): a line of that slope on log–log axes.
CostCurve powerCurve(const QString &name, int colour, double f0, double e0, double slope, int count)
{
    static const char *const methods[] = {"euler", "rk4", "implicit-euler", "dopri5", "radau5", "midpoint"};
    CostCurve curve;
    curve.name = name;
    curve.color = methodQColor(methods[colour % 6]);
    for (int k = 0; k < count; ++k) {
        const double f = f0 * std::pow(2.0, k);
        curve.fEvals << f;
        curve.seconds << f * 1e-7; // 0.1 µs an evaluation
        curve.error << e0 * std::pow(2.0, -slope * k);
    }
    return curve;
}

QImage paint(const CostPlot &plot, QSize size)
{
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::black); // the picture paints its own white background
    QPainter painter(&image);
    plot.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    return image;
}

/// Where (cost, error) lies on axes [x0, x1] × [y0, y1] (log–log) filling rect.
QPointF expectedPixel(const QRectF &rect, const std::array<double, 2> &x, const std::array<double, 2> &y, double cost,
                      double error)
{
    const double u = (std::log10(cost) - std::log10(x[0])) / (std::log10(x[1]) - std::log10(x[0]));
    const double v = (std::log10(error) - std::log10(y[0])) / (std::log10(y[1]) - std::log10(y[0]));
    return {rect.left() + u * rect.width(), rect.bottom() - v * rect.height()};
}

/// The shortest distance from p to the polyline through points.
double distanceToPolyline(const QPointF &p, const QPolygonF &points)
{
    double best = kInf;
    for (int i = 0; i < points.size(); ++i) {
        const QPointF a = points[i], b = points[std::min(i + 1, int(points.size()) - 1)];
        const QPointF d = b - a;
        const double length2 = QPointF::dotProduct(d, d);
        const double t = length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, d) / length2, 0.0, 1.0) : 0.0;
        const QPointF q = a + t * d - p;
        best = std::min(best, std::sqrt(QPointF::dotProduct(q, q)));
    }
    return best;
}

/// The first pixel of colour c around the axes (rect, and 5 px beyond it for the markers on its
/// edges) farther from the polyline than half the 2.5 px line or the 3.5 px marker and a pixel's
/// half-diagonal (4.5 px), or nothing; `count` is set to the pixels of colour c found.
std::optional<QPoint> strayPixel(const QImage &image, const QRectF &rect, const QPolygonF &line, const QColor &c, int *count)
{
    *count = 0;
    for (int py = int(rect.top()) - 5; py <= int(rect.bottom()) + 5; ++py)
        for (int px = int(rect.left()) - 5; px <= int(rect.right()) + 5; ++px)
            if (image.valid(px, py) && near(image.pixel(px, py), c)) {
                if (distanceToPolyline(QPointF(px, py), line) > 4.5)
                    return QPoint(px, py);
                ++*count;
            }
    return std::nullopt;
}

QStringList drawnTexts(const CostPlot &plot, QSize size)
{
    testing::RecordingDevice device(size);
    QPainter painter(&device);
    plot.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    QStringList texts;
    for (const testing::PaintCall &call : device.calls())
        if (call.kind == testing::PaintCall::Text)
            texts << call.text;
    return texts;
}

} // namespace

class TestCostPlot : public QObject {
    Q_OBJECT

private slots:
    // Euler (slope −1) and RK4 (slope −4) against f evaluations and against wall time, at two sizes:
    // every point in its colour at its pixel, on axes of whole decades around the data.
    void pointsAtTheirPixels_data()
    {
        QTest::addColumn<bool>("wallTime");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<Decades>("x");
        QTest::addColumn<Decades>("y");
        // euler: f 20 … 640, error 2e-2 … 6.25e-4; rk4: f 80 … 2560, error 4e-8 … 4e-8·32⁻⁴ ≈ 3.8e-14.
        QTest::newRow("f evaluations, 1200×800") << false << QSize(1200, 800) << Decades{10, 1e4} << Decades{1e-14, 1e-1};
        QTest::newRow("f evaluations, 640×480") << false << QSize(640, 480) << Decades{10, 1e4} << Decades{1e-14, 1e-1};
        // 0.1 µs an evaluation: 2e-6 … 2.56e-4 s.
        QTest::newRow("wall time, 1200×800") << true << QSize(1200, 800) << Decades{1e-6, 1e-3} << Decades{1e-14, 1e-1};
    }
    void pointsAtTheirPixels()
    {
        QFETCH(bool, wallTime);
        QFETCH(QSize, size);
        QFETCH(Decades, x);
        QFETCH(Decades, y);
        const std::vector<CostCurve> curves{powerCurve("euler", 0, 20, 2e-2, 1, 6), powerCurve("rk4", 1, 80, 4e-8, 4, 6)};
        const CostPlot plot(curves, wallTime ? CostAxis::WallTime : CostAxis::Evaluations);
        QCOMPARE(plot.view().x, x);
        QCOMPARE(plot.view().y, y);
        const QImage image = paint(plot, size);
        const QRectF target(QPointF(0, 0), QSizeF(size));
        const QRectF axes = plot.plotRect(target);
        QVERIFY(target.contains(axes));
        for (const CostCurve &curve : curves) {
            QPolygonF line;
            for (int i = 0; i < curve.error.size(); ++i) {
                const double cost = wallTime ? curve.seconds[i] : curve.fEvals[i];
                const QPointF at = expectedPixel(axes, x, y, cost, curve.error[i]);
                line << at;
                QVERIFY(axes.adjusted(-0.5, -0.5, 0.5, 0.5).contains(at));
                QVERIFY2(markerNear(image, at, curve.color, kPixelTolerance - 1),
                         qPrintable(QStringLiteral("%1 point %2 not at (%3, %4)").arg(curve.name).arg(i).arg(at.x()).arg(at.y())));
                // toPixel (what the CLI's caller would use) agrees with the closed form.
                QVERIFY((plot.toPixel(target, cost, curve.error[i]) - at).manhattanLength() < 1e-6);
            }
            // Nothing of the curve's colour off its polyline: no point drawn elsewhere.
            int count = 0;
            const auto stray = strayPixel(image, axes, line, curve.color, &count);
            QVERIFY2(!stray, qPrintable(QStringLiteral("%1 at (%2, %3)").arg(curve.name).arg(stray ? stray->x() : 0).arg(stray ? stray->y() : 0)));
            QVERIFY(count > 100);
        }
        // Halfway between two points (in log–log) the line is there but no marker: the test tells
        // a point from the line through it.
        for (const CostCurve &curve : curves) {
            const QVector<double> &cost = wallTime ? curve.seconds : curve.fEvals;
            const QPointF half = expectedPixel(axes, x, y, std::sqrt(cost[0] * cost[1]), std::sqrt(curve.error[0] * curve.error[1]));
            QVERIFY(colourNear(image, half, curve.color, 1));
            QVERIFY(!markerNear(image, half, curve.color, kPixelTolerance));
        }
    }

    // A failed point (error +∞ or NaN, as costCurves gives it) or one without a place on log axes
    // (error 0, cost 0) is not drawn: every pixel of the curve's colour inside the axes lies on the
    // polyline through the other points, and the axes span only those.
    void failedPointsAreNotDrawn_data()
    {
        QTest::addColumn<double>("badCost");
        QTest::addColumn<double>("badError");
        QTest::newRow("diverged: +inf") << 1e6 << kInf;
        QTest::newRow("NaN") << 1e6 << std::nan("");
        QTest::newRow("error 0") << 1e6 << 0.0;
        QTest::newRow("cost 0") << 0.0 << 1e-3;
    }
    void failedPointsAreNotDrawn()
    {
        QFETCH(double, badCost);
        QFETCH(double, badError);
        CostCurve curve;
        curve.name = "euler";
        curve.color = methodQColor("euler");
        // A failed point between two good ones, and it the one of the current settings.
        curve.fEvals = {10, badCost, 1000};
        curve.seconds = {1e-6, 1e-5, 1e-4};
        curve.error = {1e-1, badError, 1e-4};
        curve.current = 1;
        const CostPlot plot({curve});
        QCOMPARE(plot.view().x, (Decades{10, 1000}));
        QCOMPARE(plot.view().y, (Decades{1e-4, 1e-1}));
        QCOMPARE(plot.legendNames(), QStringList({"euler"})); // no ring drawn, so no ring in the legend
        const QSize size(900, 600);
        const QImage image = paint(plot, size);
        const QRectF axes = plot.plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        const QPolygonF line{expectedPixel(axes, plot.view().x, plot.view().y, 10, 1e-1),
                             expectedPixel(axes, plot.view().x, plot.view().y, 1000, 1e-4)};
        int count = 0;
        const auto stray = strayPixel(image, axes, line, curve.color, &count);
        QVERIFY2(!stray, qPrintable(QStringLiteral("(%1, %2)").arg(stray ? stray->x() : 0).arg(stray ? stray->y() : 0)));
        QVERIFY(count > 100); // the line itself is there
    }

    // A diverged point (Stiff drift's Euler: 1e102, 1e112) or a failed one is an outlier: the error
    // axis spans the other points only, and the outlier is a triangle of the curve's colour on the
    // axes' top edge at its cost, with a legend entry saying so; and the fitted line is drawn
    // over exactly its stretch.
    void outliersAreMarkedAtTheEdge_data()
    {
        QTest::addColumn<double>("outlierError");
        QTest::addColumn<double>("outlierCost");
        QTest::addColumn<double>("costFrom"); // the cost axis' first decade: the outlier's cost counts
        QTest::newRow("diverged 1e110") << 1e110 << 100.0 << 100.0;
        QTest::newRow("diverged 1e112, cheapest") << 1.6e112 << 10.0 << 10.0;
        QTest::newRow("failed") << kInf << 300.0 << 100.0;
    }
    void outliersAreMarkedAtTheEdge()
    {
        QFETCH(double, outlierError);
        QFETCH(double, outlierCost);
        QFETCH(double, costFrom);
        CostCurve curve;
        curve.name = "euler";
        curve.color = methodQColor("euler");
        curve.fEvals = {outlierCost, 1000, 2000, 4000, 8000};
        curve.seconds = {1e-6, 1e-5, 2e-5, 4e-5, 8e-5};
        curve.error = {outlierError, 8e-3, 4e-3, 2e-3, 1e-3};
        curve.outlier = {true, false, false, false, false};
        curve.label = "euler: 1.00 (order 1)";
        curve.fitFrom = 1;
        curve.fitTo = 4;
        curve.fitError[0] = 8e-3;
        curve.fitError[1] = 1e-3;
        const CostPlot plot({curve});
        QCOMPARE(plot.view().y, (Decades{1e-3, 1e-2})); // not up to 1e110
        QCOMPARE(plot.view().x, (Decades{costFrom, 10000}));
        QCOMPARE(plot.legendNames(), QStringList({"euler: 1.00 (order 1)", "diverged or failed (at the edge)"}));
        const QSize size(900, 600);
        const QImage image = paint(plot, size);
        const QRectF axes = plot.plotRect(QRectF(QPointF(0, 0), QSizeF(size)));
        // The triangle: its 12 px hang below the top edge at the outlier's cost.
        const QPointF top = expectedPixel(axes, plot.view().x, plot.view().y, outlierCost, plot.view().y[1]);
        QVERIFY(std::abs(top.y() - axes.top()) < 1);
        QVERIFY2(colourNear(image, top + QPointF(0, 8), curve.color, 4), "no triangle at the top edge");
        // Nothing of the curve's colour below the triangle at that cost: the point is not on the axes.
        for (double y = axes.top() + 16; y < axes.bottom(); y += 1)
            QVERIFY2(!near(image.pixel(int(std::round(top.x())), int(y)), curve.color) || outlierCost >= 1000,
                     qPrintable(QString::number(y)));
        // The fitted line: an 11 px band of the curve's colour at alpha 70 over white, seen 4 px
        // beside the measured line at its middle; and not past the stretch's ends.
        auto blend = [&](const QColor &c) {
            const double a = 70.0 / 255;
            return QColor(int(std::round(a * c.red() + (1 - a) * 255)), int(std::round(a * c.green() + (1 - a) * 255)),
                          int(std::round(a * c.blue() + (1 - a) * 255)));
        };
        const QPointF from = expectedPixel(axes, plot.view().x, plot.view().y, 1000, 8e-3),
                      to = expectedPixel(axes, plot.view().x, plot.view().y, 8000, 1e-3);
        const QPointF middle = (from + to) / 2, along = (to - from) / std::hypot(to.x() - from.x(), to.y() - from.y());
        const QPoint beside = (middle + 4 * QPointF(-along.y(), along.x())).toPoint(); // 4 px across the line
        QVERIFY2(near(image.pixel(beside), blend(curve.color)), qPrintable(QColor(image.pixel(beside)).name()));
        const QPointF beyond = expectedPixel(axes, plot.view().x, plot.view().y, 8000 * 1.5, 1e-3 / 1.5);
        QVERIFY(!colourNear(image, beyond, blend(curve.color), 2));
    }

    // The current settings: a ring of 9 px around its point (its four compass points in the curve's
    // colour), and one legend entry saying what rings mean; none without a current point.
    void currentPointIsRinged_data()
    {
        QTest::addColumn<int>("current");
        QTest::addColumn<bool>("ringed");
        QTest::newRow("third point") << 2 << true;
        QTest::newRow("none") << -1 << false;
        QTest::newRow("out of range") << 6 << false;
    }
    void currentPointIsRinged()
    {
        QFETCH(int, current);
        QFETCH(bool, ringed);
        CostCurve curve = powerCurve("rk4", 1, 80, 4e-8, 4, 6);
        curve.current = current;
        const CostPlot plot({curve});
        const QSize size(1200, 800);
        const QRectF target(QPointF(0, 0), QSizeF(size));
        const QImage image = paint(plot, size);
        const QPointF at = plot.toPixel(target, curve.fEvals[2], curve.error[2]);
        int compass = 0;
        for (const QPointF offset : {QPointF(9, 0), QPointF(-9, 0), QPointF(0, 9), QPointF(0, -9)})
            compass += colourNear(image, at + offset, curve.color, 1);
        QCOMPARE(compass == 4, ringed);
        QCOMPARE(plot.legendNames(), ringed ? QStringList({"rk4", "current settings"}) : QStringList({"rk4"}));
    }

    // The axes span the decades of the drawn data: whole powers of ten around the smallest and the
    // largest cost and error, at least one decade; every decade label drawn where there are few.
    void axesSpanTheDecades_data()
    {
        QTest::addColumn<QVector<double>>("cost");
        QTest::addColumn<QVector<double>>("error");
        QTest::addColumn<Decades>("x");
        QTest::addColumn<Decades>("y");
        QTest::newRow("inside decades") << QVector<double>{20, 2560} << QVector<double>{3e-9, 0.04} << Decades{10, 1e4}
                                        << Decades{1e-9, 0.1};
        QTest::newRow("on powers of ten") << QVector<double>{10, 1000} << QVector<double>{1e-6, 1e-2} << Decades{10, 1000}
                                          << Decades{1e-6, 1e-2};
        QTest::newRow("one point") << QVector<double>{50} << QVector<double>{2e-5} << Decades{10, 100} << Decades{1e-5, 1e-4};
        QTest::newRow("one point on a power") << QVector<double>{100} << QVector<double>{1e-3} << Decades{100, 1000}
                                              << Decades{1e-3, 1e-2};
        QTest::newRow("no drawable point") << QVector<double>{100} << QVector<double>{kInf} << Decades{1, 10} << Decades{1, 10};
    }
    void axesSpanTheDecades()
    {
        QFETCH(QVector<double>, cost);
        QFETCH(QVector<double>, error);
        QFETCH(Decades, x);
        QFETCH(Decades, y);
        CostCurve curve;
        curve.name = "rk4";
        curve.color = methodQColor("rk4");
        curve.fEvals = cost;
        curve.seconds = cost;
        curve.error = error;
        const CostPlot plot({curve});
        QCOMPARE(plot.view().x, x);
        QCOMPARE(plot.view().y, y);
        const QStringList texts = drawnTexts(plot, QSize(1200, 800));
        for (const Decades &range : {x, y})
            for (const Tick &tick : logTicks(range[0], range[1]))
                QVERIFY2(texts.contains(tick.label), qPrintable(tick.label));
        // The ends of each axis are labelled 10^k with k the range's exponents, spelt out here
        // apart from logTicks: "10⁻¹⁴", "10³".
        const auto decadeLabel = [](double value) {
            static const char *const superscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
            const long k = std::lround(std::log10(value));
            QString label = QStringLiteral("10") + (k < 0 ? QStringLiteral("⁻") : QString());
            for (const QChar c : QString::number(std::labs(k)))
                label += QString::fromUtf8(superscripts[c.digitValue()]);
            return label;
        };
        for (const Decades &range : {x, y})
            for (double end : range)
                QVERIFY2(texts.contains(decadeLabel(end)), qPrintable(decadeLabel(end)));
    }

    // The legend names each curve, in order, and the picture carries the window's texts.
    void legendAndTexts_data()
    {
        QTest::addColumn<QStringList>("names");
        QTest::addColumn<bool>("wallTime");
        QTest::newRow("two") << QStringList{"euler", "rk4"} << false;
        QTest::newRow("repeats numbered") << uniqueNames({"rk4", "dopri5", "rk4"}) << true;
        QTest::newRow("one") << QStringList{"radau5"} << false;
    }
    void legendAndTexts()
    {
        QFETCH(QStringList, names);
        QFETCH(bool, wallTime);
        std::vector<CostCurve> curves;
        for (int i = 0; i < names.size(); ++i)
            curves.push_back(powerCurve(names[i], i, 10.0 * (i + 1), 1e-2, i + 1, 4));
        const CostPlot plot(curves, wallTime ? CostAxis::WallTime : CostAxis::Evaluations);
        QCOMPARE(plot.legendNames(), names);
        const QStringList texts = drawnTexts(plot, QSize(1200, 800));
        for (const QString &name : names)
            QVERIFY2(texts.count(name) == 1, qPrintable(name));
        for (const QString &text : {QStringLiteral("Accuracy against cost"), QStringLiteral("error at t1, ‖x − x_ref‖∞"),
                                    wallTime ? QStringLiteral("wall time, s") : QStringLiteral("f evaluations")})
            QVERIFY2(texts.contains(text), qPrintable(text));
    }

    // The files: PNG at its size (the smallest one too), SVG naming each curve, PDF; a refused name
    // or size leaves nothing.
    void exports_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("ok");
        QTest::newRow("png") << "plot.png" << CostPlot::defaultExportSize() << true;
        QTest::newRow("svg") << "plot.svg" << CostPlot::defaultExportSize() << true;
        QTest::newRow("pdf") << "plot.PDF" << CostPlot::defaultExportSize() << true;
        // The smallest picture exportPainting takes: the margins do not fit, the axes shrink to 8 px.
        QTest::newRow("png 16×16") << "tiny.png" << QSize(16, 16) << true;
        QTest::newRow("gif refused") << "plot.gif" << CostPlot::defaultExportSize() << false;
        QTest::newRow("15 px refused") << "plot.png" << QSize(15, 800) << false;
    }
    void exports()
    {
        QFETCH(QString, name);
        QFETCH(QSize, size);
        QFETCH(bool, ok);
        QTemporaryDir dir;
        const QString file = dir.filePath(name);
        const CostPlot plot({powerCurve("euler", 0, 20, 2e-2, 1, 6), powerCurve("rk4 #2", 1, 80, 4e-8, 4, 6)});
        QString error;
        QCOMPARE(exportCostPlot(plot, file, size, &error), ok);
        if (!ok) {
            QVERIFY2(error.startsWith(file + ": ") && (error.contains("gif") || error.contains("15×800")), qPrintable(error));
            QVERIFY(!QFile::exists(file));
            return;
        }
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QFile in(file);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray bytes = in.readAll();
        if (name.endsWith("png")) {
            const QImage image = QImage::fromData(bytes, "PNG");
            QCOMPARE(image.size(), size);
            QVERIFY(near(image.pixel(1, 1), Qt::white));
        } else if (name.endsWith("svg")) {
            for (const char *text : {"euler", "rk4 #2", "<title>Accuracy against cost</title>"})
                QVERIFY2(bytes.contains(text), text);
        } else {
            QVERIFY(bytes.startsWith("%PDF"));
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestCostPlot)
#include "test_cost_plot.moc"
