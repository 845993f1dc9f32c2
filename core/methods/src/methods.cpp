#include "fieldlab/methods.h"
#include "fieldlab/embedded_rk.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/second_order_system.h"
#include "fieldlab/step_doubling.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fieldlab {

SolverDef defaultSolverDef() { return SolverDef{}; }

const std::vector<MethodInfo> &methodCatalog()
{
    static const std::vector<MethodInfo> catalog = [] {
        std::vector<MethodInfo> list;
        for (const MethodEntry &entry : methodRegistry())
            list.push_back(entry.info);
        return list;
    }();
    return catalog;
}

const MethodInfo *findMethod(const std::string &name)
{
    const MethodEntry *entry = findMethodEntry(name);
    return entry == nullptr ? nullptr : &entry->info;
}

std::unique_ptr<Stepper> makeStepper(const std::string &name, const NewtonDef &newton)
{
    const MethodEntry *entry = findMethodEntry(name);
    if (entry == nullptr || entry->fixed == nullptr)
        return nullptr;
    return entry->fixed(*entry, newton);
}

bool isAdaptive(const SolverDef &def)
{
    const MethodInfo *info = findMethod(def.method);
    return def.adaptive || (info != nullptr && info->adaptiveOnly);
}

bool isAdaptive(const SolverDef &def, const MethodEntry &entry) { return def.adaptive || entry.info.adaptiveOnly; }

bool adaptiveByDefault(const MethodInfo &info) { return info.adaptiveOnly || info.errorOrder > 0; }

StepChoice chooseStepControl(const MethodInfo &info, const StepSettings &given)
{
    StepChoice choice;
    choice.adaptive = given.adaptive.value_or(adaptiveByDefault(info));
    if (info.adaptiveOnly && !choice.adaptive)
        choice.problem = StepProblem::NoFixedMode;
    else if (info.fixedOnly && choice.adaptive)
        choice.problem = StepProblem::NoAdaptiveMode;
    else if (!choice.adaptive && !given.step && given.adaptive)
        choice.problem = StepProblem::FixedWithoutStep;
    else if (!choice.adaptive && !given.step)
        // A tolerance alone does not switch step doubling on: which mode runs is said, not guessed.
        choice.problem = given.tolerance ? StepProblem::ToleranceWithoutStep : StepProblem::StepMissing;
    return choice;
}

std::string stepProblemText(StepProblem problem, const std::string &method, const StepSettingNames &names)
{
    switch (problem) {
    case StepProblem::None:
        return {};
    case StepProblem::NoFixedMode:
        return method + " has no fixed-step mode";
    case StepProblem::NoAdaptiveMode:
        return method + " has no adaptive mode: a multistep method keeps a history of equal steps";
    case StepProblem::StepMissing:
        return "is missing: " + method + " is a fixed-step method (or give " + names.adaptive +
               " to control the step by a tolerance)";
    case StepProblem::FixedWithoutStep:
        return "is missing: " + names.fixed + " runs " + method + " at a fixed step";
    case StepProblem::ToleranceWithoutStep:
        return method + " is a fixed-step method: give " + names.h + ", or " + names.adaptive +
               " to control the step by the tolerance";
    }
    return {};
}

namespace {

bool positive(double v) { return std::isfinite(v) && v > 0; }

std::string formatSetting(double v, int digits = 3)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

} // namespace

std::optional<std::string> validateSolverDef(const SolverDef &def)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    if (entry == nullptr)
        return "method: unknown method '" + def.method + "' (see `fieldlab-cli methods`)";
    return validateSolverDef(def, *entry);
}

std::optional<std::string> validateSolverDef(const SolverDef &def, const MethodEntry &entry)
{
    const bool adaptive = isAdaptive(def, entry);
    if (adaptive && entry.info.fixedOnly)
        return "adaptive: " + def.method + " has no adaptive mode: a multistep method keeps a history of equal steps";
    if (!adaptive && !positive(def.h))
        return std::string("h: must be a positive number");
    if (adaptive && !(std::isfinite(def.h) && def.h >= 0))
        return std::string("h: must be a positive number, or 0 for an automatic first step");
    if (adaptive) {
        const Tolerance &tol = def.tolerance;
        if (tol.mode == ToleranceMode::Absolute && !positive(tol.tol))
            return std::string("tol: must be a positive number");
        if (tol.mode == ToleranceMode::Mixed) {
            if (!(std::isfinite(tol.atol) && tol.atol >= 0))
                return std::string("atol: must be a non-negative number");
            if (!(std::isfinite(tol.rtol) && tol.rtol >= 0))
                return std::string("rtol: must be a non-negative number");
            if (tol.atol == 0 && tol.rtol == 0)
                return std::string("atol, rtol: at least one must be positive");
            // Round-off alone makes a relative error of ε per step: a relative part below 100 ε
            // asks for digits a double does not have (0 is fine: a purely absolute mixed norm).
            // atol and the absolute tol are in the units of x, so no bound holds for every field.
            if (tol.rtol > 0 && tol.rtol < kSmallestRtol)
                return "rtol: " + formatSetting(tol.rtol) + " is below 100 ε = " + formatSetting(kSmallestRtol, 2) +
                       " (a double has no more digits; give 0 for a purely absolute tolerance)";
        }
        if (!positive(def.hmin))
            return std::string("hmin: must be a positive number");
        if (!(def.hmax > 0) || std::isnan(def.hmax))
            return std::string("hmax: must be a positive number");
        if (def.hmin > def.hmax)
            return std::string("hmin: must not exceed hmax");
    }
    if (def.maxSteps <= 0)
        return std::string("max-steps: must be a positive whole number");
    if (def.newton.maxIterations <= 0 || def.newton.maxIterations > 1000)
        return std::string("newton iterations: must be between 1 and 1000");
    if (!positive(def.newton.tolerance))
        return std::string("newton tolerance: must be a positive number");
    return std::nullopt;
}

namespace {

/// The method's reduced second-order form on system, or nullptr when it does not apply.
std::unique_ptr<Stepper> makeReduced(const MethodEntry &entry, const NewtonDef &newton, const System *system)
{
    if (entry.reduced == nullptr)
        return nullptr; // before the cast: no dynamic_cast for a method without a reduced form
    const auto *secondOrder = dynamic_cast<const SecondOrderSystem *>(system);
    if (secondOrder == nullptr)
        return nullptr;
    return entry.reduced(entry, *secondOrder, newton);
}

} // namespace

std::optional<std::string> denseMethodProblem(const SolverDef &def, const System &system)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    return entry == nullptr ? std::nullopt : denseMethodProblem(def, *entry, system);
}

std::optional<std::string> denseMethodProblem(const SolverDef &def, const MethodEntry &entry, const System &system)
{
    if (!entry.info.implicit)
        return std::nullopt;
    // radau5 factors sparse matrices given a sparse J; the others go reduced on a SecondOrderSystem.
    const bool sparse = entry.sparseJacobian ? system.hasSparseJacobian()
                                              : entry.reduced != nullptr &&
                                                    dynamic_cast<const SecondOrderSystem *>(&system) != nullptr;
    if (sparse)
        return std::nullopt;
    if (auto problem = denseJacobianProblem(system.dimension()))
        return def.method + ": " + *problem;
    const int coupled = entry.coupledStages * system.dimension();
    if (coupled > kMaxDenseDimension)
        return def.method + ": its Newton matrix couples " + std::to_string(entry.coupledStages) + " stages, " +
               std::to_string(coupled) + " × " + std::to_string(coupled) + " (" + denseMatrixSize(coupled) +
               "): at most " + std::to_string(kMaxDenseDimension / entry.coupledStages) + " state components";
    return std::nullopt;
}

std::optional<std::string> secondOrderProblem(const SolverDef &def, const System &system)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    return entry == nullptr ? std::nullopt : secondOrderProblem(def, *entry, system);
}

std::optional<std::string> secondOrderProblem(const SolverDef &def, const MethodEntry &entry, const System &system)
{
    if (entry.secondOrder == nullptr || system.secondOrderStructure())
        return std::nullopt;
    return "method: " + def.method +
           " steps positions and velocities (X = (x, v), x' = v): it runs on a particle scene, a preset whose "
           "formula starts with the velocities (harmonic, damped-spring, pendulum, …) or a typed field declared "
           "\"second_order\": true; this field is not second order";
}

std::optional<std::string> methodNote(const SolverDef &def, const System &system)
{
    const MethodEntry *entry = findMethodEntry(def.method);
    if (entry == nullptr || entry->secondOrder == nullptr)
        return std::nullopt;
    const std::optional<SecondOrderStructure> structure = system.secondOrderStructure();
    if (!structure || !structure->velocityDependent)
        return std::nullopt;
    return def.method + ": the acceleration depends on the velocity here (drag, damping): the method is neither "
                        "symplectic nor time-reversible" +
           std::string(def.method == "verlet" ? " (order 2 still, at 2 evaluations a step)" : "");
}

MethodInstance makeMethod(const SolverDef &def, const System *system)
{
    if (auto problem = validateSolverDef(def))
        throw std::invalid_argument(*problem);
    return makeMethod(def, *findMethodEntry(def.method), system);
}

MethodInstance makeMethod(const SolverDef &def, const MethodEntry &entry, const System *system)
{
    MethodInstance instance;
    if (entry.adaptive != nullptr) {
        instance.adaptive = entry.adaptive(entry, def);
        return instance;
    }
    std::unique_ptr<Stepper> stepper;
    if (entry.secondOrder != nullptr) {
        if (system != nullptr)
            if (auto problem = secondOrderProblem(def, entry, *system))
                throw std::invalid_argument(*problem);
        const std::optional<SecondOrderStructure> structure =
            system != nullptr ? system->secondOrderStructure() : std::nullopt;
        if (!structure)
            throw std::invalid_argument("method: " + def.method + " needs the system it steps (X = (x, v))");
        stepper = entry.secondOrder(entry, *structure);
    } else {
        stepper = makeReduced(entry, def.newton, system);
        if (!stepper)
            stepper = entry.fixed(entry, def.newton);
    }
    if (!def.adaptive) {
        instance.fixed = std::move(stepper);
        return instance;
    }
    StepControllerDef controller = entry.controller;
    controller.hmin = def.hmin;
    controller.hmax = def.hmax;
    if (entry.info.errorOrder > 0)
        instance.adaptive = std::make_unique<EmbeddedAdaptive>(
            std::move(stepper), entry.internalTolerance(def.tolerance), controller);
    else
        instance.adaptive = std::make_unique<StepDoubling>(std::move(stepper), entry.internalTolerance(def.tolerance), controller);
    return instance;
}

} // namespace fieldlab
