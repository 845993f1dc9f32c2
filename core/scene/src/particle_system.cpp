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

double heightAbove(const GroundDef &g, const SpaceVector &x)
{
    return g.normal[0] * x[0] + g.normal[1] * x[1] + g.normal[2] * x[2] - g.y;
}

std::optional<BelowGround> firstBelowGround(const ParticlesDef &def, const std::function<SpaceVector(int)> &positionOf)
{
    for (std::size_t i = 0; i < def.particles.size(); ++i) {
        if (def.particles[i].fixed)
            continue;
        const SpaceVector x = positionOf(int(i));
        // The ground it is deepest below (in 2-D the highest one; the first of equal depths).
        int deepest = -1;
        double depth = 0;
        for (std::size_t e = 0; e < def.effects.size(); ++e)
            if (const auto *g = std::get_if<GroundDef>(&def.effects[e])) {
                const double above = heightAbove(*g, x);
                if (above < 0 && (deepest < 0 || above < depth)) {
                    deepest = int(e);
                    depth = above;
                }
            }
        if (deepest < 0)
            continue;
        const auto &g = std::get<GroundDef>(def.effects[std::size_t(deepest)]);
        char numbers[64];
        if (def.dimension == 2)
            std::snprintf(numbers, sizeof numbers, "(y = %.6g < %.6g)", x[1], g.y);
        else
            std::snprintf(numbers, sizeof numbers, "(n·x = %.6g < %.6g)", depth + g.y, g.y);
        return BelowGround{int(i), "starts below the ground effects[" + std::to_string(deepest) + "] " + numbers};
    }
    return std::nullopt;
}

/// The built effects of one type; each call evaluates all of them and says how many it evaluated
/// (0 for a type without that part: gravity has no Jacobian, a ground no force).
class EffectGroup {
public:
    virtual ~EffectGroup() = default;
    virtual void add(const EffectDef &effect, int index, int particleCount, int dimension) = 0;
    virtual std::int64_t addForces(const ParticleState &s, Eigen::Ref<Vector> F) const = 0;
    virtual std::int64_t addJacobians(const ParticleState &s, Triplets &dFdx, Triplets &dFdv) const = 0;
    /// The entries addJacobians adds to dFdx and dFdv at most.
    virtual std::array<std::size_t, 2> jacobianEntries(int particleCount, int dimension) const = 0;
    virtual double energy(const ParticleState &s) const = 0;
    virtual bool symmetric() const = 0;
};

namespace {

template <class Def>
class TypedGroup final : public EffectGroup {
public:
    void add(const EffectDef &effect, int index, int particleCount, int dimension) override
    {
        m_items.push_back(effects::build(std::get<Def>(effect), index, particleCount, dimension));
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
    std::array<std::size_t, 2> jacobianEntries(int particleCount, int dimension) const override
    {
        std::array<std::size_t, 2> sum{0, 0};
        for (const auto &item : m_items) {
            const auto entries = effects::jacobianEntries<Def>(item, particleCount, dimension);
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

ParticleSystem::ParticleSystem(const ParticlesDef &def)
    : m_def(def), m_count(int(def.particles.size())), m_dim(def.dimension)
{
    if (m_dim != 2 && m_dim != 3)
        throw std::invalid_argument("dimension: must be 2 or 3, not " + std::to_string(m_dim));
    if (m_count == 0)
        throw std::invalid_argument("a particle scene needs at least one particle");
    m_masses.resize(m_dim * m_count);
    m_fixed.resize(std::size_t(m_count));
    for (int i = 0; i < m_count; ++i) {
        const ParticleDef &p = def.particles[std::size_t(i)];
        if (!(p.mass > 0) || !std::isfinite(p.mass))
            throw std::invalid_argument("particles[" + std::to_string(i) + "].mass: must be a positive number");
        m_masses.segment(m_dim * i, m_dim).setConstant(p.mass);
        m_fixed[std::size_t(i)] = p.fixed;
        if (!p.fixed)
            m_free.push_back(i);
    }
    // A ground's normal, unit (as the file reader makes it): the offset is then a distance.
    for (std::size_t e = 0; e < m_def.effects.size(); ++e)
        if (auto *g = std::get_if<GroundDef>(&m_def.effects[e])) {
            const double length = std::sqrt(g->normal[0] * g->normal[0] + g->normal[1] * g->normal[1] +
                                            g->normal[2] * g->normal[2]);
            if (!(length > 0) || !std::isfinite(length))
                throw std::invalid_argument("effects[" + std::to_string(e) + "].normal: must be a non-zero vector");
            if (length != 1)
                for (double &c : g->normal)
                    c /= length;
        }
    effects::forEachType([this]<class Def>(std::size_t) { m_groups.push_back(std::make_unique<TypedGroup<Def>>()); });
    for (std::size_t e = 0; e < m_def.effects.size(); ++e) {
        const EffectDef &effect = m_def.effects[e];
        m_groups[effect.index()]->add(effect, int(e), m_count, m_dim);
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
    m_force.resize(m_dim * m_count);
}

ParticleSystem::ParticleSystem(const ParticleSystem &other) : ParticleSystem(other.m_def) {}

ParticleSystem::~ParticleSystem() = default;

Vector ParticleSystem::initialState() const
{
    const int m = m_dim * m_count;
    Vector x(2 * m);
    for (int i = 0; i < m_count; ++i) {
        const ParticleDef &p = m_def.particles[std::size_t(i)];
        for (int c = 0; c < m_dim; ++c) {
            x[m_dim * i + c] = p.x[std::size_t(c)];
            x[m + m_dim * i + c] = p.v[std::size_t(c)];
        }
    }
    return x;
}

std::vector<std::string> ParticleSystem::variableNames() const
{
    // x0, y0[, z0], x1, y1[, z1], …, then vx0, vy0[, vz0], …
    static const char *const axes[3] = {"x", "y", "z"};
    std::vector<std::string> names;
    for (const char *prefix : {"", "v"})
        for (int i = 0; i < m_count; ++i)
            for (int c = 0; c < m_dim; ++c)
                names.push_back(std::string(prefix) + axes[c] + std::to_string(i));
    return names;
}

ParticleState ParticleSystem::stateOf(double t, const Vector &X) const
{
    const int m = m_dim * m_count;
    return ParticleState{t, X.head(m), X.tail(m), m_masses, m_fixed, m_count, m_dim};
}

SpaceVector ParticleSystem::positionOf(const Vector &X, int particle) const
{
    SpaceVector p{0, 0, 0};
    for (int c = 0; c < m_dim; ++c)
        p[std::size_t(c)] = X[m_dim * particle + c];
    return p;
}

void ParticleSystem::addForces(double t, const Vector &X, Eigen::Ref<Vector> F) const
{
    const ParticleState state = stateOf(t, X);
    F.setZero();
    for (std::size_t k = 0; k < m_groups.size(); ++k)
        m_forceCounts[k] += m_groups[k]->addForces(state, F);
}

void ParticleSystem::evaluate(double t, const Vector &X, Vector &dxdt) const
{
    const int d = m_dim, m = d * m_count;
    addForces(t, X, m_force);
    for (int i = 0; i < m_count; ++i) {
        if (m_fixed[std::size_t(i)]) {
            dxdt.segment(d * i, d).setZero();
            dxdt.segment(m + d * i, d).setZero();
        } else {
            dxdt.segment(d * i, d) = X.segment(m + d * i, d);
            dxdt.segment(m + d * i, d) = m_force.segment(d * i, d) / m_masses[d * i];
        }
    }
}

void ParticleSystem::forceJacobians(double t, const Vector &X, SparseMatrix &dFdx, SparseMatrix &dFdv) const
{
    const int m = m_dim * m_count;
    const ParticleState state = stateOf(t, X);
    if (m_dFdxTriplets.capacity() == 0 && m_dFdvTriplets.capacity() == 0) {
        std::array<std::size_t, 2> entries{0, 0};
        for (const auto &group : m_groups) {
            const auto e = group->jacobianEntries(m_count, m_dim);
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
            g[Eigen::Index(k * free + p)] = heightAbove(m_grounds[k], positionOf(X, m_free[p]));
}

std::string ParticleSystem::forbiddenSide(double, const Vector &X) const
{
    const auto below = firstBelowGround(m_def, [this, &X](int i) { return positionOf(X, i); });
    return below ? "particles[" + std::to_string(below->particle) + "]: " + below->reason : std::string();
}

void ParticleSystem::applyEvent(int i, double, Vector &X) const
{
    const std::size_t free = m_free.size();
    const GroundDef &ground = m_grounds[std::size_t(i) / free];
    const int particle = m_free[std::size_t(i) % free];
    const int d = m_dim, m = d * m_count;
    ++m_forceCounts[effects::indexOf<GroundDef>()];
    // Onto the plane and the normal velocity reflected, written as tangential part + normal part
    // so that an axis normal (the 2-D floor) gives y = height and vy → −e vy bit for bit.
    const SpaceVector &n = ground.normal;
    double along = 0, vn = 0;
    for (int c = 0; c < d; ++c) {
        along += n[std::size_t(c)] * X[d * particle + c];
        vn += n[std::size_t(c)] * X[m + d * particle + c];
    }
    const double vnAfter = vn < 0 ? -ground.restitution * vn : vn;
    for (int c = 0; c < d; ++c) {
        const double nc = n[std::size_t(c)];
        double &x = X[d * particle + c];
        double &v = X[m + d * particle + c];
        x = (x - along * nc) + ground.y * nc;
        v = (v - vn * nc) + vnAfter * nc;
    }
    // A tilted plane's projection rounds to either side; one a hair below would hide the next
    // impact (the event function would start negative and end negative), so step out along n̂.
    for (int k = 0; k < 8; ++k) {
        const double below = -heightAbove(ground, positionOf(X, particle));
        if (!(below > 0))
            break;
        for (int c = 0; c < d; ++c)
            X[d * particle + c] += std::ldexp(below, k) * n[std::size_t(c)];
    }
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
    const int d = m_dim, m = d * m_count;
    double e = 0;
    for (int i = 0; i < m_count; ++i)
        if (!m_fixed[std::size_t(i)])
            e += 0.5 * m_masses[d * i] * X.segment(m + d * i, d).squaredNorm();
    const ParticleState state = stateOf(0, X);
    for (const auto &group : m_groups)
        e += group->energy(state);
    return e;
}

} // namespace fieldlab
