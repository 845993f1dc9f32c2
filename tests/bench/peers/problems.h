#pragma once
// The four problems of the peer comparison, each with the one right-hand side and the one Jacobian
// that every library's adapter calls (FieldLab's through a thin System wrapper, Boost.Odeint's
// through a functor, GSL's and CVODE's through their C callbacks), its initial value, its end time
// and its reference solution.
//
// The right-hand sides are inline functions of a type per problem, so that a library whose idiom
// is a functor template (Boost.Odeint) inlines them as it would in real use, while the others pay
// the indirect call their interface imposes (a virtual call for FieldLab, a function pointer for
// GSL and CVODE). Each formula is FieldLab's preset of the same name written out again, operation
// for operation; checkPresets() (problems.cpp) verifies at run time that both give the same f and J.

#include "fieldlab/presets.h"

#include <cmath>
#include <string>
#include <vector>

namespace fieldlab::bench {

/// A Jacobian written through strides: J(i, j) = data[i·rowStride + j·colStride], so that the
/// same code fills a row-major array (GSL, Boost's ublas), a column-major one (Eigen, CVODE's
/// dense SUNMatrix) without a copy.
struct JacobianView {
    double *data;
    int rowStride;
    int colStride;
    double &operator()(int i, int j) const { return data[i * rowStride + j * colStride]; }
};

using RhsFunction = void (*)(double t, const double *y, double *dy);
using JacobianFunction = void (*)(double t, const double *y, JacobianView J);

enum class ProblemId { Rotation, Arenstorf, VdpolTestset, Robertson };

/// Everything about a problem that is not its formula.
struct ProblemInfo {
    ProblemId id = ProblemId::Rotation;
    std::string name;         ///< as printed, and the FieldLab preset of the same formula
    std::string description;  ///< one line for the report
    ParameterValues presetValues; ///< the preset's parameters that make it this problem
    std::vector<double> y0;
    double t1 = 0;            ///< from t0 = 0
    bool stiff = false;
    std::string errorName;    ///< what error() measures, for the tables
    std::string referenceSource;
    std::vector<double> reference; ///< y(t1), or y0 for the closing error of a periodic orbit
    /// The error of a final state y against the reference (the measure errorName names).
    double (*error)(const ProblemInfo &, const double *y) = nullptr;
    RhsFunction rhs = nullptr;          ///< P::rhs, for the checks that need no inlining
    JacobianFunction jacobian = nullptr;
    std::vector<int> stepCounts;        ///< fixed-step sweep: steps over [0, t1] (empty: none)
    std::vector<int> shortStepCounts;   ///< the short runs' sweep, 1 … 64 steps over [0, t1] (empty: none)
    std::vector<double> tolerances;     ///< rtol of the adaptive sweep
    double atolOverRtol = 1;            ///< atol = rtol · this
    /// The first step given to the libraries that do not choose one (Boost.Odeint, GSL). These
    /// are the values behind the Boost.Odeint figures: they reproduce them exactly.
    double firstStep = 1e-6;
    int dimension() const { return int(y0.size()); }
};

// ---- Rotation: (−y, x), the exact solution is a circle ------------------------------------------

struct Rotation {
    static constexpr int n = 2;
    /// ω = 1, a value at run time as the preset's parameter is: every solver computes the same f,
    /// (−ωy, ωx), products included (a constant folded into one solver's f would leave it two
    /// multiplications a step short on the critical path).
    static inline double omega = 1.0;
    static void rhs(double, const double *y, double *dy)
    {
        dy[0] = -omega * y[1];
        dy[1] = omega * y[0];
    }
    static void jacobian(double, const double *, JacobianView J)
    {
        J(0, 0) = 0;
        J(0, 1) = -omega;
        J(1, 0) = omega;
        J(1, 1) = 0;
    }
    static const ProblemInfo &info();
};

// ---- Arenstorf: the restricted three-body orbit of period T -------------------------------------

struct Arenstorf {
    static constexpr int n = 4;
    static constexpr double mu = 0.012277471, mup = 1 - mu;
    /// The period (Hairer, Nørsett & Wanner, Solving ODE I, §II.0).
    static constexpr double period = 17.0652165601579625588917206249;
    static void rhs(double, const double *s, double *d)
    {
        const double x = s[0], y = s[1], vx = s[2], vy = s[3];
        const double r1 = std::hypot(x + mu, y), r2 = std::hypot(x - mup, y);
        const double d1 = r1 * r1 * r1, d2 = r2 * r2 * r2;
        d[0] = vx;
        d[1] = vy;
        d[2] = x + 2 * vy - mup * (x + mu) / d1 - mu * (x - mup) / d2;
        d[3] = y - 2 * vx - mup * y / d1 - mu * y / d2;
    }
    static void jacobian(double, const double *s, JacobianView J)
    {
        const double x = s[0], y = s[1];
        const double a = x + mu, b = x - mup;
        const double r1s = a * a + y * y, r2s = b * b + y * y;
        const double r1_3 = std::pow(r1s, 1.5), r2_3 = std::pow(r2s, 1.5);
        const double r1_5 = r1_3 * r1s, r2_5 = r2_3 * r2s;
        const double axx = 1 - mup * (1 / r1_3 - 3 * a * a / r1_5) - mu * (1 / r2_3 - 3 * b * b / r2_5);
        const double axy = mup * 3 * a * y / r1_5 + mu * 3 * b * y / r2_5;
        const double ayy = 1 - mup * (1 / r1_3 - 3 * y * y / r1_5) - mu * (1 / r2_3 - 3 * y * y / r2_5);
        const double rows[4][4] = {{0, 0, 1, 0}, {0, 0, 0, 1}, {axx, axy, 0, 2}, {axy, ayy, -2, 0}};
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                J(i, j) = rows[i][j];
    }
    static const ProblemInfo &info();
};

// ---- Van der Pol of the test set: y2' = ((1 − y1²) y2 − y1)/ε, ε = 1e-6 -------------------------

struct VdpolTestset {
    static constexpr int n = 2;
    static constexpr double eps = 1e-6;
    static void rhs(double, const double *x, double *d)
    {
        d[0] = x[1];
        d[1] = ((1 - x[0] * x[0]) * x[1] - x[0]) / eps;
    }
    static void jacobian(double, const double *x, JacobianView J)
    {
        J(0, 0) = 0;
        J(0, 1) = 1;
        J(1, 0) = (-2 * x[0] * x[1] - 1) / eps;
        J(1, 1) = (1 - x[0] * x[0]) / eps;
    }
    static const ProblemInfo &info();
};

// ---- Robertson's chemical kinetics, to t = 1e11 -------------------------------------------------

struct Robertson {
    static constexpr int n = 3;
    static constexpr double k1 = 0.04, k2 = 3e7, k3 = 1e4;
    static void rhs(double, const double *y, double *d)
    {
        const double a = -k1 * y[0] + k3 * y[1] * y[2];
        const double c = k2 * y[1] * y[1];
        d[0] = a;
        d[1] = -a - c;
        d[2] = c;
    }
    static void jacobian(double, const double *y, JacobianView J)
    {
        J(0, 0) = -k1;
        J(0, 1) = k3 * y[2];
        J(0, 2) = k3 * y[1];
        J(1, 0) = k1;
        J(1, 1) = -k3 * y[2] - 2 * k2 * y[1];
        J(1, 2) = -k3 * y[1];
        J(2, 0) = 0;
        J(2, 1) = 2 * k2 * y[1];
        J(2, 2) = 0;
    }
    static const ProblemInfo &info();
};

/// Calls f with a value of the problem type of id (f is a generic lambda, instantiated for all four).
template <class F>
decltype(auto) visitProblem(ProblemId id, F &&f)
{
    switch (id) {
    case ProblemId::Rotation: return f(Rotation{});
    case ProblemId::Arenstorf: return f(Arenstorf{});
    case ProblemId::VdpolTestset: return f(VdpolTestset{});
    case ProblemId::Robertson: break;
    }
    return f(Robertson{});
}

/// The four problems, in the order of the report.
const std::vector<const ProblemInfo *> &allProblems();

/// Compares each problem's f and J with those of FieldLab's preset of the same name at a few states
/// along the way (the initial state and perturbations of it). Returns one line per problem:
/// "identical" or the largest relative difference found.
std::vector<std::string> checkPresets();

} // namespace fieldlab::bench
