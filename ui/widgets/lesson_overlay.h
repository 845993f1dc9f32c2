#pragma once
// The lesson's "what to do" and "what to look for" over the canvas (View ▸ What to Look For): a
// dark, rounded, semi-transparent panel in a corner of the plot (one that covers no seed, and of
// those the one with the fewest curves; the legend keeps the upper right), drawn by this widget
// only, so exports never contain it. It takes at most a quarter of the canvas: the text wraps,
// shrinks down to a legible minimum, then goes on over pages that its "more" line turns. Clicks
// pass through it to the canvas, but for that line.

#include <QColor>
#include <QFont>
#include <QImage>
#include <QMarginsF>
#include <QWidget>

#include <QList>

#include <functional>
#include <vector>

namespace fieldlab {

class LessonOverlay : public QWidget {
    Q_OBJECT

public:
    explicit LessonOverlay(QWidget *parent = nullptr);

    /// The scene's title and lesson texts (either text may be empty; both empty: nothing to show).
    void setLesson(const QString &title, const QString &whatToDo, const QString &whatToLookFor);
    const QString &title() const { return m_title; }
    const QString &whatToDo() const { return m_whatToDo; }
    const QString &whatToLookFor() const { return m_whatToLookFor; }
    /// The scene has a text to show.
    bool hasLesson() const { return !m_whatToDo.isEmpty() || !m_whatToLookFor.isEmpty(); }

    /// Asked for by the user; the panel is visible when asked for and the scene has a text.
    void setRequested(bool on);
    bool isRequested() const { return m_requested; }

    /// Text size and padding, multiplied like the renderer's style (1 on a desk, 1.8 presenting).
    void setScale(double scale);
    double scale() const { return m_scale; }
    /// Where the plot lies inside the parent (the renderer's margins for ticks, labels and title):
    /// the panel sits in one of the plot's corners.
    void setPlotMargins(const QMarginsF &margins);

    enum class Corner { BottomLeft, TopLeft, BottomRight };
    /// How much is drawn inside a rectangle of the parent (the trajectories' samples in it).
    using Occupancy = std::function<int(const QRectF &rect)>;
    /// The panel takes the corner with the least drawn under it, and keeps its corner unless
    /// another has less. Without it, the lower left.
    void setOccupancy(Occupancy occupancy);
    /// The legend's box relative to the plot's upper right corner: the panel takes no corner that
    /// covers it. Without it, the lower right only when it stays below the plot's upper 35 %.
    using LegendBox = std::function<QRectF()>;
    void setLegend(LegendBox legend);
    /// The seeds' pixels in the parent: the panel never takes a corner that covers one.
    using SeedPixels = std::function<std::vector<QPointF>()>;
    void setSeeds(SeedPixels seeds);
    /// Chooses the corner again: what is drawn has changed.
    void updatePlacement();
    Corner corner() const { return m_corner; }

    /// The size of the body text in pixels (15 × scale).
    int bodyPixelSize() const;
    /// The size the body text is drawn at: bodyPixelSize(), or smaller (down to
    /// minimumBodyPixelSize()) where the panel would take more than a quarter of the canvas.
    int shownBodyPixelSize() const { return m_shownBodyPixels; }
    /// The smallest body text, legible at the scale: 11 × scale pixels.
    int minimumBodyPixelSize() const;
    /// The pages the text is cut into to keep within a quarter of the canvas (1: it fits), and
    /// the one shown.
    int pageCount() const { return int(m_pages.size()); }
    int page() const { return m_page; }
    /// The "more" line in the parent's coordinates, where a click shows the next page (empty
    /// with a single page).
    QRectF moreRect() const;

protected:
    void paintEvent(QPaintEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    /// Lays the text out for the parent's size, places the panel and draws it into m_picture.
    void relayout();
    struct Block {
        QString text;
        QFont font;
        QColor color;
        double spaceBefore = 0;
    };
    using Page = QList<Block>;
    /// The title and texts cut into pages of at most maxHeight pixels (padding included), at
    /// body text `body` pixels and panel width `width`; footer: the height kept for the last lines.
    QList<Page> paginate(double body, double width, double pad, double maxHeight, double footer) const;

    QString m_title, m_whatToDo, m_whatToLookFor;
    bool m_requested = false;
    double m_scale = 1.0;
    QMarginsF m_plotMargins;
    Occupancy m_occupancy;
    SeedPixels m_seeds;
    LegendBox m_legend;
    QRectF m_legendUsed; ///< the legend's box the panel was last placed by
    QList<Page> m_pages;
    int m_page = 0;
    int m_shownBodyPixels = 0;
    QRectF m_moreRect; ///< the "more" line inside the panel
    Corner m_corner = Corner::BottomLeft;
    QImage m_picture; ///< the panel, redrawn only when the text, the scale or the size changes
};

} // namespace fieldlab
