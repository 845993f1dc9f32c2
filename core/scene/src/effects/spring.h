#pragma once
// "spring": a damped Hooke spring between particles a and b (particles.h, SpringDef).

#include "effect_traits.h"

#include <cmath>
#include <stdexcept>

namespace fieldlab {

template <>
struct EffectTraits<SpringDef> {
    static constexpr const char *name = "spring";

    static SpringDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int particleCount)
    {
        r.allowKeys(v, path, {"type", "a", "b", "k", "rest", "damping"});
        SpringDef s;
        auto particle = [&](const char *key) {
            const double i = r.number(r.require(v, key, path), codec::join(path, key));
            if (i != std::floor(i) || i < 0 || i >= particleCount)
                throw SceneError(codec::join(path, key),
                                 "must be a particle index from 0 to " + std::to_string(particleCount - 1));
            return int(i);
        };
        s.a = particle("a");
        s.b = particle("b");
        if (s.a == s.b)
            throw SceneError(codec::join(path, "b"), "a spring joins two different particles");
        if (const codec::Json *k = r.find(v, "k"))
            s.k = r.positive(*k, codec::join(path, "k"));
        s.rest = effects::nonNegative(r, v, "rest", path, s.rest);
        s.damping = effects::nonNegative(r, v, "damping", path, s.damping);
        return s;
    }

    static void write(const SpringDef &s, codec::OJson &j)
    {
        j["a"] = s.a;
        j["b"] = s.b;
        j["k"] = s.k;
        j["rest"] = s.rest;
        j["damping"] = s.damping;
    }

    static SpringDef build(const SpringDef &s, int effect, int particleCount)
    {
        if (s.a < 0 || s.b < 0 || s.a >= particleCount || s.b >= particleCount || s.a == s.b)
            throw std::invalid_argument("effects[" + std::to_string(effect) +
                                        "]: a spring joins two different existing particles");
        return s;
    }

    static void addForce(const SpringDef &s, const ParticleState &state, Eigen::Ref<Vector> F)
    {
        const Eigen::Vector2d d = state.x.segment<2>(2 * s.a) - state.x.segment<2>(2 * s.b);
        const double length = d.norm();
        if (!(length > 0))
            return; // coincident ends: no direction, no force
        const Eigen::Vector2d u = d / length;
        const Eigen::Vector2d dv = state.v.segment<2>(2 * s.a) - state.v.segment<2>(2 * s.b);
        const Eigen::Vector2d f = -(s.k * (length - s.rest) + s.damping * dv.dot(u)) * u;
        F.segment<2>(2 * s.a) += f;
        F.segment<2>(2 * s.b) -= f;
    }

    static std::array<std::size_t, 2> jacobianEntries(const SpringDef &, int) { return {16, 16}; }

    static void addJacobian(const SpringDef &s, const ParticleState &state, Triplets &dFdx, Triplets &dFdv)
    {
        const Eigen::Vector2d d = state.x.segment<2>(2 * s.a) - state.x.segment<2>(2 * s.b);
        const double length = d.norm();
        if (!(length > 0))
            return;
        const Eigen::Vector2d u = d / length;
        const Eigen::Vector2d dv = state.v.segment<2>(2 * s.a) - state.v.segment<2>(2 * s.b);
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
                        dFdx.emplace_back(2 * ends[p] + r, 2 * ends[q] + c, sign * Kx(r, c));
                        if (s.damping != 0)
                            dFdv.emplace_back(2 * ends[p] + r, 2 * ends[q] + c, sign * Kv(r, c));
                    }
            }
    }

    /// ½ k (|x_a − x_b| − rest)², J.
    static double energy(const SpringDef &s, const ParticleState &state)
    {
        const double stretch = (state.x.segment<2>(2 * s.a) - state.x.segment<2>(2 * s.b)).norm() - s.rest;
        return 0.5 * s.k * stretch * stretch;
    }

    static void shape(const SpringDef &s, EffectShape &shape) { shape.links.push_back({s.a, s.b}); }
};

} // namespace fieldlab
