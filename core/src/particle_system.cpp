#include "fieldlab/particle_system.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fieldlab {

const char *effectTypeName(const EffectDef &effect)
{
    static const char *names[] = {"gravity", "drag", "spring", "field-force", "ground"};
    return names[effect.index()];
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

struct ParticleSystem::FieldForce {
    std::unique_ptr<System> field;
    double scale = 1;
    mutable Vector point{Vector::Zero(2)}, value{Vector::Zero(2)};
    mutable Matrix J{Matrix::Zero(2, 2)};
};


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
    for (std::size_t e = 0; e < def.effects.size(); ++e) {
        const EffectDef &effect = def.effects[e];
        if (const auto *g = std::get_if<GravityDef>(&effect))
            m_gravity.push_back(*g);
        else if (const auto *d = std::get_if<DragDef>(&effect))
            m_drag.push_back(*d);
        else if (const auto *s = std::get_if<SpringDef>(&effect)) {
            if (s->a < 0 || s->b < 0 || s->a >= m_count || s->b >= m_count || s->a == s->b)
                throw std::invalid_argument("effects[" + std::to_string(e) +
                                            "]: a spring joins two different existing particles");
            m_springs.push_back(*s);
        } else if (const auto *f = std::get_if<FieldForceDef>(&effect)) {
            auto force = std::make_unique<FieldForce>();
            force->field = buildPlaneField(f->field);
            if (force->field->dimension() != 2)
                throw std::invalid_argument("effects[" + std::to_string(e) + "].field: must be a 2-D field");
            force->scale = f->scale;
            m_fieldForces.push_back(std::move(force));
        } else if (const auto *g = std::get_if<GroundDef>(&effect))
            m_grounds.push_back(*g);
    }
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
    const auto x = X.head(m);
    const auto v = X.tail(m);
    F.setZero();
    for (const GravityDef &g : m_gravity) {
        ++m_forceCounts[Gravity];
        for (int i = 0; i < m_count; ++i) {
            F[2 * i] += m_masses[2 * i] * g.g[0];
            F[2 * i + 1] += m_masses[2 * i] * g.g[1];
        }
    }
    for (const DragDef &d : m_drag) {
        ++m_forceCounts[Drag];
        F -= d.k * v;
    }
    m_forceCounts[Spring] += std::int64_t(m_springs.size());
    for (const SpringDef &s : m_springs) {
        const Eigen::Vector2d d = x.segment<2>(2 * s.a) - x.segment<2>(2 * s.b);
        const double length = d.norm();
        if (!(length > 0))
            continue; // coincident ends: no direction, no force
        const Eigen::Vector2d u = d / length;
        const Eigen::Vector2d dv = v.segment<2>(2 * s.a) - v.segment<2>(2 * s.b);
        const Eigen::Vector2d f = -(s.k * (length - s.rest) + s.damping * dv.dot(u)) * u;
        F.segment<2>(2 * s.a) += f;
        F.segment<2>(2 * s.b) -= f;
    }
    for (const auto &ff : m_fieldForces) {
        ++m_forceCounts[FieldForceType];
        for (int i = 0; i < m_count; ++i) {
            ff->point << x[2 * i], x[2 * i + 1];
            ff->field->evaluate(t, ff->point, ff->value);
            F.segment<2>(2 * i) += ff->scale * ff->value;
        }
    }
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
    const auto x = X.head(m);
    const auto v = X.tail(m);
    std::vector<Eigen::Triplet<double>> tx, tv;
    tx.reserve(16 * m_springs.size() + 4 * std::size_t(m_count) * m_fieldForces.size());
    tv.reserve(16 * m_springs.size() + std::size_t(m) * m_drag.size());
    for (const DragDef &d : m_drag) {
        ++m_jacobianCounts[Drag];
        for (int i = 0; i < m; ++i)
            tv.emplace_back(i, i, -d.k);
    }
    m_jacobianCounts[Spring] += std::int64_t(m_springs.size());
    for (const SpringDef &s : m_springs) {
        const Eigen::Vector2d d = x.segment<2>(2 * s.a) - x.segment<2>(2 * s.b);
        const double length = d.norm();
        if (!(length > 0))
            continue;
        const Eigen::Vector2d u = d / length;
        const Eigen::Vector2d dv = v.segment<2>(2 * s.a) - v.segment<2>(2 * s.b);
        const Eigen::Matrix2d uu = u * u.transpose();
        const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - uu;
        // ∂F_a/∂x_a = −k[uuᵀ + (1 − rest/L)(I − uuᵀ)] − c (Δv·u)/L (I − uuᵀ). The damping term's
        // non-symmetric part u Δvᵀ(I − uuᵀ)/L is dropped, as Baraff & Witkin do, to keep the
        // reduced matrix symmetric; Newton then converges linearly instead of quadratically.
        const Eigen::Matrix2d Kx = -s.k * (uu + (1 - s.rest / length) * P) - s.damping * dv.dot(u) / length * P;
        const Eigen::Matrix2d Kv = -s.damping * uu;
        const int ends[2] = {s.a, s.b};
        for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q) {
                const double sign = p == q ? 1.0 : -1.0;
                for (int r = 0; r < 2; ++r)
                    for (int c = 0; c < 2; ++c) {
                        tx.emplace_back(2 * ends[p] + r, 2 * ends[q] + c, sign * Kx(r, c));
                        if (s.damping != 0)
                            tv.emplace_back(2 * ends[p] + r, 2 * ends[q] + c, sign * Kv(r, c));
                    }
            }
    }
    for (const auto &ff : m_fieldForces) {
        ++m_jacobianCounts[FieldForceType];
        for (int i = 0; i < m_count; ++i) {
            ff->point << x[2 * i], x[2 * i + 1];
            if (ff->field->hasJacobian()) {
                ff->field->jacobian(t, ff->point, ff->J);
            } else {
                // Central differences of the plane field (its evaluations count as field-force ones).
                for (int c = 0; c < 2; ++c) {
                    const double h = 1e-6 * std::max(1.0, std::abs(ff->point[c]));
                    Vector plus = ff->point, minus = ff->point, fp(2), fm(2);
                    plus[c] += h;
                    minus[c] -= h;
                    ff->field->evaluate(t, plus, fp);
                    ff->field->evaluate(t, minus, fm);
                    ff->J.col(c) = (fp - fm) / (2 * h);
                }
            }
            for (int r = 0; r < 2; ++r)
                for (int c = 0; c < 2; ++c)
                    tx.emplace_back(2 * i + r, 2 * i + c, ff->scale * ff->J(r, c));
        }
    }
    dFdx.resize(m, m);
    dFdv.resize(m, m);
    dFdx.setFromTriplets(tx.begin(), tx.end());
    dFdv.setFromTriplets(tv.begin(), tv.end());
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
    ++m_forceCounts[Ground];
    X[2 * particle + 1] = ground.y;
    double &vy = X[m + 2 * particle + 1];
    if (vy < 0)
        vy = -ground.restitution * vy;
}

std::map<std::string, std::int64_t> ParticleSystem::effectEvaluations() const
{
    static const char *names[] = {"gravity", "drag", "spring", "field-force", "ground"};
    std::map<std::string, std::int64_t> counts;
    for (int k = 0; k < TypeCount; ++k)
        counts[names[k]] = m_forceCounts[std::size_t(k)];
    return counts;
}

std::map<std::string, std::int64_t> ParticleSystem::effectJacobianEvaluations() const
{
    static const char *names[] = {"gravity", "drag", "spring", "field-force", "ground"};
    std::map<std::string, std::int64_t> counts;
    for (int k = 0; k < TypeCount; ++k)
        counts[names[k]] = m_jacobianCounts[std::size_t(k)];
    return counts;
}

double ParticleSystem::energy(const Vector &X) const
{
    const int m = 2 * m_count;
    double e = 0;
    for (int i = 0; i < m_count; ++i)
        if (!m_fixed[std::size_t(i)]) {
            e += 0.5 * m_masses[2 * i] * X.segment<2>(m + 2 * i).squaredNorm();
            for (const GravityDef &g : m_gravity)
                e -= m_masses[2 * i] * (g.g[0] * X[2 * i] + g.g[1] * X[2 * i + 1]);
        }
    for (const SpringDef &s : m_springs) {
        const double stretch = (X.segment<2>(2 * s.a) - X.segment<2>(2 * s.b)).norm() - s.rest;
        e += 0.5 * s.k * stretch * stretch;
    }
    return e;
}

} // namespace fieldlab
