#include "fieldlab/equilibria.h"

#include "fieldlab/evaluator.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace fieldlab {

const char *equilibriumKindName(EquilibriumKind kind)
{
    switch (kind) {
    case EquilibriumKind::Saddle: return "saddle";
    case EquilibriumKind::StableNode: return "stable node";
    case EquilibriumKind::UnstableNode: return "unstable node";
    case EquilibriumKind::StableFocus: return "stable focus";
    case EquilibriumKind::UnstableFocus: return "unstable focus";
    case EquilibriumKind::Centre: return "centre";
    case EquilibriumKind::StableStarNode: return "stable star node";
    case EquilibriumKind::UnstableStarNode: return "unstable star node";
    case EquilibriumKind::StableDegenerateNode: return "stable degenerate node";
    case EquilibriumKind::UnstableDegenerateNode: return "unstable degenerate node";
    case EquilibriumKind::StableWeakFocus: return "stable weak focus";
    case EquilibriumKind::UnstableWeakFocus: return "unstable weak focus";
    case EquilibriumKind::LinearCentre: return "linear centre: undecided";
    case EquilibriumKind::SaddleNode: return "saddle-node";
    case EquilibriumKind::NonIsolated: return "non-isolated";
    case EquilibriumKind::DegenerateHigherOrder: return "degenerate: zero eigenvalue, higher order";
    case EquilibriumKind::DegenerateDoubleZero: return "degenerate: double zero eigenvalue";
    case EquilibriumKind::NonHyperbolic: return "non-hyperbolic";
    }
    return "?";
}

bool isStableKind(EquilibriumKind kind)
{
    return kind == EquilibriumKind::StableNode || kind == EquilibriumKind::StableFocus ||
           kind == EquilibriumKind::StableStarNode || kind == EquilibriumKind::StableDegenerateNode ||
           kind == EquilibriumKind::StableWeakFocus;
}

EquilibriumKind classifyLinearisation(const Matrix &a, const Eigen::VectorXcd &lambda, double tol, double scale)
{
    const int n = int(lambda.size());
    for (int k = 0; k < n; ++k)
        scale = std::max(scale, std::abs(lambda[k]));
    if (scale == 0 || !std::isfinite(scale))
        return EquilibriumKind::DegenerateDoubleZero;
    const double eps = tol * scale;
    int negative = 0, positive = 0, imaginary = 0, complex = 0, zero = 0;
    bool repeated = false;
    double repeatedValue = 0;
    for (int k = 0; k < n; ++k) {
        if (std::abs(lambda[k]) <= eps) {
            ++zero;
            continue;
        }
        const bool isComplex = std::abs(lambda[k].imag()) > eps;
        complex += isComplex;
        if (std::abs(lambda[k].real()) <= eps)
            ++imaginary;
        else if (lambda[k].real() < 0)
            ++negative;
        else
            ++positive;
        // Repeated real eigenvalues: the node/star/degenerate-node boundary.
        for (int l = 0; l < k; ++l)
            if (!isComplex && std::abs(lambda[l].imag()) <= eps && std::abs(lambda[k] - lambda[l]) <= eps) {
                repeated = true;
                repeatedValue = 0.5 * (lambda[k].real() + lambda[l].real());
            }
    }
    if (zero > 0)
        return zero == n || zero > 1 ? EquilibriumKind::DegenerateDoubleZero : EquilibriumKind::DegenerateHigherOrder;
    if (imaginary == n)
        return EquilibriumKind::LinearCentre;
    if (imaginary > 0)
        return EquilibriumKind::NonHyperbolic; // centre and hyperbolic directions together
    if (negative > 0 && positive > 0)
        return EquilibriumKind::Saddle;
    const bool stable = negative == n;
    if (complex)
        return stable ? EquilibriumKind::StableFocus : EquilibriumKind::UnstableFocus;
    if (repeated) {
        // Every direction an eigenvector (A = λI on the plane) or one only (a Jordan block). For n > 2
        // the test is on the whole of A: a repeated pair within distinct others counts as degenerate
        // unless A − λI loses the rank of the pair (rank n − 2).
        const Matrix shifted = a - repeatedValue * Matrix::Identity(a.rows(), a.cols());
        bool star;
        if (n == 2) {
            star = shifted.norm() <= eps * 10;
        } else {
            Eigen::JacobiSVD<Matrix> svd(shifted);
            const auto &s = svd.singularValues();
            star = s.size() >= 2 && s[s.size() - 2] <= eps * 10;
        }
        if (star)
            return stable ? EquilibriumKind::StableStarNode : EquilibriumKind::UnstableStarNode;
        return stable ? EquilibriumKind::StableDegenerateNode : EquilibriumKind::UnstableDegenerateNode;
    }
    return stable ? EquilibriumKind::StableNode : EquilibriumKind::UnstableNode;
}

namespace {

using Point = Eigen::Vector2d;

Vector baseState(const System &system, const EquilibriumSearchDef &def)
{
    Vector x = Vector::Zero(system.dimension());
    if (def.held.size() == x.size())
        x = def.held;
    return x;
}

/// The least-squares minimum-norm Newton step −B⁺F, singular values of B below rankTol · σ_max
/// dropped: the Newton step where B is invertible, the step to the nearest point of the linearised
/// zero set where it is singular (on a curve of equilibria). nullopt where B is 0 or not finite.
std::optional<Point> newtonStep(const Eigen::Matrix2d &b, const Point &F, double rankTol)
{
    if (!b.allFinite() || !F.allFinite())
        return std::nullopt;
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector2d &s = svd.singularValues();
    if (!(s[0] > 0))
        return std::nullopt;
    Point dx = Point::Zero();
    for (int k = 0; k < 2; ++k)
        if (s[k] > rankTol * s[0])
            dx -= (svd.matrixU().col(k).dot(F) / s[k]) * svd.matrixV().col(k);
    if (!dx.allFinite())
        return std::nullopt;
    return dx;
}

/// f restricted to the drawn plane: F(p) = (f_i, f_j)(X) with X_i, X_j = p and the others held.
class Plane {
public:
    Plane(const System &system, const EquilibriumSearchDef &def, const Vector &base)
        : m_evaluator(system, m_stats), m_def(def), m_x(base), m_f(base.size()), m_j(base.size(), base.size())
    {
    }

    Point F(const Point &p)
    {
        set(p);
        m_evaluator.f(m_def.t, m_x, m_f);
        return {m_f[m_def.xIndex], m_f[m_def.yIndex]};
    }

    /// The drawn 2×2 block of J at p.
    Eigen::Matrix2d J(const Point &p)
    {
        set(p);
        m_evaluator.f(m_def.t, m_x, m_f);
        m_evaluator.jacobian(m_def.t, m_x, m_j, &m_f);
        const int i = m_def.xIndex, j = m_def.yIndex;
        Eigen::Matrix2d b;
        b << m_j(i, i), m_j(i, j), m_j(j, i), m_j(j, j);
        return b;
    }

    /// A root at p: |F| ≤ residualTolerance · (1 + |p|₁), and Newton's next step shorter than 10⁻⁶ (1 + |p|)
    /// (a relative residual alone would take (10¹⁰⁰, 0) for a root of x' = −x).
    bool isRoot(const Point &F, const Point &p)
    {
        if (!F.allFinite() || F.norm() > m_def.residualTolerance * (1 + p.lpNorm<1>()))
            return false;
        const Eigen::Matrix2d b = J(p);
        const auto step = newtonStep(b, F, m_def.searchRankTolerance);
        if (step && step->norm() > 1e-6 * (1 + p.norm()))
            return false;
        // Where a singular value σ was dropped, the part c of F along its left vector was not stepped
        // on: it must be rounding (ε · Σ_l |J_kl x_l| per row: on a curve of equilibria), or its own
        // step c/σ short against 1 + |p| (a multiple root x⁵ = 0, located only to the m-th root of the
        // tolerance: c/σ = x/5 ≈ 1e-4); else F only tends to 0 at infinity
        // (Van der Pol's y = −1/x at x = −6·10¹⁰ passes the residual test with F = (1.6e-11, 0)).
        const Eigen::JacobiSVD<Eigen::Matrix2d> svd(b, Eigen::ComputeFullU);
        const Eigen::Vector2d &sv = svd.singularValues();
        const Eigen::Vector2d rounding =
            1e4 * std::numeric_limits<double>::epsilon() * ((b.cwiseAbs() * p.cwiseAbs()) + F.cwiseAbs());
        for (int k = 0; k < 2; ++k) {
            const double c = std::abs(svd.matrixU().col(k).dot(F));
            if (sv[k] <= m_def.searchRankTolerance * sv[0] && c > svd.matrixU().col(k).cwiseAbs().dot(rounding) &&
                !(c <= 1e-2 * (1 + p.norm()) * sv[k]))
                return false;
        }
        return true;
    }

    const EquilibriumSearchDef &def() const { return m_def; }

private:
    void set(const Point &p)
    {
        m_x[m_def.xIndex] = p[0];
        m_x[m_def.yIndex] = p[1];
    }

    RunStats m_stats;
    Evaluator m_evaluator;
    const EquilibriumSearchDef &m_def;
    Vector m_x, m_f;
    Matrix m_j;
};

/// Minimum-norm Newton from p to a root of F nearby (at most maxStep per step), nullopt if none
/// within the iterations.
std::optional<Point> projectToRoot(Plane &plane, Point p, double maxStep, int iterations = 30)
{
    for (int it = 0; it < iterations; ++it) {
        const Point F = plane.F(p);
        if (!F.allFinite())
            return std::nullopt;
        if (plane.isRoot(F, p))
            return p;
        const auto dx = newtonStep(plane.J(p), F, plane.def().rankTolerance);
        if (!dx)
            return std::nullopt;
        const double step = dx->norm();
        p += step > maxStep ? Point(*dx * (maxStep / step)) : *dx;
    }
    return plane.isRoot(plane.F(p), p) ? std::optional<Point>(p) : std::nullopt;
}

/// The natural length of the nonlinear tests at p: 1% of the view diagonal, bounded by 10 (1 + |p|) so
/// that a huge view does not probe f at 1e298.
double probeLength(const EquilibriumSearchDef &def, const Point &p)
{
    const double diagonal = std::hypot(def.xMax - def.xMin, def.yMax - def.yMin);
    return 0.01 * std::min(diagonal, 10 * (1 + p.norm()));
}

/// Other roots at distances s = L and L/10 from p along one of the directions (either sign), found by
/// minimum-norm Newton from p + s d: p lies on a curve (or area) of equilibria at both scales.
bool onContinuum(Plane &plane, const Point &p, const std::vector<Point> &directions, double length)
{
    for (const double s : {length, 0.1 * length}) {
        bool found = false;
        for (const Point &d : directions)
            for (const double sign : {1.0, -1.0}) {
                if (found)
                    break;
                const auto q = projectToRoot(plane, p + sign * s * d, s);
                found = q && (*q - p).norm() >= 0.5 * s;
            }
        if (!found)
            return false;
    }
    return true;
}

std::string formatted(const char *format, double a, double b = 0, double c = 0)
{
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, format, a, b, c);
    return buffer;
}

/// One zero eigenvalue of the plane's J, the other μ ≠ 0: the flow on the centre manifold is
/// u' = a u² + O(u³) with a = ½ l·D²F(v, v) (J v = 0, lᵀJ = 0, l·v = 1), by central differences at
/// h = L and L/2 and Richardson. a ≠ 0: a saddle-node; a = 0 and other roots along v: non-isolated.
void refineZeroEigenvalue(Plane &plane, const Point &p, const Eigen::Matrix2d &b, Equilibrium &e)
{
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Point v = svd.matrixV().col(1);
    Point l = svd.matrixU().col(1);
    const double length = probeLength(plane.def(), p);
    const Point F0 = plane.F(p);
    double a = 0, error = 0, size = 0;
    if (std::abs(l.dot(v)) > 1e-8) {
        l /= l.dot(v);
        auto second = [&](double h) { return l.dot(plane.F(p + h * v) + plane.F(p - h * v) - 2 * F0) / (2 * h * h); };
        const double coarse = second(length), fine = second(0.5 * length);
        a = (4 * fine - coarse) / 3;
        error = std::abs(fine - coarse);
        size = std::max(std::abs(l.dot(plane.F(p + length * v) - F0)), std::abs(l.dot(plane.F(p - length * v) - F0)));
    }
    // a L² against the flow along v at L: the quadratic term must be a visible part of it (1e-3), not
    // the shadow of a cubic one at a root located only to (tolerance)^(1/3); and beyond the differences.
    if (std::isfinite(a) && std::abs(a) * length * length > std::max(1e-3 * size, 10 * error * length * length)) {
        e.kind = EquilibriumKind::SaddleNode;
        e.evidence = formatted("centre-manifold flow u' = a u^2, a = %.6g (differences to %.1g)", a, error);
        return;
    }
    if (onContinuum(plane, p, {v}, length)) {
        e.kind = EquilibriumKind::NonIsolated;
        e.evidence = "other equilibria along the null vector of J at distances " + formatted("%.3g and %.3g", length, 0.1 * length);
        return;
    }
    e.evidence = formatted("centre-manifold a = %.3g within %.1g: zero, and no other equilibrium along the null vector", a, error);
}

/// RK4 on the angle θ of u = P⁻¹(X − X*) from θ = 0 to 2π in n steps from u = (r, 0): du/dθ = u'/θ'.
/// The return radius |u(2π)|, nullopt if θ' ≤ 0 somewhere or the orbit leaves |u| ≤ 10 r.
std::optional<double> returnRadius(Plane &plane, const Point &centre, const Eigen::Matrix2d &P, double r, int n)
{
    const Eigen::Matrix2d Pinv = P.inverse();
    bool ok = true;
    auto rate = [&](const Point &u) -> Point {
        const Point du = Pinv * plane.F(centre + P * u);
        const double dtheta = (u[0] * du[1] - u[1] * du[0]) / u.squaredNorm();
        if (!(dtheta > 0) || !du.allFinite()) {
            ok = false;
            return Point::Zero();
        }
        return du / dtheta;
    };
    Point u(r, 0);
    const double h = 2 * std::numbers::pi / n;
    for (int k = 0; k < n && ok; ++k) {
        const Point k1 = rate(u), k2 = rate(u + 0.5 * h * k1), k3 = rate(u + 0.5 * h * k2), k4 = rate(u + h * k3);
        u += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (!(u.norm() <= 10 * r))
            ok = false;
    }
    if (!ok)
        return std::nullopt;
    return u.norm();
}

/// λ = ±iω: the first Lyapunov coefficient decides when it is clearly non-zero; else the return
/// map on three radii decides (closes to returnMapTolerance at each: a centre; moves out or in at
/// each beyond its error: a weak focus of higher order); else undecided.
void refineCentre(Plane &plane, const Point &p, const Eigen::Matrix2d &b, Equilibrium &e)
{
    const Eigen::EigenSolver<Eigen::Matrix2d> solver(b);
    const int k = solver.eigenvalues()[0].imag() > 0 ? 0 : 1;
    const double omega = solver.eigenvalues()[k].imag();
    const Eigen::Vector2cd w = solver.eigenvectors().col(k);
    // J(a + ib) = iω(a + ib): with P = [b, a], P⁻¹JP = [[0, −ω], [ω, 0]].
    Eigen::Matrix2d P;
    P.col(0) = w.imag();
    P.col(1) = w.real();
    P /= std::max(P.col(0).norm(), P.col(1).norm());
    if (!(omega > 0) || !(std::abs(P.determinant()) > 1e-12))
        return;
    const Eigen::Matrix2d Pinv = P.inverse();
    const double length = probeLength(plane.def(), p);
    // g(u) = P⁻¹ F(X* + L P u) / L: the field in the normal coordinates u' = g(u), u of unit length L.
    auto g = [&](double u, double v) -> Point { return Pinv * plane.F(p + length * P * Point(u, v)) / length; };
    auto coefficient = [&](double d, double &scale) {
        const Point c = g(0, 0), xp = g(d, 0), xm = g(-d, 0), yp = g(0, d), ym = g(0, -d);
        const Point pp = g(d, d), pm = g(d, -d), mp = g(-d, d), mm = g(-d, -d);
        const Point x2p = g(2 * d, 0), x2m = g(-2 * d, 0), y2p = g(0, 2 * d), y2m = g(0, -2 * d);
        const double d2 = d * d, d3 = d2 * d;
        const Point uu = (xp - 2 * c + xm) / d2, vv = (yp - 2 * c + ym) / d2, uv = (pp - pm - mp + mm) / (4 * d2);
        const Point uuu = (x2p - 2 * xp + 2 * xm - x2m) / (2 * d3), vvv = (y2p - 2 * yp + 2 * ym - y2m) / (2 * d3);
        const Point uvv = (pp - 2 * xp + pm - mp + 2 * xm - mm) / (2 * d3);
        const Point uuv = (pp - 2 * yp + mp - pm + 2 * ym - mm) / (2 * d3);
        // Guckenheimer & Holmes (3.4.11), f = g[0], g = g[1], in time units of ω: the r³ rate of
        // the normal form r' = a r³ (u of length L).
        const double cubic = uuu[0] + uvv[0] + uuv[1] + vvv[1];
        const double quadratic = uv[0] * (uu[0] + vv[0]) - uv[1] * (uu[1] + vv[1]) - uu[0] * uu[1] + vv[0] * vv[1];
        scale = std::abs(uuu[0]) + std::abs(uvv[0]) + std::abs(uuv[1]) + std::abs(vvv[1]) +
                (std::abs(uv[0]) * (std::abs(uu[0]) + std::abs(vv[0])) + std::abs(uv[1]) * (std::abs(uu[1]) + std::abs(vv[1])) +
                 std::abs(uu[0] * uu[1]) + std::abs(vv[0] * vv[1])) / omega;
        return (cubic + quadratic / omega) / 16;
    };
    double scale = 0, unused = 0;
    const double coarse = coefficient(0.5, unused), fine = coefficient(0.25, scale);
    const double a = (4 * fine - coarse) / 3, error = std::abs(fine - coarse);
    e.lyapunovCoefficient = a / (length * length); // per unit of state length squared (P of unit columns)
    if (std::isfinite(a) && std::abs(a) > std::max({10 * error, 1e-6 * scale, 1e-7 * omega})) {
        e.kind = a > 0 ? EquilibriumKind::UnstableWeakFocus : EquilibriumKind::StableWeakFocus;
        e.evidence = formatted("first Lyapunov coefficient a = %.6g (differences to %.1g)", e.lyapunovCoefficient,
                               error / (length * length));
        return;
    }
    // a = 0 within its error: the return map at r = R/10, R/3, R in units of the state (P's columns
    // of unit length), R = 5 L, by RK4 on the angle in 2000 and 4000 steps.
    const double tolerance = plane.def().returnMapTolerance;
    int closes = 0, outward = 0, inward = 0, failed = 0;
    double worst = 0;
    for (const double r : {0.5 * length, 1.5 * length, 5 * length}) {
        const auto coarseReturn = returnRadius(plane, p, P, r, 2000), fineReturn = returnRadius(plane, p, P, r, 4000);
        if (!coarseReturn || !fineReturn) {
            ++failed;
            continue;
        }
        const double delta = (*fineReturn - r) / r, err = std::abs(*fineReturn - *coarseReturn) / r;
        if (err > 0.1 * tolerance && std::abs(delta) <= 10 * err) {
            ++failed; // the integration is not accurate enough to say
        } else if (std::abs(delta) <= tolerance) {
            ++closes;
            worst = std::max(worst, std::abs(delta));
        } else {
            ++(delta > 0 ? outward : inward);
        }
    }
    if (closes >= 2 && outward == 0 && inward == 0) {
        e.kind = EquilibriumKind::Centre;
        e.evidence = formatted("a = 0 and the return map closes: |r(2pi) - r|/r <= %.1g at %.0f of the radii", worst,
                               double(closes)) +
                     formatted(" r = %.3g to %.3g (tolerance %.1g)", 0.5 * length, 5 * length, tolerance);
    } else if (closes == 0 && ((outward >= 2 && inward == 0) || (inward >= 2 && outward == 0))) {
        e.kind = outward ? EquilibriumKind::UnstableWeakFocus : EquilibriumKind::StableWeakFocus;
        e.evidence = std::string("a = 0 within differences; the return map moves ") + (outward ? "out" : "in") +
                     formatted(" at %.0f of the radii r = %.3g to %.3g", double(outward + inward), 0.5 * length, 5 * length) +
                     formatted(" beyond %.1g, none closes", tolerance);
    } else {
        e.evidence = formatted("a = %.3g within %.1g; return map: %.0f radii", a, error, double(closes)) +
                     " closing, " + std::to_string(outward) + " out, " + std::to_string(inward) + " in, " +
                     std::to_string(failed) + " undecided";
    }
}

} // namespace

Equilibrium analyseEquilibrium(const System &system, const Vector &x, const EquilibriumSearchDef &def)
{
    const int n = system.dimension();
    if (auto problem = denseJacobianProblem(n))
        throw std::invalid_argument(*problem);
    RunStats stats;
    Evaluator evaluator(system, stats);
    Vector f(n);
    evaluator.f(def.t, x, f);
    Matrix J(n, n);
    evaluator.jacobian(def.t, x, J, &f);

    Equilibrium e;
    e.x = x;
    e.residual = std::hypot(f[def.xIndex], f[def.yIndex]);
    // A plane field (or one whose other components are stationary too) is analysed in full;
    // otherwise only the drawn 2×2 block is an equilibrium's linearisation.
    bool full = true;
    for (int k = 0; k < n; ++k)
        if (k != def.xIndex && k != def.yIndex && std::abs(f[k]) > def.residualTolerance * (1 + x.norm()))
            full = false;
    Matrix A;
    std::vector<int> index;
    if (full) {
        A = J;
        for (int k = 0; k < n; ++k)
            index.push_back(k);
    } else {
        A.resize(2, 2);
        index = {def.xIndex, def.yIndex};
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c)
                A(r, c) = J(index[r], index[c]);
    }
    Eigen::EigenSolver<Matrix> solver(A, true);
    e.eigenvalues = solver.eigenvalues();
    e.linearisation = A;
    e.linearisationComponents = index;
    // Zero is relative to the rates of the field nearby, not only to the eigenvalues here: at a
    // double root of x² = y² = 0 both are 1e-12 and "equal", at the probes L away they are 2L.
    Plane plane(system, def, x);
    const Point p(x[def.xIndex], x[def.yIndex]);
    double nearby = 0;
    for (const Point &d : {Point(1, 0), Point(-1, 0), Point(0, 1), Point(0, -1)}) {
        // The larger |λ| of the 2×2 block: |tr/2| + √(tr²/4 − det) in complex arithmetic.
        const Eigen::Matrix2d b = plane.J(p + probeLength(def, p) * d);
        const double half = 0.5 * b.trace();
        const double rate = std::abs(half) + std::abs(std::sqrt(std::complex<double>(half * half - b.determinant())));
        if (std::isfinite(rate))
            nearby = std::max(nearby, rate);
    }
    e.kind = classifyLinearisation(A, e.eigenvalues, def.eigenTolerance, nearby);
    if (index.size() == 2) {
        // The linearisation does not decide: the nonlinear terms of the plane field do.
        const Eigen::Matrix2d b = A;
        if (e.kind == EquilibriumKind::LinearCentre) {
            refineCentre(plane, p, b, e);
        } else if (e.kind == EquilibriumKind::DegenerateHigherOrder) {
            refineZeroEigenvalue(plane, p, b, e);
        } else if (e.kind == EquilibriumKind::DegenerateDoubleZero) {
            const double d = std::sqrt(0.5);
            if (onContinuum(plane, p, {Point(1, 0), Point(0, 1), Point(d, d), Point(d, -d)}, probeLength(def, p))) {
                e.kind = EquilibriumKind::NonIsolated;
                e.evidence = "J = 0 or nilpotent, and other equilibria nearby at two scales";
            }
        }
    }
    if (e.kind == EquilibriumKind::Saddle) {
        int iu = -1, is = -1;
        for (int k = 0; k < int(e.eigenvalues.size()); ++k) {
            const auto l = e.eigenvalues[k];
            if (std::abs(l.imag()) > def.eigenTolerance * std::abs(l))
                continue;
            if (l.real() > 0 && (iu < 0 || l.real() > e.eigenvalues[iu].real()))
                iu = k;
            if (l.real() < 0 && (is < 0 || l.real() < e.eigenvalues[is].real()))
                is = k;
        }
        auto direction = [&](int k) {
            Vector v = Vector::Zero(n);
            if (k < 0)
                return v;
            const Eigen::VectorXd re = solver.eigenvectors().col(k).real();
            for (int r = 0; r < int(index.size()); ++r)
                v[index[r]] = re[r];
            const double norm = v.norm();
            return norm > 0 ? Vector(v / norm) : v;
        };
        e.unstableDirection = direction(iu);
        e.stableDirection = direction(is);
    }
    return e;
}

namespace {

/// A box of Newton starts: [xMin, xMax] × [yMin, yMax] on a gx × gy grid of cell centres.
struct StartGrid {
    double xMin, xMax, yMin, yMax;
    int gx, gy;
};

/// The view's grid, then nested grids a tenth of the last in size around the point of the view
/// nearest the origin, while their width stays above 10 units.
std::vector<StartGrid> startGrids(const EquilibriumSearchDef &def)
{
    std::vector<StartGrid> grids = {{def.xMin, def.xMax, def.yMin, def.yMax, def.gridX, def.gridY}};
    const double cx = std::clamp(0.0, def.xMin, def.xMax), cy = std::clamp(0.0, def.yMin, def.yMax);
    double w = def.xMax - def.xMin, h = def.yMax - def.yMin;
    while (std::max(w, h) / 10 >= 10) {
        w /= 10;
        h /= 10;
        grids.push_back({std::max(def.xMin, cx - w / 2), std::min(def.xMax, cx + w / 2), std::max(def.yMin, cy - h / 2),
                         std::min(def.yMax, cy + h / 2), 4, 4});
    }
    return grids;
}

double distanceToPolyline(const Point &p, const Polyline &line)
{
    double best = std::numeric_limits<double>::infinity();
    const std::size_t m = line.points.size();
    for (std::size_t k = 0; k < m; ++k) {
        const Point a(line.points[k][0], line.points[k][1]);
        if (m == 1) {
            best = (p - a).norm();
            break;
        }
        if (k + 1 == m && !line.closed)
            break;
        const Point b(line.points[(k + 1) % m][0], line.points[(k + 1) % m][1]);
        const Point ab = b - a;
        const double s = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (a + s * ab)).norm());
    }
    return best;
}

/// Continuation of a curve of equilibria from a point on it: predictor along the null vector of J,
/// minimum-norm Newton corrector, chords of ds (halved down to ds/64 where the corrector fails);
/// ends at the view's border (clipped to it), where it closes on its start, or where it cannot go on.
Polyline traceCurve(Plane &plane, const Point &seed, double ds)
{
    const EquilibriumSearchDef &def = plane.def();
    auto inside = [&](const Point &p) { return p[0] >= def.xMin && p[0] <= def.xMax && p[1] >= def.yMin && p[1] <= def.yMax; };
    auto tangentAt = [&](const Point &p, const Point &previous) {
        const Eigen::JacobiSVD<Eigen::Matrix2d> svd(plane.J(p), Eigen::ComputeFullV);
        Point t = svd.singularValues()[0] > 0 ? Point(svd.matrixV().col(1)) : previous;
        return t.dot(previous) < 0 ? Point(-t) : t;
    };
    const int maxPoints = int(std::ceil(4 * (def.xMax - def.xMin + def.yMax - def.yMin) / ds)) + 16;
    bool closed = false;
    auto march = [&](Point direction) {
        std::vector<Point> points = {seed};
        Point p = seed;
        double step = ds;
        while (int(points.size()) < maxPoints) {
            direction = tangentAt(p, direction);
            const auto q = projectToRoot(plane, p + step * direction, step);
            const double chord = q ? (*q - p).norm() : 0;
            if (!q || chord < 0.3 * step || chord > 3 * step || (*q - p).dot(direction) <= 0) {
                if (step < ds / 64)
                    break;
                step /= 2;
                continue;
            }
            if (!inside(*q)) {
                // The chord's crossing of the border, in the parameter s of p + s (q − p).
                double s = 1;
                int crossed = 0;
                const Point d = *q - p;
                for (int c = 0; c < 2; ++c) {
                    const double lo = c == 0 ? def.xMin : def.yMin, hi = c == 0 ? def.xMax : def.yMax;
                    for (const double edge : {lo, hi})
                        if ((edge == hi ? (*q)[c] > hi : (*q)[c] < lo) && (edge - p[c]) / d[c] < s) {
                            s = (edge - p[c]) / d[c];
                            crossed = c;
                        }
                }
                Point end = p + std::max(0.0, s) * d;
                // The chord's crossing is off the curve by its sag; the curve's own crossing of that
                // border: Gauss–Newton on the free coordinate alone.
                Point onBorder = end;
                const int free = 1 - crossed;
                for (int it = 0; it < 20; ++it) {
                    const Point F = plane.F(onBorder);
                    const Point column = plane.J(onBorder).col(free);
                    if (!F.allFinite() || !(column.squaredNorm() > 0))
                        break;
                    const double dt = -column.dot(F) / column.squaredNorm();
                    onBorder[free] += dt;
                    if (std::abs(dt) <= 1e-15 * (1 + std::abs(onBorder[free])))
                        break;
                }
                if (plane.isRoot(plane.F(onBorder), onBorder) && (onBorder - end).norm() <= step)
                    end = onBorder;
                points.push_back(end);
                break;
            }
            if (points.size() >= 4 && (*q - seed).norm() <= ds) {
                closed = true;
                break;
            }
            direction = (*q - p) / chord;
            points.push_back(*q);
            p = *q;
            step = std::min(ds, 2 * step);
        }
        return points;
    };
    const Point start = tangentAt(seed, Point(1, 0.5));
    const std::vector<Point> forward = march(start);
    Polyline line;
    if (!closed) {
        const std::vector<Point> backward = march(-start);
        for (auto it = backward.rbegin(); it != backward.rend(); ++it)
            line.points.push_back({(*it)[0], (*it)[1]});
        for (std::size_t k = 1; k < forward.size(); ++k)
            line.points.push_back({forward[k][0], forward[k][1]});
    } else {
        for (const Point &q : forward)
            line.points.push_back({q[0], q[1]});
        line.closed = true;
    }
    return line;
}

} // namespace

EquilibriumSet findEquilibriumSet(const System &system, const EquilibriumSearchDef &def)
{
    EquilibriumSet set;
    const int n = system.dimension();
    if (n < 2 || def.xIndex < 0 || def.yIndex < 0 || def.xIndex >= n || def.yIndex >= n
        || def.xIndex == def.yIndex || !(def.xMax > def.xMin) || !(def.yMax > def.yMin) || def.gridX < 1
        || def.gridY < 1)
        return set;
    const double width = def.xMax - def.xMin, height = def.yMax - def.yMin;
    if (!std::isfinite(width) || !std::isfinite(height) || !std::isfinite(std::hypot(width, height)))
        throw std::invalid_argument(formatted("the view [%.17g, %.17g] x [%.17g, %.17g] is wider than a double holds: "
                                              "its width or diagonal overflows; narrow it below 1e308",
                                              def.xMin, def.xMax, def.yMin) +
                                    formatted(" (y up to %.17g)", def.yMax));
    if (auto problem = denseJacobianProblem(n))
        throw std::invalid_argument(*problem); // every Newton step takes J (n×n) and a root its eigenvalues
    const double diagonal = std::hypot(width, height);
    const int i = def.xIndex, j = def.yIndex;
    const std::vector<StartGrid> grids = startGrids(def);
    const double finest = std::hypot(grids.back().xMax - grids.back().xMin, grids.back().yMax - grids.back().yMin);

    Plane plane(system, def, baseState(system, def));
    std::vector<Point> roots;
    int flatInPlace = 0; // view starts where F = 0 and J = 0: f vanishes there, nothing moves
    for (std::size_t level = 0; level < grids.size(); ++level) {
        const StartGrid &grid = grids[level];
        const double gw = grid.xMax - grid.xMin, gh = grid.yMax - grid.yMin;
        const double maxStep = def.maxStepFraction * std::hypot(gw, gh);
        for (int gy = 0; gy < grid.gy; ++gy) {
            for (int gx = 0; gx < grid.gx; ++gx) {
                Point x(grid.xMin + (gx + 0.5) * gw / grid.gx, grid.yMin + (gy + 0.5) * gh / grid.gy);
                const Point start = x;
                bool converged = false, flat = false;
                for (int it = 0; it < def.maxIterations; ++it) {
                    const Point F = plane.F(x);
                    if (!F.allFinite())
                        break;
                    const auto dx = newtonStep(plane.J(x), F, def.searchRankTolerance);
                    if (!dx) {
                        flat = true;
                        break;
                    }
                    const double step = dx->norm();
                    x += step > maxStep ? Point(*dx * (maxStep / step)) : *dx; // damping: a bounded step
                    // Far outside the view: this start belongs to another root.
                    if (x[0] < def.xMin - width || x[0] > def.xMax + width || x[1] < def.yMin - height ||
                        x[1] > def.yMax + height)
                        break;
                    // Converged at the scale of the grid or of the root, whichever is finer (a huge
                    // view's diagonal is no scale for a root at 1), or at the rounding of x.
                    if (step <= 1e-13 * std::min(std::hypot(gw, gh), 1 + x.norm()) || step <= 4e-16 * x.norm()) {
                        converged = true;
                        break;
                    }
                }
                // A step that stopped moving is a root only where F is small too: the minimum-norm
                // step is also tiny where J's small singular value was dropped (Van der Pol at x = 10¹⁰⁰).
                converged = plane.isRoot(plane.F(x), x);
                if (level == 0 && converged && flat && x == start)
                    ++flatInPlace;
                if (!converged || x[0] < def.xMin || x[0] > def.xMax || x[1] < def.yMin || x[1] > def.yMax)
                    continue;
                // Two roots are one within duplicateFraction of the view, or of the finest grid
                // near the origin's scale (a huge view's unit-scale roots stay apart).
                const double tolerance = def.duplicateFraction * std::min(diagonal, std::max(x.norm(), finest));
                bool duplicate = false;
                for (const Point &r : roots)
                    if ((r - x).norm() <= tolerance)
                        duplicate = true;
                if (!duplicate)
                    roots.push_back(x);
            }
        }
    }
    if (flatInPlace == def.gridX * def.gridY) {
        set.wholeView = true; // every view start its own root with J = 0: f vanishes on the view
        return set;
    }
    // A multiple root (x⁵ = 0) is accepted anywhere within the m-th root of the tolerance: roots
    // closer than 10⁻³ of the view joined by roots (the quarter points between them) are one, the
    // one of smallest |F| kept. Points of a curve of equilibria join too; one seed traces the curve.
    {
        std::vector<Point> kept;
        std::vector<double> residual;
        for (const Point &r : roots) {
            const double fr = plane.F(r).norm();
            bool joined = false;
            for (std::size_t k = 0; k < kept.size() && !joined; ++k) {
                if ((kept[k] - r).norm() > 1e-3 * diagonal)
                    continue;
                joined = true;
                for (const double s : {0.25, 0.5, 0.75}) {
                    const Point q = kept[k] + s * (r - kept[k]);
                    joined = joined && plane.isRoot(plane.F(q), q);
                }
                if (joined && fr < residual[k]) {
                    kept[k] = r;
                    residual[k] = fr;
                }
            }
            if (!joined) {
                kept.push_back(r);
                residual.push_back(fr);
            }
        }
        roots = std::move(kept);
    }
    std::sort(roots.begin(), roots.end(), [](const Point &a, const Point &b) { return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1]; });
    Vector x = baseState(system, def);
    std::vector<Equilibrium> analysed;
    for (const Point &r : roots) {
        x[i] = r[0];
        x[j] = r[1];
        analysed.push_back(analyseEquilibrium(system, x, def));
    }
    // Curves through the non-isolated roots; every root within half a chord of a curve is on it.
    const double ds = def.curveStepFraction * diagonal;
    auto nearCurve = [&](const Point &p) {
        for (const Polyline &c : set.curves)
            if (distanceToPolyline(p, c) <= 0.5 * ds)
                return true;
        return false;
    };
    // A root with roots at L and L/10 in all eight axis and diagonal directions lies in an area where
    // f vanishes (not at the crossing of x y = 0's axes): no curve to trace through it, not isolated.
    auto inArea = [&](const Point &p) {
        const double length = probeLength(def, p), h = std::sqrt(0.5);
        for (const double s : {length, 0.1 * length})
            for (const Point &d : {Point(1, 0), Point(-1, 0), Point(0, 1), Point(0, -1), Point(h, h), Point(-h, -h),
                                   Point(h, -h), Point(-h, h)})
                if (!plane.isRoot(plane.F(p + s * d), p + s * d))
                    return false;
        return true;
    };
    std::vector<bool> area(analysed.size(), false);
    for (std::size_t k = 0; k < analysed.size(); ++k) {
        const EquilibriumKind kind = analysed[k].kind;
        if (kind == EquilibriumKind::NonIsolated || kind == EquilibriumKind::DegenerateDoubleZero)
            area[k] = inArea(Point(analysed[k].x[i], analysed[k].x[j]));
        set.area = set.area || area[k];
    }
    for (std::size_t k = 0; k < analysed.size(); ++k) {
        const Equilibrium &e = analysed[k];
        const Point p(e.x[i], e.x[j]);
        if (area[k] || e.kind != EquilibriumKind::NonIsolated || nearCurve(p))
            continue;
        Polyline curve = traceCurve(plane, p, ds);
        // A "curve" that runs into an area of zeros is the continuation wandering in it, not a curve.
        bool wanders = false;
        for (std::size_t q = 0; q < curve.points.size() && !wanders; q += 8)
            wanders = inArea(Point(curve.points[q][0], curve.points[q][1]));
        set.area = set.area || wanders;
        if (curve.points.size() >= 2 && !wanders)
            set.curves.push_back(std::move(curve));
    }
    // Next to an area of zeros, non-isolated points are its border, not points to list one by one.
    for (std::size_t k = 0; k < analysed.size(); ++k)
        if (!area[k] && !nearCurve(Point(analysed[k].x[i], analysed[k].x[j])) &&
            !(set.area && analysed[k].kind == EquilibriumKind::NonIsolated))
            set.isolated.push_back(std::move(analysed[k]));
    return set;
}

std::vector<Equilibrium> findEquilibria(const System &system, const EquilibriumSearchDef &def)
{
    return findEquilibriumSet(system, def).isolated;
}

SaddleManifolds traceManifolds(const System &system, const Equilibrium &saddle, const ManifoldDef &def, double t0)
{
    SaddleManifolds m;
    if (saddle.kind != EquilibriumKind::Saddle || saddle.unstableDirection.size() != saddle.x.size()
        || saddle.stableDirection.size() != saddle.x.size()) {
        m.status = RunStatus::InvalidInput;
        return m;
    }
    SolverDef solver;
    solver.method = "dopri5";
    solver.adaptive = true;
    solver.h = 0;
    solver.tolerance = Tolerance::mixed(def.tolerance, def.tolerance);
    OutputDef output;
    output.kind = OutputDef::Kind::StepsAndFrames;
    output.frameInterval = def.frameInterval;
    auto run = [&](const Vector &direction, double sign, double duration, Trajectory &out) {
        out.dimension = int(saddle.x.size());
        InitialValueProblem ivp;
        ivp.t0 = t0;
        ivp.t1 = t0 + duration;
        ivp.x0 = saddle.x + sign * def.epsilon * direction;
        const RunResult r = integrate(system, solver, ivp, output, out);
        if (r.status != RunStatus::Ok && m.status == RunStatus::Ok)
            m.status = r.status;
    };
    run(saddle.unstableDirection, +1, def.duration, m.unstable[0]);
    run(saddle.unstableDirection, -1, def.duration, m.unstable[1]);
    run(saddle.stableDirection, +1, -def.duration, m.stable[0]);
    run(saddle.stableDirection, -1, -def.duration, m.stable[1]);
    return m;
}

} // namespace fieldlab
