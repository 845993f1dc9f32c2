#pragma once
// Where text labels go on the plot: beside their anchors, never over one another, the legend or
// a marker, and inside the plot. Every label the renderer writes on the plot is placed here.

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <optional>
#include <vector>

namespace fieldlab {

/// Places labels one after another (greedy, in the order asked): each takes the first free spot
/// of its candidates, else it is dropped rather than drawn over another.
class LabelPlacer {
public:
    /// bounds: where every label must lie whole (the plot).
    explicit LabelPlacer(const QRectF &bounds);

    /// Keeps every later label off rect (the legend, a seed, an equilibrium's marker).
    void avoid(const QRectF &rect);
    /// A box of `size` beside anchor, `gap` pixels off it: above right, below right, above left,
    /// below left, right, left, above, below; then the same again 2.5 × gap further out. The first
    /// inside the bounds and clear of the rectangles avoided and the labels placed is taken (and
    /// avoided by the next labels); none: nullopt, the label is not drawn.
    std::optional<QRectF> place(const QPointF &anchor, const QSizeF &size, double gap);

    /// The labels placed so far.
    const std::vector<QRectF> &placed() const { return m_placed; }

private:
    bool isFree(const QRectF &box) const;

    QRectF m_bounds;
    std::vector<QRectF> m_avoided;
    std::vector<QRectF> m_placed;
};

} // namespace fieldlab
