#include "fieldlab/embedded_rk.h"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace fieldlab {

namespace {

/// The most stages a compiled pair has (DormandPrince54's 7).
constexpr int kMaxCompiledStages = 8;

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
    if (d.size() > 0)
        t.d = padded(d, s, "d");
    return t;
}

ButcherTableau EmbeddedTableau::advancing() const
{
    const int s = stages() - 1;
    ButcherTableau t;
    t.a = method.a.topLeftCorner(s, s);
    t.b = method.b.head(s);
    t.c = t.a.rowwise().sum();
    return t;
}

// ---- The stepper ----------------------------------------------------------------------------

EmbeddedRungeKutta::EmbeddedRungeKutta(const MethodInfo &info, const EmbeddedTableau &tableau)
    : ExplicitRungeKutta(info, tableau.method), m_compiled(tableau.compiled), m_fsal(tableau.stages() - 1),
      m_error(addCombination(tableau.e))
{
    if (tableau.d.size() > 0)
        m_dense = addCombination(tableau.d);
}

void EmbeddedRungeKutta::reset(int n)
{
    ExplicitRungeKutta::reset(n);
    for (Vector *v : {&m_x0, &m_x1})
        v->resize(n);
    if (m_dense >= 0)
        for (Vector *v : {&m_r1, &m_r2, &m_r3, &m_r4, &m_r5})
            v->resize(n);
    m_haveFsal = false;
}

StepCode EmbeddedRungeKutta::step(Evaluator &f, double t, const Vector &x, double h, Vector &x1, Vector *err)
{
    if (!m_haveFsal || !sameInstant(m_tFsal, t))
        f.f(t, x, stage(0));
    m_haveFsal = true; // stage(0) = f(x, t) stays valid for a retry from the same point
    m_tFsal = t;
    if (const StepKernel *kernel = m_compiled != nullptr ? f.kernel() : nullptr) {
        // The field's compiled attempt: the same stages, sums and FSAL stage in one call.
        std::array<double *, kMaxCompiledStages> k{};
        for (int i = 0; i <= m_fsal; ++i)
            k[std::size_t(i)] = stage(i).data();
        x1.resize(x.size());
        if (err != nullptr)
            err->resize(x.size());
        const bool finite = (kernel->*m_compiled)(t, x.data(), h, k.data(), x1.data(), err ? err->data() : nullptr);
        f.countEvaluations(finite ? m_fsal : m_fsal - 1);
        if (!finite)
            return StepCode::NonFinite;
    } else {
        evaluateStages(f, t, x, h, m_fsal);
        combine(&x, h, solutionIndex(), x1);
        if (!finiteState(x1))
            return StepCode::NonFinite;
        f.f(t + h, x1, stage(m_fsal));
        if (err != nullptr)
            combine(nullptr, h, m_error, *err);
    }
    copyState(x, m_x0);
    copyState(x1, m_x1);
    m_h = h;
    m_tStep = t;
    return StepCode::Ok;
}

void EmbeddedRungeKutta::accept()
{
    if (m_dense >= 0) {
        // Component by component: step() stored x0 and x1 so (copyState), and a packet load of
        // two single stores stalls on store forwarding.
        const double *x0 = m_x0.data(), *x1 = m_x1.data(), *f0 = stage(0).data(), *f1 = stage(m_fsal).data();
        for (Eigen::Index i = 0; i < m_x0.size(); ++i) {
            m_r1[i] = x0[i];
            m_r2[i] = x1[i] - x0[i];
            m_r3[i] = m_h * f0[i] - m_r2[i];
            m_r4[i] = m_r2[i] - m_h * f1[i] - m_r3[i];
        }
        combine(nullptr, m_h, m_dense, m_r5);
    }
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
    if (m_dense >= 0) {
        const double s1 = 1.0 - theta;
        out = m_r1 + theta * (m_r2 + s1 * (m_r3 + theta * (m_r4 + s1 * m_r5)));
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
