#include "fieldlab/particle_system.h"

#include "effects/effect_list.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fieldlab {

const char *effectTypeName(const EffectDef &effect) { return effects::kNames[effect.index()]; }

EffectShape effectShapes(const ParticlesDef &def)
{
    EffectShape shape;
    for (const EffectDef &effect : def.effects)
        std::visit(
            [&shape](const auto &d) {
                if constexpr (effects::HasShape<std::decay_t<decltype(d)>>)
                    EffectTraits<std::decay_t<decltype(d)>>::shape(d, shape);
            },
            effect);
    return shape;
}

std::optional<BelowGround> firstBelowGround(const ParticlesDef &def, const std::function<double(int)> &heightOf)
{
    // Below any ground is below the highest one (the first of equal heights is named).
    int highest = -1;
    double top = 0;
    for (std::size_t e = 0; e < def.effects.size(); ++e)
        if (const auto *g = std::get_if<GroundDef>(&def.effects[e]); g != nullptr && (highest < 0 || g->y > top)) {
            highest = int(e);
            top = g->y;
        }
    if (highest < 0)
        return std::nullopt;
    for (std::size_t i = 0; i < def.particles.size(); ++i) {
        const double y = heightOf(int(i));
        if (def.particles[i].fixed || !(y < top))
            continue;
        char numbers[64];
        std::snprintf(numbers, sizeof numbers, "(y = %.6g < %.6g)", y, top);
        return BelowGround{int(i), "starts below the ground effects[" + std::to_string(highest) + "] " + numbers};
    }
    return std::nullopt;
}

/// The built effects of one type; each call evaluates all of them and says how many it evaluated
/// (0 for a type without that part: gravity has no Jacobian, a ground no force).
class EffectGroup {
public:
    virtual ~EffectGroup() = default;
    virtual void add(const EffectDef &effect, int index, int particleCount) = 0;
    virtual std::int64_t addForces(const ParticleState &s, Eigen::Ref<Vector> F) const = 0;
    virtual std::int64_t addJacobians(const ParticleState &s, Triplets &dFdx, Triplets &dFdv) const = 0;
    /// The entries addJacobians adds to dFdx and dFdv at most.
    virtual std::array<std::size_t, 2> jacobianEntries(int particleCount) const = 0;
    virtual double energy(const ParticleState &s) const = 0;
    virtual bool symmetric() const = 0;
};

namespace {

template <class Def>
class TypedGroup final : public EffectGroup {
public:
    void add(const EffectDef &effect, int index, int particleCount) override
    {
        m_items.push_back(effects::build(std::get<Def>(effect), index, particleCount));
    }
    std::int64_t addForces(const ParticleState &s, Eigen::Ref<Vector> F) const override
    {
        if constexpr (effects::HasForce<Def>) {
            for (const auto &item : m_items)
                EffectTraits<Def>::addForce(item, s, F);
            return std::int64_t(m_items.size());
        }
        return 0;
    }
    std::int64_t addJacobians(const ParticleState &s, Triplets &dFdx, Triplets &dFdv) const override
    {
        if constexpr (effects::HasJacobian<Def>) {
            for (const auto &item : m_items)
                EffectTraits<Def>::addJacobian(item, s, dFdx, dFdv);
            return std::int64_t(m_items.size());
        }
        return 0;
    }
    std::array<std::size_t, 2> jacobianEntries(int particleCount) const override
    {
        std::array<std::size_t, 2> sum{0, 0};
        for (const auto &item : m_items) {
            const auto entries = effects::jacobianEntries<Def>(item, particleCount);
            sum[0] += entries[0];
            sum[1] += entries[1];
        }
        return sum;
    }
    double energy(const ParticleState &s) const override
    {
        double e = 0;
        if constexpr (effects::HasEnergy<Def>)
            for (const auto &item : m_items)
                e += EffectTraits<Def>::energy(item, s);
        return e;
    }
    bool symmetric() const override { return m_items.empty() || effects::symmetricJacobian<Def>(); }

private:
    std::vector<effects::Model<Def>> m_items;
};

} // namespace

ParticleSystem::ParticleSystem(const ParticlesDef &def) : m_def(def), m_count(int(def.particles.size()))
{
    if (m_count == 0)
        throw std::invalid_argument("a particle scene needs at least one particle");
    m_masses.resize(2 * m_count);
    m_fixed.resize(std::size_t(m_count));
    for (int i = 0; i < m_count; ++i) {
        const ParticleDef &p = def.particles[std::size_t(i)];
        if (!(p.mass > 0) || !std::isfinite(p.mass))
            throw std::invalid_argument("particles[" + std::to_string(i) + "].mass: must be a positive number");
        m_masses[2 * i] = m_masses[2 * i + 1] = p.mass;
        m_fixed[std::size_t(i)] = p.fixed;
        if (!p.fixed)
            m_free.push_back(i);
    }
    effects::forEachType([this]<class Def>(std::size_t) { m_groups.push_back(std::make_unique<TypedGroup<Def>>()); });
    for (std::size_t e = 0; e < def.effects.size(); ++e) {
        const EffectDef &effect = def.effects[e];
        m_groups[effect.index()]->add(effect, int(e), m_count);
        if (const auto *g = std::get_if<GroundDef>(&effect))
            m_grounds.push_back(*g);
        if (const auto *d = std::get_if<DragDef>(&effect))
            m_velocityDependent = m_velocityDependent || d->k != 0;
        if (const auto *w = std::get_if<WindDef>(&effect))
            m_velocityDependent = m_velocityDependent || w->k != 0;
        if (const auto *s = std::get_if<SpringDef>(&effect))
            m_velocityDependent = m_velocityDependent || s->damping != 0;
    }
    for (const auto &group : m_groups)
        m_symmetric = m_symmetric && group->symmetric();
    m_forceCounts.assign(effects::kTypeCount, 0);
    m_jacobianCounts.assign(effects::kTypeCount, 0);
    m_force.resize(2 * m_count);
}

ParticleSystem::ParticleSystem(const ParticleSystem &other) : ParticleSystem(other.m_def) {}

ParticleSystem::~ParticleSystem() = default;

Vector ParticleSystem::initialState() const
{
    Vector x(4 * m_count);
    for (int i = 0; i < m_count; ++i) {
        const ParticleDef &p = m_def.particles[std::size_t(i)];
        x.segment<2>(2 * i) << p.x[0], p.x[1];
        x.segment<2>(2 * m_count + 2 * i) << p.v[0], p.v[1];
    }
    return x;
}

std::vector<std::string> ParticleSystem::variableNames() const
{
    // x0, y0, x1, y1, …, then vx0, vy0, vx1, vy1, …
    std::vector<std::string> names;
    for (const char *prefix : {"", "v"})
        for (int i = 0; i < m_count; ++i) {
            names.push_back(std::string(prefix) + "x" + std::to_string(i));
            names.push_back(std::string(prefix) + "y" + std::to_string(i));
        }
    return names;
}

void ParticleSystem::addForces(double t, const Vector &X, Eigen::Ref<Vector> F) const
{
    const int m = 2 * m_count;
    const ParticleState state{t, X.head(m), X.tail(m), m_masses, m_fixed, m_count};
    F.setZero();
    for (std::size_t k = 0; k < m_groups.size(); ++k)
        m_forceCounts[k] += m_groups[k]->addForces(state, F);
}

void ParticleSystem::evaluate(double t, const Vector &X, Vector &dxdt) const
{
    const int m = 2 * m_count;
    addForces(t, X, m_force);
    for (int i = 0; i < m_count; ++i) {
        if (m_fixed[std::size_t(i)]) {
            dxdt.segment<2>(2 * i).setZero();
            dxdt.segment<2>(m + 2 * i).setZero();
        } else {
            dxdt.segment<2>(2 * i) = X.segment<2>(m + 2 * i);
            dxdt.segment<2>(m + 2 * i) = m_force.segment<2>(2 * i) / m_masses[2 * i];
        }
    }
}

void ParticleSystem::forceJacobians(double t, const Vector &X, SparseMatrix &dFdx, SparseMatrix &dFdv) const
{
    const int m = 2 * m_count;
    const ParticleState state{t, X.head(m), X.tail(m), m_masses, m_fixed, m_count};
    if (m_dFdxTriplets.capacity() == 0 && m_dFdvTriplets.capacity() == 0) {
        std::array<std::size_t, 2> entries{0, 0};
        for (const auto &group : m_groups) {
            const auto e = group->jacobianEntries(m_count);
            entries[0] += e[0];
            entries[1] += e[1];
        }
        m_dFdxTriplets.reserve(entries[0]);
        m_dFdvTriplets.reserve(entries[1]);
    }
    m_dFdxTriplets.clear();
    m_dFdvTriplets.clear();
    for (std::size_t k = 0; k < m_groups.size(); ++k)
        m_jacobianCounts[k] += m_groups[k]->addJacobians(state, m_dFdxTriplets, m_dFdvTriplets);
    m_dFdxAssembly.assemble(m_dFdxTriplets, m, m, dFdx);
    m_dFdvAssembly.assemble(m_dFdvTriplets, m, m, dFdv);
}

int ParticleSystem::eventCount() const { return int(m_grounds.size() * m_free.size()); }

void ParticleSystem::eventFunctions(double, const Vector &X, Vector &g) const
{
    const std::size_t free = m_free.size();
    for (std::size_t k = 0; k < m_grounds.size(); ++k)
        for (std::size_t p = 0; p < free; ++p)
            g[Eigen::Index(k * free + p)] = X[2 * m_free[p] + 1] - m_grounds[k].y;
}

std::string ParticleSystem::forbiddenSide(double, const Vector &X) const
{
    const auto below = firstBelowGround(m_def, [&X](int i) { return X[2 * i + 1]; });
    return below ? "particles[" + std::to_string(below->particle) + "]: " + below->reason : std::string();
}

void ParticleSystem::applyEvent(int i, double, Vector &X) const
{
    const std::size_t free = m_free.size();
    const GroundDef &ground = m_grounds[std::size_t(i) / free];
    const int particle = m_free[std::size_t(i) % free];
    const int m = 2 * m_count;
    ++m_forceCounts[effects::indexOf<GroundDef>()];
    X[2 * particle + 1] = ground.y;
    double &vy = X[m + 2 * particle + 1];
    if (vy < 0)
        vy = -ground.restitution * vy;
}

namespace {

std::map<std::string, std::int64_t> byName(const std::vector<std::int64_t> &counts)
{
    std::map<std::string, std::int64_t> named;
    for (std::size_t k = 0; k < counts.size(); ++k)
        named[effects::kNames[k]] = counts[k];
    return named;
}

} // namespace

std::map<std::string, std::int64_t> ParticleSystem::effectEvaluations() const { return byName(m_forceCounts); }

std::map<std::string, std::int64_t> ParticleSystem::effectJacobianEvaluations() const { return byName(m_jacobianCounts); }

double ParticleSystem::energy(const Vector &X) const
{
    const int m = 2 * m_count;
    double e = 0;
    for (int i = 0; i < m_count; ++i)
        if (!m_fixed[std::size_t(i)])
            e += 0.5 * m_masses[2 * i] * X.segment<2>(m + 2 * i).squaredNorm();
    const ParticleState state{0, X.head(m), X.tail(m), m_masses, m_fixed, m_count};
    for (const auto &group : m_groups)
        e += group->energy(state);
    return e;
}

} // namespace fieldlab
