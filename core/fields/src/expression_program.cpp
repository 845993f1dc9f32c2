#include "expression_program.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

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
    program->m_code = std::move(b.code);
    for (std::size_t k = 0; k < program->m_code.size(); ++k) {
        Instruction &in = program->m_code[k];
        const Builder::Pending &p = b.operands[k];
        in.dst = p.dst.temporary >= 0 ? temporaries + p.dst.temporary : nullptr;
        in.a = resolve(p.a);
        in.b = resolve(p.b);
        in.c = resolve(p.c);
    }
    for (const Ref &r : b.arguments)
        program->m_arguments.push_back(resolve(r));
    for (const Ref &r : b.stack)
        program->m_results.push_back(resolve(r));
    program->m_gather.assign(std::size_t(b.gather), 0.0);
    return program;
}

void ExpressionProgram::evaluate(double *out) const
{
    const Instruction *const code = m_code.data();
    const std::size_t size = m_code.size();
    for (std::size_t pc = 0; pc < size; ++pc) {
        const Instruction &in = code[pc];
        switch (in.op) {
        case Op::Le: *in.dst = *in.a <= *in.b; continue;
        case Op::Ge: *in.dst = *in.a >= *in.b; continue;
        case Op::Ne: *in.dst = *in.a != *in.b; continue;
        case Op::Eq: *in.dst = *in.a == *in.b; continue;
        case Op::Lt: *in.dst = *in.a < *in.b; continue;
        case Op::Gt: *in.dst = *in.a > *in.b; continue;
        case Op::Add: *in.dst = *in.a + *in.b; continue;
        case Op::Sub: *in.dst = *in.a - *in.b; continue;
        case Op::Mul: *in.dst = *in.a * *in.b; continue;
        case Op::Div: *in.dst = *in.a / *in.b; continue;
        case Op::Pow: *in.dst = std::pow(*in.a, *in.b); continue; // muparser's MathImpl::Pow
        case Op::And: *in.dst = *in.a && *in.b; continue;
        case Op::Or: *in.dst = *in.a || *in.b; continue;
        case Op::MulAdd: *in.dst = *in.a * in.k1 + in.k2; continue;
        case Op::Square: {
            const double v = *in.a;
            *in.dst = v * v;
            continue;
        }
        case Op::Cube: {
            const double v = *in.a;
            *in.dst = v * v * v;
            continue;
        }
        case Op::Fourth: {
            const double v = *in.a;
            *in.dst = v * v * v * v;
            continue;
        }
        case Op::Negate: *in.dst = -*in.a; continue;
        case Op::Move: *in.dst = *in.a; continue;
        case Op::Call0: *in.dst = in.fun.call_fun<0>(); continue;
        case Op::Call1: *in.dst = in.fun.call_fun<1>(*in.a); continue;
        case Op::Call2: *in.dst = in.fun.call_fun<2>(*in.a, *in.b); continue;
        case Op::Call3: *in.dst = in.fun.call_fun<3>(*in.a, *in.b, *in.c); continue;
        case Op::CallFixed: {
            double *v = m_gather.data();
            for (int k = 0; k < in.count; ++k)
                v[k] = *m_arguments[std::size_t(in.first + k)];
            switch (in.count) {
            case 4: *in.dst = in.fun.call_fun<4>(v[0], v[1], v[2], v[3]); break;
            case 5: *in.dst = in.fun.call_fun<5>(v[0], v[1], v[2], v[3], v[4]); break;
            case 6: *in.dst = in.fun.call_fun<6>(v[0], v[1], v[2], v[3], v[4], v[5]); break;
            case 7: *in.dst = in.fun.call_fun<7>(v[0], v[1], v[2], v[3], v[4], v[5], v[6]); break;
            case 8: *in.dst = in.fun.call_fun<8>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]); break;
            case 9: *in.dst = in.fun.call_fun<9>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); break;
            default: *in.dst = in.fun.call_fun<10>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]); break;
            }
            continue;
        }
        case Op::CallMulti: {
            double *v = m_gather.data();
            for (int k = 0; k < in.count; ++k)
                v[k] = *m_arguments[std::size_t(in.first + k)];
            *in.dst = in.fun.call_multfun(v, in.count);
            continue;
        }
        case Op::JumpIfZero:
            if (*in.a == 0)
                pc = std::size_t(in.jump) - 1;
            continue;
        case Op::Jump: pc = std::size_t(in.jump) - 1; continue;
        }
    }
    for (const double *r : m_results)
        *out++ = *r;
}

} // namespace fieldlab
