// The phase-plane layers as the renderer draws them (recording_device.h), from solveForDisplay as
// fieldlab-cli render computes them: Van der Pol's nullclines lie on y = 0 and on the curve
// (1 − x²) y = x within a pixel, dashed in their two colours; Lotka–Volterra's equilibria are a
// saddle cross at (0, 0) and a centre ring at (γ/δ, α/β) = (1, 0.5); a seed on Van der Pol's
// cycle is labelled with its period 6.663 (published 6.6632868593); a both-ways run of the
// rotation covers the circle from the seed in both directions of time. The scene keys for the
// layers and the direction read and write back.

#include "recording_device.h"

#include "render/scene_renderer.h"
#include "fieldlab/scene_solution.h"
#include "render/view_transform.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fieldlab {

using namespace testing;

namespace {

/// Van der Pol's period at μ = 1 (Clarkson et al.; README's analyze).
constexpr double kVanDerPolPeriod = 6.6632868593231;

Scene galleryScene(const char *name)
{
    return loadSceneFile(std::string(FIELDLAB_SCENES_DIR "/").append(name));
}

struct Painted {
    std::vector<PaintCall> calls;
    QRectF plot;
};

Painted record(const Scene &scene, const SceneSolution &solution, QSize size = QSize(900, 700))
{
    RecordingDevice device(size);
    const SceneRenderer renderer;
    const QRectF target(QPointF(0, 0), QSizeF(size));
    QPainter painter(&device);
    renderer.paint(painter, target, renderInput(solution, scene, std::nan("")));
    painter.end();
    return {device.calls(), renderer.plotRect(target)};
}

/// The polylines drawn dashed in nullcline k's colour, inside the plot.
std::vector<QPolygonF> nullclineLines(const Painted &painted, int k)
{
    const QRectF plot = painted.plot.adjusted(-1, -1, 1, 1);
    std::vector<QPolygonF> lines;
    for (const PaintCall &call : painted.calls)
        if (call.kind == PaintCall::Polyline && call.pen.color() == SceneRenderer::nullclineColor(k) &&
            call.pen.style() == Qt::CustomDashLine &&
            std::all_of(call.points.begin(), call.points.end(), [&](const QPointF &p) { return plot.contains(p); }))
            lines.push_back(call.points);
    return lines;
}

} // namespace

class TestPhaseRender : public QObject {
    Q_OBJECT

private slots:
    void nullclinesLieOnTheZerosOfF_data()
    {
        QTest::addColumn<int>("component");
        QTest::newRow("x' = y = 0") << 0;
        QTest::newRow("y' = (1 - x^2) y - x = 0") << 1;
    }

    void nullclinesLieOnTheZerosOfF()
    {
        QFETCH(int, component);
        Scene scene = galleryScene("07-van-der-pol.json");
        scene.show.nullclines = true;
        const SceneSolution solution = solveForDisplay(scene);
        QVERIFY(solution.phase.nullclines.has_value());
        const Painted painted = record(scene, solution);
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        const std::vector<QPolygonF> lines = nullclineLines(painted, component);
        QVERIFY2(!lines.empty(), "no dashed polyline in the nullcline's colour");
        // Pixels per world unit (linear axes): the first-order distance of a point to f_c = 0 is
        // |f_c| / |∇f_c| measured in pixels.
        const double px = 1 / view.worldPerPixelX(), py = 1 / view.worldPerPixelY();
        int points = 0;
        double worst = 0;
        for (const QPolygonF &line : lines)
            for (const QPointF &p : line) {
                const QPointF w = view.toWorld(p);
                const double x = w.x(), y = w.y();
                const double f = component == 0 ? y : (1 - x * x) * y - x;
                const double fx = component == 0 ? 0 : -2 * x * y - 1, fy = component == 0 ? 1 : 1 - x * x;
                worst = std::max(worst, std::abs(f) / std::hypot(fx / px, fy / py));
                ++points;
            }
        QVERIFY2(worst <= 1.0, qPrintable(QStringLiteral("a point %1 px off the nullcline").arg(worst)));
        // y = 0 crosses the view once; the cubic's three branches (x < −1, |x| < 1, x > 1) cover it.
        QVERIFY(points >= 50);
        QCOMPARE(int((*solution.phase.nullclines)[std::size_t(component)].branches.size()), component == 0 ? 1 : 3);
    }

    void lotkaVolterraEquilibriaHaveTheirMarkers()
    {
        Scene scene = galleryScene("09-lotka-volterra.json");
        scene.show.equilibria = true;
        const SceneSolution solution = solveForDisplay(scene);
        const auto &equilibria = solution.phase.equilibria;
        QCOMPARE(int(equilibria.size()), 2);
        // Sorted by (x, y): the saddle at the origin (λ = α, −γ), the centre at (γ/δ, α/β).
        QCOMPARE(equilibria[0].kind, EquilibriumKind::Saddle);
        QCOMPARE(equilibria[1].kind, EquilibriumKind::Centre);
        QVERIFY(std::abs(equilibria[1].x[0] - 1.0) < 1e-9 && std::abs(equilibria[1].x[1] - 0.5) < 1e-9);
        const Painted painted = record(scene, solution);
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        const double r = 6.0; // marker radius at scale 1

        // The saddle: two crossing strokes from c ± (r, r) and c ± (r, −r).
        const QPointF saddle = view.toPixel(0, 0);
        int strokes = 0;
        for (const PaintCall &call : painted.calls)
            if (call.kind == PaintCall::Lines && call.points.size() == 2) {
                const QPointF a = call.points[0] - saddle, b = call.points[1] - saddle;
                const bool diagonal = std::abs(std::abs(a.x()) - r) < 1e-6 && std::abs(std::abs(a.y()) - r) < 1e-6 &&
                                      std::abs(a.x() + b.x()) < 1e-6 && std::abs(a.y() + b.y()) < 1e-6;
                strokes += diagonal ? 1 : 0;
            }
        QCOMPARE(strokes, 2);

        // The centre: a hollow ring of radius r with a filled dot in it.
        const QPointF centre = view.toPixel(1, 0.5);
        bool ring = false, dot = false;
        for (const PaintCall &call : painted.calls) {
            if (call.kind != PaintCall::Ellipse)
                continue;
            const QRectF box = call.points.boundingRect();
            if (std::hypot(box.center().x() - centre.x(), box.center().y() - centre.y()) > 1e-6)
                continue;
            ring |= std::abs(box.width() / 2 - r) < 1e-6 && call.brush.color() == Qt::white;
            dot |= std::abs(box.width() / 2 - 0.3 * r) < 1e-6 && call.brush.color() != Qt::white;
        }
        QVERIFY(ring);
        QVERIFY(dot);
    }

    void vanDerPolReportsItsPeriodBesideTheSeed()
    {
        Scene scene = galleryScene("07-van-der-pol.json");
        scene.show.periods = true;
        const SceneSolution solution = solveForDisplay(scene);
        QCOMPARE(solution.phase.periods.size(), scene.seeds.size());
        // Both seeds (inside and outside the cycle) settle on it: the same period, to 1e-6.
        for (double period : solution.phase.periods)
            QVERIFY2(std::abs(period - kVanDerPolPeriod) < 1e-6, qPrintable(QString::number(period, 'g', 12)));
        const Painted painted = record(scene, solution);
        const ViewTransform view = ViewTransform::ofScene(scene, painted.plot);
        for (const auto &seed : scene.seeds) {
            const QPointF at = view.toPixel(seed[0], seed[1]);
            bool labelled = false;
            for (const PaintCall &call : painted.calls)
                if (call.kind == PaintCall::Text && call.text == QStringLiteral("T = 6.663")) {
                    const QPointF p = call.points.first();
                    // Beside the seed (above right unless the plot's edge or the legend is there).
                    labelled |= std::abs(p.x() - at.x()) < 150 && std::abs(p.y() - at.y()) < 100;
                }
            QVERIFY2(labelled, qPrintable(QStringLiteral("no period label beside (%1, %2)").arg(seed[0]).arg(seed[1])));
        }
    }

    void noLayerIsComputedUnlessShown()
    {
        const Scene scene = galleryScene("07-van-der-pol.json");
        const SceneSolution solution = solveForDisplay(scene);
        QVERIFY(!solution.phase.nullclines.has_value());
        QVERIFY(solution.phase.equilibria.empty() && !solution.phase.equilibriaSearched);
        QVERIFY(solution.phase.periods.empty());
    }

    void bothDirectionsCoverTheCircle_data()
    {
        QTest::addColumn<int>("direction");
        QTest::newRow("both") << int(TimeDirection::Both);
        QTest::newRow("backward") << int(TimeDirection::Backward);
    }

    void bothDirectionsCoverTheCircle()
    {
        QFETCH(int, direction);
        Scene scene = defaultScene(); // the rotation, a seed at (1, 0)
        scene.seeds = {{1, 0}};
        scene.time.t0 = 0;
        scene.time.t1 = std::numbers::pi;
        scene.time.direction = TimeDirection(direction);
        scene.integrators.resize(1);
        scene.integrators[0].solver.method = "rk4";
        scene.integrators[0].solver.h = 0.01;
        const std::vector<SceneRun> runs = solveScene(scene, displayOutput(scene, scene.integrators[0]));
        QCOMPARE(int(runs.size()), 1);
        const Trajectory &t = runs[0].trajectory;
        QCOMPARE(runs[0].result.status, RunStatus::Ok);
        const bool both = TimeDirection(direction) == TimeDirection::Both;
        // Both: [t0 − π, t0 + π] in increasing t; backward: t0 down to t0 − π.
        QCOMPARE(t.times.front(), both ? -std::numbers::pi : 0.0);
        QCOMPARE(t.times.back(), both ? std::numbers::pi : -std::numbers::pi);
        bool throughSeed = false, below = false, above = false;
        double worst = 0;
        for (std::size_t k = 0; k < t.size(); ++k) {
            const double tk = t.times[k], x = t.states[2 * k], y = t.states[2 * k + 1];
            throughSeed |= tk == 0 && x == 1 && y == 0;
            worst = std::max(worst, std::hypot(x - std::cos(tk), y - std::sin(tk)));
            below |= tk < -1 && y < -0.5; // the backward half runs clockwise, under the x axis
            above |= tk > 1 && y > 0.5;
        }
        QVERIFY(throughSeed);
        QVERIFY(below);
        QCOMPARE(above, both);
        // RK4 at h = 0.01 over π: the global error is about π h⁴/120 ≈ 3e-10; 1e-8 leaves room.
        QVERIFY2(worst < 1e-8, qPrintable(QString::number(worst)));
        // A both-ways run costs both runs: 2 · 315 steps of 4 evaluations, give or take the last.
        QVERIFY(!both || runs[0].result.stats.fEvals >= 2 * 314 * 4);
    }

    void sceneKeysReadAndWriteBack()
    {
        Scene scene = defaultScene();
        scene.show.nullclines = scene.show.equilibria = scene.show.manifolds = scene.show.periods = true;
        scene.time.direction = TimeDirection::Backward;
        const Scene back = parseScene(serializeScene(scene));
        QVERIFY(back.show.nullclines && back.show.equilibria && back.show.manifolds && back.show.periods);
        QCOMPARE(back.time.direction, TimeDirection::Backward);
        // Off by default and not written: a v1 scene of an older build reads the same.
        const std::string plain = serializeScene(defaultScene());
        QVERIFY(plain.find("nullclines") == std::string::npos && plain.find("direction") == std::string::npos);
    }

    void badLayerKeysAreRefusedWithTheirPath()
    {
        Scene scene = defaultScene();
        std::string text = serializeScene(scene);
        const std::string key = "\"arrows\": true";
        QVERIFY(text.find(key) != std::string::npos);
        text.replace(text.find(key), key.size(), "\"arrows\": true, \"nullclines\": 3");
        try {
            parseScene(text);
            QFAIL("a number for show.nullclines was accepted");
        } catch (const SceneError &e) {
            QVERIFY2(std::string(e.what()).find("show.nullclines") != std::string::npos, e.what());
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestPhaseRender)
#include "test_ui_phase_render.moc"
