#pragma once
// Tick positions a reader can read: 1, 2, 5 × 10ᵏ steps, or decades on a log axis.

#include <QString>

#include <vector>

namespace fieldlab {

struct Tick {
    double value;
    QString label;
};

/// About `target` ticks inside [lo, hi], at 1, 2 or 5 × 10ᵏ; labels with just enough digits.
std::vector<Tick> linearTicks(double lo, double hi, int target = 6);

/// The powers of ten inside [lo, hi] (lo > 0), labelled 10ᵏ; thinned to at most `maxCount`.
std::vector<Tick> logTicks(double lo, double hi, int maxCount = 8);

} // namespace fieldlab
