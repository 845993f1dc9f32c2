#include "render/curve_coincidence.h"
#include "render/scene_renderer.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fieldlab {

namespace {

/// The component pairs a scene draws: its two axes, or each free particle's (x, y) (in 3-D its
/// x–y projection).
std::vector<std::pair<int, int>> drawnPairs(const Scene &scene)
{
    std::vector<std::pair<int, int>> pairs;
    if (const auto *particles = std::get_if<ParticlesDef>(&scene.field)) {
        for (std::size_t i = 0; i < particles->particles.size(); ++i)
            if (!particles->particles[i].fixed)
                pairs.emplace_back(int(particles->dimension * i), int(particles->dimension * i + 1));
    } else {
        pairs.emplace_back(scene.view.axes[0], scene.view.axes[1]);
    }
    return pairs;
}

/// kCoincidenceSamples times over the span of trajectory (its drawn polyline, resampled): evenly,
/// or on a scene of geometric frames (time.frames) evenly in log t from its first time after t0 —
/// Robertson's curves live in 1e-6 … 1e11, of which even times would all fall in the last decade.
std::vector<double> sampleTimes(const Trajectory &trajectory, bool geometric)
{
    std::vector<double> times;
    if (trajectory.size() < 2)
        return times;
    const double t0 = trajectory.times.front(), t1 = trajectory.times.back();
    const double first = trajectory.times[1];
    if (geometric && t0 >= 0 && first > 0 && t1 > first) {
        times.push_back(t0);
        const double ratio = std::log(t1 / first);
        for (int k = 0; k < kCoincidenceSamples - 1; ++k)
            times.push_back(first * std::exp(ratio * k / (kCoincidenceSamples - 2)));
        times.back() = t1;
        return times;
    }
    for (int k = 0; k < kCoincidenceSamples; ++k)
        times.push_back(t0 + (t1 - t0) * k / (kCoincidenceSamples - 1));
    return times;
}

bool finitePoint(const QPointF &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// The distance from p to segment a–b (to a when a = b), in pixels.
double segmentDistance(const QPointF &p, const QPointF &a, const QPointF &b)
{
    const QPointF d = b - a, e = p - a;
    const double length2 = d.x() * d.x() + d.y() * d.y();
    const double u = length2 > 0 ? std::clamp((e.x() * d.x() + e.y() * d.y()) / length2, 0.0, 1.0) : 0.0;
    const QPointF q = e - u * d;
    return std::hypot(q.x(), q.y());
}

/// Whether p lies within tolerance of polyline b (its finite pieces). Curves that coincide usually
/// do so at about the same time: the pieces around `guess` are tried first, then all of them.
bool nearPolyline(const QPointF &p, const std::vector<QPointF> &b, std::size_t guess, double tolerance)
{
    auto near = [&](std::size_t j) {
        if (!finitePoint(b[j]))
            return false;
        const QPointF &next = j + 1 < b.size() && finitePoint(b[j + 1]) ? b[j + 1] : b[j];
        return segmentDistance(p, b[j], next) <= tolerance;
    };
    constexpr std::size_t window = 8;
    const std::size_t lo = guess > window ? guess - window : 0, hi = std::min(b.size(), guess + window + 1);
    for (std::size_t j = lo; j < hi; ++j)
        if (near(j))
            return true;
    for (std::size_t j = 0; j < b.size(); ++j)
        if ((j < lo || j >= hi) && near(j))
            return true;
    return false;
}

/// Whether at least `share` of a's points lie within tolerance of polyline b; stops as soon as too
/// many are far (curves apart, the usual case, cost a few dozen scans).
bool liesOn(const std::vector<QPointF> &a, const std::vector<QPointF> &b, double tolerance, double share)
{
    if (a.empty() || b.empty())
        return false;
    const auto allowed = std::size_t(std::floor((1 - share) * double(a.size()) + 1e-9));
    std::size_t far = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const std::size_t guess = a.size() > 1 ? k * (b.size() - 1) / (a.size() - 1) : 0;
        if (!finitePoint(a[k]) || !nearPolyline(a[k], b, guess, tolerance))
            if (++far > allowed)
                return false;
    }
    return true;
}

/// Whether a and b coincide on every drawn pair, at the sample times of a.
bool trajectoriesCoincide(const ViewTransform &view, const Trajectory &a, const Trajectory &b,
                          const std::vector<std::pair<int, int>> &pairs, bool geometric)
{
    const std::vector<double> timesA = sampleTimes(a, geometric), timesB = sampleTimes(b, geometric);
    if (timesA.empty() || timesB.empty() || pairs.empty())
        return false;
    for (const auto &[xc, yc] : pairs) {
        if (std::max(xc, yc) >= std::min(a.dimension, b.dimension))
            return false;
        if (!curvesCoincide(pixelsAt(view, a, timesA, xc, yc), pixelsAt(view, b, timesB, xc, yc)))
            return false;
    }
    return true;
}

} // namespace

bool curvesCoincide(const std::vector<QPointF> &a, const std::vector<QPointF> &b, double tolerance, double share)
{
    return liesOn(a, b, tolerance, share) && liesOn(b, a, tolerance, share);
}

std::vector<QPointF> pixelsAt(const ViewTransform &view, const Trajectory &trajectory, const std::vector<double> &times,
                              int xc, int yc)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<QPointF> pixels;
    pixels.reserve(times.size());
    Vector state;
    for (const double t : times) {
        if (SceneRenderer::stateAt(trajectory, t, state) && view.drawable(state[xc], state[yc]))
            pixels.push_back(view.toPixel(state[xc], state[yc]));
        else
            pixels.emplace_back(nan, nan);
    }
    return pixels;
}

namespace {

/// runCoincidences, each comparison asked of same(k, a, aId, b, bId): whether run k's curve a (of id
/// aId) coincides with curve b.
template <class Same>
std::vector<RunCoincidence> findCoincidences(const RenderInput &input, std::size_t maxRuns, Same same)
{
    std::vector<RunCoincidence> found(input.runs.size());
    if (input.scene == nullptr || input.shownRunCount() > maxRuns)
        return found;
    const bool showExact = input.scene->show.exact;
    for (std::size_t k = 0; k < input.runs.size(); ++k) {
        const RenderRun &run = input.runs[k];
        if (run.trajectory == nullptr || run.status != RunStatus::Ok)
            continue;
        if (showExact && run.seed < input.exact.size() && input.exact[run.seed] != nullptr) {
            const std::uint64_t exactId = run.seed < input.exactIds.size() ? input.exactIds[run.seed] : 0;
            found[k].exact = same(*run.trajectory, run.id, *input.exact[run.seed], exactId);
        }
        for (std::size_t j = 0; j < k && found[k].under < 0; ++j) {
            const RenderRun &other = input.runs[j];
            if (other.seed == run.seed && other.integrator != run.integrator && other.trajectory != nullptr &&
                other.status == RunStatus::Ok && same(*run.trajectory, run.id, *other.trajectory, other.id))
                found[k].under = int(j);
        }
    }
    return found;
}

} // namespace

std::vector<RunCoincidence> runCoincidences(const ViewTransform &view, const RenderInput &input, std::size_t maxRuns)
{
    if (input.scene == nullptr)
        return std::vector<RunCoincidence>(input.runs.size());
    const auto pairs = drawnPairs(*input.scene);
    const bool geometric = input.scene->time.frames == FrameSpacing::Geometric;
    return findCoincidences(input, maxRuns, [&](const Trajectory &a, std::uint64_t, const Trajectory &b, std::uint64_t) {
        return trajectoriesCoincide(view, a, b, pairs, geometric);
    });
}

std::vector<RunCoincidence> CoincidenceCache::find(const ViewTransform &view, const RenderInput &input, std::size_t maxRuns)
{
    m_compared = 0;
    if (input.scene == nullptr)
        return std::vector<RunCoincidence>(input.runs.size());
    const auto pairs = drawnPairs(*input.scene);
    const bool geometric = input.scene->time.frames == FrameSpacing::Geometric;
    // A comparison is of pixels: it holds while the mapping to pixels and the components drawn stay.
    const ViewDef &v = view.view();
    const QRectF &plot = view.plot();
    std::vector<double> key = {plot.x(), plot.y(), plot.width(), plot.height(), v.x[0], v.x[1], v.y[0], v.y[1],
                               double(v.logScale[0]), double(v.logScale[1]), double(geometric)};
    for (const auto &[xc, yc] : pairs) {
        key.push_back(xc);
        key.push_back(yc);
    }
    if (key != m_key) {
        m_key = std::move(key);
        m_pairs.clear();
    }
    std::map<std::pair<std::uint64_t, std::uint64_t>, bool> kept; // only the pairs still drawn stay
    auto result = findCoincidences(input, maxRuns, [&](const Trajectory &a, std::uint64_t aId, const Trajectory &b, std::uint64_t bId) {
        if (aId == 0 || bId == 0) {
            ++m_compared;
            return trajectoriesCoincide(view, a, b, pairs, geometric);
        }
        const std::pair<std::uint64_t, std::uint64_t> ids(aId, bId);
        const auto it = m_pairs.find(ids);
        bool same = false;
        if (it != m_pairs.end()) {
            same = it->second;
        } else {
            ++m_compared;
            same = trajectoriesCoincide(view, a, b, pairs, geometric);
        }
        kept[ids] = same;
        return same;
    });
    m_pairs = std::move(kept);
    return result;
}

void dashOverCoincident(QPen &pen)
{
    if (pen.style() != Qt::SolidLine)
        return;
    pen.setCapStyle(Qt::FlatCap);
    pen.setDashPattern({3, 3});
}

namespace {

/// How the legend names row `row` of the scene's integrators in another row's note: the method
/// alone when no other row uses it ("≈ bdf"), the row's whole label when it is ambiguous
/// ("≈ euler  h = 0.1"). The whole label is already on the row's own legend line.
QString rowName(const Scene &scene, std::size_t row)
{
    const IntegratorDef &named = scene.integrators[row];
    const auto sameMethod = std::count_if(scene.integrators.begin(), scene.integrators.end(), [&](const IntegratorDef &i) {
        return i.solver.method == named.solver.method;
    });
    return sameMethod == 1 ? QString::fromStdString(named.solver.method) : SceneRenderer::integratorLabel(named);
}

} // namespace

CoincidenceNote coincidenceNote(const RenderInput &input, const std::vector<RunCoincidence> &coincident,
                                std::size_t integrator)
{
    CoincidenceNote note;
    if (input.scene == nullptr || coincident.size() != input.runs.size())
        return note;
    std::size_t runs = 0, onExact = 0, withExact = 0, onOther = 0;
    int other = -1; // the one row every run lies on, or -2 when they lie on different ones
    for (std::size_t k = 0; k < input.runs.size(); ++k) {
        const RenderRun &run = input.runs[k];
        if (run.integrator != integrator || run.trajectory == nullptr)
            continue;
        ++runs;
        withExact += run.seed < input.exact.size() && input.exact[run.seed] != nullptr;
        onExact += coincident[k].exact;
        if (coincident[k].under >= 0) {
            ++onOther;
            const int row = int(input.runs[std::size_t(coincident[k].under)].integrator);
            other = other == -1 || other == row ? row : -2;
        }
    }
    note.dashed = onOther > 0;
    if (runs == 0)
        return note;
    if (input.scene->show.exact && withExact == runs && onExact == runs) {
        note.text = input.exactIsClosedForm() ? QCoreApplication::translate("SceneRenderer", "≈ exact", "legend: the run lies on the exact curve")
                          : QCoreApplication::translate("SceneRenderer", "≈ reference", "legend: the run lies on the reference curve");
    } else if (onOther == runs && other >= 0) {
        note.text = QCoreApplication::translate("SceneRenderer", "≈ %1", "legend: the run lies on another integrator's run")
                        .arg(rowName(*input.scene, std::size_t(other)));
    }
    return note;
}

} // namespace fieldlab
