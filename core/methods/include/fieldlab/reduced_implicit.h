#pragma once
// Implicit one-stage methods on x'' = a(x, v) in the reduced m×m form (METHODS.md §6).

#include "fieldlab/conjugate_gradient.h"
#include "fieldlab/newton.h"
#include "fieldlab/second_order_system.h"
#include "fieldlab/sparse_assembly.h"
#include "fieldlab/stepper.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

namespace fieldlab {

/// The reduced system's matrix S = M − γ∂F/∂v − γ²∂F/∂x (pinned coordinates: identity rows and
/// columns), assembled on the pattern of the last call. The first call, and any whose force
/// Jacobians come with another pattern, sums their entries as triplets (SparseAssembler) and
/// records where each lands in S; the others add each entry straight into its place, in the same
/// order, so that S is the same to the bit: no triplet list (1.2 million at 128²), no sort and no
/// allocation.
class ReducedMatrixAssembly {
public:
    void assemble(const SecondOrderSystem &system, const SparseMatrix &dFdx, const SparseMatrix &dFdv, double gamma,
                  SparseMatrix &S);
    /// Whether the last assemble() kept the pattern of the one before.
    bool patternKept() const { return m_patternKept; }
    /// Whether each coordinate was pinned (SecondOrderSystem::isFixed) at the last assemble(): read
    /// once a coordinate, not once a matrix entry.
    const std::vector<char> &fixedCoordinates() const { return m_fixed; }

private:
    /// A compressed matrix's pattern: its column starts and row indices.
    struct Pattern {
        std::vector<int> outer, inner;
        bool matches(const SparseMatrix &J) const;
        void record(const SparseMatrix &J);
    };
    /// S's values on the recorded patterns: dFdv's entries, dFdx's, then the diagonal.
    void addInPlace(const SecondOrderSystem &system, const SparseMatrix &dFdx, const SparseMatrix &dFdv, double gamma,
                    SparseMatrix &S) const;
    /// S's term from a force-Jacobian entry (r, c) scaled by scale: 0 in a pinned row or column.
    double term(int r, int c, double scale, double value) const
    {
        return m_fixed[std::size_t(r)] || m_fixed[std::size_t(c)] ? 0.0 : scale * value;
    }
    /// S's term on the diagonal from the mass: 1 for a pinned coordinate (its identity row).
    double diagonal(int i, const Vector &mass) const { return m_fixed[std::size_t(i)] ? 1.0 : mass[i]; }

    std::vector<char> m_fixed;
    Triplets m_entries;
    SparseAssembler m_assembler;
    Pattern m_dFdvPattern, m_dFdxPattern;
    std::vector<int> m_slots; ///< S's value index of each entry, in the order addInPlace adds them
    bool m_slotsRecorded = false;
    bool m_patternKept = false;
};

/// The one-stage implicit method (b, c) of OneStageImplicit, with Δx eliminated:
/// Δx = h v0 + γ Δv (γ = h b c), and Newton on
/// R(Δv) = Δv − h(1 − b) a0 − h b a(x0 + cΔx, v0 + cΔv) = 0 with the sparse, mass-weighted matrix
/// S = M − γ ∂F/∂v − γ² ∂F/∂x  (for implicit Euler: Baraff & Witkin's (I − h∂f/∂v − h²∂f/∂x)).
/// Linearized mode is the course's single step S Δv = M h (a0 + h b c ∂a/∂x v0).
/// S is symmetric for springs and drag: sparse LDLᵀ, or — above kIterativeCoordinates unknowns —
/// Jacobi-preconditioned conjugate gradients (O(nnz), no fill-in; LDLᵀ when CG does not converge);
/// otherwise sparse LU. Full Newton on CG is inexact Newton: each correction solved only to the
/// relative residual ηₖ of Eisenstat and Walker's forcing term. Pinned coordinates get identity
/// rows.
class ReducedImplicit final : public Stepper {
public:
    /// Unknowns (2 per particle) from which symmetric systems are solved iteratively: a 45×45 cloth.
    static constexpr int kIterativeCoordinates = 4096;
    /// Relative residual ‖S δ − r‖/‖r‖ of the linearized step's one CG solve: to round-off.
    static constexpr double kLinearizedSolveTolerance = 1e-14;
    /// Bounds of the inexact Newton forcing term η: the first correction to 10 %, none beyond 1e-12.
    static constexpr double kMaxForcing = 0.1, kMinForcing = 1e-12;
    /// CG iterations allowed a solve of m unknowns before it counts as not converging.
    static constexpr int cgIterationCap(int m) { return m / 4 > 100 ? m / 4 : 100; }

    /// The forcing term ηₖ of inexact Newton from ηₖ₋₁ and the residual norms ‖Rₖ‖, ‖Rₖ₋₁‖
    /// (Eisenstat–Walker choice 2): small where Newton converges fast, so the last corrections are
    /// exact enough and the first ones cheap.
    static double inexactNewtonForcing(double previousForcing, double residual, double previousResidual);

    /// info: the catalogue entry of the dense method it replaces (same name, order, stability).
    ReducedImplicit(const SecondOrderSystem &system, const MethodInfo &info, double b, double c,
                    const NewtonDef &newton);

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    StepCode step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err) override;

private:
    bool assemble(Evaluator &f, double t, const Vector &x, double gamma);
    bool factorize(RunStats &stats, bool samePattern);
    bool solve(Vector &rhs);
    void stageState(const Vector &x, double h, const Vector &dv, Vector &stage) const;

    const SecondOrderSystem &m_system;
    MethodInfo m_info;
    double m_b, m_c;
    NewtonDef m_newton;
    int m_m = 0;
    SparseMatrix m_dFdx, m_dFdv, m_S;
    ReducedMatrixAssembly m_sAssembly;
    Eigen::SimplicialLDLT<SparseMatrix> m_ldlt;
    Eigen::SparseLU<SparseMatrix> m_lu;
    JacobiConjugateGradient m_cg;
    bool m_useCg = false, m_factored = false;
    double m_forcing = kMaxForcing, m_previousResidual = 0; ///< inexact Newton's ηₖ₋₁ and ‖Rₖ₋₁‖
    RunStats *m_counter = nullptr;
    bool m_useLu = false, m_patternAnalysed = false;
    Vector m_f0, m_fStage, m_stage, m_dv, m_rhs, m_v0, m_solution;
};

} // namespace fieldlab
