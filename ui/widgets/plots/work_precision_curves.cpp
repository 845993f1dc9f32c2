#include "widgets/plots/work_precision_curves.h"

#include <cmath>

namespace fieldlab {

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
