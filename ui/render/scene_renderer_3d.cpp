// The 3-D view of phase space (view.3d): the box, the runs projected by Camera3d, depth cues,
// seeds, heads, the title and the legend. The same QPainter calls paint the canvas, the PNG and
// the SVG/PDF exports.

#include "render/axis_ticks.h"
#include "render/integrator_pen.h"
#include "render/scene_renderer.h"

#include "fieldlab/particles.h"

#include <QFont>
#include <QFontMetricsF>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>

namespace fieldlab {

namespace {

/// Pixels further than this from the plot are clamped, as in the plane (QPainter and huge numbers).
constexpr double kLimit3d = 1e5;
/// Points per stroked piece of a 3-D curve: each piece takes the depth cue of its middle.
constexpr std::size_t kPiece3d = 24;

bool finite3(const Point3 &p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

/// Where the drawn points start in a state: a field's one point at 0; a 3-D particle scene's
/// particle i at 3i (its position x, y, z; the velocities follow all the positions).
std::vector<std::size_t> pointOffsets(const Scene &scene)
{
    const auto *particles = std::get_if<ParticlesDef>(&scene.field);
    if (particles == nullptr || particles->particles.empty())
        return {0};
    std::vector<std::size_t> offsets(particles->particles.size());
    for (std::size_t i = 0; i < offsets.size(); ++i)
        offsets[i] = 3 * i;
    return offsets;
}

/// Whether p lies inside the box grown by half its size on each side: a run past that has left
/// (a diverged Euler run), and its lines across the picture would say nothing more.
bool nearBox(const Camera3d &camera, const Point3 &p)
{
    for (int k = 0; k < 3; ++k) {
        const double w = camera.hi()[std::size_t(k)] - camera.lo()[std::size_t(k)];
        if (!(p[std::size_t(k)] >= camera.lo()[std::size_t(k)] - 0.5 * w &&
              p[std::size_t(k)] <= camera.hi()[std::size_t(k)] + 0.5 * w))
            return false;
    }
    return true;
}

/// The exact (or reference) curve's pen in the 3-D view: dark, dashed, thinner than the runs.
QPen exactPen3d(double s)
{
    QPen pen(QColor(20, 20, 20, 200), 1.1 * s, Qt::DashLine);
    pen.setDashPattern({5, 4});
    return pen;
}

QPointF clamped(QPointF p)
{
    return {std::clamp(p.x(), -kLimit3d, kLimit3d), std::clamp(p.y(), -kLimit3d, kLimit3d)};
}

/// The pen of a piece at depth cue u (0 back, 1 front): fog, the colour mixed with the white
/// background by 0.65 (1 − u), so that nearer is darker; and, when `widen`, nearer is wider
/// (0.6 to 1.4 times). The colour stays opaque and a dense picture's 1 px stays 1 px: QPainter's
/// antialiased 1 px lines are its fast path (1,000 runs: 72 ms, against 1.9 s at 1.5 px).
QPen depthPen(QPen pen, double u, bool widen)
{
    u = std::clamp(u, 0.0, 1.0);
    const QColor c = pen.color();
    const float fog = float(0.65 * (1 - u));
    pen.setColor(QColor::fromRgbF(c.redF() + fog * (1 - c.redF()), c.greenF() + fog * (1 - c.greenF()),
                                  c.blueF() + fog * (1 - c.blueF()), c.alphaF()));
    if (widen)
        pen.setWidthF(pen.widthF() * (0.6 + 0.8 * u));
    return pen;
}

} // namespace

namespace {
std::atomic<long> g_box3dScans{0};
} // namespace

long SceneRenderer::box3dScans() { return g_box3dScans.load(); }

Box3d SceneRenderer::box3d(const RenderInput &input) { return input.box3d ? *input.box3d : scanBox3d(input); }

Box3d SceneRenderer::scanBox3d(const RenderInput &input)
{
    ++g_box3dScans;
    const auto &axes = input.scene->view.view3d->axes;
    const std::vector<std::size_t> offsets = pointOffsets(*input.scene);
    const std::size_t needed = widthNeeded(offsets.back(), axes); // a state narrower is not this scene's
    constexpr double inf = std::numeric_limits<double>::infinity();
    Point3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    auto take = [&](const double *x) {
        for (const std::size_t offset : offsets) {
            const Point3 p = pointOf(x + offset, axes);
            if (!finite3(p))
                continue;
            for (std::size_t k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], p[k]);
                hi[k] = std::max(hi[k], p[k]);
            }
        }
    };
    auto takeRuns = [&](bool okOnly) {
        for (const RenderRun &run : input.runs)
            if (run.trajectory != nullptr && (!okOnly || run.status == RunStatus::Ok)) {
                const std::size_t n = std::size_t(run.trajectory->dimension);
                if (n < needed)
                    continue;
                for (std::size_t i = 0; i < run.trajectory->size(); ++i)
                    take(run.trajectory->states.data() + i * n);
            }
    };
    takeRuns(true);
    if (!(lo[0] <= hi[0]))
        takeRuns(false);
    if (!(lo[0] <= hi[0])) {
        // Nothing solved: the seeds, or a particle scene's particles where they start.
        std::vector<std::vector<double>> starts = input.scene->seeds;
        if (std::holds_alternative<ParticlesDef>(input.scene->field)) {
            try {
                starts = initialStates(*input.scene);
            } catch (const std::exception &) {
                starts.clear(); // a definition that cannot be built: the unit box
            }
        }
        for (const auto &start : starts)
            if (start.size() >= needed)
                take(start.data());
    }
    for (std::size_t k = 0; k < 3; ++k) {
        if (!(lo[k] <= hi[k])) {
            lo[k] = -1;
            hi[k] = 1;
        }
        const double w = hi[k] - lo[k];
        if (w > 0) {
            lo[k] -= 0.04 * w;
            hi[k] += 0.04 * w;
        } else {
            const double grow = lo[k] != 0 ? 1e-6 * std::abs(lo[k]) : 0.5;
            lo[k] -= grow;
            hi[k] += grow;
        }
    }
    return {lo, hi};
}

Camera3d SceneRenderer::camera3d(const RenderInput &input, const QRectF &target) const
{
    const auto box = box3d(input);
    return Camera3d::ofView(*input.scene->view.view3d, box[0], box[1], plotRect(target));
}

void SceneRenderer::paintBox3d(QPainter &p, const Camera3d &camera, const View3dDef &view, const QStringList &names) const
{
    const double s = m_style.scale;
    const Point3 &lo = camera.lo(), &hi = camera.hi();
    auto corner = [&](int bits) {
        return Point3{bits & 1 ? hi[0] : lo[0], bits & 2 ? hi[1] : lo[1], bits & 4 ? hi[2] : lo[2]};
    };
    // The twelve edges, the far ones fainter: the box says which way is front.
    for (int a = 0; a < 8; ++a)
        for (int bit : {1, 2, 4})
            if ((a & bit) == 0) {
                const Point3 pa = corner(a), pb = corner(a | bit);
                const double u = (camera.depth(pa) + camera.depth(pb)) / 2;
                p.setPen(depthPen(QPen(QColor(60, 60, 60), 1.2 * s), u, false));
                p.drawLine(camera.project(pa), camera.project(pb));
            }
    QFont font = p.font();
    font.setPixelSize(int(std::round(m_style.fontPixels * s)));
    p.setFont(font);
    const QFontMetricsF metrics(font);
    const QPointF middle = camera.project(camera.centre());
    // The edge of each axis that carries its ticks: for i and j the nearer of the two bottom edges
    // along it, for k the vertical edge furthest left on the picture.
    for (int axis = 0; axis < 3; ++axis) {
        int best = -1;
        double bestScore = -std::numeric_limits<double>::infinity();
        const int bit = 1 << axis;
        for (int a = 0; a < 8; ++a) {
            if ((a & bit) != 0 || (axis < 2 && (a & 4) != 0))
                continue;
            const Point3 pa = corner(a), pb = corner(a | bit);
            const double score = axis < 2 ? camera.depth(pa) + camera.depth(pb)
                                          : -(camera.project(pa).x() + camera.project(pb).x());
            if (score > bestScore) {
                bestScore = score;
                best = a;
            }
        }
        const Point3 from = corner(best), to = corner(best | bit);
        const QPointF a = camera.project(from), b = camera.project(to);
        // Labels go outward: away from the box's centre on the picture, square to the edge.
        QPointF normal(-(b.y() - a.y()), b.x() - a.x());
        const double length = std::hypot(normal.x(), normal.y());
        if (!(length > 0))
            continue;
        normal /= length;
        const QPointF mid = (a + b) / 2;
        if ((mid - middle).x() * normal.x() + (mid - middle).y() * normal.y() < 0)
            normal = -normal;
        const double lo1 = lo[std::size_t(axis)], hi1 = hi[std::size_t(axis)];
        const int target = std::max(2, int(length / (80 * s)));
        p.setPen(QPen(QColor(40, 40, 40), 1.2 * s));
        double reach = 0;
        for (const Tick &tick : linearTicks(lo1, hi1, target)) {
            Point3 at = from;
            at[std::size_t(axis)] = tick.value;
            const QPointF q = camera.project(at);
            p.drawLine(q, q + normal * 5 * s);
            const QPointF centre = q + normal * (8 * s + 0.5 * std::max(metrics.horizontalAdvance(tick.label), metrics.height()));
            const QRectF box(centre.x() - metrics.horizontalAdvance(tick.label) / 2, centre.y() - metrics.height() / 2,
                             metrics.horizontalAdvance(tick.label), metrics.height());
            p.drawText(box, Qt::AlignCenter, tick.label);
            reach = std::max(reach, metrics.horizontalAdvance(tick.label));
        }
        const QString name = names.value(view.axes[std::size_t(axis)]);
        QFont bold = font;
        bold.setBold(true);
        p.setFont(bold);
        const QFontMetricsF boldMetrics(bold);
        const QPointF at = mid + normal * (14 * s + reach + boldMetrics.height());
        const double w = boldMetrics.horizontalAdvance(name);
        p.drawText(QRectF(at.x() - w / 2, at.y() - boldMetrics.height() / 2, w, boldMetrics.height()), Qt::AlignCenter, name);
        p.setFont(font);
    }
}

void SceneRenderer::paintGround3d(QPainter &p, const Camera3d &camera, const View3dDef &view, const GroundDef &ground) const
{
    // The plane n·x = offset in the box's coordinates (box axis k is position component axes[k]),
    // cut by the box's twelve edges: the polygon of the crossings, in order about their middle.
    Point3 n{};
    for (std::size_t k = 0; k < 3; ++k)
        n[k] = ground.normal[std::size_t(view.axes[k])];
    const Point3 &lo = camera.lo(), &hi = camera.hi();
    auto corner = [&](int bits) {
        return Point3{bits & 1 ? hi[0] : lo[0], bits & 2 ? hi[1] : lo[1], bits & 4 ? hi[2] : lo[2]};
    };
    auto above = [&](const Point3 &q) { return n[0] * q[0] + n[1] * q[1] + n[2] * q[2] - ground.y; };
    std::vector<Point3> cut;
    for (int a = 0; a < 8; ++a)
        for (int bit : {1, 2, 4})
            if ((a & bit) == 0) {
                const Point3 pa = corner(a), pb = corner(a | bit);
                const double fa = above(pa), fb = above(pb);
                if ((fa < 0) == (fb < 0) || fa == fb)
                    continue;
                const double t = fa / (fa - fb);
                cut.push_back({pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2])});
            }
    if (cut.size() < 3)
        return; // the plane misses the box
    // Order by angle on the picture about the crossings' mean (a convex polygon projects convex).
    QPointF mean(0, 0);
    std::vector<QPointF> pixels;
    for (const Point3 &q : cut) {
        pixels.push_back(camera.project(q));
        mean += pixels.back() / double(cut.size());
    }
    std::sort(pixels.begin(), pixels.end(), [&](const QPointF &u, const QPointF &w) {
        return std::atan2(u.y() - mean.y(), u.x() - mean.x()) < std::atan2(w.y() - mean.y(), w.x() - mean.x());
    });
    QPolygonF polygon;
    for (const QPointF &q : pixels)
        if (std::isfinite(q.x()) && std::isfinite(q.y()))
            polygon << clamped(q);
    p.setPen(QPen(QColor(90, 70, 50, 170), 1.5 * m_style.scale));
    p.setBrush(QColor(140, 110, 80, 55)); // translucent: what is under the ground shows through
    p.drawPolygon(polygon);
}

void SceneRenderer::paintParticles3d(QPainter &p, const Camera3d &camera, const RenderInput &input,
                                     const ParticlesDef &particles, const Curve3dPainter &paintCurve) const
{
    const View3dDef &view = *input.scene->view.view3d;
    const double s = m_style.scale;
    const int count = int(particles.particles.size());
    const EffectShape shape = effectShapes(particles);
    for (const EffectDef &effect : particles.effects)
        if (const auto *ground = std::get_if<GroundDef>(&effect))
            paintGround3d(p, camera, view, *ground);
    // The particles at one state: the springs in one pen per fog level (one drawLines each, not a
    // pen a spring), then the particles from the back to the front, nearer larger; pins dark.
    constexpr int kFogLevels = 8;
    auto paintState = [&](const Vector &state, const QColor &color, bool failed) {
        if (state.size() < 3 * count || !state.head(3 * count).allFinite())
            return;
        const auto n = std::size_t(count);
        std::vector<QPointF> pixel(n);
        std::vector<double> depth(n);
        std::vector<char> shown(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Point3 w = pointOf(state.data() + 3 * i, view.axes);
            pixel[i] = camera.project(w);
            depth[i] = std::clamp(camera.depth(w), 0.0, 1.0);
            // A particle far off the box has flown off (a diverged run): it and its springs are left out.
            shown[i] = nearBox(camera, w) && std::isfinite(pixel[i].x()) && std::isfinite(pixel[i].y());
        }
        std::array<QVector<QLineF>, kFogLevels> lines;
        for (const auto &[a, b] : shape.links)
            if (shown[std::size_t(a)] && shown[std::size_t(b)]) {
                const double u = (depth[std::size_t(a)] + depth[std::size_t(b)]) / 2;
                lines[std::size_t(std::clamp(int(u * kFogLevels), 0, kFogLevels - 1))].append(
                    QLineF(clamped(pixel[std::size_t(a)]), clamped(pixel[std::size_t(b)])));
            }
        const QPen spring(color, (count > 100 ? 1.0 : 2.0) * (failed ? 0.5 : 1.0) * s);
        for (int level = 0; level < kFogLevels; ++level)
            if (!lines[std::size_t(level)].isEmpty()) {
                p.setPen(depthPen(spring, (level + 0.5) / kFogLevels, false));
                p.drawLines(lines[std::size_t(level)]);
            }
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < n; ++i)
            if (shown[i])
                order.push_back(i);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
        const double r = (count > 100 ? 2.0 : 5.0) * s;
        for (const std::size_t i : order) {
            const bool fixed = particles.particles[i].fixed;
            const double size = (fixed ? 1.6 : 1.0) * r * (0.75 + 0.5 * depth[i]);
            // A sheet's hundreds of dots without a ring (QPainter's fast path); a few particles ringed in white.
            p.setPen(count > 100 && !fixed ? QPen(Qt::NoPen) : QPen(Qt::white, 1.0 * s));
            p.setBrush(fixed ? QColor(30, 30, 30) : depthPen(QPen(color), depth[i], false).color());
            p.drawEllipse(clamped(pixel[i]), size, size);
        }
    };
    bool drawn = false;
    for (const RenderRun &run : input.runs) {
        if (run.trajectory == nullptr || run.trajectory->size() == 0 || run.trajectory->dimension < 6 * count)
            continue;
        const QColor color = integratorColor(input.scene->integrators, run.integrator);
        const bool failed = run.status != RunStatus::Ok;
        // Trails of a few particles (all of them would hide a cloth), up to the animation time.
        if (count <= kTrailedParticles) {
            const QPen trail = particleTrailPen(color, failed, s);
            for (int i = 0; i < count; ++i)
                if (!particles.particles[std::size_t(i)].fixed)
                    paintCurve(*run.trajectory, trail, 3 * std::size_t(i));
        }
        // The particles at the animation time (the heads), or where the run ended.
        paintState(particlesAt(*run.trajectory, input.time), color, failed);
        drawn = true;
    }
    if (input.scene->show.exact && count <= kTrailedParticles)
        for (const Trajectory *exact : input.exact)
            if (exact != nullptr && exact->dimension >= 6 * count)
                for (int i = 0; i < count; ++i)
                    if (!particles.particles[std::size_t(i)].fixed)
                        paintCurve(*exact, exactPen3d(s), 3 * std::size_t(i));
    // Nothing solved yet (a thumbnail, a lesson's first frame): where the particles start, in grey.
    if (!drawn)
        if (const std::optional<Vector> start = particlesAtStart(*input.scene))
            paintState(*start, QColor(110, 110, 110), false);
}

void SceneRenderer::paint3d(QPainter &p, const QRectF &target, const RenderInput &input, const QStringList &names,
                            QRectF *legendBox) const
{
    const Scene &scene = *input.scene;
    const View3dDef &view = *scene.view.view3d;
    const double s = m_style.scale;
    const QRectF plot = plotRect(target);
    const Camera3d camera = camera3d(input, target);
    QFont font = p.font();
    font.setPixelSize(int(std::round(m_style.fontPixels * s)));
    p.setFont(font);

    p.save();
    p.setClipRect(plot);
    paintBox3d(p, camera, view, names);
    // A draft (the canvas while the camera turns) strokes the curves aliased: 1,000 of them in a
    // frame of a drag; the picture is drawn antialiased again when the drag ends.
    p.setRenderHint(QPainter::Antialiasing, !m_style.draft);
    const bool limited = std::isfinite(input.time);
    // Past kDenseRuns curves are 1 px (curveWidth) and keep it: the depth cue is fog alone.
    const bool widen = !input.denseRuns();
    // A curve up to the animation time (NaN: all of it), in pieces whose pen takes the depth cue of
    // the piece's middle; a point far off the box ends the piece (a run that has left).
    auto paintCurve3d = [&](const Trajectory &trajectory, const QPen &pen, std::size_t offset = 0) {
        const std::size_t n = std::size_t(trajectory.dimension);
        if (n < widthNeeded(offset, view.axes))
            return; // a run of another state (the field changed and its runs have not arrived)
        const bool forward = trajectory.times.size() < 2 || trajectory.times.back() >= trajectory.times.front();
        QPolygonF line;
        double depthSum = 0;
        auto flush = [&] {
            if (line.size() > 1) {
                p.setPen(depthPen(pen, depthSum / double(line.size()), widen));
                p.drawPolyline(line);
            }
            line.clear();
            depthSum = 0;
        };
        for (std::size_t i = 0; i < trajectory.size(); ++i) {
            Point3 w = pointOf(trajectory.states.data() + i * n + offset, view.axes);
            bool last = false;
            if (limited && (forward ? trajectory.times[i] > input.time : trajectory.times[i] < input.time)) {
                Vector at;
                if (!stateAt(trajectory, input.time, at))
                    break;
                w = pointOf(at.data() + offset, view.axes);
                last = true;
            }
            const QPointF q = camera.project(w);
            if (!finite3(w) || !nearBox(camera, w) || !std::isfinite(q.x()) || !std::isfinite(q.y())) {
                flush();
                if (last)
                    break;
                continue;
            }
            line << clamped(q);
            depthSum += camera.depth(w);
            if (std::size_t(line.size()) >= kPiece3d) {
                const QPointF keep = line.back();
                const double keepDepth = camera.depth(w);
                flush();
                line << keep; // the next piece starts where this one ends
                depthSum = keepDepth;
            }
            if (last)
                break;
        }
        flush();
    };
    if (const auto *particles = std::get_if<ParticlesDef>(&scene.field)) {
        paintParticles3d(p, camera, input, *particles, paintCurve3d);
    } else {
        const double width = curveWidth(input.shownRunCount());
        for (const RenderRun &run : input.runs) {
            if (run.trajectory == nullptr || run.trajectory->size() == 0)
                continue;
            QPen pen = integratorPen(scene.integrators, run.integrator, run.status == RunStatus::Ok || !widen ? width : 0.5 * width);
            pen.setCapStyle(Qt::RoundCap);
            pen.setJoinStyle(Qt::RoundJoin);
            paintCurve3d(*run.trajectory, pen);
        }
        if (scene.show.exact)
            for (const Trajectory *exact : input.exact)
                if (exact != nullptr)
                    paintCurve3d(*exact, exactPen3d(s));
        p.setRenderHint(QPainter::Antialiasing, !m_style.draft || !limited);
        const std::size_t needed = widthNeeded(0, view.axes);
        for (std::size_t j = 0; j < scene.seeds.size(); ++j) {
            if (scene.seeds[j].size() < needed)
                continue;
            const QPointF q = camera.project(pointOf(scene.seeds[j].data(), view.axes));
            if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
                continue;
            const double r = (int(j) == input.highlightedSeed ? 6.5 : 4.5) * s;
            p.setPen(QPen(QColor(30, 30, 30), 1.6 * s));
            p.setBrush(Qt::white);
            p.drawEllipse(clamped(q), r, r);
        }
        if (limited)
            for (const RenderRun &run : input.runs) {
                Vector state;
                if (run.trajectory == nullptr || !stateAt(*run.trajectory, input.time, state))
                    continue;
                const Point3 w = pointOf(state.data(), view.axes);
                const QPointF q = camera.project(w);
                if (!finite3(w) || !nearBox(camera, w) || !std::isfinite(q.x()))
                    continue;
                // A draft's heads without their white ring: a 1.5 px stroke is QPainter's slow path.
                if (m_style.draft)
                    p.setPen(Qt::NoPen);
                else
                    p.setPen(QPen(Qt::white, 1.5 * s));
                p.setBrush(integratorColor(scene.integrators, run.integrator));
                const double r = m_style.headRadius * s * (0.75 + 0.5 * std::clamp(camera.depth(w), 0.0, 1.0));
                p.drawEllipse(q, r, r);
            }
    }
    p.restore();

    p.setPen(QPen(QColor(40, 40, 40), 1.4 * s));
    paintTitle(p, plot, scene);
    const std::vector<RunCoincidence> none(input.runs.size());
    const QRectF legend = m_style.legend ? paintLegend(p, plot, input, none) : QRectF();
    if (legendBox != nullptr)
        *legendBox = legend;
}

} // namespace fieldlab
