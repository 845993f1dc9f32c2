// The 3-D view of phase space (view.3d): the box, the runs projected by Camera3d, depth cues,
// seeds, heads, the title and the legend. The same QPainter calls paint the canvas, the PNG and
// the SVG/PDF exports.

#include "render/axis_ticks.h"
#include "render/integrator_pen.h"
#include "render/scene_renderer.h"

#include <QFont>
#include <QFontMetricsF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// Pixels further than this from the plot are clamped, as in the plane (QPainter and huge numbers).
constexpr double kLimit3d = 1e5;
/// Points per stroked piece of a 3-D curve: each piece takes the depth cue of its middle.
constexpr std::size_t kPiece3d = 24;

Point3 pointOf(const double *x, const std::array<int, 3> &axes)
{
    return {x[std::size_t(axes[0])], x[std::size_t(axes[1])], x[std::size_t(axes[2])]};
}

bool finite3(const Point3 &p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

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

std::array<Point3, 2> SceneRenderer::box3d(const RenderInput &input)
{
    const auto &axes = input.scene->view.view3d->axes;
    constexpr double inf = std::numeric_limits<double>::infinity();
    Point3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    auto take = [&](const Point3 &p) {
        if (!finite3(p))
            return;
        for (std::size_t k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    };
    auto takeRuns = [&](bool okOnly) {
        for (const RenderRun &run : input.runs)
            if (run.trajectory != nullptr && (!okOnly || run.status == RunStatus::Ok)) {
                const std::size_t n = std::size_t(run.trajectory->dimension);
                for (std::size_t i = 0; i < run.trajectory->size(); ++i)
                    take(pointOf(run.trajectory->states.data() + i * n, axes));
            }
    };
    takeRuns(true);
    if (!(lo[0] <= hi[0]))
        takeRuns(false);
    if (!(lo[0] <= hi[0]))
        for (const auto &seed : input.scene->seeds)
            if (seed.size() > std::size_t(std::max({axes[0], axes[1], axes[2]})))
                take(pointOf(seed.data(), axes));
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
    const bool widen = input.runs.size() <= kDenseRuns;
    // A curve up to the animation time (NaN: all of it), in pieces whose pen takes the depth cue of
    // the piece's middle; a point far off the box ends the piece (a run that has left).
    auto paintCurve3d = [&](const Trajectory &trajectory, const QPen &pen) {
        const std::size_t n = std::size_t(trajectory.dimension);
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
            Point3 w = pointOf(trajectory.states.data() + i * n, view.axes);
            bool last = false;
            if (limited && (forward ? trajectory.times[i] > input.time : trajectory.times[i] < input.time)) {
                Vector at;
                if (!stateAt(trajectory, input.time, at))
                    break;
                w = pointOf(at.data(), view.axes);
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
    const double width = curveWidth(input.runs.size());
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
            if (exact != nullptr) {
                QPen pen(QColor(20, 20, 20, 200), 1.1 * s, Qt::DashLine);
                pen.setDashPattern({5, 4});
                paintCurve3d(*exact, pen);
            }
    p.setRenderHint(QPainter::Antialiasing, !m_style.draft || !limited);
    const std::size_t needed = std::size_t(std::max({view.axes[0], view.axes[1], view.axes[2]})) + 1;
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
    p.restore();

    p.setPen(QPen(QColor(40, 40, 40), 1.4 * s));
    paintTitle(p, plot, scene);
    const std::vector<RunCoincidence> none(input.runs.size());
    const QRectF legend = m_style.legend ? paintLegend(p, plot, input, none) : QRectF();
    if (legendBox != nullptr)
        *legendBox = legend;
}

} // namespace fieldlab
