#pragma once
// The frame every analysis plot shares: a QCustomPlot styled for a projector (11 pt and up, the
// integrators' colour-blind-safe colours), log axes where asked, a legend, and export to PNG, SVG
// and PDF by the file's extension.

#include "render/cost_plot.h" // CurveStyle, uniqueNames: what the plots share with the exported picture

#include <QColor>
#include <QSize>
#include <QStringList>
#include <QWidget>

#include <vector>

class QCPAxis;
class QCPGraph;
class QCPTextElement;
class QCustomPlot;

namespace fieldlab {

/// A named series of (x, y) samples of one integrator.
struct PlotSeries {
    QString name;
    QColor color;
    QVector<double> x, y;
};

class AnalysisPlot : public QWidget {
    Q_OBJECT

public:
    explicit AnalysisPlot(QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }

    /// The names of the legend's entries, in order: one per series the plot shows.
    QStringList seriesNames() const;

    /// Writes the plot to fileName as PNG, SVG or PDF (by the extension) at size (pixels, or
    /// points for PDF). Returns an empty string, or why it could not.
    QString exportTo(const QString &fileName, QSize size = QSize(1200, 800)) const;

    /// The size a headless export uses when none is given.
    static QSize defaultExportSize() { return QSize(1200, 800); }

protected:
    /// Removes every graph, curve and item (a plot shows one computation at a time).
    void clearPlot();
    /// A graph in color: a 2.5 px line with markers; not listed in the legend unless inLegend.
    QCPGraph *addSeries(const QString &name, const QColor &color, bool inLegend = true);
    /// Drops the points a log axis cannot show (non-finite, ≤ 0) and adds what is left to graph.
    static void setLogData(QCPGraph *graph, const QVector<double> &x, const QVector<double> &y, bool logX,
                           bool logY);
    /// A log (ticks at powers of ten, "10ⁿ" labels) or linear scale on axis.
    static void setAxisScale(QCPAxis *axis, bool log);
    void setLogAxes(bool logX, bool logY);
    /// Replaces the plot's content with one line per series (time plots: linear x, log y).
    void showSeries(const std::vector<PlotSeries> &series, bool logX, bool logY);
    void setLabels(const QString &title, const QString &x, const QString &y);
    /// Fits the axes to the data of every plottable without this property set (log axes by whole
    /// decades) and repaints.
    static constexpr const char *kNotFitted = "notFitted";
    void rescaleAndReplot();

private:
    QCustomPlot *m_plot;
    QCPTextElement *m_title;
};

} // namespace fieldlab
