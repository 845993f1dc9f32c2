#include "fieldlab/stability_function.h"
#include "fieldlab/contour.h"
#include "fieldlab/evaluator.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace fieldlab {

namespace {

using ComplexMatrix = Eigen::MatrixXcd;
using ComplexVector = Eigen::VectorXcd;

/// A Butcher tableau's A and b: all the linear behaviour of a Runge–Kutta method.
struct Tableau {
    Matrix a;
    Vector b;
};

Tableau tableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> b)
{
    Tableau t;
    const int s = int(b.size());
    t.a = Matrix::Zero(s, s);
    t.b.resize(s);
    int i = 0;
    for (const auto &row : a) {
        int j = 0;
        for (double v : row)
            t.a(i, j++) = v;
        ++i;
    }
    i = 0;
    for (double v : b)
        t.b[i++] = v;
    return t;
}

/// The tableau of the method as the steppers advance the solution (the higher-order weights of
/// the embedded pairs; the FSAL stage carries zero weight and is left out).
const Tableau *findTableau(const std::string &method)
{
    static const std::unordered_map<std::string, Tableau> tableaux = [] {
        const double r6 = std::sqrt(6.0);
        std::unordered_map<std::string, Tableau> m;
        m["euler"] = tableau({{0}}, {1});
        m["midpoint"] = tableau({{0, 0}, {0.5, 0}}, {0, 1});
        m["trapezoid"] = tableau({{0, 0}, {1, 0}}, {0.5, 0.5});
        m["rk4"] = tableau({{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1, 0}},
                           {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6});
        m["bs23"] = tableau({{0, 0, 0}, {0.5, 0, 0}, {0, 0.75, 0}}, {2.0 / 9, 1.0 / 3, 4.0 / 9});
        m["dopri5"] = tableau({{0, 0, 0, 0, 0, 0},
                               {1.0 / 5, 0, 0, 0, 0, 0},
                               {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
                               {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
                               {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
                               {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0}},
                              {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84});
        m["implicit-euler"] = tableau({{1}}, {1});
        m["implicit-trapezoid"] = tableau({{0, 0}, {0.5, 0.5}}, {0.5, 0.5});
        m["implicit-midpoint"] = tableau({{0.5}}, {1});
        m["radau5"] = tableau({{(88 - 7 * r6) / 360, (296 - 169 * r6) / 1800, (-2 + 3 * r6) / 225},
                               {(296 + 169 * r6) / 1800, (88 + 7 * r6) / 360, (-2 - 3 * r6) / 225},
                               {(16 - r6) / 36, (16 + r6) / 36, 1.0 / 9}},
                              {(16 - r6) / 36, (16 + r6) / 36, 1.0 / 9});
        return m;
    }();
    const auto it = tableaux.find(method);
    return it == tableaux.end() ? nullptr : &it->second;
}

const Tableau &requireTableau(const std::string &method)
{
    const Tableau *t = findTableau(method);
    if (t == nullptr)
        throw std::invalid_argument("unknown method '" + method + "' (see `fieldlab-cli methods`)");
    return *t;
}

Complex evaluate(const Tableau &t, Complex z)
{
    const int s = int(t.b.size());
    const ComplexMatrix m = ComplexMatrix::Identity(s, s) - z * t.a.cast<Complex>();
    const Eigen::FullPivLU<ComplexMatrix> lu(m);
    if (!lu.isInvertible())
        return {std::numeric_limits<double>::infinity(), 0.0};
    const ComplexVector k = lu.solve(ComplexVector::Ones(s));
    return 1.0 + z * t.b.cast<Complex>().dot(k); // dot() conjugates its left side; b is real
}

bool stableModulus(double modulus) { return modulus <= 1.0 + 1e-12; }

} // namespace

bool hasStabilityFunction(const std::string &method) { return findTableau(method) != nullptr; }

Complex stabilityFunction(const std::string &method, Complex z) { return evaluate(requireTableau(method), z); }

bool isStable(const std::string &method, Complex z) { return stableModulus(std::abs(stabilityFunction(method, z))); }

double realAxisStabilityLimit(const std::string &method)
{
    const Tableau &t = requireTableau(method);
    auto stable = [&t](double x) { return stableModulus(std::abs(evaluate(t, Complex(-x, 0)))); };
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

StabilityRegion stabilityRegion(const std::string &method, const StabilityRegionDef &def)
{
    const Tableau &t = requireTableau(method);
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
            const double m = std::abs(evaluate(t, node(i, j)));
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
        level, [&t](double re, double im) { return std::abs(evaluate(t, Complex(re, im))) - 1.0; }, grid);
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
    if (denseJacobianProblem(system.dimension()))
        return {}; // an n×n eigenproblem of that size is beyond the memory bound
    RunStats stats;
    Evaluator evaluator(system, stats);
    Matrix j(system.dimension(), system.dimension());
    evaluator.jacobian(t, x, j);
    if (!j.allFinite())
        return {};
    const Eigen::EigenSolver<Matrix> solver(j, false);
    if (solver.info() != Eigen::Success)
        return {};
    const auto &values = solver.eigenvalues();
    return std::vector<Complex>(values.data(), values.data() + values.size());
}

} // namespace fieldlab
