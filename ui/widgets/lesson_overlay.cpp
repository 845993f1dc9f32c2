#include "widgets/lesson_overlay.h"
#include "widgets/key_bindings.h"

#include <QEvent>
#include <QMouseEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QTimer>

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

/// The smallest body text at scale 1, in pixels: still legible on a desk.
constexpr double kMinBodyPixels = 11.0;
/// The share of the canvas the panel may cover.
constexpr double kMaxCanvasShare = 0.25;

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
    m_page = 0;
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

int LessonOverlay::minimumBodyPixelSize() const { return int(std::round(kMinBodyPixels * m_scale)); }

void LessonOverlay::setLegend(LegendBox legend)
{
    m_legend = std::move(legend);
    relayout();
}

void LessonOverlay::setSeeds(SeedPixels seeds)
{
    m_seeds = std::move(seeds);
    relayout();
}

QRectF LessonOverlay::moreRect() const
{
    return m_pages.size() > 1 && isVisible() ? m_moreRect.translated(QPointF(pos())) : QRectF();
}

bool LessonOverlay::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == parentWidget() && event->type() == QEvent::Resize)
        relayout();
    // The panel lets clicks through to the canvas (it is transparent for the mouse), but for its
    // "more" line: the canvas's click there turns the page, and adds no seed.
    if (watched == parentWidget() && event->type() == QEvent::MouseButtonPress &&
        moreRect().contains(static_cast<QMouseEvent *>(event)->position())) {
        m_page = (m_page + 1) % int(m_pages.size());
        relayout();
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

QList<LessonOverlay::Page> LessonOverlay::paginate(double body, double width, double pad, double maxHeight,
                                                   double footer) const
{
    QFont text = font();
    text.setPixelSize(int(std::round(body)));
    QFont heading = text;
    heading.setBold(true);
    QFont titleFont = heading;
    titleFont.setPixelSize(int(std::round(body * 1.2)));
    auto height = [&](const Page &page) {
        double h = 2 * pad + footer;
        for (const Block &b : page)
            h += b.spaceBefore +
                 QFontMetricsF(b.font).boundingRect(QRectF(0, 0, width - 2 * pad, 1e6), Qt::TextWordWrap, b.text).height();
        return h;
    };
    QList<Page> pages;
    Page current;
    if (!m_title.isEmpty())
        current.push_back({m_title, titleFont, kText, 0});
    const std::pair<QString, QString> sections[] = {{tr("What to do"), m_whatToDo}, {tr("What to look for"), m_whatToLookFor}};
    for (const auto &[name, body_] : sections) {
        if (body_.isEmpty())
            continue;
        const QStringList words = body_.split(QLatin1Char(' '), Qt::SkipEmptyParts);
        qsizetype done = 0;
        while (done < words.size()) {
            // The most words of the rest that fit on this page, after the heading (halving search:
            // the height grows with the words).
            auto with = [&](qsizetype k) {
                Page page = current;
                page.push_back({name, heading, kHeading, body * 0.6});
                QString part = words.mid(done, k).join(QLatin1Char(' '));
                if (done + k < words.size())
                    part += QStringLiteral(" …");
                page.push_back({part, text, kText, body * 0.15});
                return page;
            };
            qsizetype lo = 0, hi = words.size() - done;
            while (lo < hi) {
                const qsizetype mid = (lo + hi + 1) / 2;
                if (height(with(mid)) <= maxHeight)
                    lo = mid;
                else
                    hi = mid - 1;
            }
            if (lo == 0 && !current.isEmpty()) {
                pages.push_back(current); // nothing more fits here: a new page
                current.clear();
                continue;
            }
            const qsizetype k = std::max<qsizetype>(lo, 1); // a page too small for a word still shows one
            current = with(k);
            done += k;
            if (done < words.size()) {
                pages.push_back(current);
                current.clear();
            }
        }
    }
    if (!current.isEmpty() || pages.isEmpty())
        pages.push_back(current);
    return pages;
}

void LessonOverlay::relayout()
{
    if (!m_requested || !hasLesson() || parentWidget() == nullptr) {
        hide();
        return;
    }
    const QRectF canvas = QRectF(parentWidget()->rect());
    const QRectF plot = canvas.marginsRemoved(m_plotMargins);
    const double gap = kGap * m_scale;
    const double roomHeight = std::max(40.0, plot.height() - 2 * gap);
    const double maxArea = kMaxCanvasShare * canvas.width() * canvas.height();
    m_legendUsed = m_legend ? m_legend() : QRectF();
    const QRectF legend = m_legendUsed.isEmpty() ? QRectF() : m_legendUsed.translated(plot.topRight());

    // The panel takes at most 42 % of the plot's width and a quarter of the canvas: the text
    // shrinks (down to a legible 11 px × scale) rather than run off a short canvas, and past that
    // it goes on over pages.
    Page shown;
    QSizeF panel;
    double pad = 0;
    const double smallest = kMinBodyPixels / kBodyPixels * m_scale;
    for (double s = m_scale;; s = std::max(smallest, s * 0.9)) {
        pad = 12.0 * s;
        const double body = kBodyPixels * s;
        const double width = std::max(160.0, std::min({plot.width() * 0.42, body * 34, plot.width() - 2 * gap}));
        // Below the legend where the panel cannot sit beside it (a narrow canvas).
        const bool besideLegend = legend.isEmpty() || legend.left() >= plot.left() + gap + width + gap;
        const double room = besideLegend ? roomHeight : std::max(40.0, plot.bottom() - legend.bottom() - 2 * gap);
        const double maxHeight = std::min(room, maxArea / width);
        QFont hint = font();
        hint.setPixelSize(int(std::round(body * 0.8)));
        hint.setItalic(true);
        const double hintLine = body * 0.6 + QFontMetricsF(hint).height();
        // The hint, and the "more" line when there are pages, below the text.
        m_pages = paginate(body, width, pad, maxHeight, hintLine);
        if (m_pages.size() > 1)
            m_pages = paginate(body, width, pad, maxHeight, 2 * hintLine);
        if (m_pages.size() == 1 || s <= smallest) {
            m_page = std::min(m_page, int(m_pages.size()) - 1);
            shown = m_pages[m_page];
            QFont more = hint;
            more.setItalic(false);
            more.setBold(true);
            if (m_pages.size() > 1)
                shown.push_back({tr("More (%1/%2) ▸", "lesson panel: click to see the next page")
                                     .arg(m_page + 1)
                                     .arg(m_pages.size()),
                                 more, kHeading, body * 0.6});
            shown.push_back({tr("Press %1 to hide this panel.").arg(keys::lessonOverlay().toString(QKeySequence::NativeText)),
                             hint, QColor(200, 205, 215), body * 0.6});
            double height = 2 * pad;
            for (const Block &b : shown)
                height += b.spaceBefore + QFontMetricsF(b.font)
                                              .boundingRect(QRectF(0, 0, width - 2 * pad, 1e6), Qt::TextWordWrap, b.text)
                                              .height();
            panel = QSizeF(width, height);
            m_shownBodyPixels = int(std::round(body));
            break;
        }
    }

    auto placed = [&](Corner corner) {
        const double left = corner == Corner::BottomRight ? plot.right() - gap - panel.width() : plot.left() + gap;
        const double top = corner == Corner::TopLeft ? plot.top() + gap : plot.bottom() - gap - panel.height();
        return QRectF(left, top, panel.width(), panel.height());
    };
    // The legend fills the plot's upper right (up to about a third of its height with six rows;
    // across most of a narrow canvas).
    auto fits = [&](Corner corner) {
        if (!legend.isEmpty())
            return !placed(corner).intersects(legend);
        return corner != Corner::BottomRight || placed(corner).top() >= plot.top() + 0.35 * plot.height();
    };
    // A corner over a seed hides what the lesson asks to look at: the seeds covered come first,
    // the curves under it second.
    const std::vector<QPointF> seeds = m_seeds ? m_seeds() : std::vector<QPointF>();
    auto seedsUnder = [&](Corner corner) {
        const double r = 8.0 * m_scale; // a seed's marker, with a margin
        const QRectF box = placed(corner).adjusted(-r, -r, r, r);
        return int(std::count_if(seeds.begin(), seeds.end(), [&](const QPointF &seed) { return box.contains(seed); }));
    };
    if (!fits(m_corner))
        m_corner = Corner::BottomLeft;
    auto cost = [&](Corner corner) { return std::pair(seedsUnder(corner), m_occupancy ? m_occupancy(placed(corner)) : 0); };
    auto best = cost(m_corner);
    for (Corner c : {Corner::BottomLeft, Corner::TopLeft, Corner::BottomRight})
        if (c != m_corner && fits(c))
            if (const auto n = cost(c); n < best) {
                best = n;
                m_corner = c;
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
    m_moreRect = QRectF();
    for (qsizetype i = 0; i < shown.size(); ++i) {
        const Block &b = shown[i];
        y += b.spaceBefore;
        p.setFont(b.font);
        p.setPen(b.color);
        const QRectF area(pad, y, panel.width() - 2 * pad, 1e6);
        const QRectF used = QFontMetricsF(b.font).boundingRect(area, Qt::TextWordWrap, b.text);
        p.drawText(area, Qt::TextWordWrap, b.text);
        if (m_pages.size() > 1 && i + 2 == shown.size()) // the "more" line, before the hint
            m_moreRect = QRectF(0, y - b.spaceBefore / 2, panel.width(), used.height() + b.spaceBefore);
        y += used.height();
    }
    p.end();
    show();
    raise();
    update();
}

void LessonOverlay::paintEvent(QPaintEvent *)
{
    // The canvas paints its legend before its children: a legend that has changed since the panel
    // was placed (the first picture of a scene, a row added) places it again, once painting is done.
    if (m_legend && m_legend() != m_legendUsed)
        QTimer::singleShot(0, this, [this] { relayout(); });
    QPainter p(this);
    p.drawImage(QPointF(0, 0), m_picture);
}

} // namespace fieldlab
