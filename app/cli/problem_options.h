#pragma once
// The options shared by the commands that set up and solve a problem (solve, and later bench).

#include "arguments.h"

#include "fieldlab/integrator.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/system.h"

#include <memory>
#include <string>
#include <vector>

namespace fieldlab::cli {

/// A system and its initial value problem, as given on the command line.
struct Problem {
    std::unique_ptr<System> system;
    InitialValueProblem ivp;
    std::string description; ///< "preset rotation" or "field -y, x"
};

std::vector<OptionSpec> problemOptionSpecs();
std::vector<OptionSpec> solverOptionSpecs();

/// --preset NAME | --field "RHS, …" [--vars] [--param N=V]… --x0 … [--t0] --t1. Throws UsageError.
Problem parseProblem(const Arguments &args);

/// The field alone: --preset NAME | --field "RHS, …" [--vars] [--param N=V]… (ivp left default).
Problem parseField(const Arguments &args);

/// --method, --h, --tol | --atol --rtol, --hmin, --hmax, --adaptive, --fixed, --newton, --max-steps.
SolverDef parseSolver(const Arguments &args);

} // namespace fieldlab::cli
