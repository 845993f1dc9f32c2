#pragma once
// Counted access to a System: every evaluation of f and of the Jacobian goes through here.

#include "fieldlab/run_stats.h"
#include "fieldlab/system.h"
#include "fieldlab/tolerance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace fieldlab {

/// Largest state dimension n given a dense n×n Jacobian (finite differences, or an implicit method
/// on a system without a sparse Jacobian): 4096, a 128 MiB matrix (radau5 keeps four of that size).
constexpr int kMaxDenseDimension = 4096;

/// The size of a dense n×n matrix of doubles, n²·8 bytes, as "51.2 GB" or "134 MB" (3 digits).
std::string denseMatrixSize(int n);

/// Why a dense n×n Jacobian is refused for n state components — "the field has n state components: a
/// dense n × n Jacobian would take B (at most 4096 components …)" — or nullopt when n ≤ kMaxDenseDimension.
std::optional<std::string> denseJacobianProblem(int n);

/// The floor of the difference increments for a run measured by tolerance: atol/rtol in the mixed
/// norm (the magnitude below which the absolute part dominates, 10⁻⁴ for atol 10⁻¹⁰ and rtol 10⁻⁶),
/// 0 (RADAU5's increment) for the absolute norm, which says nothing of the components' sizes.
double differenceFloor(const Tolerance &tolerance);

/// Evaluates a System for one run and counts what it costs.
///
/// Steppers never call the System directly, so RunStats::fEvals is the true cost of a run. When the
/// system has no analytic Jacobian, jacobian() uses forward differences, each costing n evaluations
/// of f. The increment of component j is δⱼ = √ε · max(|xⱼ|, s) when the run's tolerance gives the
/// size s below which a component counts as small (s = atol/rtol, setDifferenceFloor), and RADAU5's
/// δⱼ = √(ε · max(10⁻⁵, |xⱼ|)) when nothing does (fixed steps, analysis). The fixed 10⁻⁵ alone would
/// perturb a component that lives at 10⁻¹³ (Robertson's y2) by 5·10⁻¹¹ and give a Jacobian off by
/// orders of magnitude.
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

    /// The system's compiled steps (System::stepKernel), or null; a stepper that takes them counts
    /// their evaluations with countEvaluations().
    const StepKernel *kernel() const { return m_kernel; }
    /// k evaluations of f made by the kernel.
    void countEvaluations(std::int64_t k) { m_stats.fEvals += k; }

    /// The forward-difference increment of component xj: δ = √ε · max(|xj|, floor) for the floor
    /// of a tolerance, δ = √(ε · max(10⁻⁵, |xj|)) for floor 0 (no tolerance).
    static double differenceIncrement(double xj, double floor = 0)
    {
        constexpr double eps = std::numeric_limits<double>::epsilon();
        if (floor > 0)
            return std::sqrt(eps) * std::max(std::abs(xj), floor);
        return std::sqrt(eps * std::max(1e-5, std::abs(xj)));
    }

    /// Differences at the scale of a tolerance from now on: a component below floor in magnitude
    /// is perturbed by √ε·floor. Typically differenceFloor(tolerance); positive and finite.
    void setDifferenceFloor(double floor) { m_differenceFloor = floor; }

    /// J = ∂f/∂X at (x, t). fx, when given, must be f(x, t) (it saves one evaluation for differences).
    /// Throws std::length_error (denseJacobianProblem) beyond kMaxDenseDimension: callers refuse
    /// such systems up front, this is the backstop against an n×n allocation.
    void jacobian(double t, const Vector &x, Matrix &J, const Vector *fx = nullptr);

    /// J = ∂f/∂X at (x, t), sparse, counted as a Jacobian evaluation like jacobian(). Only for a
    /// system with hasSparseJacobian().
    void sparseJacobian(double t, const Vector &x, SparseMatrix &J)
    {
        ++m_stats.jacobianEvals;
        m_system.sparseJacobian(t, x, J);
    }

private:
    const System &m_system;
    RunStats &m_stats;
    int m_n;
    const StepKernel *m_kernel;
    double m_differenceFloor = 0; // 0: no tolerance, RADAU5's increment
    Vector m_xPerturbed, m_fBase, m_fPerturbed;
};

} // namespace fieldlab
