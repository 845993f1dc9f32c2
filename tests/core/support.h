#pragma once
// Helpers of the core suites beyond run_support.h's: preset states, a field without its Jacobian or
// its compiled steps, the typed logistic field, the methods that run adaptively.

#include "fieldlab/expression_system.h"
#include "fieldlab/methods.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/presets.h"

#include "run_support.h"
#include "stiff_references.h"

#include <QVector>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace fieldlab::testing {

inline Vector presetX0(const std::string &name)
{
    const PresetInfo *info = findPreset(name);
    Vector v(Eigen::Index(info->x0.size()));
    for (std::size_t i = 0; i < info->x0.size(); ++i)
        v[Eigen::Index(i)] = info->x0[i];
    return v;
}

/// The published end states of the stiff benchmarks (stiff_references.h), as the rows compare them.
inline const QVector<double> kVdpolTestsetReference(kVdpolTestsetEnd.begin(), kVdpolTestsetEnd.end());
inline const QVector<double> kRobertsonReference(kRobertsonEnd.begin(), kRobertsonEnd.end());

/// |endᵢ − refᵢ| / (atol + rtol |refᵢ|) for each component: the share of the mixed tolerance's
/// allowance a global error takes (≤ 1: within the tolerance). reference: a published end state
/// (QVector<double>) or a closed form's (Vector).
template <class Reference>
std::vector<double> allowanceShares(const Vector &end, const Reference &reference, double atol, double rtol)
{
    std::vector<double> shares;
    for (int i = 0; i < end.size(); ++i)
        shares.push_back(std::abs(end[i] - reference[i]) / (atol + rtol * std::abs(reference[i])));
    return shares;
}

/// A ball dropped from 1 m at rest, under gravity, onto a floor of restitution 0.8: bounces at
/// t = √(2/g) and every 2·0.8ᵏ·√(2/g) after (the multistep methods' restart at an event).
inline ParticlesDef droppedBall()
{
    ParticlesDef def;
    ParticleDef ball;
    ball.x = {0, 1};
    def.particles = {ball};
    GroundDef ground;
    ground.restitution = 0.8;
    def.effects = {GravityDef{}, ground};
    return def;
}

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

/// The same field without its compiled steps (System::stepKernel): f and J through the virtual
/// calls only, as a field of any size is stepped. It does not say the field is autonomous either:
/// test_rosenbrock's autonomousSkipsTimeDifference compares it, paying ∂f/∂t, with the field.
class WithoutKernel final : public System {
public:
    explicit WithoutKernel(const System &field) : m_field(field) {}
    int dimension() const override { return m_field.dimension(); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_field.evaluate(t, x, dxdt); }
    bool hasJacobian() const override { return m_field.hasJacobian(); }
    void jacobian(double t, const Vector &x, Matrix &J) const override { m_field.jacobian(t, x, J); }
    // The orthant too: a preset that keeps x ≥ 0 rejects the steps that leave it, with or without its kernel.
    bool keepsNonNegative() const override { return m_field.keepsNonNegative(); }
    std::vector<std::string> variableNames() const override { return m_field.variableNames(); }
    std::unique_ptr<System> clone() const override { return std::make_unique<WithoutKernel>(m_field); }

private:
    const System &m_field;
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

/// The global errors at t1 of fixed steps h0, h0/2, … h0/2^(count − 1) (h0/16 by default) against reference, and their
/// least-squares slope in log–log: a method's empirical order. failure: the message of a run that
/// did not reach t1 (then the rest is partial).
struct OrderMeasurement {
    std::vector<double> hs, errors;
    double slope = NAN;
    std::string failure;
};

inline OrderMeasurement measureOrder(const System &system, const std::string &method, NewtonMode newton, double h0,
                                     double t1, const Vector &x0, const Vector &reference, int count = 5)
{
    OrderMeasurement m;
    for (int k = 0; k < count; ++k) {
        const double h = h0 / double(1 << k);
        Trajectory trajectory;
        const RunResult result = run(system, fixedDef(method, h, newton), 0, t1, x0, trajectory);
        if (result.status != RunStatus::Ok) {
            m.failure = result.message;
            return m;
        }
        m.hs.push_back(h);
        m.errors.push_back((lastState(trajectory) - reference).norm());
    }
    m.slope = logLogSlope(m.hs, m.errors);
    return m;
}

/// Every method of the catalogue that can run adaptively on any field (radau5 always does): not
/// ab4 and abm4 (fixed steps only), nor symplectic-euler and verlet (X = (x, v) only, test_geometric).
inline std::vector<const char *> adaptiveMethods()
{
    std::vector<const char *> names;
    for (const MethodInfo &info : methodCatalog())
        if (!info.fixedOnly && !info.secondOrder)
            names.push_back(info.name.c_str()); // the catalogue is static
    return names;
}

} // namespace fieldlab::testing
