#include "expression_program.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>

namespace fieldlab {

namespace {

/// The callbacks of muparser's unary minus and plus, read off the bytecode of "-a" and "+a" (they
/// are functions of muparser's library, known only through what it emits).
struct InfixAddresses {
    mu::erased_fun_type minus = nullptr, plus = nullptr;
};

mu::erased_fun_type infixCallback(const char *text)
{
    mu::Parser parser;
    double a = 0.5;
    parser.DefineVar("a", &a);
    parser.SetExpr(text);
    parser.Eval();
    const mu::ParserByteCode &bytecode = parser.GetByteCode();
    const mu::SToken *token = bytecode.GetBase();
    if (bytecode.GetSize() == 3 && token[0].Cmd == mu::cmVAR && token[1].Cmd == mu::cmFUNC &&
        token[1].Fun.argc == 1 && token[1].Fun.cb._pUserData == nullptr)
        return token[1].Fun.cb._pRawFun;
    return nullptr;
}

const InfixAddresses &infixAddresses()
{
    static const InfixAddresses addresses{infixCallback("-a"), infixCallback("+a")};
    return addresses;
}

} // namespace

/// Translates muparser's RPN by following its stack at translation time: a variable or a constant
/// pushes its address (no instruction), an operation pops its operands and pushes a temporary.
/// The temporary of stack depth d is always slot d, as in muparser's own stack, so an operand on
/// the stack is never overwritten while it waits.
struct ExpressionProgram::Builder {
    /// An operand while translating: an address outside the program, or a slot of m_values (a
    /// constant, or the temporary of a stack depth), resolved to an address at the end.
    struct Ref {
        const double *external;
        int constant;
        int temporary;
    };
    static constexpr Ref kNone{nullptr, -1, -1};
    struct Pending { // an instruction's operands, resolved once the value storage is sized
        Ref dst, a, b, c;
    };

    std::vector<Instruction> code;
    std::vector<Pending> operands;
    std::vector<Ref> arguments;
    std::vector<double> constants;
    std::vector<Ref> stack;
    std::vector<int> branches; // open ?: instructions, innermost last
    int depth = 0;             // largest stack depth
    int gather = 0;            // most arguments of one call

    Ref temporary(std::size_t depthIndex)
    {
        depth = std::max(depth, int(depthIndex) + 1);
        return Ref{nullptr, -1, int(depthIndex)};
    }

    Ref pop()
    {
        Ref r = stack.back();
        stack.pop_back();
        return r;
    }

    /// Appends an instruction with its destination and its one operand.
    void append(Instruction in, Ref dst, Ref a)
    {
        code.push_back(in);
        operands.push_back({dst, a, kNone, kNone});
    }

    /// Ends a branch of ?: by moving its value to the temporary of its depth, where both branches
    /// leave theirs; returns that temporary.
    Ref endBranch()
    {
        const Ref value = pop();
        const Ref slot = temporary(stack.size());
        append(Instruction{Op::Move}, slot, value);
        return slot;
    }

    /// Emits dst = op(a, b, c) into the temporary of the stack top (its operands already popped).
    void emit(Instruction in, Ref a = kNone, Ref b = kNone, Ref c = kNone)
    {
        const Ref dst = temporary(stack.size());
        code.push_back(in);
        operands.push_back({dst, a, b, c});
        stack.push_back(dst);
    }

    /// Computes each repeated value of a program without jumps once. muparser's bytecode computes
    /// a subexpression as often as the text writes it: in ((x + μ)² + y²)^1.5 written in two
    /// components, both powers twice. Two instructions are the same value when they apply the same
    /// operation (with the same constants k1, k2 and the same callback) to the same values; the
    /// second is then dropped and what read it reads the first. The result is the same double bit
    /// for bit, since an IEEE operation on the same operands rounds the same way, as does a
    /// function without side effects. Only muparser's own functions are known to have none (sin …
    /// max, those a new mu::Parser defines): a function a caller defines may count or draw random
    /// numbers whatever its bAllowOpt says (true by default), so it is called as often as written.
    ///
    /// Every kept instruction then writes a temporary of its own, in order, since a shared value
    /// must outlive the stack depth it was computed at.
    void shareRepeatedValues()
    {
        static const std::vector<std::uintptr_t> ownFunctions = [] {
            std::vector<std::uintptr_t> addresses;
            const mu::Parser defaults;
            for (const auto &[name, callback] : defaults.GetFunDef())
                if (callback.GetUserData() == nullptr)
                    addresses.push_back(reinterpret_cast<std::uintptr_t>(callback.GetAddr()));
            return addresses;
        }();
        const auto pureCall = [](const mu::generic_callable_type &fun) {
            const auto address = std::bit_cast<std::uintptr_t>(fun._pRawFun);
            return fun._pUserData == nullptr && std::find(ownFunctions.begin(), ownFunctions.end(), address) != ownFunctions.end();
        };
        std::vector<int> valueOfDepth(std::size_t(depth), -1); // the kept instruction each depth's temporary holds
        const auto canonical = [&valueOfDepth](Ref r) {
            return r.temporary >= 0 ? Ref{nullptr, -1, valueOfDepth[std::size_t(r.temporary)]} : r;
        };
        const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
        const auto keyOf = [&](std::vector<std::uint64_t> &key, const Ref &r) {
            if (r.external != nullptr)
                key.insert(key.end(), {1, std::bit_cast<std::uintptr_t>(r.external)});
            else if (r.constant >= 0)
                key.insert(key.end(), {2, bits(constants[std::size_t(r.constant)])});
            else
                key.insert(key.end(), {3, std::uint64_t(std::int64_t(r.temporary))});
        };
        std::map<std::vector<std::uint64_t>, int> kept; // an operation on its operands → its instruction
        std::vector<Instruction> keptCode;
        std::vector<Pending> keptOperands;
        for (std::size_t k = 0; k < code.size(); ++k) {
            const Instruction &in = code[k];
            Pending p = operands[k];
            p.a = canonical(p.a);
            p.b = canonical(p.b);
            p.c = canonical(p.c);
            const bool call = in.op >= Op::Call0 && in.op <= Op::CallMulti;
            std::vector<std::uint64_t> key{std::uint64_t(in.op), bits(in.k1), bits(in.k2),
                                           std::bit_cast<std::uintptr_t>(in.fun._pRawFun),
                                           std::bit_cast<std::uintptr_t>(in.fun._pUserData), std::uint64_t(in.count)};
            keyOf(key, p.a);
            keyOf(key, p.b);
            keyOf(key, p.c);
            for (int j = 0; j < in.count; ++j) { // CallFixed, CallMulti: the gathered arguments
                Ref &argument = arguments[std::size_t(in.first + j)];
                argument = canonical(argument);
                keyOf(key, argument);
            }
            const int id = int(keptCode.size());
            if (!call || pureCall(in.fun)) {
                const auto [where, inserted] = kept.try_emplace(std::move(key), id);
                if (!inserted) {
                    valueOfDepth[std::size_t(p.dst.temporary)] = where->second;
                    continue;
                }
            }
            valueOfDepth[std::size_t(p.dst.temporary)] = id;
            p.dst = Ref{nullptr, -1, id};
            keptCode.push_back(in);
            keptOperands.push_back(p);
        }
        for (Ref &r : stack)
            r = canonical(r);
        code = std::move(keptCode);
        operands = std::move(keptOperands);
        depth = int(code.size());
    }
};

std::unique_ptr<ExpressionProgram> ExpressionProgram::translate(const mu::Parser &parser, int results)
{
    const mu::ParserByteCode &bytecode = parser.GetByteCode();
    if (bytecode.GetSize() == 0)
        return nullptr;
    Builder b;
    using Ref = Builder::Ref;
    constexpr Ref kNone = Builder::kNone;
    const auto underflow = [&b](std::size_t needed) { return b.stack.size() < needed; };
    const InfixAddresses &infix = infixAddresses();

    for (const mu::SToken *token = bytecode.GetBase(); token->Cmd != mu::cmEND; ++token) {
        Instruction in;
        switch (token->Cmd) {
        case mu::cmLE: in.op = Op::Le; break;
        case mu::cmGE: in.op = Op::Ge; break;
        case mu::cmNEQ: in.op = Op::Ne; break;
        case mu::cmEQ: in.op = Op::Eq; break;
        case mu::cmLT: in.op = Op::Lt; break;
        case mu::cmGT: in.op = Op::Gt; break;
        case mu::cmADD: in.op = Op::Add; break;
        case mu::cmSUB: in.op = Op::Sub; break;
        case mu::cmMUL: in.op = Op::Mul; break;
        case mu::cmDIV: in.op = Op::Div; break;
        case mu::cmPOW: in.op = Op::Pow; break;
        case mu::cmLAND: in.op = Op::And; break;
        case mu::cmLOR: in.op = Op::Or; break;
        case mu::cmVAR:
            b.stack.push_back(Ref{token->Val.ptr, -1, -1});
            continue;
        case mu::cmVAL:
            b.constants.push_back(token->Val.data2);
            b.stack.push_back(Ref{nullptr, int(b.constants.size()) - 1, -1});
            continue;
        case mu::cmVARMUL:
        case mu::cmVARPOW2:
        case mu::cmVARPOW3:
        case mu::cmVARPOW4: {
            in.op = token->Cmd == mu::cmVARMUL    ? Op::MulAdd
                    : token->Cmd == mu::cmVARPOW2 ? Op::Square
                    : token->Cmd == mu::cmVARPOW3 ? Op::Cube
                                                  : Op::Fourth;
            in.k1 = token->Val.data;
            in.k2 = token->Val.data2;
            b.emit(in, Ref{token->Val.ptr, -1, -1});
            continue;
        }
        case mu::cmIF: {
            if (underflow(1))
                return nullptr;
            in.op = Op::JumpIfZero;
            b.append(in, kNone, b.pop());
            b.branches.push_back(int(b.code.size()) - 1);
            continue;
        }
        case mu::cmELSE: {
            // The branch taken leaves its value in the temporary of its depth; the other jumps here.
            if (underflow(1) || b.branches.empty())
                return nullptr;
            b.endBranch();
            b.append(Instruction{Op::Jump}, kNone, kNone);
            b.code[std::size_t(b.branches.back())].jump = int(b.code.size());
            b.branches.back() = int(b.code.size()) - 1;
            continue;
        }
        case mu::cmENDIF: {
            if (underflow(1) || b.branches.empty())
                return nullptr;
            const Ref slot = b.endBranch();
            b.code[std::size_t(b.branches.back())].jump = int(b.code.size());
            b.branches.pop_back();
            b.stack.push_back(slot);
            continue;
        }
        case mu::cmFUNC: {
            const int argc = token->Fun.argc;
            in.fun = token->Fun.cb;
            const std::size_t count = std::size_t(argc >= 0 ? argc : -argc);
            if (argc > 10 || underflow(count))
                return nullptr;
            const mu::erased_fun_type raw = token->Fun.cb._pRawFun;
            if (argc == 1 && token->Fun.cb._pUserData == nullptr && raw != nullptr &&
                (raw == infix.minus || raw == infix.plus)) {
                in.op = raw == infix.minus ? Op::Negate : Op::Move;
                b.emit(in, b.pop());
                continue;
            }
            if (argc == 0) {
                in.op = Op::Call0;
                b.emit(in);
            } else if (argc == 1) {
                in.op = Op::Call1;
                b.emit(in, b.pop());
            } else if (argc == 2) {
                const Ref y = b.pop(), x = b.pop();
                in.op = Op::Call2;
                b.emit(in, x, y);
            } else if (argc == 3) {
                const Ref z = b.pop(), y = b.pop(), x = b.pop();
                in.op = Op::Call3;
                b.emit(in, x, y, z);
            } else {
                in.op = argc > 0 ? Op::CallFixed : Op::CallMulti;
                in.count = int(count);
                in.first = int(b.arguments.size());
                b.arguments.insert(b.arguments.end(), b.stack.end() - std::ptrdiff_t(count), b.stack.end());
                b.stack.resize(b.stack.size() - count);
                b.gather = std::max(b.gather, int(count));
                b.emit(in);
            }
            continue;
        }
        default:
            return nullptr; // string and bulk functions, assignments: muparser keeps the field
        }
        // A binary operator.
        if (underflow(2))
            return nullptr;
        const Ref right = b.pop(), left = b.pop();
        b.emit(in, left, right);
    }
    if (!b.branches.empty() || int(b.stack.size()) != results)
        return nullptr;
    // Without jumps every instruction runs on every evaluation, so a value computed once serves
    // wherever it is written again.
    const bool straight = std::none_of(b.code.begin(), b.code.end(),
                                       [](const Instruction &in) { return in.op == Op::Jump || in.op == Op::JumpIfZero; });
    const std::size_t written = b.code.size();
    if (straight)
        b.shareRepeatedValues();
    const int shared = int(written - b.code.size());

    std::unique_ptr<ExpressionProgram> program(new ExpressionProgram);
    program->m_values = std::make_unique<double[]>(b.constants.size() + std::size_t(b.depth));
    double *const values = program->m_values.get();
    std::copy(b.constants.begin(), b.constants.end(), values);
    double *const temporaries = values + b.constants.size();
    const auto resolve = [&](const Ref &r) -> const double * {
        if (r.external != nullptr)
            return r.external;
        if (r.constant >= 0)
            return values + r.constant;
        if (r.temporary >= 0)
            return temporaries + r.temporary;
        return nullptr;
    };
    b.code.push_back(Instruction{Op::End});
    b.operands.push_back({kNone, kNone, kNone, kNone});
    program->m_code = std::move(b.code);
    std::vector<bool> target(program->m_code.size() + 1, false); // where a jump lands
    for (const Instruction &in : program->m_code)
        if (in.op == Op::Jump || in.op == Op::JumpIfZero)
            target[std::size_t(in.jump)] = true;
    for (std::size_t k = 0; k < program->m_code.size(); ++k) {
        Instruction &in = program->m_code[k];
        const Builder::Pending &p = b.operands[k];
        in.dst = p.dst.temporary >= 0 ? temporaries + p.dst.temporary : nullptr;
        in.a = resolve(p.a);
        in.b = resolve(p.b);
        in.c = resolve(p.c);
        // The previous instruction's result is still in the register when nothing jumps here.
        const Builder::Pending *previous = k > 0 && !target[k] ? &b.operands[k - 1] : nullptr;
        const auto justComputed = [previous](const Ref &r) {
            return previous != nullptr && r.temporary >= 0 && previous->dst.temporary == r.temporary;
        };
        const int variants = registerVariants(in.op);
        if (variants >= 1 && justComputed(p.a))
            in.op = Op(int(in.op) + 1);
        else if (variants == 2 && justComputed(p.b))
            in.op = Op(int(in.op) + 2);
    }
    for (const Ref &r : b.arguments)
        program->m_arguments.push_back(resolve(r));
    // Without jumps the instruction computing a result writes it into out instead of its
    // temporary, unless something else reads that temporary: a later instruction (a shared
    // value), or another result (two components the same value).
    program->m_resultCount = results;
    program->m_shared = shared;
    std::vector<int> readers(std::size_t(b.depth), 0); // per temporary: instructions and results reading it
    const auto read = [&readers](const Ref &r) {
        if (r.temporary >= 0)
            ++readers[std::size_t(r.temporary)];
    };
    if (straight) {
        for (const Builder::Pending &p : b.operands) {
            read(p.a);
            read(p.b);
            read(p.c);
        }
        for (const Ref &r : b.arguments)
            read(r);
        for (const Ref &r : b.stack)
            read(r);
    }
    for (std::size_t k = 0; k < b.stack.size(); ++k) {
        const Ref &r = b.stack[k];
        int writer = -1;
        for (std::size_t j = 0; straight && r.temporary >= 0 && readers[std::size_t(r.temporary)] == 1 &&
                                j < b.operands.size();
             ++j)
            if (b.operands[j].dst.temporary == r.temporary)
                writer = int(j);
        if (writer >= 0)
            program->m_code[std::size_t(writer)].output = int(k);
        else
            program->m_copies.emplace_back(int(k), resolve(r));
    }
    program->m_gather.assign(std::size_t(b.gather), 0.0);
    return program;
}

int ExpressionProgram::registerVariants(Op op)
{
    if (int(op) <= int(Op::OrB))
        return int(op) % 3 == 0 ? 2 : 0;
    return op == Op::Negate || op == Op::Move || op == Op::Call1 || op == Op::JumpIfZero ? 1 : 0;
}

// Threaded dispatch (a GNU extension GCC and Clang share): each handler jumps to the next one
// through the table itself, so every operation has its own indirect jump and the processor
// predicts a program's sequence of operations; one switch in a loop shares a single jump among
// all of them and mispredicts most of a field such as Robertson's (13 instructions of 8 kinds).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"

// GCC would otherwise merge the handlers' identical tails into one shared jump again.
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-crossjumping", "no-gcse")))
#endif
void ExpressionProgram::evaluate(double *out) const
{
#define FIELDLAB_LABEL(name) &&op_##name,
    static const void *const handlers[] = {FIELDLAB_EXPRESSION_OPS(FIELDLAB_LABEL)};
#undef FIELDLAB_LABEL
    static_assert(std::size(handlers) == std::size_t(Op::End) + 1);

    const Instruction *const code = m_code.data();
    const Instruction *in = code;
    double value = 0; // the last instruction's result, kept in a register

// Stores the result (into out when it is one of the program's results) and goes on.
#define FIELDLAB_NEXT                                                                              \
    do {                                                                                           \
        *(in->output >= 0 ? out + in->output : in->dst) = value;                                   \
        ++in;                                                                                      \
        goto *handlers[std::size_t(in->op)];                                                       \
    } while (0)
#define FIELDLAB_GO(index)                                                                         \
    do {                                                                                           \
        in = code + (index);                                                                       \
        goto *handlers[std::size_t(in->op)];                                                       \
    } while (0)
// The three forms of a binary operator: both operands loaded, the first or the second from the
// register (the previous instruction's result).
#define FIELDLAB_BINARY(name, expression)                                                          \
    op_##name : {                                                                                  \
        const double a = *in->a, b = *in->b;                                                       \
        value = (expression);                                                                      \
    }                                                                                              \
    FIELDLAB_NEXT;                                                                                 \
    op_##name##A : {                                                                               \
        const double a = value, b = *in->b;                                                        \
        value = (expression);                                                                      \
    }                                                                                              \
    FIELDLAB_NEXT;                                                                                 \
    op_##name##B : {                                                                               \
        const double a = *in->a, b = value;                                                        \
        value = (expression);                                                                      \
    }                                                                                              \
    FIELDLAB_NEXT;

    goto *handlers[std::size_t(in->op)];
    FIELDLAB_BINARY(Le, a <= b)
    FIELDLAB_BINARY(Ge, a >= b)
    FIELDLAB_BINARY(Ne, a != b)
    FIELDLAB_BINARY(Eq, a == b)
    FIELDLAB_BINARY(Lt, a < b)
    FIELDLAB_BINARY(Gt, a > b)
    FIELDLAB_BINARY(Add, a + b)
    FIELDLAB_BINARY(Sub, a - b)
    FIELDLAB_BINARY(Mul, a * b)
    FIELDLAB_BINARY(Div, a / b)
    FIELDLAB_BINARY(Pow, std::pow(a, b)) // muparser's MathImpl::Pow
    FIELDLAB_BINARY(And, a && b)
    FIELDLAB_BINARY(Or, a || b)
op_MulAdd:
    value = *in->a * in->k1 + in->k2;
    FIELDLAB_NEXT;
op_Square : {
    const double v = *in->a;
    value = v * v;
}
    FIELDLAB_NEXT;
op_Cube : {
    const double v = *in->a;
    value = v * v * v;
}
    FIELDLAB_NEXT;
op_Fourth : {
    const double v = *in->a;
    value = v * v * v * v;
}
    FIELDLAB_NEXT;
op_Negate:
    value = -*in->a;
    FIELDLAB_NEXT;
op_NegateA:
    value = -value;
    FIELDLAB_NEXT;
op_Move:
    value = *in->a;
    FIELDLAB_NEXT;
op_MoveA:
    FIELDLAB_NEXT;
op_Call0:
    value = in->fun.call_fun<0>();
    FIELDLAB_NEXT;
op_Call1:
    value = in->fun.call_fun<1>(*in->a);
    FIELDLAB_NEXT;
op_Call1A:
    value = in->fun.call_fun<1>(value);
    FIELDLAB_NEXT;
op_Call2:
    value = in->fun.call_fun<2>(*in->a, *in->b);
    FIELDLAB_NEXT;
op_Call3:
    value = in->fun.call_fun<3>(*in->a, *in->b, *in->c);
    FIELDLAB_NEXT;
op_CallFixed : {
    double *v = gather(*in);
    switch (in->count) {
    case 4: value = in->fun.call_fun<4>(v[0], v[1], v[2], v[3]); break;
    case 5: value = in->fun.call_fun<5>(v[0], v[1], v[2], v[3], v[4]); break;
    case 6: value = in->fun.call_fun<6>(v[0], v[1], v[2], v[3], v[4], v[5]); break;
    case 7: value = in->fun.call_fun<7>(v[0], v[1], v[2], v[3], v[4], v[5], v[6]); break;
    case 8: value = in->fun.call_fun<8>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]); break;
    case 9: value = in->fun.call_fun<9>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); break;
    default: value = in->fun.call_fun<10>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]); break;
    }
}
    FIELDLAB_NEXT;
op_CallMulti:
    value = in->fun.call_multfun(gather(*in), in->count);
    FIELDLAB_NEXT;
op_JumpIfZero:
    if (*in->a == 0)
        FIELDLAB_GO(in->jump);
    FIELDLAB_GO(in - code + 1);
op_JumpIfZeroA:
    if (value == 0)
        FIELDLAB_GO(in->jump);
    FIELDLAB_GO(in - code + 1);
op_Jump:
    FIELDLAB_GO(in->jump);
op_End:
    for (const auto &[k, where] : m_copies)
        out[k] = *where;
#undef FIELDLAB_NEXT
#undef FIELDLAB_GO
}

#pragma GCC diagnostic pop

double *ExpressionProgram::gather(const Instruction &in) const
{
    double *v = m_gather.data();
    for (int k = 0; k < in.count; ++k)
        v[k] = *m_arguments[std::size_t(in.first + k)];
    return v;
}

#undef FIELDLAB_BINARY

} // namespace fieldlab
