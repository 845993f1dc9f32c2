#include "widgets/plots/step_size_plot.h"

#include <qcustomplot.h>

namespace fieldlab {

StepSizePlot::StepSizePlot(QWidget *parent) : AnalysisPlot(parent)
{
    setLogAxes(false, true);
    setSeries({});
}

void StepSizePlot::setSeries(const std::vector<StepSeries> &series)
{
    clearPlot();
    setLabels(tr("Step size along the trajectory"), QStringLiteral("t"), tr("step size h"));
    for (const StepSeries &s : series) {
        QCPGraph *accepted = addSeries(s.name, s.color);
        accepted->setLineStyle(QCPGraph::lsStepLeft); // h holds over its step
        accepted->setScatterStyle(QCPScatterStyle::ssNone);
        // A step drawn from its start holds its h to its end: close the last one at t_end.
        QVector<double> t = s.t, h = s.h;
        if (!t.isEmpty()) {
            const double direction = t.size() > 1 && t[1] < t[0] ? -1.0 : 1.0;
            t << t.last() + direction * h.last();
            h << h.last();
        }
        setLogData(accepted, t, h, false, true);
        if (s.rejectedT.isEmpty())
            continue;
        QCPGraph *rejected = addSeries(tr("%1: rejected").arg(s.name), s.color);
        rejected->setLineStyle(QCPGraph::lsNone);
        rejected->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QPen(s.color, 2), Qt::NoBrush, 10));
        setLogData(rejected, s.rejectedT, s.rejectedH, false, true);
    }
    rescaleAndReplot();
}

} // namespace fieldlab
