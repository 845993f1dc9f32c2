#pragma once
// A scene's landmarks (Scene::marks): a small filled disc at each point of the drawn axes and its
// label beside it, translated like the gallery's texts, placed by the plot's LabelPlacer with the
// renderer's other labels.

#include "fieldlab/scene.h"
#include "render/label_placement.h"
#include "render/view_transform.h"

#include <QPainter>

namespace fieldlab {

/// A mark that is drawn and its disc's centre, in pixels.
struct DrawnMark {
    const MarkDef *mark;
    QPointF centre;
};

/// The marks that are drawn: inside the plot of view and its drawable world (a log axis at ≤ 0 is
/// not); the others are skipped.
std::vector<DrawnMark> drawnMarks(const ViewTransform &view, const std::vector<MarkDef> &marks);

/// The radius of a mark's disc, 4 · scale px.
inline double markRadius(double scale) { return 4.0 * scale; }

/// The marks' discs over the plot of view: dark, ringed in white, so that they show over curves
/// of any colour.
void paintMarkDiscs(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale);

/// The marks' labels in a bold fontPixels · scale px font on a white halo, each where placer finds
/// it a free spot beside its disc (above right first); one with none is left out.
void paintMarkLabels(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale,
                     double fontPixels, LabelPlacer &placer);

} // namespace fieldlab
