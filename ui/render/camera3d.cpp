#include "render/camera3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fieldlab {

namespace {

double dot3(const Point3 &a, const Point3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

constexpr double kRadiansPerDegree = std::numbers::pi / 180;

} // namespace

Camera3d::Camera3d(const Point3 &lo, const Point3 &hi, double yaw, double pitch, double distance, const QRectF &plot,
                   Projection projection)
    : m_lo(lo), m_hi(hi), m_distance(distance), m_plot(plot), m_projection(projection)
{
    const double psi = yaw * kRadiansPerDegree, theta = pitch * kRadiansPerDegree;
    const double cp = std::cos(psi), sp = std::sin(psi), ct = std::cos(theta), st = std::sin(theta);
    m_right = {cp, sp, 0};
    m_up = {-st * sp, st * cp, ct};
    m_toEye = {ct * sp, -ct * cp, st};
    const double r = 0.5 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    m_radius = r > 0 && std::isfinite(r) ? r : 1.0;
    const double d0 = kReferenceDistance;
    m_focal = kFill * 0.5 * std::min(plot.width(), plot.height()) * std::sqrt(d0 * d0 - 1);
}

Camera3d Camera3d::ofView(const View3dDef &view, const Point3 &lo, const Point3 &hi, const QRectF &plot)
{
    return Camera3d(lo, hi, view.yaw, view.pitch, view.distance, plot,
                    view.orthographic() ? Projection::Orthographic : Projection::Perspective);
}

Point3 Camera3d::centre() const
{
    return {0.5 * (m_lo[0] + m_hi[0]), 0.5 * (m_lo[1] + m_hi[1]), 0.5 * (m_lo[2] + m_hi[2])};
}

Point3 Camera3d::viewCoordinates(const Point3 &p) const
{
    const Point3 c = centre();
    const Point3 u{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    return {dot3(u, m_right), dot3(u, m_up), dot3(u, m_toEye)};
}

std::optional<double> Camera3d::eyeDistance(double z) const
{
    const double eye = m_distance * m_radius;
    const double d = m_projection == Projection::Perspective ? eye - z : eye;
    if (!(d > 1e-6 * eye))
        return std::nullopt;
    return d;
}

QPointF Camera3d::project(const Point3 &p) const
{
    const Point3 v = viewCoordinates(p);
    const std::optional<double> d = eyeDistance(v[2]);
    // At or behind the eye (a diverged run only: the box's sphere is in front of it).
    if (!d)
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    const QPointF m = m_plot.center();
    return {m.x() + m_focal * v[0] / *d, m.y() - m_focal * v[1] / *d};
}

double Camera3d::depth(const Point3 &p) const { return (viewCoordinates(p)[2] / m_radius + 1) / 2; }

Point3 Camera3d::unproject(const QPointF &pixel) const { return unproject(pixel, centre()); }

Point3 Camera3d::unproject(const QPointF &pixel, const Point3 &through) const
{
    double z = viewCoordinates(through)[2];
    std::optional<double> d = eyeDistance(z);
    if (!d) {
        z = 0; // at or behind the eye: no pixel shows that plane
        d = eyeDistance(0);
    }
    const Point3 c = centre();
    const QPointF m = m_plot.center();
    const double s = *d / m_focal; // world units per pixel at depth z
    const double dx = (pixel.x() - m.x()) * s, dy = (pixel.y() - m.y()) * s;
    return {c[0] + dx * m_right[0] - dy * m_up[0] + z * m_toEye[0], c[1] + dx * m_right[1] - dy * m_up[1] + z * m_toEye[1],
            c[2] + dx * m_right[2] - dy * m_up[2] + z * m_toEye[2]};
}

double Camera3d::pixelsPerUnit() const { return m_focal / (m_distance * m_radius); }

Point3 pointOf(const double *x, const std::array<int, 3> &axes)
{
    return {x[std::size_t(axes[0])], x[std::size_t(axes[1])], x[std::size_t(axes[2])]};
}

std::size_t widthNeeded(std::size_t offset, const std::array<int, 3> &axes)
{
    return offset + std::size_t(std::max({axes[0], axes[1], axes[2]})) + 1;
}

View3dDef rotated(const View3dDef &view, double dYaw, double dPitch)
{
    View3dDef out = view;
    out.yaw = std::remainder(view.yaw + dYaw, 360.0);
    if (out.yaw == -180)
        out.yaw = 180;
    out.pitch = std::clamp(view.pitch + dPitch, -90.0, 90.0);
    return out;
}

} // namespace fieldlab
