#include "widgets/plots/time_series_plot.h"

#include <qcustomplot.h>

#include <QFontMetrics>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fieldlab {

namespace {

/// Pixels a tick label needs on a horizontal axis (the widest of "10⁻¹⁴", "-0.0125"), with a gap.
constexpr int kTickPitch = 85;
/// Pixels between value ticks on a panel.
constexpr int kValueTickPitch = 45;
/// The smallest height a panel keeps: three ticks and their labels.
constexpr int kPanelMinimumHeight = 70;
/// Room at the right of a panel for half of the last t label ("10¹⁰").
const QMargins kPanelMargins(0, 0, 24, 0);
/// The property of a diverged run's graph.
constexpr const char *kDiverged = "diverged";

/// Decades on a log axis, 5 % more on a linear one, a unit around a constant.
QCPRange paddedRange(double lower, double upper, bool log)
{
    if (log) {
        lower = std::pow(10.0, std::floor(std::log10(lower)));
        upper = std::pow(10.0, std::ceil(std::log10(upper)));
        return QCPRange(lower, upper > lower ? upper : lower * 10);
    }
    const double size = upper - lower;
    const double margin = size > 0 ? 0.05 * size : std::max(1.0, 0.05 * std::abs(lower));
    return QCPRange(lower - margin, upper + margin);
}

void copyAxisStyle(const QCPAxis *from, QCPAxis *to)
{
    to->setTickLabelFont(from->tickLabelFont());
    to->setLabelFont(from->labelFont());
    to->setBasePen(from->basePen());
    to->setTickPen(from->tickPen());
    to->setSubTickPen(from->subTickPen());
    to->grid()->setPen(from->grid()->pen());
}

} // namespace

TimeSeriesPlot::TimeSeriesPlot(QWidget *parent) : AnalysisPlot(parent)
{
    // AnalysisPlot puts the legend in a column at the right of the axes; beside the canvas the
    // dock is narrow, so the panels take the whole width and the legend gets its own row under them.
    QCPLayoutGrid *layout = plot()->plotLayout();
    m_body = qobject_cast<QCPLayoutGrid *>(layout->element(1, 0));
    Q_ASSERT(m_body != nullptr);
    QCPLegend *legend = plot()->legend;
    if (auto *side = qobject_cast<QCPLayoutGrid *>(m_body->element(0, 1))) {
        side->take(legend);
        m_body->remove(side);
    }
    m_body->simplify();
    m_body->setRowSpacing(14); // a panel's top tick label clear of the one above's bottom label
    layout->setRowStretchFactor(0, 0.001);
    placeLegend(true);
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    m_panels.push_back(plot()->axisRect());
    m_margins = new QCPMarginGroup(plot()); // the panels' left edges line up
    m_panels.front()->setMinimumSize(0, kPanelMinimumHeight);
    m_panels.front()->setMinimumMargins(kPanelMargins);
    layout->setMinimumMargins(QMargins(0, 0, 8, 4)); // the legend's frame stays inside the widget

    m_message = new QLabel(this);
    m_message->setAlignment(Qt::AlignCenter);
    m_message->setWordWrap(true);
    m_message->setMargin(24);
    QFont font = m_message->font();
    font.setPointSize(13);
    m_message->setFont(font);
    m_message->setForegroundRole(QPalette::PlaceholderText);
    m_message->hide();
    this->layout()->addWidget(m_message);
    setMinimumSize(420, 320); // the width the dock had: the canvas keeps its size
}

void TimeSeriesPlot::setPanelCount(int count)
{
    count = std::max(count, 1);
    while (int(m_panels.size()) > count) {
        m_body->remove(m_panels.back()); // deletes it (its curves and items were cleared first)
        m_panels.pop_back();
    }
    m_body->simplify();
    while (int(m_panels.size()) < count) {
        auto *rect = new QCPAxisRect(plot());
        for (QCPAxis::AxisType type : {QCPAxis::atBottom, QCPAxis::atLeft})
            copyAxisStyle(m_panels.front()->axis(type), rect->axis(type));
        rect->setMinimumSize(0, kPanelMinimumHeight);
        rect->setMinimumMargins(kPanelMargins);
        m_body->addElement(int(m_panels.size()), 0, rect);
        // One t for every panel: a drag or a zoom in one moves them all.
        QCPAxis *t = rect->axis(QCPAxis::atBottom);
        for (QCPAxisRect *other : m_panels) {
            QCPAxis *u = other->axis(QCPAxis::atBottom);
            connect(t, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), u, qOverload<const QCPRange &>(&QCPAxis::setRange));
            connect(u, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), t, qOverload<const QCPRange &>(&QCPAxis::setRange));
        }
        m_panels.push_back(rect);
    }
    for (QCPAxisRect *rect : m_panels)
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, m_margins);
}

void TimeSeriesPlot::setContent(const TimeSeriesContent &content)
{
    m_message->hide();
    plot()->show();
    clearPlot(); // removes the time lines too (items)
    m_timeLines.clear();
    setPanelCount(int(content.panels.size()));
    m_title = content.title;
    setLabels(content.title, QString(), QString());
    for (std::size_t k = 0; k < m_panels.size(); ++k) {
        QCPAxisRect *rect = m_panels[k];
        const bool last = k + 1 == m_panels.size();
        setAxisScale(rect->axis(QCPAxis::atBottom), content.logT);
        setAxisScale(rect->axis(QCPAxis::atLeft), k < content.panels.size() && content.panels[k].log);
        // t is labelled once, under the lowest panel; the others share its ticks.
        rect->axis(QCPAxis::atBottom)->setTickLabels(last);
        rect->axis(QCPAxis::atBottom)->setLabel(last ? content.timeLabel : QString());
        rect->axis(QCPAxis::atLeft)->setLabel(k < content.panels.size() ? content.panels[k].label : QString());
    }
    for (const TimeSeriesCurve &c : content.curves) {
        if (c.panel < 0 || c.panel >= panelCount())
            continue;
        QCPAxisRect *rect = m_panels[std::size_t(c.panel)];
        QCPGraph *graph = plot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        graph->setName(c.name);
        graph->setPen(c.pen);
        graph->removeFromLegend(); // the legend names integrators, once each
        graph->setProperty(kDiverged, c.diverged);
        setLogData(graph, c.t, c.value, content.logT, rect->axis(QCPAxis::atLeft)->scaleType() == QCPAxis::stLogarithmic);
    }
    // The legend's entries: an empty graph per integrator, drawn only as its swatch.
    for (const TimeSeriesKey &key : content.keys) {
        QCPGraph *graph = addSeries(key.name, key.pen.color());
        graph->setPen(key.pen);
        graph->setScatterStyle(QCPScatterStyle::ssNone);
        graph->setProperty(kNotFitted, true);
    }
    placeLegend(!content.keys.empty());
    for (QCPAxisRect *rect : m_panels) {
        auto *line = new QCPItemStraightLine(plot());
        line->setPen(QPen(QColor(40, 40, 40, 170), 1.5));
        line->setClipAxisRect(rect);
        // t in the panel's coordinates, the height in its rectangle's (a log axis has no 0).
        for (QCPItemPosition *point : {line->point1, line->point2}) {
            point->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            point->setAxisRect(rect);
            point->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        m_timeLines.push_back(line);
    }
    fitRanges(content);
    layOutForWidth();
    placeTimeLine();
}

void TimeSeriesPlot::placeLegend(bool shown)
{
    // A legend of no entries is a grid of no columns, whose maximum width (its margins) caps the
    // layout's one column: the panels were squeezed to a third of the dock (no integrator
    // enabled). Out of the layout while it is empty, in its own thin row under the panels when
    // it has entries.
    plot()->legend->setVisible(shown);
    QCPLayoutGrid *layout = plot()->plotLayout();
    const bool inLayout = layout->rowCount() > 2 && layout->element(2, 0) == plot()->legend;
    if (!shown && inLayout) {
        layout->take(plot()->legend);
        layout->simplify();
    } else if (shown && !inLayout) {
        layout->addElement(2, 0, plot()->legend);
        layout->setRowStretchFactor(2, 0.001);
    }
}

void TimeSeriesPlot::fitRanges(const TimeSeriesContent &content)
{
    const double inf = std::numeric_limits<double>::infinity();
    double t0 = inf, t1 = -inf;
    std::vector<std::array<double, 2>> values(m_panels.size(), {inf, -inf});
    // Diverged runs are drawn clipped at the panel's edge; they set the scales only when no run
    // ended well (an Euler run at 1e154 would flatten the others to a line).
    bool anyWell = false;
    for (int i = 0; i < plot()->graphCount(); ++i)
        anyWell = anyWell || (!plot()->graph(i)->property(kDiverged).toBool() && plot()->graph(i)->dataCount() > 0 &&
                              !plot()->graph(i)->property(kNotFitted).toBool());
    for (int i = 0; i < plot()->graphCount(); ++i) {
        QCPGraph *graph = plot()->graph(i);
        if (graph->property(kNotFitted).toBool() || graph->dataCount() == 0 || (anyWell && graph->property(kDiverged).toBool()))
            continue;
        const auto panel = std::find(m_panels.begin(), m_panels.end(), graph->keyAxis()->axisRect());
        if (panel == m_panels.end())
            continue;
        // The data were filtered for the axes' scales (setLogData): every sample is drawable.
        for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it) {
            t0 = std::min(t0, it->key);
            t1 = std::max(t1, it->key);
            auto &v = values[std::size_t(panel - m_panels.begin())];
            v[0] = std::min(v[0], it->value);
            v[1] = std::max(v[1], it->value);
        }
    }
    if (t0 > t1) { // nothing yet: the scene's span (its positive part on a log axis)
        t0 = std::min(content.timeRange[0], content.timeRange[1]);
        t1 = std::max(content.timeRange[0], content.timeRange[1]);
        if (content.logT) {
            t1 = t1 > 0 ? t1 : 1;
            t0 = t0 > 0 ? t0 : t1 * 1e-6;
        }
    }
    const QCPRange t = paddedRange(t0, t1, content.logT);
    for (std::size_t k = 0; k < m_panels.size(); ++k) {
        QCPAxis *value = m_panels[k]->axis(QCPAxis::atLeft);
        const bool log = value->scaleType() == QCPAxis::stLogarithmic;
        auto v = values[k];
        if (v[0] > v[1]) {
            v = k < content.panels.size() ? content.panels[k].range : std::array<double, 2>{-1, 1};
            if (log && !(v[0] > 0 && v[1] > 0))
                v = {1e-6, 1};
        }
        m_panels[k]->axis(QCPAxis::atBottom)->setRange(t);
        value->setRange(paddedRange(v[0], v[1], log));
    }
}

void TimeSeriesPlot::layOutForWidth()
{
    // The legend: as many columns of equal width as fit whole in the plot's width.
    QCPLegend *legend = plot()->legend;
    int widest = 0, tallest = 0, entries = 0;
    for (int i = 0; i < legend->itemCount(); ++i)
        if (QCPAbstractLegendItem *item = legend->item(i)) { // a rearranged grid has empty cells
            widest = std::max(widest, item->minimumOuterSizeHint().width());
            tallest = std::max(tallest, item->minimumOuterSizeHint().height());
            ++entries;
        }
    const QMargins margins = legend->margins();
    const int room = plot()->width() - margins.left() - margins.right() - 4;
    int columns = 1;
    while (columns < entries && (columns + 1) * widest + columns * legend->columnSpacing() <= room)
        ++columns;
    legend->setWrap(columns);
    legend->setFillOrder(QCPLegend::foColumnsFirst, true); // rearranges the entries in that many columns
    const int rows = (entries + columns - 1) / columns;
    const int legendHeight = entries == 0 ? 0 : rows * tallest + (rows - 1) * legend->rowSpacing() + margins.top() + margins.bottom();
    // Room for the title, every panel at its smallest, the t axis and the whole legend: a dock
    // made smaller than that scrolls the window's layout instead of squeezing the plot.
    constexpr int kTitleAndAxis = 120;
    setMinimumHeight(kTitleAndAxis + panelCount() * kPanelMinimumHeight + legendHeight);
    // The legend's row keeps its entries whole: with six panels (a 3-D particle) the grid would
    // squeeze it first.
    legend->setMinimumSize(0, legendHeight);
    // A title wider than the plot would widen the layout past it and squeeze the panels: elided.
    if (auto *title = qobject_cast<QCPTextElement *>(plot()->plotLayout()->element(0, 0)))
        title->setText(QFontMetrics(title->font()).elidedText(m_title, Qt::ElideRight, std::max(plot()->width() - 16, 40)));
    // Ticks: at most one label per kTickPitch pixels across, kValueTickPitch up a panel.
    const int across = std::clamp((width() - 80) / kTickPitch, 2, 6);
    const int panelHeight = (height() - kTitleAndAxis - legendHeight) / std::max(panelCount(), 1);
    const int up = std::clamp(panelHeight / kValueTickPitch, 2, 5);
    for (QCPAxisRect *rect : m_panels) {
        rect->axis(QCPAxis::atBottom)->ticker()->setTickCount(across);
        rect->axis(QCPAxis::atLeft)->ticker()->setTickCount(up);
    }
    plot()->replot(QCustomPlot::rpQueuedReplot);
}

void TimeSeriesPlot::resizeEvent(QResizeEvent *event)
{
    AnalysisPlot::resizeEvent(event);
    layOutForWidth();
}

void TimeSeriesPlot::showMessage(const QString &text)
{
    clearPlot();
    m_timeLines.clear();
    m_message->setText(text);
    plot()->hide();
    m_message->show();
}

QString TimeSeriesPlot::message() const { return plot()->isHidden() ? m_message->text() : QString(); }

void TimeSeriesPlot::setTime(double t)
{
    if (t == m_time || (std::isnan(t) && std::isnan(m_time)))
        return;
    m_time = t;
    placeTimeLine();
}

void TimeSeriesPlot::placeTimeLine()
{
    for (QCPItemStraightLine *line : m_timeLines) {
        const QCPAxis *t = line->point1->keyAxis();
        const bool shown = std::isfinite(m_time) && (t->scaleType() != QCPAxis::stLogarithmic || m_time > 0);
        line->setVisible(shown);
        if (shown) {
            line->point1->setCoords(m_time, 0);
            line->point2->setCoords(m_time, 1);
        }
    }
    // Queued: scrubbing the slider coalesces into one repaint per frame.
    plot()->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace fieldlab
