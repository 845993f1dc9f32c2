#pragma once
// FieldLab's own evaluator of typed expressions: muparser's finished bytecode translated once into
// a register program whose operands are plain pointers (state, t, constants, temporaries).

#include <muParser.h>

#include <memory>
#include <utility>
#include <vector>

namespace fieldlab {

/// A register program equivalent to one mu::Parser's bytecode, bit for bit.
///
/// Why translate muparser's bytecode instead of parsing the text again: the grammar (precedence,
/// `-x^2`, right-associative `^`, `?:`), the constants muparser folds and its own rewrites
/// (x^2 → x·x, 2·x + 3 → one multiply-add) are then muparser's by construction, so the program
/// gives the same numbers as muparser for every text muparser accepts; a second grammar could only
/// drift from it. What this saves is muparser's interpretation overhead: variables and constants
/// are operands read in place (not pushed on a stack), the arithmetic is inline, an intermediate
/// value stays in a register, and a program without ?: computes a subexpression written several
/// times once and writes its results straight into the caller's array.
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

    int results() const { return m_resultCount; }

    /// The operations one evaluation runs through, jumps included (the shared values once).
    int operations() const { return int(m_code.size()) - 1; }
    /// The operations muparser's bytecode repeats that the program computes once.
    int sharedOperations() const { return m_shared; }

private:
    ExpressionProgram() = default;

    // One operation per muparser command. The arithmetic is written exactly as muparser 2.3.3 writes
    // it in ParserBase::ParseCmdCodeBulk (same operand order, same `buf * buf * buf`), and this file is
    // compiled with -ffp-contract=off (core/CMakeLists.txt), so no multiply-add is contracted where
    // muparser's is not.
    //
    // An operation reading the value the instruction just before it computed takes it from a
    // register (the variants …A: first operand, …B: second) instead of loading it back from the
    // temporary it was stored to: a chain such as ((1 − y²)·y2 − y)/ε then runs at the speed of
    // its arithmetic, not of store-to-load forwarding. Each operation still stores its result.
    //
    // The list is an X-macro so that evaluate()'s table of handlers follows the enum's order.
#define FIELDLAB_EXPRESSION_OPS(X)                                                                 \
    /* dst = a ∘ b */                                                                              \
    X(Le) X(LeA) X(LeB) X(Ge) X(GeA) X(GeB) X(Ne) X(NeA) X(NeB) X(Eq) X(EqA) X(EqB)               \
    X(Lt) X(LtA) X(LtB) X(Gt) X(GtA) X(GtB) X(Add) X(AddA) X(AddB) X(Sub) X(SubA) X(SubB)         \
    X(Mul) X(MulA) X(MulB) X(Div) X(DivA) X(DivB) X(Pow) X(PowA) X(PowB) X(And) X(AndA) X(AndB)   \
    X(Or) X(OrA) X(OrB)                                                                            \
    X(MulAdd)                           /* dst = a·k1 + k2  (cmVARMUL) */                          \
    X(Square) X(Cube) X(Fourth)         /* dst = a², a³, a⁴ as products (cmVARPOWn) */             \
    X(Negate) X(NegateA)                /* dst = −a  (muparser's infix '-') */                     \
    X(Move) X(MoveA)                    /* dst = a */                                              \
    X(Call0) X(Call1) X(Call1A) X(Call2) X(Call3) /* dst = f(…) through muparser's callback */     \
    X(CallFixed) X(CallMulti)           /* … the arguments gathered from m_arguments */            \
    X(JumpIfZero) X(JumpIfZeroA)        /* if a == 0: go to jump  (cmIF) */                        \
    X(Jump)                             /* go to jump  (cmELSE) */                                 \
    X(End)                              /* the last instruction */
#define FIELDLAB_ENUMERATOR(name) name,
    enum class Op : unsigned char { FIELDLAB_EXPRESSION_OPS(FIELDLAB_ENUMERATOR) };
#undef FIELDLAB_ENUMERATOR

    struct Instruction {
        Op op;
        int count = 0;            ///< number of arguments (CallFixed, CallMulti), from `first` in m_arguments
        int first = 0;
        int jump = 0;             ///< index of the next instruction when a jump is taken
        int output = -1;          ///< the result this instruction writes straight into out, or −1
        double *dst = nullptr;
        const double *a = nullptr, *b = nullptr, *c = nullptr;
        double k1 = 0, k2 = 0;
        mu::generic_callable_type fun{};
    };
    struct Builder;

    /// How many register variants op has (…A, …B just after it in Op): 2 for a binary operator, 1
    /// for an operation of one operand that may be a temporary, 0 otherwise.
    static int registerVariants(Op op);

    /// The arguments of a CallFixed or CallMulti instruction, copied side by side into m_gather.
    double *gather(const Instruction &in) const;

    std::vector<Instruction> m_code;
    /// The results no instruction writes into out (a variable, a constant, the value of a ?:):
    /// their index and where they are when the code has run.
    std::vector<std::pair<int, const double *>> m_copies;
    int m_resultCount = 0;
    int m_shared = 0;
    std::vector<const double *> m_arguments; ///< operands of the functions of several arguments
    std::unique_ptr<double[]> m_values;      ///< constants, then temporaries: never reallocated
    mutable std::vector<double> m_gather;    ///< scratch for the arguments of sum, min, max, avg
};

} // namespace fieldlab
