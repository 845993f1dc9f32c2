#include "fieldlab/order_fit.h"

#include "fieldlab/methods.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

FitVerdict measurable(const WorkPrecisionResult &result, const WorkPrecisionPoint &p)
{
    const double scale = 1 + result.solutionScale;
    if (!p.ok())
        return FitVerdict::Failed;
    if (!std::isfinite(p.finalError) || p.finalError > kDivergedFactor * scale)
        return FitVerdict::Diverged;
    if (p.finalError > kSmallErrorFactor * scale)
        return FitVerdict::LargeError;
    if (p.finalError <= kReferenceMargin * result.referenceFinalError)
        return FitVerdict::AtReference;
    const double steps = double(std::max<std::int64_t>(p.accepted + p.rejected, 1));
    if (p.finalError <= steps * std::numeric_limits<double>::epsilon() * scale || !(fitVariable(p) > 0))
        return FitVerdict::AtRoundoff;
    return FitVerdict::OffStretch; // until a stretch takes it
}

} // namespace

const char *fitVerdictText(FitVerdict verdict)
{
    switch (verdict) {
    case FitVerdict::Used: return "used";
    case FitVerdict::Failed: return "the run failed";
    case FitVerdict::Diverged: return "diverged";
    case FitVerdict::LargeError: return "error not small against the solution";
    case FitVerdict::AtReference: return "at the reference's accuracy";
    case FitVerdict::AtRoundoff: return "at round-off";
    case FitVerdict::OffStretch: return "outside the asymptotic range";
    }
    return "";
}

bool isOutlier(FitVerdict verdict) { return verdict == FitVerdict::Failed || verdict == FitVerdict::Diverged; }

double fitVariable(const WorkPrecisionPoint &point)
{
    if (!point.adaptive)
        return point.parameter;
    return point.fEvals > 0 ? 1.0 / double(point.fEvals) : 0.0;
}

double OrderFit::fittedError(const WorkPrecisionPoint &point) const
{
    return asymptotic ? coefficient * std::pow(fitVariable(point), order) : kNaN;
}

OrderFit fitOrder(const WorkPrecisionResult &result, int methodIndex)
{
    OrderFit fit;
    fit.methodIndex = methodIndex;
    fit.order = fit.coefficient = kNaN;
    for (std::size_t i = 0; i < result.points.size(); ++i)
        if (result.points[i].methodIndex == methodIndex)
            fit.points.push_back(int(i));
    if (fit.points.empty())
        return fit;
    const WorkPrecisionPoint &first = result.points[std::size_t(fit.points.front())];
    fit.method = first.method;
    fit.adaptive = first.adaptive;
    if (const MethodInfo *info = findMethod(fit.method))
        fit.nominalOrder = info->order;

    // The points by decreasing x (coarse to fine), measurable ones only.
    std::vector<int> order; // positions in fit.points
    for (std::size_t k = 0; k < fit.points.size(); ++k) {
        fit.verdicts.push_back(measurable(result, result.points[std::size_t(fit.points[k])]));
        if (fit.verdicts.back() == FitVerdict::OffStretch)
            order.push_back(int(k));
    }
    auto x = [&](int k) { return fitVariable(result.points[std::size_t(fit.points[std::size_t(k)])]); };
    auto y = [&](int k) { return result.points[std::size_t(fit.points[std::size_t(k)])].finalError; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return x(a) > x(b); });
    // Equal x (two tolerances costing the same) have no slope between them: a stretch cannot cross them.
    std::vector<double> slopes;
    for (std::size_t i = 0; i + 1 < order.size(); ++i) {
        const double dx = std::log(x(order[i + 1]) / x(order[i]));
        slopes.push_back(dx != 0 ? std::log(y(order[i + 1]) / y(order[i])) / dx : kNaN);
    }
    // The longest stretch of consecutive points whose local slopes agree; the finer on a tie,
    // since the asymptotic regime is at small x.
    std::size_t bestFrom = 0, bestTo = 0; // points order[bestFrom..bestTo]
    for (std::size_t from = 0; from < slopes.size(); ++from) {
        double lo = slopes[from], hi = slopes[from];
        std::size_t to = from;
        while (to < slopes.size() && std::isfinite(slopes[to])) {
            lo = std::min(lo, slopes[to]);
            hi = std::max(hi, slopes[to]);
            if (hi - lo > kSlopeAgreement)
                break;
            ++to;
        }
        // slopes[from..to) agree: the points order[from..to].
        if (to > from && to - from >= bestTo - bestFrom)
            bestFrom = from, bestTo = to;
    }
    if (int(bestTo - bestFrom) + 1 < kMinimumStretch)
        return fit;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(bestTo - bestFrom + 1);
    for (std::size_t i = bestFrom; i <= bestTo; ++i) {
        const double lx = std::log(x(order[i])), ly = std::log(y(order[i]));
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        fit.verdicts[std::size_t(order[i])] = FitVerdict::Used;
    }
    fit.asymptotic = true;
    fit.order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    fit.coefficient = std::exp((sy - fit.order * sx) / n);
    fit.pointsUsed = int(n);
    fit.coarsestUsed = order[bestFrom];
    fit.finestUsed = order[bestTo];
    return fit;
}

std::vector<OrderFit> fitOrders(const WorkPrecisionResult &result)
{
    std::vector<int> methods;
    for (const WorkPrecisionPoint &p : result.points)
        if (std::find(methods.begin(), methods.end(), p.methodIndex) == methods.end())
            methods.push_back(p.methodIndex);
    std::sort(methods.begin(), methods.end());
    std::vector<OrderFit> fits;
    for (int m : methods)
        fits.push_back(fitOrder(result, m));
    return fits;
}

} // namespace fieldlab
