#include "fieldlab/streamlines.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/methods.h"

#include <cmath>
#include <limits>
#include <memory>

namespace fieldlab {

namespace {

bool inside(double v, const std::array<double, 2> &range)
{
    return v >= std::min(range[0], range[1]) && v <= std::max(range[0], range[1]);
}

} // namespace

struct StreamlineTracer::Impl {
    /// f / ‖f‖ at the frozen time, NaN where ‖f‖ is zero or not finite (which ends the line).
    class UnitSpeedField final : public System {
    public:
        UnitSpeedField(const System &field, const StreamlineDef &def) : m_field(field), m_def(def) {}

        int dimension() const override { return m_field.dimension(); }

        void evaluate(double, const Vector &x, Vector &dxdt) const override
        {
            m_field.evaluate(m_def.t, x, dxdt);
            const double speed = std::hypot(dxdt[m_def.axes[0]] / m_def.unit[0], dxdt[m_def.axes[1]] / m_def.unit[1]);
            if (speed > 0 && std::isfinite(speed))
                dxdt /= speed;
            else
                dxdt.setConstant(std::numeric_limits<double>::quiet_NaN());
        }

        std::unique_ptr<System> clone() const override { return std::make_unique<UnitSpeedField>(m_field, m_def); }

    private:
        const System &m_field;
        const StreamlineDef &m_def;
    };

    Impl(const System &field, const StreamlineDef &def)
        : def(def), n(field.dimension()), unitSpeed(field, def), f(unitSpeed, stats), rk4(makeStepper("rk4")), next(n)
    {
        rk4->reset(n);
    }

    const StreamlineDef &def;
    const int n;
    const UnitSpeedField unitSpeed;
    RunStats stats;
    Evaluator f;
    const std::unique_ptr<Stepper> rk4;
    Vector x, next;
};

StreamlineTracer::StreamlineTracer(const System &field, const StreamlineDef &def)
    : m_impl(std::make_unique<Impl>(field, def))
{
}

StreamlineTracer::~StreamlineTracer() = default;

std::vector<std::array<double, 2>> StreamlineTracer::trace(const Vector &start, double direction)
{
    Impl &m = *m_impl;
    const StreamlineDef &def = m.def;
    const auto [a, b] = def.axes;
    std::vector<std::array<double, 2>> line;
    if (start.size() != m.n || a < 0 || b < 0 || a >= m.n || b >= m.n || !(def.step > 0))
        return line;
    line.push_back({start[a], start[b]});
    m.x = start;
    const double ds = (direction < 0 ? -1.0 : 1.0) * def.step;
    for (int s = 0; s < def.maxSteps; ++s) {
        // rk4 says NonFinite where the unit-speed field is NaN: f zero or not finite.
        if (m.rk4->step(m.f, 0, m.x, ds, m.next, nullptr) != StepCode::Ok)
            break;
        if (!inside(m.next[a], def.xRange) || !inside(m.next[b], def.yRange))
            break;
        m.rk4->accept();
        m.x.swap(m.next);
        line.push_back({m.x[a], m.x[b]});
    }
    return line;
}

std::vector<std::array<double, 2>> traceStreamline(const System &field, const Vector &start, double direction,
                                                   const StreamlineDef &def)
{
    return StreamlineTracer(field, def).trace(start, direction);
}

} // namespace fieldlab
