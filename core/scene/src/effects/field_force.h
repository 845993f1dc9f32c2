#pragma once
// "field-force": a 2-D vector field used as a force, F = scale · f(x, t) (particles.h, FieldForceDef).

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

    static FieldForceDef read(const codec::Reader &r, const codec::Json &v, const std::string &path, int)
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
        if (fieldDimension(field) != 2)
            throw SceneError(codec::join(path, "field"), "must be a 2-D field");
        if (const codec::Json *scale = r.find(v, "scale"))
            f.scale = r.number(*scale, codec::join(path, "scale"));
        return f;
    }

    static void write(const FieldForceDef &f, codec::OJson &j)
    {
        j["field"] = codec::writePlaneField(f.field);
        j["scale"] = f.scale;
    }

    /// The built field and its buffers (one evaluation at a time: counters and buffers are per
    /// ParticleSystem, which each thread clones).
    struct Model {
        std::unique_ptr<System> field;
        double scale = 1;
        mutable Vector point{Vector::Zero(2)}, value{Vector::Zero(2)};
        mutable Matrix J{Matrix::Zero(2, 2)};
    };

    static Model build(const FieldForceDef &f, int effect, int)
    {
        Model m;
        m.field = buildPlaneField(f.field);
        if (m.field->dimension() != 2)
            throw std::invalid_argument("effects[" + std::to_string(effect) + "].field: must be a 2-D field");
        m.scale = f.scale;
        return m;
    }

    static void addForce(const Model &ff, const ParticleState &s, Eigen::Ref<Vector> F)
    {
        for (int i = 0; i < s.count; ++i) {
            ff.point << s.x[2 * i], s.x[2 * i + 1];
            ff.field->evaluate(s.t, ff.point, ff.value);
            F.segment<2>(2 * i) += ff.scale * ff.value;
        }
    }

    static std::array<std::size_t, 2> jacobianEntries(const Model &, int particleCount)
    {
        return {4 * std::size_t(particleCount), 0};
    }

    static void addJacobian(const Model &ff, const ParticleState &s, Triplets &dFdx, Triplets &)
    {
        for (int i = 0; i < s.count; ++i) {
            ff.point << s.x[2 * i], s.x[2 * i + 1];
            if (ff.field->hasJacobian()) {
                ff.field->jacobian(s.t, ff.point, ff.J);
            } else {
                // Central differences of the plane field (its evaluations count as field-force ones).
                for (int c = 0; c < 2; ++c) {
                    const double h = 1e-6 * std::max(1.0, std::abs(ff.point[c]));
                    Vector plus = ff.point, minus = ff.point, fp(2), fm(2);
                    plus[c] += h;
                    minus[c] -= h;
                    ff.field->evaluate(s.t, plus, fp);
                    ff.field->evaluate(s.t, minus, fm);
                    ff.J.col(c) = (fp - fm) / (2 * h);
                }
            }
            for (int r = 0; r < 2; ++r)
                for (int c = 0; c < 2; ++c)
                    dFdx.emplace_back(2 * i + r, 2 * i + c, ff.scale * ff.J(r, c));
        }
    }
};

} // namespace fieldlab
