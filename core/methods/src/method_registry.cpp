#include "fieldlab/method_registry.h"
#include "fieldlab/adams.h"
#include "fieldlab/dormand_prince.h"
#include "fieldlab/embedded_rk.h"
#include "fieldlab/explicit_rk.h"
#include "fieldlab/gauss_legendre.h"
#include "fieldlab/geometric.h"
#include "fieldlab/implicit_one_stage.h"
#include "fieldlab/multistep.h"
#include "fieldlab/radau5.h"
#include "fieldlab/reduced_implicit.h"
#include "fieldlab/rosenbrock.h"
#include "fieldlab/stability_function.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace fieldlab {

namespace {

MethodInfo baseInfo(const char *name, const char *title, int order, int stages)
{
    MethodInfo info;
    info.name = name;
    info.title = title;
    info.order = order;
    info.stages = stages;
    info.evalsPerStep = stages;
    return info;
}

/// An explicit Runge–Kutta method: s stages and s evaluations a step, its real-axis limit from
/// its tableau, the generic stepper, step doubling under the course's controller when adaptive.
MethodEntry explicitRk(const char *name, const char *title, int order, ButcherTableau tableau)
{
    MethodEntry e;
    e.info = baseInfo(name, title, order, tableau.stages());
    e.info.realStabilityLimit = realAxisStabilityLimit(tableau);
    e.tableau = std::move(tableau);
    e.rows = RungeKuttaRows::of(e.tableau);
    e.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
        return std::make_unique<ExplicitRungeKutta>(m.info, m.tableau, m.rows);
    };
    return e;
}

/// An embedded FSAL pair with dense output, under Hairer's DOPRI5 controller (safety 0.9, change
/// in [0.2, maxFactor], PI memory β): its error estimate costs nothing, so it is adaptive by default.
MethodEntry embeddedPair(const char *name, const char *title, int order, int errorOrder, double maxFactor,
                         double beta, EmbeddedTableau tableau)
{
    MethodEntry e;
    e.embedded = std::move(tableau);
    e.tableau = e.embedded.advancing();
    e.info = baseInfo(name, title, order, e.embedded.stages()); // with the FSAL stage
    e.info.evalsPerStep = e.embedded.stages() - 1;
    e.info.errorOrder = errorOrder;
    e.info.fsal = true;
    e.info.denseOutput = true;
    e.info.realStabilityLimit = realAxisStabilityLimit(e.tableau);
    e.pairRows = EmbeddedRows::of(e.embedded);
    e.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
        return std::make_unique<EmbeddedRungeKutta>(m.info, m.embedded, m.pairRows);
    };
    e.controller.safety = 0.9;
    e.controller.minFactor = 0.2;
    e.controller.maxFactor = maxFactor;
    e.controller.beta = beta;
    return e;
}

/// Bogacki–Shampine 3(2): b̂ = (7/24, 1/4, 1/3, 1/8); dense output the cubic Hermite, O(h³).
EmbeddedTableau bogackiShampine32()
{
    return embeddedTableau({{}, {0.5}, {0, 0.75}, {2.0 / 9, 1.0 / 3, 4.0 / 9}}, {0, 0.5, 0.75, 1},
                           {-5.0 / 72, 1.0 / 12, 1.0 / 9, -0.125});
}

/// Dormand–Prince 5(4) as in Hairer's DOPRI5: e = b − b̂ his E1…E7, and his order-4 continuous
/// extension D1…D7.
EmbeddedTableau dormandPrince54()
{
    using P = DormandPrince54;
    EmbeddedTableau t = embeddedTableau(P::a, P::c, P::stages, P::e, std::array<P::Row, 1>{P::d}, &StepKernel::dopri5Step);
    t.compiledSteps = &StepKernel::dopri5Steps; // the whole adaptive step in the kernel
    return t;
}

/// Dormand–Prince 8(5,3) as in Hairer's DOP853 (dormand_prince.h): 12 evaluations a step, the
/// 5th- and 3rd-order estimates combined, the order-7 dense output with its 3 extra stages.
EmbeddedTableau dormandPrince853()
{
    using P = DormandPrince853;
    EmbeddedTableau t = embeddedTableau(P::a, P::c, P::pairStages, P::e5, P::d, &StepKernel::dop853Step);
    t.e3 = Eigen::Map<const Vector>(P::e3.data(), P::stages); // b − b̂₃, b̂₃ on stages 1, 9 and 12
    t.compiledSteps = &StepKernel::dop853Steps;
    return t;
}

/// DOP853's controller (dop853.f's defaults): safety 0.9, h_new/h in [0.333, 6], α = 1/8 − 0.2β
/// with his β = 0 (positive β, at most 0.04, would stabilise the step sequence further).
MethodEntry dop853()
{
    MethodEntry e = embeddedPair("dop853", "Dormand–Prince 8(5,3)", 8, 5, 6.0, 0.0, dormandPrince853());
    e.controller.minFactor = 0.333;
    e.controller.exponent = 1.0 / 8;
    e.controller.betaWeight = 0.2;
    return e;
}

/// A one-stage implicit method X1 = X0 + h[(1 − b) f(X0, t0) + b f(X0 + c(X1 − X0), t0 + ch)],
/// stated by its tableau in two stages: A = [[0, 0], [c(1 − b), cb]], weights (1 − b, b). Newton
/// solves it (f0 and one iteration at least: 2 evaluations); on a SecondOrderSystem it takes the
/// reduced sparse form; adaptive, it starts at RADAU5's 1e-6.
MethodEntry oneStageImplicit(const char *name, const char *title, int order, double b, double c, bool lStable,
                             bool symplectic)
{
    MethodEntry e;
    e.info = baseInfo(name, title, order, 1);
    e.info.evalsPerStep = 2;
    e.info.implicit = true;
    e.info.aStable = true;
    e.info.lStable = lStable;
    e.info.symplectic = symplectic;
    e.tableau = butcherTableau({{}, {c * (1 - b), c * b}}, {1 - b, b});
    e.fixed = [](const MethodEntry &m, const NewtonDef &newton) -> std::unique_ptr<Stepper> {
        auto stepper = std::make_unique<OneStageImplicit>(m.info, m.tableau.b[1], m.tableau.c[1]);
        stepper->setNewton(newton);
        return stepper;
    };
    e.reduced = [](const MethodEntry &m, const SecondOrderSystem &system,
                   const NewtonDef &newton) -> std::unique_ptr<Stepper> {
        return std::make_unique<ReducedImplicit>(system, m.info, m.tableau.b[1], m.tableau.c[1], newton);
    };
    e.firstStep = 1e-6;
    return e;
}

/// Radau IIA, 3 stages, order 5, L-stable: its own adaptive method (no fixed-step mode), sparse LU
/// given a sparse Jacobian, first step RADAU5's 1e-6.
MethodEntry radau5()
{
    MethodEntry e;
    e.info = baseInfo("radau5", "Radau IIA order 5", 5, 3); // 3 evaluations per Newton iteration
    e.info.errorOrder = 3;
    e.info.implicit = true;
    e.info.aStable = true;
    e.info.lStable = true;
    e.info.denseOutput = true;
    e.info.adaptiveOnly = true;
    const double r6 = std::sqrt(6.0);
    e.tableau = butcherTableau({{(88 - 7 * r6) / 360, (296 - 169 * r6) / 1800, (-2 + 3 * r6) / 225},
                                {(296 + 169 * r6) / 1800, (88 + 7 * r6) / 360, (-2 - 3 * r6) / 225},
                                {(16 - r6) / 36, (16 + r6) / 36, 1.0 / 9}},
                               {(16 - r6) / 36, (16 + r6) / 36, 1.0 / 9});
    e.adaptive = [](const MethodEntry &m, const SolverDef &def) -> std::unique_ptr<AdaptiveStepper> {
        Radau5Def radau;
        radau.hmin = def.hmin;
        radau.hmax = std::isfinite(def.hmax) ? def.hmax : 1e300;
        return std::make_unique<Radau5>(m.info, m.internalTolerance(def.tolerance), radau);
    };
    // RADAU5 works with rtol' = 0.1 rtol^{2/3} and atol' = rtol' · atol/rtol, so that the user's
    // tolerance means about what it means for the explicit pairs.
    e.toleranceFactor = 0.1;
    e.toleranceExponent = 2.0 / 3.0;
    e.firstStep = 1e-6;
    e.sparseJacobian = true;
    return e;
}

/// A geometric method of X = (x, v): explicit, symplectic when a depends on x only, no stability
/// function of x' = λx (it is not a method of first-order systems).
template <class Method>
MethodEntry secondOrderMethod(const char *name, const char *title, int order, bool fsal)
{
    MethodEntry e;
    e.info = baseInfo(name, title, order, 1);
    e.info.symplectic = true;
    e.info.secondOrder = true;
    e.info.fsal = fsal;
    e.secondOrder = [](const MethodEntry &m, const SecondOrderStructure &structure) -> std::unique_ptr<Stepper> {
        return std::make_unique<Method>(m.info, structure);
    };
    return e;
}

/// Gauss–Legendre, 2 stages (METHODS.md §10): order 4, A-stable, symplectic; 2 evaluations per
/// Newton iteration; adaptive by step doubling, from RADAU5's first step.
MethodEntry gauss4()
{
    MethodEntry e;
    e.info = baseInfo("gauss4", "Gauss–Legendre 2-stage", 4, 2);
    e.info.implicit = true;
    e.info.aStable = true;
    e.info.symplectic = true;
    const double r3 = std::sqrt(3.0);
    e.tableau = butcherTableau({{0.25, 0.25 - r3 / 6}, {0.25 + r3 / 6, 0.25}}, {0.5, 0.5});
    e.fixed = [](const MethodEntry &m, const NewtonDef &newton) -> std::unique_ptr<Stepper> {
        auto stepper = std::make_unique<GaussLegendre4>(m.info);
        stepper->setNewton(newton);
        return stepper;
    };
    e.coupledStages = 2;
    e.firstStep = 1e-6;
    return e;
}

/// AB4 (corrector false) or ABM4 PECE: fixed step only, 4 steps, started by RK4; the real-axis
/// limit from the roots of its characteristic polynomial.
MethodEntry adams4(const char *name, const char *title, bool corrector, double (*amplification)(Complex))
{
    MethodEntry e;
    e.info = baseInfo(name, title, 4, corrector ? 2 : 1);
    e.info.fixedOnly = true;
    e.info.multistepSteps = 4;
    e.amplification = amplification;
    e.info.realStabilityLimit = realAxisStabilityLimit(amplification);
    if (corrector)
        e.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
            return std::make_unique<AdamsFourth>(m.info, true);
        };
    else
        e.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
            return std::make_unique<AdamsFourth>(m.info, false);
        };
    return e;
}

/// A Rosenbrock method (rosenbrock.h): linearly implicit, J and one LU a step, no Newton
/// iteration; its embedded estimate under the controller of its reference code; R(z) from the
/// DIRK tableau α + Γ it shares with its stability function; from RADAU5's first step.
MethodEntry rosenbrockMethod(const char *name, const char *title, int order, int errorOrder,
                             RosenbrockTableau tableau, StepControllerDef controller)
{
    MethodEntry e;
    e.info = baseInfo(name, title, order, tableau.stages());
    e.info.evalsPerStep = tableau.stages() - (tableau.lastStageAtSolution ? 1 : 0);
    e.info.fsal = tableau.lastStageAtSolution;
    e.info.errorOrder = errorOrder;
    e.info.implicit = true;
    e.info.linearlyImplicit = true;
    e.tableau = stabilityTableau(tableau);
    e.rosenbrock = std::move(tableau);
    e.info.realStabilityLimit = realAxisStabilityLimit(e.tableau);
    e.info.aStable = isAStable(e.tableau);
    e.info.lStable = e.info.aStable && std::abs(stabilityFunction(e.tableau, Complex(-1e12, 0))) < 1e-6;
    e.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
        return std::make_unique<Rosenbrock>(m.info, m.rosenbrock);
    };
    e.controller = controller;
    // rosenbrock23 advances with its order-2 solution under an O(h³) estimate (no local
    // extrapolation): global error ∝ tol^{2/3} unless the estimate works to tol^{3/2}.
    e.toleranceExponent = double(errorOrder + 1) / order;
    e.firstStep = 1e-6;
    return e;
}

/// The A(α) angle (degrees) and the real-axis limit of order q of a Nordsieck family, from its
/// formula (boundary locus) and, for Adams, its corrector.
std::pair<double, double> orderStability(MultistepFamily family, LinearMultistepFormula formula, int q)
{
    // Adams' corrector is iterated by fixed point, Δ ← γ f(y⁽⁰⁾ + Δ) − …, γ = h/l₁, which on
    // x' = λx converges only while |hλ|/l₁ < 1: a longer step is refused however stable the
    // Adams–Moulton formula itself is (orders 1–4: h|λ| < 1, 2, 2.4, 2.67, not ∞, ∞, 6, 3),
    // and the region is bounded (no A(α) angle, though Adams–Moulton 1 and 2 are A-stable).
    if (family == MultistepFamily::Adams)
        return {0.0, std::min(realAxisStabilityLimit(formula, q), nordsieckCoefficients(family, q).l[1])};
    return {alphaAngleDegrees(formula, q), realAxisStabilityLimit(formula, q)};
}

/// Every order's, 1 … maxOrder (MethodInfo::orderStabilityFacts).
template <MultistepFamily Family, LinearMultistepFormula Formula, int MaxOrder>
const OrderStability &orderStabilityFacts()
{
    // A function-local static: made once, on the first call, thread-safely (C++11).
    static const OrderStability facts = [] {
        OrderStability all;
        for (int q = 1; q <= MaxOrder; ++q) {
            const auto [alpha, limit] = orderStability(Family, Formula, q);
            all.alphaDegrees.push_back(alpha);
            all.realLimits.push_back(limit);
        }
        return all;
    }();
    return facts;
}

/// A variable-step, variable-order Nordsieck method (multistep.h): its own adaptive method (no
/// fixed-step mode), one evaluation per corrector iteration, its dense output the Nordsieck
/// polynomial; the stability facts per order computed from the formulas (boundary locus) on first
/// use, those of its highest order (the region drawn, the smallest) at once.
template <MultistepFamily Family, LinearMultistepFormula Formula, int MaxOrder>
MethodEntry variableOrderMultistep(const char *name, const char *title, double (*amplification)(Complex))
{
    constexpr MultistepFamily family = Family;
    constexpr int maxOrder = MaxOrder;
    MethodEntry e;
    e.info = baseInfo(name, title, maxOrder, 1);
    e.info.minOrder = 1;
    e.info.adaptiveOnly = true;
    e.info.denseOutput = true;
    e.info.implicit = family == MultistepFamily::Bdf; // Adams' corrector is a fixed-point iteration: no J
    e.info.orderStabilityFacts = &orderStabilityFacts<Family, Formula, MaxOrder>;
    const auto [alpha, limit] = orderStability(family, Formula, maxOrder);
    e.info.realStabilityLimit = limit;
    e.info.aStable = alpha >= 90 - 1e-9;
    e.amplification = amplification;
    // BDF's error test works to rtol' = rtol^{4/3}: it controls local errors of order q + 1, which
    // leave a global error ∝ tol^{q/(q+1)} (measured slope 0.79–0.86), and (q + 1)/q at q = 3 makes
    // the user's tolerance bound the global error on vdpol-testset and Robertson (0.27 and 0.05 of
    // it at 1e-6; q = 4, 5/4, left vdpol at 0.93). Adams' slope is already 0.95–0.99: exponent 1.
    e.toleranceExponent = family == MultistepFamily::Bdf ? 4.0 / 3.0 : 1.0;
    if (family == MultistepFamily::Bdf)
        e.adaptive = [](const MethodEntry &m, const SolverDef &def) -> std::unique_ptr<AdaptiveStepper> {
            MultistepDef multistep;
            multistep.hmin = def.hmin;
            multistep.hmax = std::isfinite(def.hmax) ? def.hmax : 1e300;
            return std::make_unique<NordsieckMultistep>(m.info, MultistepFamily::Bdf, m.internalTolerance(def.tolerance),
                                                        multistep);
        };
    else
        e.adaptive = [](const MethodEntry &m, const SolverDef &def) -> std::unique_ptr<AdaptiveStepper> {
            MultistepDef multistep;
            multistep.hmin = def.hmin;
            multistep.hmax = std::isfinite(def.hmax) ? def.hmax : 1e300;
            return std::make_unique<NordsieckMultistep>(m.info, MultistepFamily::Adams,
                                                        m.internalTolerance(def.tolerance), multistep);
        };
    e.firstStep = 1e-6; // order 1 at first: HINIT's estimate for the highest order would be far too long
    return e;
}

std::vector<MethodEntry> buildRegistry()
{
    std::vector<MethodEntry> list;
    list.push_back(explicitRk("euler", "forward Euler", 1, butcherTableau({{}}, {1})));
    list.push_back(explicitRk("midpoint", "explicit midpoint", 2, butcherTableau({{}, {0.5}}, {0, 1})));
    list.push_back(explicitRk("trapezoid", "explicit trapezoid (Heun)", 2, butcherTableau({{}, {1}}, {0.5, 0.5})));
    list.push_back(explicitRk("rk3", "Kutta's third order", 3,
                              butcherTableau({{}, {0.5}, {-1, 2}}, {1.0 / 6, 2.0 / 3, 1.0 / 6})));
    MethodEntry rk4 = explicitRk("rk4", "classical Runge–Kutta", 4,
                                 butcherTableau({{}, {0.5}, {0, 0.5}, {0, 0, 1}}, {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6}));
    rk4.fixed = [](const MethodEntry &m, const NewtonDef &) -> std::unique_ptr<Stepper> {
        return std::make_unique<RungeKutta4>(m.info, m.tableau, m.rows); // its small-state path
    };
    list.push_back(std::move(rk4));
    list.push_back(embeddedPair("bs23", "Bogacki–Shampine 3(2)", 3, 2, 5.0, 0.0, bogackiShampine32()));
    list.push_back(embeddedPair("dopri5", "Dormand–Prince 5(4)", 5, 4, 10.0, 0.04, dormandPrince54()));
    list.push_back(dop853());
    list.push_back(oneStageImplicit("implicit-euler", "implicit (backward) Euler", 1, 1.0, 1.0, true, false));
    list.push_back(oneStageImplicit("implicit-trapezoid", "implicit trapezoid (Crank–Nicolson)", 2, 0.5, 1.0, false,
                                    false));
    list.push_back(oneStageImplicit("implicit-midpoint", "implicit midpoint", 2, 1.0, 0.5, false, true));
    list.push_back(radau5());
    // ode23s's controller: safety 0.8, h at most ×5, a rejection never cuts h below h/2
    // (MATLAB's max(0.5, 0.8 (rtol/err)^⅓)); RODAS's: safety 0.9, h_new in [h/5, 6h] (FAC1, FAC2),
    // Gustafsson's predictive control (rodas.f's default, IWORK(4) = 0: PRED).
    StepControllerDef ode23s = defaultStepControllerDef();
    ode23s.minFactor = 0.5;
    ode23s.maxFactor = 5.0;
    list.push_back(rosenbrockMethod("rosenbrock23", "Rosenbrock 2(3) (ode23s)", 2, 2, rosenbrock23Tableau(), ode23s));
    StepControllerDef rodas = defaultStepControllerDef();
    rodas.safety = 0.9;
    rodas.minFactor = 0.2;
    rodas.maxFactor = 6.0;
    rodas.predictive = true;
    list.push_back(rosenbrockMethod("rodas4", "Rosenbrock RODAS 4(3)", 4, 3, rodas4Tableau(), rodas));
    list.push_back(secondOrderMethod<SymplecticEuler>("symplectic-euler", "symplectic (semi-implicit) Euler", 1, false));
    list.push_back(secondOrderMethod<VelocityVerlet>("verlet", "Störmer–Verlet (velocity form)", 2, true));
    list.push_back(gauss4());
    list.push_back(adams4("ab4", "Adams–Bashforth 4", false, adamsBashforth4Amplification));
    list.push_back(adams4("abm4", "Adams–Bashforth–Moulton 4 (PECE)", true, adamsMoulton4PeceAmplification));
    list.push_back(variableOrderMultistep<MultistepFamily::Bdf, LinearMultistepFormula::Bdf, 5>(
        "bdf", "BDF, variable order 1–5 (Nordsieck)",
        [](Complex z) { return multistepGrowth(LinearMultistepFormula::Bdf, 5, z); }));
    list.push_back(variableOrderMultistep<MultistepFamily::Adams, LinearMultistepFormula::AdamsMoulton, 12>(
        "adams", "Adams–Moulton, variable order 1–12 (Nordsieck)",
        [](Complex z) { return multistepGrowth(LinearMultistepFormula::AdamsMoulton, 12, z); }));
    return list;
}

} // namespace

const std::vector<MethodEntry> &methodRegistry()
{
    static const std::vector<MethodEntry> registry = buildRegistry();
    return registry;
}

const MethodEntry *findMethodEntry(const std::string &name)
{
    for (const MethodEntry &entry : methodRegistry())
        if (entry.info.name == name)
            return &entry;
    return nullptr;
}

} // namespace fieldlab
