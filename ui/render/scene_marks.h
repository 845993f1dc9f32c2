#pragma once
// A scene's landmarks (Scene::marks): a small filled disc at each point of the drawn axes and its
// label beside it, translated like the gallery's texts. Apart from the renderer's other layers so
// that placing labels elsewhere (period labels, the legend) does not touch it.

#include "fieldlab/scene.h"
#include "render/view_transform.h"

#include <QPainter>

namespace fieldlab {

/// The marks of scene over the plot of view: a dark disc of radius 4 · scale px and its label in a
/// fontPixels · scale px font, above and right of the disc (left of it near the plot's right edge).
/// Marks outside the drawable world (a log axis at ≤ 0) or the plot are skipped.
void paintMarks(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale, double fontPixels);

} // namespace fieldlab
