// The canvas's kept layers (render/layer_cache.h) paint SceneRenderer::paint's picture exactly:
// lesson 1 with three seeds, arrows and exact curves, painted through a warmed cache and straight
// by the renderer after each kind of change (a seed moved while dragged or not, a layer toggled, the
// view zoomed, the animation time moved, the highlight, the style, the size, the device pixel
// ratio), the two images compared pixel for pixel. Each change must also change the picture (a
// stale layer would show the old one) and redraw only the layers it concerns.

#include "render/layer_cache.h"
#include "render/scene_renderer.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solution.h"

#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <functional>
#include <memory>

namespace fieldlab {

namespace {

/// A solved scene and the ids its curves carry (as the engine gives them: new curve, new id).
struct Solved {
    Scene scene;
    SceneSolution solution;
    std::vector<std::uint64_t> runIds, exactIds;
    double time = std::nan("");
    int highlighted = -1;

    RenderInput input() const
    {
        RenderInput in = renderInput(solution, scene, time);
        for (std::size_t k = 0; k < in.runs.size(); ++k)
            in.runs[k].id = runIds[k];
        in.exactIds = exactIds;
        in.highlightedSeed = highlighted;
        return in;
    }
};

std::uint64_t g_lastId = 0;

/// Solves s.scene again (its field kept, as the window keeps it); the curves of `seed` (every
/// seed: −1) get new ids, the others keep theirs (their curves are the same).
void solve(Solved &s, int seed = -1)
{
    const std::vector<std::uint64_t> runIds = s.runIds, exactIds = s.exactIds;
    std::unique_ptr<System> field = std::move(s.solution.field); // the window keeps its field: same address
    s.solution = solveForDisplay(s.scene);
    if (field)
        s.solution.field = std::move(field);
    s.runIds.assign(s.solution.runs.size(), 0);
    for (std::size_t k = 0; k < s.solution.runs.size(); ++k)
        s.runIds[k] = seed >= 0 && int(s.solution.runs[k].seed) != seed && k < runIds.size() ? runIds[k] : ++g_lastId;
    s.exactIds.assign(s.solution.exact.size(), 0);
    for (std::size_t j = 0; j < s.solution.exact.size(); ++j)
        s.exactIds[j] = seed >= 0 && int(j) != seed && j < exactIds.size() ? exactIds[j] : ++g_lastId;
}

Solved lesson()
{
    Solved s;
    s.scene = loadSceneFile(FIELDLAB_SCENES_DIR "/01-euler-spiral.json");
    s.scene.seeds = {{1, 0}, {0, 1.5}, {-0.5, -0.5}};
    s.scene.show.arrows = true;
    s.scene.show.exact = true;
    solve(s);
    return s;
}

struct Device {
    QSize logical = {900, 600};
    double ratio = 1;
};

QImage blank(const Device &d)
{
    QImage image((QSizeF(d.logical) * d.ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::black); // every pixel is painted over: none may stay black
    image.setDevicePixelRatio(d.ratio);
    return image;
}

QImage uncached(const Solved &s, const SceneRenderer &renderer, const Device &d)
{
    QImage image = blank(d);
    QPainter p(&image);
    renderer.paint(p, QRectF(QPointF(0, 0), QSizeF(d.logical)), s.input());
    return image;
}

QImage cached(LayerCache &cache, const Solved &s, const SceneRenderer &renderer, const Device &d, std::uint64_t revision)
{
    QImage image = blank(d);
    QPainter p(&image);
    cache.paint(p, image.size(), d.ratio, QRectF(QPointF(0, 0), QSizeF(d.logical)), renderer, s.input(), revision);
    return image;
}

int differingPixels(const QImage &a, const QImage &b)
{
    if (a.size() != b.size())
        return -1;
    int n = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto *ra = reinterpret_cast<const QRgb *>(a.constScanLine(y));
        const auto *rb = reinterpret_cast<const QRgb *>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x)
            n += ra[x] != rb[x];
    }
    return n;
}

/// A change: what it does to the scene, the renderer and the device (and the revision, bumped
/// where the caller would bump it).
using Change = std::function<void(Solved &, SceneRenderer &, Device &, std::uint64_t &)>;

} // namespace

class TestLayerCache : public QObject {
    Q_OBJECT

private slots:
    void sameAsUncached_data()
    {
        QTest::addColumn<Change>("change");
        QTest::addColumn<bool>("changesPicture");
        // Which layers the change must redraw: field, base, picture (the picture always with the others).
        QTest::addColumn<bool>("field");
        QTest::addColumn<bool>("base");

        QTest::newRow("nothing") << Change([](Solved &, SceneRenderer &, Device &, std::uint64_t &) {}) << false << false
                                 << false;
        QTest::newRow("seed moved while dragged (highlighted)")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) {
                   s.scene.seeds[0] = {1.3, 0.4};
                   solve(s, 0);
               })
            << true << false << false;
        QTest::newRow("seed moved, not highlighted") << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) {
            s.highlighted = -1;
            s.scene.seeds[1] = {0.2, 1.1};
            solve(s, 1);
        }) << true << false << true;
        QTest::newRow("highlight moved to another seed")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) { s.highlighted = 2; }) << true << false << true;
        QTest::newRow("layer toggled: exact curves off")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) { s.scene.show.exact = false; }) << true
            << false << true;
        QTest::newRow("layer toggled: arrows off")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) { s.scene.show.arrows = false; }) << true << true
            << true;
        QTest::newRow("layer toggled: step markers on")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) {
                   s.scene.show.steps = true;
                   solve(s); // step records are kept only when shown
               })
            << true << false << true;
        QTest::newRow("view zoomed") << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) {
            s.scene.view.x = {-2, 2};
            s.scene.view.y = {-1.6, 1.6};
        }) << true << true << true;
        // The lesson's field is autonomous: its arrows are the same at every time.
        QTest::newRow("animation time moved")
            << Change([](Solved &s, SceneRenderer &, Device &, std::uint64_t &) { s.time = 2.0; }) << true << false << true;
        QTest::newRow("presentation style") << Change([](Solved &, SceneRenderer &r, Device &, std::uint64_t &revision) {
            RenderStyle style = r.style();
            style.scale = kPresentationScale;
            r.setStyle(style);
            ++revision;
        }) << true << true << true;
        QTest::newRow("resized") << Change([](Solved &, SceneRenderer &, Device &d, std::uint64_t &) {
            d.logical = {700, 650};
        }) << true << true << true;
        QTest::newRow("device pixel ratio 2")
            << Change([](Solved &, SceneRenderer &, Device &d, std::uint64_t &) { d.ratio = 2; }) << true << true << true;
        QTest::newRow("revision bumped (a new field at the same address)")
            << Change([](Solved &, SceneRenderer &, Device &, std::uint64_t &revision) { ++revision; }) << false << true << true;
    }

    void sameAsUncached()
    {
        QFETCH(Change, change);
        QFETCH(bool, changesPicture);
        QFETCH(bool, field);
        QFETCH(bool, base);
        Solved s = lesson();
        s.highlighted = 0;
        SceneRenderer renderer;
        Device device;
        std::uint64_t revision = 1;
        LayerCache cache;
        const QImage before = cached(cache, s, renderer, device, revision);
        QCOMPARE(differingPixels(before, uncached(s, renderer, device)), 0);
        QVERIFY(cache.redrawn().field && cache.redrawn().base && cache.redrawn().picture);

        change(s, renderer, device, revision);
        const QImage after = cached(cache, s, renderer, device, revision);
        const QImage expected = uncached(s, renderer, device);
        QCOMPARE(differingPixels(after, expected), 0);
        // The change shows: a layer kept when it should have been redrawn would show the old picture.
        QCOMPARE(before.size() != expected.size() || differingPixels(before, expected) > 0, changesPicture);
        QCOMPARE(cache.redrawn().field, field);
        QCOMPARE(cache.redrawn().base, base);
        QCOMPARE(cache.redrawn().picture, changesPicture || field || base);
    }

    void aForcedFieldsArrowsFollowTheTime()
    {
        // dx/dt = y, dy/dt = −x + 2 cos 3t: the arrows at t = 0.5 are not those at t = 0.
        Solved s = lesson();
        s.scene.field = ExpressionDef{{"x", "y"}, {"y", "-x + 2*cos(3*t)"}, {}, {}, {}, false};
        s.scene.show.exact = false;
        s.exactIds.clear();
        s.solution.field.reset();
        solve(s);
        s.time = 0.0;
        SceneRenderer renderer;
        const Device device;
        LayerCache cache;
        cached(cache, s, renderer, device, 1);
        s.time = 0.5;
        const QImage after = cached(cache, s, renderer, device, 1);
        QVERIFY(cache.redrawn().field);
        QCOMPARE(differingPixels(after, uncached(s, renderer, device)), 0); // kept arrows of t = 0 would differ
    }

    void aSeedAddedPastTheDenseCountRedrawsTheBase()
    {
        // 75 seeds × 4 integrators: 300 runs, drawn 2 px wide. A 76th seed makes the scene one of
        // 304 runs, drawn 1 px wide from then on (RenderInput::shownRunCount), before its own runs
        // arrive: the kept base, of the same 300 curves, is 2 px wide and must be drawn again.
        Solved s = lesson();
        s.scene.show.exact = false;
        s.scene.seeds.clear();
        for (int j = 0; j < 75; ++j)
            s.scene.seeds.push_back({-1.5 + 3.0 * j / 75, 0.25});
        solve(s);
        QCOMPARE(s.solution.runs.size(), std::size_t(300));
        SceneRenderer renderer;
        const Device device;
        LayerCache cache;
        const QImage before = cached(cache, s, renderer, device, 1);
        QCOMPARE(s.input().shownRunCount(), std::size_t(300));
        s.scene.seeds.push_back({0, -1.25}); // its runs not in yet: the input keeps the 300
        QCOMPARE(s.input().runs.size(), std::size_t(300));
        QCOMPARE(s.input().shownRunCount(), std::size_t(304));
        const QImage after = cached(cache, s, renderer, device, 1);
        QVERIFY(cache.redrawn().base);
        const QImage expected = uncached(s, renderer, device);
        QCOMPARE(differingPixels(after, expected), 0);
        QVERIFY2(differingPixels(before, expected) > 1000, "the 300 curves are drawn thinner");
    }

    void unknownCurvesAreNeverKept()
    {
        // Curves without ids (fieldlab-cli's input) are painted every time: another solution at
        // the same addresses cannot show the old one.
        Solved s = lesson();
        SceneRenderer renderer;
        const Device device;
        LayerCache cache;
        s.runIds.assign(s.runIds.size(), 0);
        cached(cache, s, renderer, device, 1);
        cached(cache, s, renderer, device, 1);
        QVERIFY(cache.redrawn().base);
        QVERIFY(cache.redrawn().picture);
        QVERIFY(!cache.redrawn().field);
    }

    void coincidencesAreComparedOncePerPair()
    {
        // A drag compares only the dragged seed's curves again; nothing changed compares nothing.
        Solved s = lesson();
        s.highlighted = 0;
        SceneRenderer renderer;
        const Device device;
        LayerCache cache;
        cached(cache, s, renderer, device, 1);
        const int all = cache.redrawn().comparisons;
        QVERIFY(all > 0);
        s.scene.seeds[0] = {1.2, 0.2};
        solve(s, 0);
        cached(cache, s, renderer, device, 1);
        const int dragged = cache.redrawn().comparisons;
        QVERIFY2(dragged > 0 && dragged < all, qPrintable(QStringLiteral("%1 of %2").arg(dragged).arg(all)));
        s.time = 1.0; // the picture is redrawn, the curves are the same
        cached(cache, s, renderer, device, 1);
        QCOMPARE(cache.redrawn().comparisons, 0);
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestLayerCache)
#include "test_layer_cache.moc"
