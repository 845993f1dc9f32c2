#include "render/scene_marks.h"

#include "render/gallery_text.h"

#include <QFontMetricsF>
#include <QPainterPath>

#include <cmath>

namespace fieldlab {

void paintMarks(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale, double fontPixels)
{
    if (marks.empty())
        return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont font = p.font();
    font.setPixelSize(int(std::round(fontPixels * scale)));
    font.setBold(true);
    p.setFont(font);
    const QFontMetricsF metrics(font);
    const QRectF plot = view.plot();
    const double r = 4.0 * scale;
    for (const MarkDef &mark : marks) {
        if (!view.drawable(mark.at[0], mark.at[1]))
            continue;
        const QPointF c = view.toPixel(mark.at[0], mark.at[1]);
        if (!plot.contains(c))
            continue;
        // A dark disc ringed in white: it stays visible over curves of any colour.
        p.setPen(QPen(Qt::white, 1.2 * scale));
        p.setBrush(QColor(40, 40, 40));
        p.drawEllipse(c, r, r);
        if (mark.label.empty())
            continue;
        const QString label = galleryText(mark.label);
        const double width = metrics.horizontalAdvance(label);
        // Right of the disc, or left of it where the label would leave the plot.
        const double x = c.x() + r + 3 * scale + width <= plot.right() ? c.x() + r + 3 * scale : c.x() - r - 3 * scale - width;
        const QPointF at(x, c.y() - r - 2 * scale);
        // A white halo under the text: legible over the arrows and the curves.
        QPainterPath path;
        path.addText(at, font, label);
        p.setPen(QPen(QColor(255, 255, 255, 220), 3 * scale, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(30, 30, 30));
        p.drawPath(path);
    }
    p.restore();
}

} // namespace fieldlab
