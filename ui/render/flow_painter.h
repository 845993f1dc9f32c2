#pragma once
// Flow mode's picture: each tracer a dot with a fading trail, in its method's colour, written as
// pixels into an image laid over the plot (QPainter's per-primitive cost is far too high for
// 100,000 tracers × 16 trail points a frame). Several flows are overlaid, in the order given, each
// in its method's colour, so that Euler's spiralling tracers and RK4's circling ones share a plot.

#include "fieldlab/tracer_flow.h"
#include "render/view_transform.h"

#include <QColor>
#include <QImage>
#include <QPainter>

#include <vector>

namespace fieldlab {

/// The alpha (0 … 255) of a trail's segment j, counted from the head: 255·(1 − (j + 1)/kFlowTrail)
/// scaled by the head's 230, so that the oldest segment fades out.
int flowTrailAlpha(int j);

/// Writes the flows' tracers into image (ARGB32 premultiplied; its pixel (0, 0) is the view's pixel
/// origin): trails as 1-px lines, heads as squares of dot pixels, blended over what it holds.
void drawFlows(QImage &image, const QPoint &origin, const ViewTransform &view,
               const std::vector<const TracerFlow *> &flows, int dot);

/// drawFlows into a transparent image of the plot's size, drawn onto painter at the plot.
void paintFlows(QPainter &painter, const ViewTransform &view, const std::vector<const TracerFlow *> &flows,
                double scale);

/// The colour flow mode draws method in (methodColor: the method's colour everywhere).
QColor flowColor(const std::string &method);

} // namespace fieldlab
