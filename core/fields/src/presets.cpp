#include "fieldlab/presets.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/step_kernel.h"
#include "fieldlab/symbolic_jacobian.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace fieldlab {

namespace {

using ExactFn = std::function<void(double t0, const Vector &x0, double t, Vector &out)>;

/// What every compiled preset knows beyond f: whether it keeps the non-negative orthant and whether
/// it is autonomous, shown from its formula when it is made (one fact, in the formula).
class PresetSystem : public System {
public:
    bool keepsNonNegative() const override { return m_keepsNonNegative; }
    void setKeepsNonNegative(bool keeps) { m_keepsNonNegative = keeps; }
    std::optional<SecondOrderStructure> secondOrderStructure() const override { return m_secondOrder; }
    void setSecondOrder(std::optional<SecondOrderStructure> structure) { m_secondOrder = structure; }
    bool isAutonomous() const override { return m_autonomous; }
    void setAutonomous(bool autonomous) { m_autonomous = autonomous; }

private:
    bool m_keepsNonNegative = false;
    bool m_autonomous = false;
    std::optional<SecondOrderStructure> m_secondOrder;
};

/// The compiled steps of a field of N components (N = 0: of any size, none).
template <int N, class F>
struct FieldSteps : CompiledSteps<N, F> {
    explicit FieldSteps(const F &f) : CompiledSteps<N, F>(f) {}
    const StepKernel *kernel() const { return this; }
};
template <class F>
struct FieldSteps<0, F> {
    explicit FieldSteps(const F &) {}
    const StepKernel *kernel() const { return nullptr; }
};

/// A compiled field: f and J are lambdas inlined into the virtual calls, so a preset costs one
/// indirect call per evaluation and nothing else; for N > 0 components f is a generic lambda
/// also instantiated into the explicit methods' steps (System::stepKernel), one call a step.
template <int N, class F, class J>
class CompiledSystem final : public PresetSystem, private FieldSteps<N, F> {
public:
    CompiledSystem(std::vector<std::string> variables, F f, J jacobian, ExactFn exact)
        : FieldSteps<N, F>(f), m_variables(std::move(variables)), m_f(f), m_jacobian(jacobian), m_exact(std::move(exact))
    {
    }

    int dimension() const override { return int(m_variables.size()); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_f(t, x, dxdt); }
    bool hasJacobian() const override { return true; }
    void jacobian(double t, const Vector &x, Matrix &J_) const override { m_jacobian(t, x, J_); }
    bool hasExactSolution() const override { return bool(m_exact); }
    void exactSolution(double t0, const Vector &x0, double t, Vector &out) const override
    {
        m_exact(t0, x0, t, out);
    }
    std::vector<std::string> variableNames() const override { return m_variables; }
    const StepKernel *stepKernel() const override { return FieldSteps<N, F>::kernel(); }
    std::unique_ptr<System> clone() const override { return std::make_unique<CompiledSystem>(*this); }

private:
    std::vector<std::string> m_variables;
    F m_f;
    J m_jacobian;
    ExactFn m_exact;
};

/// A compiled field of N state components (0: any number, f on Vector only).
template <int N, class F, class J>
std::unique_ptr<System> compiled(std::vector<std::string> variables, F f, J jacobian, ExactFn exact = {})
{
    if (N > 0 && variables.size() != std::size_t(N))
        throw std::logic_error("compiled: the field's variables are not its N components");
    return std::make_unique<CompiledSystem<N, F, J>>(std::move(variables), f, jacobian, std::move(exact));
}

/// The exact flow of dX/dt = A X: X(t) = exp(A (t − t0)) X0.
ExactFn linearFlow(const Matrix &A)
{
    return [A](double t0, const Vector &x0, double t, Vector &out) { out = (A * (t - t0)).exp() * x0; };
}

/// dX/dt = A X: f, J = A and the exact flow X(t) = exp(A (t − t0)) X0.
std::unique_ptr<System> linear(std::vector<std::string> variables, const Matrix &A)
{
    if (A.rows() == 2) {
        // The plane case, written out: a dynamic 2×2 product costs three times as much.
        const double a = A(0, 0), b = A(0, 1), c = A(1, 0), d = A(1, 1);
        return compiled<2>(
            std::move(variables),
            [=](double, const auto &x, auto &dx) {
                const double x0 = x[0], x1 = x[1];
                dx[0] = a * x0 + b * x1;
                dx[1] = c * x0 + d * x1;
            },
            [A](double, const Vector &, Matrix &J) { J = A; }, linearFlow(A));
    }
    return compiled<0>(
        std::move(variables), [A](double, const Vector &x, Vector &d) { d.noalias() = A * x; },
        [A](double, const Vector &, Matrix &J) { J = A; }, linearFlow(A));
}

Matrix matrix2(double a, double b, double c, double d)
{
    Matrix m(2, 2);
    m << a, b, c, d;
    return m;
}

struct PresetEntry {
    PresetInfo info;
    std::function<std::unique_ptr<System>(const ParameterValues &)> make;
};

const std::vector<PresetEntry> &entries()
{
    static const std::vector<PresetEntry> list = [] {
        std::vector<PresetEntry> e;
        auto add = [&e](PresetInfo info, std::function<std::unique_ptr<System>(const ParameterValues &)> make) {
            e.push_back({std::move(info), std::move(make)});
        };

        add({"rotation", "rigid rotation (−ωy, ωx): circles; Euler spirals out, implicit Euler in",
             {"x", "y"}, {{"omega", 1.0, "angular speed, rad per unit time"}}, {1, 0}, 6.283185307179586, true,
             {"-omega*y", "omega*x"}},
            [](const ParameterValues &p) {
                // Written out rather than linear()'s a x + b y: two products a step fewer on the
                // steps' critical path, the same numbers (0·x + b·y is b·y).
                const double w = p.at("omega");
                const Matrix A = matrix2(0, -w, w, 0);
                return compiled<2>(
                    {"x", "y"},
                    [w](double, const auto &x, auto &d) {
                        const double x0 = x[0], x1 = x[1];
                        d[0] = -w * x1;
                        d[1] = w * x0;
                    },
                    [A](double, const Vector &, Matrix &J) { J = A; }, linearFlow(A));
            });

        add({"decay", "exponential decay −kx: Euler oscillates past h = 1/k and diverges past 2/k",
             {"x"}, {{"k", 1.0, "decay rate, 1 per unit time"}}, {1}, 5, true,
             {"-k*x"}},
            [](const ParameterValues &p) {
                Matrix A(1, 1);
                A(0, 0) = -p.at("k");
                return linear({"x"}, A);
            });

        add({"stiff-drift", "(1, −ky): nothing happens in y, yet explicit steps must stay below 2/k",
             {"x", "y"}, {{"k", 1000.0, "stiffness of y, 1 per unit time"}}, {0, 1e-5}, 1, true,
             {"1", "-k*y"}},
            [](const ParameterValues &p) {
                const double k = p.at("k");
                return compiled<2>(
                    {"x", "y"},
                    [k](double, const auto &x, auto &d) {
                        d[0] = 1.0;
                        d[1] = -k * x[1];
                    },
                    [k](double, const Vector &, Matrix &J) { J << 0, 0, 0, -k; },
                    [k](double t0, const Vector &x0, double t, Vector &out) {
                        out.resize(2);
                        out << x0[0] + (t - t0), x0[1] * std::exp(-k * (t - t0));
                    });
            });

        add({"harmonic", "harmonic oscillator (v, −ω²x): energy drift per method",
             {"x", "v"}, {{"omega", 1.0, "angular frequency, rad per unit time"}}, {1, 0}, 20, true,
             {"v", "-omega^2*x"}},
            [](const ParameterValues &p) {
                const double w = p.at("omega");
                return linear({"x", "v"}, matrix2(0, 1, -w * w, 0));
            });

        add({"damped-spring", "mass on a damped spring (v, −(kx + cv)/m): regimes by c² − 4km",
             {"x", "v"},
             {{"k", 1.0, "stiffness, N/m"}, {"c", 0.5, "damping, N·s/m"}, {"m", 1.0, "mass, kg"}},
             {1, 0}, 20, true,
             {"v", "-(k*x + c*v)/m"}},
            [](const ParameterValues &p) {
                const double k = p.at("k"), c = p.at("c"), m = p.at("m");
                return linear({"x", "v"}, matrix2(0, 1, -k / m, -c / m));
            });

        add({"pendulum", "pendulum (ω, −(g/L) sin θ): centres at θ = 2πk, saddles at θ = π + 2πk",
             {"theta", "omega"}, {{"g", 9.81, "gravity, m/s²"}, {"L", 1.0, "length, m"}}, {1, 0}, 10, false,
             {"omega", "-(g/L)*sin(theta)"}},
            [](const ParameterValues &p) {
                const double w2 = p.at("g") / p.at("L");
                return compiled<2>(
                    {"theta", "omega"},
                    [w2](double, const auto &x, auto &d) {
                        d[0] = x[1];
                        d[1] = -w2 * std::sin(x[0]);
                    },
                    [w2](double, const Vector &x, Matrix &J) { J << 0, 1, -w2 * std::cos(x[0]), 0; });
            });

        add({"van-der-pol", "Van der Pol (y, μ(1 − x²)y − x): a limit cycle, stiff as μ grows",
             {"x", "y"}, {{"mu", 1.0, "nonlinear damping"}}, {2, 0}, 20, false,
             {"y", "mu*(1 - x^2)*y - x"}},
            [](const ParameterValues &p) {
                const double mu = p.at("mu");
                return compiled<2>(
                    {"x", "y"},
                    [mu](double, const auto &x, auto &d) {
                        d[0] = x[1];
                        d[1] = mu * (1 - x[0] * x[0]) * x[1] - x[0];
                    },
                    [mu](double, const Vector &x, Matrix &J) {
                        J << 0, 1, -2 * mu * x[0] * x[1] - 1, mu * (1 - x[0] * x[0]);
                    });
            });

        add({"vdpol-testset", "Van der Pol of the Hairer–Wanner test set: y2' = ((1 − y1²)y2 − y1)/ε",
             {"y1", "y2"}, {{"eps", 1e-6, "stiffness parameter ε"}}, {2, 0}, 2, false,
             {"y2", "((1 - y1^2)*y2 - y1)/eps"}},
            [](const ParameterValues &p) {
                const double eps = p.at("eps");
                return compiled<2>(
                    {"y1", "y2"},
                    [eps](double, const auto &x, auto &d) {
                        d[0] = x[1];
                        d[1] = ((1 - x[0] * x[0]) * x[1] - x[0]) / eps;
                    },
                    [eps](double, const Vector &x, Matrix &J) {
                        J << 0, 1, (-2 * x[0] * x[1] - 1) / eps, (1 - x[0] * x[0]) / eps;
                    });
            });

        add({"lotka-volterra", "predator and prey (αx − βxy, δxy − γy): closed orbits around (γ/δ, α/β)",
             {"x", "y"},
             {{"alpha", 2.0 / 3.0, "prey growth"}, {"beta", 4.0 / 3.0, "predation"},
              {"delta", 1.0, "predator growth per prey"}, {"gamma", 1.0, "predator death"}},
             {1, 1}, 20, false,
             {"alpha*x - beta*x*y", "delta*x*y - gamma*y"}},
            [](const ParameterValues &p) {
                const double a = p.at("alpha"), b = p.at("beta"), dl = p.at("delta"), g = p.at("gamma");
                return compiled<2>(
                    {"x", "y"},
                    [=](double, const auto &x, auto &d) {
                        d[0] = a * x[0] - b * x[0] * x[1];
                        d[1] = dl * x[0] * x[1] - g * x[1];
                    },
                    [=](double, const Vector &x, Matrix &J) {
                        J << a - b * x[1], -b * x[0], dl * x[1], dl * x[0] - g;
                    });
            });

        add({"fitzhugh-nagumo", "FitzHugh–Nagumo neuron (v − v³/3 − w + I, (v + a − bw)/τ)",
             {"v", "w"},
             {{"a", 0.7, "recovery offset"}, {"b", 0.8, "recovery feedback"},
              {"tau", 12.5, "recovery time scale"}, {"I", 0.5, "input current"}},
             {-1, 1}, 100, false,
             {"v - v^3/3 - w + I", "(v + a - b*w)/tau"}},
            [](const ParameterValues &p) {
                const double a = p.at("a"), b = p.at("b"), tau = p.at("tau"), I = p.at("I");
                return compiled<2>(
                    {"v", "w"},
                    [=](double, const auto &x, auto &d) {
                        d[0] = x[0] - x[0] * x[0] * x[0] / 3 - x[1] + I;
                        d[1] = (x[0] + a - b * x[1]) / tau;
                    },
                    [=](double, const Vector &x, Matrix &J) {
                        J << 1 - x[0] * x[0], -1, 1 / tau, -b / tau;
                    });
            });

        add({"arenstorf", "Arenstorf orbit of the restricted three-body problem: periodic, needs adaptive steps",
             {"x", "y", "vx", "vy"}, {{"mu", 0.012277471, "mass ratio of the Moon"}},
             {0.994, 0, 0, -2.00158510637908252240537862224}, 17.0652165601579625588917206249, false,
             {"vx",
              "vy",
              "x + 2*vy - (1 - mu)*(x + mu)/((x + mu)^2 + y^2)^1.5 - mu*(x - (1 - mu))/((x - (1 - mu))^2 + y^2)^1.5",
              "y - 2*vx - (1 - mu)*y/((x + mu)^2 + y^2)^1.5 - mu*y/((x - (1 - mu))^2 + y^2)^1.5"}},
            [](const ParameterValues &p) {
                const double mu = p.at("mu"), mup = 1 - mu;
                return compiled<4>(
                    {"x", "y", "vx", "vy"},
                    [=](double, const auto &s, auto &d) {
                        const double x = s[0], y = s[1], vx = s[2], vy = s[3];
                        const double r1 = std::hypot(x + mu, y), r2 = std::hypot(x - mup, y);
                        const double d1 = r1 * r1 * r1, d2 = r2 * r2 * r2;
                        d[0] = vx;
                        d[1] = vy;
                        d[2] = x + 2 * vy - mup * (x + mu) / d1 - mu * (x - mup) / d2;
                        d[3] = y - 2 * vx - mup * y / d1 - mu * y / d2;
                    },
                    [=](double, const Vector &s, Matrix &J) {
                        const double x = s[0], y = s[1];
                        const double a = x + mu, b = x - mup;
                        const double r1s = a * a + y * y, r2s = b * b + y * y;
                        const double r1_3 = std::pow(r1s, 1.5), r2_3 = std::pow(r2s, 1.5);
                        const double r1_5 = r1_3 * r1s, r2_5 = r2_3 * r2s;
                        // ∂/∂x and ∂/∂y of −μ' a / r1³ − μ b / r2³ and of −μ' y / r1³ − μ y / r2³.
                        const double axx = 1 - mup * (1 / r1_3 - 3 * a * a / r1_5) - mu * (1 / r2_3 - 3 * b * b / r2_5);
                        const double axy = mup * 3 * a * y / r1_5 + mu * 3 * b * y / r2_5;
                        const double ayy = 1 - mup * (1 / r1_3 - 3 * y * y / r1_5) - mu * (1 / r2_3 - 3 * y * y / r2_5);
                        J << 0, 0, 1, 0,
                             0, 0, 0, 1,
                             axx, axy, 0, 2,
                             axy, ayy, -2, 0;
                    });
            });

        add({"robertson", "Robertson's chemical kinetics: the classic stiff benchmark (log axes)",
             {"y1", "y2", "y3"}, {{"k1", 0.04, "rate of A → B"}, {"k2", 3e7, "rate of 2B → B + C"},
                                  {"k3", 1e4, "rate of B + C → A + C"}},
             {1, 0, 0}, 40, false,
             {"-k1*y1 + k3*y2*y3", "k1*y1 - k3*y2*y3 - k2*y2^2", "k2*y2^2"}},
            [](const ParameterValues &p) {
                const double k1 = p.at("k1"), k2 = p.at("k2"), k3 = p.at("k3");
                return compiled<3>(
                    {"y1", "y2", "y3"},
                    [=](double, const auto &y, auto &d) {
                        const double a = -k1 * y[0] + k3 * y[1] * y[2];
                        const double c = k2 * y[1] * y[1];
                        d[0] = a;
                        d[1] = -a - c;
                        d[2] = c;
                    },
                    [=](double, const Vector &y, Matrix &J) {
                        J << -k1, k3 * y[2], k3 * y[1],
                             k1, -k3 * y[2] - 2 * k2 * y[1], -k3 * y[1],
                             0, 2 * k2 * y[1], 0;
                    });
            });

        add({"brusselator", "Brusselator (a + x²y − (b + 1)x, bx − x²y): a limit cycle for b > 1 + a²",
             {"x", "y"}, {{"a", 1.0, "feed rate"}, {"b", 3.0, "conversion rate"}}, {1.5, 3}, 20, false,
             {"a + x^2*y - (b + 1)*x", "b*x - x^2*y"}},
            [](const ParameterValues &p) {
                const double a = p.at("a"), b = p.at("b");
                return compiled<2>(
                    {"x", "y"},
                    [=](double, const auto &x, auto &d) {
                        d[0] = a + x[0] * x[0] * x[1] - (b + 1) * x[0];
                        d[1] = b * x[0] - x[0] * x[0] * x[1];
                    },
                    [=](double, const Vector &x, Matrix &J) {
                        J << 2 * x[0] * x[1] - (b + 1), x[0] * x[0], b - 2 * x[0] * x[1], -x[0] * x[0];
                    });
            });

        add({"saddle", "saddle (λx, −μy): one stable and one unstable direction",
             {"x", "y"}, {{"lambda", 1.0, "unstable rate"}, {"mu", 1.0, "stable rate"}}, {0.01, 1}, 5, true,
             {"lambda*x", "-mu*y"}},
            [](const ParameterValues &p) {
                return linear({"x", "y"}, matrix2(p.at("lambda"), 0, 0, -p.at("mu")));
            });

        add({"spiral-sink", "stable focus (−ax − ωy, ωx − ay): spirals into the origin",
             {"x", "y"}, {{"a", 0.2, "decay rate"}, {"omega", 1.0, "angular speed"}}, {1, 0}, 20, true,
             {"-a*x - omega*y", "omega*x - a*y"}},
            [](const ParameterValues &p) {
                const double a = p.at("a"), w = p.at("omega");
                return linear({"x", "y"}, matrix2(-a, -w, w, -a));
            });

        add({"center", "centre (−2y, x): ellipses x² + 2y² = const",
             {"x", "y"}, {}, {1, 0}, 10, true,
             {"-2*y", "x"}},
            [](const ParameterValues &) { return linear({"x", "y"}, matrix2(0, -2, 1, 0)); });

        return e;
    }();
    return list;
}

} // namespace

const std::vector<PresetInfo> &presetCatalog()
{
    static const std::vector<PresetInfo> catalog = [] {
        std::vector<PresetInfo> list;
        for (const PresetEntry &entry : entries())
            list.push_back(entry.info);
        return list;
    }();
    return catalog;
}

const PresetInfo *findPreset(const std::string &name)
{
    for (const PresetInfo &info : presetCatalog())
        if (info.name == name)
            return &info;
    return nullptr;
}

ParameterValues presetParameters(const std::string &name, const ParameterValues &values)
{
    const PresetInfo *info = findPreset(name);
    if (info == nullptr)
        throw std::invalid_argument("unknown preset '" + name + "' (see `fieldlab-cli presets`)");
    ParameterValues resolved;
    for (const ParameterInfo &p : info->parameters)
        resolved[p.name] = p.value;
    for (const auto &[key, value] : values) {
        if (resolved.count(key) == 0) {
            std::string known;
            for (const ParameterInfo &p : info->parameters)
                known += (known.empty() ? "" : ", ") + p.name;
            throw std::invalid_argument("parameter '" + key + "' is not a parameter of preset '" + name + "' (" +
                                        (known.empty() ? "it has none" : "it has: " + known) + ")");
        }
        if (!std::isfinite(value))
            throw std::invalid_argument("parameter '" + key + "': must be a finite number");
        resolved[key] = value;
    }
    return resolved;
}

namespace {

/// What a preset's formula says whatever its parameters: read once per catalogue entry, on first use.
struct FormulaFacts {
    std::optional<SecondOrderStructure> secondOrder; ///< harmonic, damped-spring, pendulum, …
    bool autonomous = false;                        ///< no component names t
};

const FormulaFacts &formulaFacts(std::size_t index)
{
    static std::vector<std::once_flag> once(entries().size());
    static std::vector<FormulaFacts> facts(entries().size());
    std::call_once(once[index], [index] {
        const PresetInfo &info = entries()[index].info;
        facts[index].secondOrder = checkSecondOrder(info.formula, info.variables).structure;
        facts[index].autonomous = !formulaUsesTime(info.formula);
    });
    return facts[index];
}

} // namespace

std::unique_ptr<System> makePreset(const std::string &name, const ParameterValues &values)
{
    const ParameterValues resolved = presetParameters(name, values);
    for (std::size_t index = 0; index < entries().size(); ++index) {
        const PresetEntry &entry = entries()[index];
        if (entry.info.name != name)
            continue;
        std::unique_ptr<System> system = entry.make(resolved);
        auto &preset = static_cast<PresetSystem &>(*system);
        // The orthant proof depends on the parameters' values (a negative rate breaks it).
        preset.setKeepsNonNegative(keepsNonNegativeOrthant(entry.info.formula, entry.info.variables, resolved));
        const FormulaFacts &facts = formulaFacts(index);
        preset.setSecondOrder(facts.secondOrder);
        preset.setAutonomous(facts.autonomous);
        return system;
    }
    throw std::logic_error("preset '" + name + "' is catalogued without a builder");
}

} // namespace fieldlab
