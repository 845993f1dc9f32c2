#pragma once
// Pictures of a scene in files: PNG, SVG or PDF, drawn by the same SceneRenderer as the canvas.

#include "render/scene_renderer.h"

#include <QSize>
#include <QString>

namespace fieldlab {

/// Writes the picture to fileName; the format follows the extension (.png, .svg, .pdf).
/// Returns false and sets error (naming the file and why) on failure.
bool exportPicture(const RenderInput &input, const RenderStyle &style, const QString &fileName, const QSize &size,
                   QString *error);

} // namespace fieldlab
