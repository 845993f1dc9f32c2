#pragma once
// Fields typed by the user: parsed and validated by muparser (arithmetic only: no I/O, no callbacks),
// evaluated by FieldLab's program of muparser's bytecode (expression_program.h), the same numbers.

#include "fieldlab/expression_def.h"
#include "fieldlab/presets.h"
#include "fieldlab/symbolic_jacobian.h"
#include "fieldlab/system.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab {

/// A refused expression: which component, where, and why.
class ExpressionError : public std::runtime_error {
public:
    ExpressionError(int component, int position, const std::string &message);
    int component() const { return m_component; } ///< 0-based index of the offending right-hand side (−1: the whole field)
    int position() const { return m_position; }   ///< 0-based character position in it (−1: none)
    const std::string &reason() const { return m_reason; }

private:
    int m_component, m_position;
    std::string m_reason;
};

/// f(X, t) from expressions. Construction validates everything and throws ExpressionError.
class ExpressionSystem final : public System {
public:
    explicit ExpressionSystem(const ExpressionDef &def);
    ~ExpressionSystem() override;

    int dimension() const override;
    void evaluate(double t, const Vector &x, Vector &dxdt) const override;
    /// True when the field was differentiated symbolically (symbolic_jacobian.h); otherwise the
    /// Evaluator's finite differences stand in and jacobianProblem() says why.
    bool hasJacobian() const override;
    void jacobian(double t, const Vector &x, Matrix &J) const override;
    /// Shown symbolically when the field is built (keepsNonNegativeOrthant): Robertson, Lotka–Volterra.
    bool keepsNonNegative() const override;
    /// True when no component of f names t (formulaUsesTime), seen by the parser when built.
    bool isAutonomous() const override;
    /// Only when declared (ExpressionDef::secondOrder), checked by checkSecondOrder when built.
    std::optional<SecondOrderStructure> secondOrderStructure() const override;
    bool hasExactSolution() const override;
    void exactSolution(double t0, const Vector &x0, double t, Vector &out) const override;
    std::vector<std::string> variableNames() const override;
    /// The explicit methods' steps on f's program when one program evaluates f and the field is
    /// small enough to have them instantiated (program_steps.h), else null: evaluate()'s numbers.
    /// Each clone has its own, bound to its own variables.
    const StepKernel *stepKernel() const override;
    std::unique_ptr<System> clone() const override;

    const ExpressionDef &definition() const;

    /// True when f, the symbolic Jacobian and the exact solution are all evaluated by FieldLab's own
    /// program (expression_program.h) rather than by muparser's interpreter; false when a part of
    /// them has a bytecode the program does not translate, which muparser then keeps evaluating.
    bool evaluatedByProgram() const;

    /// The operations one evaluation of f runs through the program: each repeated subexpression
    /// counted once (a program without ?: computes it once); −1 when muparser evaluates f in part.
    int fieldOperations() const;

    /// f evaluated by muparser's interpreter, never by the program: the reference that evaluate()
    /// must equal bit for bit (the differential tests and the fuzz target compare the two).
    void evaluateByParser(double t, const Vector &x, Vector &dxdt) const;

    /// ∂fᵢ/∂xⱼ as texts when hasJacobian(), else null.
    const SymbolicJacobian *symbolicJacobian() const;

    /// Why the field has no symbolic Jacobian ("function 'foo' in a derivative"), empty when it has one.
    const std::string &jacobianProblem() const;

private:
    struct Impl;
    explicit ExpressionSystem(const Impl &validated); // clone(): no validation, no differentiation
    std::unique_ptr<Impl> m_impl;
};

/// Where a system's Jacobian comes from, as a user reads it: "analytic" (written by hand: a preset,
/// a particle system), "symbolic" (a typed field differentiated), or "finite differences: WHY".
std::string jacobianSource(const System &system);

/// The preset's formula as a typed field, with the preset's parameters at their defaults
/// overridden by values. Throws std::invalid_argument for an unknown preset or parameter.
ExpressionDef expressionOfPreset(const std::string &name, const ParameterValues &values = {});

/// Whether some text of rhs names the time t, as muparser reads it (a name, not a letter: "theta"
/// and "t0" are not t); true when a text does not parse or rhs is empty (nothing is shown). A field
/// whose formula does not use t is autonomous (System::isAutonomous): presets and typed fields.
bool formulaUsesTime(const std::vector<std::string> &rhs);

/// Splits "RHS1, RHS2, ..." at the commas that are not inside parentheses.
std::vector<std::string> splitComponents(const std::string &text);

} // namespace fieldlab
