#pragma once
// Helpers shared by every suite that runs an integrator: states, solver definitions, one run,
// slopes and failure texts. Nothing here decides a verdict; every assertion lives in the suite that
// states its theory.

#include "fieldlab/integrator.h"
#include "fieldlab/newton.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/system.h"

#include <QByteArray>
#include <QString>

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

namespace fieldlab::testing {

/// A method's name as the suites hold it: a literal, a std::string or a QFETCH'd QString.
struct MethodName {
    MethodName(const char *name) : text(name) {}
    MethodName(std::string name) : text(std::move(name)) {}
    MethodName(const QString &name) : text(name.toStdString()) {}
    std::string text;
};

inline Vector vec(std::initializer_list<double> values)
{
    Vector v(Eigen::Index(values.size()));
    Eigen::Index i = 0;
    for (double d : values)
        v[i++] = d;
    return v;
}

inline NewtonMode newtonMode(const QString &name)
{
    NewtonMode mode = NewtonMode::Full;
    parseNewtonMode(name.toStdString(), mode);
    return mode;
}

/// A fixed-step definition of method at step h.
inline SolverDef fixedDef(const MethodName &method, double h, NewtonMode newton = NewtonMode::Full)
{
    SolverDef def;
    def.method = method.text;
    def.h = h;
    def.adaptive = false;
    def.newton.mode = newton;
    return def;
}

/// An adaptive definition with an automatic first step.
inline SolverDef adaptiveDef(const MethodName &method, const Tolerance &tolerance)
{
    SolverDef def;
    def.method = method.text;
    def.h = 0;
    def.adaptive = true;
    def.tolerance = tolerance;
    return def;
}

/// An adaptive definition under the mixed tolerance atol = rtol = tol.
inline SolverDef adaptiveDef(const MethodName &method, double tol)
{
    return adaptiveDef(method, Tolerance::mixed(tol, tol));
}

inline RunResult run(const System &system, const SolverDef &def, double t0, double t1, const Vector &x0,
                     Trajectory &trajectory, const OutputDef &output = {}, RunControl *control = nullptr)
{
    InitialValueProblem ivp;
    ivp.t0 = t0;
    ivp.t1 = t1;
    ivp.x0 = x0;
    return integrate(system, def, ivp, output, trajectory, control);
}

inline Vector lastState(const Trajectory &trajectory) { return trajectory.state(trajectory.size() - 1); }

inline Vector exact(const System &system, double t0, const Vector &x0, double t)
{
    Vector out(system.dimension());
    system.exactSolution(t0, x0, t, out);
    return out;
}

/// Least-squares slope of log(y) against log(x).
inline double logLogSlope(const std::vector<double> &x, const std::vector<double> &y)
{
    const std::size_t n = x.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// "ok: reached t = 1" for failure messages.
inline QString describe(const RunResult &result)
{
    return QStringLiteral("%1: %2").arg(runStatusName(result.status), QString::fromStdString(result.message));
}

/// "1.23e-04, 5.6e-05, …" for failure messages.
inline QString list(const std::vector<double> &values, int precision = 3)
{
    QString text;
    for (double v : values)
        text += (text.isEmpty() ? QString() : QStringLiteral(", ")) + QString::number(v, 'e', precision);
    return text;
}

/// Holds a QVERIFY2 message alive for the duration of the macro.
inline QByteArray msg(const QString &text) { return text.toUtf8(); }

} // namespace fieldlab::testing
