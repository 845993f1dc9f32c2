#include "render/layer_cache.h"

#include "fieldlab/scene_file.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <limits>

namespace fieldlab {

namespace {

/// A number for a key: NaN compares equal to NaN there (an animation time of NaN is "no time").
void addNumber(std::vector<double> &numbers, double v)
{
    numbers.push_back(std::isnan(v) ? 1.0 : 0.0);
    numbers.push_back(std::isnan(v) ? 0.0 : v);
}

/// The scene as its file, or "" with cacheable cleared when it cannot be written.
std::string sceneText(const Scene &scene, bool &cacheable)
{
    try {
        return serializeScene(scene);
    } catch (const std::exception &) {
        cacheable = false;
        return {};
    }
}

} // namespace

void LayerCache::clear()
{
    m_field = m_base = m_picture = QImage();
    m_fieldKey = m_baseKey = m_pictureKey = Key{};
    m_fieldKey.cacheable = m_baseKey.cacheable = m_pictureKey.cacheable = false;
}

template <class Paint>
void LayerCache::redraw(QImage &image, const QImage *under, const QSize &pixels, double ratio, const QPainter &like, Paint f)
{
    if (image.size() != pixels || image.format() != QImage::Format_ARGB32_Premultiplied)
        image = QImage(pixels, QImage::Format_ARGB32_Premultiplied);
    if (under != nullptr && under->size() == image.size() && under->format() == image.format())
        std::memcpy(image.bits(), under->constBits(), std::size_t(image.sizeInBytes()));
    else
        image.fill(Qt::white);
    image.setDevicePixelRatio(ratio);
    QPainter p(&image);
    // As the device's own painter starts: its font (the widget's), pen, brush and hints.
    p.setFont(like.font());
    p.setPen(like.pen());
    p.setBrush(like.brush());
    p.setBackground(like.background());
    p.setRenderHints(p.renderHints(), false);
    p.setRenderHints(like.renderHints(), true);
    f(p);
}

void LayerCache::paint(QPainter &painter, const QSize &pixels, double ratio, const QRectF &target,
                       const SceneRenderer &renderer, const RenderInput &input, std::uint64_t revision, QRectF *legendBox)
{
    m_redrawn = {};
    // What every layer depends on: the device, the target, the style, the mapping to pixels.
    std::vector<double> numbers = {double(pixels.width()), double(pixels.height()), ratio, target.x(), target.y(),
                                   target.width(), target.height()};
    const RenderStyle &style = renderer.style();
    for (const double v : {style.scale, style.lineWidth, style.fontPixels, style.headRadius, double(style.legend), double(style.title), double(style.draft)})
        numbers.push_back(v);
    std::vector<std::uint64_t> ids = {revision, std::uint64_t(reinterpret_cast<std::uintptr_t>(input.field)),
                                      std::uint64_t(reinterpret_cast<std::uintptr_t>(input.scene))};
    if (input.scene != nullptr) {
        const ViewDef drawn = renderer.transform(*input.scene, target).view(); // equal scales grow one range
        for (const double v : {drawn.x[0], drawn.x[1], drawn.y[0], drawn.y[1], double(drawn.axes[0]), double(drawn.axes[1]),
                               double(drawn.logScale[0]), double(drawn.logScale[1])})
            numbers.push_back(v);
    }
    // The field layer: the field, the view, arrows and streamlines (the scene's field, view, time
    // and those two flags: the rest left out, the first seed kept where the arrows read it), and the
    // animation time, at which arrows and streamlines are evaluated, where the field depends on it
    // (a forced field's change; an autonomous one's stay while the animation plays).
    Key fieldKey{true, numbers, ids, {}};
    addNumber(fieldKey.numbers, input.field != nullptr && input.field->isAutonomous()
                                    ? std::numeric_limits<double>::quiet_NaN() : input.time);
    addNumber(numbers, input.time); // the curves end at it
    if (input.scene != nullptr) {
        Scene fieldOnly;
        fieldOnly.field = input.scene->field;
        fieldOnly.view = input.scene->view;
        fieldOnly.time = input.scene->time;
        fieldOnly.show.arrows = input.scene->show.arrows;
        fieldOnly.show.streamlines = input.scene->show.streamlines;
        if (input.scene->view.axes[0] == input.scene->view.axes[1] && !input.scene->seeds.empty())
            fieldOnly.seeds = {input.scene->seeds.front()};
        fieldKey.scene = sceneText(fieldOnly, fieldKey.cacheable);
    }
    if (m_field.isNull() || !(fieldKey == m_fieldKey)) {
        redraw(m_field, nullptr, pixels, ratio, painter,
               [&](QPainter &p) { renderer.paintFieldLayer(p, target, input); });
        m_fieldKey = std::move(fieldKey);
        m_redrawn.field = true;
    }

    // The base: every curve but the highlighted seed's. The seeds themselves are the top's.
    Key baseKey{true, numbers, ids, {}};
    addNumber(baseKey.numbers, input.highlightedSeed);
    baseKey.ids.push_back(std::uint64_t(reinterpret_cast<std::uintptr_t>(input.phase)));
    baseKey.ids.push_back(input.shownRunCount()); // the pen width follows the number of runs
    for (const TracerFlow *flow : input.flows) { // the tracers move with every step they make
        baseKey.ids.push_back(std::uint64_t(reinterpret_cast<std::uintptr_t>(flow)));
        baseKey.ids.push_back(std::uint64_t(flow->steps()));
        baseKey.ids.push_back(std::uint64_t(flow->respawns()));
        addNumber(baseKey.numbers, flow->time());
    }
    Key pictureKey = baseKey;
    for (const RenderRun &run : input.runs) {
        const std::uint64_t entry[] = {run.id, run.integrator, run.seed, std::uint64_t(run.status)};
        if (int(run.seed) != input.highlightedSeed)
            baseKey.ids.insert(baseKey.ids.end(), std::begin(entry), std::end(entry));
        pictureKey.ids.insert(pictureKey.ids.end(), std::begin(entry), std::end(entry));
        if (run.id == 0)
            baseKey.cacheable = pictureKey.cacheable = false;
    }
    pictureKey.ids.push_back(~std::uint64_t(0)); // the runs end here, the exact curves start
    baseKey.ids.push_back(~std::uint64_t(0));
    for (std::size_t j = 0; j < input.exact.size(); ++j) {
        const std::uint64_t id = j < input.exactIds.size() ? input.exactIds[j] : 0;
        const std::uint64_t entry = input.exact[j] == nullptr ? ~std::uint64_t(0) : id;
        if (input.exact[j] != nullptr && id == 0)
            baseKey.cacheable = pictureKey.cacheable = false;
        if (int(j) != input.highlightedSeed)
            baseKey.ids.push_back(entry);
        pictureKey.ids.push_back(entry);
    }
    if (input.scene != nullptr) {
        Scene unseeded = *input.scene;
        unseeded.seeds.clear(); // a dragged seed moves; the base does not draw seeds
        baseKey.scene = sceneText(unseeded, baseKey.cacheable);
        pictureKey.scene = sceneText(*input.scene, pictureKey.cacheable);
    }

    const bool baseChanged = m_base.isNull() || m_redrawn.field || !(baseKey == m_baseKey);
    const bool pictureChanged = baseChanged || m_picture.isNull() || !(pictureKey == m_pictureKey);
    if (pictureChanged && input.scene != nullptr) {
        // Runs that lie on the exact curve or on another run (compared once per pair of curves).
        m_coincident = m_coincidences.find(renderer.transform(*input.scene, target), input, SceneRenderer::kDenseRuns);
        m_redrawn.comparisons = m_coincidences.compared();
    } else if (input.scene == nullptr) {
        m_coincident.clear();
    }
    if (baseChanged) {
        redraw(m_base, &m_field, pixels, ratio, painter,
               [&](QPainter &p) { renderer.paintOverlayBase(p, target, input, m_coincident); });
        m_baseKey = std::move(baseKey);
        m_redrawn.base = true;
    }
    if (pictureChanged) {
        m_legend = QRectF();
        redraw(m_picture, &m_base, pixels, ratio, painter,
               [&](QPainter &p) { renderer.paintOverlayTop(p, target, input, m_coincident, &m_legend); });
        m_pictureKey = std::move(pictureKey);
        m_redrawn.picture = true;
    }
    if (legendBox != nullptr)
        *legendBox = m_legend;
    painter.save();
    painter.setCompositionMode(QPainter::CompositionMode_Source); // the picture is opaque: a copy
    painter.drawImage(QPointF(0, 0), m_picture);
    painter.restore();
}

} // namespace fieldlab
