#include "initial_step.h"
#include "fieldlab/method_registry.h"

#include <algorithm>
#include <cmath>

namespace fieldlab::detail {

namespace {

/// Hairer's starting step (HINIT of DOPRI5): h ≈ (0.01 / max(‖f'‖, ‖f‖))^{1/p}, with the
/// weighted Euclidean norms of the code; costs two evaluations, and leaves f0 = f(t0, x0) for
/// the method's first stage (f1 and x1: scratch of the state's size).
double initialStep(Evaluator &f, const Tolerance &tol, double t0, const Vector &x0, double direction,
                   double hmax, double span, int order, Vector &f0, Vector &f1, Vector &x1)
{
    const int n = int(x0.size());
    f0.resize(n);
    f1.resize(n);
    x1.resize(n);
    f.f(t0, x0, f0);
    if (!f0.allFinite())
        return std::min(1e-6, span); // the run stops before its first step (the caller checks f0)
    auto sumOfSquares = [&](const Vector &v) {
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            const double r = v[i] * tol.weight(x0[i]);
            sum += r * r;
        }
        return sum;
    };
    const double dnf = sumOfSquares(f0), dny = sumOfSquares(x0);
    double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
    h = std::min({h, hmax, span});
    if (!std::isfinite(h) || h <= 0)
        return std::min(1e-6, span);
    x1 = x0 + (direction * h) * f0;
    f.f(t0 + direction * h, x1, f1);
    f1 -= f0;
    const double der2 = std::sqrt(sumOfSquares(f1)) / h;
    const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
    const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der12, 1.0 / order);
    h = std::min({100 * h, h1, hmax, span});
    return std::isfinite(h) && h > 0 ? h : std::min(1e-6, span);
}

} // namespace

FirstStep firstStep(ControlledStepper &stepper, Evaluator &f, const SolverDef &def, const InitialValueProblem &ivp,
                    double hmax)
{
    const double t0 = ivp.t0;
    const double direction = ivp.t1 > t0 ? 1.0 : -1.0;
    const double span = std::abs(ivp.t1 - t0);
    FirstStep first;
    if (stepper.fixedStep()) {
        first.h = direction * def.h;
        return first;
    }
    double &h = first.h;
    if (def.h > 0)
        h = direction * std::min(def.h, hmax);
    else if (const double own = stepper.entry().firstStep; own > 0)
        h = direction * std::min({own, hmax, span}); // the method's own first step (RADAU5's 1e-6)
    else {
        ControlledStepper::LoopBuffers &b = stepper.loopBuffers();
        Vector &f0 = b.f0;
        // The tolerance the error test works to (MethodEntry::internalTolerance), not the user's.
        const Tolerance internal = stepper.entry().internalTolerance(def.tolerance);
        h = direction * initialStep(f, internal, t0, ivp.x0, direction, hmax, span, stepper.info().order, f0, b.f1, b.x1);
        stepper.seedDerivative(t0, ivp.x0, f0);
        first.notFiniteAtStart = !f0.allFinite(); // every stage of an explicit method starts from f0
    }
    // An automatic first step is a guess: far from 0 it starts no shorter than 64 spacings of the
    // doubles at t0 (16 at 1e17), which t + h can resolve; the controller shrinks it if it must.
    if (def.h == 0)
        h = direction * std::max(std::abs(h), std::min(64 * timeResolution(t0, direction), hmax));
    // hmin is the smallest |h| of an adaptive run, the first attempt included (asked for, or
    // RADAU5's 1e-6); hmax (already cut to the span) wins over hmin when the span is shorter.
    h = direction * std::min(std::max(std::abs(h), def.hmin), hmax);
    return first;
}

} // namespace fieldlab::detail
