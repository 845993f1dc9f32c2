// Curves that coincide on screen (render/curve_coincidence.h): the rule on made-up pixel curves
// (identical ones coincide; 5 px apart, or together for only half their length, they do not), and
// on lessons: the bouncing ball's dopri5 lies on its closed form and on RK4 (its legend row says so
// and its path is dashed, so that RK4 shows through), lesson 1's RK4 lies on the exact circle and
// Euler does not.

#include "recording_device.h"

#include "render/curve_coincidence.h"
#include "render/scene_renderer.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solution.h"

#include <QDir>
#include <QTest>

#include <cmath>
#include <numbers>

namespace fieldlab {

using namespace testing;

namespace {

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

/// A circle of radius r pixels about (400, 300), n points, its normal pushed out by `offset`
/// pixels on the points at or past fraction `from` of its length.
std::vector<QPointF> circle(double r, int n, double offset = 0, double from = 0)
{
    std::vector<QPointF> points;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / (n - 1);
        const double radius = r + (double(k) >= from * (n - 1) ? offset : 0);
        points.emplace_back(400 + radius * std::cos(a), 300 + radius * std::sin(a));
    }
    return points;
}

/// The legend's texts drawn by the renderer.
QStringList texts(const std::vector<PaintCall> &calls)
{
    QStringList out;
    for (const PaintCall &call : calls)
        if (call.kind == PaintCall::Text)
            out << call.text;
    return out;
}

} // namespace

class TestCurveCoincidence : public QObject {
    Q_OBJECT

private slots:
    void theRule_data()
    {
        QTest::addColumn<double>("offset"); // pixels between the curves where they differ
        QTest::addColumn<double>("from");   // the share of the length after which they differ
        QTest::addColumn<int>("pointsB");   // b's number of points (a has 200)
        QTest::addColumn<bool>("coincide");
        QTest::newRow("identical") << 0.0 << 0.0 << 200 << true;
        QTest::newRow("identical, sampled differently") << 0.0 << 0.0 << 977 << true;
        QTest::newRow("1 px apart") << 1.0 << 0.0 << 200 << true;
        QTest::newRow("5 px apart") << 5.0 << 0.0 << 200 << false;
        QTest::newRow("2 px apart: past 1.5 px") << 2.0 << 0.0 << 200 << false;
        QTest::newRow("together for the first half only") << 5.0 << 0.5 << 200 << false;
        QTest::newRow("apart on the last 5 %: still one curve") << 5.0 << 0.95 << 200 << true;
    }

    void theRule()
    {
        QFETCH(double, offset);
        QFETCH(double, from);
        QFETCH(int, pointsB);
        QFETCH(bool, coincide);
        const auto a = circle(200, 200), b = circle(200, pointsB, offset, from);
        QCOMPARE(curvesCoincide(a, b), coincide);
        QCOMPARE(curvesCoincide(b, a), coincide); // symmetric
    }

    void aCurveAheadInTimeStillCoincides()
    {
        // The same circle, started a quarter turn later: at equal times a quarter turn apart, but
        // drawn on the same pixels.
        auto a = circle(200, 400);
        std::vector<QPointF> b(a.begin() + 100, a.end());
        b.insert(b.end(), a.begin() + 1, a.begin() + 101);
        QVERIFY(curvesCoincide(a, b));
    }

    void missingPointsAreFar()
    {
        const double nan = std::nan("");
        auto a = circle(200, 100), b = a;
        for (std::size_t k = 0; k < 50; ++k)
            b[k] = QPointF(nan, nan);
        QVERIFY(!curvesCoincide(a, b));
        QVERIFY(!curvesCoincide({}, a));
        QVERIFY(!curvesCoincide(a, {}));
    }

    void lessons_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("method"); // the row
        QTest::addColumn<QString>("note");   // what its legend entry ends with ("" nothing)
        QTest::addColumn<bool>("dashed");    // drawn dashed over the run it lies on
        // The ball's closed form is shown (ballistic_flight.h): dopri5 lies on it, and over rk4.
        QTest::newRow("ball: dopri5 on the closed form") << "21-bouncing-ball.json" << "dopri5" << "≈ exact" << true;
        QTest::newRow("ball: euler apart") << "21-bouncing-ball.json" << "euler" << "" << false;
        QTest::newRow("lesson 1: rk4 on the circle") << "01-euler-spiral.json" << "rk4" << "≈ exact" << false;
        QTest::newRow("lesson 1: euler apart") << "01-euler-spiral.json" << "euler" << "" << false;
        QTest::newRow("Arenstorf: dopri5 on the reference") << "10-arenstorf.json" << "dopri5" << "≈ reference" << false;
        QTest::newRow("Arenstorf: rk4 h = 0.01 apart") << "10-arenstorf.json" << "rk4" << "" << false;
        // Geometric frames: the curves compared over 1e-6 … 1e11 in log t, not in the last decade.
        // The note names the other row by its method alone when no other row has that method.
        QTest::newRow("Robertson: implicit Euler on radau5") << "11-robertson.json" << "implicit-euler" << "≈ radau5" << true;
        QTest::newRow("Robertson BDF: radau5 on bdf") << "24-robertson-bdf.json" << "radau5" << "≈ bdf" << true;
    }

    void lessons()
    {
        QFETCH(QString, file);
        QFETCH(QString, method);
        QFETCH(QString, note);
        QFETCH(bool, dashed);
        const Scene scene = loadSceneFile(QDir(scenesDir()).filePath(file).toStdString());
        const SceneSolution solution = solveForDisplay(scene);
        for (const QSize size : {QSize(1600, 1000), QSize(800, 600)}) {
            const RenderInput input = renderInput(solution, scene, std::nan(""));
            const SceneRenderer renderer;
            const QRectF target(QPointF(0, 0), QSizeF(size));
            const ViewTransform view = renderer.transform(scene, target);
            const auto coincident = runCoincidences(view, input, SceneRenderer::kDenseRuns);
            std::size_t row = scene.integrators.size();
            for (std::size_t i = 0; i < scene.integrators.size(); ++i)
                if (scene.integrators[i].solver.method == method.toStdString())
                    row = i;
            QVERIFY(row < scene.integrators.size());
            const CoincidenceNote found = coincidenceNote(input, coincident, row);
            QCOMPARE(found.text, note);
            QCOMPARE(found.dashed, dashed);

            // The legend says it: the row's text is its label, then the note.
            RecordingDevice device(size);
            QPainter painter(&device);
            renderer.paint(painter, target, input);
            painter.end();
            const QString label = SceneRenderer::integratorLabel(scene.integrators[row]);
            const QString expected = note.isEmpty() ? label : label + QStringLiteral("  ") + note;
            const QStringList drawn = texts(device.calls());
            QVERIFY2(std::any_of(drawn.begin(), drawn.end(), [&](const QString &t) { return t.startsWith(expected); }),
                     qPrintable(drawn.join(QStringLiteral(" | "))));
            if (!note.isEmpty())
                QVERIFY2(std::none_of(drawn.begin(), drawn.end(), [&](const QString &t) { return t == label; }),
                         qPrintable(drawn.join(QStringLiteral(" | "))));
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestCurveCoincidence)
#include "test_curve_coincidence.moc"
