#include "fieldlab/drawn_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace fieldlab {

struct DrawnField::Grid {
    double x0 = 0, y0 = 0, spacing = 1;
    int nx = 0, ny = 0;
    std::vector<double> fx, fy; // node values, row-major (j * nx + i)
};

namespace {

struct Segment {
    double ax, ay, bx, by, tx, ty, length;
};

std::vector<Segment> segmentsOf(const DrawnFieldDef &def)
{
    std::vector<Segment> segments;
    for (const auto &stroke : def.strokes)
        for (std::size_t i = 1; i < stroke.size(); ++i) {
            const double dx = stroke[i][0] - stroke[i - 1][0], dy = stroke[i][1] - stroke[i - 1][1];
            const double length = std::hypot(dx, dy);
            if (!(length > 0) || !std::isfinite(length))
                continue; // repeated points carry no direction
            segments.push_back({stroke[i - 1][0], stroke[i - 1][1], stroke[i][0], stroke[i][1], dx / length,
                                dy / length, length});
        }
    return segments;
}

double distanceSquared(const Segment &s, double px, double py)
{
    const double u = std::clamp(((px - s.ax) * s.tx + (py - s.ay) * s.ty) / s.length, 0.0, 1.0);
    const double qx = s.ax + u * (s.bx - s.ax) - px, qy = s.ay + u * (s.by - s.ay) - py;
    return qx * qx + qy * qy;
}

} // namespace

DrawnField::DrawnField(const DrawnFieldDef &def) : m_def(def)
{
    auto grid = std::make_shared<Grid>();
    const std::vector<Segment> segments = segmentsOf(def);
    const double r = def.radius > 0 && std::isfinite(def.radius) ? def.radius : 0.5;
    m_def.radius = r;
    // (d/r)² and (3r)² must neither overflow nor vanish: beyond these a weight is 0/0 or ∞/∞.
    if (!(r >= 1e-150 && r <= 1e150))
        throw std::invalid_argument("drawn field: the radius is out of range (1e-150 to 1e150)");
    if (!segments.empty()) {
        double minX = segments[0].ax, maxX = minX, minY = segments[0].ay, maxY = minY;
        for (const Segment &s : segments) {
            minX = std::min({minX, s.ax, s.bx});
            maxX = std::max({maxX, s.ax, s.bx});
            minY = std::min({minY, s.ay, s.by});
            maxY = std::max({maxY, s.ay, s.by});
        }
        const double reach = 3 * r;
        minX -= reach;
        minY -= reach;
        maxX += reach;
        maxY += reach;
        if (!std::isfinite(maxX - minX) || !std::isfinite(maxY - minY))
            throw std::invalid_argument("drawn field: the strokes lie too far apart for a grid");
        double spacing = r / 8;
        spacing = std::max({spacing, (maxX - minX) / 509, (maxY - minY) / 509});
        // One more ring of nodes, beyond 3r of every stroke and so all zero: the field fades to 0
        // continuously where the grid ends, instead of stepping down from speed·e⁻⁹ there.
        minX -= spacing;
        minY -= spacing;
        maxX += spacing;
        maxY += spacing;
        grid->x0 = minX;
        grid->y0 = minY;
        grid->spacing = spacing;
        grid->nx = int(std::ceil((maxX - minX) / spacing)) + 1;
        grid->ny = int(std::ceil((maxY - minY) / spacing)) + 1;
        const std::size_t nodes = std::size_t(grid->nx) * std::size_t(grid->ny);
        std::vector<double> W(nodes, 0.0), Vx(nodes, 0.0), Vy(nodes, 0.0);
        // Each segment touches only the nodes within 3r of it.
        for (const Segment &s : segments) {
            const int i0 = std::max(0, int(std::floor((std::min(s.ax, s.bx) - reach - minX) / spacing)));
            const int i1 = std::min(grid->nx - 1, int(std::ceil((std::max(s.ax, s.bx) + reach - minX) / spacing)));
            const int j0 = std::max(0, int(std::floor((std::min(s.ay, s.by) - reach - minY) / spacing)));
            const int j1 = std::min(grid->ny - 1, int(std::ceil((std::max(s.ay, s.by) + reach - minY) / spacing)));
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    const double d2 = distanceSquared(s, minX + i * spacing, minY + j * spacing);
                    if (!(d2 <= reach * reach)) // NaN too
                        continue;
                    const double w = std::exp(-d2 / (r * r));
                    const std::size_t k = std::size_t(j) * std::size_t(grid->nx) + std::size_t(i);
                    W[k] += w;
                    Vx[k] += w * s.tx;
                    Vy[k] += w * s.ty;
                }
        }
        grid->fx.resize(nodes);
        grid->fy.resize(nodes);
        for (std::size_t k = 0; k < nodes; ++k) {
            const double scale = def.speed / std::max(W[k], 1.0);
            grid->fx[k] = Vx[k] * scale;
            grid->fy[k] = Vy[k] * scale;
        }
    }
    m_grid = std::move(grid);
}

void DrawnField::blend(double px, double py, double &fx, double &fy) const
{
    double W = 0, Vx = 0, Vy = 0;
    const double r = m_def.radius;
    for (const Segment &s : segmentsOf(m_def)) {
        const double d2 = distanceSquared(s, px, py);
        if (!(d2 <= 9 * r * r)) // NaN too (far from the strokes, px − ax overflows)
            continue;
        const double w = std::exp(-d2 / (r * r));
        W += w;
        Vx += w * s.tx;
        Vy += w * s.ty;
    }
    const double scale = m_def.speed / std::max(W, 1.0);
    fx = Vx * scale;
    fy = Vy * scale;
}

void DrawnField::evaluate(double, const Vector &x, Vector &dxdt) const
{
    const Grid &g = *m_grid;
    dxdt.setZero();
    if (g.nx < 2 || g.ny < 2)
        return;
    const double u = (x[0] - g.x0) / g.spacing, v = (x[1] - g.y0) / g.spacing;
    if (!(u >= 0 && v >= 0 && u <= g.nx - 1 && v <= g.ny - 1))
        return; // beyond 3r of every stroke (or NaN): no flow
    const int i = std::min(int(u), g.nx - 2), j = std::min(int(v), g.ny - 2);
    const double a = u - i, b = v - j;
    const std::size_t k = std::size_t(j) * std::size_t(g.nx) + std::size_t(i);
    const std::size_t up = k + std::size_t(g.nx);
    dxdt[0] = (1 - b) * ((1 - a) * g.fx[k] + a * g.fx[k + 1]) + b * ((1 - a) * g.fx[up] + a * g.fx[up + 1]);
    dxdt[1] = (1 - b) * ((1 - a) * g.fy[k] + a * g.fy[k + 1]) + b * ((1 - a) * g.fy[up] + a * g.fy[up + 1]);
}

void DrawnField::jacobian(double, const Vector &x, Matrix &J) const
{
    const Grid &g = *m_grid;
    J.setZero(2, 2);
    if (g.nx < 2 || g.ny < 2)
        return;
    const double u = (x[0] - g.x0) / g.spacing, v = (x[1] - g.y0) / g.spacing;
    if (!(u >= 0 && v >= 0 && u <= g.nx - 1 && v <= g.ny - 1))
        return;
    const int i = std::min(int(u), g.nx - 2), j = std::min(int(v), g.ny - 2);
    const double a = u - i, b = v - j;
    const std::size_t k = std::size_t(j) * std::size_t(g.nx) + std::size_t(i);
    const std::size_t up = k + std::size_t(g.nx);
    const std::vector<double> *components[2] = {&g.fx, &g.fy};
    for (int c = 0; c < 2; ++c) {
        const std::vector<double> &f = *components[c];
        J(c, 0) = ((1 - b) * (f[k + 1] - f[k]) + b * (f[up + 1] - f[up])) / g.spacing;
        J(c, 1) = ((1 - a) * (f[up] - f[k]) + a * (f[up + 1] - f[k + 1])) / g.spacing;
    }
}

} // namespace fieldlab
