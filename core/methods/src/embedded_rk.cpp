#include "fieldlab/embedded_rk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace fieldlab {

namespace {

/// The most stages a compiled pair has (DormandPrince853's 13 with the FSAL one).
constexpr int kMaxCompiledStages = 16;

/// Whether the next step starts at the instant the FSAL derivative was taken, to rounding: the
/// loop puts fixed step i + 1 at t0 + (i + 1)·h, the stepper's own sum t + h may differ in the
/// last bits. A step from anywhere else evaluates its k1 afresh.
bool sameInstant(double tFsal, double t)
{
    return std::abs(t - tFsal) <= 16 * std::numeric_limits<double>::epsilon() * (std::abs(t) + std::abs(tFsal));
}

/// A registry entry's coefficients that do not fit its stages: a mistake in the source, said at
/// start-up rather than dropped or written past the matrix.
void requireFits(std::size_t count, int s, const char *what)
{
    if (count > std::size_t(s))
        throw std::logic_error(std::string("embedded tableau: ") + what + " has " + std::to_string(count) +
                               " values for " + std::to_string(s) + " stages");
}

/// The values of list, then zeros up to s.
Vector padded(std::initializer_list<double> list, int s, const char *what)
{
    requireFits(list.size(), s, what);
    Vector v = Vector::Zero(s);
    int i = 0;
    for (double value : list)
        v[i++] = value;
    return v;
}

/// Hairer's DOP853 error of a step (Tolerance::mixedCombinedNorm); in the Absolute mode of e/tol,
/// without 1/n (its ‖e‖₂/tol has none).
double combinedErrorNorm(const Tolerance &tolerance, const Vector &e5, const Vector &e3, const Vector &x0,
                         const Vector &x1)
{
    const Eigen::Index n = e5.size();
    if (tolerance.mode == ToleranceMode::Mixed)
        return tolerance.mixedCombinedNorm(e5.data(), e3.data(), x0.data(), x1.data(), n);
    return Tolerance::combinedNorm(e5.data(), e3.data(), n, [&](Eigen::Index) { return 1.0 / tolerance.tol; }, 1.0);
}

} // namespace

// ---- The tableau ----------------------------------------------------------------------------

EmbeddedTableau embeddedTableau(std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> c,
                                std::initializer_list<double> e, std::initializer_list<double> d)
{
    EmbeddedTableau t;
    const int s = int(a.size());
    t.method.a = Matrix::Zero(s, s);
    int i = 0;
    for (const auto &row : a) {
        requireFits(row.size(), s, "a row of A");
        int j = 0;
        for (double value : row)
            t.method.a(i, j++) = value;
        ++i;
    }
    // The FSAL stage is evaluated at X1 itself: its row of A is the solution's weights.
    t.method.b = t.method.a.row(s - 1).transpose();
    // The published nodes, not the row sums: t + cᵢh as the pair's authors evaluate it.
    t.method.c = padded(c, s, "c");
    t.e = padded(e, s, "e");
    t.pairStages = s;
    if (d.size() > 0)
        t.d = padded(d, s, "d").transpose();
    return t;
}

double combinedErrorNorm(double e5, double e3)
{
    if (!std::isfinite(e5) || !std::isfinite(e3))
        return std::numeric_limits<double>::infinity();
    // e5 · e5 / √(e5² + (0.1 e3)²) without squaring: a large estimate overflows no square.
    const double denominator = std::hypot(e5, 0.1 * e3);
    return denominator > 0 ? e5 * (e5 / denominator) : 0.0; // Hairer: DENO ≤ 0 counts as 1
}

ButcherTableau EmbeddedTableau::advancing() const
{
    const int s = pairStages - 1;
    ButcherTableau t;
    t.a = method.a.topLeftCorner(s, s);
    t.b = method.b.head(s);
    t.c = t.a.rowwise().sum();
    return t;
}

// ---- The stepper ----------------------------------------------------------------------------

EmbeddedRows EmbeddedRows::of(const EmbeddedTableau &tableau)
{
    EmbeddedRows prepared;
    prepared.rows = RungeKuttaRows::of(tableau.method);
    const int s = tableau.method.stages();
    prepared.error = prepared.rows.add(tableau.e, s);
    if (tableau.e3.size() > 0)
        prepared.error3 = prepared.rows.add(tableau.e3, s);
    for (Eigen::Index r = 0; r < tableau.d.rows(); ++r)
        prepared.dense.push_back(prepared.rows.add(tableau.d.row(r).transpose(), s));
    return prepared;
}

EmbeddedRungeKutta::EmbeddedRungeKutta(const MethodInfo &info, const EmbeddedTableau &tableau, const EmbeddedRows &rows)
    : ExplicitRungeKutta(info, tableau.method, rows.rows), m_compiled(tableau.compiled),
      m_compiledSteps(tableau.compiledSteps), m_fsal(tableau.stages() - 1),
      m_stagesAll(tableau.method.stages()), m_error(rows.error), m_error3(rows.error3),
      m_fsalOnAccept(tableau.e[m_fsal] == 0 && (tableau.e3.size() == 0 || tableau.e3[m_fsal] == 0)),
      m_dense(rows.dense)
{
    m_r.resize(m_dense.empty() ? 0 : 4 + m_dense.size());
}

void EmbeddedRungeKutta::reset(int n)
{
    ExplicitRungeKutta::reset(n);
    m_x0.resize(n);
    m_x1.resize(n);
    m_err3.resize(m_error3 >= 0 ? n : 0); // only DOP853 has a second estimate
    // The interpolant's rows are sized by the first step that is interpolated (fillDense): a run
    // whose frames fall on step ends, or that keeps no frames, never allocates them.
    m_haveFsal = false;
    m_denseReady = false;
}

void EmbeddedRungeKutta::firstStageAt(Evaluator &f, double t, const Vector &x)
{
    if (!m_haveFsal || !sameInstant(m_tFsal, t))
        f.f(t, x, stage(0));
    m_haveFsal = true; // stage(0) = f(x, t) stays valid for a retry from the same point
    m_tFsal = t;
}

StepCode EmbeddedRungeKutta::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err)
{
    firstStageAt(f, t, x);
    if (const StepKernel *kernel = m_compiled != nullptr ? f.kernel() : nullptr) {
        // The field's compiled attempt: the same stages, sums and FSAL stage in one call.
        std::array<double *, kMaxCompiledStages> k{};
        for (int i = 0; i <= m_fsal; ++i)
            k[std::size_t(i)] = stage(i).data();
        x1.resize(x.size());
        if (err != nullptr)
            err->resize(x.size());
        const bool finite = (kernel->*m_compiled)(t, x.data(), h, k.data(), x1.data(), err ? err->data() : nullptr);
        f.countEvaluations(finite && !m_fsalOnAccept ? m_fsal : m_fsal - 1);
        if (!finite)
            return StepCode::NonFinite;
        // DOP853's compiled attempt leaves its second estimate in the FSAL stage's buffer, free
        // until accept() (StepKernel::dop853Step): taken, not combined from the stages again.
        if (err != nullptr && m_error3 >= 0)
            m_err3.swap(stage(m_fsal));
    } else {
        evaluateStages(f, t, x, h, m_fsal);
        combine(&x, h, solutionIndex(), x1);
        if (!finiteState(x1))
            return StepCode::NonFinite;
        if (!m_fsalOnAccept)
            f.f(t + h, x1, stage(m_fsal));
        if (err != nullptr)
            combine(nullptr, h, m_error, *err);
        if (err != nullptr && m_error3 >= 0)
            combine(nullptr, h, m_error3, m_err3);
    }
    m_f = &f;
    m_denseReady = false;
    copyState(x, m_x0);
    copyState(x1, m_x1);
    m_h = h;
    m_tStep = t;
    return StepCode::Ok;
}

void EmbeddedRungeKutta::compiledSteps(Evaluator &f, AdaptiveSteps &run, Vector &x)
{
    const StepKernel *kernel = m_compiledSteps != nullptr ? f.kernel() : nullptr;
    if (kernel == nullptr || run.leftToTheLoop())
        return;
    firstStageAt(f, run.t, x);
    (kernel->*m_compiledSteps)(run, x.data(), stage(0).data());
    f.countEvaluations(run.evaluations);
    // stage(0) is f where the steps stopped; the dense output waits for the loop's next step.
    m_haveFsal = true;
    m_tFsal = run.t;
    m_denseReady = false;
}

void EmbeddedRungeKutta::fillDense()
{
    // Component by component: step() stored x0 and x1 so (copyState), and a packet load of two
    // single stores stalls on store forwarding.
    const double *x0 = m_x0.data(), *x1 = m_x1.data(), *f0 = stage(0).data(), *f1 = stage(m_fsal).data();
    for (Vector &r : m_r)
        r.resize(m_x0.size());
    double *r1 = m_r[0].data(), *r2 = m_r[1].data(), *r3 = m_r[2].data(), *r4 = m_r[3].data();
    for (Eigen::Index i = 0; i < m_x0.size(); ++i) {
        r1[i] = x0[i];
        r2[i] = x1[i] - x0[i];
        r3[i] = m_h * f0[i] - r2[i];
        r4[i] = r2[i] - m_h * f1[i] - r3[i];
    }
    for (std::size_t row = 0; row < m_dense.size(); ++row)
        combine(nullptr, m_h, m_dense[row], m_r[4 + row]);
    m_denseReady = true;
}

void EmbeddedRungeKutta::completeDense()
{
    // accept() swapped k1 and the FSAL stage; the extra stages want them where step() left them.
    std::swap(stage(0), stage(m_fsal));
    evaluateStages(*m_f, m_tStep, m_x0, m_h, m_stagesAll, m_fsal + 1);
    fillDense();
    std::swap(stage(0), stage(m_fsal));
}

void EmbeddedRungeKutta::accept()
{
    if (m_fsalOnAccept)
        m_f->f(m_tStep + m_h, m_x1, stage(m_fsal));
    // The extension (DOPRI5's CONTD5 coefficients) is made on the first interpolation of the step,
    // as with extra stages (completeDense): a run whose frames fall on step ends never pays it.
    // The last stage f(x1, t + h) is k1 of the next step; the Hermite interpolant still needs this
    // step's k1, which the swap keeps in the last stage.
    std::swap(stage(0), stage(m_fsal));
    m_tFsal = m_tStep + m_h;
}

void EmbeddedRungeKutta::seedDerivative(double t, const Vector &, const Vector &fx)
{
    stage(0) = fx;
    m_haveFsal = true;
    m_tFsal = t;
}

void EmbeddedRungeKutta::denseOutput(double theta, Vector &out) const
{
    if (!m_dense.empty()) {
        // The interpolant is the step's, a value of the accepted step: its extra stages are a
        // cache filled on first use (the loop's evaluator of the step is still running it).
        if (!m_denseReady)
            const_cast<EmbeddedRungeKutta *>(this)->completeDense();
        // r1 + θ(r2 + s1(r3 + θ(r4 + s1(…)))) from the inside out: θ before odd r, s1 before even.
        const double s1 = 1.0 - theta;
        std::size_t k = m_r.size() - 1;
        out = m_r[k];
        while (k-- > 0)
            out = m_r[k] + (k % 2 == 0 ? theta : s1) * out;
        return;
    }
    // After accept(), stage(0) = f(x1) and stage(m_fsal) = f(x0): cubic Hermite on [x0, x1].
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta;
    const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    out = h00 * m_x0 + (h10 * m_h) * stage(m_fsal) + h01 * m_x1 + (h11 * m_h) * stage(0);
}

// ---- Embedded pair under a controller -------------------------------------------------------

EmbeddedAdaptive::EmbeddedAdaptive(std::unique_ptr<Stepper> pair, const Tolerance &tolerance,
                                   const StepControllerDef &controller)
    : m_pair(std::move(pair)),
      m_embedded(dynamic_cast<EmbeddedRungeKutta *>(m_pair.get())),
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

void EmbeddedAdaptive::adaptiveSteps(Evaluator &f, AdaptiveSteps &run, Vector &x)
{
    if (m_embedded == nullptr || m_tolerance.mode != ToleranceMode::Mixed)
        return;
    run.tolerance = &m_tolerance;
    run.controller = &m_controller;
    m_embedded->compiledSteps(f, run, x);
}

TryResult EmbeddedAdaptive::tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    TryResult result;
    result.code = m_pair->step(f, t, x, h, x1, &m_err);
    const Vector *second = m_embedded != nullptr ? m_embedded->secondEstimate() : nullptr;
    if (result.code != StepCode::Ok)
        result.errorNorm = std::numeric_limits<double>::infinity();
    else if (second != nullptr)
        result.errorNorm = combinedErrorNorm(m_tolerance, m_err, *second, x, x1);
    else
        result.errorNorm = m_tolerance.errorNorm(m_err, x, x1);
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
