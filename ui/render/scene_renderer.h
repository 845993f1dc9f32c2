#pragma once
// Paints a scene, its field and its trajectories on any QPaintDevice through QPainter: the canvas
// on screen and the headless export share this code, so an export is the picture on screen.

#include "render/camera3d.h"
#include "render/curve_coincidence.h"
#include "render/render_input.h"
#include "render/view_transform.h"

#include <QColor>
#include <QMarginsF>
#include <QPainter>
#include <QRectF>

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>

namespace fieldlab {

class StrokeList;

class SceneRenderer {
public:
    explicit SceneRenderer(const RenderStyle &style = {});

    const RenderStyle &style() const { return m_style; }
    void setStyle(const RenderStyle &style) { m_style = style; }

    /// Draws everything into target (device pixels of the painter): the field layer, then the overlay.
    void paint(QPainter &painter, const QRectF &target, const RenderInput &input) const;
    /// The background: white, arrows or streamlines, drawn strokes. It depends on the field, the
    /// view, the size and the time only, so a canvas may keep it in an image between frames.
    void paintFieldLayer(QPainter &painter, const QRectF &target, const RenderInput &input) const;
    /// What moves: exact curves, trajectories, step markers, seeds, heads, then axes and legend;
    /// legendBox (if given) receives the legend's box (empty without a legend).
    void paintOverlay(QPainter &painter, const QRectF &target, const RenderInput &input, QRectF *legendBox = nullptr) const;
    /// The overlay in two parts, painted one after the other by paintOverlay, so that a canvas may
    /// keep the first in an image while a seed is hovered or dragged (LayerCache). The base: the
    /// phase curves, then the runs and exact curves of every seed but the highlighted one.
    /// coincident: runCoincidences of input.
    void paintOverlayBase(QPainter &painter, const QRectF &target, const RenderInput &input,
                          const std::vector<RunCoincidence> &coincident) const;
    /// The top: the highlighted seed's runs and exact curve (over the other seeds'), the equilibria,
    /// seeds, heads and marks, then axes, legend and labels.
    void paintOverlayTop(QPainter &painter, const QRectF &target, const RenderInput &input,
                         const std::vector<RunCoincidence> &coincident, QRectF *legendBox = nullptr) const;

    /// Runs (RenderInput::shownRunCount) beyond which curves are drawn 1 px wide (× scale) instead of lineWidth.
    static constexpr std::size_t kDenseRuns = 300;
    /// The pen width of a trajectory when runCount curves are drawn, in device pixels.
    double curveWidth(std::size_t runCount) const;

    /// The plot rectangle inside target, after the margins for title, ticks and labels.
    QRectF plotRect(const QRectF &target) const;
    /// The world ↔ pixel mapping of scene drawn into target: its plot rectangle, at equal scales
    /// where the scene is (ViewTransform::ofScene). The canvas maps the mouse with it.
    ViewTransform transform(const Scene &scene, const QRectF &target) const;
    /// Those margins (left, top, right, bottom) in device pixels: they grow with the style's scale.
    QMarginsF plotMargins() const;

    /// The box of the 3-D view (view3dActive scenes), [lo, hi] over view.3d's axes: the bounds of
    /// the runs that ended ok (of every run when none did, of the seeds when there is none), grown
    /// by 4 % on each side; a side of no width grows to ±(1e-6 |value| or 0.5). O(samples of all runs).
    static Box3d scanBox3d(const RenderInput &input);
    /// The box the 3-D view of input is drawn in: input.box3d when its maker worked it out, else
    /// scanBox3d(input).
    static Box3d box3d(const RenderInput &input);
    /// How many times scanBox3d has run in this process (tests: a hover or a click must not scan).
    static long box3dScans();
    /// The camera the 3-D view of input is drawn with in target: view.3d's angles and distance on
    /// box3d(input), in the plot rectangle. The canvas maps the mouse with it.
    Camera3d camera3d(const RenderInput &input, const QRectF &target) const;

    /// Where trajectory sample i of run lies in world coordinates of the drawn axes.
    static QPointF worldPoint(const Trajectory &trajectory, std::size_t i, const ViewDef &view);
    /// Particles up to which a particle scene draws every free one's path (more would hide a cloth).
    static constexpr int kTrailedParticles = 12;
    /// The pen of a particle's path in a run's colour: faint, thinner for a failed run.
    static QPen particleTrailPen(QColor color, bool failed, double scale);
    /// A particle run's state at time (NaN, or outside the samples: where it ended).
    static Vector particlesAt(const Trajectory &trajectory, double time);
    /// A particle scene's particles where they start (none when its definition cannot be built).
    static std::optional<Vector> particlesAtStart(const Scene &scene);
    /// The state at time t by linear interpolation between samples; false outside the samples.
    static bool stateAt(const Trajectory &trajectory, double t, Vector &out);

    /// The legend label of an integrator: "rk4  h = 0.1", "dopri5  tol 1e-07".
    static QString integratorLabel(const IntegratorDef &integrator);

    /// The dashed pen colour of nullcline k (0: f_i = 0, 1: f_j = 0): Paul Tol's wine and olive,
    /// colour-blind safe and apart from the integrators' Okabe–Ito palette and the arrows' viridis.
    static QColor nullclineColor(int k);
    /// The colours of the unstable and stable manifolds of saddles (thin, solid).
    static QColor manifoldColor(bool unstable);
    /// An equilibrium's marker: saddle ×, node circle (star node with rays, degenerate node with a bar),
    /// focus square, weak focus diamond, centre ring with a dot (dashed: linear centre, undecided),
    /// saddle-node half-filled circle, degenerate triangle; stable ones filled, unstable ones hollow.
    /// radius in device pixels.
    static void paintEquilibriumMarker(QPainter &p, const QPointF &centre, EquilibriumKind kind, double radius);
    /// The ink of curves of equilibria (drawn 5 px wide at scale 1).
    static QColor equilibriumCurveColor();
    /// The label beside a seed whose trajectory settles on a closed orbit: "T = 6.663".
    static QString periodLabel(double period);

private:
    void paintArrows(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    void paintStreamlines(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    void paintAxes(QPainter &p, const ViewTransform &view, const Scene &scene, const QStringList &names) const;
    /// The scene's title above the plot.
    void paintTitle(QPainter &p, const QRectF &plot, const Scene &scene) const;
    /// The 3-D view (scene_renderer_3d.cpp): the box with its ticks and axis names, every run in its
    /// method's colour with depth cues (fog; nearer also wider up to kDenseRuns runs), seeds and heads,
    /// the title and the legend. Drawn whole in the overlay's top (the box follows every run).
    void paint3d(QPainter &p, const QRectF &target, const RenderInput &input, const QStringList &names,
                 QRectF *legendBox) const;
    void paintBox3d(QPainter &p, const Camera3d &camera, const View3dDef &view, const QStringList &names) const;
    /// paint3d's curve of one point of a state (offset: where its x, y, z start) up to the animation time.
    using Curve3dPainter = std::function<void(const Trajectory &, const QPen &, std::size_t offset)>;
    /// A 3-D particle scene in the 3-D view: the grounds, each run's springs and particles at the
    /// animation time (pins dark), trails of up to 12 particles and their closed form, in the box.
    void paintParticles3d(QPainter &p, const Camera3d &camera, const RenderInput &input, const ParticlesDef &particles,
                          const Curve3dPainter &paintCurve) const;
    /// A ground's plane n·x = offset cut by the box: a translucent polygon.
    void paintGround3d(QPainter &p, const Camera3d &camera, const View3dDef &view, const GroundDef &ground) const;
    /// The trajectory up to `until` (NaN: all of it) and its first `vertices` points.
    void paintCurve(QPainter &p, const ViewTransform &view, const Trajectory &trajectory, double until,
                    const QPen &pen, int xComponent, int yComponent,
                    std::size_t vertices = std::numeric_limits<std::size_t>::max()) const;
    /// The same into out, to be painted later, in pieces of a few dozen points (a wide pen strokes
    /// short pieces faster than one long outline).
    static void traceCurve(StrokeList &out, const ViewTransform &view, const Trajectory &trajectory, double until,
                           const QPen &pen, int xComponent, int yComponent,
                           std::size_t vertices = std::numeric_limits<std::size_t>::max());
    /// Runs k of input whose seed is (highlighted true) or is not (false) the highlighted one, with
    /// their step markers, then those seeds' exact curves.
    void paintRuns(QPainter &p, const ViewTransform &view, const RenderInput &input,
                   const std::vector<RunCoincidence> &coincident, bool highlighted) const;
    /// Run k of input's curve (dashed: it lies on another run's) and step markers into out; width:
    /// curveWidth of the runs drawn.
    void traceRun(StrokeList &out, const ViewTransform &view, const RenderInput &input, std::size_t k, bool dashed,
                  double width) const;
    /// coincident: runCoincidences of input (a path on another run's is dashed).
    void paintParticles(QPainter &p, const ViewTransform &view, const RenderInput &input,
                        const std::vector<RunCoincidence> &coincident) const;
    /// Returns the legend's box (empty when there is no entry). A row whose runs lie on the exact
    /// curve or another row's says so (coincidenceNote).
    QRectF paintLegend(QPainter &p, const QRectF &plot, const RenderInput &input,
                       const std::vector<RunCoincidence> &coincident) const;
    /// Nullclines and manifolds, under the trajectories.
    void paintPhaseCurves(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    /// Equilibrium markers, over the trajectories.
    void paintPhaseMarkers(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    /// The labels on the plot, by one LabelPlacer: the marks' names, then "T = …" beside the seeds on
    /// closed orbits; inside the plot, off the legend's box, the markers and one another.
    void paintPlotLabels(QPainter &p, const ViewTransform &view, const RenderInput &input, const QRectF &legend) const;

    RenderStyle m_style;
};

/// The colour of a field magnitude, 0 ≤ u ≤ 1, on a perceptual (viridis-like) ramp.
QColor magnitudeColor(double u);

} // namespace fieldlab
