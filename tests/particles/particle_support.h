#pragma once
// Small helpers shared by the particle suites: building particle definitions, solver settings and
// runs. Nothing here decides a verdict; every assertion lives in the suite that states its theory.

#include "fieldlab/integrator.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/solver_def.h"

#include <QByteArray>
#include <QString>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab::test {

/// The particles as a generic first-order system: no SecondOrderSystem and no sparse Jacobian, so
/// integrate() gives them the dense methods (OneStageImplicit, radau5's dense LU).
class DenseView final : public System {
public:
    explicit DenseView(const ParticleSystem &particles) : m_particles(particles) {}
    int dimension() const override { return m_particles.dimension(); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_particles.evaluate(t, x, dxdt); }
    bool hasJacobian() const override { return true; }
    void jacobian(double t, const Vector &x, Matrix &J) const override { m_particles.jacobian(t, x, J); }
    std::unique_ptr<System> clone() const override { return std::make_unique<DenseView>(m_particles); }

private:
    const ParticleSystem &m_particles;
};

inline ParticleDef particle(double x, double y, double vx = 0, double vy = 0, double mass = 1, bool fixed = false)
{
    ParticleDef p;
    p.x = {x, y};
    p.v = {vx, vy};
    p.mass = mass;
    p.fixed = fixed;
    return p;
}

inline SpringDef spring(int a, int b, double k, double rest, double damping = 0)
{
    SpringDef s;
    s.a = a;
    s.b = b;
    s.k = k;
    s.rest = rest;
    s.damping = damping;
    return s;
}

inline GravityDef gravity(double gx, double gy)
{
    GravityDef g;
    g.g = {gx, gy};
    return g;
}

inline GroundDef ground(double y, double restitution)
{
    GroundDef g;
    g.y = y;
    g.restitution = restitution;
    return g;
}

inline WindDef wind(double wx, double wy, double k)
{
    WindDef d;
    d.w = {wx, wy};
    d.k = k;
    return d;
}

/// What building a ParticleSystem of def throws (std::invalid_argument's message), or
/// "built without complaint".
inline QString buildVerdict(const ParticlesDef &def)
{
    try {
        ParticleSystem system(def);
    } catch (const std::invalid_argument &e) {
        return QString::fromUtf8(e.what());
    }
    return QStringLiteral("built without complaint");
}

inline NewtonMode newtonMode(const QString &name)
{
    NewtonMode mode = NewtonMode::Full;
    parseNewtonMode(name.toStdString(), mode);
    return mode;
}

/// A fixed-step definition of method at step h.
inline SolverDef fixedDef(const std::string &method, double h, NewtonMode newton = NewtonMode::Full)
{
    SolverDef def;
    def.method = method;
    def.h = h;
    def.adaptive = false;
    def.newton.mode = newton;
    return def;
}

/// An adaptive definition (mixed tolerance atol = rtol = tol) with an automatic first step.
inline SolverDef adaptiveDef(const std::string &method, double tol)
{
    SolverDef def;
    def.method = method;
    def.h = 0;
    def.adaptive = true;
    def.tolerance = Tolerance::mixed(tol, tol);
    return def;
}

inline RunResult run(const System &system, const SolverDef &def, double t0, double t1, const Vector &x0,
                     Trajectory &trajectory, const OutputDef &output = {})
{
    InitialValueProblem ivp;
    ivp.t0 = t0;
    ivp.t1 = t1;
    ivp.x0 = x0;
    return integrate(system, def, ivp, output, trajectory);
}

inline Vector lastState(const Trajectory &trajectory) { return trajectory.state(trajectory.size() - 1); }

/// "ok: reached t = 1" for failure messages.
inline QString describe(const RunResult &result)
{
    return QStringLiteral("%1: %2").arg(runStatusName(result.status), QString::fromStdString(result.message));
}

inline QString list(const std::vector<double> &values, int precision = 3)
{
    QString text;
    for (double v : values)
        text += (text.isEmpty() ? QString() : QStringLiteral(", ")) + QString::number(v, 'e', precision);
    return text;
}

/// Holds a QVERIFY2 message alive for the duration of the macro.
inline QByteArray msg(const QString &text) { return text.toUtf8(); }

} // namespace fieldlab::test
