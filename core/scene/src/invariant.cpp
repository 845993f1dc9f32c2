#include "fieldlab/invariant.h"
#include "fieldlab/expression_system.h"

#include <stdexcept>
#include <unordered_map>

namespace fieldlab {

const InvariantInfo *presetInvariant(const std::string &preset)
{
    // In each preset's own variable and parameter names (presets.cpp).
    static const std::unordered_map<std::string, InvariantInfo> table = {
        {"rotation", {"radius²", "x^2 + y^2"}},
        {"harmonic", {"energy", "v^2/2 + omega^2*x^2/2"}},
        {"pendulum", {"energy", "omega^2/2 - g/L*cos(theta)"}},
        // C = 2Ω − |v|², Ω = (x² + y²)/2 + μ'/r1 + μ/r2: the rotating frame's energy integral.
        {"arenstorf", {"Jacobi constant", "x^2 + y^2 + 2*(1-mu)/sqrt((x+mu)^2 + y^2) + "
                                          "2*mu/sqrt((x-1+mu)^2 + y^2) - vx^2 - vy^2"}},
        {"lotka-volterra", {"first integral", "delta*x - gamma*ln(x) + beta*y - alpha*ln(y)"}},
        {"center", {"x² + 2y²", "x^2 + 2*y^2"}},
    };
    const auto it = table.find(preset);
    return it == table.end() ? nullptr : &it->second;
}

namespace {

/// The names an invariant of field may use: its variables and its parameters' values.
ExpressionDef namesOf(const FieldDef &field)
{
    ExpressionDef def;
    if (const auto *preset = std::get_if<PresetFieldDef>(&field)) {
        const PresetInfo *info = findPreset(preset->name);
        if (info == nullptr)
            throw std::invalid_argument("unknown preset '" + preset->name + "'");
        def.variables = info->variables;
        for (const ParameterInfo &p : info->parameters)
            def.parameters[p.name] = p.value;
        for (const auto &[name, value] : preset->parameters)
            def.parameters[name] = value;
    } else if (const auto *typed = std::get_if<ExpressionDef>(&field)) {
        def.variables = typed->variables;
        def.parameters = typed->parameters;
    } else {
        throw std::invalid_argument("an invariant needs a preset or a typed field (named variables)");
    }
    return def;
}

} // namespace

Invariant::Invariant(const FieldDef &field, InvariantInfo info) : m_info(std::move(info))
{
    ExpressionDef def = namesOf(field);
    def.rhs.assign(def.variables.size(), "0");
    def.rhs[0] = m_info.expression;
    m_system = std::make_unique<ExpressionSystem>(def);
    m_out.resize(int(def.variables.size()));
}

Invariant::Invariant(const Invariant &other)
    : m_info(other.m_info), m_system(other.m_system->clone()), m_out(other.m_out)
{
}

Invariant::~Invariant() = default;

double Invariant::value(double t, const Vector &x) const
{
    m_system->evaluate(t, x, m_out);
    return m_out[0];
}

std::unique_ptr<Invariant> sceneInvariant(const Scene &scene)
{
    if (!scene.invariant.empty())
        return std::make_unique<Invariant>(scene.field, InvariantInfo{"invariant", scene.invariant});
    if (const auto *preset = std::get_if<PresetFieldDef>(&scene.field))
        if (const InvariantInfo *info = presetInvariant(preset->name))
            return std::make_unique<Invariant>(scene.field, *info);
    return nullptr;
}

} // namespace fieldlab
