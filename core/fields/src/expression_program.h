#pragma once
// FieldLab's own evaluator of typed expressions: muparser's finished bytecode translated once into
// a register program whose operands are plain pointers (state, t, constants, temporaries).

#include <muParser.h>

#include <memory>
#include <vector>

namespace fieldlab {

/// A register program equivalent to one mu::Parser's bytecode, bit for bit.
///
/// Why translate muparser's bytecode instead of parsing the text again: the grammar (precedence,
/// `-x^2`, right-associative `^`, `?:`), the constants muparser folds and its own rewrites
/// (x^2 → x·x, 2·x + 3 → one multiply-add) are then muparser's by construction, so the program
/// gives the same numbers as muparser for every text muparser accepts; a second grammar could only
/// drift from it. What this saves is muparser's interpretation overhead: variables and constants
/// are operands read in place (not pushed on a stack), the arithmetic is inline, and a program
/// writes its results straight into the caller's array.
class ExpressionProgram {
public:
    /// The program of parser's expression, which must have been evaluated once (muparser builds its
    /// bytecode on the first Eval). Null for a bytecode this translator does not know (string
    /// functions, bulk functions, assignments): the caller then keeps evaluating with muparser.
    static std::unique_ptr<ExpressionProgram> translate(const mu::Parser &parser, int results);

    ExpressionProgram(const ExpressionProgram &) = delete;
    ExpressionProgram &operator=(const ExpressionProgram &) = delete;

    /// Writes the results() values at out, reading the variables through the pointers muparser
    /// was given (DefineVar).
    void evaluate(double *out) const;

    int results() const { return int(m_results.size()); }

private:
    ExpressionProgram() = default;

    // One operation per muparser command. The arithmetic is written exactly as muparser 2.3.3 writes
    // it in ParserBase::ParseCmdCodeBulk (same operand order, same `buf * buf * buf`), and the core is
    // built without FMA code generation, so no multiply-add is contracted where muparser's is not.
    enum class Op : unsigned char {
        Le, Ge, Ne, Eq, Lt, Gt, Add, Sub, Mul, Div, Pow, And, Or, // dst = a ∘ b
        MulAdd,                                                   // dst = a·k1 + k2  (cmVARMUL)
        Square, Cube, Fourth,                                     // dst = a², a³, a⁴ as products (cmVARPOWn)
        Negate,                                                   // dst = −a  (muparser's infix '-')
        Move,                                                     // dst = a
        Call0, Call1, Call2, Call3, CallFixed, CallMulti,         // dst = f(…) through muparser's callback
        JumpIfZero,                                               // if a == 0: go to jump  (cmIF)
        Jump,                                                     // go to jump  (cmELSE)
    };

    struct Instruction {
        Op op;
        int count = 0;            ///< number of arguments (CallFixed, CallMulti), from `first` in m_arguments
        int first = 0;
        int jump = 0;             ///< index of the next instruction when a jump is taken
        double *dst = nullptr;
        const double *a = nullptr, *b = nullptr, *c = nullptr;
        double k1 = 0, k2 = 0;
        mu::generic_callable_type fun{};
    };
    struct Builder;

    std::vector<Instruction> m_code;
    std::vector<const double *> m_results;   ///< where each result is when the code has run
    std::vector<const double *> m_arguments; ///< operands of the functions of several arguments
    std::unique_ptr<double[]> m_values;      ///< constants, then temporaries: never reallocated
    mutable std::vector<double> m_gather;    ///< scratch for the arguments of sum, min, max, avg
};

} // namespace fieldlab
