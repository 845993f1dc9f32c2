// libFuzzer target: the expression parser. The input is a typed field as the editor and --field
// take it ("RHS1, RHS2, ..."), optionally preceded by a line of variable names; a field that is
// accepted is evaluated at a few states and its Jacobian asked for. Anything may be refused
// (ExpressionError); nothing may crash, leak, hang or touch memory it does not own.

#include "fieldlab/expression_system.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace fieldlab;

namespace {

/// The same double, bit for bit, or NaN for both.
bool sameBits(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size > 2 * kMaxExpressionLength)
        return 0; // longer texts are refused by length alone (a test in test_expressions says so)
    std::string text(reinterpret_cast<const char *>(data), size);
    ExpressionDef def;
    def.parameters = {{"mu", 2.5}, {"k", -1}};
    // Up to three lines: [variables \n] right-hand sides [\n exact solution].
    std::vector<std::string> lines;
    for (std::size_t start = 0;;) {
        const auto newline = text.find('\n', start);
        if (newline == std::string::npos || lines.size() == 2) {
            lines.push_back(text.substr(start));
            break;
        }
        lines.push_back(text.substr(start, newline - start));
        start = newline + 1;
    }
    if (lines.size() >= 2) {
        def.variables = splitComponents(lines[0]);
        for (auto &v : def.variables)
            while (!v.empty() && v.front() == ' ') v.erase(v.begin());
    }
    def.rhs = splitComponents(lines.size() >= 2 ? lines[1] : lines[0]);
    if (lines.size() == 3)
        def.exact = splitComponents(lines[2]);
    try {
        const ExpressionSystem system(def);
        const int n = system.dimension();
        if (n <= 0 || std::size_t(n) != def.variables.size())
            __builtin_trap(); // an accepted field has one component per variable
        Vector x(n), dxdt(n);
        Matrix J(n, n), cloneJ(n, n);
        const double probes[] = {0.0, 1.0, -1.5, 1e300, -0.0};
        Vector again(n);
        for (const double p : probes) {
            x.setConstant(p);
            system.evaluate(p, x, dxdt);
            if (dxdt.size() != n)
                __builtin_trap();
            // An expression only reads: the same state gives the same values, bit for bit (an
            // assignment such as `x=5, x` would change what the second evaluation reads).
            system.evaluate(p, x, again);
            for (int i = 0; i < n; ++i)
                if (!sameBits(dxdt[i], again[i]))
                    __builtin_trap();
            // FieldLab's program gives muparser's numbers, bit for bit.
            system.evaluateByParser(p, x, again);
            for (int i = 0; i < n; ++i)
                if (!sameBits(dxdt[i], again[i]))
                    __builtin_trap();
        }
        if (system.hasExactSolution())
            system.exactSolution(0, x, 1, dxdt);
        const auto copy = system.clone();
        copy->evaluate(0, x, dxdt);
        // The symbolic Jacobian evaluates, and a clone's is the same, bit for bit.
        if (system.hasJacobian() != copy->hasJacobian())
            __builtin_trap();
        if (system.hasJacobian()) {
            x.setConstant(0.5);
            system.jacobian(0.5, x, J);
            copy->jacobian(0.5, x, cloneJ);
            for (int k = 0; k < n * n; ++k)
                if (!sameBits(J.data()[k], cloneJ.data()[k]))
                    __builtin_trap();
        }
    } catch (const ExpressionError &) {
    }
    return 0;
}
