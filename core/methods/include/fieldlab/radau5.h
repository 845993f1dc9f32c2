#pragma once
// Radau IIA of order 5 (3 stages, L-stable), after Hairer & Wanner's RADAU5: the stiff reference.

#include "fieldlab/newton.h"
#include "fieldlab/stepper.h"
#include "fieldlab/tolerance.h"

#include <Eigen/LU>
#include <Eigen/SparseLU>

#include <complex>
#include <vector>

namespace fieldlab {

/// Settings of Radau5 beyond the tolerance; defaults are RADAU5's.
struct Radau5Def {
    int maxNewtonIterations = 7;  ///< NIT
    double safety = 0.9;
    double minQuotient = 0.125;   ///< h_new ≤ 8 h_old
    double maxQuotient = 5.0;     ///< h_new ≥ h_old / 5
    double jacobianReuse = 0.001; ///< keep J when the Newton contraction was below this (THET)
    double hmin = 1e-12;
    double hmax = 1e300;
    /// Sparse LU when the system has a sparse Jacobian (System::hasSparseJacobian()); false: dense
    /// n×n matrices whatever the system.
    bool sparse = true;
};

/// Radau IIA order 5: the collocation equations solved by simplified Newton in the transformed
/// variables (one real n×n and one complex n×n LU per factorisation), the embedded error
/// estimate filtered by (I − hγ₀J)⁻¹, Gustafsson's predictive step control, and the collocation
/// polynomial as dense output. A Newton failure is a rejection with h halved.
///
/// Dense n×n by default (Hairer's DEC/DECC, fast on small n). For a system with a sparse Jacobian
/// (a particle scene) both matrices are sparse and factored by Eigen's SparseLU (COLAMD ordering,
/// analysed once per pattern), and nothing n×n is allocated; when J has the second-order form
/// [[0, D], [A, B]] (D diagonal) they are the m×m Schur complements c² − cB − AD (m = n/2).
class Radau5 final : public AdaptiveStepper {
public:
    /// info outlives the method (the registry's entries are static); tolerance is the internal one
    /// its error test works to (MethodEntry::internalTolerance: rtol' = 0.1 rtol^{2/3}).
    Radau5(const MethodInfo &info, const Tolerance &tolerance, const Radau5Def &def = {});
    /// With the registry's entry "radau5" and the user's tolerance, made internal by the entry.
    explicit Radau5(const Tolerance &tolerance, const Radau5Def &def = {});

    const MethodInfo &info() const override { return m_info; }
    void reset(int n) override;
    TryResult tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1) override;
    bool hasDenseOutput() const override { return true; }
    void denseOutput(double theta, Vector &out) const override;

private:
    bool factorize(double h);
    bool factorizeSparse(double h);
    /// Takes J at (t, x) into m_J or, sparse, m_sparseJ; false when it is not finite.
    bool takeJacobian(Evaluator &f, double t, const Vector &x);
    /// b ← (γ/h − J)⁻¹ b.
    void solveE1(Vector &b);
    /// (re + i·im) ← ((α + iβ)/h − J)⁻¹ (re + i·im).
    void solveE2(Vector &re, Vector &im);
    double estimateError(Evaluator &f, double t, const Vector &x, double h);

    const MethodInfo &m_info;
    double m_atol = 0, m_rtol = 0;  // RADAU5's internal tolerances derived from the user's
    Radau5Def m_def;
    int m_n = 0;

    Matrix m_J;
    /// γ/h − J, factored in place by factorReal() (radau5.cpp), with its row swaps.
    Matrix m_e1Matrix;
    Eigen::VectorXi m_e1Pivots;
    /// (α + iβ)/h − J, factored in place by factorComplex() (radau5.cpp), with its row swaps.
    Eigen::MatrixXcd m_e2Matrix;
    Eigen::VectorXi m_e2Pivots;

    using ComplexSparseMatrix = Eigen::SparseMatrix<std::complex<double>>;
    bool m_sparse = false;       // this run's path: sparse LU
    // J = [[0, D], [A, B]] with D diagonal (x' = D v: a second-order system written as X = (x, v)):
    // each system c w = J w + r is solved through its m×m Schur complement
    // (c² − cB − AD) w_v = c r_v + A r_x, w_x = (r_x + D w_v)/c, on half the unknowns with far less fill.
    bool m_secondOrder = false;
    int m_half = 0;
    Vector m_D;
    SparseMatrix m_sparseJ, m_A, m_B, m_AD, m_identity; // m_sparseJ: J as given (not second order)
    ComplexSparseMatrix m_complexJ, m_complexB, m_complexAD, m_complexIdentity;
    SparseMatrix m_e1Sparse;
    ComplexSparseMatrix m_e2Sparse;
    Eigen::SparseLU<SparseMatrix> m_e1Lu;
    Eigen::SparseLU<ComplexSparseMatrix> m_e2Lu;
    double m_e1Shift = 0;
    std::complex<double> m_e2Shift;
    // The pattern the LUs were analysed for (outer and inner indices); a new one is analysed again.
    std::vector<int> m_analysedOuter, m_analysedInner;
    Eigen::VectorXcd m_complexRhs, m_complexSolution, m_complexX;
    Vector m_realRhs, m_realSolution;
    bool m_haveJacobian = false, m_jacobianCurrent = false, m_factored = false;
    double m_factoredH = 0;

    Vector m_scale, m_f0, m_z1, m_z2, m_z3, m_w1, m_w2, m_w3, m_stage, m_k, m_errVec, m_tmp;
    // Collocation polynomial of the last accepted step (continuous output), around its end point.
    Vector m_cont0, m_cont1, m_cont2, m_cont3;
    double m_lastH = 0, m_lastT = 0;
    double m_f0T = 0;
    bool m_haveF0 = false, m_haveCont = false;

    double m_faccon = 1, m_theta = 1;
    double m_hAccepted = 0, m_errAccepted = 0;
    int m_acceptedCount = 0;
    int m_singularCount = 0;
    bool m_first = true, m_lastRejected = false;
    Vector m_x0Copy;
};

} // namespace fieldlab
