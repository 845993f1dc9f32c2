#pragma once
// Pictures of a scene in files: PNG, SVG or PDF, drawn by the same SceneRenderer as the canvas.

#include "render/scene_renderer.h"

#include <QByteArray>
#include <QImage>
#include <QSize>
#include <QString>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

/// A title or description for QSvgGenerator::setTitle/setDescription, which write it into the
/// file unescaped: XML-escaped, so that any text a scene holds leaves the SVG well-formed.
QString svgMetadataText(const QString &text);

/// Why fileName cannot take a picture, or nothing: an extension other than .png, .svg, .pdf, or
/// what checkOutputFile (output_file.h) refuses — a folder, a device, one of the inputs.
std::optional<QString> checkPictureFile(const QString &fileName, const std::vector<std::string> &inputs = {});

/// Writes a picture's bytes atomically (writeFileAtomically): the error ("FILE: cannot write the
/// picture: no space left on the device") or nothing.
std::optional<QString> writePictureFile(const QString &fileName, const QByteArray &bytes);

/// An opaque picture of size drawn by paint(painter, rect of size at the origin) on white, as a PNG
/// export and each frame of an animation get it; a null image when out of memory.
QImage paintedImage(const QSize &size, const std::function<void(QPainter &, const QRectF &)> &paint);

/// Draws a picture with paint(painter, rect of size at the origin) into fileName as PNG (on white),
/// SVG or PDF by the extension, title in the SVG's and PDF's metadata. Returns false and sets error
/// (naming the file and why) on failure: a size outside 16…16384 px, a refused file
/// (checkPictureFile), a failed write. The file is written whole or not at all.
bool exportPainting(const QString &fileName, const QSize &size, const QString &title,
                    const std::function<void(QPainter &, const QRectF &)> &paint, QString *error);

/// Writes the picture to fileName; the format follows the extension (.png, .svg, .pdf).
/// Returns false and sets error (naming the file and why) on failure. The file is written whole or
/// not at all, and a folder, a device or a pipe is refused.
bool exportPicture(const RenderInput &input, const RenderStyle &style, const QString &fileName, const QSize &size,
                   QString *error);

} // namespace fieldlab
