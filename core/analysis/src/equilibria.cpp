#include "fieldlab/equilibria.h"

#include "fieldlab/evaluator.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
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
    case EquilibriumKind::Degenerate: return "degenerate";
    }
    return "?";
}

EquilibriumKind classifyEigenvalues(const Eigen::VectorXcd &lambda, double tol)
{
    const int n = int(lambda.size());
    double scale = 0;
    for (int k = 0; k < n; ++k)
        scale = std::max(scale, std::abs(lambda[k]));
    if (scale == 0 || !std::isfinite(scale))
        return EquilibriumKind::Degenerate;
    const double eps = tol * scale;
    int negative = 0, positive = 0, imaginary = 0, complex = 0;
    for (int k = 0; k < n; ++k) {
        if (std::abs(lambda[k]) <= eps)
            return EquilibriumKind::Degenerate;
        const bool isComplex = std::abs(lambda[k].imag()) > eps;
        complex += isComplex;
        if (std::abs(lambda[k].real()) <= eps) {
            if (!isComplex)
                return EquilibriumKind::Degenerate;
            ++imaginary;
        } else if (lambda[k].real() < 0) {
            ++negative;
        } else {
            ++positive;
        }
        // Repeated real eigenvalues: the node/star/improper-node boundary.
        for (int l = 0; l < k; ++l)
            if (!isComplex && std::abs(lambda[l].imag()) <= eps && std::abs(lambda[k] - lambda[l]) <= eps)
                return EquilibriumKind::Degenerate;
    }
    if (imaginary == n)
        return EquilibriumKind::Centre;
    if (imaginary > 0)
        return EquilibriumKind::Degenerate; // mixed centre and hyperbolic directions
    if (negative > 0 && positive > 0)
        return EquilibriumKind::Saddle;
    if (negative == n)
        return complex ? EquilibriumKind::StableFocus : EquilibriumKind::StableNode;
    return complex ? EquilibriumKind::UnstableFocus : EquilibriumKind::UnstableNode;
}

namespace {

Vector baseState(const System &system, const EquilibriumSearchDef &def)
{
    Vector x = Vector::Zero(system.dimension());
    if (def.held.size() == x.size())
        x = def.held;
    return x;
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
    e.kind = classifyEigenvalues(e.eigenvalues, def.eigenTolerance);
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

std::vector<Equilibrium> findEquilibria(const System &system, const EquilibriumSearchDef &def)
{
    std::vector<Equilibrium> found;
    const int n = system.dimension();
    if (n < 2 || def.xIndex < 0 || def.yIndex < 0 || def.xIndex >= n || def.yIndex >= n
        || def.xIndex == def.yIndex || !(def.xMax > def.xMin) || !(def.yMax > def.yMin) || def.gridX < 1
        || def.gridY < 1)
        return found;
    if (auto problem = denseJacobianProblem(n))
        throw std::invalid_argument(*problem); // every Newton step takes J (n×n) and a root its eigenvalues
    const double width = def.xMax - def.xMin, height = def.yMax - def.yMin;
    const double diagonal = std::hypot(width, height);
    const double maxStep = def.maxStepFraction * diagonal;
    const int i = def.xIndex, j = def.yIndex;

    RunStats stats;
    Evaluator evaluator(system, stats);
    Vector x = baseState(system, def), f(n);
    Matrix J(n, n);
    std::vector<Vector> roots;

    for (int gy = 0; gy < def.gridY; ++gy) {
        for (int gx = 0; gx < def.gridX; ++gx) {
            x[i] = def.xMin + (gx + 0.5) * width / def.gridX;
            x[j] = def.yMin + (gy + 0.5) * height / def.gridY;
            bool converged = false;
            for (int it = 0; it < def.maxIterations; ++it) {
                evaluator.f(def.t, x, f);
                const Eigen::Vector2d F(f[i], f[j]);
                if (!F.allFinite())
                    break;
                evaluator.jacobian(def.t, x, J, &f);
                Eigen::Matrix2d B;
                B << J(i, i), J(i, j), J(j, i), J(j, j);
                const Eigen::FullPivLU<Eigen::Matrix2d> lu(B);
                if (!lu.isInvertible())
                    break;
                Eigen::Vector2d dx = -lu.solve(F);
                const double step = dx.norm();
                if (!std::isfinite(step))
                    break;
                if (step > maxStep)
                    dx *= maxStep / step; // damping: a bounded step
                x[i] += dx[0];
                x[j] += dx[1];
                // Far outside the view: this start belongs to another root.
                if (x[i] < def.xMin - width || x[i] > def.xMax + width || x[j] < def.yMin - height
                    || x[j] > def.yMax + height)
                    break;
                if (step <= 1e-13 * diagonal) {
                    converged = true;
                    break;
                }
            }
            if (!converged) {
                evaluator.f(def.t, x, f);
                const double scale = 1 + std::abs(x[i]) + std::abs(x[j]);
                converged = std::hypot(f[i], f[j]) <= def.residualTolerance * scale;
            }
            if (!converged || x[i] < def.xMin || x[i] > def.xMax || x[j] < def.yMin || x[j] > def.yMax)
                continue;
            bool duplicate = false;
            for (const Vector &r : roots)
                if (std::hypot(r[i] - x[i], r[j] - x[j]) <= def.duplicateFraction * diagonal)
                    duplicate = true;
            if (!duplicate)
                roots.push_back(x);
        }
    }
    std::sort(roots.begin(), roots.end(), [&](const Vector &a, const Vector &b) {
        return a[i] != b[i] ? a[i] < b[i] : a[j] < b[j];
    });
    for (const Vector &r : roots)
        found.push_back(analyseEquilibrium(system, r, def));
    return found;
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
