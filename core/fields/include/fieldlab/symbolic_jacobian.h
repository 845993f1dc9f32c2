#pragma once
// The exact Jacobian of a typed field: its expressions differentiated symbolically (GiNaC) and
// written back in the expression language, so that the same evaluator (muparser) computes them.

#include "fieldlab/system.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

/// ∂fᵢ/∂xⱼ of a typed field as expression texts, in the language the field was typed in.
///
/// At a point where a derivative does not exist the formulas take the derivative of the branch the
/// value comes from: abs′(u) = sign(u), so abs′(0) = 0; min and max follow the argument they return
/// (the first of equal ones: ∂min(a, b)/∂a = (a <= b ? 1 : 0)); `c ? a : b` differentiates the branch
/// c selects; sign, rint, comparisons, && and || have derivative 0 everywhere.
struct SymbolicJacobian {
    int n = 0;                        ///< state components
    std::vector<std::string> field;   ///< fᵢ as the symbolic form prints it (checked against the typed text)
    std::vector<std::string> entries; ///< ∂fᵢ/∂xⱼ at [i·n + j], "0" where it vanishes identically
};

/// The symbolic Jacobian of the field rhs in the state variables (every other name — t, the
/// parameters, _pi, _e — is a constant), or why there is none: `problem` names what the symbolic
/// form cannot express (a construct, a size), and the field then falls back on finite differences.
/// The result depends on the texts and names only, not on parameter values, and is cached.
struct SymbolicJacobianResult {
    std::shared_ptr<const SymbolicJacobian> jacobian; ///< null when problem is set
    std::string problem;
};

SymbolicJacobianResult differentiateField(const std::vector<std::string> &rhs, const std::vector<std::string> &variables);

/// Whether the typed field keeps the non-negative orthant (System::keepsNonNegative), proved
/// symbolically: for every i, fᵢ with xᵢ = 0 expands to a polynomial in the other state variables
/// whose coefficients — the constants at their values — are all ≥ 0, so fᵢ ≥ 0 on that face.
/// False when that is not shown: a negative coefficient, a term in t, a function, a large expansion.
bool keepsNonNegativeOrthant(const std::vector<std::string> &rhs, const std::vector<std::string> &variables,
                             const std::map<std::string, double> &constants);

/// Whether a typed field is second order (System::secondOrderStructure): n = 2m variables listed as
/// the positions then their velocities, fᵢ typed as exactly the name of variable m + i for i < m
/// (x' = v); the acceleration depends on v unless its symbolic derivatives in every velocity vanish
/// identically (a field without a symbolic Jacobian counts as depending on v).
struct SecondOrderCheck {
    std::optional<SecondOrderStructure> structure;
    int component = -1;  ///< the component that breaks the structure (−1: the whole field)
    std::string problem; ///< why it is not second order, empty when it is
};
SecondOrderCheck checkSecondOrder(const std::vector<std::string> &rhs, const std::vector<std::string> &variables);

/// Longest derivative text kept (characters): beyond it the Jacobian falls back on differences.
inline constexpr std::size_t kMaxDerivativeLength = 16000;

} // namespace fieldlab
