#include "widgets/canvas_widget.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// The index of the nearest of count points (pixelOf(i): its pixel, or none) within radius of
/// pixel, or −1.
template <class PixelOf> int nearestWithin(std::size_t count, const QPointF &pixel, double radius, PixelOf pixelOf)
{
    int best = -1;
    for (std::size_t i = 0; i < count; ++i)
        if (const std::optional<QPointF> p = pixelOf(i)) {
            const double d = std::hypot(p->x() - pixel.x(), p->y() - pixel.y());
            if (d <= radius) {
                radius = d;
                best = int(i);
            }
        }
    return best;
}

} // namespace

CanvasWidget::CanvasWidget(QWidget *parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::CrossCursor);
}

void CanvasWidget::setScene(const Scene *scene, const System *field)
{
    m_scene = scene;
    m_field = field;
    invalidatePicture(); // a new field may sit at the old one's address
    update();
}

void CanvasWidget::setEngine(const ComputeEngine *engine) { m_engine = engine; }

void CanvasWidget::setPhasePortrait(const PhasePortrait *portrait)
{
    m_phase = portrait;
    invalidatePicture(); // a new portrait may sit at the old one's address
    update();
}

void CanvasWidget::setTime(double time)
{
    m_time = time;
    emit timeChanged(time);
    update();
}

void CanvasWidget::setFlows(const std::vector<const TracerFlow *> &flows)
{
    m_flows = flows;
    update();
}

void CanvasWidget::setMode(Mode mode)
{
    m_mode = mode;
    setCursor(mode == Mode::Pan ? Qt::OpenHandCursor : Qt::CrossCursor);
}

void CanvasWidget::setRenderStyle(const RenderStyle &style)
{
    m_renderer.setStyle(style);
    invalidatePicture();
    update();
    emit plotResized(); // the margins grow with the style's scale
}

void CanvasWidget::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    emit plotResized();
}

QSizeF CanvasWidget::plotSize() const { return m_renderer.plotRect(QRectF(rect())).size(); }

void CanvasWidget::invalidatePicture() { ++m_revision; }

void CanvasWidget::changeEvent(QEvent *event)
{
    // The axes' and legend's text: the widget's font and the language.
    if (event->type() == QEvent::FontChange || event->type() == QEvent::LanguageChange ||
        event->type() == QEvent::LocaleChange || event->type() == QEvent::PaletteChange ||
        event->type() == QEvent::StyleChange) {
        invalidatePicture();
        update();
    }
    QWidget::changeEvent(event);
}

ViewTransform CanvasWidget::transform() const
{
    return m_scene != nullptr ? m_renderer.transform(*m_scene, QRectF(rect()))
                              : ViewTransform(ViewDef{}, m_renderer.plotRect(QRectF(rect())));
}

QPointF CanvasWidget::toWorld(const QPointF &pixel) const { return transform().toWorld(pixel); }
QPointF CanvasWidget::toPixel(const QPointF &world) const { return transform().toPixel(world.x(), world.y()); }

bool CanvasWidget::is3d() const { return m_scene != nullptr && view3dActive(*m_scene); }

RenderInput CanvasWidget::renderInput() const
{
    RenderInput input;
    if (m_engine != nullptr && m_scene != nullptr) {
        input = m_engine->renderInput(*m_scene, m_field, m_time);
    } else {
        input.scene = m_scene;
        input.field = m_field;
        input.time = m_time;
    }
    return input;
}

Camera3d CanvasWidget::camera3d() const { return m_renderer.camera3d(renderInput(), QRectF(rect())); }

void CanvasWidget::setDraft(bool draft)
{
    if (m_renderer.style().draft == draft)
        return;
    RenderStyle style = m_renderer.style();
    style.draft = draft;
    m_renderer.setStyle(style);
    update();
}

void CanvasWidget::requestView3d(const View3dDef &view3d)
{
    ViewDef view = m_scene->view;
    view.view3d = view3d;
    emit viewChangeRequested(view);
}

int CanvasWidget::seedAt(const QPointF &pixel) const
{
    if (m_scene == nullptr)
        return -1;
    if (is3d()) {
        const Camera3d camera = camera3d();
        const auto &a = m_scene->view.view3d->axes;
        return nearestWithin(m_scene->seeds.size(), pixel, 10.0 * m_renderer.style().scale, [&](std::size_t j) {
            const auto &seed = m_scene->seeds[j];
            return seed.size() >= widthNeeded(0, a) ? std::optional<QPointF>(camera.project(pointOf(seed.data(), a)))
                                                    : std::nullopt;
        });
    }
    const ViewTransform view = transform();
    const int xc = m_scene->view.axes[0], yc = m_scene->view.axes[1];
    return nearestWithin(m_scene->seeds.size(), pixel, 10.0 * m_renderer.style().scale, [&](std::size_t j) {
        const auto &seed = m_scene->seeds[j];
        return int(seed.size()) > std::max(xc, yc)
                   ? std::optional<QPointF>(view.toPixel(seed[std::size_t(xc)], seed[std::size_t(yc)]))
                   : std::nullopt;
    });
}

int CanvasWidget::equilibriumAt(const QPointF &pixel) const
{
    if (m_scene == nullptr || m_phase == nullptr || !m_scene->show.equilibria || is3d())
        return -1;
    const ViewTransform view = transform();
    const int xc = m_scene->view.axes[0], yc = m_scene->view.axes[1];
    return nearestWithin(m_phase->equilibria.size(), pixel, 10.0 * m_renderer.style().scale, [&](std::size_t k) {
        const Vector &x = m_phase->equilibria[k].x;
        return x.size() > std::max(xc, yc) && view.drawable(x[xc], x[yc])
                   ? std::optional<QPointF>(view.toPixel(x[xc], x[yc]))
                   : std::nullopt;
    });
}

QString CanvasWidget::toolTipAt(const QPointF &pixel) const
{
    const int k = equilibriumAt(pixel);
    if (k < 0)
        return {};
    const Equilibrium &e = m_phase->equilibria[std::size_t(k)];
    QStringList at;
    for (Eigen::Index i = 0; i < e.x.size(); ++i)
        at << QString::number(e.x[i], 'g', 4);
    return tr("%1\nat (%2)", "an equilibrium's kind and where it is").arg(QString::fromStdString(describeEquilibrium(e)), at.join(QStringLiteral(", ")));
}

bool CanvasWidget::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty()) {
            QToolTip::hideText();
            event->ignore();
        } else {
            QToolTip::showText(help->globalPos(), text, this);
        }
        return true;
    }
    return QWidget::event(event);
}

void CanvasWidget::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    RenderInput input = renderInput();
    input.highlightedSeed = m_dragSeed >= 0 ? m_dragSeed : m_hoverSeed;
    input.phase = m_phase;
    input.flows = m_flows;
    // The layers are kept in images: a repaint with nothing changed is one copy, dragging a seed
    // repaints its curves over the others', scrubbing keeps the field.
    QRectF legend;
    const double ratio = devicePixelRatioF();
    m_layers.paint(painter, (QSizeF(size()) * ratio).toSize(), ratio, QRectF(rect()), m_renderer, input, m_revision, &legend);
    m_legendFromCorner = legend.isEmpty() ? QRectF() : legend.translated(-m_renderer.plotRect(QRectF(rect())).topRight());
    if (!m_stroke.empty()) {
        const ViewTransform view = transform();
        QPolygonF line;
        for (const auto &p : m_stroke)
            line << view.toPixel(p[0], p[1]);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(QColor(230, 159, 0), 3 * m_renderer.style().scale, Qt::SolidLine, Qt::RoundCap));
        painter.drawPolyline(line);
    }
}

void CanvasWidget::mousePressEvent(QMouseEvent *event)
{
    if (m_scene == nullptr)
        return;
    const QPointF pos = event->position();
    const bool inPlot = m_renderer.plotRect(QRectF(rect())).contains(pos);
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_mode == Mode::Pan)) {
        m_panning = true;
        m_panStart = pos;
        m_panView = m_scene->view;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (!inPlot)
        return;
    if (is3d() && event->button() == Qt::LeftButton) {
        // A press on a seed drags it (on its plane facing the camera); anywhere else it turns the camera.
        const int seed = m_mode == Mode::PlaceSeeds ? seedAt(pos) : -1;
        if (seed >= 0) {
            m_dragSeed = seed;
            m_dragMoved = false;
            m_dragCamera = camera3d();
            // seedAt found it, so it has view.3d's components.
            m_dragThrough = pointOf(m_scene->seeds[std::size_t(seed)].data(), m_scene->view.view3d->axes);
            emit seedSelected(seed);
            return;
        }
        m_rotating = true;
        m_rotateStart = m_rotateLast = pos;
        return;
    }
    if (event->button() == Qt::RightButton) {
        const int seed = seedAt(pos);
        if (seed >= 0)
            emit seedRemoveRequested(seed);
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    switch (m_mode) {
    case Mode::PlaceSeeds: {
        const int seed = seedAt(pos);
        m_dragMoved = false;
        if (seed >= 0) {
            m_dragSeed = seed;
        } else {
            // The window adds the seed at once (a direct connection): it is the last one, if it was.
            const std::size_t before = m_scene->seeds.size();
            emit seedAddRequested(toWorld(pos));
            m_dragSeed = m_scene->seeds.size() > before ? int(before) : -1;
        }
        if (m_dragSeed >= 0)
            emit seedSelected(m_dragSeed);
        break;
    }
    case Mode::DrawField: {
        const QPointF w = toWorld(pos);
        m_stroke = {{w.x(), w.y()}};
        break;
    }
    case Mode::EraseStrokes:
        emit strokeEraseRequested(toWorld(pos));
        break;
    case Mode::Pan:
        break;
    }
}

void CanvasWidget::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (m_rotating && is3d() && (event->buttons() & Qt::LeftButton)) {
        // 0.4° a pixel: across a 900 px canvas, a full turn.
        const QPointF d = pos - m_rotateLast;
        m_rotateLast = pos;
        setDraft(true);
        requestView3d(rotated(*m_scene->view.view3d, -0.4 * d.x(), 0.4 * d.y()));
        return;
    }
    if (m_panning && m_scene != nullptr) {
        // The view as it was at the press, drawn as the scene is (equal scales or not).
        const ViewTransform startView(m_panView, m_renderer.plotRect(QRectF(rect())), equalScales(*m_scene));
        const QPointF a = startView.toWorld(m_panStart), b = startView.toWorld(pos);
        ViewDef view = m_panView;
        if (!view.logScale[0]) {
            view.x[0] -= b.x() - a.x();
            view.x[1] -= b.x() - a.x();
        }
        if (!view.logScale[1]) {
            view.y[0] -= b.y() - a.y();
            view.y[1] -= b.y() - a.y();
        }
        emit viewChangeRequested(view);
        return;
    }
    if (m_dragCamera && m_dragSeed >= 0 && (event->buttons() & Qt::LeftButton) && m_scene != nullptr &&
        m_dragSeed < int(m_scene->seeds.size())) {
        m_dragMoved = true;
        const Point3 point = m_dragCamera->unproject(pos, m_dragThrough);
        emit seedMove3dRequested(m_dragSeed, point, false);
        readOut(pos, point); // the seed's point on its own plane, as the status bar follows a seed dragged in the plane
        return;
    }
    if (m_dragSeed >= 0 && (event->buttons() & Qt::LeftButton) && m_scene != nullptr &&
        m_dragSeed < int(m_scene->seeds.size())) {
        m_dragMoved = true;
        emit seedMoveRequested(m_dragSeed, toWorld(pos), false);
        readOut(pos); // the status bar follows the dragged seed, as it follows the cursor
        return;
    }
    if (!m_stroke.empty() && (event->buttons() & Qt::LeftButton)) {
        const QPointF w = toWorld(pos);
        const QPointF last = toPixel(QPointF(m_stroke.back()[0], m_stroke.back()[1]));
        if (std::hypot(last.x() - pos.x(), last.y() - pos.y()) >= 6) {
            m_stroke.push_back({w.x(), w.y()});
            emit strokeDrawn(m_stroke, false);
            update();
        }
        return;
    }
    updateHover(pos);
}

void CanvasWidget::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_rotating) {
        m_rotating = false;
        setDraft(false); // the turned picture antialiased again
        // A click that did not turn the view places a seed where it points, on the centre's plane.
        const QPointF moved = event->position() - m_rotateStart;
        // (A particle scene has no seeds: its start is its particles.)
        if (is3d() && m_mode == Mode::PlaceSeeds && std::hypot(moved.x(), moved.y()) < 3 &&
            !std::holds_alternative<ParticlesDef>(m_scene->field))
            emit seedAdd3dRequested(camera3d().unproject(event->position()));
        return;
    }
    if (m_panning) {
        m_panning = false;
        setCursor(m_mode == Mode::Pan ? Qt::OpenHandCursor : Qt::CrossCursor);
        return;
    }
    // A click on a seed without a move leaves it where it is.
    if (m_dragSeed >= 0 && m_dragMoved && m_scene != nullptr && m_dragSeed < int(m_scene->seeds.size()) &&
        event->button() == Qt::LeftButton) {
        if (m_dragCamera)
            emit seedMove3dRequested(m_dragSeed, m_dragCamera->unproject(event->position(), m_dragThrough), true);
        else
            emit seedMoveRequested(m_dragSeed, toWorld(event->position()), true);
    }
    m_dragSeed = -1;
    m_dragCamera.reset();
    if (!m_stroke.empty()) {
        if (m_stroke.size() > 1)
            emit strokeDrawn(m_stroke, true);
        m_stroke.clear();
        update();
    }
}

void CanvasWidget::wheelEvent(QWheelEvent *event)
{
    if (m_scene == nullptr)
        return;
    if (is3d()) {
        // The camera nearer (wheel forward) or further, 15 % a notch, within the file's limits.
        View3dDef view = *m_scene->view.view3d;
        view.distance = std::clamp(view.distance * std::pow(0.85, event->angleDelta().y() / 120.0), 1.05, 100.0);
        requestView3d(view);
        event->accept();
        return;
    }
    // Zoom about the cursor: the world point under it stays under it.
    const double factor = std::pow(0.85, event->angleDelta().y() / 120.0);
    const QPointF anchor = toWorld(event->position());
    ViewDef view = m_scene->view;
    auto zoom = [factor](std::array<double, 2> &range, double at, bool log) {
        if (log) {
            const double l0 = std::log10(range[0]), l1 = std::log10(range[1]), la = std::log10(at);
            range = {std::pow(10.0, la + (l0 - la) * factor), std::pow(10.0, la + (l1 - la) * factor)};
        } else {
            range = {at + (range[0] - at) * factor, at + (range[1] - at) * factor};
        }
    };
    zoom(view.x, anchor.x(), view.logScale[0]);
    zoom(view.y, anchor.y(), view.logScale[1]);
    if (view.x[1] - view.x[0] > 1e-12 && view.y[1] - view.y[0] > 1e-12 && view.x[1] - view.x[0] < 1e12)
        emit viewChangeRequested(view);
    event->accept();
}

void CanvasWidget::keyPressEvent(QKeyEvent *event)
{
    if (is3d() && event->modifiers() == Qt::NoModifier && event->key() >= Qt::Key_0 && event->key() <= Qt::Key_3) {
        View3dDef view = *m_scene->view.view3d;
        const View3dDef home;
        switch (event->key()) {
        case Qt::Key_0: // the default camera
            view.yaw = home.yaw, view.pitch = home.pitch, view.distance = home.distance;
            break;
        case Qt::Key_1: // down the k axis: i to the right, j up
            view.yaw = 0, view.pitch = 90;
            break;
        case Qt::Key_2: // along +j: i to the right, k up
            view.yaw = 0, view.pitch = 0;
            break;
        default: // Key_3, along −i: j to the right, k up
            view.yaw = 90, view.pitch = 0;
            break;
        }
        requestView3d(view);
        return;
    }
    if (is3d() && event->modifiers() == Qt::NoModifier && event->key() == Qt::Key_O) {
        // Perspective ⇄ orthographic (view.3d.projection): a scene edit, as a turn is.
        View3dDef view = *m_scene->view.view3d;
        view.projection = view.orthographic() ? View3dDef::Projection::Perspective : View3dDef::Projection::Orthographic;
        requestView3d(view);
        return;
    }
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_hoverSeed >= 0) {
        emit seedRemoveRequested(m_hoverSeed);
        m_hoverSeed = -1;
        return;
    }
    QWidget::keyPressEvent(event);
}

void CanvasWidget::leaveEvent(QEvent *)
{
    m_hoverSeed = -1;
    m_hoverEquilibrium = -1;
    emit hovered(QString());
    update();
}

void CanvasWidget::updateHover(const QPointF &pos)
{
    if (m_scene == nullptr)
        return;
    const int seed = seedAt(pos);
    if (seed != m_hoverSeed) {
        m_hoverSeed = seed;
        if (seed >= 0)
            emit seedSelected(seed);
        update();
    }
    const int equilibrium = seed >= 0 ? -1 : equilibriumAt(pos);
    if (equilibrium != m_hoverEquilibrium) {
        m_hoverEquilibrium = equilibrium;
        if (equilibrium >= 0)
            emit equilibriumSelected(equilibrium);
    }
    readOut(pos);
}

void CanvasWidget::readOut(const QPointF &pos, const std::optional<Point3> &point3d)
{
    if (m_scene == nullptr)
        return;
    if (!m_renderer.plotRect(QRectF(rect())).contains(pos)) {
        emit hovered(QString());
        return;
    }
    if (is3d()) {
        const Point3 w = point3d ? *point3d : camera3d().unproject(pos);
        emit hovered(QStringLiteral("(%1, %2, %3)").arg(w[0], 0, 'g', 4).arg(w[1], 0, 'g', 4).arg(w[2], 0, 'g', 4));
        return;
    }
    const QPointF w = toWorld(pos);
    QString text = QStringLiteral("(%1, %2)").arg(w.x(), 0, 'g', 4).arg(w.y(), 0, 'g', 4);
    if (m_field != nullptr && !std::holds_alternative<ParticlesDef>(m_scene->field)) {
        const int n = m_field->dimension();
        Vector x = Vector::Zero(n), d(n);
        if (!m_scene->seeds.empty() && int(m_scene->seeds.front().size()) == n)
            x = Eigen::Map<const Vector>(m_scene->seeds.front().data(), n);
        x[m_scene->view.axes[0]] = w.x();
        x[m_scene->view.axes[1]] = w.y();
        const double t = std::isfinite(m_time) ? m_time : m_scene->time.t0;
        m_field->evaluate(t, x, d);
        text += QStringLiteral("   f = (%1, %2)").arg(d[m_scene->view.axes[0]], 0, 'g', 4).arg(d[m_scene->view.axes[1]], 0, 'g', 4);
    }
    emit hovered(text);
}

} // namespace fieldlab
