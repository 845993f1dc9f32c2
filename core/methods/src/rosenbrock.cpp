#include "fieldlab/rosenbrock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

RosenbrockTableau rosenbrockTableau(const Matrix &alpha, const Matrix &gammaMatrix, const Vector &b, const Vector &e,
                                    bool lastStageAtSolution)
{
    const int s = int(b.size());
    RosenbrockTableau t;
    t.gamma = gammaMatrix(0, 0);
    // Γ⁻¹ by forward substitution: its upper part is exactly 0, so a weight that is 0 in the
    // method's own form (rosenbrock23's m₃) stays 0 and the FSAL stage sits exactly at X1.
    const Matrix inverse = gammaMatrix.triangularView<Eigen::Lower>().solve(Matrix::Identity(s, s));
    t.a = (alpha * inverse).triangularView<Eigen::StrictlyLower>();
    t.c = -inverse.triangularView<Eigen::StrictlyLower>().toDenseMatrix();
    t.m = (b.transpose() * inverse).transpose();
    t.e = (e.transpose() * inverse).transpose();
    t.alpha = alpha.rowwise().sum();
    t.gammaSum = gammaMatrix.rowwise().sum();
    t.lastStageAtSolution = lastStageAtSolution;
    return t;
}

ButcherTableau stabilityTableau(const RosenbrockTableau &t)
{
    const int s = t.stages();
    // Back from (a, C, m) to the method's own form: Γ⁻¹ = diag(1/γ) − C, α = aΓ, b = mᵀΓ.
    Matrix gammaInverse = -t.c;
    gammaInverse.diagonal().setConstant(1.0 / t.gamma);
    const Matrix gammaMatrix = gammaInverse.triangularView<Eigen::Lower>().solve(Matrix::Identity(s, s));
    ButcherTableau butcher;
    butcher.a = (t.a * gammaMatrix + gammaMatrix).triangularView<Eigen::Lower>();
    butcher.b = (t.m.transpose() * gammaMatrix).transpose();
    butcher.c = butcher.a.rowwise().sum();
    return butcher;
}

RosenbrockTableau rosenbrock23Tableau()
{
    const double r2 = std::sqrt(2.0);
    const double d = 1.0 / (2.0 + r2), e32 = 6.0 + r2;
    // ode23s in the form (I − hdJ) Kᵢ = h f(X0 + Σ αᵢⱼKⱼ) + hJ Σ γᵢⱼKⱼ + γᵢh²T with Kᵢ = h kᵢ: its
    // f1 and f0 in k3 are W K2 + hdJK1 and W K1 − h²dT, which gives γ₃ = (d(e32 − 2), −e32·d, d).
    Matrix alpha = Matrix::Zero(3, 3);
    alpha(1, 0) = 0.5;
    alpha(2, 1) = 1.0;
    Matrix gammaMatrix = Matrix::Zero(3, 3);
    gammaMatrix.diagonal().setConstant(d);
    gammaMatrix(1, 0) = -d;
    gammaMatrix(2, 0) = d * (e32 - 2.0);
    gammaMatrix(2, 1) = -e32 * d;
    const Vector b = (Vector(3) << 0.0, 1.0, 0.0).finished();
    const Vector e = (Vector(3) << 1.0 / 6, -1.0 / 3, 1.0 / 6).finished(); // h/6 (k1 − 2k2 + k3)
    return rosenbrockTableau(alpha, gammaMatrix, b, e, true);
}

RosenbrockTableau rodas4Tableau()
{
    // ROCOEF, METH = 1, of Hairer & Wanner's rodas.f, digit for digit (A, C, the nodes C2…C4 and
    // D1…D4 = γᵢ). Stages 5 and 6 are at c = 1 and γ₅ = γ₆ = 0 (stiffly accurate): a6ⱼ = a5ⱼ, a65 = 1,
    // m = (a51, a52, a53, a54, 1, 1), and the estimate is u6 itself.
    RosenbrockTableau t;
    t.gamma = 0.25;
    t.a = Matrix::Zero(6, 6);
    t.c = Matrix::Zero(6, 6);
    t.a(1, 0) = 1.544;
    t.a(2, 0) = 0.9466785280815826;
    t.a(2, 1) = 0.2557011698983284;
    t.a(3, 0) = 3.314825187068521;
    t.a(3, 1) = 2.896124015972201;
    t.a(3, 2) = 0.9986419139977817;
    t.a(4, 0) = 1.221224509226641;
    t.a(4, 1) = 6.019134481288629;
    t.a(4, 2) = 12.53708332932087;
    t.a(4, 3) = -0.6878860361058950;
    t.a.row(5).head(4) = t.a.row(4).head(4);
    t.a(5, 4) = 1.0;
    t.c(1, 0) = -5.6688;
    t.c(2, 0) = -2.430093356833875;
    t.c(2, 1) = -0.2063599157091915;
    t.c(3, 0) = -0.1073529058151375;
    t.c(3, 1) = -9.594562251023355;
    t.c(3, 2) = -20.47028614809616;
    t.c(4, 0) = 7.496443313967647;
    t.c(4, 1) = -10.24680431464352;
    t.c(4, 2) = -33.99990352819905;
    t.c(4, 3) = 11.70890893206160;
    t.c(5, 0) = 8.083246795921522;
    t.c(5, 1) = -7.981132988064893;
    t.c(5, 2) = -31.52159432874371;
    t.c(5, 3) = 16.31930543123136;
    t.c(5, 4) = -6.058818238834054;
    t.m = (Vector(6) << t.a(4, 0), t.a(4, 1), t.a(4, 2), t.a(4, 3), 1.0, 1.0).finished();
    t.e = (Vector(6) << 0, 0, 0, 0, 0, 1.0).finished();
    t.alpha = (Vector(6) << 0, 0.386, 0.21, 0.63, 1.0, 1.0).finished();
    // γ₄ = −0.0362 as in rodas.f (the row sum of the Γ these C and γ give; Boost.Odeint's
    // rosenbrock4 has +0.0362, which only a field that depends on t would notice).
    t.gammaSum = (Vector(6) << 0.25, -0.1043, 0.1035, -0.3620000000000023e-01, 0, 0).finished();
    return t;
}

void Rosenbrock::reset(int n)
{
    m_n = n;
    m_J.resize(n, n);
    m_u.resize(std::size_t(m_tableau.stages()));
    for (Vector &u : m_u) // in place: a kept stepper's next run allocates nothing
        u.setZero(n);
    m_cOverH.assign(std::size_t(m_tableau.stages()), 0.0);
    for (Vector *v : {&m_f0, &m_dfdt, &m_stage, &m_fStage, &m_fLast, &m_pointX})
        v->setZero(n);
    m_matrix.invalidate();
    m_haveDerivatives = m_haveF0 = m_haveLast = false;
}

void Rosenbrock::seedDerivative(double t, const Vector &x, const Vector &fx)
{
    m_f0 = fx;
    m_pointT = t;
    m_pointX = x;
    m_haveF0 = true;
    m_haveDerivatives = false;
}

void Rosenbrock::accept()
{
    if (!m_haveLast)
        return;
    // f(t + h, X1) of the last stage is the next step's f0 (its X1 is m_stage, see step()).
    m_f0.swap(m_fLast);
    m_pointX.swap(m_stage);
    m_pointT = m_lastT;
    m_haveF0 = true;
    m_haveDerivatives = false;
    m_haveLast = false;
}

bool Rosenbrock::takeDerivatives(Evaluator &f, double t, const Vector &x, double h)
{
    const bool samePoint = m_pointT == t && m_pointX == x;
    if (samePoint && m_haveDerivatives)
        return true; // a retry after a rejection: only h changed
    if (!samePoint || !m_haveF0) {
        f.f(t, x, m_f0);
        m_pointT = t;
        m_pointX = x;
        m_haveF0 = true;
    }
    m_haveDerivatives = false;
    m_matrix.invalidate();
    if (!m_f0.allFinite())
        return false;
    f.jacobian(t, x, m_J, &m_f0);
    if (f.system().isAutonomous()) {
        // ∂f/∂t ≡ 0 (System::isAutonomous): no difference, one f a step fewer (Boost's rosenbrock4
        // takes the same shortcut for its autonomous problems through a zero dfdt).
        m_dfdt.setZero();
        m_dfdtZero = true;
        if (!m_J.allFinite())
            return false;
        m_haveDerivatives = true;
        return true;
    }
    // ∂f/∂t by one difference toward t + h, δ = √ε·max(|t|, 1) but at most |h|: f is never
    // evaluated outside the step (SciPy #17341, METHODS.md §9); δ made exact, (t + δ) − t.
    const double size = std::min(std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(t), 1.0), std::abs(h));
    const double delta = (t + std::copysign(size, h)) - t;
    if (delta == 0.0)
        return false; // |h| below the resolution of t: no step can be made here
    f.f(t + delta, x, m_fStage);
    m_dfdt = (m_fStage - m_f0) / delta;
    m_dfdtZero = false;
    if (!m_J.allFinite() || !m_dfdt.allFinite())
        return false;
    m_haveDerivatives = true;
    return true;
}

StepCode Rosenbrock::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err)
{
    const RosenbrockTableau &tab = m_tableau;
    const int s = tab.stages();
    m_haveLast = false;
    if (!takeDerivatives(f, t, x, h))
        return StepCode::NonFinite;
    const double hg = h * tab.gamma;
    if (!m_matrix.valid() || m_matrix.gamma() != hg) {
        ++f.stats().luDecompositions;
        if (!m_matrix.factor(m_J, hg))
            return StepCode::SingularMatrix;
    }
    // Each combination is one loop over the components with the stage sums inside: on the 2 and 3
    // equations of the lessons, one Eigen expression per term (60 a RODAS step) cost more than the
    // arithmetic (Boost's rosenbrock4 writes its stages the same way).
    const int n = m_n;
    const double *x0 = x.data();
    bool finite = true;
    for (int i = 0; i < s; ++i) {
        const Vector *fi = &m_f0;
        if (i > 0) {
            double *stage = m_stage.data();
            for (int k = 0; k < n; ++k) {
                double v = x0[k];
                for (int j = 0; j < i; ++j)
                    if (const double a = tab.a(i, j); a != 0.0)
                        v += a * m_u[std::size_t(j)][k];
                stage[k] = v;
            }
            f.f(t + tab.alpha[i] * h, m_stage, m_fStage);
            fi = &m_fStage;
        }
        for (int j = 0; j < i; ++j)
            m_cOverH[std::size_t(j)] = tab.c(i, j) / h; // once per stage, not per component
        double *u = m_u[std::size_t(i)].data();
        const double *fv = fi->data();
        const double dt = m_dfdtZero ? 0.0 : tab.gammaSum[i] * h; // the weight of ∂f/∂t
        for (int k = 0; k < n; ++k) {
            double v = fv[k];
            for (int j = 0; j < i; ++j)
                if (const double c = m_cOverH[std::size_t(j)]; c != 0.0)
                    v += c * m_u[std::size_t(j)][k];
            if (dt != 0.0)
                v += dt * m_dfdt[k];
            u[k] = v;
        }
        // (I/(hγ) − J)⁻¹ = hγ (I − hγJ)⁻¹.
        m_matrix.solve(m_u[std::size_t(i)]);
        for (int k = 0; k < n; ++k) {
            u[k] *= hg;
            finite = finite && std::isfinite(u[k]);
        }
        if (!finite)
            return StepCode::NonFinite;
    }
    x1.resize(n); // no allocation once sized
    double *out = x1.data();
    for (int k = 0; k < n; ++k) {
        double v = x0[k];
        for (int i = 0; i < s; ++i)
            if (const double m = tab.m[i]; m != 0.0)
                v += m * m_u[std::size_t(i)][k];
        out[k] = v;
        finite = finite && std::isfinite(v);
    }
    if (err != nullptr) {
        err->resize(n);
        double *e = err->data();
        for (int k = 0; k < n; ++k) {
            double v = 0;
            for (int i = 0; i < s; ++i)
                if (const double w = tab.e[i]; w != 0.0)
                    v += w * m_u[std::size_t(i)][k];
            e[k] = v;
        }
    }
    if (!finite)
        return StepCode::NonFinite;
    if (tab.lastStageAtSolution) {
        // The last stage evaluated f at (t + h, X1): kept for the next step if this one is accepted.
        m_fLast.swap(m_fStage);
        m_stage = x1;
        m_lastT = t + h;
        m_haveLast = true;
    }
    return StepCode::Ok;
}

} // namespace fieldlab
