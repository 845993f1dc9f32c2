#pragma once
// Settings and the dense iteration matrix shared by the implicit methods (METHODS.md §5).

#include "fieldlab/small_lu.h"
#include "fieldlab/types.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace fieldlab {

/// How the implicit equations of a step are solved.
enum class NewtonMode {
    Full,       ///< Newton iterated to convergence, with Jacobian reuse (the general form)
    Linearized, ///< a single Newton step from X0 with J(X0): the course's linearised formulas
};

const char *newtonModeName(NewtonMode mode);
bool parseNewtonMode(std::string_view text, NewtonMode &mode);

struct NewtonDef {
    NewtonMode mode = NewtonMode::Full;
    int maxIterations = 20;      ///< iterations per attempt before the step counts as failed
    double tolerance = 1e-12;    ///< converged when max |δᵢ| / (1 + |Xᵢ|) ≤ tolerance
    double maxContraction = 0.9; ///< a ratio ‖δₖ‖/‖δₖ₋₁‖ above this is divergence
};

/// Whether the pivots of an LU factorisation are usable: all finite, and the smallest above
/// n·ε times the largest. A cheap stand-in for the condition number: rcond() costs ten times the
/// factorisation of a small matrix.
template <class Diagonal>
bool pivotsRegular(const Diagonal &pivots)
{
    using std::abs;
    double largest = 0, smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < pivots.size(); ++i) {
        const double p = abs(pivots[i]);
        if (!std::isfinite(p))
            return false;
        largest = std::max(largest, p);
        smallest = std::min(smallest, p);
    }
    return smallest > double(pivots.size()) * std::numeric_limits<double>::epsilon() * largest && smallest > 0;
}

/// The LU factorisation of M = I − γ J (γ = h·b·c), with a singularity check: Eigen's
/// PartialPivLU, or small_lu.h's for n ≤ kSmallLuMaxDimension when the owner asks for it (the
/// Rosenbrock and one-stage implicit methods). BDF keeps Eigen's for now: the other rounding
/// moves lesson 24's bdf figures (867 steps become 921), which its texts state.
class IterationMatrix {
public:
    IterationMatrix() = default;
    /// small: factor n ≤ kSmallLuMaxDimension with factorSmallLu.
    explicit IterationMatrix(bool small) : m_allowSmall(small) {}

    /// Factors I − γJ. Returns false when M is singular to working precision (or not finite).
    bool factor(const Matrix &J, double gamma);
    /// x ← M⁻¹ x (through a scratch vector: Eigen's aliased solve would allocate).
    void solve(Vector &x) const
    {
        if (m_small) {
            solveSmallLu(m_m, m_pivots, x, &m_inverseDiagonal);
            return;
        }
        m_scratch.noalias() = m_lu.solve(x);
        x.swap(m_scratch);
    }
    double gamma() const { return m_gamma; }
    bool valid() const { return m_valid; }
    void invalidate() { m_valid = false; }

private:
    Eigen::PartialPivLU<Matrix> m_lu;
    Matrix m_m;                // M, or its factors in place when m_small
    Eigen::VectorXi m_pivots;  // factorSmallLu's row swaps
    Vector m_inverseDiagonal;  // 1/uᵢᵢ of those factors
    mutable Vector m_scratch;
    double m_gamma = 0;
    bool m_valid = false;
    bool m_small = false;
    bool m_allowSmall = false;
};

} // namespace fieldlab
