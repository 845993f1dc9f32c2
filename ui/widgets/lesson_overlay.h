#pragma once
// The lesson's "what to do" and "what to look for" over the canvas (View ▸ What to Look For): a
// dark, rounded, semi-transparent panel in a corner of the plot (the one with the fewest curves; the
// legend keeps the upper right), drawn by this widget only, so exports never contain it. Clicks
// pass through it to the canvas.

#include <QImage>
#include <QMarginsF>
#include <QWidget>

#include <functional>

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
    /// Chooses the corner again: what is drawn has changed.
    void updatePlacement();
    Corner corner() const { return m_corner; }

    /// The size of the body text in pixels (15 × scale).
    int bodyPixelSize() const;

protected:
    void paintEvent(QPaintEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    /// Lays the text out for the parent's size, places the panel and draws it into m_picture.
    void relayout();

    QString m_title, m_whatToDo, m_whatToLookFor;
    bool m_requested = false;
    double m_scale = 1.0;
    QMarginsF m_plotMargins;
    Occupancy m_occupancy;
    Corner m_corner = Corner::BottomLeft;
    QImage m_picture; ///< the panel, redrawn only when the text, the scale or the size changes
};

} // namespace fieldlab
