#include "render/scene_marks.h"

#include "render/gallery_text.h"

#include <QFontMetricsF>
#include <QPainterPath>

#include <cmath>

namespace fieldlab {

std::vector<DrawnMark> drawnMarks(const ViewTransform &view, const std::vector<MarkDef> &marks)
{
    std::vector<DrawnMark> drawn;
    for (const MarkDef &mark : marks)
        if (view.drawable(mark.at[0], mark.at[1]))
            if (const QPointF c = view.toPixel(mark.at[0], mark.at[1]); view.plot().contains(c))
                drawn.push_back({&mark, c});
    return drawn;
}

void paintMarkDiscs(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale)
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(Qt::white, 1.2 * scale));
    p.setBrush(QColor(40, 40, 40));
    const double r = markRadius(scale);
    for (const DrawnMark &m : drawnMarks(view, marks))
        p.drawEllipse(m.centre, r, r);
    p.restore();
}

void paintMarkLabels(QPainter &p, const ViewTransform &view, const std::vector<MarkDef> &marks, double scale,
                     double fontPixels, LabelPlacer &placer)
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont font = p.font();
    font.setPixelSize(int(std::round(fontPixels * scale)));
    font.setBold(true);
    p.setFont(font);
    const QFontMetricsF metrics(font);
    const double r = markRadius(scale);
    for (const DrawnMark &m : drawnMarks(view, marks)) {
        if (m.mark->label.empty())
            continue;
        const QString label = galleryText(m.mark->label);
        const QSizeF size(metrics.horizontalAdvance(label) + 2 * scale, metrics.height());
        const std::optional<QRectF> box = placer.place(m.centre, size, r + 2 * scale);
        if (!box)
            continue;
        // A white halo under the text: legible over the arrows and the curves.
        QPainterPath path;
        path.addText(QPointF(box->left() + scale, box->top() + metrics.ascent()), font, label);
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
