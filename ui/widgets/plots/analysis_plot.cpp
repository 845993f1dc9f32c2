#include "widgets/plots/analysis_plot.h"

#include "render/scene_export.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QVBoxLayout>

#include <cmath>

namespace fieldlab {

namespace {

constexpr int kTickPoints = 11, kLabelPoints = 12, kTitlePoints = 14;

QFont pointFont(int points, bool bold = false)
{
    QFont font;
    font.setPointSize(points);
    font.setBold(bold);
    return font;
}

void styleAxis(QCPAxis *axis)
{
    axis->setTickLabelFont(pointFont(kTickPoints));
    axis->setLabelFont(pointFont(kLabelPoints));
    axis->setBasePen(QPen(Qt::black, 1.2));
    axis->setTickPen(QPen(Qt::black, 1.2));
    axis->grid()->setPen(QPen(QColor(0, 0, 0, 40), 1, Qt::DotLine));
}

} // namespace

AnalysisPlot::AnalysisPlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(320, 240);
    m_plot->plotLayout()->insertRow(0);
    m_title = new QCPTextElement(m_plot, QString(), pointFont(kTitlePoints, true));
    m_plot->plotLayout()->addElement(0, 0, m_title);
    styleAxis(m_plot->xAxis);
    styleAxis(m_plot->yAxis);
    // The legend in a column of its own at the right (inside the axes it covers some curve), and
    // the axes with it in a grid under the title, so that a long title does not squeeze the legend.
    m_plot->legend->setVisible(true);
    QCPAxisRect *axes = m_plot->axisRect();
    m_plot->plotLayout()->take(axes);
    auto *body = new QCPLayoutGrid;
    m_plot->plotLayout()->addElement(1, 0, body);
    body->addElement(0, 0, axes);
    auto *side = new QCPLayoutGrid;
    body->addElement(0, 1, side);
    body->setColumnStretchFactor(1, 0.001);
    side->setAutoMargins(QCP::msNone);
    side->setMargins(QMargins(4, 0, 12, 0));
    side->addElement(0, 0, m_plot->legend);
    side->setRowStretchFactor(0, 0.001);
    side->addElement(1, 0, new QCPLayoutElement(m_plot)); // pushes the legend to the top
    m_plot->legend->setMargins(QMargins(8, 4, 8, 4));
    m_plot->legend->setFont(pointFont(kTickPoints));
    m_plot->legend->setBrush(QColor(255, 255, 255, 220));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
}

QStringList AnalysisPlot::seriesNames() const
{
    QStringList names;
    for (int i = 0; i < m_plot->legend->itemCount(); ++i)
        if (auto *item = qobject_cast<QCPPlottableLegendItem *>(m_plot->legend->item(i)))
            names << item->plottable()->name();
    return names;
}

QString AnalysisPlot::exportTo(const QString &fileName, QSize size) const
{
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (size.width() <= 0 || size.height() <= 0)
        return tr("the size must be positive");
    if (auto problem = checkPictureFile(fileName))
        return fileName + QStringLiteral(": ") + *problem;
    // Drawn in memory and written in one piece, as the scene's pictures are (scene_export.h).
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = m_plot->toPixmap(size.width(), size.height()).save(&buffer, "PNG");
    } else if (suffix == QLatin1String("pdf")) {
        QPdfWriter writer(&buffer);
        writer.setResolution(96);
        writer.setPageSize(QPageSize(QSizeF(size) * (25.4 / 96.0), QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setTitle(m_title->text());
        writer.setCreator(QStringLiteral("FieldLab"));
        QCPPainter painter;
        ok = painter.begin(&writer);
        if (ok) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            const double scale = double(writer.width()) / size.width();
            painter.scale(scale, scale);
            m_plot->toPainter(&painter, size.width(), size.height());
            ok = painter.end();
        }
    } else {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(svgMetadataText(m_title->text()));
        QCPPainter painter;
        ok = painter.begin(&generator);
        if (ok) {
            m_plot->toPainter(&painter, size.width(), size.height());
            ok = painter.end();
        }
    }
    buffer.close();
    if (!ok)
        return tr("cannot draw '%1'").arg(fileName);
    if (auto problem = writePictureFile(fileName, bytes))
        return *problem;
    return {};
}

void AnalysisPlot::clearPlot()
{
    m_plot->clearPlottables();
    m_plot->clearItems();
}

QCPGraph *AnalysisPlot::addSeries(const QString &name, const QColor &color, bool inLegend)
{
    QCPGraph *graph = m_plot->addGraph();
    graph->setName(name);
    graph->setPen(QPen(color, 2.5));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, color, color, 6));
    if (!inLegend)
        graph->removeFromLegend();
    return graph;
}

void AnalysisPlot::setLogData(QCPGraph *graph, const QVector<double> &x, const QVector<double> &y, bool logX,
                              bool logY)
{
    QVector<double> keys, values;
    for (int i = 0; i < std::min(x.size(), y.size()); ++i) {
        const bool show = std::isfinite(x[i]) && std::isfinite(y[i]) && (!logX || x[i] > 0) && (!logY || y[i] > 0);
        if (show) {
            keys << x[i];
            values << y[i];
        }
    }
    graph->setData(keys, values, true); // the caller's order is the curve's (a sweep is not sorted by cost)
}

void AnalysisPlot::setAxisScale(QCPAxis *axis, bool log)
{
    axis->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (log) {
        QSharedPointer<QCPAxisTickerLog> ticker(new QCPAxisTickerLog);
        axis->setTicker(ticker);
        axis->setNumberFormat("eb");
        axis->setNumberPrecision(0);
    } else {
        axis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        axis->setNumberFormat("g");
        axis->setNumberPrecision(6);
    }
}

void AnalysisPlot::setLogAxes(bool logX, bool logY)
{
    setAxisScale(m_plot->xAxis, logX);
    setAxisScale(m_plot->yAxis, logY);
}

void AnalysisPlot::showSeries(const std::vector<PlotSeries> &series, bool logX, bool logY)
{
    clearPlot();
    for (const PlotSeries &s : series) {
        QCPGraph *graph = addSeries(s.name, s.color);
        graph->setScatterStyle(QCPScatterStyle::ssNone); // samples at every frame: a line reads better
        setLogData(graph, s.x, s.y, logX, logY);
    }
    rescaleAndReplot();
}

void AnalysisPlot::setLabels(const QString &title, const QString &x, const QString &y)
{
    m_title->setText(title);
    m_plot->xAxis->setLabel(x);
    m_plot->yAxis->setLabel(y);
}

void AnalysisPlot::rescaleAndReplot()
{
    bool first = true;
    for (int i = 0; i < m_plot->plottableCount(); ++i) {
        QCPAbstractPlottable *p = m_plot->plottable(i);
        if (p->property(kNotFitted).toBool() || p->interface1D() == nullptr || p->interface1D()->dataCount() == 0)
            continue;
        p->rescaleAxes(!first);
        first = false;
    }
    for (QCPAxis *axis : {m_plot->xAxis, m_plot->yAxis}) {
        QCPRange range = axis->range();
        if (axis->scaleType() == QCPAxis::stLogarithmic && range.lower > 0) {
            range.lower = std::pow(10.0, std::floor(std::log10(range.lower)));
            range.upper = std::pow(10.0, std::ceil(std::log10(range.upper)));
            if (range.upper <= range.lower)
                range.upper = range.lower * 10;
        } else {
            const double margin = range.size() > 0 ? 0.05 * range.size() : 1.0;
            range = QCPRange(range.lower - margin, range.upper + margin);
        }
        axis->setRange(range);
    }
    // Queued: an immediate replot inside an engine delivery flushed the whole window, the canvas
    // included, once per run (a moved seed took 48 ms instead of 9).
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace fieldlab
