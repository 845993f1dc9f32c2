#pragma once
// Which drawn curves lie on one another: a run under the exact curve or under another run looks
// like one curve, and the renderer marks it (an offset dash, "≈ exact" in the legend) instead of
// letting it vanish.

#include "render/render_input.h"
#include "render/view_transform.h"

#include <QPen>
#include <QPointF>
#include <QString>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace fieldlab {

/// Two curves coincide on screen when at least this share of their common samples are close.
constexpr double kCoincidentShare = 0.9;
/// Close: at most this many pixels apart (a 2 px stroke hides another within 1.5 px).
constexpr double kCoincidentPixels = 1.5;
/// Points each drawn curve is resampled to, evenly in time, before two are compared.
constexpr int kCoincidenceSamples = 256;

/// Whether polylines a and b (pixels) coincide on screen: at least `share` of a's points lie within
/// `tolerance` pixels of the polyline b, and of b's points of a (the distance to the nearest
/// piece: along the path, so a curve drawn over another a little ahead or behind in time still
/// hides it). A non-finite point (outside a run's span) is never close; an empty curve coincides
/// with nothing. A curve that follows the other over only part of its length does not coincide.
bool curvesCoincide(const std::vector<QPointF> &a, const std::vector<QPointF> &b, double tolerance = kCoincidentPixels,
                    double share = kCoincidentShare);

/// The pixels of components (xc, yc) of trajectory at each of times (linear between samples, as
/// the curve is drawn); NaN where a time is outside the trajectory or the point is undrawable.
std::vector<QPointF> pixelsAt(const ViewTransform &view, const Trajectory &trajectory, const std::vector<double> &times,
                              int xc, int yc);

/// What run k of a RenderInput lies on.
struct RunCoincidence {
    bool exact = false; ///< on its seed's exact or reference curve
    int under = -1;     ///< the index of an earlier run of the same seed it covers (drawn over it), or −1
};

/// For every run of input: whether it coincides with its seed's exact curve and with an earlier run
/// of its seed (the one it would hide, being drawn after it). Plane scenes compare the drawn axes,
/// particle scenes every free particle's path. Failed runs (drawn thin, stopped) and scenes of more
/// than `maxRuns` runs (RenderInput::shownRunCount: one thin curve each) are not compared: all false.
std::vector<RunCoincidence> runCoincidences(const ViewTransform &view, const RenderInput &input, std::size_t maxRuns);

/// runCoincidences with its comparisons kept: two curves are compared once for as long as the view,
/// the plot and the scene's drawn components stay, whatever else is repainted (dragging one seed
/// compares only that seed's curves again). Curves are known by their ids (RenderRun::id,
/// RenderInput::exactIds); a curve of id 0 is compared every time.
class CoincidenceCache {
public:
    /// The same result as runCoincidences(view, input, maxRuns).
    std::vector<RunCoincidence> find(const ViewTransform &view, const RenderInput &input, std::size_t maxRuns);
    /// Comparisons made by the last find() (tests and benchmarks count what was reused).
    int compared() const { return m_compared; }

private:
    std::vector<double> m_key; ///< what every comparison depends on besides the two curves
    std::map<std::pair<std::uint64_t, std::uint64_t>, bool> m_pairs;
    int m_compared = 0;
};

/// A solid pen made dashed, 3 widths on and 3 off, so that the curve it covers shows through its
/// gaps; a pen already dashed (a second row of a method) keeps its own pattern.
void dashOverCoincident(QPen &pen);

/// What integrator row `integrator`'s legend entry says about where its runs lie.
struct CoincidenceNote {
    QString text;        ///< "≈ exact", "≈ reference", "≈ rk4  h = 0.1", or empty
    bool dashed = false; ///< its curves are drawn with dashOverCoincident (they cover another run)
};
/// The note of row `integrator`: "≈ exact" (or "≈ reference") when every compared run of it lies on
/// its exact curve, else "≈ <other row>" when every one lies on a run of the same other row.
CoincidenceNote coincidenceNote(const RenderInput &input, const std::vector<RunCoincidence> &coincident,
                                std::size_t integrator);

} // namespace fieldlab
