#include "fieldlab/contour.h"

#include <algorithm>
#include <cmath>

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
