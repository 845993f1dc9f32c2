#pragma once
// The phase plane: the field, the seeds and every integrator's trajectory, drawn by SceneRenderer.

#include "render/layer_cache.h"
#include "render/scene_renderer.h"
#include "widgets/compute_engine.h"

#include <QImage>
#include <QWidget>

#include <memory>
#include <optional>

namespace fieldlab {

class CanvasWidget : public QWidget {
    Q_OBJECT

public:
    enum class Mode { PlaceSeeds, Pan, DrawField, EraseStrokes };

    explicit CanvasWidget(QWidget *parent = nullptr);

    void setScene(const Scene *scene, const System *field);
    void setEngine(const ComputeEngine *engine);
    /// The phase-plane layers drawn over the field (PhaseAnalysis::portrait(); may be null).
    void setPhasePortrait(const PhasePortrait *portrait);
    const PhasePortrait *phasePortrait() const { return m_phase; }
    void setTime(double time);
    double time() const { return m_time; }
    /// Flow mode's tracers, drawn under the trajectories (RenderInput::flows; empty: none).
    void setFlows(const std::vector<const TracerFlow *> &flows);
    /// The flows drawn (tests: View ▸ Flow put them here).
    const std::vector<const TracerFlow *> &flows() const { return m_flows; }
    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    void setRenderStyle(const RenderStyle &style);
    const RenderStyle &renderStyle() const { return m_renderer.style(); }

    /// The plot rectangle's size in widget pixels (the canvas without the axes' margins).
    QSizeF plotSize() const;
    /// The legend's box as last painted, relative to the plot's upper right corner (it stays there
    /// at any size); empty without a legend.
    const QRectF &legendFromCorner() const { return m_legendFromCorner; }
    /// What the last paint redrew of its kept layers (tests and benchmarks).
    const LayerCache::Redrawn &redrawn() const { return m_layers.redrawn(); }
    /// World coordinates of a widget position, and back.
    QPointF toWorld(const QPointF &pixel) const;
    QPointF toPixel(const QPointF &world) const;
    /// Whether the scene is drawn in 3-D (view3dActive): drag rotates, the wheel moves the camera,
    /// 0 resets it, 1, 2 and 3 look at the i–j, i–k and j–k planes, O switches perspective and
    /// orthographic projection, a click places a seed.
    bool is3d() const;
    /// The camera the 3-D view is drawn with at this size (is3d() only).
    Camera3d camera3d() const;
    /// The seed under a widget position (within 10 px), or −1.
    int seedAt(const QPointF &pixel) const;
    /// The shown equilibrium under a widget position (within 10 px), or −1.
    int equilibriumAt(const QPointF &pixel) const;
    /// The tooltip at a widget position: an equilibrium's kind and eigenvalues, or "".
    QString toolTipAt(const QPointF &pixel) const;

signals:
    void seedAddRequested(const QPointF &world);
    /// A click on the 3-D view: a seed at `point` (the components of view.3d's axes) on the plane
    /// through the view's centre perpendicular to the view direction.
    void seedAdd3dRequested(const Point3 &point);
    void seedMoveRequested(int seed, const QPointF &world, bool finished);
    /// A seed dragged on the 3-D view: to `point` (view.3d's axes' components) under the cursor on
    /// the plane through the seed perpendicular to the view direction, as the press saw them (the
    /// seed keeps its depth).
    void seedMove3dRequested(int seed, const Point3 &point, bool finished);
    void seedRemoveRequested(int seed);
    void viewChangeRequested(const ViewDef &view);
    void strokeDrawn(const std::vector<std::array<double, 2>> &stroke, bool finished);
    void strokeEraseRequested(const QPointF &world);
    void hovered(const QString &readout);
    /// Seed j was clicked, dragged, added or hovered: the one the time series follows.
    void seedSelected(int seed);
    /// The shown equilibrium k (of the phase portrait's list) was hovered: the Jacobian view's point.
    void equilibriumSelected(int equilibrium);
    /// The animation time changed (NaN: whole trajectories are drawn).
    void timeChanged(double time);
    /// The plot's size changed (a resize, or presentation mode's margins): at equal scales the
    /// region shown changed with it.
    void plotResized();

protected:
    bool event(QEvent *event) override;
    void changeEvent(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    ViewTransform transform() const;
    RenderInput renderInput() const;
    /// The 3-D view's curves aliased while a drag turns the camera (RenderStyle::draft).
    void setDraft(bool draft);
    /// The scene's view with view.3d replaced (a rotation, a zoom, a snap): viewChangeRequested.
    void requestView3d(const View3dDef &view);
    void updateHover(const QPointF &pixel);
    /// The status bar's read-out at a widget position: the world point and f there ("" off the
    /// plot). On the 3-D view: point3d (a dragged seed's, on its own plane) or else the point under
    /// the cursor on the plane through the view's centre.
    void readOut(const QPointF &pixel, const std::optional<Point3> &point3d = std::nullopt);
    /// Something the picture depends on that its input does not show changed: the layers are redrawn.
    void invalidatePicture();

    const Scene *m_scene = nullptr;
    const System *m_field = nullptr;
    const ComputeEngine *m_engine = nullptr;
    const PhasePortrait *m_phase = nullptr;
    SceneRenderer m_renderer;
    QRectF m_legendFromCorner;
    /// The field layer, the curves and the whole picture, kept between paints.
    LayerCache m_layers;
    std::uint64_t m_revision = 0; ///< bumped by invalidatePicture()
    double m_time = std::numeric_limits<double>::quiet_NaN();
    std::vector<const TracerFlow *> m_flows;
    Mode m_mode = Mode::PlaceSeeds;
    int m_dragSeed = -1, m_hoverSeed = -1;
    int m_hoverEquilibrium = -1; ///< the shown equilibrium under the mouse, −1 for none
    bool m_dragMoved = false; ///< the dragged seed has moved since the press
    bool m_panning = false;
    bool m_rotating = false; ///< a left drag on the 3-D view; a press released where it began places a seed
    QPointF m_rotateLast, m_rotateStart;
    /// The camera at the press of a seed's drag on the 3-D view, and the seed's point then: the drag
    /// stays on the plane through that point facing the camera (the seed keeps its depth) while
    /// the runs (and with them the box) are recomputed under it.
    std::optional<Camera3d> m_dragCamera;
    Point3 m_dragThrough{};
    QPointF m_panStart;
    ViewDef m_panView;
    std::vector<std::array<double, 2>> m_stroke;
};

} // namespace fieldlab
