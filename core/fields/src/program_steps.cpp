#include "program_steps.h"

#include "expression_program.h"

#include <array>
#include <cstddef>

namespace fieldlab {

namespace {

/// f(t, x) by the program: (t, x) copied where it reads them, its results written into dxdt.
template <int N>
struct ProgramField {
    double *state;
    double *time;
    const ExpressionProgram *program;

    void operator()(double t, const std::array<double, N> &x, std::array<double, N> &dxdt) const
    {
        for (int i = 0; i < N; ++i)
            state[i] = x[std::size_t(i)];
        *time = t;
        program->evaluate(dxdt.data());
    }
};

template <int N>
std::unique_ptr<StepKernel> stepsOf(double *state, double *time, const ExpressionProgram &program)
{
    return std::make_unique<CompiledSteps<N, ProgramField<N>>>(ProgramField<N>{state, time, &program});
}

} // namespace

std::unique_ptr<StepKernel> programSteps(int n, double *state, double *time, const ExpressionProgram &program)
{
    static_assert(kProgramStepsMaxDimension == 4, "one case below per dimension");
    switch (n) {
    case 1: return stepsOf<1>(state, time, program);
    case 2: return stepsOf<2>(state, time, program);
    case 3: return stepsOf<3>(state, time, program);
    case 4: return stepsOf<4>(state, time, program);
    default: return nullptr;
    }
}

} // namespace fieldlab
