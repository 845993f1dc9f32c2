#pragma once
// Helpers of the particle suites beyond run_support.h's: particle and effect definitions, the
// dense view of a particle system, what building one says.

#include "fieldlab/integrator.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/solver_def.h"

#include "run_support.h"

#include <QString>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab::testing {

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

/// A particle of a 3-D scene at (x, y, z) with velocity v.
inline ParticleDef particle3(const SpaceVector &x, const SpaceVector &v = {0, 0, 0}, double mass = 1, bool fixed = false)
{
    ParticleDef p;
    p.x = x;
    p.v = v;
    p.mass = mass;
    p.fixed = fixed;
    return p;
}

inline ParticleDef particle(double x, double y, double vx = 0, double vy = 0, double mass = 1, bool fixed = false)
{
    return particle3({x, y, 0}, {vx, vy, 0}, mass, fixed);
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

/// The springs of a side × side grid as cloth()'s (structural k = 50 damped 0.01, shear k = 10), spacing s.
inline void addClothSprings(ParticlesDef &def, int side, double s)
{
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c) {
            const int i = r * side + c;
            if (c + 1 < side)
                def.effects.push_back(spring(i, i + 1, 50, s, 0.01));
            if (r + 1 < side)
                def.effects.push_back(spring(i, i + side, 50, s, 0.01));
            if (r + 1 < side && c + 1 < side)
                def.effects.push_back(spring(i, i + side + 1, 10, s * std::sqrt(2.0)));
            if (r + 1 < side && c > 0)
                def.effects.push_back(spring(i, i + side - 1, 10, s * std::sqrt(2.0)));
        }
}

/// side × side cloth like the gallery's (structural k = 50 damped 0.01, shear k = 10), spacing s,
/// the top corners pinned, gravity and drag.
inline ParticlesDef cloth(int side, double s = 0.2)
{
    ParticlesDef def;
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c)
            def.particles.push_back(particle(c * s, -0.999 * s * r, 0, 0, 0.01, r == 0 && (c == 0 || c == side - 1)));
    def.effects.push_back(gravity(0, -9.81));
    def.effects.push_back(DragDef{0.02});
    addClothSprings(def, side, s);
    return def;
}

/// cloth()'s sheet in 3-D, the classic Baraff–Witkin picture: side × side particles lying flat in
/// the x–z plane (y = 0, rows along +z), the two corners of row 0 pinned, falling in −y under
/// gravity (0, −9.81, 0) and drag; the same springs, masses and pins as cloth().
inline ParticlesDef cloth3d(int side, double s = 0.2)
{
    ParticlesDef def;
    def.dimension = 3;
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c)
            def.particles.push_back(particle3({c * s, 0, 0.999 * s * r}, {0, 0, 0}, 0.01, r == 0 && (c == 0 || c == side - 1)));
    def.effects.push_back(GravityDef{{0, -9.81, 0}});
    def.effects.push_back(DragDef{0.02});
    addClothSprings(def, side, s);
    return def;
}

/// parseScene's verdict on a scene file's text: "ok", or the SceneError's message, or what else was thrown.
inline std::string sceneVerdict(const std::string &text, const SceneLimits &limits = {})
{
    try {
        parseScene(text, limits);
        return "ok";
    } catch (const SceneError &e) {
        return e.what();
    } catch (const std::exception &e) {
        return std::string("not a SceneError: ") + e.what();
    }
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

} // namespace fieldlab::testing
