#include "render/label_placement.h"

namespace fieldlab {

LabelPlacer::LabelPlacer(const QRectF &bounds) : m_bounds(bounds) {}

void LabelPlacer::avoid(const QRectF &rect)
{
    if (!rect.isEmpty())
        m_avoided.push_back(rect);
}

bool LabelPlacer::isFree(const QRectF &box) const
{
    if (!m_bounds.contains(box))
        return false;
    for (const QRectF &r : m_avoided)
        if (r.intersects(box))
            return false;
    for (const QRectF &r : m_placed)
        if (r.intersects(box))
            return false;
    return true;
}

std::optional<QRectF> LabelPlacer::place(const QPointF &anchor, const QSizeF &size, double gap)
{
    const double w = size.width(), h = size.height();
    for (const double g : {gap, 2.5 * gap + h}) {
        const QPointF corners[] = {
            {anchor.x() + g, anchor.y() - g - h},       // above right
            {anchor.x() + g, anchor.y() + g},           // below right
            {anchor.x() - g - w, anchor.y() - g - h},   // above left
            {anchor.x() - g - w, anchor.y() + g},       // below left
            {anchor.x() + g, anchor.y() - h / 2},       // right
            {anchor.x() - g - w, anchor.y() - h / 2},   // left
            {anchor.x() - w / 2, anchor.y() - g - h},   // above
            {anchor.x() - w / 2, anchor.y() + g},       // below
        };
        for (const QPointF &corner : corners) {
            const QRectF box(corner, size);
            if (isFree(box)) {
                m_placed.push_back(box);
                return box;
            }
        }
    }
    return std::nullopt;
}

} // namespace fieldlab
