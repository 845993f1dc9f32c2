#pragma once
// Streamlines: curves tangent to a field, traced by arc length in the picture's own units. They
// show its direction only (its speed is divided out), between the arrows of the field.

#include "fieldlab/system.h"

#include <array>
#include <memory>
#include <vector>

namespace fieldlab {

struct StreamlineDef {
    std::array<int, 2> axes{0, 1};       ///< the state components drawn, (x, y)
    /// World units per unit of arc length along each drawn axis, > 0: a view's world units per
    /// pixel, so that a step is so many pixels on screen whatever the axes' units.
    std::array<double, 2> unit{1, 1};
    double step = 2;                     ///< arc length of one rk4 step, in those units (2: two pixels)
    int maxSteps = 60;                   ///< steps in each direction at most
    double t = 0;                        ///< the time at which a non-autonomous field is frozen, s
    std::array<double, 2> xRange{-1, 1}; ///< the line ends on leaving [x0, x1] × [y0, y1] (world units)
    std::array<double, 2> yRange{-1, 1};
};

/// Traces streamlines of one field under one definition, reusing one rk4 stepper and its buffers
/// for every line (a picture traces hundreds). field and def must outlive it.
class StreamlineTracer {
public:
    StreamlineTracer(const System &field, const StreamlineDef &def);
    ~StreamlineTracer();

    /// The streamline through start (a whole state: the drawn components are the ones that move in
    /// a plane field), followed forward (direction +1) or backward (−1) along the unit-speed field
    /// dX/ds = f(X, t)/‖f‖, ‖f‖ = hypot(f_x / unit_x, f_y / unit_y), by the registry's rk4 at
    /// ds = step. The drawn components of each point from start on; the line ends before a point
    /// where f vanishes or is not finite, before the first point outside the box, or after
    /// maxSteps. Empty when start, the axes or the step do not fit.
    std::vector<std::array<double, 2>> trace(const Vector &start, double direction);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// One streamline: StreamlineTracer(field, def).trace(start, direction).
std::vector<std::array<double, 2>> traceStreamline(const System &field, const Vector &start, double direction,
                                                   const StreamlineDef &def);

} // namespace fieldlab
