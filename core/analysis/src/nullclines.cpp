#include "fieldlab/nullclines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldlab {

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

/// The zero sets of f_i and f_j on def's grid, as it is.
std::array<Contour, 2> traceOnGrid(const System &system, const NullclineDef &def);

/// Whether p lies in the view, to within rounding (the padded grid's nodes are off by an ulp).
bool inView(const std::array<double, 2> &p, const NullclineDef &view)
{
    const double slack = 1e-12 * std::max(view.xMax - view.xMin, view.yMax - view.yMin);
    return p[0] >= view.xMin - slack && p[0] <= view.xMax + slack && p[1] >= view.yMin - slack &&
           p[1] <= view.yMax + slack;
}

/// The parts of a branch inside the view (a branch of the padded grid may run past its border):
/// cut where a chord leaves or enters, at the border.
void clipToView(const Polyline &line, const NullclineDef &view, std::vector<Polyline> &out)
{
    using Point = std::array<double, 2>;
    auto inside = [&](const Point &p) { return inView(p, view); };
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
            // Within the slack of the border: on it.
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
    const std::array<Contour, 2> padded = traceOnGrid(system, grid);
    std::array<Nullcline, 2> result;
    for (std::size_t c = 0; c < 2; ++c) {
        result[c].component = c == 0 ? def.xIndex : def.yIndex;
        for (const auto &p : padded[c].jumps) // counted in the view, not in its padding
            result[c].jumps += inView(p, def);
        for (const Polyline &line : padded[c].branches)
            clipToView(line, def, result[c].branches);
    }
    return result;
}

namespace {

std::array<Contour, 2> traceOnGrid(const System &system, const NullclineDef &def)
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
    ContourGrid grid{def.xMin, def.xMax, def.yMin, def.yMax, def.gridX, def.gridY, def.maxIterations, def.jumpFraction};
    std::array<Contour, 2> result;
    for (int c = 0; c < 2; ++c) {
        const int component = c == 0 ? def.xIndex : def.yIndex;
        result[std::size_t(c)] = traceZeroContour(values[c], [&](double u, double w) { return field.at(u, w)[component]; }, grid);
    }
    return result;
}

} // namespace

} // namespace fieldlab
