#include "fieldlab/frame_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fieldlab {

const char *frameModeName(FrameMode mode)
{
    switch (mode) {
    case FrameMode::Clamp: return "clamp";
    case FrameMode::Linear: return "linear";
    case FrameMode::Hermite: return "hermite";
    }
    return "hermite";
}

bool parseFrameMode(const std::string &text, FrameMode &mode)
{
    for (FrameMode m : {FrameMode::Clamp, FrameMode::Linear, FrameMode::Hermite})
        if (text == frameModeName(m)) {
            mode = m;
            return true;
        }
    return false;
}

FrameTimes FrameTimes::uniform(double t0, double t1, double interval)
{
    FrameTimes f;
    f.m_t0 = t0;
    f.m_t1 = t1;
    f.m_direction = t1 >= t0 ? 1.0 : -1.0;
    f.m_interval = std::abs(interval);
    const double span = std::abs(t1 - t0);
    // Regular frames t0 + kΔ, k = 0 … K, none past t1 (K is cut where rounding put t0 + KΔ there);
    // the last is replaced by t1 when it is within 1e-9 Δ of it, otherwise t1 follows it. So the
    // last frame is t1 exactly whatever Δ (10⁹ × the span included: K = 0, frames t0 and t1).
    // (At most 2^62, NaN and ∞ included, so that the conversion is defined for any interval;
    // integrate() allows 10⁷ frames.)
    const double ratio = std::floor(span / f.m_interval);
    auto k = ratio < 0x1p62 ? std::int64_t(ratio) : std::int64_t(1) << 62;
    while (k > 0 && f.m_direction * (t1 - f.regularTime(k)) < 0)
        --k;
    const bool lastIsT1 = k > 0 && std::abs(t1 - f.regularTime(k)) <= 1e-9 * f.m_interval;
    f.m_size = lastIsT1 ? k + 1 : k + 2;
    return f;
}

FrameTimes FrameTimes::geometric(double t0, double t1, double first, std::int64_t count)
{
    FrameTimes f;
    f.m_spacing = FrameSpacing::Geometric;
    f.m_t0 = t0;
    f.m_t1 = t1;
    // Settings validateFrames refuses give the two frames t0 and t1 rather than a division by 0.
    const bool valid = count >= 2 && t0 >= 0 && first > t0 && t1 > first && std::isfinite(t1);
    f.m_first = valid ? first : t1;
    f.m_size = valid ? count + 1 : 2;
    // log r = log(t1/t_first)/(count − 1): t_k = t_first·exp(k log r) keeps every ratio
    // t_{k+1}/t_k equal to r within a few rounding errors, where r^k would carry r's own.
    f.m_logRatio = valid ? std::log(t1 / first) / double(count - 1) : 0;
    f.m_ratio = std::exp(f.m_logRatio);
    return f;
}

double FrameTimes::regularTime(std::int64_t k) const { return m_t0 + m_direction * (double(k) * m_interval); }

double FrameTimes::at(std::int64_t k) const
{
    // The last frame is t1 exactly, whether it is a regular one or the extra one.
    if (k >= m_size - 1)
        return m_t1;
    if (m_spacing == FrameSpacing::Uniform)
        return regularTime(k);
    return k <= 0 ? m_t0 : timeAt(double(k));
}

double FrameTimes::length() const
{
    return m_spacing == FrameSpacing::Uniform ? std::abs(m_t1 - m_t0) / m_interval : double(m_size - 1);
}

double FrameTimes::position(double t) const
{
    double p = 0;
    if (m_spacing == FrameSpacing::Uniform)
        p = m_direction * (t - m_t0) / m_interval;
    else if (t < m_first)
        p = (t - m_t0) / (m_first - m_t0);
    else
        p = m_logRatio > 0 ? 1 + std::log(t / m_first) / m_logRatio : length();
    return std::clamp(std::isnan(p) ? 0.0 : p, 0.0, length());
}

double FrameTimes::timeAt(double p) const
{
    if (!(p > 0))
        return m_t0;
    if (p >= length())
        return m_t1;
    if (m_spacing == FrameSpacing::Uniform)
        return m_t0 + m_direction * (p * m_interval);
    if (p < 1)
        return m_t0 + p * (m_first - m_t0);
    return m_first * std::exp((p - 1) * m_logRatio);
}

FrameSampler::FrameSampler(double t0, double t1, double interval, FrameMode mode, Emit emit)
    : FrameSampler(FrameTimes::uniform(t0, t1, interval), mode, std::move(emit))
{
}

FrameSampler::FrameSampler(FrameTimes times, FrameMode mode, Emit emit)
    : m_times(times), m_direction(times.t1() >= times.t0() ? 1.0 : -1.0), m_mode(mode), m_emit(std::move(emit))
{
}

void FrameSampler::restart(const FrameTimes &times, FrameMode mode, Emit emit)
{
    m_times = times;
    m_direction = times.t1() >= times.t0() ? 1.0 : -1.0;
    m_mode = mode;
    m_emit = std::move(emit);
    m_next = 0;
    m_limited = 0;
    m_endKnown = false;
}

void FrameSampler::start(const Vector &x0)
{
    m_next = 0;
    m_endKnown = false; // another run, perhaps of another field
    m_emit(m_times.t0(), x0);
    m_next = 1;
}

double FrameSampler::nextFrame() const
{
    return finished() ? m_direction * std::numeric_limits<double>::infinity() : m_times.at(m_next);
}

bool FrameSampler::finished() const { return m_next >= m_times.size(); }

void StepInterpolant::smooth(double theta, Vector &out)
{
    unlimited(theta, out);
    if (keepToTheEnds(theta, out))
        ++m_limited;
}

void StepInterpolant::unlimited(double theta, Vector &out)
{
    const StepSpan &span = m_span;
    if (span.dense) {
        span.dense(theta, out);
        if (!out.allFinite())
            linear(theta, out);
        return;
    }
    if (!derivatives()) {
        linear(theta, out);
        return;
    }
    const double h = span.tB - span.tA;
    const double t2 = theta * theta, t3 = t2 * theta;
    out = (2 * t3 - 3 * t2 + 1) * span.xA + ((t3 - 2 * t2 + theta) * h) * m_fA + (-2 * t3 + 3 * t2) * span.xB +
          ((t3 - t2) * h) * m_fB;
    if (!out.allFinite()) // |h f| past the largest double
        linear(theta, out);
}

bool StepInterpolant::derivatives()
{
    const StepSpan &span = m_span;
    if (!span.derivative)
        return false;
    if (!m_haveDerivatives) {
        m_fA.resize(span.xA.size());
        m_fB.resize(span.xA.size());
        if (!m_startKnown)
            span.derivative(span.tA, span.xA, m_fA);
        span.derivative(span.tB, span.xB, m_fB);
        m_haveDerivatives = true;
        m_derivativesFinite = m_fA.allFinite() && m_fB.allFinite();
    }
    return m_derivativesFinite;
}

bool StepInterpolant::keepToTheEnds(double theta, Vector &out)
{
    const StepSpan &span = m_span;
    auto outside = [&](Eigen::Index i, double slack) {
        return out[i] < std::min(span.xA[i], span.xB[i]) - slack || out[i] > std::max(span.xA[i], span.xB[i]) + slack;
    };
    if (span.dense) {
        // A dense output is looked at only when it leaves the hull: no derivative is evaluated
        // for the common case.
        bool any = false;
        for (Eigen::Index i = 0; i < out.size() && !any; ++i)
            any = outside(i, 0);
        if (!any)
            return false;
        if (!derivatives()) {
            linear(theta, out); // nothing says where the curve turns: the chord, inside the hull
            return true;
        }
    } else if (!m_derivativesFinite) {
        return false; // unlimited() gave the chord
    }
    const double h = span.tB - span.tA;
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    bool changed = false;
    for (Eigen::Index i = 0; i < out.size(); ++i) {
        const double xa = span.xA[i], xb = span.xB[i], delta = xb - xa;
        double a = h * m_fA[i], b = h * m_fB[i]; // the end slopes over the step
        if (!std::isfinite(a) || !std::isfinite(b))
            continue; // unlimited() gave the chord
        const bool monotone = delta != 0 && a * delta >= 0 && b * delta >= 0;
        // r = |(α, β)|, compared with 3 only: inside 8.99 the rounded sum of squares says r < 3
        // (its error is a few ulps), and the hypot a frame would cost is spared.
        double r = 0;
        if (monotone) {
            const double alpha = a / delta, beta = b / delta;
            r = alpha * alpha + beta * beta < 8.99 ? 0.0 : std::hypot(alpha, beta);
        }
        double value = out[i];
        // The Hermite cubic is limited on the whole step (so its frames stay continuous), a dense
        // output only where it leaves the hull.
        if (monotone && (span.dense ? outside(i, 0) : r > 3)) {
            if (r > 3) {
                a *= 3 / r;
                b *= 3 / r;
            }
            value = std::clamp(h00 * xa + h10 * a + h01 * xb + h11 * b, std::min(xa, xb), std::max(xa, xb));
        } else if (!monotone && span.dense && outside(i, 0.25 * std::max(std::abs(a), std::abs(b)))) {
            value = h00 * xa + h10 * a + h01 * xb + h11 * b; // within the slope bound by construction
        }
        changed = changed || value != out[i];
        out[i] = value;
    }
    return changed;
}

void StepInterpolant::linear(double theta, Vector &out) const { out = m_span.xA + theta * (m_span.xB - m_span.xA); }

void FrameSampler::onStep(const StepSpan &span)
{
    const double h = span.tB - span.tA;
    const double slack = 1e-12 * std::abs(h);
    // A step that starts where the last one with a Hermite frame ended: its f there is known.
    // Compared bit for bit: −0 is not +0 to a field of atan2 or 1/x.
    const bool startKnown = m_endKnown && span.xA.size() == m_endX.size() &&
                            std::memcmp(&span.tA, &m_endT, sizeof(double)) == 0 &&
                            std::memcmp(span.xA.data(), m_endX.data(), sizeof(double) * std::size_t(m_endX.size())) == 0;
    if (startKnown)
        m_fA.swap(m_fB);
    StepInterpolant interpolant(span, m_fA, m_fB, startKnown);
    while (!finished()) {
        const double tf = m_times.at(m_next);
        // A frame past tB waits for the next step, however close: emitted now it would come
        // before the step end tB in the samples (StepsAndFrames) and break their time order.
        if (m_direction * (tf - span.tB) > 0)
            break;
        const double theta = h == 0 ? 1.0 : (tf - span.tA) / h;
        if (std::abs(tf - span.tB) <= slack) {
            m_emit(tf, span.xB);
        } else {
            // Linear, and Clamp on a step that was not clamped (a fixed step's overshoot).
            if (m_mode == FrameMode::Hermite)
                interpolant.smooth(theta, m_out);
            else
                interpolant.linear(theta, m_out);
            m_emit(tf, m_out);
        }
        ++m_next;
    }
    m_limited += interpolant.limited();
    m_endKnown = interpolant.endDerivativeKnown();
    if (m_endKnown) {
        m_endT = span.tB;
        m_endX = span.xB;
    }
}

} // namespace fieldlab
