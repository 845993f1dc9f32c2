#pragma once
// Counted access to a System: every evaluation of f and of the Jacobian goes through here.

#include "fieldlab/run_stats.h"
#include "fieldlab/system.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

/// Evaluates a System for one run and counts what it costs.
///
/// Steppers never call the System directly, so RunStats::fEvals is the true cost of a run. When the
/// system has no analytic Jacobian, jacobian() uses forward differences with the increment
/// δⱼ = √(ε · max(10⁻⁵, |xⱼ|)) (Hairer & Wanner's choice), each costing n evaluations of f.
class Evaluator {
public:
    Evaluator(const System &system, RunStats &stats);

    const System &system() const { return m_system; }
    RunStats &stats() { return m_stats; }
    int dimension() const { return m_n; }

    /// dxdt = f(x, t), counted.
    void f(double t, const Vector &x, Vector &dxdt)
    {
        ++m_stats.fEvals;
        m_system.evaluate(t, x, dxdt);
    }

    /// The forward-difference increment of component xj: δ = √(ε · max(10⁻⁵, |xj|)).
    static double differenceIncrement(double xj)
    {
        return std::sqrt(std::numeric_limits<double>::epsilon() * std::max(1e-5, std::abs(xj)));
    }

    /// J = ∂f/∂X at (x, t). fx, when given, must be f(x, t) (it saves one evaluation for differences).
    void jacobian(double t, const Vector &x, Matrix &J, const Vector *fx = nullptr);

private:
    const System &m_system;
    RunStats &m_stats;
    int m_n;
    Vector m_xPerturbed, m_fBase, m_fPerturbed;
};

} // namespace fieldlab
