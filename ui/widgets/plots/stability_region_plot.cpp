#include "widgets/plots/stability_region_plot.h"

#include <qcustomplot.h>

namespace fieldlab {

namespace {

const QColor kRegionFill(86, 180, 233, 110); // Okabe–Ito sky blue, translucent
const QColor kBoundary(0, 114, 178);         // blue
const QColor kInside(0, 158, 115);           // bluish green
const QColor kOutside(213, 94, 0);           // vermillion
const QColor kGrows(230, 159, 0);            // orange: outside where the problem itself grows
const QColor kTrail(0, 0, 0, 60);            // faint grey

} // namespace

StabilityRegionPlot::StabilityRegionPlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(false, false);
    // After every layout (a resize, an export at another size), before the axes are drawn.
    connect(plot(), &QCustomPlot::afterLayout, this, &StabilityRegionPlot::fitEqualAspect);
    rebuild();
}

void StabilityRegionPlot::setRegion(const QString &method, const StabilityRegion &region)
{
    m_method = method;
    m_region = region;
    setPoints(m_points);
}

void StabilityRegionPlot::setPoints(const std::vector<Complex> &hLambda, const std::vector<StepStability> &verdicts)
{
    m_points = hLambda;
    m_inside.clear();
    m_verdicts.clear();
    const bool judged = verdicts.size() == hLambda.size() && !verdicts.empty();
    if (hasStabilityRegion(m_method.toStdString()) || judged)
        for (std::size_t k = 0; k < m_points.size(); ++k) {
            m_verdicts.push_back(judged ? verdicts[k]
                                 : isStable(m_method.toStdString(), m_points[k]) ? StepStability::Inside
                                                                                 : StepStability::MethodUnstable);
            m_inside.push_back(m_verdicts.back() == StepStability::Inside);
        }
    rebuild();
}

void StabilityRegionPlot::setTrail(const std::vector<Complex> &hLambda)
{
    m_trail = hLambda;
    rebuild();
}

void StabilityRegionPlot::setNote(const QString &note)
{
    m_note = note;
    rebuild();
}

QString StabilityRegionPlot::complexText(Complex z)
{
    const auto number = [](double v) { return QString::number(v, 'g', 4); };
    if (std::abs(z.imag()) <= 1e-9 * std::abs(z))
        return number(z.real());
    const QString im = number(std::abs(z.imag())) + QStringLiteral("i");
    if (std::abs(z.real()) <= 1e-9 * std::abs(z))
        return (z.imag() < 0 ? QStringLiteral("-") : QString()) + im;
    return number(z.real()) + (z.imag() < 0 ? QStringLiteral(" − ") : QStringLiteral(" + ")) + im;
}

bool StabilityRegionPlot::anyOutside() const
{
    return std::find(m_verdicts.begin(), m_verdicts.end(), StepStability::MethodUnstable) != m_verdicts.end();
}

void StabilityRegionPlot::rebuild()
{
    clearPlot();
    QString title = m_method.isEmpty() ? tr("Stability region")
                                       : tr("Stability region of %1: |R(hλ)| ≤ 1").arg(m_method);
    if (anyOutside())
        title += tr("\nhλ outside: this step amplifies errors");
    else if (std::find(m_verdicts.begin(), m_verdicts.end(), StepStability::ProblemGrows) != m_verdicts.end())
        title += tr("\nhλ outside, but the exact solution grows too");
    if (!m_note.isEmpty())
        title += QLatin1Char('\n') + m_note;
    setLabels(title,
              tr("Re(hλ)"), tr("Im(hλ)"));
    const StabilityRegionDef &def = m_region.def;
    if (!m_region.modulus.empty()) {
        auto *map = new QCPColorMap(plot()->xAxis, plot()->yAxis);
        map->removeFromLegend(); // its legend icon would be its own (mostly transparent) picture
        map->setProperty(kNotFitted, true);
        map->data()->setSize(def.columns, def.rows);
        map->data()->setRange(QCPRange(def.re[0], def.re[1]), QCPRange(def.im[0], def.im[1]));
        for (int j = 0; j < def.rows; ++j)
            for (int i = 0; i < def.columns; ++i)
                map->data()->setCell(i, j, m_region.stableAt(i, j) ? 1.0 : 0.0);
        QCPColorGradient gradient;
        gradient.setColorStopAt(0, QColor(255, 255, 255, 0));
        gradient.setColorStopAt(1, kRegionFill);
        gradient.setLevelCount(2);
        map->setGradient(gradient);
        map->setDataRange(QCPRange(0, 1));
        map->setInterpolate(false);
        QCPGraph *swatch = addSeries(tr("stable: %1").arg(m_method), kRegionFill);
        swatch->setPen(Qt::NoPen);
        swatch->setBrush(kRegionFill);
        swatch->setScatterStyle(QCPScatterStyle::ssNone);
        bool first = true;
        for (const auto &line : m_region.boundary) {
            auto *curve = new QCPCurve(plot()->xAxis, plot()->yAxis);
            curve->setName(QStringLiteral("|R(hλ)| = 1"));
            curve->setPen(QPen(kBoundary, 2.5));
            QVector<double> re, im;
            for (Complex z : line) {
                re << z.real();
                im << z.imag();
            }
            curve->setData(re, im);
            if (!first)
                curve->removeFromLegend();
            first = false;
        }
    }
    if (!m_trail.empty()) {
        // The run's other steps: faint, small, under the points of the animation time.
        QVector<double> re, im;
        for (Complex z : m_trail) {
            re << z.real();
            im << z.imag();
        }
        QCPGraph *trail = addSeries(tr("hλ along the run"), kTrail);
        trail->setLineStyle(QCPGraph::lsNone);
        trail->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kTrail, kTrail, 4));
        trail->setData(re, im);
        trail->setProperty(kNotFitted, true);
    }
    for (StepStability kind : {StepStability::Inside, StepStability::MethodUnstable, StepStability::ProblemGrows}) {
        QVector<double> re, im;
        for (std::size_t k = 0; k < m_points.size() && k < m_verdicts.size(); ++k)
            if (m_verdicts[k] == kind) {
                re << m_points[k].real();
                im << m_points[k].imag();
            }
        if (kind == StepStability::ProblemGrows && re.isEmpty())
            continue; // its legend entry only where the problem grows
        const QColor color = kind == StepStability::Inside ? kInside : kind == StepStability::MethodUnstable ? kOutside : kGrows;
        QCPGraph *graph = addSeries(kind == StepStability::Inside           ? tr("hλ inside")
                                    : kind == StepStability::MethodUnstable ? tr("hλ outside")
                                                                             : tr("hλ outside: the problem grows"),
                                    color);
        graph->setLineStyle(QCPGraph::lsNone);
        graph->setScatterStyle(kind == StepStability::Inside
                                   ? QCPScatterStyle(QCPScatterStyle::ssDisc, color, color, 11)
                               : kind == StepStability::MethodUnstable
                                   ? QCPScatterStyle(QCPScatterStyle::ssCross, QPen(color, 3), Qt::NoBrush, 14)
                                   : QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(color.darker(), 2), color, 13));
        graph->setData(re, im);
    }
    // The axes of the complex plane.
    for (bool vertical : {true, false}) {
        auto *axis = new QCPItemStraightLine(plot());
        axis->point1->setCoords(0, 0);
        axis->point2->setCoords(vertical ? 0 : 1, vertical ? 1 : 0);
        axis->setPen(QPen(QColor(0, 0, 0, 120), 1));
    }
    // The view: the region's window, widened to every hλ.
    double x0 = def.re[0], x1 = def.re[1], y0 = def.im[0], y1 = def.im[1];
    for (Complex z : m_points) {
        x0 = std::min(x0, z.real() * 1.1);
        x1 = std::max(x1, z.real() * 1.1);
        y0 = std::min(y0, z.imag() * 1.1);
        y1 = std::max(y1, z.imag() * 1.1);
    }
    m_window = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    plot()->replot();
}

void StabilityRegionPlot::fitEqualAspect()
{
    // One unit of Re and of Im the same length on screen: Euler's disc must look like a disc.
    const QRect rect = plot()->axisRect()->rect();
    if (rect.width() <= 0 || rect.height() <= 0 || m_window.isEmpty())
        return;
    const double perPixel = std::max(m_window.width() / rect.width(), m_window.height() / rect.height());
    const QPointF c = m_window.center();
    plot()->xAxis->setRange(c.x() - perPixel * rect.width() / 2, c.x() + perPixel * rect.width() / 2);
    plot()->yAxis->setRange(c.y() - perPixel * rect.height() / 2, c.y() + perPixel * rect.height() / 2);
    plot()->axisRect()->update(QCPLayoutElement::upPreparation); // the ticks of the new ranges
}

} // namespace fieldlab
