#include "fieldlab/stability_function.h"
#include "fieldlab/contour.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/method_registry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Dense>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace fieldlab {

namespace {

using ComplexMatrix = Eigen::MatrixXcd;
using ComplexVector = Eigen::VectorXcd;

const ButcherTableau &requireTableau(const std::string &method)
{
    const MethodEntry *entry = findMethodEntry(method);
    if (entry == nullptr)
        throw std::invalid_argument("unknown method '" + method + "' (see `fieldlab-cli methods`)");
    if (entry->tableau.empty())
        throw std::invalid_argument(method + (entry->amplification != nullptr
                                                  ? " is a multistep method: it has no R(z) of one-step form, only the "
                                                    "growth of its characteristic polynomial"
                                                  : " steps x'' = a(x), not x' = λx: it has no stability function"));
    return entry->tableau;
}

/// R(z) of t, whose A is lower triangular or not (lowerTriangular: said by the caller, who may
/// have found it once for many z).
Complex evaluate(const ButcherTableau &t, bool lowerTriangular, Complex z)
{
    const int s = int(t.b.size());
    constexpr int kSmall = 16;
    if (s <= kSmall && lowerTriangular) {
        // The same forward substitution without the matrices: the stability check evaluates R at
        // every step of every run, and the allocations were most of each evaluation.
        std::array<Complex, kSmall> k;
        Complex sum = 0;
        for (int i = 0; i < s; ++i) {
            const Complex diagonal = 1.0 - z * t.a(i, i);
            if (diagonal == Complex(0, 0))
                return {std::numeric_limits<double>::infinity(), 0.0}; // a pole: 1 − z aᵢᵢ = 0
            Complex rhs = 1.0;
            for (int j = 0; j < i; ++j)
                rhs += z * t.a(i, j) * k[std::size_t(j)];
            k[std::size_t(i)] = diagonal == Complex(1, 0) ? rhs : rhs / diagonal; // explicit stages: no division
            sum += t.b(i) * k[std::size_t(i)];
        }
        return 1.0 + z * sum;
    }
    const ComplexMatrix m = ComplexMatrix::Identity(s, s) - z * t.a.cast<Complex>();
    ComplexVector k;
    if (lowerTriangular) {
        // Explicit and diagonally implicit methods: forward substitution, exact where I − zA is
        // unit triangular. A pivoting LU would call it singular once |z| is large (its determinant
        // is 1 but its entries grow like |z|), and the stability view would show a pole that is not there.
        for (int i = 0; i < s; ++i)
            if (m(i, i) == Complex(0, 0))
                return {std::numeric_limits<double>::infinity(), 0.0}; // a pole: 1 − z aᵢᵢ = 0
        k = m.triangularView<Eigen::Lower>().solve(ComplexVector::Ones(s));
    } else {
        const Eigen::FullPivLU<ComplexMatrix> lu(m);
        if (!lu.isInvertible())
            return {std::numeric_limits<double>::infinity(), 0.0};
        k = lu.solve(ComplexVector::Ones(s));
    }
    return 1.0 + z * t.b.cast<Complex>().dot(k); // dot() conjugates its left side; b is real
}

Complex evaluate(const ButcherTableau &t, Complex z) { return evaluate(t, t.a.isLowerTriangular(0.0), z); }

bool stableModulus(double modulus) { return modulus <= 1.0 + 1e-12; }

/// The largest |ζ| among the roots of ζ⁴ + c₁ζ³ + c₂ζ² + c₃ζ + c₄ (the eigenvalues of its companion matrix).
double largestRoot(Complex c1, Complex c2, Complex c3, Complex c4)
{
    Eigen::Matrix4cd companion = Eigen::Matrix4cd::Zero();
    companion(0, 0) = -c1;
    companion(0, 1) = -c2;
    companion(0, 2) = -c3;
    companion(0, 3) = -c4;
    companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
    const Eigen::ComplexEigenSolver<Eigen::Matrix4cd> solver(companion, false);
    if (solver.info() != Eigen::Success)
        return std::numeric_limits<double>::infinity();
    return solver.eigenvalues().cwiseAbs().maxCoeff();
}

/// The growth of a step at z: |R(z)| of a one-step method, the largest root of a multistep one.
StepGrowth growthOf(const std::string &method) { return StepGrowth(method); }

/// The largest x with growth(−s) ≤ 1 for every s in [0, x] (without isStable's slack: the limit is
/// where the growth is 1 itself, exactly 2 for Euler).
double realAxisLimit(const std::function<double(Complex)> &growth)
{
    auto stable = [&growth](double x) { return growth(Complex(-x, 0)) <= 1.0; };
    // March out in steps of 1/64 until the first unstable point (every explicit limit of the
    // catalogue is below 4; an A-stable method stays stable to the end of the search), then bisect.
    constexpr double step = 1.0 / 64, far = 1e4;
    double x = step;
    while (x < 64 && stable(x))
        x += step;
    if (x >= 64)
        return stable(far) ? std::numeric_limits<double>::infinity() : far;
    double lo = x - step, hi = x;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (stable(mid) ? lo : hi) = mid;
    }
    return lo;
}

} // namespace

double adamsBashforth4Amplification(Complex z)
{
    // ρ(ζ) − zσ(ζ) = ζ⁴ − ζ³ − (z/24)(55ζ³ − 59ζ² + 37ζ − 9).
    const Complex w = z / 24.0;
    return largestRoot(-1.0 - 55.0 * w, 59.0 * w, -37.0 * w, 9.0 * w);
}

double adamsMoulton4PeceAmplification(Complex z)
{
    // x₊ = (1 + 28w + 495w²) xₙ − (5w + 531w²) xₙ₋₁ + (w + 333w²) xₙ₋₂ − 81w² xₙ₋₃, w = z/24: the
    // corrector 9x* + 19xₙ − 5xₙ₋₁ + xₙ₋₂ with the AB4 prediction x* put in.
    const Complex w = z / 24.0, w2 = w * w;
    return largestRoot(-1.0 - 28.0 * w - 495.0 * w2, 5.0 * w + 531.0 * w2, -w - 333.0 * w2, 81.0 * w2);
}

namespace {

/// ρ and σ of a formula, lowest degree first.
struct CharacteristicPolynomials {
    std::vector<double> rho, sigma;
};

/// p ← p·(ζ − 1).
void timesZetaMinusOne(std::vector<double> &p)
{
    p.push_back(0);
    for (std::size_t j = p.size() - 1; j > 0; --j)
        p[j] = p[j - 1] - p[j];
    p[0] = -p[0];
}

CharacteristicPolynomials characteristicPolynomials(LinearMultistepFormula formula, int order)
{
    const int d = order;
    CharacteristicPolynomials c{std::vector<double>(std::size_t(d) + 1, 0.0), std::vector<double>(std::size_t(d) + 1, 0.0)};
    // Σⱼ cⱼ ζ^{d−j} (ζ − 1)ʲ for j from j0 to j1, added into p.
    auto addDifferences = [d](std::vector<double> &p, int j0, int j1, auto coefficient) {
        for (int j = j0; j <= j1; ++j) {
            std::vector<double> term = {1.0};
            for (int i = 0; i < j; ++i)
                timesZetaMinusOne(term);
            for (std::size_t i = 0; i < term.size(); ++i)
                p[i + std::size_t(d - j)] += coefficient(j) * term[i];
        }
    };
    if (formula == LinearMultistepFormula::Bdf) {
        addDifferences(c.rho, 1, d, [](int j) { return 1.0 / j; });
        c.sigma[std::size_t(d)] = 1;
    } else {
        c.rho[std::size_t(d)] = 1;
        c.rho[std::size_t(d - 1)] = -1;
        const std::vector<double> g = adamsMoultonGammas(d);
        addDifferences(c.sigma, 0, d - 1, [&g](int j) { return g[std::size_t(j)]; });
    }
    return c;
}

Complex evaluatePolynomial(const std::vector<double> &p, Complex zeta)
{
    Complex v = 0;
    for (std::size_t j = p.size(); j-- > 0;)
        v = v * zeta + p[j];
    return v;
}

} // namespace

std::vector<double> adamsMoultonGammas(int count)
{
    std::vector<double> g(std::size_t(count), 0.0);
    g[0] = 1;
    for (int j = 1; j < count; ++j) {
        double sum = 0;
        for (int i = 0; i < j; ++i)
            sum += g[std::size_t(i)] / double(j - i + 1);
        g[std::size_t(j)] = -sum;
    }
    return g;
}

double multistepGrowth(LinearMultistepFormula formula, int order, Complex z)
{
    const CharacteristicPolynomials c = characteristicPolynomials(formula, order);
    const int d = order;
    std::vector<Complex> p(std::size_t(d) + 1);
    for (std::size_t j = 0; j < p.size(); ++j)
        p[j] = c.rho[j] - z * c.sigma[j];
    const Complex lead = p[std::size_t(d)];
    if (std::abs(lead) <= 1e-14 * std::max(1.0, std::abs(z)))
        return std::numeric_limits<double>::infinity(); // a root at infinity: the pole of σ's leading term
    ComplexMatrix companion = ComplexMatrix::Zero(d, d);
    for (int j = 0; j < d; ++j)
        companion(0, j) = -p[std::size_t(d - 1 - j)] / lead;
    for (int i = 1; i < d; ++i)
        companion(i, i - 1) = 1.0;
    const Eigen::ComplexEigenSolver<ComplexMatrix> solver(companion, false);
    if (solver.info() != Eigen::Success)
        return std::numeric_limits<double>::infinity();
    return solver.eigenvalues().cwiseAbs().maxCoeff();
}

double alphaAngleDegrees(LinearMultistepFormula formula, int order)
{
    const CharacteristicPolynomials c = characteristicPolynomials(formula, order);
    const double pi = std::acos(-1.0);
    double alpha = pi / 2;
    constexpr int samples = 20000;
    for (int i = 1; i <= samples; ++i) {
        const Complex zeta = std::polar(1.0, pi * i / samples);
        const Complex z = evaluatePolynomial(c.rho, zeta) / evaluatePolynomial(c.sigma, zeta);
        if (std::isfinite(z.real()) && std::isfinite(z.imag()) && std::abs(z) > 1e-12)
            alpha = std::min(alpha, pi - std::abs(std::arg(z)));
    }
    // A locus through the negative real axis gives 0 up to rounding (2.5e-14° for Adams 10–12).
    const double degrees = alpha * 180 / pi;
    return degrees < 1e-9 ? 0.0 : degrees;
}

double realAxisStabilityLimit(LinearMultistepFormula formula, int order)
{
    // The boundary locus says where to look (the first point where it meets the negative real
    // axis, or nowhere), the growth of ρ − zσ decides: stable just inside, unstable just beyond,
    // then bisection. realAxisLimit's march would take 4096 eigenvalue problems an order, a
    // quarter of a second at every start of the program for the 17 orders of bdf and adams.
    const auto growth = [formula, order](double x) { return multistepGrowth(formula, order, Complex(-x, 0)); };
    const CharacteristicPolynomials c = characteristicPolynomials(formula, order);
    const double pi = std::acos(-1.0);
    constexpr int samples = 20000;
    double crossing = std::numeric_limits<double>::infinity();
    Complex previous = 0;
    for (int i = 1; i <= samples; ++i) {
        const Complex zeta = std::polar(1.0, pi * i / samples);
        const Complex z = evaluatePolynomial(c.rho, zeta) / evaluatePolynomial(c.sigma, zeta);
        const bool meets = i == samples ? true : i > 1 && (previous.imag() > 0) != (z.imag() > 0);
        if (meets && z.real() < 0 && std::isfinite(z.real())) {
            const double w = i == samples ? 1.0 : previous.imag() / (previous.imag() - z.imag());
            crossing = std::min(crossing, -(previous.real() + w * (z.real() - previous.real())));
        }
        previous = z;
    }
    if (std::isinf(crossing)) {
        bool stable = true;
        for (double x : {1e-3, 1.0, 10.0, 100.0, 1e4})
            stable = stable && growth(x) <= 1.0 + 1e-12;
        if (stable)
            return crossing;
    } else if (growth(0.99 * crossing) <= 1.0 && growth(1.01 * crossing) > 1.0) {
        double lo = 0.99 * crossing, hi = 1.01 * crossing;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (growth(mid) <= 1.0 ? lo : hi) = mid;
        }
        return lo;
    }
    return realAxisLimit([&growth](Complex z) { return growth(-z.real()); }); // the locus misled: march
}

bool hasStabilityRegion(const std::string &method)
{
    const MethodEntry *entry = findMethodEntry(method);
    return entry != nullptr && (!entry->tableau.empty() || entry->amplification != nullptr);
}

double stepGrowth(const std::string &method, Complex z) { return growthOf(method)(z); }

namespace {

/// A real polynomial's coefficients, from z⁰ up.
using Polynomial = std::vector<long double>;

Polynomial product(const Polynomial &p, const Polynomial &q)
{
    Polynomial r(p.size() + q.size() - 1, 0.0L);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < q.size(); ++j)
            r[i + j] += p[i] * q[j];
    return r;
}

/// p += c·z·q.
void addShifted(Polynomial &p, long double c, const Polynomial &q)
{
    if (p.size() < q.size() + 1)
        p.resize(q.size() + 1, 0.0L);
    for (std::size_t j = 0; j < q.size(); ++j)
        p[j + 1] += c * q[j];
}

/// p(z) by Horner's rule in long double.
std::complex<long double> horner(const Polynomial &p, Complex z)
{
    const long double zr = z.real(), zi = z.imag();
    auto k = p.rbegin();
    long double re = *k, im = 0;
    for (++k; k != p.rend(); ++k) {
        const long double r = re * zr - im * zi + *k;
        im = re * zi + im * zr;
        re = r;
    }
    return {re, im};
}

void trim(Polynomial &p)
{
    while (p.size() > 1 && p.back() == 0.0L)
        p.pop_back();
}

} // namespace

StepGrowth::StepGrowth(const std::string &method)
{
    const MethodEntry *entry = findMethodEntry(method);
    if (entry != nullptr && entry->amplification != nullptr) {
        m_amplification = entry->amplification;
        return;
    }
    m_tableau = &requireTableau(method);
    m_lowerTriangular = m_tableau->a.isLowerTriangular(0.0);
    if (!m_lowerTriangular)
        return;
    // The substitution kᵢ = (1 + z Σⱼ<ᵢ aᵢⱼ kⱼ)/Lᵢ, Lᵢ = 1 − z aᵢᵢ, on polynomials: kᵢ = Nᵢ/Dᵢ with
    // Dᵢ = L₁…Lᵢ and Nᵢ = Dᵢ₋₁ + z Σⱼ<ᵢ aᵢⱼ Nⱼ Lⱼ₊₁…Lᵢ₋₁; then R = 1 + z Σ bᵢ kᵢ = P/Dₛ with
    // P = Dₛ + z Σ bᵢ Nᵢ Lᵢ₊₁…Lₛ. In long double, like the evaluation. The same recurrence on
    // |aᵢⱼ|, |bᵢ| (and 1 + z|aᵢᵢ|) bounds what each coefficient is a sum of: a coefficient within
    // the tableau's own rounding (its entries are doubles: rosenbrock23's γ = 1 − 1/√2) of zero
    // against that bound is zero. That is an L-stable method's top one, R(∞) = 0, whose 3e-18
    // would stop |R| falling like 1/|z| at about 1e-15.
    const Matrix &a = m_tableau->a;
    const Vector &b = m_tableau->b;
    const int s = m_tableau->stages();
    auto numerator = [&](bool bound) {
        auto entry = [bound](double v) { return bound ? std::abs((long double)v) : (long double)v; };
        auto factors = [&](int from, int to) { // L_from … L_to (empty: 1), 0-based
            Polynomial p{1.0L};
            for (int m = from; m <= to; ++m)
                p = product(p, {1.0L, bound ? entry(a(m, m)) : -entry(a(m, m))});
            return p;
        };
        std::vector<Polynomial> numerators;
        for (int i = 0; i < s; ++i) {
            Polynomial n = factors(0, i - 1);
            for (int j = 0; j < i; ++j)
                if (a(i, j) != 0)
                    addShifted(n, entry(a(i, j)), product(numerators[std::size_t(j)], factors(j + 1, i - 1)));
            numerators.push_back(std::move(n));
        }
        Polynomial p = factors(0, s - 1);
        for (int i = 0; i < s; ++i)
            if (b(i) != 0)
                addShifted(p, entry(b(i)), product(numerators[std::size_t(i)], factors(i + 1, s - 1)));
        return p;
    };
    m_numerator = numerator(false);
    const Polynomial bound = numerator(true);
    constexpr long double kRounding = 64 * std::numeric_limits<double>::epsilon();
    for (std::size_t k = 0; k < m_numerator.size(); ++k)
        if (std::abs(m_numerator[k]) <= kRounding * bound[k])
            m_numerator[k] = 0;
    trim(m_numerator);
    for (int i = 0; i < s; ++i)
        if (a(i, i) != 0)
            m_diagonal.push_back(a(i, i));
}

double StepGrowth::operator()(Complex z) const
{
    if (m_amplification != nullptr)
        return m_amplification(z);
    if (m_numerator.empty())
        return std::abs(evaluate(*m_tableau, m_lowerTriangular, z));
    // Horner's rule in long double: near dop853's limit (−6.39, where Σ|γₖ||z|ᵏ ≈ 600) double
    // rounding alone would move |R| by 1.5e-12, past the check's slack of 1e-12 about 1; the
    // 64-bit significand leaves 1e-15. Its range also keeps |z|¹² finite for any finite z.
    const std::complex<long double> p = horner(m_numerator, z);
    if (m_diagonal.empty())
        return std::hypot(double(p.real()), double(p.imag())); // explicit: R is P
    // Q as the product of its factors, not its coefficients: near a repeated pole (rodas4's
    // (1 − z/4)⁶) the coefficients' sum cancels to nothing, the factors do not.
    const long double zr = z.real(), zi = z.imag();
    long double qr = 1, qi = 0;
    for (long double d : m_diagonal) {
        const long double fr = 1 - zr * d, fi = -zi * d;
        if (fr == 0 && fi == 0)
            return std::numeric_limits<double>::infinity(); // the pole 1/aᵢᵢ
        const long double r = qr * fr - qi * fi;
        qi = qr * fi + qi * fr;
        qr = r;
    }
    return double(std::hypot(p.real(), p.imag()) / std::hypot(qr, qi));
}

bool hasStabilityFunction(const std::string &method)
{
    const MethodEntry *entry = findMethodEntry(method);
    return entry != nullptr && !entry->tableau.empty();
}

Complex stabilityFunction(const ButcherTableau &tableau, Complex z) { return evaluate(tableau, z); }

Complex stabilityFunction(const std::string &method, Complex z) { return evaluate(requireTableau(method), z); }

bool isStable(const std::string &method, Complex z) { return stableModulus(stepGrowth(method, z)); }

double realAxisStabilityLimit(const std::string &method) { return realAxisLimit(growthOf(method)); }

double realAxisStabilityLimit(const ButcherTableau &t)
{
    return realAxisLimit([&t](Complex z) { return std::abs(evaluate(t, z)); });
}

bool isAStable(const ButcherTableau &t)
{
    if (!t.a.isLowerTriangular(0.0))
        return false; // a fully implicit tableau's poles are not its diagonal: not judged here
    // A pole 1/aᵢᵢ in the left half-plane, or none at all (explicit: R is a polynomial): not A-stable.
    if ((t.a.diagonal().array() < 0).any() || !(t.a.diagonal().array() > 0).any())
        return false;
    for (int k = -300; k <= 800; ++k) {
        const double y = std::pow(10.0, k / 100.0);
        if (!stableModulus(std::abs(evaluate(t, Complex(0, y)))) || !stableModulus(std::abs(evaluate(t, Complex(0, -y)))))
            return false;
    }
    return true;
}

double realAxisStabilityLimit(double (*amplification)(Complex)) { return realAxisLimit(amplification); }

StabilityRegion stabilityRegion(const std::string &method, const StabilityRegionDef &def)
{
    if (findMethodEntry(method) != nullptr && !hasStabilityRegion(method)) {
        StabilityRegion none; // verlet, symplectic-euler: a method of x'' = a(x) has no region of x' = λx
        none.def = def;
        return none;
    }
    const std::function<double(Complex)> growth = growthOf(method);
    if (def.columns < 2 || def.rows < 2 || !(def.re[0] < def.re[1]) || !(def.im[0] < def.im[1]))
        throw std::invalid_argument("stability region: needs a window with re[0] < re[1], im[0] < im[1] "
                                    "and at least 2×2 nodes");
    StabilityRegion region;
    region.def = def;
    const int nx = def.columns, ny = def.rows;
    const double dx = (def.re[1] - def.re[0]) / (nx - 1), dy = (def.im[1] - def.im[0]) / (ny - 1);
    auto node = [&](int i, int j) { return Complex(def.re[0] + i * dx, def.im[0] + j * dy); };
    region.modulus.resize(std::size_t(nx) * std::size_t(ny));
    // |R| − 1 at the nodes; a pole (implicit Euler's z = 1) is non-finite: its cells are left out.
    std::vector<double> level(region.modulus.size());
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double m = growth(node(i, j));
            const std::size_t k = std::size_t(j * nx + i);
            region.modulus[k] = m;
            level[k] = m - 1.0;
        }
    // The boundary |R| = 1 by the shared marching squares, each crossing located on |R| itself.
    ContourGrid grid;
    grid.xMin = def.re[0];
    grid.xMax = def.re[1];
    grid.yMin = def.im[0];
    grid.yMax = def.im[1];
    grid.cellsX = nx - 1;
    grid.cellsY = ny - 1;
    const Contour contour = traceZeroContour(
        level, [&growth](double re, double im) { return growth(Complex(re, im)) - 1.0; }, grid);
    for (const Polyline &branch : contour.branches) {
        std::vector<Complex> line;
        line.reserve(branch.points.size() + 1);
        for (const auto &p : branch.points)
            line.emplace_back(p[0], p[1]);
        if (branch.closed && !line.empty())
            line.push_back(line.front());
        region.boundary.push_back(std::move(line));
    }
    return region;
}

std::vector<Complex> jacobianEigenvalues(const System &system, double t, const Vector &x)
{
    std::vector<Complex> lambda;
    if (denseJacobianProblem(system.dimension()))
        return lambda; // an n×n eigenproblem of that size is beyond the memory bound
    RunStats stats;
    Evaluator evaluator(system, stats);
    Matrix j(system.dimension(), system.dimension());
    jacobianEigenvalues(evaluator, t, x, j, lambda);
    return lambda;
}

void jacobianEigenvalues(Evaluator &f, double t, const Vector &x, Matrix &j, std::vector<Complex> &lambda)
{
    lambda.clear();
    f.jacobian(t, x, j);
    // Entry by entry: Eigen's allFinite (x − x == 0, reduced) costs more than this on a 2 × 2.
    if (!std::all_of(j.data(), j.data() + j.size(), [](double v) { return std::isfinite(v); }))
        return;
    if (j.rows() == 1) {
        lambda.push_back(Complex(j(0, 0), 0.0));
        return;
    }
    if (j.rows() == 2) {
        // Closed form, in Eigen's order (a complex pair with its positive imaginary part first):
        // λ = m ± √(p² + bc), m = (a + d)/2, p = (a − d)/2, without the cancellation of tr² − 4 det.
        // The check solves one eigenproblem a step, and the plane's fields are 2 × 2.
        const double m = 0.5 * (j(0, 0) + j(1, 1)), p = 0.5 * (j(0, 0) - j(1, 1));
        const double discriminant = p * p + j(0, 1) * j(1, 0);
        if (!std::isfinite(discriminant))
            return;
        const double root = std::sqrt(std::abs(discriminant));
        if (discriminant < 0) {
            lambda.emplace_back(m, root);
            lambda.emplace_back(m, -root);
        } else {
            lambda.emplace_back(m + root, 0.0);
            lambda.emplace_back(m - root, 0.0);
        }
        return;
    }
    const Eigen::EigenSolver<Matrix> solver(j, false);
    if (solver.info() != Eigen::Success)
        return;
    const auto &values = solver.eigenvalues();
    lambda.assign(values.data(), values.data() + values.size());
}

} // namespace fieldlab
