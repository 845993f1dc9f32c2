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

/// A fixed-step method of the given name, or nullptr (unknown, or radau5).
std::unique_ptr<Stepper> makeStepper(const std::string &name, const NewtonDef &newton = {});

/// A method built from a definition: exactly one of the two is set.
struct MethodInstance {
    std::unique_ptr<Stepper> fixed;
    std::unique_ptr<AdaptiveStepper> adaptive;
};

/// Builds what def asks for; throws std::invalid_argument with the validation message. Given a
/// SecondOrderSystem, the one-stage implicit methods take the reduced sparse form (METHODS.md §6).
MethodInstance makeMethod(const SolverDef &def, const System *system = nullptr);

/// Why def's method cannot run on system within bounded memory, or nullopt: an implicit method
/// that would build a dense n×n Jacobian (radau5 on a system without a sparse Jacobian, a one-stage
/// implicit method outside the reduced form) beyond kMaxDenseDimension components. The message
/// starts with the method's name and gives the size (denseJacobianProblem).
std::optional<std::string> denseMethodProblem(const SolverDef &def, const System &system);

} // namespace fieldlab
