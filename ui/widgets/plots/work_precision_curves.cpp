#include "widgets/plots/work_precision_curves.h"

#include <algorithm>
#include <cmath>

namespace fieldlab {

QStringList uniqueNames(const std::vector<std::string> &methods)
{
    QStringList names;
    for (std::size_t i = 0; i < methods.size(); ++i) {
        const int same = int(std::count(methods.begin(), methods.begin() + std::ptrdiff_t(i) + 1, methods[i]));
        names << QString::fromStdString(methods[i]) + (same > 1 ? QStringLiteral(" #%1").arg(same) : QString());
    }
    return names;
}

std::vector<CostCurve> costCurves(const WorkPrecisionResult &result, const std::vector<CurveStyle> &styles)
{
    std::vector<CostCurve> curves(styles.size());
    std::vector<double> nearest(styles.size(), INFINITY);
    for (std::size_t i = 0; i < styles.size(); ++i) {
        curves[i].name = styles[i].name;
        curves[i].color = styles[i].color;
    }
    for (const WorkPrecisionPoint &p : result.points) {
        if (p.methodIndex < 0 || std::size_t(p.methodIndex) >= curves.size())
            continue;
        CostCurve &c = curves[std::size_t(p.methodIndex)];
        c.fEvals << double(p.fEvals);
        c.seconds << p.wallSeconds;
        c.error << (p.ok() ? p.finalError : INFINITY);
        // The point nearest the integrator's own setting, in ratio, within 1 %.
        const double current = styles[std::size_t(p.methodIndex)].current;
        if (current > 0) {
            const double distance = std::abs(std::log(p.parameter / current));
            if (distance < std::log(1.01) && distance < nearest[std::size_t(p.methodIndex)]) {
                nearest[std::size_t(p.methodIndex)] = distance;
                c.current = int(c.error.size()) - 1;
            }
        }
    }
    return curves;
}

std::vector<ConvergenceCurve> convergenceCurves(const WorkPrecisionResult &result,
                                                const std::vector<CurveStyle> &styles)
{
    std::vector<ConvergenceCurve> curves;
    for (const OrderFit &fit : fitOrders(result)) {
        if (fit.methodIndex < 0 || std::size_t(fit.methodIndex) >= styles.size())
            continue;
        ConvergenceCurve c;
        c.name = styles[std::size_t(fit.methodIndex)].name;
        c.color = styles[std::size_t(fit.methodIndex)].color;
        c.slope = fit.slope;
        for (const WorkPrecisionPoint &p : result.points)
            if (p.methodIndex == fit.methodIndex) {
                c.h << p.parameter;
                c.error << (p.ok() ? p.finalError : INFINITY);
            }
        curves.push_back(std::move(c));
    }
    return curves;
}

} // namespace fieldlab
