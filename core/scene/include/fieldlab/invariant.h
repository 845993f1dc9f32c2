#pragma once
// Conserved quantities: the energy of the oscillator and the pendulum, the Jacobi constant of the
// Arenstorf orbit, the Lotka–Volterra first integral. The exact flow keeps them; a method's
// drift in them is how it fails on long runs (METHODS.md §8: "energy drift per method").

#include "fieldlab/scene.h"

#include <memory>
#include <string>

namespace fieldlab {

/// An invariant written like a field component: muparser text in the field's variables, its
/// parameters and t.
struct InvariantInfo {
    std::string name;       ///< what it is: "energy", "Jacobi constant", …
    std::string expression; ///< I(X, t), e.g. "v^2/2 + omega^2*x^2/2"
};

/// The built-in invariant of a preset, or nullptr when the preset has none.
const InvariantInfo *presetInvariant(const std::string &preset);

/// I(X, t) compiled for one field. Evaluation is not thread-safe: give each thread its own clone().
class Invariant {
public:
    /// Compiles expression against field (a preset or a typed field). Throws ExpressionError
    /// (component 0, the position in expression) for bad text, std::invalid_argument for a drawn
    /// or particle field, which has no names to write an invariant in.
    Invariant(const FieldDef &field, InvariantInfo info);
    Invariant(const Invariant &other);
    ~Invariant();

    const InvariantInfo &info() const { return m_info; }
    double value(double t, const Vector &x) const;
    std::unique_ptr<Invariant> clone() const { return std::make_unique<Invariant>(*this); }

private:
    InvariantInfo m_info;
    // The expression as the first component of a typed field: the same names, validation and
    // error positions as the field's own components.
    std::unique_ptr<System> m_system;
    mutable Vector m_out;
};

/// The invariant a scene is checked against: its own "invariant" text, else its preset's, else
/// nullptr. Throws like Invariant's constructor.
std::unique_ptr<Invariant> sceneInvariant(const Scene &scene);

} // namespace fieldlab
