#include "render/scene_renderer.h"
#include "render/axis_ticks.h"
#include "render/flow_painter.h"
#include "render/curve_coincidence.h"
#include "render/gallery_text.h"
#include "render/integrator_pen.h"
#include "render/label_placement.h"
#include "render/scene_marks.h"
#include "render/paint_threads.h"
#include "render/stroke_list.h"
#include "render/run_status_label.h"

#include "fieldlab/methods.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/streamlines.h"

#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>

namespace fieldlab {

namespace {

/// Pixels further than this from the plot are clamped: QPainter misbehaves on huge coordinates,
/// and a diverged Euler run reaches 1e300.
constexpr double kPixelLimit = 1e5;

QPointF clampPixel(QPointF p)
{
    return {std::clamp(p.x(), -kPixelLimit, kPixelLimit), std::clamp(p.y(), -kPixelLimit, kPixelLimit)};
}

/// The exact solution's pen at scale s: dark, dashed, over the methods' curves; thin, so that the
/// runs under it show. Over dense runs (drawn 1 px wide, SceneRenderer::curveWidth) as thin as they
/// are: at scale 1 and ratio 1 a device pixel, which QPainter dashes as it draws it, a wider line
/// by outlining every dash (two hundred exact circles at 1080p: 0.3 s).
QPen exactPen(double s, bool dense = false)
{
    QPen pen(QColor(20, 20, 20, 200), (dense ? 1.0 : 1.1) * s, Qt::DashLine);
    pen.setDashPattern({5, 4});
    return pen;
}

/// A polyline of the plane (a nullcline branch, a curve of equilibria) in the current pen, its
/// undrawable points skipped, a closed one closed.
void drawPlanePolyline(QPainter &p, const ViewTransform &view, const Polyline &curve)
{
    QPolygonF line;
    for (const auto &w : curve.points)
        if (view.drawable(w[0], w[1]))
            line << clampPixel(view.toPixel(w[0], w[1]));
    if (curve.closed && !line.isEmpty())
        line << line.front();
    p.drawPolyline(line);
}

QString compact(double v) { return QString::number(v, 'g', 3); }

/// How many points of a run to draw: up to the first turn of the curve past its last visit to the
/// plot (and its margin). Past that, a run that has left for good only crosses the plot between
/// points outside it: a diverging Euler run zig-zags across the whole canvas at every step, hiding
/// everything under hundreds of lines that say nothing more than "it left". A point on the straight
/// line between its neighbours (a linearly interpolated frame inside one step) is not a visit.
std::size_t pointsUntilLastVisit(const ViewTransform &view, const Trajectory &trajectory, int xc, int yc, double margin)
{
    const QRectF bounds = view.plot().adjusted(-margin, -margin, margin, margin);
    const std::size_t n = std::size_t(trajectory.dimension), count = trajectory.size();
    auto pixel = [&](std::size_t i, QPointF &out) {
        const double *x = trajectory.states.data() + i * n;
        const double wx = x[std::size_t(xc)], wy = x[std::size_t(yc)];
        if (!view.drawable(wx, wy))
            return false;
        out = view.toPixel(wx, wy);
        return std::isfinite(out.x()) && std::isfinite(out.y());
    };
    // Whether point i is a corner of the polyline, not a point along one of its straight pieces.
    auto turns = [&](std::size_t i) {
        QPointF a, b, c;
        if (i == 0 || i + 1 >= count || !pixel(i - 1, a) || !pixel(i, b) || !pixel(i + 1, c))
            return true;
        const QPointF u = b - a, v = c - b;
        const double cross = u.x() * v.y() - u.y() * v.x(), dot = u.x() * v.x() + u.y() * v.y();
        const double scale = std::hypot(u.x(), u.y()) * std::hypot(v.x(), v.y());
        return !(dot > 0 && std::abs(cross) <= 1e-9 * scale);
    };
    std::size_t end = count; // the corner after the last visit: where drawing stops
    for (std::size_t i = count; i-- > 0;) {
        QPointF at;
        if (!turns(i))
            continue;
        if (pixel(i, at) && bounds.contains(at))
            return end;
        end = i + 1;
    }
    return 0;
}

/// Points per stroked piece of a curve (see traceCurve).
constexpr qsizetype kStrokePiece = 32;

/// The state used to evaluate a plane field at a drawn point: the drawn components set, the others
/// taken from the first seed.
Vector probeState(const RenderInput &input, int n)
{
    Vector x = Vector::Zero(n);
    if (!input.scene->seeds.empty() && int(input.scene->seeds.front().size()) == n)
        x = Eigen::Map<const Vector>(input.scene->seeds.front().data(), n);
    return x;
}

/// Liang–Barsky: clips segment a→b to rect; false when nothing of it is inside.
bool clipSegment(const QRectF &rect, QPointF &a, QPointF &b)
{
    // A diverged run puts points 1e300 pixels away (or past the largest double): b − a would
    // overflow and a + t·(b − a) cancel to nonsense. The arithmetic is done in units of the
    // largest coordinate, and the coordinate of the edge crossed is set to the edge's.
    if (!std::isfinite(a.x()) || !std::isfinite(a.y()) || !std::isfinite(b.x()) || !std::isfinite(b.y()))
        return false;
    const double s = std::max({1.0, std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())});
    const double ax = a.x() / s, ay = a.y() / s, dx = b.x() / s - ax, dy = b.y() / s - ay;
    double t0 = 0, t1 = 1;
    int enter = -1, leave = -1; // the edges (left, right, top, bottom) where the clipped part starts and ends
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax - rect.left() / s, rect.right() / s - ax, ay - rect.top() / s, rect.bottom() / s - ay};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return false;
            continue;
        }
        const double r = q[i] / p[i];
        if (p[i] < 0 && r > t0) {
            t0 = r;
            enter = i;
        } else if (p[i] > 0 && r < t1) {
            t1 = r;
            leave = i;
        }
        if (t0 > t1)
            return false;
    }
    auto clipped = [&](double t, int edge) {
        QPointF point((ax + t * dx) * s, (ay + t * dy) * s);
        if (edge == 0)
            point.setX(rect.left());
        else if (edge == 1)
            point.setX(rect.right());
        else if (edge == 2)
            point.setY(rect.top());
        else
            point.setY(rect.bottom());
        return QPointF(std::clamp(point.x(), rect.left(), rect.right()), std::clamp(point.y(), rect.top(), rect.bottom()));
    };
    const QPointF start = enter < 0 ? a : clipped(t0, enter);
    const QPointF end = leave < 0 ? b : clipped(t1, leave);
    a = start;
    b = end;
    return true;
}

} // namespace

QColor magnitudeColor(double u)
{
    // Samples of viridis, from slow (pale) to fast (dark): arrows read on a white background.
    static const QColor ramp[] = {QColor(158, 202, 225), QColor(94, 201, 98), QColor(33, 145, 140),
                                  QColor(59, 82, 139), QColor(68, 1, 84)};
    u = std::clamp(std::isfinite(u) ? u : 0.0, 0.0, 1.0) * 4.0;
    const int i = std::min(3, int(u));
    const double f = u - i;
    const QColor &a = ramp[i], &b = ramp[i + 1];
    return QColor::fromRgbF(float(a.redF() + f * (b.redF() - a.redF())), float(a.greenF() + f * (b.greenF() - a.greenF())),
                            float(a.blueF() + f * (b.blueF() - a.blueF())));
}

SceneRenderer::SceneRenderer(const RenderStyle &style) : m_style(style) {}

QMarginsF SceneRenderer::plotMargins() const
{
    const double font = m_style.fontPixels * m_style.scale;
    return QMarginsF(font * 6.4, m_style.title ? font * 2.4 : font * 0.8, font * 1.2, font * 3.0);
}

QRectF SceneRenderer::plotRect(const QRectF &target) const { return target.marginsRemoved(plotMargins()); }

ViewTransform SceneRenderer::transform(const Scene &scene, const QRectF &target) const
{
    return ViewTransform::ofScene(scene, plotRect(target));
}

QString SceneRenderer::integratorLabel(const IntegratorDef &integrator)
{
    const SolverDef &s = integrator.solver;
    QString label = QString::fromStdString(s.method);
    if (isAdaptive(s)) {
        const Tolerance &t = s.tolerance;
        label += t.mode == ToleranceMode::Absolute ? QStringLiteral("  tol %1").arg(compact(t.tol))
                 : t.atol == t.rtol                ? QStringLiteral("  tol %1").arg(compact(t.rtol))
                                                   : QStringLiteral("  rtol %1, atol %2").arg(compact(t.rtol), compact(t.atol));
    } else {
        label += QStringLiteral("  h = %1").arg(compact(s.h));
    }
    if (findMethod(s.method) != nullptr && findMethod(s.method)->solvesByNewton() && s.newton.mode == NewtonMode::Linearized)
        label += QStringLiteral(" (%1)").arg(QCoreApplication::translate("SceneRenderer", "linearized", "Newton iteration"));
    return label;
}

QPointF SceneRenderer::worldPoint(const Trajectory &trajectory, std::size_t i, const ViewDef &view)
{
    const std::size_t n = std::size_t(trajectory.dimension);
    const double *x = trajectory.states.data() + i * n;
    return {x[std::size_t(view.axes[0])], x[std::size_t(view.axes[1])]};
}

bool SceneRenderer::stateAt(const Trajectory &trajectory, double t, Vector &out)
{
    const auto &times = trajectory.times;
    if (times.empty())
        return false;
    const bool forward = times.back() >= times.front();
    const double lo = forward ? times.front() : times.back(), hi = forward ? times.back() : times.front();
    if (!(t >= lo && t <= hi))
        return false;
    const auto it = forward ? std::lower_bound(times.begin(), times.end(), t)
                            : std::lower_bound(times.begin(), times.end(), t, std::greater<double>());
    const std::size_t j = std::size_t(it - times.begin());
    const int n = trajectory.dimension;
    if (j == 0) {
        out = trajectory.state(0);
        return true;
    }
    const double t0 = times[j - 1], t1 = times[j];
    const double u = t1 == t0 ? 1.0 : (t - t0) / (t1 - t0);
    out = (1 - u) * Eigen::Map<const Vector>(trajectory.states.data() + (j - 1) * std::size_t(n), n) +
          u * Eigen::Map<const Vector>(trajectory.states.data() + j * std::size_t(n), n);
    return true;
}

void SceneRenderer::paintCurve(QPainter &p, const ViewTransform &view, const Trajectory &trajectory, double until,
                               const QPen &pen, int xc, int yc, std::size_t vertices) const
{
    StrokeList strokes;
    traceCurve(strokes, view, trajectory, until, pen, xc, yc, vertices);
    strokes.paint(p, view.plot());
}

void SceneRenderer::traceCurve(StrokeList &out, const ViewTransform &view, const Trajectory &trajectory, double until,
                               const QPen &pen, int xc, int yc, std::size_t vertices)
{
    out.setPen(pen);
    const std::size_t n = std::size_t(trajectory.dimension);
    const bool limited = std::isfinite(until);
    const bool forward = trajectory.times.size() < 2 || trajectory.times.back() >= trajectory.times.front();
    // Segments are clipped to a margin around the plot before stroking: a diverged run's
    // zig-zag between ±1e100 would otherwise make the stroker fill a huge self-crossing outline.
    const QRectF bounds = view.plot().adjusted(-20, -20, 20, 20);
    const double left = bounds.left(), right = bounds.right(), top = bounds.top(), bottom = bounds.bottom();
    auto inside = [&](const QPointF &q) { return q.x() > left && q.x() < right && q.y() > top && q.y() < bottom; };
    std::vector<QPointF> line; // the current unbroken part, in pixels
    line.reserve(std::min(trajectory.size(), vertices) + 1);
    // A wide antialiased pen strokes a polyline as one outline whose fill cost grows faster than
    // its length (1000 runs of 316 points: 2.7 s at 2 px against 0.14 s at 1 px). Pieces of
    // kStrokePiece points, sharing their end points, cost little more than thin lines; round caps
    // make the seams invisible.
    auto flush = [&] {
        const qsizetype n = qsizetype(line.size());
        for (qsizetype start = 0; start + 1 < n; start += kStrokePiece - 1)
            out.drawPolyline(line.data() + start, std::min<qsizetype>(kStrokePiece, n - start));
        line.clear();
    };
    bool havePrevious = false;
    QPointF previous;
    for (std::size_t i = 0; i < std::min(trajectory.size(), vertices); ++i) {
        const double t = trajectory.times[i];
        const double *x = trajectory.states.data() + i * n;
        double wx = x[std::size_t(xc)], wy = x[std::size_t(yc)];
        bool last = false;
        if (limited && (forward ? t > until : t < until)) {
            // End the curve exactly at the animation time.
            Vector at;
            if (!stateAt(trajectory, until, at))
                break;
            wx = at[xc];
            wy = at[yc];
            last = true;
        }
        if (!view.drawable(wx, wy)) {
            flush();
            havePrevious = false;
            if (last)
                break;
            continue;
        }
        const QPointF current = view.toPixel(wx, wy);
        if (havePrevious) {
            QPointF a = previous, b = current;
            if ((inside(previous) && inside(current)) || clipSegment(bounds, a, b)) { // inside: what clipSegment keeps
                if (line.empty() || line.back().x() != a.x() || line.back().y() != a.y()) { // entered again elsewhere
                    flush();
                    line.push_back(a);
                }
                line.push_back(b);
            } else {
                flush();
            }
        }
        previous = current;
        havePrevious = true;
        if (last)
            break;
    }
    flush();
}

void SceneRenderer::paintArrows(QPainter &p, const ViewTransform &view, const RenderInput &input) const
{
    const System &field = *input.field;
    const int n = field.dimension();
    const ViewDef &v = view.view();
    if (v.logScale[0] || v.logScale[1])
        return; // arrows in a log plane mislead more than they show
    const double cell = 34.0 * m_style.scale;
    const int nx = std::max(4, int(view.plot().width() / cell)), ny = std::max(4, int(view.plot().height() / cell));
    Vector x = probeState(input, n), d(n);
    const double t = std::isfinite(input.time) ? input.time : input.scene->time.t0;
    struct Arrow {
        QPointF at;
        double dx, dy, magnitude;
    };
    std::vector<Arrow> arrows;
    double largest = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const QPointF pixel(view.plot().left() + (i + 0.5) * view.plot().width() / nx,
                                view.plot().top() + (j + 0.5) * view.plot().height() / ny);
            const QPointF w = view.toWorld(pixel);
            x[v.axes[0]] = w.x();
            x[v.axes[1]] = w.y();
            field.evaluate(t, x, d);
            // Direction in pixels: world components scaled by the axes' pixels per unit.
            const double px = d[v.axes[0]] / view.worldPerPixelX(), py = -d[v.axes[1]] / view.worldPerPixelY();
            const double m = std::hypot(px, py);
            if (!std::isfinite(m))
                continue;
            arrows.push_back({pixel, px, py, m});
            largest = std::max(largest, m);
        }
    if (!(largest > 0))
        return;
    const double cellPixels = std::min(view.plot().width() / nx, view.plot().height() / ny);
    for (const Arrow &a : arrows) {
        if (!(a.magnitude > 0))
            continue;
        const double u = a.magnitude / largest;
        const double length = cellPixels * 0.8 * (0.35 + 0.65 * std::sqrt(u));
        const QPointF dir(a.dx / a.magnitude, a.dy / a.magnitude);
        const QPointF tail = a.at - dir * (length / 2), tip = a.at + dir * (length / 2);
        const QColor color = magnitudeColor(std::sqrt(u));
        p.setPen(QPen(color, 1.3 * m_style.scale, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(tail, tip);
        const QPointF normal(-dir.y(), dir.x());
        const double head = std::min(6.0 * m_style.scale, length * 0.4);
        QPolygonF headShape;
        headShape << tip << tip - dir * head + normal * head * 0.45 << tip - dir * head - normal * head * 0.45;
        p.setBrush(color);
        p.setPen(Qt::NoPen);
        p.drawPolygon(headShape);
    }
}

void SceneRenderer::paintStreamlines(QPainter &p, const ViewTransform &view, const RenderInput &input) const
{
    const ViewDef &v = view.view();
    if (v.logScale[0] || v.logScale[1])
        return;
    // Traced in pixels (fixed steps of 2 px, at most 60 each way from a 14 × 14 grid): a
    // streamline shows direction only.
    StreamlineDef def;
    def.axes = v.axes;
    def.unit = {view.worldPerPixelX(), view.worldPerPixelY()};
    def.step = 2.0 * m_style.scale;
    def.maxSteps = 60;
    def.t = std::isfinite(input.time) ? input.time : input.scene->time.t0;
    const QPointF corner0 = view.toWorld(view.plot().topLeft()), corner1 = view.toWorld(view.plot().bottomRight());
    def.xRange = {corner0.x(), corner1.x()};
    def.yRange = {corner0.y(), corner1.y()};
    Vector start = probeState(input, input.field->dimension());
    const int grid = 14;
    StreamlineTracer tracer(*input.field, def);
    p.setPen(QPen(QColor(120, 150, 190, 150), 1.0 * m_style.scale));
    for (int j = 0; j < grid; ++j)
        for (int i = 0; i < grid; ++i)
            for (double direction : {1.0, -1.0}) {
                const QPointF w = view.toWorld(QPointF(view.plot().left() + (i + 0.5) * view.plot().width() / grid,
                                                       view.plot().top() + (j + 0.5) * view.plot().height() / grid));
                start[v.axes[0]] = w.x();
                start[v.axes[1]] = w.y();
                QPolygonF line;
                for (const auto &[x, y] : tracer.trace(start, direction))
                    line << view.toPixel(x, y);
                if (line.size() > 1)
                    p.drawPolyline(line);
            }
}

void SceneRenderer::paintAxes(QPainter &p, const ViewTransform &view, const Scene &scene, const QStringList &names) const
{
    const double s = m_style.scale;
    const QRectF plot = view.plot();
    QFont font = p.font();
    font.setPixelSize(int(std::round(m_style.fontPixels * s)));
    p.setFont(font);
    const QFontMetricsF metrics(font);
    const QColor ink(40, 40, 40), grid(0, 0, 0, 22);
    const ViewDef &v = view.view(); // the ranges drawn, grown at equal scales
    const auto xTicks = v.logScale[0] ? logTicks(v.x[0], v.x[1]) : linearTicks(v.x[0], v.x[1], int(plot.width() / (90 * s)));
    const auto yTicks = v.logScale[1] ? logTicks(v.y[0], v.y[1]) : linearTicks(v.y[0], v.y[1], int(plot.height() / (60 * s)));
    // Each axis's grid lines (long and translucent: painted in bands, StrokeList), then its ticks
    // and labels, which no grid line of the same axis crosses.
    auto gridLines = [&](bool vertical, const std::vector<Tick> &ticks) {
        StrokeList lines;
        lines.setPen(QPen(grid, 1.0 * s));
        for (const Tick &tick : ticks) {
            if (vertical) {
                const double px = view.toPixel(tick.value, v.logScale[1] ? v.y[0] : 0.0).x();
                lines.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
            } else {
                const double py = view.toPixel(v.logScale[0] ? v.x[0] : 0.0, tick.value).y();
                lines.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
            }
        }
        lines.paint(p, QRectF());
    };
    gridLines(true, xTicks);
    for (const Tick &tick : xTicks) {
        const double px = view.toPixel(tick.value, v.logScale[1] ? v.y[0] : 0.0).x();
        p.setPen(QPen(ink, 1.2 * s));
        p.drawLine(QPointF(px, plot.bottom()), QPointF(px, plot.bottom() + 5 * s));
        const double w = metrics.horizontalAdvance(tick.label);
        p.drawText(QPointF(px - w / 2, plot.bottom() + 6 * s + metrics.ascent()), tick.label);
    }
    gridLines(false, yTicks);
    for (const Tick &tick : yTicks) {
        const double py = view.toPixel(v.logScale[0] ? v.x[0] : 0.0, tick.value).y();
        p.setPen(QPen(ink, 1.2 * s));
        p.drawLine(QPointF(plot.left() - 5 * s, py), QPointF(plot.left(), py));
        const double w = metrics.horizontalAdvance(tick.label);
        p.drawText(QPointF(plot.left() - 8 * s - w, py + metrics.ascent() / 2 - 1), tick.label);
    }
    p.setPen(QPen(ink, 1.4 * s));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    // Axis names: the drawn state components.
    const QString xName = names.value(v.axes[0]), yName = names.value(v.axes[1]);
    p.drawText(QPointF(plot.center().x() - metrics.horizontalAdvance(xName) / 2, plot.bottom() + 6 * s + 2.1 * metrics.height()),
               xName);
    p.save();
    p.translate(plot.left() - m_style.fontPixels * s * 6.4 + metrics.ascent() + 2 * s,
                plot.center().y() + metrics.horizontalAdvance(yName) / 2);
    p.rotate(-90);
    p.drawText(QPointF(0, 0), yName);
    p.restore();
    paintTitle(p, plot, scene);
}

void SceneRenderer::paintTitle(QPainter &p, const QRectF &plot, const Scene &scene) const
{
    if (!m_style.title)
        return;
    const double s = m_style.scale;
    const QFont font = p.font();
    const QFontMetricsF metrics(font);
    QFont titleFont = font;
    titleFont.setPixelSize(int(std::round(m_style.fontPixels * 1.25 * s)));
    titleFont.setBold(true);
    p.setFont(titleFont);
    // A long title (a translated one) is cut with an ellipsis at the picture's right margin.
    const double room = plot.width() + m_style.fontPixels * s * 1.2;
    p.drawText(QPointF(plot.left(), plot.top() - 0.7 * metrics.height()),
               QFontMetricsF(titleFont).elidedText(galleryText(scene.title), Qt::ElideRight, room));
    p.setFont(font);
}

QPen SceneRenderer::particleTrailPen(QColor color, bool failed, double scale)
{
    color.setAlphaF(0.55f);
    return QPen(color, (failed ? 0.6 : 1.2) * scale);
}

Vector SceneRenderer::particlesAt(const Trajectory &trajectory, double time)
{
    Vector state;
    if (!stateAt(trajectory, std::isfinite(time) ? time : trajectory.times.back(), state))
        state = trajectory.state(trajectory.size() - 1);
    return state;
}

std::optional<Vector> SceneRenderer::particlesAtStart(const Scene &scene)
{
    try {
        const std::vector<double> start = initialStates(scene).front();
        return Eigen::Map<const Vector>(start.data(), Eigen::Index(start.size()));
    } catch (const std::exception &) {
        return std::nullopt; // a definition that cannot be built: its error is reported where it is edited
    }
}

void SceneRenderer::paintParticles(QPainter &p, const ViewTransform &view, const RenderInput &input,
                                   const std::vector<RunCoincidence> &coincident) const
{
    const auto *particles = std::get_if<ParticlesDef>(&input.scene->field);
    const double s = m_style.scale;
    const int count = int(particles->particles.size());
    const int d = particles->dimension; // a 3-D scene is drawn as its x–y projection
    const int m = d * count;
    // What the effects draw (springs' lines, grounds' floors), from their registrations.
    const EffectShape shape = effectShapes(*particles);
    // The particles at one state, with the links between them, in one colour.
    // A particle a plot's size or more outside it has flown off (a diverged run): it and its links
    // are left out, rather than drawn as lines across the whole canvas toward ±1e5.
    const QRectF reach = view.plot().adjusted(-view.plot().width(), -view.plot().height(), view.plot().width(),
                                              view.plot().height());
    auto paintState = [&](const Vector &state, const QColor &color, bool failed) {
        if (state.size() != 2 * m || !state.head(m).allFinite())
            return;
        auto at = [&](int i) { return clampPixel(view.toPixel(state[d * i], state[d * i + 1])); };
        auto near = [&](int i) { return reach.contains(at(i)); };
        p.setPen(QPen(color, (count > 100 ? 1.0 : 2.0) * (failed ? 0.5 : 1.0) * s));
        for (const auto &[a, b] : shape.links)
            if (near(a) && near(b))
                p.drawLine(at(a), at(b));
        const double r = (count > 100 ? 2.0 : 5.0) * s;
        for (int i = 0; i < count; ++i) {
            if (!near(i))
                continue;
            const bool fixed = particles->particles[std::size_t(i)].fixed;
            p.setPen(QPen(Qt::white, 1.0 * s));
            p.setBrush(fixed ? QColor(30, 30, 30) : color);
            p.drawEllipse(at(i), fixed ? r * 1.3 : r, fixed ? r * 1.3 : r);
        }
    };
    bool drawn = false;
    for (std::size_t k = 0; k < input.runs.size(); ++k) {
        const RenderRun &run = input.runs[k];
        if (run.trajectory == nullptr || run.trajectory->size() == 0)
            continue;
        const QColor color = integratorColor(input.scene->integrators, run.integrator);
        const bool failed = run.status != RunStatus::Ok;
        // Paths of a few particles (all of them would hide the picture on a cloth).
        if (count <= kTrailedParticles) {
            // A failed run's paths thin and cut where they leave for good, as a plane run's.
            QPen path = particleTrailPen(color, failed, s);
            if (coincident[k].under >= 0)
                dashOverCoincident(path); // on another run's path: that one shows through the gaps
            for (int i = 0; i < count; ++i)
                if (!particles->particles[std::size_t(i)].fixed)
                    paintCurve(p, view, *run.trajectory, input.time, path, d * i, d * i + 1,
                               pointsUntilLastVisit(view, *run.trajectory, d * i, d * i + 1, 20));
        }
        paintState(particlesAt(*run.trajectory, input.time), color, failed);
        drawn = true;
    }
    // The closed form where one is known (a bouncing ball), dashed over the runs' paths as on a plane.
    if (input.scene->show.exact && count <= kTrailedParticles)
        for (const Trajectory *exact : input.exact)
            if (exact != nullptr)
                for (int i = 0; i < count; ++i)
                    if (!particles->particles[std::size_t(i)].fixed)
                        paintCurve(p, view, *exact, input.time, exactPen(s), d * i, d * i + 1);
    // Nothing solved yet (a gallery thumbnail, the first frame of a lesson): the particles where
    // they start, in grey, so that a chain, a cloth or a ball is never a blank picture.
    if (!drawn)
        if (const std::optional<Vector> start = particlesAtStart(*input.scene))
            paintState(*start, QColor(110, 110, 110), false);
    for (const double floor : shape.floors) {
        const double y = view.toPixel(0, floor).y();
        p.setPen(QPen(QColor(90, 70, 50), 2.5 * s));
        p.drawLine(QPointF(view.plot().left(), y), QPointF(view.plot().right(), y));
    }
}

QRectF SceneRenderer::paintLegend(QPainter &p, const QRectF &plot, const RenderInput &input,
                                  const std::vector<RunCoincidence> &coincident) const
{
    const Scene &scene = *input.scene;
    const double s = m_style.scale;
    QFont font = p.font();
    font.setPixelSize(int(std::round(m_style.fontPixels * s)));
    p.setFont(font);
    const QFontMetricsF metrics(font);
    struct Entry {
        QString label;
        QColor color;
        Qt::PenStyle style;
        QVector<qreal> dashes = {};
        int marker = -1; ///< an EquilibriumKind: a marker instead of a line
    };
    std::vector<Entry> entries;
    for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
        const IntegratorDef &integrator = scene.integrators[i];
        if (!integrator.enabled)
            continue;
        QString label = integratorLabel(integrator);
        for (const RenderRun &run : input.runs)
            if (run.integrator == i && run.status != RunStatus::Ok) {
                label += QStringLiteral("  (%1)").arg(runStatusLabel(run.status));
                break;
            }
        QPen pen = integratorPen(scene.integrators, i, 1.0); // the curve's colour and dashes
        const CoincidenceNote note = coincidenceNote(input, coincident, i);
        if (note.dashed)
            dashOverCoincident(pen);
        if (!note.text.isEmpty())
            label += QStringLiteral("  ") + note.text;
        entries.push_back({label, pen.color(), pen.style(), pen.dashPattern()});
    }
    const bool particleScene = std::holds_alternative<ParticlesDef>(scene.field);
    bool anyExact = false;
    for (const Trajectory *e : input.exact)
        anyExact |= e != nullptr;
    if (anyExact && scene.show.exact)
        entries.push_back({input.exactIsClosedForm() ? QCoreApplication::translate("SceneRenderer", "exact")
                                                     : QCoreApplication::translate("SceneRenderer", "reference"),
                           QColor(20, 20, 20), Qt::DashLine});
    if (input.phase != nullptr && !particleScene) {
        const PhasePortrait &phase = *input.phase;
        std::vector<std::string> names;
        if (input.field != nullptr)
            names = input.field->variableNames();
        if (scene.show.nullclines && phase.nullclines)
            for (int k = 0; k < 2; ++k) {
                const std::size_t c = std::size_t(scene.view.axes[std::size_t(k)]);
                const QString name = c < names.size() ? QString::fromStdString(names[c]) : QStringLiteral("x%1").arg(c);
                entries.push_back({QStringLiteral("%1′ = 0").arg(name), nullclineColor(k), Qt::CustomDashLine,
                                   k == 0 ? QVector<qreal>{5, 3} : QVector<qreal>{2, 2}});
            }
        if (scene.show.manifolds && !phase.manifolds.empty()) {
            entries.push_back({QCoreApplication::translate("SceneRenderer", "unstable manifold"), manifoldColor(true), Qt::SolidLine});
            entries.push_back({QCoreApplication::translate("SceneRenderer", "stable manifold"), manifoldColor(false), Qt::SolidLine});
        }
        if (scene.show.equilibria) {
            if (!phase.equilibriumCurves.empty())
                entries.push_back({QCoreApplication::translate("SceneRenderer", "curve of equilibria"), equilibriumCurveColor(),
                                   Qt::SolidLine});
            // One entry per kind present, in the enum's order.
            for (int kind = 0; kind < kEquilibriumKindCount; ++kind)
                if (std::any_of(phase.equilibria.begin(), phase.equilibria.end(),
                                [kind](const Equilibrium &e) { return int(e.kind) == kind; }))
                    entries.push_back({QString::fromLatin1(equilibriumKindName(EquilibriumKind(kind))), QColor(25, 25, 25),
                                       Qt::SolidLine, {}, kind});
        }
    }
    if (entries.empty())
        return {};
    double width = 0;
    for (const Entry &e : entries)
        width = std::max(width, metrics.horizontalAdvance(e.label));
    const double swatch = 26 * s, pad = 8 * s, rowHeight = metrics.height() * 1.25;
    const QRectF box(plot.right() - width - swatch - 4 * pad, plot.top() + pad, width + swatch + 3 * pad,
                     rowHeight * double(entries.size()) + pad);
    p.setPen(QPen(QColor(0, 0, 0, 60), 1.0 * s));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 4 * s, 4 * s);
    double y = box.top() + pad / 2 + rowHeight / 2;
    for (const Entry &e : entries) {
        if (e.marker >= 0) {
            paintEquilibriumMarker(p, QPointF(box.left() + pad + swatch / 2, y), EquilibriumKind(e.marker), 5.0 * s);
        } else {
            QPen pen(e.color, 3.0 * s, e.style, e.dashes.isEmpty() ? Qt::RoundCap : Qt::FlatCap);
            if (!e.dashes.isEmpty())
                pen.setDashPattern(e.dashes);
            p.setPen(pen);
            p.drawLine(QPointF(box.left() + pad, y), QPointF(box.left() + pad + swatch, y));
        }
        p.setPen(QColor(30, 30, 30));
        p.drawText(QPointF(box.left() + 2 * pad + swatch, y + metrics.ascent() / 2 - 1), e.label);
        y += rowHeight;
    }
    return box;
}

QColor SceneRenderer::nullclineColor(int k) { return k == 0 ? QColor(0x88, 0x22, 0x55) : QColor(0x99, 0x99, 0x33); }

QColor SceneRenderer::manifoldColor(bool unstable) { return unstable ? QColor(60, 60, 60) : QColor(150, 150, 150); }

QString SceneRenderer::periodLabel(double period) { return QStringLiteral("T = %1").arg(period, 0, 'g', 4); }

QColor SceneRenderer::equilibriumCurveColor() { return QColor(25, 25, 25); }

void SceneRenderer::paintEquilibriumMarker(QPainter &p, const QPointF &c, EquilibriumKind kind, double r)
{
    const QColor ink(25, 25, 25);
    // Filled: attracting; open: not (the node's, focus's and weak focus's stable twins).
    p.setPen(QPen(ink, std::max(1.0, r / 3.5), Qt::SolidLine, Qt::RoundCap, Qt::MiterJoin));
    p.setBrush(isStableKind(kind) ? QBrush(ink) : QBrush(Qt::white));
    const QPolygonF triangle({c + QPointF(0, -1.1 * r), c + QPointF(r, 0.8 * r), c + QPointF(-r, 0.8 * r)});
    switch (kind) {
    case EquilibriumKind::Saddle:
        p.setPen(QPen(ink, std::max(1.5, r / 2.5), Qt::SolidLine, Qt::RoundCap));
        p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
        p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
        break;
    case EquilibriumKind::StableNode:
    case EquilibriumKind::UnstableNode:
        p.drawEllipse(c, r, r);
        break;
    case EquilibriumKind::StableStarNode:
    case EquilibriumKind::UnstableStarNode:
        // A node with rays: every direction is an eigen-direction.
        p.drawEllipse(c, 0.8 * r, 0.8 * r);
        for (int k = 0; k < 8; ++k) {
            const double a = k * std::numbers::pi / 4;
            const QPointF d(std::cos(a), std::sin(a));
            p.drawLine(c + 0.8 * r * d, c + 1.4 * r * d);
        }
        break;
    case EquilibriumKind::StableDegenerateNode:
    case EquilibriumKind::UnstableDegenerateNode:
        // A node with one bar: a single eigen-direction.
        p.drawEllipse(c, r, r);
        p.drawLine(c + QPointF(-1.5 * r, 0), c + QPointF(1.5 * r, 0));
        break;
    case EquilibriumKind::StableFocus:
    case EquilibriumKind::UnstableFocus:
        p.drawRect(QRectF(c.x() - 0.9 * r, c.y() - 0.9 * r, 1.8 * r, 1.8 * r));
        break;
    case EquilibriumKind::StableWeakFocus:
    case EquilibriumKind::UnstableWeakFocus:
        // A focus drawn as a diamond: it spirals, but only through its nonlinear terms.
        p.drawPolygon(QPolygonF({c + QPointF(0, -1.2 * r), c + QPointF(1.2 * r, 0), c + QPointF(0, 1.2 * r), c + QPointF(-1.2 * r, 0)}));
        break;
    case EquilibriumKind::Centre:
        p.drawEllipse(c, r, r);
        p.setBrush(ink);
        p.drawEllipse(c, 0.3 * r, 0.3 * r);
        break;
    case EquilibriumKind::LinearCentre: {
        // The centre's ring dashed: a centre of the linearisation only, undecided.
        QPen pen = p.pen();
        pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        p.drawEllipse(c, r, r);
        p.setBrush(ink);
        p.drawEllipse(c, 0.3 * r, 0.3 * r);
        break;
    }
    case EquilibriumKind::SaddleNode:
        // Half node, half saddle: a circle, one half filled.
        p.drawEllipse(c, r, r);
        p.setBrush(ink);
        p.drawPie(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r), 90 * 16, 180 * 16);
        break;
    case EquilibriumKind::NonIsolated:
        p.setBrush(ink);
        p.drawEllipse(c, 0.5 * r, 0.5 * r);
        break;
    case EquilibriumKind::DegenerateHigherOrder:
    case EquilibriumKind::NonHyperbolic:
        p.drawPolygon(triangle);
        break;
    case EquilibriumKind::DegenerateDoubleZero:
        p.drawPolygon(triangle);
        p.drawLine(c + QPointF(-r, 0.2 * r), c + QPointF(r, 0.2 * r));
        break;
    }
}

void SceneRenderer::paintPhaseCurves(QPainter &p, const ViewTransform &view, const RenderInput &input) const
{
    const Scene &scene = *input.scene;
    const double s = m_style.scale;
    if (scene.show.manifolds)
        for (const SaddleManifolds &m : input.phase->manifolds)
            for (int unstable = 0; unstable < 2; ++unstable)
                for (const Trajectory &branch : unstable ? m.unstable : m.stable) {
                    const QPen pen(manifoldColor(unstable != 0), 1.3 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
                    paintCurve(p, view, branch, std::nan(""), pen, scene.view.axes[0], scene.view.axes[1]);
                }
    if (scene.show.nullclines && input.phase->nullclines)
        for (int k = 0; k < 2; ++k) {
            QPen pen(nullclineColor(k), 2.2 * s, Qt::CustomDashLine, Qt::FlatCap, Qt::RoundJoin);
            // f_i = 0 long dashes, f_j = 0 short ones: the two read apart even in grey.
            pen.setDashPattern(k == 0 ? QVector<qreal>{5, 3} : QVector<qreal>{2, 2});
            p.setPen(pen);
            p.setBrush(Qt::NoBrush);
            for (const Polyline &branch : (*input.phase->nullclines)[std::size_t(k)].branches)
                drawPlanePolyline(p, view, branch);
        }
}

void SceneRenderer::paintPhaseMarkers(QPainter &p, const ViewTransform &view, const RenderInput &input) const
{
    const Scene &scene = *input.scene;
    const double s = m_style.scale;
    const int xc = scene.view.axes[0], yc = scene.view.axes[1];
    if (scene.show.equilibria && !input.phase->equilibriumCurves.empty()) {
        // Curves of equilibria: a thick line, wider than any trajectory, under the markers.
        p.setPen(QPen(equilibriumCurveColor(), 5.0 * s, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        for (const Polyline &curve : input.phase->equilibriumCurves)
            drawPlanePolyline(p, view, curve);
    }
    if (scene.show.equilibria)
        for (const Equilibrium &e : input.phase->equilibria)
            if (e.x.size() > std::max(xc, yc) && view.drawable(e.x[xc], e.x[yc]))
                paintEquilibriumMarker(p, view.toPixel(e.x[xc], e.x[yc]), e.kind, 6.0 * s);
}

void SceneRenderer::paintPlotLabels(QPainter &p, const ViewTransform &view, const RenderInput &input,
                                    const QRectF &legend) const
{
    const Scene &scene = *input.scene;
    const double s = m_style.scale;
    const int xc = scene.view.axes[0], yc = scene.view.axes[1];
    // Periods are the phase plane's; a particle scene has none.
    const bool periods = scene.show.periods && input.phase != nullptr && !std::holds_alternative<ParticlesDef>(scene.field);
    if (scene.marks.empty() && !periods)
        return;
    // One placer for every label on the plot: off the legend, the seeds, the equilibria's markers
    // and the marks' discs, and off one another (at the pendulum's saddle two seeds' labels fell on
    // each other).
    LabelPlacer placer(view.plot());
    placer.avoid(legend);
    // The pixel of a state's drawn components, if it has them and they can be drawn.
    auto drawnAt = [&](const auto &x, QPointF &at) {
        using Index = decltype(x.size());
        if (int(x.size()) <= std::max(xc, yc) || !view.drawable(x[Index(xc)], x[Index(yc)]))
            return false;
        at = view.toPixel(x[Index(xc)], x[Index(yc)]);
        return true;
    };
    auto avoidDisc = [&](const QPointF &c, double r) { placer.avoid(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r)); };
    QPointF at;
    for (const auto &seed : scene.seeds)
        if (drawnAt(seed, at))
            avoidDisc(at, 5.5 * s);
    if (scene.show.equilibria && input.phase != nullptr)
        for (const Equilibrium &e : input.phase->equilibria)
            if (drawnAt(e.x, at))
                avoidDisc(at, 8.0 * s);
    for (const DrawnMark &m : drawnMarks(view, scene.marks))
        avoidDisc(m.centre, markRadius(s));
    // The lesson's landmarks first: they name the picture.
    paintMarkLabels(p, view, scene.marks, s, m_style.fontPixels, placer);
    if (!periods)
        return;
    QFont font = p.font();
    font.setPixelSize(int(std::round(m_style.fontPixels * s)));
    p.setFont(font);
    const QFontMetricsF metrics(font);
    for (std::size_t j = 0; j < input.phase->periods.size() && j < scene.seeds.size(); ++j) {
        const double period = input.phase->periods[j];
        if (!std::isfinite(period) || !drawnAt(scene.seeds[j], at))
            continue;
        const QString text = periodLabel(period);
        // On a pale box, so that it reads over curves and arrows; a label with no free place is
        // left out rather than drawn over another.
        const QSizeF size(metrics.horizontalAdvance(text) + 8 * s, metrics.height() + 2 * s);
        const std::optional<QRectF> box = placer.place(at, size, 8 * s);
        if (!box)
            continue;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 215));
        p.drawRoundedRect(*box, 3 * s, 3 * s);
        p.setPen(QColor(20, 20, 20));
        p.drawText(*box, Qt::AlignCenter, text);
    }
}

void SceneRenderer::paint(QPainter &p, const QRectF &target, const RenderInput &input) const
{
    paintFieldLayer(p, target, input);
    paintOverlay(p, target, input);
}

void SceneRenderer::paintFieldLayer(QPainter &p, const QRectF &target, const RenderInput &input) const
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(target, Qt::white);
    if (input.scene == nullptr) {
        p.restore();
        return;
    }
    const Scene &scene = *input.scene;
    if (view3dActive(scene)) { // the 3-D view has no field layer: a slice of the field would mislead
        p.restore();
        return;
    }
    const QRectF plot = plotRect(target);
    const ViewTransform view = ViewTransform::ofScene(scene, plot);
    p.setClipRect(plot);
    // Arrows and streamlines only for plane fields: in a slice of a higher-dimensional state the
    // hidden components are frozen at the seed's values and the picture would mislead.
    const bool planeField = input.field != nullptr && !std::holds_alternative<ParticlesDef>(scene.field) &&
                            input.field->dimension() == 2;
    if (planeField && scene.show.streamlines)
        paintStreamlines(p, view, input);
    if (planeField && scene.show.arrows)
        paintArrows(p, view, input);
    if (const auto *drawn = std::get_if<DrawnFieldDef>(&scene.field)) {
        // The strokes themselves, wide and pale, under everything that moves.
        p.setPen(QPen(QColor(230, 159, 0, 70), 2 * drawn->radius / view.worldPerPixelX() * 0.5, Qt::SolidLine,
                      Qt::RoundCap, Qt::RoundJoin));
        for (const auto &stroke : drawn->strokes) {
            QPolygonF line;
            for (const auto &point : stroke)
                line << view.toPixel(point[0], point[1]);
            p.drawPolyline(line);
        }
    }
    p.restore();
}

double SceneRenderer::curveWidth(std::size_t runCount) const
{
    // A thousand 2 px antialiased strokes cost Qt ~0.8 s at 1080p and merge into one blot;
    // past a few hundred curves thin lines are both faster and easier to read.
    return (runCount > kDenseRuns ? 1.0 : m_style.lineWidth) * m_style.scale;
}

void SceneRenderer::paintOverlay(QPainter &p, const QRectF &target, const RenderInput &input, QRectF *legendBox) const
{
    if (input.scene == nullptr)
        return;
    // Runs that lie on the exact curve or on another run: marked, so that none vanishes unseen
    // (in the plane; the 3-D view compares none).
    const std::vector<RunCoincidence> coincident =
        view3dActive(*input.scene) ? std::vector<RunCoincidence>(input.runs.size())
                                   : runCoincidences(ViewTransform::ofScene(*input.scene, plotRect(target)), input, kDenseRuns);
    paintOverlayBase(p, target, input, coincident);
    paintOverlayTop(p, target, input, coincident, legendBox);
}

void SceneRenderer::paintRuns(QPainter &p, const ViewTransform &view, const RenderInput &input,
                              const std::vector<RunCoincidence> &coincident, bool highlightedSeed) const
{
    const Scene &scene = *input.scene;
    std::vector<std::size_t> runs, exact;
    for (std::size_t k = 0; k < input.runs.size(); ++k)
        if (input.runs[k].trajectory != nullptr && (int(input.runs[k].seed) == input.highlightedSeed) == highlightedSeed)
            runs.push_back(k);
    // The exact solution over the methods, dashed: a method on it shows through the gaps, and
    // the class sees where the truth runs even under a curve that coincides with it.
    if (scene.show.exact)
        for (std::size_t j = 0; j < input.exact.size(); ++j)
            if (input.exact[j] != nullptr && (int(j) == input.highlightedSeed) == highlightedSeed)
                exact.push_back(j);
    // Every curve traced on its own (in parallel), then all painted in this order.
    const double width = curveWidth(input.shownRunCount());
    const QPen exactLine = exactPen(m_style.scale, input.denseRuns());
    std::vector<StrokeList> strokes(runs.size() + exact.size());
    runInParallel(int(strokes.size()), [&](int i) {
        if (std::size_t(i) < runs.size())
            traceRun(strokes[std::size_t(i)], view, input, runs[std::size_t(i)], coincident[runs[std::size_t(i)]].under >= 0, width);
        else
            traceCurve(strokes[std::size_t(i)], view, *input.exact[exact[std::size_t(i) - runs.size()]], input.time,
                       exactLine, scene.view.axes[0], scene.view.axes[1]);
    });
    StrokeList::paint(p, view.plot(), strokes);
}

void SceneRenderer::traceRun(StrokeList &out, const ViewTransform &view, const RenderInput &input, std::size_t k,
                             bool dashed, double width) const
{
    const Scene &scene = *input.scene;
    const RenderRun &run = input.runs[k];
    const double s = m_style.scale;
    const bool highlighted = int(run.seed) == input.highlightedSeed;
    const std::size_t shown = pointsUntilLastVisit(view, *run.trajectory, scene.view.axes[0], scene.view.axes[1], 20);
    // A failed run (diverged, stopped) is drawn thin: the eye goes to the runs that work.
    const double failedWidth = run.status == RunStatus::Ok ? 1.0 : 0.5;
    QPen pen = integratorPen(scene.integrators, run.integrator, (highlighted ? 1.5 : 1.0) * failedWidth * width);
    if (dashed)
        dashOverCoincident(pen); // the run it lies on shows through the gaps
    const QColor color = pen.color();
    traceCurve(out, view, *run.trajectory, input.time, pen, scene.view.axes[0], scene.view.axes[1], shown);
    if (!scene.show.steps)
        return;
    // Accepted steps as dots, rejected attempts as crosses at their start.
    out.setPen(Qt::NoPen);
    out.setBrush(color);
    const double r = 2.2 * s;
    Vector end;
    for (const StepRecord &step : run.trajectory->steps) {
        const double tEnd = step.t + step.h;
        if (!step.accepted || (std::isfinite(input.time) && tEnd > input.time))
            continue;
        if (!stateAt(*run.trajectory, tEnd, end))
            continue;
        const double wx = end[scene.view.axes[0]], wy = end[scene.view.axes[1]];
        if (view.drawable(wx, wy))
            out.drawEllipse(clampPixel(view.toPixel(wx, wy)), r, r);
    }
    out.setPen(QPen(color, 1.4 * s));
    Vector state;
    for (const StepRecord &step : run.trajectory->steps)
        if (!step.accepted && stateAt(*run.trajectory, step.t, state)) {
            const QPointF c = clampPixel(view.toPixel(state[scene.view.axes[0]], state[scene.view.axes[1]]));
            const double a = 3.5 * s;
            out.drawLine(c + QPointF(-a, -a), c + QPointF(a, a));
            out.drawLine(c + QPointF(-a, a), c + QPointF(a, -a));
        }
}

void SceneRenderer::paintOverlayBase(QPainter &p, const QRectF &target, const RenderInput &input,
                                     const std::vector<RunCoincidence> &coincident) const
{
    if (input.scene == nullptr || view3dActive(*input.scene))
        return; // the 3-D view is drawn whole in the top (paint3d)
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    const QRectF plot = plotRect(target);
    const ViewTransform view = ViewTransform::ofScene(*input.scene, plot);
    p.setClipRect(plot);
    if (std::holds_alternative<ParticlesDef>(input.scene->field)) {
        paintParticles(p, view, input, coincident);
    } else {
        paintFlows(p, view, input.flows, m_style.scale);
        if (input.phase != nullptr)
            paintPhaseCurves(p, view, input);
        paintRuns(p, view, input, coincident, false);
    }
    p.restore();
}

void SceneRenderer::paintOverlayTop(QPainter &p, const QRectF &target, const RenderInput &input,
                                    const std::vector<RunCoincidence> &coincident, QRectF *legendBox) const
{
    if (input.scene == nullptr)
        return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    const Scene &scene = *input.scene;
    const QRectF plot = plotRect(target);
    const ViewTransform view = ViewTransform::ofScene(scene, plot);
    const double s = m_style.scale;
    const bool particleScene = std::holds_alternative<ParticlesDef>(scene.field);

    QStringList names;
    if (particleScene)
        names << QStringLiteral("x") << QStringLiteral("y") << QStringLiteral("z"); // particle positions
    else if (input.field != nullptr)
        for (const std::string &name : input.field->variableNames())
            names << QString::fromStdString(name);
    if (view3dActive(scene)) {
        paint3d(p, target, input, names, legendBox);
        p.restore();
        return;
    }

    p.save();
    p.setClipRect(plot);
    if (!particleScene) {
        // The seed under the mouse over the others: a drag repaints only its curves over the rest.
        paintRuns(p, view, input, coincident, true);
        if (input.phase != nullptr)
            paintPhaseMarkers(p, view, input);
        // Seeds, then the heads at the animation time (a thousand discs: painted in bands).
        StrokeList discs;
        for (std::size_t j = 0; j < scene.seeds.size(); ++j) {
            const auto &seed = scene.seeds[j];
            if (int(seed.size()) <= std::max(scene.view.axes[0], scene.view.axes[1]))
                continue;
            const double wx = seed[std::size_t(scene.view.axes[0])], wy = seed[std::size_t(scene.view.axes[1])];
            if (!view.drawable(wx, wy))
                continue;
            const double r = (int(j) == input.highlightedSeed ? 6.5 : 4.5) * s;
            discs.setPen(QPen(QColor(30, 30, 30), 1.6 * s));
            discs.setBrush(Qt::white);
            discs.drawEllipse(view.toPixel(wx, wy), r, r);
        }
        if (std::isfinite(input.time)) {
            Vector state;
            for (const RenderRun &run : input.runs) {
                if (run.trajectory == nullptr || !stateAt(*run.trajectory, input.time, state))
                    continue;
                const double wx = state[scene.view.axes[0]], wy = state[scene.view.axes[1]];
                if (!view.drawable(wx, wy))
                    continue;
                discs.setPen(QPen(Qt::white, 1.5 * s));
                discs.setBrush(integratorColor(scene.integrators, run.integrator));
                const double r = m_style.headRadius * s;
                discs.drawEllipse(clampPixel(view.toPixel(wx, wy)), r, r);
            }
        }
        discs.paint(p, plot);
    }
    paintMarkDiscs(p, view, scene.marks, s); // the lesson's landmarks, over the curves (their labels below)
    p.restore();

    paintAxes(p, view, scene, names);
    const QRectF legend = m_style.legend ? paintLegend(p, plot, input, coincident) : QRectF();
    if (legendBox != nullptr)
        *legendBox = legend;
    // The labels after the legend, placed off it.
    paintPlotLabels(p, view, input, legend);
    p.restore();
}

} // namespace fieldlab
