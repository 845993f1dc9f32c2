#include "widgets/lesson_overlay.h"
#include "widgets/key_bindings.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// Body text in pixels at scale 1: larger than the renderer's 13 px labels, to be read from a seat.
constexpr double kBodyPixels = 15.0;
/// Space between the panel and the plot's edges, in pixels at scale 1.
constexpr double kGap = 10.0;

/// Near-black at 88 % opacity and white text: above 15:1 contrast, legible on a washed-out projector.
const QColor kPanel(22, 26, 34, 224);
const QColor kText(255, 255, 255);
/// Okabe–Ito sky blue for the headings: about 8:1 on the panel.
const QColor kHeading(86, 180, 233);

struct Block {
    QString text;
    QFont font;
    QColor color;
    double spaceBefore = 0;
};

} // namespace

LessonOverlay::LessonOverlay(QWidget *parent) : QWidget(parent)
{
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::NoFocus);
    if (parent != nullptr)
        parent->installEventFilter(this);
    hide();
}

void LessonOverlay::setLesson(const QString &title, const QString &whatToDo, const QString &whatToLookFor)
{
    m_title = title;
    m_whatToDo = whatToDo.trimmed();
    m_whatToLookFor = whatToLookFor.trimmed();
    relayout();
}

void LessonOverlay::setRequested(bool on)
{
    m_requested = on;
    relayout();
}

void LessonOverlay::setScale(double scale)
{
    m_scale = scale > 0 ? scale : 1.0;
    relayout();
}

void LessonOverlay::setPlotMargins(const QMarginsF &margins)
{
    m_plotMargins = margins;
    relayout();
}

void LessonOverlay::setOccupancy(Occupancy occupancy)
{
    m_occupancy = std::move(occupancy);
    relayout();
}

void LessonOverlay::updatePlacement()
{
    if (isVisible())
        relayout();
}

int LessonOverlay::bodyPixelSize() const { return int(std::round(kBodyPixels * m_scale)); }

bool LessonOverlay::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == parentWidget() && event->type() == QEvent::Resize)
        relayout();
    return QWidget::eventFilter(watched, event);
}

void LessonOverlay::relayout()
{
    const bool shown = m_requested && hasLesson() && parentWidget() != nullptr;
    if (!shown) {
        hide();
        return;
    }
    const QRectF plot = QRectF(parentWidget()->rect()).marginsRemoved(m_plotMargins);
    const double gap = kGap * m_scale;
    const double roomHeight = std::max(40.0, plot.height() - 2 * gap);

    // The panel takes at most 42 % of the plot's width, and the text shrinks (down to 60 %) rather
    // than run off a short canvas.
    QList<Block> blocks;
    QSizeF panel;
    double pad = 0;
    for (double s = m_scale; ; s *= 0.9) {
        pad = 12.0 * s;
        const double body = kBodyPixels * s;
        QFont text = font();
        text.setPixelSize(int(std::round(body)));
        QFont heading = text;
        heading.setBold(true);
        QFont titleFont = heading;
        titleFont.setPixelSize(int(std::round(body * 1.2)));
        QFont hint = text;
        hint.setPixelSize(int(std::round(body * 0.8)));
        hint.setItalic(true);
        blocks.clear();
        if (!m_title.isEmpty())
            blocks.push_back({m_title, titleFont, kText, 0});
        if (!m_whatToDo.isEmpty()) {
            blocks.push_back({tr("What to do"), heading, kHeading, body * 0.6});
            blocks.push_back({m_whatToDo, text, kText, body * 0.15});
        }
        if (!m_whatToLookFor.isEmpty()) {
            blocks.push_back({tr("What to look for"), heading, kHeading, body * 0.6});
            blocks.push_back({m_whatToLookFor, text, kText, body * 0.15});
        }
        blocks.push_back({tr("Press %1 to hide this panel.").arg(keys::lessonOverlay().toString(QKeySequence::NativeText)),
                          hint, QColor(200, 205, 215), body * 0.6});

        const double width = std::max(160.0, std::min({plot.width() * 0.42, body * 34, plot.width() - 2 * gap}));
        double height = 2 * pad;
        for (const Block &b : blocks)
            height += b.spaceBefore + QFontMetricsF(b.font)
                                          .boundingRect(QRectF(0, 0, width - 2 * pad, 1e6), Qt::TextWordWrap, b.text)
                                          .height();
        panel = QSizeF(width, height);
        if (height <= roomHeight || s < m_scale * 0.6)
            break;
    }

    auto placed = [&](Corner corner) {
        const double left = corner == Corner::BottomRight ? plot.right() - gap - panel.width() : plot.left() + gap;
        const double top = corner == Corner::TopLeft ? plot.top() + gap : plot.bottom() - gap - panel.height();
        return QRectF(left, top, panel.width(), panel.height());
    };
    // The legend fills the plot's upper right, up to about a third of its height with six rows.
    auto fits = [&](Corner corner) {
        return corner != Corner::BottomRight || placed(corner).top() >= plot.top() + 0.35 * plot.height();
    };
    if (!fits(m_corner))
        m_corner = Corner::BottomLeft;
    if (m_occupancy) {
        int best = m_occupancy(placed(m_corner));
        for (Corner c : {Corner::BottomLeft, Corner::TopLeft, Corner::BottomRight})
            if (c != m_corner && fits(c))
                if (const int n = m_occupancy(placed(c)); n < best) {
                    best = n;
                    m_corner = c;
                }
    }
    const QRectF box = placed(m_corner);
    setGeometry(box.toAlignedRect());
    const double ratio = devicePixelRatioF();
    m_picture = QImage((QSizeF(size()) * ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
    m_picture.setDevicePixelRatio(ratio);
    m_picture.fill(Qt::transparent);
    QPainter p(&m_picture);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.setPen(QPen(QColor(255, 255, 255, 70), 1.0 * m_scale));
    p.setBrush(kPanel);
    const double radius = 10.0 * m_scale;
    p.drawRoundedRect(QRectF(QPointF(0.5, 0.5), panel - QSizeF(1, 1)), radius, radius);
    double y = pad;
    for (const Block &b : blocks) {
        y += b.spaceBefore;
        p.setFont(b.font);
        p.setPen(b.color);
        const QRectF area(pad, y, panel.width() - 2 * pad, 1e6);
        const QRectF used = QFontMetricsF(b.font).boundingRect(area, Qt::TextWordWrap, b.text);
        p.drawText(area, Qt::TextWordWrap, b.text);
        y += used.height();
    }
    p.end();
    show();
    raise();
    update();
}

void LessonOverlay::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.drawImage(QPointF(0, 0), m_picture);
}

} // namespace fieldlab
