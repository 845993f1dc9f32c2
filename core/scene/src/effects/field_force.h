#pragma once
// "field-force": a vector field of the scene's dimension used as a force, F = scale · f(x, t)
// (particles.h, FieldForceDef): in 2-D a plane field, in 3-D a field of three components.

#include "effect_traits.h"

#include "fieldlab/plane_field.h"
#include "fieldlab/system.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace fieldlab {

template <>
struct EffectTraits<FieldForceDef> {
    static constexpr const char *name = "field-force";
    /// ∂F/∂x is the field's Jacobian, not symmetric in general.
    static constexpr bool symmetricJacobian = false;

    static FieldForceDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int,
                              int dimension)
    {
        r.allowKeys(v, path, {"type", "field", "scale"});
        FieldForceDef f;
        const FieldDef field = codec::readField(r, r.require(v, "field", path), codec::join(path, "field"), false);
        std::visit(
            [&f](const auto &def) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(def)>, ParticlesDef>)
                    f.field = def;
            },
            field);
        if (fieldDimension(field) != dimension)
            throw SceneError(codec::join(path, "field"), mustMatch(dimension));
        if (const codec::Json *scale = r.find(v, "scale"))
            f.scale = r.number(*scale, codec::join(path, "scale"));
        return f;
    }

    static void write(const FieldForceDef &f, codec::OJson &j, int)
    {
        j["field"] = codec::writePlaneField(f.field);
        j["scale"] = f.scale;
    }

    /// The built field and its buffers (one evaluation at a time: counters and buffers are per
    /// ParticleSystem, which each thread clones).
    struct Model {
        std::unique_ptr<System> field;
        double scale = 1;
        mutable Vector point, value;
        mutable Matrix J;
    };

    /// "must be a 2-D field", "must be a 3-D field": the scene's dimension.
    static std::string mustMatch(int dimension) { return "must be a " + std::to_string(dimension) + "-D field"; }

    static Model build(const FieldForceDef &f, int effect, int, int dimension)
    {
        Model m;
        m.field = buildPlaneField(f.field);
        if (m.field->dimension() != dimension)
            throw std::invalid_argument("effects[" + std::to_string(effect) + "].field: " + mustMatch(dimension));
        m.scale = f.scale;
        m.point = Vector::Zero(dimension);
        m.value = Vector::Zero(dimension);
        m.J = Matrix::Zero(dimension, dimension);
        return m;
    }

    static void addForce(const Model &ff, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        const int d = s.dim;
        for (int i = 0; i < s.count; ++i) {
            ff.point = s.x.segment(d * i, d);
            ff.field->evaluate(s.t, ff.point, ff.value);
            F.segment(d * i, d) += ff.scale * ff.value;
        }
    }

    static std::array<std::size_t, 2> jacobianEntries(const Model &, int particleCount, int dimension)
    {
        return {std::size_t(dimension * dimension) * std::size_t(particleCount), 0};
    }

    static void addJacobian(const Model &ff, const ParticleState &s, Triplets &dFdx, Triplets &)
    {
        const int d = s.dim;
        for (int i = 0; i < s.count; ++i) {
            ff.point = s.x.segment(d * i, d);
            if (ff.field->hasJacobian()) {
                ff.field->jacobian(s.t, ff.point, ff.J);
            } else {
                // Central differences of the field (its evaluations count as field-force ones).
                for (int c = 0; c < d; ++c) {
                    const double h = 1e-6 * std::max(1.0, std::abs(ff.point[c]));
                    Vector plus = ff.point, minus = ff.point, fp(d), fm(d);
                    plus[c] += h;
                    minus[c] -= h;
                    ff.field->evaluate(s.t, plus, fp);
                    ff.field->evaluate(s.t, minus, fm);
                    ff.J.col(c) = (fp - fm) / (2 * h);
                }
            }
            for (int r = 0; r < d; ++r)
                for (int c = 0; c < d; ++c)
                    dFdx.emplace_back(d * i + r, d * i + c, ff.scale * ff.J(r, c));
        }
    }
};

} // namespace fieldlab
