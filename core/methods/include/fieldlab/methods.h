#pragma once
// The method catalogue and the run-time factory.

#include "fieldlab/solver_def.h"
#include "fieldlab/stepper.h"
#include "fieldlab/system.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

/// Every method FieldLab offers, in the order the UI lists them.
const std::vector<MethodInfo> &methodCatalog();

/// The catalogue entry of a method name, or nullptr.
const MethodInfo *findMethod(const std::string &name);

/// Whether a method controls its step by a tolerance when its settings do not say: the embedded
/// pairs (bs23, dopri5: their error estimate costs nothing) and radau5 (no fixed-step mode) do; the
/// others step at a fixed h unless told to (step doubling takes a step and two half steps for each step it keeps). The one rule
/// of the CLI, the scene files, the window and bench.
bool adaptiveByDefault(const MethodInfo &info);

/// What one integrator's settings say about its step, as a scene file or a command line gives them.
struct StepSettings {
    std::optional<bool> adaptive; ///< "adaptive": true/false, --adaptive/--fixed; nullopt: not said
    bool step = false;            ///< h given
    bool tolerance = false;       ///< tol, atol or rtol given
};

/// Why step settings are refused; each message is stepProblemText's.
enum class StepProblem {
    None,
    NoFixedMode,          ///< fixed steps asked of radau5: "radau5 has no fixed-step mode"
    NoAdaptiveMode,       ///< adaptive steps asked of a multistep method (ab4, abm4)
    StepMissing,          ///< a method fixed by default, no h, no tolerance
    FixedWithoutStep,     ///< fixed steps asked for, no h
    ToleranceWithoutStep, ///< a method fixed by default, a tolerance but no h (adaptive was not asked for)
};

/// The step control the settings choose for the method (adaptive, or adaptiveByDefault when not
/// said), or why they are refused.
struct StepChoice {
    bool adaptive = false;
    StepProblem problem = StepProblem::None;
};
StepChoice chooseStepControl(const MethodInfo &info, const StepSettings &given);

/// How a front end spells the step settings in its messages.
struct StepSettingNames {
    std::string h;        ///< `"h"` in a scene file, `--h` on the command line
    std::string adaptive; ///< `"adaptive": true`, `--adaptive`
    std::string fixed;    ///< `"adaptive": false`, `--fixed`
};

/// The refusal of problem for method, without the setting it is about (the front end names it:
/// the adaptive setting for NoFixedMode and NoAdaptiveMode, h for StepMissing and FixedWithoutStep, the tolerance or the
/// integrator for ToleranceWithoutStep), e.g. "rk4 is a fixed-step method: give --h, or --adaptive
/// to control the step by the tolerance".
std::string stepProblemText(StepProblem problem, const std::string &method, const StepSettingNames &names);

/// A fixed-step method of the given name, or nullptr (unknown, radau5, or a method of X = (x, v)
/// such as verlet, which needs its system: makeMethod).
std::unique_ptr<Stepper> makeStepper(const std::string &name, const NewtonDef &newton = {});

/// A method built from a definition: exactly one of the two is set.
struct MethodInstance {
    std::unique_ptr<Stepper> fixed;
    std::unique_ptr<AdaptiveStepper> adaptive;
};

/// Builds what def asks for; throws std::invalid_argument with the validation message. Given a
/// SecondOrderSystem, the one-stage implicit methods take the reduced sparse form (METHODS.md §6);
/// a method of X = (x, v) (symplectic-euler, verlet) needs a system with secondOrderStructure().
MethodInstance makeMethod(const SolverDef &def, const System *system = nullptr);

/// Why def's method cannot run on system within bounded memory, or nullopt: an implicit method
/// that would build a dense n×n Jacobian (radau5 on a system without a sparse Jacobian, a one-stage
/// implicit method outside the reduced form) beyond kMaxDenseDimension components. The message
/// starts with the method's name and gives the size (denseJacobianProblem).
std::optional<std::string> denseMethodProblem(const SolverDef &def, const System &system);

/// Why def's method cannot run on system for want of a second-order structure (symplectic-euler
/// and verlet on a field that is not X = (x, v)), "method: verlet steps positions and velocities …",
/// or nullopt.
std::optional<std::string> secondOrderProblem(const SolverDef &def, const System &system);

/// What a run of def's method on system should say beside its result, or nullopt: a geometric
/// method whose acceleration depends on v is neither symplectic nor reversible there.
std::optional<std::string> methodNote(const SolverDef &def, const System &system);

} // namespace fieldlab
