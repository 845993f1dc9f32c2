#include "fieldlab/system.h"
#include "fieldlab/stepper.h"

#include <cstdio>
#include <stdexcept>

namespace fieldlab {

void System::jacobian(double, const Vector &, Matrix &) const
{
    throw std::logic_error("System::jacobian called on a system without an analytic Jacobian");
}

void System::sparseJacobian(double, const Vector &, SparseMatrix &) const
{
    throw std::logic_error("System::sparseJacobian called on a system without a sparse Jacobian");
}

void System::exactSolution(double, const Vector &, double, Vector &) const
{
    throw std::logic_error("System::exactSolution called on a system without an exact solution");
}

void System::eventFunctions(double, const Vector &, Vector &) const {}

void System::applyEvent(int, double, Vector &) const {}

std::string System::forbiddenSide(double t, const Vector &x) const
{
    const int count = eventCount();
    if (count == 0)
        return {};
    Vector g(count);
    eventFunctions(t, x, g);
    for (int i = 0; i < count; ++i)
        if (!(g[i] >= 0)) {
            char value[32];
            std::snprintf(value, sizeof value, "%.6g", g[i]);
            return "x0: starts on the forbidden side of event " + std::to_string(i) + " (g = " + value + " < 0)";
        }
    return {};
}

std::vector<std::string> System::variableNames() const
{
    const int n = dimension();
    if (n == 2)
        return {"x", "y"};
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i)
        names.push_back("x" + std::to_string(i + 1));
    return names;
}

void Stepper::denseOutput(double, Vector &) const
{
    throw std::logic_error("Stepper::denseOutput called on a method without dense output");
}

void AdaptiveStepper::denseOutput(double, Vector &) const
{
    throw std::logic_error("AdaptiveStepper::denseOutput called on a method without dense output");
}

} // namespace fieldlab
