#pragma once
// The orbit camera of the 3-D view (view.3d): three state components along the edges of a box,
// seen from a yaw, a pitch and a distance, projected onto the plot at equal scales on the three
// axes (a cube looks like a cube, at any size of the picture). Angles in degrees, as in the scene
// file and on the command line.

#include "fieldlab/scene.h"

#include <QPointF>
#include <QRectF>

#include <array>
#include <cstddef>
#include <optional>

namespace fieldlab {

using Point3 = std::array<double, 3>;
/// The 3-D view's box [lo, hi] over view.3d's three components.
using Box3d = std::array<Point3, 2>;

class Camera3d {
public:
    enum class Projection { Perspective, Orthographic };

    /// The distance at which the box's sphere fills kFill of the plot's short side in perspective.
    static constexpr double kReferenceDistance = 3.0;
    /// The share of the short half-side the sphere takes at kReferenceDistance (room for the labels).
    static constexpr double kFill = 0.9;

    /// The box [lo, hi] (world units of the three drawn components) seen from yaw and pitch
    /// (degrees) at distance (half-diagonals of the box) into plot.
    Camera3d(const Point3 &lo, const Point3 &hi, double yaw, double pitch, double distance, const QRectF &plot,
             Projection projection = Projection::Perspective);
    /// The camera of a scene's view.3d on the box [lo, hi], in its projection (perspective unless
    /// it says orthographic).
    static Camera3d ofView(const View3dDef &view, const Point3 &lo, const Point3 &hi, const QRectF &plot);

    /// Where a world point lands: u = p − c (c the box's centre), camera coordinates
    /// x = u·r, y = u·υ, z = u·e; perspective: pixel = m + f (x, −y) / (D R − z),
    /// orthographic: pixel = m + f (x, −y) / (D R), with m the plot's centre, R the half-diagonal
    /// and f = kFill · min(W, H)/2 · √(D0² − 1), D0 = kReferenceDistance (the sphere's angular radius
    /// at D0 is asin(1/D0), whose tangent is 1/√(D0² − 1)). NaN for a point at or behind the eye.
    QPointF project(const Point3 &p) const;
    /// Depth cue of a world point: (z/R + 1)/2, 1 on the sphere's side toward the eye, 0 at the back
    /// (unclamped outside the sphere).
    double depth(const Point3 &p) const;
    /// The world point under a pixel on the plane through the box's centre perpendicular to the view
    /// direction (z = 0, where both projections have the scale f/(D R)):
    /// p = c + (Δx r − Δy υ) D R / f, Δ the pixel's offset from the plot's centre.
    Point3 unproject(const QPointF &pixel) const;
    /// The world point under a pixel on the plane through `through` perpendicular to the view
    /// direction (a dragged point keeps its depth z = (through − c)·e): p = c + (Δx r − Δy υ) d/f + z e,
    /// d = D R − z in perspective and D R orthographic (the centre's plane when through is at or
    /// behind the eye).
    Point3 unproject(const QPointF &pixel, const Point3 &through) const;
    /// Pixels per world unit on the plane z = 0: f / (D R), the same along every axis.
    double pixelsPerUnit() const;

    /// Screen right r = (cos ψ, sin ψ, 0), up υ = (−sin θ sin ψ, sin θ cos ψ, cos θ) and toward the
    /// eye e = r × υ = (cos θ sin ψ, −cos θ cos ψ, sin θ), ψ the yaw and θ the pitch: at ψ = θ = 0 the
    /// eye looks along +j with i to the right and k up; θ = 90° looks down k (i right, j up); ψ = 90°
    /// looks along −i (j right, k up).
    const Point3 &right() const { return m_right; }
    const Point3 &up() const { return m_up; }
    const Point3 &toEye() const { return m_toEye; }
    const Point3 &lo() const { return m_lo; }
    const Point3 &hi() const { return m_hi; }
    Point3 centre() const;
    /// The half-diagonal R of the box (1 for an empty box).
    double radius() const { return m_radius; }
    const QRectF &plot() const { return m_plot; }
    Projection projection() const { return m_projection; }

private:
    /// p in camera coordinates: (u·r, u·υ, u·e), u = p − c.
    Point3 viewCoordinates(const Point3 &p) const;
    /// The distance from the eye at which depth z is seen: D R − z in perspective, D R
    /// orthographic; nothing at or behind the eye (no pixel shows that depth).
    std::optional<double> eyeDistance(double z) const;

    Point3 m_lo, m_hi;
    Point3 m_right{}, m_up{}, m_toEye{};
    double m_radius = 1, m_distance = kReferenceDistance, m_focal = 1;
    QRectF m_plot;
    Projection m_projection;
};

/// The point of a state x drawn on the 3-D view: x at view.3d's three axes.
Point3 pointOf(const double *x, const std::array<int, 3> &axes);

/// How many components a state needs for the view to read the point at `offset`: its last axis
/// is x[offset + max(axes)].
std::size_t widthNeeded(std::size_t offset, const std::array<int, 3> &axes);

/// The camera for a view.3d after a rotation by (dYaw, dPitch) degrees, the pitch kept in
/// [−90, 90] and the yaw in (−180, 180]: what a drag does.
View3dDef rotated(const View3dDef &view, double dYaw, double dPitch);

} // namespace fieldlab
