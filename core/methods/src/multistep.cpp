#include "fieldlab/multistep.h"
#include "fieldlab/stability_function.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// The coefficients of Π (x + rᵢ)·scaleᵢ as a polynomial, lowest degree first: p ← p·(a + b x).
void multiplyLinear(std::vector<double> &p, double a, double b)
{
    p.push_back(0);
    for (std::size_t j = p.size() - 1; j > 0; --j)
        p[j] = a * p[j] + b * p[j - 1];
    p[0] *= a;
}

} // namespace

NordsieckCoefficients nordsieckCoefficients(MultistepFamily family, int q)
{
    NordsieckCoefficients c;
    if (family == MultistepFamily::Bdf) {
        // Λ(x) = Π (1 + x/i): Λ(0) = 1, Λ(−i) = 0 keeps y_{n−1} … y_{n−q} on the new polynomial.
        c.l = {1.0};
        double sum = 0;
        for (int i = 1; i <= q; ++i) {
            multiplyLinear(c.l, 1.0, 1.0 / i);
            sum += 1.0 / i;
        }
        c.errorConstant = 1.0 / (sum * (q + 1)); // β_q/(q + 1), β_q = 1/Σ 1/i
        c.correctionConstant = 1;
        return c;
    }
    // Λ'(x) = Π_{i<q} (x + i) keeps f_{n−1} … f_{n−q+1}, Λ(−1) = 0 keeps y_{n−1}, Λ(0) = 1.
    std::vector<double> derivative = {1.0};
    for (int i = 1; i < q; ++i)
        multiplyLinear(derivative, double(i), 1.0);
    std::vector<double> primitive(derivative.size() + 1, 0.0);
    for (std::size_t j = 0; j < derivative.size(); ++j)
        primitive[j + 1] = derivative[j] / double(j + 1);
    double atMinusOne = 0;
    for (std::size_t j = primitive.size(); j-- > 0;)
        atMinusOne = atMinusOne * -1.0 + primitive[j];
    primitive[0] = -atMinusOne; // Λ(−1) = 0
    const double scale = 1.0 / primitive[0];
    for (double &v : primitive)
        v *= scale;
    c.l = primitive;
    const std::vector<double> g = adamsMoultonGammas(q + 1);
    c.errorConstant = std::abs(g[std::size_t(q)]);
    double bashforth = 0; // γ_{q−1} = Σ_{i<q} γ*ᵢ
    for (int i = 0; i < q; ++i)
        bashforth += g[std::size_t(i)];
    c.correctionConstant = bashforth;
    return c;
}

NordsieckMultistep::NordsieckMultistep(const MethodInfo &info, MultistepFamily family, const Tolerance &tolerance,
                                       const MultistepDef &def)
    : m_info(info),
      m_family(family),
      m_tolerance(tolerance),
      m_def(def),
      m_maxOrder(family == MultistepFamily::Bdf ? 5 : 12)
{
    m_coefficients.resize(std::size_t(m_maxOrder) + 1);
    for (int q = 1; q <= m_maxOrder; ++q)
        m_coefficients[std::size_t(q)] = nordsieckCoefficients(family, q);
}

void NordsieckMultistep::reset(int n)
{
    m_n = n;
    m_started = false;
    m_canUndo = false;
    m_haveJacobian = false;
    m_jacobianCurrent = false;
    m_matrix.invalidate();
    m_failures = 0;
    m_singularCount = 0;
    m_crate = 1;
    m_stepsSinceJacobian = m_stepsSinceLu = 0;
    m_restartPending = false;
    m_now.q = 1;
    for (Vector *v : {&m_delta, &m_y, &m_fy, &m_residual, &m_deltaLast})
        v->setZero(n);
}

void NordsieckMultistep::startRun(int n)
{
    reset(n);
    m_firstStep = true;
}

double NordsieckMultistep::ratio(double bias, double estimate, int k)
{
    return 1.0 / (std::pow(bias * estimate, 1.0 / (k + 1)) + 1e-6);
}

void NordsieckMultistep::start(Evaluator &f, double t, const Vector &x, double h)
{
    // Order 1 from (t, x): z = (x, h f(t, x)), nothing of the past.
    ++f.stats().restarts;
    m_now.z.assign(2, x);
    f.f(t, x, m_now.z[1]);
    m_now.z[1] *= h;
    m_now.q = m_now.nextQ = 1;
    m_now.t = t;
    m_now.h = h;
    m_now.qwait = 2;
    m_now.deltaQ = 0;
    m_started = true;
    m_canUndo = false;
    m_restartPending = false;
    m_failures = 0;
    m_accepted = 0;
    m_etaMax = m_firstStep ? 1e4 : 10.0;
    m_haveJacobian = false; // the state may have jumped: J of the old one says nothing
}

double NordsieckMultistep::orderRatioFromHistory(int k) const
{
    // h^{k+1} y^{(k+1)} = (k + 1)! z_{k+1}: the error of order k.
    double factorial = 1;
    for (int i = 2; i <= k + 1; ++i)
        factorial *= i;
    const double e = m_coefficients[std::size_t(k)].errorConstant * factorial * norm(m_now.z[std::size_t(k + 1)]);
    return ratio(6, e, k);
}

double NordsieckMultistep::restartAtClippedEnd()
{
    if (!m_started || !m_canUndo)
        return 0; // no step of this history was accepted last
    m_restartPending = true;
    // The order the history has (m_now.q; nextQ is not applied yet) has z₂ when it is above 1.
    return m_now.q > 1 ? orderRatioFromHistory(1) * std::abs(m_now.h) : 0;
}

void NordsieckMultistep::rescale(double h)
{
    const double r = h / m_now.h;
    double power = 1;
    for (int j = 1; j <= m_now.q; ++j) {
        power *= r;
        m_now.z[std::size_t(j)] *= power;
    }
    m_now.h = h;
}

bool NordsieckMultistep::setUpMatrix(Evaluator &f, double t, double gamma, bool newJacobian)
{
    if (newJacobian) {
        // At the prediction, whose f is m_fy (it saves an evaluation when J is by differences).
        f.jacobian(t, m_y, m_J, &m_fy);
        if (!m_J.allFinite())
            return false;
        m_haveJacobian = true;
        m_jacobianCurrent = true;
        m_stepsSinceJacobian = 0;
    }
    ++f.stats().luDecompositions;
    m_stepsSinceLu = 0;
    m_crate = 1;
    return m_matrix.factor(m_J, gamma);
}

bool NordsieckMultistep::correct(Evaluator &f, double t, double h, bool &singular)
{
    RunStats &stats = f.stats();
    const NordsieckCoefficients &c = m_coefficients[std::size_t(m_now.q)];
    const double l1 = c.l[1], gamma = h / l1;
    const double testFactor = c.errorConstant / c.correctionConstant;
    const bool newton = m_family == MultistepFamily::Bdf;
    // CVODE's rules: a new J every stepsPerJacobian steps, a new factorisation when γ moved by more
    // than gammaChange or every stepsPerLu steps; a stale J that fails to converge is replaced once.
    bool newJacobian = newton && (!m_haveJacobian || m_stepsSinceJacobian >= m_def.stepsPerJacobian);
    bool setUp = newton && (newJacobian || !m_matrix.valid() || m_stepsSinceLu >= m_def.stepsPerLu ||
                            std::abs(gamma / m_matrix.gamma() - 1) > m_def.gammaChange);
    m_jacobianCurrent = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
        m_y = m_pred[0];
        m_delta.setZero();
        double previous = 0;
        for (int m = 0; m < m_def.maxCorrectorIterations; ++m) {
            f.f(t, m_y, m_fy);
            ++stats.newtonIterations;
            if (!m_fy.allFinite())
                return false;
            if (m == 0 && setUp) {
                setUp = false;
                if (!setUpMatrix(f, t, gamma, newJacobian)) {
                    singular = m_haveJacobian; // a J that is not finite is no singular matrix
                    return false;
                }
            }
            // Δ = γ f(y⁽⁰⁾ + Δ) − z₁⁽⁰⁾/l₁: the residual, then the Newton or fixed-point increment.
            m_residual = gamma * m_fy - m_pred[1] / l1 - m_delta;
            if (newton) {
                m_matrix.solve(m_residual);
                // A factorisation at another γ: CVODE's correction of the increment's length.
                if (const double rate = gamma / m_matrix.gamma(); rate != 1)
                    m_residual *= 2.0 / (1.0 + rate);
            }
            m_delta += m_residual;
            m_y = m_pred[0] + m_delta;
            const double del = norm(m_residual);
            if (!std::isfinite(del))
                return false;
            if (m > 0)
                m_crate = std::max(0.3 * m_crate, del / previous);
            // Converged when what is left of the iteration is a tenth of the error test.
            if (del * std::min(1.0, m_crate) * testFactor <= m_def.correctorCoefficient)
                return true;
            if (m > 0 && del > 2 * previous)
                break; // diverging
            previous = del;
        }
        if (!newton || m_jacobianCurrent)
            return false;
        newJacobian = setUp = true; // a stale J: once more with a fresh one at the same h
    }
    return false;
}

TryResult NordsieckMultistep::tryStep(Evaluator &f, double t, const Vector &x, double h, Vector &x1)
{
    TryResult result;
    RunStats &stats = f.stats();
    const double inf = std::numeric_limits<double>::infinity();
    if (m_started && !(t == m_now.t && x == m_now.z[0])) {
        if (m_canUndo && t == m_tLast && x == m_before.z[0]) {
            m_now = m_before; // the loop threw the last accepted step away, and its frame
            m_canUndo = m_restartPending = false;
        } else {
            m_started = false; // another state: start again
        }
    } else if (m_restartPending) {
        m_started = false; // the end of a step clipped to a frame (restartAtClippedEnd)
    }
    if (!m_started) {
        start(f, t, x, h);
        if (!m_now.z[1].allFinite()) {
            result.code = StepCode::NonFinite;
            return result;
        }
    }
    if (m_now.nextQ != m_now.q) {
        const int q = m_now.q;
        if (m_now.nextQ > q) // h^{q+1} y^{(q+1)}/(q + 1)! from the last correction
            m_now.z.push_back((m_coefficients[std::size_t(q)].l[std::size_t(q)] / (q + 1)) * m_now.delta);
        else
            m_now.z.pop_back(); // LSODE's decrease: the highest term dropped
        m_now.q = m_now.nextQ;
    }
    if (h != m_now.h)
        rescale(h);

    // Prediction: z⁽⁰⁾ = z·A, A the Pascal matrix (the Taylor shift of the polynomial by h).
    const int q = m_now.q;
    m_pred = m_now.z;
    for (int k = 0; k < q; ++k)
        for (int j = q; j > k; --j)
            m_pred[std::size_t(j - 1)] += m_pred[std::size_t(j)];

    bool singular = false;
    if (!correct(f, t + h, h, singular)) {
        // Not converged (or singular, or f not finite on the way): a quarter of the step, CVODE's ETACF.
        m_etaMax = 1;
        if (singular && ++m_singularCount >= 5) {
            result.code = StepCode::SingularMatrix;
            return result;
        }
        if (std::abs(h) <= m_def.hmin) {
            result.code = m_family == MultistepFamily::Bdf ? StepCode::NewtonFailure : StepCode::NonFinite;
            return result;
        }
        m_matrix.invalidate();
        result.errorNorm = inf;
        result.hNext = 0.25 * h;
        return result;
    }
    m_singularCount = 0;

    const NordsieckCoefficients &c = m_coefficients[std::size_t(q)];
    const double dsm = c.errorConstant / c.correctionConstant * norm(m_delta);
    result.errorNorm = dsm;
    if (!(dsm <= 1)) {
        ++m_failures;
        m_etaMax = 1;
        // CVODE's ETAMIN = 0.1; a history just (re)started (an event's jump) from the step the old
        // one had grown to may need far less: down to 10⁻³ a time, no repeated tenths.
        double eta = std::max(m_accepted == 0 ? 1e-3 : 0.1, std::min(0.9, ratio(6, dsm, q)));
        if (q > 1) {
            // LSODE's rule after a failed error test: order q − 1 when its estimate (from z_q)
            // allows the longer step. Without it a history whose high terms are no longer the
            // solution's (the corrections Δ·l put them there faster than h^j shrinks them) fails
            // every step at order q with an estimate that does not fall with h, down to hmin
            // (adams on Arenstorf at 1e-11: order 8, 1.8 times the tolerance at h = 1e-12).
            if (const double etaDown = lowerOrderRatio(); etaDown > eta) {
                ++stats.orderChanges;
                m_now.z.pop_back();
                m_now.q = m_now.nextQ = q - 1;
                m_now.qwait = q;
                m_now.deltaQ = 0;
                eta = std::max(m_accepted == 0 ? 1e-3 : 0.1, std::min(0.9, etaDown));
            }
        }
        if (m_failures >= 2)
            eta = std::min(eta, 0.2);
        if (m_failures >= 3 && q > 1) {
            // CVODE's MXNEF1: the history misleads; order 1 again from y_{n−1}, a tenth of the step.
            ++stats.orderChanges;
            m_now.z.resize(2);
            f.f(m_now.t, m_now.z[0], m_now.z[1]);
            m_now.z[1] *= h;
            m_now.q = m_now.nextQ = 1;
            m_now.qwait = 2;
            m_now.deltaQ = 0;
            eta = 0.1;
        }
        result.hNext = eta * h;
        return result;
    }

    // Accepted: z = z⁽⁰⁾ + Δ·l.
    m_failures = 0;
    ++m_accepted;
    m_before = m_now;
    m_tLast = t;
    m_canUndo = true;
    m_firstStep = false;
    for (int j = 0; j <= q; ++j)
        m_pred[std::size_t(j)] += c.l[std::size_t(j)] * m_delta;
    m_now.z.swap(m_pred);
    m_now.t = t + h;
    x1 = m_now.z[0];
    ++m_stepsSinceJacobian;
    ++m_stepsSinceLu;

    // The next step and order: orders q ± 1 are looked at every q + 1 steps (qwait).
    double eta = ratio(6, dsm, q);
    int next = q;
    if (--m_now.qwait <= 0) {
        m_now.qwait = 2;
        double etaDown = 0, etaUp = 0;
        if (q > 1)
            etaDown = lowerOrderRatio();
        if (q < m_maxOrder && m_now.deltaQ == q) {
            // h^{q+2} y^{(q+2)} ≈ (Δ − Δ_prev·r^{q+1})/K_q: the error of order q + 1.
            const double r = std::pow(h / m_now.deltaH, q + 1);
            m_deltaLast = m_delta - r * m_now.delta;
            const double e = m_coefficients[std::size_t(q + 1)].errorConstant / c.correctionConstant * norm(m_deltaLast);
            etaUp = ratio(10, e, q + 1);
        }
        if (etaDown > eta && etaDown >= etaUp) {
            eta = etaDown;
            next = q - 1;
        } else if (etaUp > eta) {
            eta = etaUp;
            next = q + 1;
        }
    }
    if (eta < 1.5) { // not worth a new factorisation (CVODE's THRESH)
        eta = 1;
        next = q;
    } else {
        eta = std::min(eta, m_etaMax);
    }
    eta = std::min(eta, m_def.hmax / std::abs(h));
    m_etaMax = 10;
    m_now.delta = m_delta;
    m_now.deltaH = h;
    m_now.deltaQ = q;
    // The new order takes effect at the next attempt: until then z is this step's dense output.
    m_now.nextQ = next;
    if (next != q) {
        ++stats.orderChanges;
        m_now.qwait = next + 1;
    }
    result.accepted = true;
    result.hNext = eta * h;
    return result;
}

void NordsieckMultistep::denseOutput(double theta, Vector &out) const
{
    // z is written about the step's end, in units of its h: s = θ − 1 ∈ [−1, 0].
    const double s = theta - 1.0;
    const int q = int(m_now.z.size()) - 1;
    out = m_now.z[std::size_t(q)];
    for (int j = q - 1; j >= 0; --j)
        out = out * s + m_now.z[std::size_t(j)];
}

} // namespace fieldlab
