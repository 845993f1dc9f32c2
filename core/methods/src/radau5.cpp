#include "fieldlab/radau5.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/small_lu.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

// Radau IIA (order 5) nodes and the constants of Hairer & Wanner's RADAU5.
const double kSqrt6 = std::sqrt(6.0);
const double c1 = (4.0 - kSqrt6) / 10.0, c2 = (4.0 + kSqrt6) / 10.0;
const double c1m1 = c1 - 1.0, c2m1 = c2 - 1.0, c1mc2 = c1 - c2;
const double dd1 = -(13.0 + 7.0 * kSqrt6) / 3.0, dd2 = (-13.0 + 7.0 * kSqrt6) / 3.0, dd3 = -1.0 / 3.0;
// Eigenvalues of A⁻¹: γ (real) and α ± iβ; T brings A⁻¹ to block-diagonal form.
const double kGamma = 30.0 / (6.0 + std::cbrt(81.0) - std::cbrt(9.0));
const double kAlpha = [] {
    const double a = (12.0 - std::cbrt(81.0) + std::cbrt(9.0)) / 60.0;
    const double b = (std::cbrt(81.0) + std::cbrt(9.0)) * std::sqrt(3.0) / 60.0;
    return a / (a * a + b * b);
}();
const double kBeta = [] {
    const double a = (12.0 - std::cbrt(81.0) + std::cbrt(9.0)) / 60.0;
    const double b = (std::cbrt(81.0) + std::cbrt(9.0)) * std::sqrt(3.0) / 60.0;
    return b / (a * a + b * b);
}();
constexpr double t11 = 9.1232394870892942792e-02, t12 = -0.14125529502095420843,
                 t13 = -3.0029194105147424492e-02;
constexpr double t21 = 0.24171793270710701896, t22 = 0.20412935229379993199,
                 t23 = 0.38294211275726193779;
constexpr double t31 = 0.96604818261509293619;
constexpr double ti11 = 4.3255798900631553510, ti12 = 0.33919925181580986954,
                 ti13 = 0.54177053993587487119;
constexpr double ti21 = -4.1787185915519047273, ti22 = -0.32768282076106238708,
                 ti23 = 0.47662355450055045196;
constexpr double ti31 = -0.50287263494578687595, ti32 = 2.5719269498556054292,
                 ti33 = -0.59603920482822492497;

constexpr double kRoundoff = std::numeric_limits<double>::epsilon();

// The complex system ((α + iβ)/h − J) w = r in real arithmetic, after Hairer's DECC and SOLC:
// pivots chosen by |Re| + |Im| and one reciprocal per pivot. Eigen's PartialPivLU on std::complex
// scores every candidate pivot with |z| (a hypot call) and divides through __divdc3 (the C99
// complex division with its inf/NaN cases): on the 2- and 3-equation problems of the lessons that
// was a sixth of a radau5 step.
bool factorComplex(Eigen::MatrixXcd &a, Eigen::VectorXi &pivots)
{
    const int n = int(a.rows());
    for (int k = 0; k < n; ++k) {
        if (!pivotInto(a, k, pivots, [](std::complex<double> v) { return std::abs(v.real()) + std::abs(v.imag()); }))
            return false;
        const double pr = a(k, k).real(), pi = a(k, k).imag(), d = pr * pr + pi * pi;
        const double ir = pr / d, ii = -pi / d; // 1 / a(k, k)
        for (int i = k + 1; i < n; ++i) {
            const double xr = a(i, k).real(), xi = a(i, k).imag();
            a(i, k) = {xr * ir - xi * ii, xr * ii + xi * ir};
        }
        for (int j = k + 1; j < n; ++j) {
            const double ur = a(k, j).real(), ui = a(k, j).imag();
            if (ur == 0 && ui == 0)
                continue;
            for (int i = k + 1; i < n; ++i) {
                const double lr = a(i, k).real(), li = a(i, k).imag();
                a(i, j) -= std::complex<double>(lr * ur - li * ui, lr * ui + li * ur);
            }
        }
    }
    return true;
}

/// Solves with the factors of factorComplex(): (re + i·im) is the right-hand side on entry and the
/// solution on return.
void solveComplex(const Eigen::MatrixXcd &lu, const Eigen::VectorXi &pivots, Vector &re, Vector &im)
{
    const int n = int(lu.rows());
    for (int k = 0; k < n; ++k) {
        const int p = pivots[k];
        if (p != k) {
            std::swap(re[k], re[p]);
            std::swap(im[k], im[p]);
        }
    }
    for (int i = 1; i < n; ++i) { // L y = b, unit diagonal
        double sr = re[i], si = im[i];
        for (int j = 0; j < i; ++j) {
            const double lr = lu(i, j).real(), li = lu(i, j).imag();
            sr -= lr * re[j] - li * im[j];
            si -= lr * im[j] + li * re[j];
        }
        re[i] = sr;
        im[i] = si;
    }
    for (int i = n - 1; i >= 0; --i) { // U x = y
        double sr = re[i], si = im[i];
        for (int j = i + 1; j < n; ++j) {
            const double ur = lu(i, j).real(), ui = lu(i, j).imag();
            sr -= ur * re[j] - ui * im[j];
            si -= ur * im[j] + ui * re[j];
        }
        const double dr = lu(i, i).real(), di = lu(i, i).imag(), d = dr * dr + di * di;
        re[i] = (sr * dr + si * di) / d;
        im[i] = (si * dr - sr * di) / d;
    }
}

} // namespace

Radau5::Radau5(const Tolerance &tolerance, const Radau5Def &def)
    : Radau5(findMethodEntry("radau5")->info, findMethodEntry("radau5")->internalTolerance(tolerance), def)
{
}

Radau5::Radau5(const MethodInfo &info, const Tolerance &tolerance, const Radau5Def &def)
    : m_info(info), m_def(def)
{
    // tolerance is the internal one (MethodEntry::internalTolerance: RADAU5's rtol' = 0.1 rtol^{2/3}).
    const bool mixed = tolerance.mode == ToleranceMode::Mixed;
    m_rtol = mixed ? tolerance.rtol : 0;
    m_atol = mixed ? tolerance.atol : tolerance.tol;
}

void Radau5::reset(int n)
{
    m_n = n;
    // Sized by the first Jacobian, dense or sparse: a system with a sparse one never gets n×n.
    // Kept at n×n for the next run of the same system (a kept stepper's run allocates nothing).
    if (m_J.rows() != n)
        m_J.resize(0, 0);
    m_analysedOuter.clear();
    m_analysedInner.clear();
    for (Vector *v : {&m_scale, &m_f0, &m_z1, &m_z2, &m_z3, &m_w1, &m_w2, &m_w3, &m_stage, &m_k,
                      &m_errVec, &m_tmp, &m_cont0, &m_cont1, &m_cont2, &m_cont3, &m_x0Copy})
        v->setZero(n);
    m_e1Pivots.resize(n);
    m_e2Pivots.resize(n);
    m_haveJacobian = m_jacobianCurrent = m_factored = false;
    m_haveF0 = m_haveCont = false;
    m_faccon = 1;
    m_theta = 1;
    m_acceptedCount = 0;
    m_first = true;
    m_lastRejected = false;
    m_singularCount = 0;
}

bool Radau5::takeJacobian(Evaluator &f, double t, const Vector &x)
{
    if (!m_sparse) {
        f.jacobian(t, x, m_J, &m_f0);
        return m_J.allFinite();
    }
    f.sparseJacobian(t, x, m_sparseJ);
    m_sparseJ.makeCompressed();
    if (m_sparseJ.rows() != m_n || m_sparseJ.cols() != m_n ||
        !Eigen::Map<const Vector>(m_sparseJ.valuePtr(), m_sparseJ.nonZeros()).allFinite())
        return false;
    // The second-order form: the first m rows hold only J(i, m + i).
    const int m = m_n / 2;
    m_secondOrder = m_n % 2 == 0;
    m_D.setZero(m);
    std::vector<Eigen::Triplet<double>> a, b;
    for (int k = 0; k < m_sparseJ.outerSize() && m_secondOrder; ++k)
        for (SparseMatrix::InnerIterator it(m_sparseJ, k); it; ++it) {
            const int r = int(it.row()), c = int(it.col());
            if (r < m) {
                if (c != m + r) {
                    m_secondOrder = false;
                    break;
                }
                m_D[r] = it.value();
            } else if (c < m) {
                a.emplace_back(r - m, c, it.value());
            } else {
                b.emplace_back(r - m, c - m, it.value());
            }
        }
    const int size = m_secondOrder ? m : m_n;
    if (m_identity.rows() != size) {
        m_identity.resize(size, size);
        m_identity.setIdentity();
        m_complexIdentity = m_identity.cast<std::complex<double>>();
    }
    if (m_secondOrder) {
        m_half = m;
        m_A.resize(m, m);
        m_A.setFromTriplets(a.begin(), a.end());
        m_B.resize(m, m);
        m_B.setFromTriplets(b.begin(), b.end());
        m_AD = m_A * m_D.asDiagonal();
        m_complexB = m_B.cast<std::complex<double>>();
        m_complexAD = m_AD.cast<std::complex<double>>();
        m_sparseJ.resize(0, 0); // its blocks are what the solves use
    } else {
        m_complexJ = m_sparseJ.cast<std::complex<double>>();
    }
    return true;
}

bool Radau5::factorizeSparse(double h)
{
    const double fac1 = kGamma / h;
    const std::complex<double> shift(kAlpha / h, kBeta / h);
    m_factored = false;
    if (!std::isfinite(fac1 * fac1) || !std::isfinite(std::norm(shift)))
        return false;
    if (m_secondOrder) {
        m_e1Sparse = (fac1 * fac1) * m_identity - fac1 * m_B - m_AD;
        m_e2Sparse = (shift * shift) * m_complexIdentity - shift * m_complexB - m_complexAD;
    } else {
        m_e1Sparse = fac1 * m_identity - m_sparseJ;
        m_e2Sparse = shift * m_complexIdentity - m_complexJ;
    }
    m_e1Sparse.makeCompressed();
    m_e2Sparse.makeCompressed();
    const Eigen::Index nnz = m_e1Sparse.nonZeros();
    const int size = int(m_e1Sparse.rows());
    if (!Eigen::Map<const Vector>(m_e1Sparse.valuePtr(), nnz).allFinite())
        return false;
    const int *outer = m_e1Sparse.outerIndexPtr(), *inner = m_e1Sparse.innerIndexPtr();
    const bool samePattern = m_analysedOuter.size() == std::size_t(size) + 1 &&
                             m_analysedInner.size() == std::size_t(nnz) &&
                             std::equal(outer, outer + size + 1, m_analysedOuter.begin()) &&
                             std::equal(inner, inner + nnz, m_analysedInner.begin());
    if (!samePattern) {
        // COLAMD ordering and the elimination tree: once per pattern, shared by every h and J.
        m_e1Lu.analyzePattern(m_e1Sparse);
        m_e2Lu.analyzePattern(m_e2Sparse);
        m_analysedOuter.assign(outer, outer + size + 1);
        m_analysedInner.assign(inner, inner + nnz);
    }
    m_e1Lu.factorize(m_e1Sparse);
    if (m_e1Lu.info() != Eigen::Success)
        return false;
    m_e2Lu.factorize(m_e2Sparse);
    if (m_e2Lu.info() != Eigen::Success)
        return false;
    m_e1Shift = fac1;
    m_e2Shift = shift;
    m_factored = true;
    m_factoredH = h;
    return true;
}

void Radau5::solveE1(Vector &b)
{
    if (!m_sparse) {
        solveSmallLu(m_e1Matrix, m_e1Pivots, b); // small_lu.h
        return;
    }
    if (!m_secondOrder) {
        m_realSolution = m_e1Lu.solve(b);
        b.swap(m_realSolution);
        return;
    }
    const int m = m_half;
    m_realRhs = m_e1Shift * b.tail(m) + m_A * b.head(m);
    m_realSolution = m_e1Lu.solve(m_realRhs);
    b.head(m) = (b.head(m) + m_D.cwiseProduct(m_realSolution)) / m_e1Shift;
    b.tail(m) = m_realSolution;
}

void Radau5::solveE2(Vector &re, Vector &im)
{
    if (!m_sparse) {
        solveComplex(m_e2Matrix, m_e2Pivots, re, im);
        return;
    }
    if (!m_secondOrder) {
        m_complexRhs.resize(m_n);
        m_complexRhs.real() = re;
        m_complexRhs.imag() = im;
        m_complexSolution = m_e2Lu.solve(m_complexRhs);
        re = m_complexSolution.real();
        im = m_complexSolution.imag();
        return;
    }
    const int m = m_half;
    m_complexX.resize(m);
    m_complexX.real() = re.head(m);
    m_complexX.imag() = im.head(m);
    m_complexRhs.resize(m);
    m_complexRhs.real() = m_A * re.head(m);
    m_complexRhs.imag() = m_A * im.head(m);
    m_complexRhs += m_e2Shift * (re.tail(m) + std::complex<double>(0, 1) * im.tail(m));
    m_complexSolution = m_e2Lu.solve(m_complexRhs);
    m_complexX = (m_complexX + m_D.cwiseProduct(m_complexSolution)) / m_e2Shift;
    re.head(m) = m_complexX.real();
    im.head(m) = m_complexX.imag();
    re.tail(m) = m_complexSolution.real();
    im.tail(m) = m_complexSolution.imag();
}

bool Radau5::factorize(double h)
{
    if (m_sparse)
        return factorizeSparse(h);
    const double fac1 = kGamma / h;
    const std::complex<double> shift(kAlpha / h, kBeta / h);
    m_e1Matrix = -m_J;
    m_e1Matrix.diagonal().array() += fac1;
    m_e2Matrix = (-m_J).cast<std::complex<double>>();
    m_e2Matrix.diagonal().array() += shift;
    m_factored = false;
    if (!m_e1Matrix.allFinite())
        return false;
    if (!factorSmallLu(m_e1Matrix, m_e1Pivots) || !factorComplex(m_e2Matrix, m_e2Pivots))
        return false;
    if (!pivotsRegular(m_e1Matrix.diagonal()) || !pivotsRegular(m_e2Matrix.diagonal()))
        return false;
    m_factored = true;
    m_factoredH = h;
    return true;
}

double Radau5::estimateError(Evaluator &f, double t, const Vector &x, double h)
{
    const double hee1 = dd1 / h, hee2 = dd2 / h, hee3 = dd3 / h;
    m_tmp = hee1 * m_z1 + hee2 * m_z2 + hee3 * m_z3;  // Hairer's F2
    m_errVec = m_f0 + m_tmp;
    solveE1(m_errVec);
    auto norm = [&] {
        const double s = (m_errVec.array() / m_scale.array()).square().sum();
        return std::max(std::sqrt(s / m_n), 1e-10);
    };
    double err = norm();
    if (err >= 1.0 && (m_first || m_lastRejected)) {
        // A second, better-filtered estimate where the first one is least reliable.
        m_stage = x + m_errVec;
        f.f(t, m_stage, m_k);
        m_errVec = m_k + m_tmp;
        solveE1(m_errVec);
        err = norm();
    }
    return std::isfinite(err) ? err : std::numeric_limits<double>::infinity();
}

TryResult Radau5::tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    TryResult result;
    RunStats &stats = f.stats();
    if (const bool sparse = m_def.sparse && f.system().hasSparseJacobian(); sparse != m_sparse) {
        m_sparse = sparse;
        m_haveJacobian = m_factored = false;
    }
    const int nit = m_def.maxNewtonIterations;
    const double inf = std::numeric_limits<double>::infinity();

    auto reject = [&](double hNext) {
        m_lastRejected = true;
        result.accepted = false;
        result.hNext = hNext;
        // J stays if it was taken at this very point; only the factorisation changes with h.
        if (!m_jacobianCurrent)
            m_haveJacobian = false;
        return result;
    };

    if (!m_haveF0 || m_f0T != t) {
        f.f(t, x, m_f0);
        m_haveF0 = true;
        m_f0T = t;
    }
    if (!m_f0.allFinite()) {
        result.code = StepCode::NonFinite;
        return result;
    }
    if (m_rtol > 0)
        m_scale = m_atol + m_rtol * x.array().abs();
    else
        m_scale.setConstant(m_atol / std::sqrt(double(m_n)));

    if (!m_haveJacobian) {
        if (!takeJacobian(f, t, x)) {
            // J is taken at the step's start, whatever h: a smaller step cannot mend it. It is
            // not a singular matrix either (factorize() would say so and halve h five times).
            result.code = StepCode::NonFinite;
            return result;
        }
        m_haveJacobian = true;
        m_jacobianCurrent = true;
        m_factored = false;
    }
    if (!m_factored || m_factoredH != h) {
        ++stats.luDecompositions;
        if (!factorize(h)) {
            // Singular: RADAU5 halves h, five times at most.
            if (++m_singularCount >= 5) {
                result.code = StepCode::SingularMatrix;
                return result;
            }
            result.errorNorm = inf;
            return reject(0.5 * h);
        }
    }
    m_singularCount = 0;

    // Starting values: the previous collocation polynomial extrapolated, or zero.
    if (m_first || !m_haveCont) {
        m_z1.setZero();
        m_z2.setZero();
        m_z3.setZero();
        m_w1.setZero();
        m_w2.setZero();
        m_w3.setZero();
    } else {
        const double c3q = h / m_lastH;
        const double c1q = c1 * c3q, c2q = c2 * c3q;
        m_z1 = c1q * (m_cont1 + (c1q - c2m1) * (m_cont2 + (c1q - c1m1) * m_cont3));
        m_z2 = c2q * (m_cont1 + (c2q - c2m1) * (m_cont2 + (c2q - c1m1) * m_cont3));
        m_z3 = c3q * (m_cont1 + (c3q - c2m1) * (m_cont2 + (c3q - c1m1) * m_cont3));
        m_w1 = ti11 * m_z1 + ti12 * m_z2 + ti13 * m_z3;
        m_w2 = ti21 * m_z1 + ti22 * m_z2 + ti23 * m_z3;
        m_w3 = ti31 * m_z1 + ti32 * m_z2 + ti33 * m_z3;
    }

    // Simplified Newton iteration on the transformed collocation equations.
    const double tolst = m_rtol > 0 ? m_rtol : m_atol;
    const double fnewt = std::max(10 * kRoundoff / tolst, std::min(0.03, std::sqrt(tolst)));
    const double fac1 = kGamma / h, alphn = kAlpha / h, betan = kBeta / h;
    m_faccon = std::pow(std::max(m_faccon, kRoundoff), 0.8);
    m_theta = std::abs(m_def.jacobianReuse);
    double dynold = 0, thqold = 0;
    int newt = 0;
    for (;;) {
        if (newt >= nit) {
            // Newton did not converge: an unexpected rejection, h halved.
            if (std::abs(h) <= m_def.hmin) {
                result.code = StepCode::NewtonFailure;
                return result;
            }
            result.errorNorm = inf;
            return reject(0.5 * h);
        }
        m_stage = x + m_z1;
        f.f(t + c1 * h, m_stage, m_z1);
        m_stage = x + m_z2;
        f.f(t + c2 * h, m_stage, m_z2);
        m_stage = x + m_z3;
        f.f(t + h, m_stage, m_z3);
        ++newt;
        ++stats.newtonIterations;
        if (!m_z1.allFinite() || !m_z2.allFinite() || !m_z3.allFinite()) {
            if (std::abs(h) <= m_def.hmin) {
                result.code = StepCode::NonFinite;
                return result;
            }
            result.errorNorm = inf;
            return reject(0.5 * h);
        }
        // Right-hand sides in the eigenbasis of A⁻¹, then one real and one complex solve. One
        // loop over the components, in the order of operations of the vector expressions it
        // replaces (five of them, each a pass with its own set-up on a 3-vector).
        for (int i = 0; i < m_n; ++i) {
            const double a1 = m_z1[i], a2 = m_z2[i], a3 = m_z3[i];
            m_z1[i] = ti11 * a1 + ti12 * a2 + ti13 * a3 - fac1 * m_w1[i];
            m_z2[i] = ti21 * a1 + ti22 * a2 + ti23 * a3 - alphn * m_w2[i] + betan * m_w3[i];
            m_z3[i] = ti31 * a1 + ti32 * a2 + ti33 * a3 - alphn * m_w3[i] - betan * m_w2[i];
        }
        solveE1(m_z1);
        solveE2(m_z2, m_z3);

        const double dyno = std::sqrt(((m_z1.array() / m_scale.array()).square().sum() +
                                       (m_z2.array() / m_scale.array()).square().sum() +
                                       (m_z3.array() / m_scale.array()).square().sum()) /
                                      (3.0 * m_n));
        if (!std::isfinite(dyno)) {
            result.errorNorm = inf;
            return reject(0.5 * h);
        }
        if (newt > 1 && newt < nit) {
            const double thq = dyno / dynold;
            m_theta = newt == 2 ? thq : std::sqrt(thq * thqold);
            thqold = thq;
            if (m_theta < 0.99) {
                m_faccon = m_theta / (1.0 - m_theta);
                double thetaPower = 1; // θ^(nit − 1 − newt), a small whole power
                for (int k = newt + 1; k < nit; ++k)
                    thetaPower *= m_theta;
                const double dyth = m_faccon * dyno * thetaPower / fnewt;
                if (dyth >= 1.0) {
                    // Converging, but too slowly to finish within nit: retry with a smaller h.
                    const double qnewt = std::max(1e-4, std::min(20.0, dyth));
                    const double hhfac = 0.8 * std::pow(qnewt, -1.0 / (4.0 + nit - 1 - newt));
                    result.errorNorm = inf;
                    if (std::abs(h) <= m_def.hmin) {
                        result.code = StepCode::NewtonFailure;
                        return result;
                    }
                    return reject(hhfac * h);
                }
            } else {
                if (std::abs(h) <= m_def.hmin) {
                    result.code = StepCode::NewtonFailure;
                    return result;
                }
                result.errorNorm = inf;
                return reject(0.5 * h);
            }
        }
        dynold = std::max(dyno, kRoundoff);
        for (int i = 0; i < m_n; ++i) {
            const double w1 = m_w1[i] += m_z1[i], w2 = m_w2[i] += m_z2[i], w3 = m_w3[i] += m_z3[i];
            m_z1[i] = t11 * w1 + t12 * w2 + t13 * w3;
            m_z2[i] = t21 * w1 + t22 * w2 + t23 * w3;
            m_z3[i] = t31 * w1 + w2;
        }
        if (m_faccon * dyno <= fnewt)
            break;
    }

    const double err = estimateError(f, t, x, h);
    result.errorNorm = err;
    const double safe = m_def.safety;
    const double fac = std::min(safe, safe * (1 + 2 * nit) / double(newt + 2 * nit));
    // x^¼ as two square roots: correctly rounded each, and a tenth of the cost of pow.
    double quot = std::max(m_def.minQuotient, std::min(m_def.maxQuotient, std::sqrt(std::sqrt(err)) / fac));
    double hNew = h / quot;

    if (err < 1.0) {
        m_first = false;
        ++m_acceptedCount;
        if (m_acceptedCount > 1) {
            // Gustafsson's predictive controller.
            double facgus = (m_hAccepted / h) * std::sqrt(std::sqrt(err * err / m_errAccepted)) / safe;
            facgus = std::max(m_def.minQuotient, std::min(m_def.maxQuotient, facgus));
            quot = std::max(quot, facgus);
            hNew = h / quot;
        }
        m_hAccepted = h;
        m_errAccepted = std::max(1e-2, err);
        x1 = x + m_z3;
        if (!x1.allFinite()) {
            result.code = StepCode::NonFinite;
            return result;
        }
        // Collocation polynomial through the stages, kept for dense output and the next start.
        m_cont0 = x1;
        m_cont1 = (m_z2 - m_z3) / c2m1;
        m_k = (m_z1 - m_z2) / c1mc2;
        m_tmp = m_z1 / c1;
        m_tmp = (m_k - m_tmp) / c2;
        m_cont2 = (m_k - m_cont1) / c1m1;
        m_cont3 = m_cont2 - m_tmp;
        m_haveCont = true;
        m_lastH = h;
        m_lastT = t;
        m_haveF0 = false;

        double magnitude = std::min(std::abs(hNew), m_def.hmax);
        if (m_lastRejected)
            magnitude = std::min(magnitude, std::abs(h));
        m_lastRejected = false;
        hNew = h < 0 ? -magnitude : magnitude;
        m_jacobianCurrent = false;
        if (m_theta <= m_def.jacobianReuse) {
            // J is still good; keep even the factorisation if h would change by less than 20 %.
            const double qt = hNew / h;
            if (qt >= 1.0 && qt <= 1.2)
                hNew = h;
        } else {
            m_haveJacobian = false;
        }
        result.accepted = true;
        result.hNext = hNew;
        return result;
    }
    return reject(m_first ? 0.1 * h : hNew);
}

void Radau5::denseOutput(double theta, Vector &out) const
{
    const double s = theta - 1.0; // the polynomial is written about the end of the step
    out = m_cont0 + s * (m_cont1 + (s - c2m1) * (m_cont2 + (s - c1m1) * m_cont3));
}

} // namespace fieldlab
