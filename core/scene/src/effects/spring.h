#pragma once
// "spring": a damped Hooke spring between particles a and b (particles.h, SpringDef).

#include "effect_traits.h"

#include <cmath>
#include <stdexcept>

namespace fieldlab {

template <>
struct EffectTraits<SpringDef> {
    static constexpr const char *name = "spring";

    static SpringDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int particleCount, int)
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

    static void write(const SpringDef &s, codec::OJson &j, int)
    {
        j["a"] = s.a;
        j["b"] = s.b;
        j["k"] = s.k;
        j["rest"] = s.rest;
        j["damping"] = s.damping;
    }

    static SpringDef build(const SpringDef &s, int effect, int particleCount, int)
    {
        if (s.a < 0 || s.b < 0 || s.a >= particleCount || s.b >= particleCount || s.a == s.b)
            throw std::invalid_argument("effects[" + std::to_string(effect) +
                                        "]: a spring joins two different existing particles");
        return s;
    }

    static void addForce(const SpringDef &s, const ParticleState &state, Eigen::Ref<Vector> F)
    {
        effects::byDimension(state.dim, [&]<int D>() { addForceIn<D>(s, state, F); });
    }

    /// d² entries per end pair, four pairs, in each Jacobian.
    static std::array<std::size_t, 2> jacobianEntries(const SpringDef &, int, int dimension)
    {
        const auto blocks = 4 * std::size_t(dimension * dimension);
        return {blocks, blocks};
    }

    static void addJacobian(const SpringDef &s, const ParticleState &state, Triplets &dFdx, Triplets &dFdv)
    {
        effects::byDimension(state.dim, [&]<int D>() { addJacobianIn<D>(s, state, dFdx, dFdv); });
    }

    /// ½ k (|x_a − x_b| − rest)², J.
    static double energy(const SpringDef &s, const ParticleState &state)
    {
        const int d = state.dim;
        const double stretch = (state.x.segment(d * s.a, d) - state.x.segment(d * s.b, d)).norm() - s.rest;
        return 0.5 * s.k * stretch * stretch;
    }

    static void shape(const SpringDef &s, EffectShape &shape) { shape.links.push_back({s.a, s.b}); }

private:
    template <int D>
    static void addForceIn(const SpringDef &s, const ParticleState &state, Eigen::Ref<Vector> F)
    {
        using V = Eigen::Matrix<double, D, 1>;
        const V d = state.x.segment<D>(D * s.a) - state.x.segment<D>(D * s.b);
        const double length = d.norm();
        if (!(length > 0))
            return; // coincident ends: no direction, no force
        const V u = d / length;
        const V dv = state.v.segment<D>(D * s.a) - state.v.segment<D>(D * s.b);
        const V f = -(s.k * (length - s.rest) + s.damping * dv.dot(u)) * u;
        F.segment<D>(D * s.a) += f;
        F.segment<D>(D * s.b) -= f;
    }

    template <int D>
    static void addJacobianIn(const SpringDef &s, const ParticleState &state, Triplets &dFdx, Triplets &dFdv)
    {
        using V = Eigen::Matrix<double, D, 1>;
        using M = Eigen::Matrix<double, D, D>;
        const V d = state.x.segment<D>(D * s.a) - state.x.segment<D>(D * s.b);
        const double length = d.norm();
        if (!(length > 0))
            return;
        const V u = d / length;
        const V dv = state.v.segment<D>(D * s.a) - state.v.segment<D>(D * s.b);
        const M uu = u * u.transpose();
        const M P = M::Identity() - uu;
        // ∂F_a/∂x_a = −k[uuᵀ + (1 − rest/L)(I − uuᵀ)] − c (Δv·u)/L (I − uuᵀ), a D×D block. The damping
        // term's non-symmetric part u Δvᵀ(I − uuᵀ)/L is dropped, as Baraff & Witkin do, to keep the
        // reduced matrix symmetric; Newton then converges linearly instead of quadratically.
        const M Kx = -s.k * (uu + (1 - s.rest / length) * P) - s.damping * dv.dot(u) / length * P;
        const M Kv = -s.damping * uu;
        const int ends[2] = {s.a, s.b};
        for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q) {
                const double sign = p == q ? 1.0 : -1.0;
                for (int r = 0; r < D; ++r)
                    for (int c = 0; c < D; ++c) {
                        dFdx.emplace_back(D * ends[p] + r, D * ends[q] + c, sign * Kx(r, c));
                        if (s.damping != 0)
                            dFdv.emplace_back(D * ends[p] + r, D * ends[q] + c, sign * Kv(r, c));
                    }
            }
    }
};

} // namespace fieldlab
