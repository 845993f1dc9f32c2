#pragma once
// A typed field's compiled steps: the explicit methods' steps (step_kernel.h) instantiated with an
// f that runs the field's register program (expression_program.h) on a state of compile-time size,
// so that a step costs one indirect call and one direct call of the program per evaluation, with
// no Eigen vector and no virtual System::evaluate in between.

#include "fieldlab/step_kernel.h"

#include <memory>

namespace fieldlab {

class ExpressionProgram;

/// The largest state the typed fields' compiled steps are instantiated for.
inline constexpr int kProgramStepsMaxDimension = 4;

/// The steps of the n-component field that program evaluates, reading x from state[0 … n − 1] and t
/// from *time (the variables the program's parser was given) and writing f straight into the stage:
/// evaluate()'s numbers. Null for n outside 1 … kProgramStepsMaxDimension. The steps write state and
/// *time, so they belong to the one field (clone) that owns that storage and the program.
std::unique_ptr<StepKernel> programSteps(int n, double *state, double *time, const ExpressionProgram &program);

} // namespace fieldlab
