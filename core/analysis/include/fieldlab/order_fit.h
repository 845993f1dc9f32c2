#pragma once
// The empirical order of a method from its work–precision sweep, fitted only where the sweep is in
// the asymptotic regime: error ≈ C·xᵖ with x = h (fixed steps) or x = 1/(f evaluations)
// (adaptive: error ∝ N⁻ᵖ as the tolerance tightens). A point whose run failed, whose error is not
// small against the solution, or which is at the reference's accuracy or at round-off is left out
// with its reason; the fit is the least-squares slope over the longest run of the remaining
// consecutive points whose local slopes agree within kSlopeAgreement, and none when no such run of
// kMinimumStretch points exists — never a slope read off a curve that has not converged.

#include "fieldlab/work_precision.h"

#include <string>
#include <vector>

namespace fieldlab {

/// Local slopes of an asymptotic stretch lie within this of each other (largest − smallest).
constexpr double kSlopeAgreement = 0.1;
/// Points an asymptotic stretch needs (three local slopes).
constexpr int kMinimumStretch = 4;
/// A point whose error is more than this times (1 + max‖ref‖∞) has diverged: drawn at the edge.
constexpr double kDivergedFactor = 1e3;
/// A point whose error is above this times (1 + max‖ref‖∞) is not small enough to show an order.
constexpr double kSmallErrorFactor = 0.1;
/// A point whose error is within this factor of the reference's own is at the reference's accuracy.
constexpr double kReferenceMargin = 10;

/// Why a point is, or is not, in its method's fit.
enum class FitVerdict {
    Used,        ///< in the asymptotic stretch: fitted
    Failed,      ///< the run did not reach t1
    Diverged,    ///< error not finite or > kDivergedFactor·(1 + max‖ref‖∞): an outlier
    LargeError,  ///< error > kSmallErrorFactor·(1 + max‖ref‖∞): before the asymptotic regime
    AtReference, ///< error ≤ kReferenceMargin × the reference's own error
    AtRoundoff,  ///< error ≤ steps·ε·(1 + max‖ref‖∞): round-off, not truncation
    OffStretch,  ///< measurable, but its local slopes disagree with the stretch's
};

/// The words of a verdict, as the JSON and the table print them ("at the reference's accuracy").
const char *fitVerdictText(FitVerdict verdict);

/// Whether a point is drawn as an outlier at the plot's edge (failed or diverged), not on the axes.
bool isOutlier(FitVerdict verdict);

struct OrderFit {
    int methodIndex = 0;
    std::string method;
    bool adaptive = false;     ///< fitted against 1/(f evaluations), not h
    int nominalOrder = 0;      ///< the method's order (MethodInfo::order; 0: unknown method)
    bool asymptotic = false;   ///< an asymptotic stretch was found: order and coefficient apply
    double order = 0;          ///< fitted p of error ≈ C·xᵖ (NaN when not asymptotic)
    double coefficient = 0;    ///< C (NaN when not asymptotic)
    std::vector<int> points;   ///< this method's indices into WorkPrecisionResult::points, in sweep order
    std::vector<FitVerdict> verdicts; ///< one per entry of points
    int pointsUsed = 0;        ///< verdicts that are Used
    /// The stretch's ends: positions in points of its largest and smallest x (−1: none).
    int coarsestUsed = -1, finestUsed = -1;
    /// The fitted error at a point's x (NaN when not asymptotic).
    double fittedError(const WorkPrecisionPoint &point) const;
};

/// The variable a point is fitted against: h (fixed steps) or 1/(f evaluations) (adaptive).
double fitVariable(const WorkPrecisionPoint &point);

/// Fits method methodIndex of result.
OrderFit fitOrder(const WorkPrecisionResult &result, int methodIndex);

/// One fit per method of result, in method order (fixed-step and adaptive ones).
std::vector<OrderFit> fitOrders(const WorkPrecisionResult &result);

} // namespace fieldlab
