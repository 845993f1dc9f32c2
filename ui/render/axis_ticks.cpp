#include "render/axis_ticks.h"

#include <cmath>

namespace fieldlab {

std::vector<Tick> linearTicks(double lo, double hi, int target)
{
    std::vector<Tick> ticks;
    const double span = hi - lo;
    if (!(span > 0) || !std::isfinite(span))
        return ticks;
    const double raw = span / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    const bool scientific = std::abs(step) < 1e-3 || std::max(std::abs(lo), std::abs(hi)) >= 1e5;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
        const double value = std::abs(v) < step * 1e-9 ? 0.0 : v;
        ticks.push_back({value, scientific ? QString::number(value, 'g', 3) : QString::number(value, 'f', decimals)});
        if (ticks.size() > 100)
            break;
    }
    return ticks;
}

std::vector<Tick> logTicks(double lo, double hi, int maxCount)
{
    std::vector<Tick> ticks;
    if (!(lo > 0) || !(hi > lo))
        return ticks;
    const int first = int(std::ceil(std::log10(lo) - 1e-9)), last = int(std::floor(std::log10(hi) + 1e-9));
    const int stride = std::max(1, (last - first + maxCount) / maxCount);
    static const char *superscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    for (int k = first; k <= last; k += stride) {
        QString label = QStringLiteral("10");
        if (k < 0)
            label += QStringLiteral("⁻");
        for (QChar c : QString::number(std::abs(k)))
            label += QString::fromUtf8(superscripts[c.digitValue()]);
        ticks.push_back({std::pow(10.0, k), label});
    }
    return ticks;
}

} // namespace fieldlab
