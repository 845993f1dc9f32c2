#include "fieldlab/streamlines.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/methods.h"

#include <cmath>
#include <limits>
#include <memory>

namespace fieldlab {

namespace {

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

bool inside(double v, const std::array<double, 2> &range)
{
    return v >= std::min(range[0], range[1]) && v <= std::max(range[0], range[1]);
}

} // namespace

std::vector<std::array<double, 2>> traceStreamline(const System &field, const Vector &start, double direction,
                                                   const StreamlineDef &def)
{
    const int n = field.dimension();
    const auto [a, b] = def.axes;
    std::vector<std::array<double, 2>> line;
    if (start.size() != n || a < 0 || b < 0 || a >= n || b >= n || !(def.step > 0))
        return line;
    line.push_back({start[a], start[b]});
    const UnitSpeedField unitSpeed(field, def);
    RunStats stats;
    Evaluator f(unitSpeed, stats);
    const std::unique_ptr<Stepper> rk4 = makeStepper("rk4");
    rk4->reset(n);
    Vector x = start, next(n);
    const double ds = (direction < 0 ? -1.0 : 1.0) * def.step;
    for (int s = 0; s < def.maxSteps; ++s) {
        if (rk4->step(f, 0, x, ds, next, nullptr) != StepCode::Ok || !next.allFinite())
            break;
        if (!inside(next[a], def.xRange) || !inside(next[b], def.yRange))
            break;
        rk4->accept();
        x.swap(next);
        line.push_back({x[a], x[b]});
    }
    return line;
}

} // namespace fieldlab
