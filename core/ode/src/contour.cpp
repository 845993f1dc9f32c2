#include "fieldlab/contour.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>

namespace fieldlab {

double Polyline::length() const
{
    double sum = 0;
    for (std::size_t k = 1; k < points.size(); ++k)
        sum += std::hypot(points[k][0] - points[k - 1][0], points[k][1] - points[k - 1][1]);
    if (closed && points.size() > 2)
        sum += std::hypot(points.front()[0] - points.back()[0], points.front()[1] - points.back()[1]);
    return sum;
}

namespace {

/// Marching squares on the sampled grid.
class ContourTracer {
public:
    ContourTracer(const std::vector<double> &values, const std::function<double(double, double)> &f,
                  const ContourGrid &grid)
        : m_f(f), m_grid(grid), m_v(values), m_nx(grid.cellsX), m_ny(grid.cellsY),
          m_dx((grid.xMax - grid.xMin) / grid.cellsX), m_dy((grid.yMax - grid.yMin) / grid.cellsY)
    {
    }

    Contour trace()
    {
        Contour result;
        const int edges = m_ny * (m_nx + 1) + (m_ny + 1) * m_nx;
        m_edgePoint.assign(std::size_t(edges), -1);
        for (int gy = 0; gy < m_ny; ++gy)
            for (int gx = 0; gx < m_nx; ++gx)
                cell(gx, gy, result.jumps);
        joinCrossings();
        chain(result.branches);
        return result;
    }

private:
    double value(int gx, int gy) const { return m_v[std::size_t(gy) * std::size_t(m_nx + 1) + std::size_t(gx)]; }
    double xAt(int gx) const { return m_grid.xMin + gx * m_dx; }
    double yAt(int gy) const { return m_grid.yMin + gy * m_dy; }
    int horizontalEdge(int gx, int gy) const { return gy * m_nx + gx; }
    int verticalEdge(int gx, int gy) const { return (m_ny + 1) * m_nx + gy * (m_nx + 1) + gx; }

    /// The crossing on the edge from node a to node b (a sign change), found once per edge;
    /// -1 for a jump. Nodes with f = 0 count as positive, so a root at a node is found on its edges.
    int crossing(int edge, int ax, int ay, int bx, int by, std::vector<std::array<double, 2>> &jumps)
    {
        int &index = m_edgePoint[std::size_t(edge)];
        if (index != -1)
            return index;
        const double fa = value(ax, ay), fb = value(bx, by);
        const double x0 = xAt(ax), y0 = yAt(ay), ex = xAt(bx) - x0, ey = yAt(by) - y0;
        auto f = [&](double s) { return m_f(x0 + s * ex, y0 + s * ey); };
        // Illinois regula falsi on s ∈ [0, 1]: the bracket always holds the sign change.
        double lo = 0, hi = 1, flo = fa, fhi = fb, s = 0.5, fs = 0;
        int side = 0;
        for (int it = 0; it < m_grid.maxIterations; ++it) {
            const double next = (flo - fhi) != 0 ? (lo * fhi - hi * flo) / (fhi - flo) : 0.5 * (lo + hi);
            s = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
            fs = f(s);
            if (fs == 0 || !std::isfinite(fs) || hi - lo <= 1e-15)
                break;
            if ((fs >= 0) == (flo >= 0)) {
                lo = s;
                flo = fs;
                if (side == -1)
                    fhi *= 0.5;
                side = -1;
            } else {
                hi = s;
                fhi = fs;
                if (side == 1)
                    flo *= 0.5;
                side = 1;
            }
        }
        if (!(std::abs(fs) <= m_grid.jumpFraction * std::max(std::abs(fa), std::abs(fb)))) {
            jumps.push_back({x0 + s * ex, y0 + s * ey});
            index = -2;
            return -2;
        }
        index = int(m_points.size());
        m_points.push_back({x0 + s * ex, y0 + s * ey});
        m_links.push_back({-1, -1});
        return index;
    }

    void link(int a, int b)
    {
        if (a < 0 || b < 0 || a == b)
            return;
        auto add = [this](int p, int q) {
            auto &l = m_links[std::size_t(p)];
            (l[0] == -1 ? l[0] : l[1]) = q;
        };
        add(a, b);
        add(b, a);
    }

    void cell(int gx, int gy, std::vector<std::array<double, 2>> &jumps)
    {
        // Corners counter-clockwise from the bottom left; edge k joins corner k and k + 1.
        const int cx[4] = {gx, gx + 1, gx + 1, gx}, cy[4] = {gy, gy, gy + 1, gy + 1};
        bool positive[4];
        for (int k = 0; k < 4; ++k) {
            const double v = value(cx[k], cy[k]);
            if (!std::isfinite(v))
                return; // f undefined at a corner: the branch ends at this cell
            positive[k] = v >= 0;
        }
        int point[4] = {-1, -1, -1, -1};
        int crossings = 0;
        for (int k = 0; k < 4; ++k) {
            const int l = (k + 1) % 4;
            if (positive[k] == positive[l])
                continue;
            ++crossings;
            const int edge = k == 0 ? horizontalEdge(gx, gy)
                           : k == 1 ? verticalEdge(gx + 1, gy)
                           : k == 2 ? horizontalEdge(gx, gy + 1)
                                    : verticalEdge(gx, gy);
            // Edges are walked from their lower-left node so both cells find the same point.
            point[k] = k < 2 ? crossing(edge, cx[k], cy[k], cx[l], cy[l], jumps)
                             : crossing(edge, cx[l], cy[l], cx[k], cy[k], jumps);
        }
        if (crossings == 2) {
            int a = -1, b = -1;
            for (int k = 0; k < 4; ++k)
                if (positive[k] != positive[(k + 1) % 4])
                    (a == -1 ? a : b) = point[k];
            link(a, b);
        } else if (crossings == 4) {
            // A saddle cell: the centre's sign says which diagonal pair of corners is joined; the
            // two segments cut off the other two corners (corner k lies between edges k − 1 and k).
            const double centre = m_f(xAt(gx) + 0.5 * m_dx, yAt(gy) + 0.5 * m_dy);
            const bool centrePositive = centre >= 0;
            for (int k = 0; k < 4; ++k)
                if (positive[k] != centrePositive)
                    link(point[(k + 3) % 4], point[k]);
        }
    }

    /// Where two branches cross, marching squares joins them pairwise in the cells about the
    /// crossing (or, at an acute angle, in no saddle cell at all), so that they turn into each
    /// other: two L's for a ×. A crossing is a saddle of f with f ≈ 0 (crossingFraction), sought
    /// by Newton on ∇f = 0 from points of the contour that are close in the plane and far apart
    /// along it; the points within a radius R of it are taken out, and each arm that leaves that
    /// disc is joined through the crossing to the arm most nearly opposite it.
    void joinCrossings()
    {
        const double d = std::hypot(m_dx, m_dy);
        const std::vector<std::array<double, 2>> starts = crossingCandidates(d);
        std::vector<std::array<double, 2>> tried;
        std::vector<std::pair<std::array<double, 2>, double>> found; // crossings and their radius
        for (const auto &start : starts) {
            auto near = [&](const std::array<double, 2> &p, double r) {
                return std::hypot(p[0] - start[0], p[1] - start[1]) <= r;
            };
            if (std::any_of(tried.begin(), tried.end(), [&](const auto &p) { return near(p, 0.5 * d); }) ||
                std::any_of(found.begin(), found.end(), [&](const auto &c) { return near(c.first, c.second); }))
                continue;
            tried.push_back(start);
            double sine = 0;
            const auto crossing = saddleNear(start, d, sine);
            if (!crossing || std::any_of(found.begin(), found.end(), [&](const auto &c) {
                    return std::hypot(c.first[0] - (*crossing)[0], c.first[1] - (*crossing)[1]) <= d;
                }))
                continue;
            // The branches are within a cell of each other for about d / sin α from the crossing.
            const double radius = std::clamp(1.5 * d / sine, 1.5 * d, 12 * d);
            if (joinThrough(*crossing, radius))
                found.push_back({*crossing, radius});
        }
    }

    /// Midpoints of pairs of contour points within 2d of each other and more than 5d apart along
    /// the contour (or on different branches).
    std::vector<std::array<double, 2>> crossingCandidates(double d) const
    {
        std::vector<std::pair<std::int64_t, int>> byCell(m_points.size());
        auto key = [&](std::int64_t gx, std::int64_t gy) { return gy * (std::int64_t(m_nx) + 5) + gx; };
        auto cellOf = [&](const std::array<double, 2> &p) {
            return std::array<std::int64_t, 2>{std::int64_t(std::floor((p[0] - m_grid.xMin) / m_dx)) + 2,
                                               std::int64_t(std::floor((p[1] - m_grid.yMin) / m_dy)) + 2};
        };
        for (std::size_t k = 0; k < m_points.size(); ++k) {
            const auto c = cellOf(m_points[k]);
            byCell[k] = {key(c[0], c[1]), int(k)};
        }
        std::sort(byCell.begin(), byCell.end());
        std::vector<std::array<double, 2>> starts;
        for (std::size_t k = 0; k < m_points.size(); ++k) {
            const auto &p = m_points[k];
            const auto c = cellOf(p);
            for (std::int64_t gy = c[1] - 2; gy <= c[1] + 2; ++gy)
                for (std::int64_t gx = c[0] - 2; gx <= c[0] + 2; ++gx) {
                    auto range = std::equal_range(byCell.begin(), byCell.end(), std::pair<std::int64_t, int>{key(gx, gy), 0},
                                                  [](const auto &a, const auto &b) { return a.first < b.first; });
                    for (auto it = range.first; it != range.second; ++it) {
                        const int q = it->second;
                        if (q <= int(k))
                            continue;
                        const auto &pq = m_points[std::size_t(q)];
                        if (std::hypot(pq[0] - p[0], pq[1] - p[1]) <= 2 * d && !nearAlong(int(k), q, 5 * d))
                            starts.push_back({0.5 * (p[0] + pq[0]), 0.5 * (p[1] + pq[1])});
                    }
                }
        }
        return starts;
    }

    /// Whether q is within arc length s of p along the linked points.
    bool nearAlong(int p, int q, double s) const
    {
        for (int side = 0; side < 2; ++side) {
            int previous = p, current = m_links[std::size_t(p)][std::size_t(side)];
            double arc = 0;
            for (int k = 0; k < 100000 && current >= 0 && current != p; ++k) {
                const auto &a = m_points[std::size_t(previous)], &b = m_points[std::size_t(current)];
                arc += std::hypot(b[0] - a[0], b[1] - a[1]);
                if (arc > s)
                    break;
                if (current == q)
                    return true;
                const auto &l = m_links[std::size_t(current)];
                const int next = l[0] != previous ? l[0] : l[1];
                previous = current;
                current = next;
            }
        }
        return false;
    }

    /// A saddle of f within 12d of start where f ≈ 0: Newton on ∇f = 0, the gradient and the
    /// Hessian by central differences. sine: of the angle between the two branches there.
    std::optional<std::array<double, 2>> saddleNear(const std::array<double, 2> &start, double d, double &sine) const
    {
        const double delta = 1e-2 * std::min(m_dx, m_dy);
        double x = start[0], y = start[1], hxx = 0, hyy = 0, hxy = 0;
        bool converged = false;
        for (int it = 0; it < 30 && !converged; ++it) {
            const double f0 = m_f(x, y), fe = m_f(x + delta, y), fw = m_f(x - delta, y), fn = m_f(x, y + delta),
                         fs = m_f(x, y - delta);
            const double gx = (fe - fw) / (2 * delta), gy = (fn - fs) / (2 * delta);
            hxx = (fe - 2 * f0 + fw) / (delta * delta);
            hyy = (fn - 2 * f0 + fs) / (delta * delta);
            hxy = (m_f(x + delta, y + delta) - m_f(x + delta, y - delta) - m_f(x - delta, y + delta) +
                   m_f(x - delta, y - delta)) / (4 * delta * delta);
            const double det = hxx * hyy - hxy * hxy;
            if (!(det < 0) || !std::isfinite(gx) || !std::isfinite(gy))
                return std::nullopt; // no saddle here: an extremum, a fold, or f undefined
            const double sx = (hyy * gx - hxy * gy) / det, sy = (hxx * gy - hxy * gx) / det;
            x -= sx;
            y -= sy;
            converged = std::hypot(sx, sy) <= 1e-9 * d;
            if (std::hypot(x - start[0], y - start[1]) > 12 * d)
                return std::nullopt;
        }
        const double mean = 0.5 * (hxx + hyy), spread = std::sqrt(mean * mean - (hxx * hyy - hxy * hxy));
        const double l1 = mean + spread, l2 = mean - spread; // l1 > 0 > l2
        const double fx = m_f(x, y);
        if (!converged || !(std::abs(fx) <= m_grid.crossingFraction * std::max(l1, -l2) * d * d))
            return std::nullopt;
        // The branches run where l1 u² + l2 w² = 0: at ±θ from the w axis, tan θ = √(−l2/l1).
        sine = 2 * std::sqrt(-l1 * l2) / (l1 - l2);
        // Under 3° apart the saddle is all but degenerate (two close concentric circles have a
        // ring of critical points between them): which arm continues which is not known.
        if (!(sine >= 0.05))
            return std::nullopt;
        return std::array<double, 2>{x, y};
    }

    /// Takes the points within radius of c out and joins the arms leaving the disc through c,
    /// pairwise by the most nearly opposite directions (an arm left without a partner ends at c).
    /// False, and nothing changed, when fewer than two arms leave.
    bool joinThrough(const std::array<double, 2> &c, double radius)
    {
        auto inside = [&](int p) {
            const auto &q = m_points[std::size_t(p)];
            return std::hypot(q[0] - c[0], q[1] - c[1]) <= radius;
        };
        struct Arm {
            int point, slot;
            double ux, uy; ///< unit direction from c
        };
        std::vector<Arm> arms;
        std::vector<int> removed;
        for (std::size_t p = 0; p < m_points.size(); ++p) {
            if (m_links[p][0] == -1 && m_links[p][1] == -1)
                continue; // taken out, or never linked
            if (inside(int(p))) {
                removed.push_back(int(p));
                continue;
            }
            for (int slot = 0; slot < 2; ++slot) {
                const int q = m_links[p][std::size_t(slot)];
                if (q >= 0 && inside(q)) {
                    const double ux = m_points[p][0] - c[0], uy = m_points[p][1] - c[1], r = std::hypot(ux, uy);
                    arms.push_back({int(p), slot, ux / r, uy / r});
                }
            }
        }
        if (arms.size() < 2)
            return false;
        for (int p : removed)
            m_links[std::size_t(p)] = {-1, -1};
        std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
        for (std::size_t i = 0; i < arms.size(); ++i)
            for (std::size_t j = i + 1; j < arms.size(); ++j)
                pairs.emplace_back(arms[i].ux * arms[j].ux + arms[i].uy * arms[j].uy, i, j);
        std::sort(pairs.begin(), pairs.end());
        std::vector<int> through(arms.size(), -1); // the copy of c each arm is joined to
        auto centre = [&] {
            m_points.push_back(c);
            m_links.push_back({-1, -1});
            return int(m_points.size()) - 1;
        };
        auto attach = [&](std::size_t arm, int at) {
            m_links[std::size_t(arms[arm].point)][std::size_t(arms[arm].slot)] = at;
            auto &l = m_links[std::size_t(at)];
            (l[0] == -1 ? l[0] : l[1]) = arms[arm].point;
            through[arm] = at;
        };
        for (const auto &[dot, i, j] : pairs) {
            if (through[i] != -1 || through[j] != -1 || dot > -0.5)
                continue;
            const int at = centre();
            attach(i, at);
            attach(j, at);
        }
        for (std::size_t i = 0; i < arms.size(); ++i)
            if (through[i] == -1)
                attach(i, centre());
        return true;
    }

    /// Joins the linked points into polylines: open ones from their free ends, then the loops.
    void chain(std::vector<Polyline> &branches)
    {
        std::vector<bool> used(m_points.size(), false);
        auto walk = [&](int start, bool closed) {
            Polyline line;
            line.closed = closed;
            int previous = -1, current = start;
            while (current >= 0 && !used[std::size_t(current)]) {
                used[std::size_t(current)] = true;
                const auto &p = m_points[std::size_t(current)];
                // A root at a grid node is found on several edges: keep it once.
                if (line.points.empty() || line.points.back() != p)
                    line.points.push_back(p);
                const auto &l = m_links[std::size_t(current)];
                const int next = l[0] != previous ? l[0] : l[1];
                previous = current;
                current = next;
            }
            if (closed && line.points.size() > 1 && line.points.front() == line.points.back())
                line.points.pop_back();
            if (line.points.size() >= 2)
                branches.push_back(std::move(line));
        };
        for (std::size_t p = 0; p < m_points.size(); ++p)
            if (!used[p] && (m_links[p][0] == -1) != (m_links[p][1] == -1))
                walk(int(p), false);
        for (std::size_t p = 0; p < m_points.size(); ++p)
            if (!used[p] && m_links[p][0] != -1)
                walk(int(p), true);
    }

    const std::function<double(double, double)> &m_f;
    const ContourGrid &m_grid;
    const std::vector<double> &m_v;
    int m_nx, m_ny;
    double m_dx, m_dy;
    std::vector<int> m_edgePoint; ///< per edge: -1 not yet located, -2 a jump, else a point index
    std::vector<std::array<double, 2>> m_points;
    std::vector<std::array<int, 2>> m_links; ///< the (up to two) neighbours of each point
};

} // namespace

Contour traceZeroContour(const std::vector<double> &values, const std::function<double(double, double)> &f,
                         const ContourGrid &grid)
{
    return ContourTracer(values, f, grid).trace();
}

} // namespace fieldlab
