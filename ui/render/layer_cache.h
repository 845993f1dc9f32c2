#pragma once
// The canvas's picture kept in images between paints, redrawn only where its inputs changed: the
// field layer (arrows, streamlines, drawn strokes), the base of the overlay (every curve but the
// hovered or dragged seed's) and the whole picture. What it paints is SceneRenderer::paint's
// picture pixel for pixel (tests/ui/test_layer_cache.cpp): each layer is painted by the same calls,
// in the same order, onto a copy of the one under it, instead of onto the device.

#include "render/curve_coincidence.h"
#include "render/scene_renderer.h"

#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QSize>

#include <cstdint>
#include <string>
#include <vector>

namespace fieldlab {

class LayerCache {
public:
    /// renderer.paint(painter, target, input) through the kept images, target being the painter's
    /// device of `pixels` device pixels at device pixel ratio `ratio`. revision: bumped by the caller
    /// whenever something the input does not show changed (a new field or phase portrait at the same
    /// address, the widget's font, the language); everything else is compared here (the scene as its
    /// file, the runs' and exact curves' ids, the time, the highlighted seed, the style, size and ratio).
    /// legendBox (if given) receives the legend's box as paintOverlay gives it.
    void paint(QPainter &painter, const QSize &pixels, double ratio, const QRectF &target, const SceneRenderer &renderer,
               const RenderInput &input, std::uint64_t revision, QRectF *legendBox = nullptr);
    /// Forgets every image: the next paint redraws all.
    void clear();

    /// What the last paint redrew (tests and benchmarks).
    struct Redrawn {
        bool field = false, base = false, picture = false;
        int comparisons = 0; ///< coincidence comparisons made (CoincidenceCache::compared)
    };
    const Redrawn &redrawn() const { return m_redrawn; }

private:
    /// What a layer depends on. Equal keys: the kept image is the picture those inputs make. A key
    /// of an input with a curve of unknown id (0) is never equal to any.
    struct Key {
        bool cacheable = true;
        std::vector<double> numbers;  ///< size, ratio, target, drawn view, time, style, highlighted seed
        std::vector<std::uint64_t> ids; ///< revision, field and phase addresses, runs (id, integrator, seed, status), exact ids
        std::string scene;            ///< the scene as its file (the parts the layer draws)
        bool operator==(const Key &other) const
        {
            return cacheable && other.cacheable && numbers == other.numbers && ids == other.ids && scene == other.scene;
        }
    };
    /// A copy of `under` (or white) painted over by f, in a fresh painter set up as `like`.
    template <class Paint>
    void redraw(QImage &image, const QImage *under, const QSize &pixels, double ratio, const QPainter &like, Paint f);

    QImage m_field, m_base, m_picture;
    Key m_fieldKey, m_baseKey, m_pictureKey;
    QRectF m_legend;
    CoincidenceCache m_coincidences;
    std::vector<RunCoincidence> m_coincident;
    Redrawn m_redrawn;
};

} // namespace fieldlab
