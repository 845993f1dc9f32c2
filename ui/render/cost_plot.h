#pragma once
// Accuracy against cost drawn by QPainter on any paint device (QtGui only): log–log final error
// against f evaluations or wall time, one polyline with markers per method, the integrator's
// current settings ringed, decade ticks, a legend. `fieldlab-cli bench --plot` draws it without
// Qt Widgets; the window's interactive AccuracyCostPlot shows the same curves and texts.

#include "fieldlab/order_fit.h"
#include "fieldlab/scene.h"
#include "fieldlab/work_precision.h"

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>

#include <string>
#include <vector>

namespace fieldlab {

/// The legend names of a list of methods: each method once, repeats numbered ("rk4", "rk4 #2").
QStringList uniqueNames(const std::vector<std::string> &methods);

/// How method i of a run is drawn.
struct CurveStyle {
    QString name;
    QColor color;
    double current = 0; ///< the integrator's own h or tolerance, ringed on its curve (0: none)
};

/// One method's sweep, in sweep order.
struct CostCurve {
    QString name;
    QColor color;
    QVector<double> fEvals;  ///< f evaluations of each point
    QVector<double> seconds; ///< wall time of each point, s
    QVector<double> error;   ///< final error ‖x(t1) − ref(t1)‖∞ (+∞ for a failed point)
    QVector<bool> outlier;   ///< failed or diverged (isOutlier): marked at the plot's top edge
    int current = -1;        ///< index of the point at the integrator's own h or tolerance (−1: none)
    QString label;           ///< the legend's text: fitLabel (name alone when empty)
    /// The fitted line, drawn over exactly its stretch: from point fitFrom to point fitTo (indices
    /// as above; −1: no fit), at the fitted errors fitError[0], fitError[1].
    int fitFrom = -1, fitTo = -1;
    double fitError[2] = {0, 0};
};

/// The legend text of a method's fit: "rk4: 3.98 (order 4)", or "rk4: no asymptotic range in this
/// sweep" (translated, context "CostPlot"); the CLI prints the same words.
QString fitLabel(const QString &name, const OrderFit &fit);

/// One curve per style (index = WorkPrecisionPoint::methodIndex), points in sweep order, with the
/// method's fit (fitOrder); the point whose h or tolerance is within 1 % of the style's current one
/// is the curve's current point.
std::vector<CostCurve> costCurves(const WorkPrecisionResult &result, const std::vector<CurveStyle> &styles);

/// What the horizontal axis counts.
enum class CostAxis { Evaluations, WallTime };

/// The picture's texts, translated (context "CostPlot"): the window's plot shows the same ones.
struct CostPlotTexts {
    QString title;           ///< "Accuracy against cost"
    QString costLabel;       ///< "f evaluations" or "wall time, s"
    QString errorLabel;      ///< "error at t1, ‖x − x_ref‖∞"
    QString currentSettings; ///< the legend entry of the rings
    QString outliers;        ///< the legend entry of the points marked at the edge
};
CostPlotTexts costPlotTexts(CostAxis axis);
/// The name of the ring on a curve: "rk4: current settings".
QString currentSettingsOf(const QString &curveName);

/// The accuracy-vs-cost picture of a set of curves.
class CostPlot {
public:
    explicit CostPlot(std::vector<CostCurve> curves, CostAxis axis = CostAxis::Evaluations);

    /// The axes' ranges (log–log): the drawn points' cost and error widened to whole decades
    /// (10⁰…10¹ on an axis without any point); outliers count for the cost only, never the error.
    const ViewDef &view() const { return m_view; }
    const CostPlotTexts &texts() const { return m_texts; }
    /// The legend's entries in order: each curve's label (its name and fit), then "current
    /// settings" when a ring is drawn, then the outliers' entry when one is marked.
    QStringList legendNames() const;

    /// The axes' rectangle inside target, after the margins of the title, the tick labels, the
    /// axis titles and (on the right) the legend.
    QRectF plotRect(const QRectF &target) const;
    /// Where the point (cost, error) is drawn when the picture fills target.
    QPointF toPixel(const QRectF &target, double cost, double error) const;
    /// Whether a point has a place on the axes: cost and error finite and positive.
    static bool drawable(double cost, double error);
    /// The cost coordinates of curve on axis: its f evaluations or its wall times.
    static const QVector<double> &costs(const CostCurve &curve, CostAxis axis);
    /// Whether curve's current-settings point is ringed on axis: it exists and is drawable.
    static bool ringed(const CostCurve &curve, CostAxis axis);
    /// Whether point i of curve is on the axes: drawable and not an outlier.
    static bool onAxes(const CostCurve &curve, CostAxis axis, int i);
    /// Whether point i of curve is an outlier with a place on the cost axis (marked at the edge).
    static bool markedOutlier(const CostCurve &curve, CostAxis axis, int i);

    /// Paints the whole picture, its white background included, into target.
    void paint(QPainter &painter, const QRectF &target) const;

    /// The size of a picture in a file when none is given, pixels.
    static QSize defaultExportSize() { return {1200, 800}; }

private:
    double legendWidth() const;
    void paintAxes(QPainter &p, const QRectF &plot, const QRectF &target) const;
    void paintLegend(QPainter &p, const QRectF &plot) const;
    /// The outliers' marker: a hollow triangle of kOutlierSize px whose tip is at edge.
    static void paintOutlier(QPainter &p, const QPointF &edge, const QColor &color);

    std::vector<CostCurve> m_curves;
    CostAxis m_axis;
    CostPlotTexts m_texts;
    ViewDef m_view;
};

/// Writes plot to fileName as PNG, SVG or PDF (by the extension) at size pixels, whole or not at
/// all (exportPainting). Returns false and sets error (naming the file and why) on failure.
bool exportCostPlot(const CostPlot &plot, const QString &fileName, const QSize &size, QString *error);

} // namespace fieldlab
