#include "fieldlab/expression_system.h"

#include "expression_program.h"
#include "program_steps.h"
#include "fieldlab/expression_names.h"
#include "fieldlab/symbolic_jacobian.h"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

namespace fieldlab {

ExpressionError::ExpressionError(int component, int position, const std::string &message)
    : std::runtime_error(position >= 0 ? message + " at " + std::to_string(position) : message),
      m_component(component), m_position(position), m_reason(message)
{
}

std::vector<std::string> splitComponents(const std::string &text)
{
    std::vector<std::string> parts;
    std::string current;
    int depth = 0;
    for (char c : text) {
        if (c == '(')
            ++depth;
        else if (c == ')')
            depth = std::max(0, depth - 1);
        if (c == ',' && depth == 0) {
            parts.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    parts.push_back(current);
    return parts;
}

namespace {

bool isBlank(const std::string &s)
{
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

/// A character an expression may not hold, and where: a control character but the tab (a JSON "\u0000"
/// would end muparser's C string there and silently drop the rest), or an assignment: muparser
/// evaluates `x = 5`, `x += 1` and writes the variable, so that `x=5, x` or `(t=t+1)*0 + t`
/// would change the state or the time the next component reads. An expression only reads.
struct ImpureText {
    int position;
    std::string reason;
};

std::optional<ImpureText> findImpureText(const std::string &text)
{
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 && c != '\t') || c == 0x7f) { // a tab is blank space, as for muparser
            char code[16];
            std::snprintf(code, sizeof code, "U+%04X", unsigned(c));
            return ImpureText{int(i), std::string("control character ") + code + " is not allowed"};
        }
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '=')
            continue;
        if (i + 1 < text.size() && text[i + 1] == '=') { // ==, a comparison
            ++i;
            continue;
        }
        const char before = i > 0 ? text[i - 1] : '\0';
        if (before == '<' || before == '>' || before == '!')
            continue; // <=, >=, !=
        if (before == '+' || before == '-' || before == '*' || before == '/')
            return ImpureText{int(i - 1), std::string("assignment '") + before +
                                              "=' is not allowed: an expression only reads its variables"};
        return ImpureText{int(i), "assignment '=' is not allowed: an expression only reads its variables "
                                  "(for a comparison write '==')"};
    }
    return std::nullopt;
}

/// muparser's error, in the words a teacher reads.
std::string explain(const mu::ParserError &e, const std::string &expression)
{
    const std::string token = e.GetToken();
    switch (e.GetCode()) {
    case mu::ecUNASSIGNABLE_TOKEN: {
        const std::size_t after = std::size_t(std::max(0, e.GetPos())) + token.size();
        std::size_t i = after;
        while (i < expression.size() && std::isspace(static_cast<unsigned char>(expression[i])))
            ++i;
        if (i < expression.size() && expression[i] == '(')
            return "unknown function '" + token + "'";
        if (!token.empty() && isExpressionName(token))
            return "unknown variable '" + token + "'";
        return "unexpected character '" + token + "'";
    }
    case mu::ecUNEXPECTED_EOF: return "unexpected end of expression";
    case mu::ecMISSING_PARENS: return "missing closing parenthesis";
    case mu::ecUNEXPECTED_PARENS: return "unexpected parenthesis";
    case mu::ecUNEXPECTED_OPERATOR: return "unexpected operator '" + token + "'";
    case mu::ecUNEXPECTED_ARG_SEP: return "unexpected comma";
    case mu::ecUNEXPECTED_VAL: return "unexpected number '" + token + "'";
    case mu::ecUNEXPECTED_VAR: return "unexpected variable '" + token + "'";
    case mu::ecUNEXPECTED_FUN: return "unexpected function '" + token + "'";
    case mu::ecTOO_MANY_PARAMS: return "too many arguments for '" + token + "'";
    case mu::ecTOO_FEW_PARAMS: return "too few arguments for '" + token + "'";
    case mu::ecMISSING_ELSE_CLAUSE: return "'?' without its ':' part";
    case mu::ecMISPLACED_COLON: return "misplaced ':'";
    case mu::ecEXPRESSION_TOO_LONG: return "expression too long";
    case mu::ecINVALID_CHARACTERS_FOUND: return "invalid (non-printable) characters";
    default: break;
    }
    std::string message = e.GetMsg();
    const std::size_t cut = message.find(" at position");
    if (cut != std::string::npos)
        message.resize(cut);
    if (!message.empty())
        message[0] = char(std::tolower(static_cast<unsigned char>(message[0])));
    return message;
}

/// Longest text handed to one muparser parser: muparser refuses more than MaxLenExpression
/// (20,000 characters), so a long list of expressions is split over several parsers.
constexpr std::size_t kBatchLength = 19000;

/// Several expressions evaluated in as few muparser calls as their length allows: muparser
/// evaluates a comma-separated list in one call and returns every value at once. Each parser's
/// bytecode is then translated into an ExpressionProgram, which evaluates the same numbers faster;
/// a parser whose bytecode the translator does not know stays evaluated by muparser.
class ExpressionBatch {
public:
    /// Parses texts (each at most kBatchLength long) with the names bind defines; throws
    /// mu::ParserError as muparser does.
    template <class Bind> void set(const std::vector<std::string> &texts, Bind bind)
    {
        m_parsers.clear();
        m_programs.clear();
        m_counts.clear();
        m_size = texts.size();
        std::string joined;
        int count = 0;
        const auto flush = [&] {
            if (count == 0)
                return;
            auto parser = std::make_unique<mu::Parser>();
            bind(*parser);
            parser->SetExpr(joined);
            int results = 0;
            parser->Eval(results);
            if (results != count)
                throw mu::ParserError("a comma at the top level of a component");
            m_programs.push_back(ExpressionProgram::translate(*parser, count));
            m_parsers.push_back(std::move(parser));
            m_counts.push_back(count);
            joined.clear();
            count = 0;
        };
        for (const std::string &text : texts) {
            if (count > 0 && joined.size() + 1 + text.size() > kBatchLength)
                flush();
            joined += (count ? "," : "") + text;
            ++count;
        }
        flush();
    }

    /// Writes the size() values at out.
    void evaluate(double *out) const
    {
        for (std::size_t p = 0; p < m_parsers.size(); ++p) {
            if (m_programs[p]) {
                m_programs[p]->evaluate(out);
            } else {
                int count = 0;
                const double *values = m_parsers[p]->Eval(count);
                std::copy(values, values + m_counts[p], out);
            }
            out += m_counts[p];
        }
    }

    /// Writes the size() values at out as muparser evaluates them, never through a program.
    void evaluateWithParser(double *out) const
    {
        for (std::size_t p = 0; p < m_parsers.size(); ++p) {
            int count = 0;
            const double *values = m_parsers[p]->Eval(count);
            out = std::copy(values, values + m_counts[p], out);
        }
    }

    /// True when every expression is evaluated by an ExpressionProgram.
    bool translated() const
    {
        return std::all_of(m_programs.begin(), m_programs.end(), [](const auto &p) { return p != nullptr; });
    }

    /// The operations of the programs together, or −1 when muparser evaluates a part.
    int operations() const
    {
        int count = 0;
        for (const auto &program : m_programs) {
            if (!program)
                return -1;
            count += program->operations();
        }
        return count;
    }

    /// The one program evaluating the whole batch, or null (several parsers, or one muparser keeps).
    const ExpressionProgram *single() const { return m_programs.size() == 1 ? m_programs[0].get() : nullptr; }

    std::size_t size() const { return m_size; }

private:
    std::vector<std::unique_ptr<mu::Parser>> m_parsers;
    std::vector<std::unique_ptr<ExpressionProgram>> m_programs; ///< null where muparser evaluates
    std::vector<int> m_counts;
    std::size_t m_size = 0;
};

/// Whether a and b are the same value of a field, up to the rounding of two ways of writing it.
bool sameValue(double a, double b)
{
    return std::abs(a - b) <= 1e-8 * std::max({1.0, std::abs(a), std::abs(b)});
}

} // namespace

struct ExpressionSystem::Impl {
    ExpressionDef def;
    int n = 0;
    // Storage the parsers read through DefineVar; mutable because evaluation is logically const.
    mutable std::vector<double> state;
    mutable double time = 0;
    mutable std::vector<double> initial;
    mutable double initialTime = 0;
    ExpressionBatch field;
    const ExpressionProgram *fieldProgram = nullptr; // field.single(): f without the batch's loop
    std::unique_ptr<StepKernel> steps; // fieldProgram's compiled steps (program_steps.h), bound to state and time
    ExpressionBatch exact;
    bool hasExact = false;
    // The symbolic Jacobian: its nonzero entries, at row·n + column, evaluated as one batch.
    std::shared_ptr<const SymbolicJacobian> symbolic;
    std::string jacobianProblem;
    std::vector<int> jacobianIndex;
    std::vector<int> jacobianRows, jacobianColumns; // of each entry of jacobianIndex
    ExpressionBatch jacobian;
    bool keepsNonNegative = false;
    bool autonomous = false;
    std::optional<SecondOrderStructure> secondOrder; // declared and checked
    mutable std::vector<double> jacobianValues;

    /// Puts (t, x) where the parsers and programs read the state (bound by pointer).
    void load(double t, const Vector &x) const
    {
        for (int i = 0; i < n; ++i) // not std::copy: a call to memmove costs more than a field of 2
            state[std::size_t(i)] = x[i];
        time = t;
    }

    void bindField(mu::Parser &p) const
    {
        for (int i = 0; i < n; ++i)
            p.DefineVar(def.variables[std::size_t(i)], &state[std::size_t(i)]);
        p.DefineVar("t", &time);
        for (const auto &[name, value] : def.parameters)
            p.DefineConst(name, value);
    }

    void bindExact(mu::Parser &p) const
    {
        p.DefineVar("t", &time);
        p.DefineVar("t0", &initialTime);
        for (int i = 0; i < n; ++i)
            p.DefineVar(def.variables[std::size_t(i)] + "0", &initial[std::size_t(i)]);
        for (const auto &[name, value] : def.parameters)
            p.DefineConst(name, value);
    }

    /// Parses each component on its own so that an error names its component and position.
    void checkComponents(const std::vector<std::string> &rhs, bool forExact) const
    {
        for (std::size_t i = 0; i < rhs.size(); ++i) {
            const std::string &text = rhs[i];
            const int component = int(i);
            if (const auto impure = findImpureText(text))
                throw ExpressionError(component, impure->position, impure->reason);
            if (isBlank(text))
                throw ExpressionError(component, -1, "is empty");
            if (text.size() > kMaxExpressionLength)
                throw ExpressionError(component, -1,
                                      "is " + std::to_string(text.size()) + " characters long (at most " +
                                          std::to_string(kMaxExpressionLength) + ")");
            mu::Parser p;
            forExact ? bindExact(p) : bindField(p);
            try {
                p.SetExpr(text);
                p.Eval();
            } catch (const mu::ParserError &e) {
                // muparser parses the text with a space appended, so an error found at the end
                // ("x +", "sin(x") reports size() + 1: past the user's text. Point at its end.
                const int position = std::min(e.GetPos(), int(text.size()));
                throw ExpressionError(component, position, explain(e, text));
            }
            if (p.GetNumResults() != 1)
                throw ExpressionError(component, -1, "has a comma at the top level: one value per component");
        }
    }

    void build()
    {
        n = int(def.variables.size());
        if (n == 0)
            throw ExpressionError(-1, -1, "the field needs at least one variable");
        if (std::size_t(n) > kMaxExpressionComponents)
            throw ExpressionError(-1, -1, "too many variables: " + std::to_string(n) + " (at most " +
                                              std::to_string(kMaxExpressionComponents) + ")");
        std::set<std::string> names{"t"};
        // muparser's own constants (_pi, _e): defining a variable of that name throws its
        // ParserError, which is no std::exception (a scene with the variable "_e" aborted the
        // program), and a parameter of that name would be shadowed.
        const mu::Parser builtins;
        const auto isConstant = [&builtins](const std::string &name) { return builtins.GetConst().count(name) != 0; };
        for (const std::string &v : def.variables) {
            if (!isExpressionName(v))
                throw ExpressionError(-1, -1, "variable name '" + v + "' is not a valid name");
            if (isConstant(v))
                throw ExpressionError(-1, -1, "variable name '" + v + "' is a built-in constant");
            if (!names.insert(v).second)
                throw ExpressionError(-1, -1, "variable name '" + v + "' is used twice (or is 't')");
        }
        for (const auto &[name, value] : def.parameters) {
            if (!isExpressionName(name))
                throw ExpressionError(-1, -1, "parameter name '" + name + "' is not a valid name");
            if (isConstant(name))
                throw ExpressionError(-1, -1, "parameter name '" + name + "' is a built-in constant");
            if (!names.insert(name).second)
                throw ExpressionError(-1, -1, "parameter '" + name + "' has the name of a variable");
            if (!std::isfinite(value))
                throw ExpressionError(-1, -1, "parameter '" + name + "' must be a finite number");
        }
        if (def.rhs.size() != def.variables.size())
            throw ExpressionError(-1, -1, "the field has " + std::to_string(def.rhs.size()) +
                                              " components for " + std::to_string(n) + " variables");
        state.assign(std::size_t(n), 0.0); // the storage checkComponents' parsers read
        initial.assign(std::size_t(n), 0.0);
        checkComponents(def.rhs, false);

        hasExact = !def.exact.empty();
        if (hasExact) {
            if (def.exact.size() != def.variables.size())
                throw ExpressionError(-1, -1, "the exact solution has " + std::to_string(def.exact.size()) +
                                                  " components for " + std::to_string(n) + " variables");
            for (const std::string &v : def.variables)
                if (names.count(v + "0") != 0 || v + "0" == "t0")
                    throw ExpressionError(-1, -1, "initial value name '" + v + "0' clashes with another name");
            try {
                checkComponents(def.exact, true);
            } catch (const ExpressionError &e) {
                throw ExpressionError(e.component(), e.position(), "exact solution: " + e.reason());
            }
        }
        compile();
        differentiate();
        keepsNonNegative = keepsNonNegativeOrthant(def.rhs, def.variables, def.parameters);
        autonomous = !formulaUsesTime(def.rhs);
        if (def.secondOrder) {
            SecondOrderCheck check = checkSecondOrder(def.rhs, def.variables);
            if (!check.structure)
                throw ExpressionError(check.component, -1, "second_order: " + check.problem);
            secondOrder = check.structure;
        }
    }

    /// Parses what build() validated (and a clone copies): the field, the exact solution, the
    /// symbolic Jacobian's entries.
    void compile()
    {
        n = int(def.variables.size());
        hasExact = !def.exact.empty();
        state.resize(std::size_t(n)); // parsers keep pointers into these: never reallocated after this
        initial.resize(std::size_t(n));
        field.set(def.rhs, [this](mu::Parser &p) { bindField(p); });
        fieldProgram = field.single();
        steps = fieldProgram != nullptr ? programSteps(n, state.data(), &time, *fieldProgram) : nullptr;
        if (hasExact)
            exact.set(def.exact, [this](mu::Parser &p) { bindExact(p); });
        compileJacobian();
    }

    void compileJacobian()
    {
        if (!symbolic)
            return;
        std::vector<std::string> texts;
        jacobianRows.clear();
        jacobianColumns.clear();
        for (int k : jacobianIndex) {
            texts.push_back(symbolic->entries[std::size_t(k)]);
            jacobianRows.push_back(k / n); // once here, not two integer divisions per entry and call
            jacobianColumns.push_back(k % n);
        }
        jacobian.set(texts, [this](mu::Parser &p) { bindField(p); });
        jacobianValues.assign(texts.size(), 0.0);
    }

    /// The symbolic Jacobian, kept only if the symbolic form of f reads back as the same field:
    /// at three states its values must match the typed text's (a check of the reader's grammar
    /// against muparser's), and every derivative must parse.
    void differentiate()
    {
        SymbolicJacobianResult result = differentiateField(def.rhs, def.variables);
        if (!result.jacobian) {
            jacobianProblem = result.problem;
            return;
        }
        try {
            ExpressionBatch reprinted;
            reprinted.set(result.jacobian->field, [this](mu::Parser &p) { bindField(p); });
            static const double samples[] = {0.73, -1.31, 2.17, -0.41, 1.93, -2.63, 0.29};
            std::vector<double> typed(static_cast<std::size_t>(n)), symbolicValues(static_cast<std::size_t>(n));
            for (int k = 0; k < 3; ++k) {
                for (int i = 0; i < n; ++i)
                    state[std::size_t(i)] = samples[std::size_t(i + 3 * k) % 7];
                time = samples[std::size_t(2 * k + 1) % 7];
                field.evaluate(typed.data());
                reprinted.evaluate(symbolicValues.data());
                for (int i = 0; i < n; ++i) {
                    const double a = typed[std::size_t(i)], b = symbolicValues[std::size_t(i)];
                    if (std::isfinite(a) && std::isfinite(b) && !sameValue(a, b)) {
                        jacobianProblem = "the symbolic form of component " + std::to_string(i + 1) +
                                          " does not evaluate as the typed text";
                        return;
                    }
                }
            }
            symbolic = result.jacobian;
            jacobianIndex.clear();
            for (int k = 0; k < n * n; ++k)
                if (symbolic->entries[std::size_t(k)] != "0")
                    jacobianIndex.push_back(k);
            compileJacobian();
        } catch (const mu::ParserError &e) {
            symbolic.reset();
            jacobianIndex.clear();
            jacobianProblem = "a derivative does not parse: " + e.GetMsg();
        }
    }
};

ExpressionSystem::ExpressionSystem(const ExpressionDef &def) : m_impl(std::make_unique<Impl>())
{
    m_impl->def = def;
    try {
        m_impl->build();
    } catch (const mu::ParserError &e) {
        // Every known case is refused above with its own words; this keeps an unforeseen one an
        // answer (ParserError is not a std::exception: uncaught, it ends the program).
        throw ExpressionError(-1, -1, "refused by the parser: " + e.GetMsg());
    }
}

ExpressionSystem::ExpressionSystem(const Impl &validated) : m_impl(std::make_unique<Impl>())
{
    m_impl->def = validated.def;
    m_impl->symbolic = validated.symbolic;
    m_impl->jacobianProblem = validated.jacobianProblem;
    m_impl->jacobianIndex = validated.jacobianIndex;
    m_impl->keepsNonNegative = validated.keepsNonNegative;
    m_impl->autonomous = validated.autonomous;
    m_impl->secondOrder = validated.secondOrder;
    m_impl->compile();
}

ExpressionSystem::~ExpressionSystem() = default;

int ExpressionSystem::dimension() const { return m_impl->n; }

void ExpressionSystem::evaluate(double t, const Vector &x, Vector &dxdt) const
{
    const Impl &d = *m_impl;
    d.load(t, x);
    if (d.fieldProgram != nullptr)
        d.fieldProgram->evaluate(dxdt.data());
    else
        d.field.evaluate(dxdt.data());
}

const StepKernel *ExpressionSystem::stepKernel() const { return m_impl->steps.get(); }

bool ExpressionSystem::evaluatedByProgram() const
{
    const Impl &d = *m_impl;
    return d.field.translated() && (!d.hasExact || d.exact.translated()) && (!d.symbolic || d.jacobian.translated());
}

int ExpressionSystem::fieldOperations() const
{
    return m_impl->field.operations();
}

void ExpressionSystem::evaluateByParser(double t, const Vector &x, Vector &dxdt) const
{
    const Impl &d = *m_impl;
    d.load(t, x);
    d.field.evaluateWithParser(dxdt.data());
}

bool ExpressionSystem::hasJacobian() const { return m_impl->symbolic != nullptr; }

void ExpressionSystem::jacobian(double t, const Vector &x, Matrix &J) const
{
    const Impl &d = *m_impl;
    d.load(t, x);
    d.jacobian.evaluate(d.jacobianValues.data());
    J.setZero();
    for (std::size_t k = 0; k < d.jacobianIndex.size(); ++k)
        J(d.jacobianRows[k], d.jacobianColumns[k]) = d.jacobianValues[k];
}

bool ExpressionSystem::keepsNonNegative() const { return m_impl->keepsNonNegative; }

bool ExpressionSystem::isAutonomous() const { return m_impl->autonomous; }

std::optional<SecondOrderStructure> ExpressionSystem::secondOrderStructure() const { return m_impl->secondOrder; }

const SymbolicJacobian *ExpressionSystem::symbolicJacobian() const { return m_impl->symbolic.get(); }

const std::string &ExpressionSystem::jacobianProblem() const { return m_impl->jacobianProblem; }

bool ExpressionSystem::hasExactSolution() const { return m_impl->hasExact; }

void ExpressionSystem::exactSolution(double t0, const Vector &x0, double t, Vector &out) const
{
    Impl &d = *m_impl;
    std::copy(x0.data(), x0.data() + d.n, d.initial.begin());
    d.initialTime = t0;
    d.time = t;
    out.resize(d.n);
    d.exact.evaluate(out.data());
}

std::vector<std::string> ExpressionSystem::variableNames() const { return m_impl->def.variables; }

std::unique_ptr<System> ExpressionSystem::clone() const
{
    // Validated and differentiated once: a clone only parses again (its parsers read its own storage).
    return std::unique_ptr<System>(new ExpressionSystem(*m_impl));
}

const ExpressionDef &ExpressionSystem::definition() const { return m_impl->def; }

bool formulaUsesTime(const std::vector<std::string> &rhs)
{
    if (rhs.empty())
        return true;
    for (const std::string &text : rhs) {
        try {
            // GetUsedVar parses with undefined names allowed (the parameters here) and lists the
            // variables the text reads.
            mu::Parser p;
            p.SetExpr(text);
            if (p.GetUsedVar().count("t") != 0)
                return true;
        } catch (const mu::ParserError &) {
            return true;
        }
    }
    return false;
}

std::string jacobianSource(const System &system)
{
    const auto *typed = dynamic_cast<const ExpressionSystem *>(&system);
    if (typed != nullptr)
        return typed->hasJacobian() ? "symbolic" : "finite differences: " + typed->jacobianProblem();
    return system.hasJacobian() || system.hasSparseJacobian() ? "analytic" : "finite differences";
}

ExpressionDef expressionOfPreset(const std::string &name, const ParameterValues &values)
{
    const ParameterValues resolved = presetParameters(name, values);
    const PresetInfo &info = *findPreset(name);
    ExpressionDef def;
    def.variables = info.variables;
    def.rhs = info.formula;
    def.parameters.insert(resolved.begin(), resolved.end());
    def.secondOrder = checkSecondOrder(def.rhs, def.variables).structure.has_value(); // as the preset is
    return def;
}

} // namespace fieldlab
