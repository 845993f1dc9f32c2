#pragma once
// Paints a scene, its field and its trajectories on any QPaintDevice through QPainter: the canvas
// on screen and the headless export share this code, so an export is the picture on screen.

#include "render/render_input.h"
#include "render/view_transform.h"

#include <QColor>
#include <QPainter>
#include <QRectF>

namespace fieldlab {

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
    /// What moves: exact curves, trajectories, step markers, seeds, heads, then axes and legend.
    void paintOverlay(QPainter &painter, const QRectF &target, const RenderInput &input) const;

    /// Runs beyond which curves are drawn 1 px wide (× scale) instead of lineWidth.
    static constexpr std::size_t kDenseRuns = 300;
    /// The pen width of a trajectory when runCount curves are drawn, in device pixels.
    double curveWidth(std::size_t runCount) const;

    /// The plot rectangle inside target, after the margins for title, ticks and labels.
    QRectF plotRect(const QRectF &target) const;

    /// Where trajectory sample i of run lies in world coordinates of the drawn axes.
    static QPointF worldPoint(const Trajectory &trajectory, std::size_t i, const ViewDef &view);
    /// The state at time t by linear interpolation between samples; false outside the samples.
    static bool stateAt(const Trajectory &trajectory, double t, Vector &out);

    /// The legend label of an integrator: "rk4  h = 0.1", "dopri5  tol 1e-07".
    static QString integratorLabel(const IntegratorDef &integrator);

private:
    void paintArrows(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    void paintStreamlines(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    void paintAxes(QPainter &p, const ViewTransform &view, const Scene &scene, const QStringList &names) const;
    void paintCurve(QPainter &p, const ViewTransform &view, const Trajectory &trajectory, double until,
                    const QPen &pen, int xComponent, int yComponent) const;
    void paintParticles(QPainter &p, const ViewTransform &view, const RenderInput &input) const;
    void paintLegend(QPainter &p, const QRectF &plot, const RenderInput &input) const;

    RenderStyle m_style;
};

/// The colour of a field magnitude, 0 ≤ u ≤ 1, on a perceptual (viridis-like) ramp.
QColor magnitudeColor(double u);

} // namespace fieldlab
