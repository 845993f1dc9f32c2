#pragma once
// Small helpers shared by the core suites: building states, running a problem, fitting slopes.
// Nothing here decides a verdict; every assertion lives in the suite that states its theory.

#include "fieldlab/expression_system.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include <QByteArray>
#include <QString>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fieldlab::test {

inline Vector vec(std::initializer_list<double> values)
{
    Vector v(Eigen::Index(values.size()));
    Eigen::Index i = 0;
    for (double d : values)
        v[i++] = d;
    return v;
}

inline Vector presetX0(const std::string &name)
{
    const PresetInfo *info = findPreset(name);
    Vector v(Eigen::Index(info->x0.size()));
    for (std::size_t i = 0; i < info->x0.size(); ++i)
        v[Eigen::Index(i)] = info->x0[i];
    return v;
}

inline NewtonMode newtonMode(const QString &name)
{
    NewtonMode mode = NewtonMode::Full;
    parseNewtonMode(name.toStdString(), mode);
    return mode;
}

/// A fixed-step definition of method at step h.
inline SolverDef fixedDef(const QString &method, double h, NewtonMode newton = NewtonMode::Full)
{
    SolverDef def;
    def.method = method.toStdString();
    def.h = h;
    def.adaptive = false;
    def.newton.mode = newton;
    return def;
}

/// An adaptive definition with an automatic first step.
inline SolverDef adaptiveDef(const QString &method, const Tolerance &tolerance)
{
    SolverDef def;
    def.method = method.toStdString();
    def.h = 0;
    def.adaptive = true;
    def.tolerance = tolerance;
    return def;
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

/// A field with its Jacobian hidden, so that the Evaluator differences it: how a drawn field, or a
/// typed one the symbolic form cannot write, is integrated.
class WithoutJacobian final : public System {
public:
    explicit WithoutJacobian(std::unique_ptr<System> inner) : m_inner(std::move(inner)) {}
    int dimension() const override { return m_inner->dimension(); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_inner->evaluate(t, x, dxdt); }
    std::vector<std::string> variableNames() const override { return m_inner->variableNames(); }
    std::unique_ptr<System> clone() const override { return std::make_unique<WithoutJacobian>(m_inner->clone()); }

private:
    std::unique_ptr<System> m_inner;
};

/// The logistic equation with a time-varying rate, typed: nonlinear, non-autonomous (the stage
/// times matter), with its symbolic Jacobian. Exact solution in closed form.
inline std::unique_ptr<ExpressionSystem> logisticField()
{
    ExpressionDef def;
    def.variables = {"x"};
    def.rhs = {"x*(1-x)*(1+cos(t))"};
    def.exact = {"1/(1+(1/x0-1)*exp(-(t+sin(t)-t0-sin(t0))))"};
    return std::make_unique<ExpressionSystem>(def);
}

/// Every method of the catalogue: each can run adaptively (radau5 always does).
inline std::vector<const char *> adaptiveMethods()
{
    std::vector<const char *> names;
    for (const MethodInfo &info : methodCatalog())
        names.push_back(info.name.c_str()); // the catalogue is static
    return names;
}

} // namespace fieldlab::test
