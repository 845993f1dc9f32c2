#pragma once
// Pictures read by colour, for the suites that check what the renderer draws pixel by pixel: the
// renderer's picture on white without legend or title, and "this pixel is that colour" within a
// tolerance per channel (an anti-aliased edge, mixed with the white, is not counted).

#include "render/render_input.h"
#include "render/scene_renderer.h"

#include <QColor>
#include <QImage>
#include <QPainter>

#include <cstdlib>

namespace fieldlab::testing {

/// Whether each of pixel's red, green and blue is within tolerance (levels of 255) of c's.
inline bool nearColour(QRgb pixel, const QColor &c, int tolerance)
{
    return std::abs(qRed(pixel) - c.red()) <= tolerance && std::abs(qGreen(pixel) - c.green()) <= tolerance &&
           std::abs(qBlue(pixel) - c.blue()) <= tolerance;
}

/// The style of those pictures: no legend, no title (nothing but the plot takes the colours).
inline RenderStyle bareStyle()
{
    RenderStyle style;
    style.legend = false;
    style.title = false;
    return style;
}

/// renderer's picture of input at size, on white, in format.
inline QImage paintedOnWhite(const SceneRenderer &renderer, const QSize &size, const RenderInput &input,
                             QImage::Format format = QImage::Format_ARGB32_Premultiplied)
{
    QImage image(size, format);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderer.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
    return image;
}

} // namespace fieldlab::testing
