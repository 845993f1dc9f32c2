#pragma once
// The system of a particle scene: x'' = F(x, v, t)/m summed over the effects the scene lists.

#include "fieldlab/particles.h"
#include "fieldlab/second_order_system.h"
#include "fieldlab/sparse_assembly.h"

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fieldlab {

class EffectGroup;          // the built effects of one type (particle_system.cpp)
struct ParticleState;       // what an effect reads (effects/effect_traits.h)

/// N particles in d = 2 or 3 dimensions (ParticlesDef::dimension): X = (x₁, y₁[, z₁], …, then the
/// velocities in the same order), n = 2dN (4N in the plane, 6N in space, METHODS.md §11).
///
/// Only the effects named in the definition are built; each type keeps its own evaluation
/// counters (forces and Jacobians), so that a run can prove which code it touched. Counters are
/// per object: give each thread its own clone(). Ground effects are events: gᵢ = n̂·xᵢ − offset for
/// every free particle (in 2-D yᵢ − height), and the jump reflects the normal velocity times the
/// restitution. A ground is one-sided (gᵢ < 0, below it, is forbidden): a particle can meet it only
/// from the allowed side.
class ParticleSystem final : public SecondOrderSystem {
public:
    explicit ParticleSystem(const ParticlesDef &def);
    ParticleSystem(const ParticleSystem &other);
    ~ParticleSystem() override;

    int dimension() const override { return 2 * m_dim * m_count; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override;
    std::vector<std::string> variableNames() const override;
    std::unique_ptr<System> clone() const override { return std::make_unique<ParticleSystem>(*this); }

    const Vector &masses() const override { return m_masses; }
    bool isFixed(int coordinate) const override { return m_fixed[std::size_t(coordinate / m_dim)]; }
    void forceJacobians(double t, const Vector &x, SparseMatrix &dFdx, SparseMatrix &dFdv) const override;
    bool symmetricJacobians() const override { return m_symmetric; }
    /// A drag, a wind or a damped spring with a non-zero coefficient makes F depend on v.
    bool forceDependsOnVelocity() const override { return m_velocityDependent; }

    int eventCount() const override;
    void eventFunctions(double t, const Vector &x, Vector &g) const override;
    void applyEvent(int i, double t, Vector &x) const override;
    /// "particles[i]: starts below the ground effects[k] (y = … < …)" (firstBelowGround), or empty.
    std::string forbiddenSide(double t, const Vector &x) const override;

    int particleCount() const { return m_count; }
    /// The space's dimension d, 2 or 3: particle i's position is X[d i … d i + d − 1].
    int spaceDimension() const { return m_dim; }
    /// The initial state the definition gives.
    Vector initialState() const;

    /// Force evaluations per effect type ("gravity", "spring", …): one per effect instance per f.
    std::map<std::string, std::int64_t> effectEvaluations() const;
    /// Jacobian evaluations per effect type.
    std::map<std::string, std::int64_t> effectJacobianEvaluations() const;

    /// Kinetic plus gravitational plus spring potential energy, J (for the stiff-chain lesson).
    double energy(const Vector &x) const;

private:
    void addForces(double t, const Vector &x, Eigen::Ref<Vector> force) const;
    ParticleState stateOf(double t, const Vector &x) const;
    SpaceVector positionOf(const Vector &x, int particle) const;

    ParticlesDef m_def;
    int m_count = 0;
    int m_dim = 2;
    Vector m_masses;          // per coordinate
    std::vector<bool> m_fixed;// per particle
    std::vector<int> m_free;  // free particles, for the ground events
    std::vector<std::unique_ptr<EffectGroup>> m_groups; // one per effect type, in EffectDef's order
    std::vector<GroundDef> m_grounds;                   // the events
    bool m_symmetric = true;
    bool m_velocityDependent = false;
    mutable std::vector<std::int64_t> m_forceCounts;    // per effect type
    mutable std::vector<std::int64_t> m_jacobianCounts;
    mutable Vector m_force;
    // forceJacobians' triplets and assemblies, kept so that a step after the first allocates nothing.
    mutable Triplets m_dFdxTriplets, m_dFdvTriplets;
    mutable SparseAssembler m_dFdxAssembly, m_dFdvAssembly;
};

} // namespace fieldlab
