#include "fieldlab/embedded_rk.h"
#include "fieldlab/explicit_rk.h"

#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// Whether the next step starts at the instant the FSAL derivative was taken, to rounding: the
/// loop puts fixed step i + 1 at t0 + (i + 1)·h, the stepper's own sum t + h may differ in the
/// last bits. A step from anywhere else evaluates its k1 afresh.
bool sameInstant(double tFsal, double t)
{
    return std::abs(t - tFsal) <= 16 * std::numeric_limits<double>::epsilon() * (std::abs(t) + std::abs(tFsal));
}

} // namespace

// ---- Bogacki–Shampine 3(2) ------------------------------------------------------------------

namespace bs {
constexpr double a21 = 0.5, a32 = 0.75;
constexpr double b1 = 2.0 / 9.0, b2 = 1.0 / 3.0, b3 = 4.0 / 9.0;
} // namespace bs

ButcherTableau BogackiShampine32::tableau()
{
    using namespace bs;
    // The FSAL fourth stage carries no weight in the solution and is left out.
    return butcherTableau({{}, {a21}, {0, a32}}, {b1, b2, b3});
}

void BogackiShampine32::reset(int n)
{
    for (Vector *v : {&m_k1, &m_k2, &m_k3, &m_k4, &m_stage, &m_x0, &m_x1})
        v->resize(n);
    m_haveFsal = false;
}

StepCode BogackiShampine32::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err)
{
    if (!m_haveFsal || !sameInstant(m_tFsal, t))
        f.f(t, x, m_k1);
    m_haveFsal = true; // m_k1 = f(x, t) stays valid for a retry from the same point
    m_tFsal = t;
    using namespace bs;
    m_stage = x + (a21 * h) * m_k1;
    f.f(t + a21 * h, m_stage, m_k2);
    m_stage = x + (a32 * h) * m_k2;
    f.f(t + a32 * h, m_stage, m_k3);
    x1 = x + h * (b1 * m_k1 + b2 * m_k2 + b3 * m_k3);
    if (!allFinite(x1))
        return StepCode::NonFinite;
    f.f(t + h, x1, m_k4);
    if (err != nullptr) {
        // x1 − x̂1 with b̂ = (7/24, 1/4, 1/3, 1/8).
        *err = h * ((-5.0 / 72.0) * m_k1 + (1.0 / 12.0) * m_k2 + (1.0 / 9.0) * m_k3 - 0.125 * m_k4);
    }
    m_x0 = x;
    m_x1 = x1;
    m_h = h;
    m_tStep = t;
    return StepCode::Ok;
}

void BogackiShampine32::accept()
{
    // k4 = f(x1, t + h) was kept in m_k4; k1 of the next step is the same evaluation, but the
    // interpolant still needs this step's k1, so the swap happens at the start of the next step.
    std::swap(m_k1, m_k4);
    m_tFsal = m_tStep + m_h;
}

void BogackiShampine32::seedDerivative(double t, const Vector &, const Vector &fx)
{
    m_k1 = fx;
    m_haveFsal = true;
    m_tFsal = t;
}

void BogackiShampine32::denseOutput(double theta, Vector &out) const
{
    // After accept(), m_k1 = f(x1) and m_k4 = f(x0): cubic Hermite on [x0, x1].
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta;
    const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    out = h00 * m_x0 + (h10 * m_h) * m_k4 + h01 * m_x1 + (h11 * m_h) * m_k1;
}

// ---- Dormand–Prince 5(4) --------------------------------------------------------------------

namespace dp {
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// e = b − b̂ (Hairer's E1…E7).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Continuous extension of order 4 (Hairer's D1…D7).
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
} // namespace dp

ButcherTableau DormandPrince54::tableau()
{
    using namespace dp;
    // The seventh (FSAL) stage carries no weight in the solution and is left out.
    return butcherTableau({{},
                           {a21},
                           {a31, a32},
                           {a41, a42, a43},
                           {a51, a52, a53, a54},
                           {a61, a62, a63, a64, a65}},
                          {a71, 0, a73, a74, a75, a76});
}

void DormandPrince54::reset(int n)
{
    for (Vector *v : {&m_k1, &m_k2, &m_k3, &m_k4, &m_k5, &m_k6, &m_k7, &m_stage, &m_x0, &m_x1, &m_r1,
                      &m_r2, &m_r3, &m_r4, &m_r5})
        v->resize(n);
    m_haveFsal = false;
}

StepCode DormandPrince54::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err)
{
    using namespace dp;
    if (!m_haveFsal || !sameInstant(m_tFsal, t))
        f.f(t, x, m_k1);
    m_haveFsal = true;
    m_tFsal = t;
    m_stage = x + h * (a21 * m_k1);
    f.f(t + c2 * h, m_stage, m_k2);
    m_stage = x + h * (a31 * m_k1 + a32 * m_k2);
    f.f(t + c3 * h, m_stage, m_k3);
    m_stage = x + h * (a41 * m_k1 + a42 * m_k2 + a43 * m_k3);
    f.f(t + c4 * h, m_stage, m_k4);
    m_stage = x + h * (a51 * m_k1 + a52 * m_k2 + a53 * m_k3 + a54 * m_k4);
    f.f(t + c5 * h, m_stage, m_k5);
    m_stage = x + h * (a61 * m_k1 + a62 * m_k2 + a63 * m_k3 + a64 * m_k4 + a65 * m_k5);
    f.f(t + h, m_stage, m_k6);
    x1 = x + h * (a71 * m_k1 + a73 * m_k3 + a74 * m_k4 + a75 * m_k5 + a76 * m_k6);
    if (!allFinite(x1))
        return StepCode::NonFinite;
    f.f(t + h, x1, m_k7);
    if (err != nullptr)
        *err = h * (e1 * m_k1 + e3 * m_k3 + e4 * m_k4 + e5 * m_k5 + e6 * m_k6 + e7 * m_k7);
    m_x0 = x;
    m_x1 = x1;
    m_h = h;
    m_tStep = t;
    return StepCode::Ok;
}

void DormandPrince54::accept()
{
    using namespace dp;
    m_r1 = m_x0;
    m_r2 = m_x1 - m_x0;
    m_r3 = m_h * m_k1 - m_r2;
    m_r4 = m_r2 - m_h * m_k7 - m_r3;
    m_r5 = m_h * (d1 * m_k1 + d3 * m_k3 + d4 * m_k4 + d5 * m_k5 + d6 * m_k6 + d7 * m_k7);
    std::swap(m_k1, m_k7);
    m_tFsal = m_tStep + m_h;
}

void DormandPrince54::seedDerivative(double t, const Vector &, const Vector &fx)
{
    m_k1 = fx;
    m_haveFsal = true;
    m_tFsal = t;
}

void DormandPrince54::denseOutput(double theta, Vector &out) const
{
    const double s1 = 1.0 - theta;
    out = m_r1 + theta * (m_r2 + s1 * (m_r3 + theta * (m_r4 + s1 * m_r5)));
}

// ---- Embedded pair under a controller -------------------------------------------------------

EmbeddedAdaptive::EmbeddedAdaptive(std::unique_ptr<Stepper> pair, const Tolerance &tolerance,
                                   const StepControllerDef &controller)
    : m_pair(std::move(pair)),
      m_tolerance(tolerance),
      m_controller(controller, m_pair->info().errorOrder),
      m_info(m_pair->info())
{
}

void EmbeddedAdaptive::reset(int n)
{
    m_pair->reset(n);
    m_err.resize(n);
}

TryResult EmbeddedAdaptive::tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    TryResult result;
    result.code = m_pair->step(f, t, x, h, x1, &m_err);
    result.errorNorm = result.code == StepCode::Ok ? m_tolerance.errorNorm(m_err, x, x1)
                                                   : std::numeric_limits<double>::infinity();
    const StepController::Decision decision = m_controller.decide(result.errorNorm, h);
    result.accepted = decision.accepted;
    result.hNext = decision.hNext;
    if (result.code == StepCode::NonFinite)
        result.code = StepCode::Ok; // a non-finite trial is a rejection, not the end of the run
    if (decision.accepted)
        m_pair->accept();
    return result;
}

} // namespace fieldlab
