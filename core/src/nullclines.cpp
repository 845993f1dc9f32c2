#include "fieldlab/nullclines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

void validate(const System &system, const NullclineDef &def)
{
    const int n = system.dimension();
    auto refuse = [](const std::string &what) { throw std::invalid_argument("nullclines: " + what); };
    if (n < 2)
        refuse("the field has " + std::to_string(n) + " component; nullclines need a plane (2 or more)");
    if (def.xIndex < 0 || def.xIndex >= n || def.yIndex < 0 || def.yIndex >= n || def.xIndex == def.yIndex)
        refuse("xIndex, yIndex: must be two different components from 0 to " + std::to_string(n - 1));
    if (!(std::isfinite(def.xMin) && std::isfinite(def.xMax) && def.xMax > def.xMin))
        refuse("xMin, xMax: must be finite with xMin < xMax");
    if (!(std::isfinite(def.yMin) && std::isfinite(def.yMax) && def.yMax > def.yMin))
        refuse("yMin, yMax: must be finite with yMin < yMax");
    if (def.gridX < 2 || def.gridX > 2000 || def.gridY < 2 || def.gridY > 2000
        || double(def.gridX) * def.gridY > 4e6)
        refuse("gridX, gridY: must be 2 to 2000 cells each and 4e6 in all, got " + std::to_string(def.gridX) +
               " × " + std::to_string(def.gridY));
    if (def.maxIterations < 1 || def.maxIterations > 1000)
        refuse("maxIterations: must be 1 to 1000, got " + std::to_string(def.maxIterations));
    if (!(def.jumpFraction > 0))
        refuse("jumpFraction: must be a positive number");
    if (def.held.size() != 0 && def.held.size() != n)
        refuse("held: has " + std::to_string(def.held.size()) + " components, the field has " + std::to_string(n));
}

/// f over the drawn plane: the held state with X_i, X_j replaced.
class PlaneField {
public:
    PlaneField(const System &system, const NullclineDef &def)
        : m_system(system), m_def(def),
          m_x(def.held.size() == system.dimension() ? def.held : Vector(Vector::Zero(system.dimension()))),
          m_f(system.dimension())
    {
    }

    const Vector &at(double u, double w)
    {
        m_x[m_def.xIndex] = u;
        m_x[m_def.yIndex] = w;
        m_system.evaluate(m_def.t, m_x, m_f);
        return m_f;
    }

private:
    const System &m_system;
    const NullclineDef &m_def;
    Vector m_x, m_f;
};

/// Marching squares for one component on the sampled grid.
class ContourTracer {
public:
    ContourTracer(PlaneField &field, const NullclineDef &def, int component, const std::vector<double> &values)
        : m_field(field), m_def(def), m_component(component), m_v(values), m_nx(def.gridX), m_ny(def.gridY),
          m_dx((def.xMax - def.xMin) / def.gridX), m_dy((def.yMax - def.yMin) / def.gridY)
    {
    }

    Nullcline trace()
    {
        Nullcline result;
        result.component = m_component;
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
    double xAt(int gx) const { return m_def.xMin + gx * m_dx; }
    double yAt(int gy) const { return m_def.yMin + gy * m_dy; }
    int horizontalEdge(int gx, int gy) const { return gy * m_nx + gx; }
    int verticalEdge(int gx, int gy) const { return (m_ny + 1) * m_nx + gy * (m_nx + 1) + gx; }

    /// The crossing on the edge from node a to node b (a sign change), found once per edge;
    /// -1 for a jump. Nodes with f = 0 count as positive, so a root at a node is found on its edges.
    int crossing(int edge, int ax, int ay, int bx, int by, int &jumps)
    {
        int &index = m_edgePoint[std::size_t(edge)];
        if (index != -1)
            return index;
        const double fa = value(ax, ay), fb = value(bx, by);
        const double x0 = xAt(ax), y0 = yAt(ay), ex = xAt(bx) - x0, ey = yAt(by) - y0;
        auto f = [&](double s) { return m_field.at(x0 + s * ex, y0 + s * ey)[m_component]; };
        // Illinois regula falsi on s ∈ [0, 1]: the bracket always holds the sign change.
        double lo = 0, hi = 1, flo = fa, fhi = fb, s = 0.5, fs = 0;
        int side = 0;
        for (int it = 0; it < m_def.maxIterations; ++it) {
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
        if (!(std::abs(fs) <= m_def.jumpFraction * std::max(std::abs(fa), std::abs(fb)))) {
            // Counted only inside the view, not in the padding ring of cells around it.
            const bool inView = std::min({ax, ay, bx, by}) >= 1 && std::max(ax, bx) <= m_nx - 1 &&
                                std::max(ay, by) <= m_ny - 1;
            jumps += inView;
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

    void cell(int gx, int gy, int &jumps)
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
            const double centre = m_field.at(xAt(gx) + 0.5 * m_dx, yAt(gy) + 0.5 * m_dy)[m_component];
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

    PlaneField &m_field;
    const NullclineDef &m_def;
    int m_component;
    const std::vector<double> &m_v;
    int m_nx, m_ny;
    double m_dx, m_dy;
    std::vector<int> m_edgePoint; ///< per edge: -1 not yet located, -2 a jump, else a point index
    std::vector<std::array<double, 2>> m_points;
    std::vector<std::array<int, 2>> m_links; ///< the (up to two) neighbours of each point
};

/// Marching squares for both components on def's grid, as it is.
std::array<Nullcline, 2> traceOnGrid(const System &system, const NullclineDef &def);

/// The parts of a branch inside the view (a branch of the padded grid may run past its border):
/// cut where a chord leaves or enters, at the border.
void clipToView(const Polyline &line, const NullclineDef &view, std::vector<Polyline> &out)
{
    using Point = std::array<double, 2>;
    const double slack = 1e-12 * std::max(view.xMax - view.xMin, view.yMax - view.yMin);
    auto inside = [&](const Point &p) {
        return p[0] >= view.xMin - slack && p[0] <= view.xMax + slack && p[1] >= view.yMin - slack &&
               p[1] <= view.yMax + slack;
    };
    // Where the chord from a (inside) to b (outside) meets the border.
    auto border = [&](const Point &a, const Point &b) {
        double s = 1;
        for (int k = 0; k < 2; ++k) {
            const double lo = k == 0 ? view.xMin : view.yMin, hi = k == 0 ? view.xMax : view.yMax;
            if (b[k] < lo)
                s = std::min(s, (lo - a[k]) / (b[k] - a[k]));
            if (b[k] > hi)
                s = std::min(s, (hi - a[k]) / (b[k] - a[k]));
        }
        return Point{std::clamp(a[0] + s * (b[0] - a[0]), view.xMin, view.xMax),
                     std::clamp(a[1] + s * (b[1] - a[1]), view.yMin, view.yMax)};
    };
    const std::size_t n = line.points.size();
    std::size_t first = 0;
    if (line.closed) {
        // A loop is cut open at a point outside, so no piece straddles its start.
        while (first < n && inside(line.points[first]))
            ++first;
        if (first == n) {
            out.push_back(line);
            return;
        }
    }
    const std::size_t count = line.closed ? n + 1 : n;
    Polyline piece;
    for (std::size_t k = 0; k < count; ++k) {
        const Point &p = line.points[(first + k) % n];
        if (inside(p)) {
            if (piece.points.empty() && k > 0)
                piece.points.push_back(border(p, line.points[(first + k - 1) % n]));
            // Within the slack of the border: on it (the padded grid's nodes are off by an ulp).
            piece.points.push_back({std::clamp(p[0], view.xMin, view.xMax), std::clamp(p[1], view.yMin, view.yMax)});
        } else if (!piece.points.empty()) {
            piece.points.push_back(border(piece.points.back(), p));
            out.push_back(std::move(piece));
            piece = Polyline{};
        }
    }
    if (piece.points.size() >= 2)
        out.push_back(std::move(piece));
}

} // namespace

std::array<Nullcline, 2> findNullclines(const System &system, const NullclineDef &def)
{
    validate(system, def);
    // One cell of padding all round: a nullcline on the view's border (x = 0 of a population
    // model viewed from 0) is a sign change of the padded grid, where the view alone sees f = 0
    // on one side only.
    const double cellX = (def.xMax - def.xMin) / def.gridX, cellY = (def.yMax - def.yMin) / def.gridY;
    NullclineDef grid = def;
    grid.xMin -= cellX;
    grid.xMax += cellX;
    grid.yMin -= cellY;
    grid.yMax += cellY;
    grid.gridX += 2;
    grid.gridY += 2;
    std::array<Nullcline, 2> padded = traceOnGrid(system, grid);
    std::array<Nullcline, 2> result;
    for (int c = 0; c < 2; ++c) {
        result[std::size_t(c)].component = padded[std::size_t(c)].component;
        result[std::size_t(c)].jumps = padded[std::size_t(c)].jumps;
        for (const Polyline &line : padded[std::size_t(c)].branches)
            clipToView(line, def, result[std::size_t(c)].branches);
    }
    return result;
}

namespace {

std::array<Nullcline, 2> traceOnGrid(const System &system, const NullclineDef &def)
{
    PlaneField field(system, def);
    const std::size_t nodes = std::size_t(def.gridX + 1) * std::size_t(def.gridY + 1);
    std::vector<double> values[2] = {std::vector<double>(nodes), std::vector<double>(nodes)};
    const double dx = (def.xMax - def.xMin) / def.gridX, dy = (def.yMax - def.yMin) / def.gridY;
    for (int gy = 0, k = 0; gy <= def.gridY; ++gy)
        for (int gx = 0; gx <= def.gridX; ++gx, ++k) {
            const Vector &f = field.at(def.xMin + gx * dx, def.yMin + gy * dy);
            values[0][std::size_t(k)] = f[def.xIndex];
            values[1][std::size_t(k)] = f[def.yIndex];
        }
    std::array<Nullcline, 2> result;
    result[0] = ContourTracer(field, def, def.xIndex, values[0]).trace();
    result[1] = ContourTracer(field, def, def.yIndex, values[1]).trace();
    return result;
}

} // namespace

} // namespace fieldlab
