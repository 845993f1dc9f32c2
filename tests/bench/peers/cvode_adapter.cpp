// SUNDIALS CVODE's side: BDF (orders 1–5, CVODE's defaults), Newton with the dense direct linear
// solver and the problem's analytic Jacobian, scalar rtol and atol, stopped exactly at t1
// (CVodeSetStopTime, so no interpolation back from a step past t1). On the non-stiff problems,
// Adams (orders 1–12) with the fixed-point nonlinear solver, as CVODE's guide advises for them.

#include "contestants.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

namespace fieldlab::bench {

namespace {

struct Counters {
    std::int64_t f = 0, jacobian = 0;
};

template <class P>
int rhs(realtype t, N_Vector y, N_Vector ydot, void *user)
{
    ++static_cast<Counters *>(user)->f;
    P::rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
}

template <class P>
int jacobian(realtype t, N_Vector y, N_Vector, SUNMatrix J, void *user, N_Vector, N_Vector, N_Vector)
{
    ++static_cast<Counters *>(user)->jacobian;
    // SUNDenseMatrix is column-major: (i, j) at data[j·rows + i].
    P::jacobian(t, N_VGetArrayPointer(y), JacobianView{SM_DATA_D(J), 1, int(SM_ROWS_D(J))});
    return 0;
}

/// One context for the whole program, as an application would hold it (creating one is not part of
/// a solve).
SUNContext context()
{
    static const struct Holder {
        SUNContext ctx = nullptr;
        Holder() { SUNContext_Create(nullptr, &ctx); }
        ~Holder() { SUNContext_Free(&ctx); }
    } holder;
    return holder.ctx;
}

/// BDF with Newton (adams false), or Adams with the fixed-point solver (adams true).
template <class P, bool adams>
Outcome solve(const Setting &s)
{
    Outcome o;
    Counters counters;
    const ProblemInfo &info = P::info();
    SUNContext ctx = context();
    N_Vector y = N_VNew_Serial(P::n, ctx);
    std::copy(info.y0.begin(), info.y0.end(), N_VGetArrayPointer(y));
    void *mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx);
    SUNMatrix A = adams ? nullptr : SUNDenseMatrix(P::n, P::n, ctx);
    SUNLinearSolver solver = adams ? nullptr : SUNLinSol_Dense(y, A, ctx);
    SUNNonlinearSolver fixedPoint = adams ? SUNNonlinSol_FixedPoint(y, 0, ctx) : nullptr;
    int flag = CVodeInit(mem, rhs<P>, 0.0, y);
    flag = flag ? flag : CVodeSStolerances(mem, s.rtol, s.atol);
    flag = flag ? flag : CVodeSetUserData(mem, &counters);
    if (adams) {
        flag = flag ? flag : CVodeSetNonlinearSolver(mem, fixedPoint);
    } else {
        flag = flag ? flag : CVodeSetLinearSolver(mem, solver, A);
        flag = flag ? flag : CVodeSetJacFn(mem, jacobian<P>);
    }
    flag = flag ? flag : CVodeSetMaxNumSteps(mem, 10'000'000);
    flag = flag ? flag : CVodeSetStopTime(mem, info.t1);
    realtype t = 0;
    if (flag == CV_SUCCESS)
        flag = CVode(mem, info.t1, y, &t, CV_NORMAL);
    o.ok = flag >= 0 && t == info.t1;
    if (!o.ok)
        o.message = std::string("CVode: ") + CVodeGetReturnFlagName(flag) + " at t = " + std::to_string(t);
    long steps = 0, errorFails = 0, convergenceFails = 0, setups = 0;
    CVodeGetNumSteps(mem, &steps);
    CVodeGetNumErrTestFails(mem, &errorFails);
    CVodeGetNumNonlinSolvConvFails(mem, &convergenceFails);
    CVodeGetNumLinSolvSetups(mem, &setups);
    o.accepted = steps;
    o.rejected = errorFails + convergenceFails;
    o.factorizations = setups; // each setup forms I − γJ and factors it
    o.fEvals = counters.f;
    o.jacobianEvals = counters.jacobian;
    const double *yEnd = N_VGetArrayPointer(y);
    o.y.assign(yEnd, yEnd + P::n);
    if (o.ok && !std::all_of(o.y.begin(), o.y.end(), [](double v) { return std::isfinite(v); })) {
        o.ok = false;
        o.message = "non-finite state";
    }
    CVodeFree(&mem);
    if (solver)
        SUNLinSolFree(solver);
    if (A)
        SUNMatDestroy(A);
    if (fixedPoint)
        SUNNonlinSolFree(fixedPoint);
    N_VDestroy(y);
    return o;
}

template <class P>
std::vector<Contestant> contestantsFor()
{
    if (!P::info().stiff)
        return {{"CVODE", "Adams", "fixed-point solver, CVode(CV_NORMAL) to tstop", RunKind::Adaptive, false,
                 solve<P, true>}};
    return {{"CVODE", "BDF", "dense LU, analytic J, CVode(CV_NORMAL) to tstop", RunKind::Stiff, false, solve<P, false>}};
}

} // namespace

std::string cvodeVersion() { return std::string("SUNDIALS ") + SUNDIALS_VERSION + " (CVODE)"; }

std::vector<Contestant> cvodeContestants(const ProblemInfo &problem)
{
    return visitProblem(problem.id, [](auto p) { return contestantsFor<decltype(p)>(); });
}

} // namespace fieldlab::bench
