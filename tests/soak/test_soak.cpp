// The soak test (issue 6): a few thousand random problems — typed fields from a small grammar
// (division, powers, sign, square roots of negatives, jumps), stiff linear systems with eigenvalues
// down to −1e6, presets with random parameters — from random seeds (huge, tiny, signed zeros),
// with every method of the catalogue and random settings, each solved under a step bound and a
// wall-clock watchdog. No run may crash or hang; every status is one of RunStatus; every run that
// ends ok reached t1 and is finite everywhere; every other run says why.
//
// FIELDLAB_SOAK_SEED and FIELDLAB_SOAK_COUNT change the seed of the generator and the number of
// problems (default 20261213 and 3000); a failure prints the problem, its seed and its index.

#include "fieldlab/expression_system.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"

#include <QtTest/QtTest>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fieldlab {

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    std::string s = b;
    // muparser reads "-1e-05" fine, but a negative number right after an operator needs brackets.
    return v < 0 || std::signbit(v) ? "(" + s + ")" : s;
}

/// The random problems and settings.
class Generator {
public:
    explicit Generator(std::uint64_t seed) : m_rng(seed) {}

    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(m_rng); }
    double logUniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
    int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(m_rng); }
    bool chance(double p) { return uniform(0, 1) < p; }
    template <class T> const T &pick(const std::vector<T> &v) { return v[std::size_t(integer(0, int(v.size()) - 1))]; }

    /// A number as a seed component: mostly ordinary, sometimes extreme.
    double seedValue()
    {
        switch (integer(0, 11)) {
        case 0: return uniform(-1, 1) * 1e300;
        case 1: return uniform(-1, 1) * 1e150;
        case 2: return uniform(-1, 1) * 1e-300;
        case 3: return -0.0;
        case 4: return 0.0;
        case 5: return std::numeric_limits<double>::denorm_min();
        case 6: return std::numeric_limits<double>::max();
        default: return std::normal_distribution<double>(0, 2)(m_rng);
        }
    }

    /// A typed right-hand side over vars and the parameters a, b.
    std::string expression(const std::vector<std::string> &vars, int depth)
    {
        if (depth <= 0 || chance(0.25))
            return atom(vars);
        static const std::vector<std::string> binary = {"+", "-", "*", "/", "^"};
        static const std::vector<std::string> unary = {"sin", "cos", "exp", "log", "sqrt", "abs", "sign",
                                                       "tanh", "atan", "sinh", "ln", "log10"};
        switch (integer(0, 5)) {
        case 0:
        case 1:
        case 2:
            return "(" + expression(vars, depth - 1) + pick(binary) + expression(vars, depth - 1) + ")";
        case 3: return pick(unary) + "(" + expression(vars, depth - 1) + ")";
        case 4: // a jump
            return "(" + expression(vars, depth - 1) + (chance(0.5) ? ">" : "<=") + atom(vars) + " ? " +
                   expression(vars, depth - 1) + " : " + expression(vars, depth - 1) + ")";
        default: return "(-" + expression(vars, depth - 1) + ")";
        }
    }

    std::string atom(const std::vector<std::string> &vars)
    {
        switch (integer(0, 9)) {
        case 0: return "t";
        case 1: return chance(0.5) ? "a" : "b";
        case 2: return num(pick(std::vector<double>{0, 1, 2, 0.5, 1e-3, 1e3, 1e300, -1, 3.7}));
        case 3: return num(uniform(-10, 10));
        default: return pick(vars);
        }
    }

private:
    std::mt19937_64 m_rng;
};

struct Problem {
    std::unique_ptr<System> system;
    std::string description;
};

/// Which generator made a problem, for the histogram.
enum class Kind { Typed, Stiff, Preset, Jump };
const char *kindName(Kind k)
{
    switch (k) {
    case Kind::Typed: return "typed";
    case Kind::Stiff: return "stiff linear";
    case Kind::Preset: return "preset";
    case Kind::Jump: return "discontinuous";
    }
    return "?";
}

const std::vector<std::string> kVars = {"x", "y", "z"};

Problem typedProblem(Generator &g)
{
    const int n = g.integer(1, 3);
    ExpressionDef def;
    def.variables.assign(kVars.begin(), kVars.begin() + n);
    def.parameters = {{"a", g.uniform(-5, 5)}, {"b", g.logUniform(1e-3, 1e3)}};
    for (int i = 0; i < n; ++i)
        def.rhs.push_back(g.expression(def.variables, g.integer(1, 4)));
    std::string text;
    for (const auto &r : def.rhs)
        text += (text.empty() ? "" : ", ") + r;
    try {
        return {std::make_unique<ExpressionSystem>(def), "typed field [" + text + "]"};
    } catch (const ExpressionError &e) {
        throw std::runtime_error(std::string(e.what()) + " in [" + text + "]");
    }
}

/// X' = A X with A = V diag(λ) V⁻¹ (a shear of a diagonal): eigenvalues down to −1e6, some positive.
Problem stiffProblem(Generator &g)
{
    const int n = g.integer(2, 3);
    std::vector<double> lambda(static_cast<std::size_t>(n));
    for (auto &l : lambda)
        l = g.chance(0.9) ? -g.logUniform(1e-2, 1e6) : g.uniform(0, 2);
    const double s = g.uniform(-3, 3); // V = I + s·E_01 (a shear), V⁻¹ = I − s·E_01
    Matrix A = Matrix::Zero(n, n);
    for (int i = 0; i < n; ++i)
        A(i, i) = lambda[std::size_t(i)];
    A(0, 1) = s * (lambda[1] - lambda[0]);
    ExpressionDef def;
    def.variables.assign(kVars.begin(), kVars.begin() + n);
    std::string text;
    for (int i = 0; i < n; ++i) {
        std::string row;
        for (int j = 0; j < n; ++j)
            if (A(i, j) != 0)
                row += (row.empty() ? "" : " + ") + num(A(i, j)) + "*" + kVars[std::size_t(j)];
        def.rhs.push_back(row.empty() ? "0" : row);
        text += (text.empty() ? "" : ", ") + def.rhs.back();
    }
    return {std::make_unique<ExpressionSystem>(def), "stiff linear field [" + text + "]"};
}

Problem jumpProblem(Generator &g)
{
    static const std::vector<std::vector<std::string>> fields = {
        {"1", "-sign(y)"},
        {"y", "x > 0 ? -1 : 1"},
        {"-sign(x)*b"},
        {"y", "-x - a*sign(y)"},                 // dry friction
        {"abs(x) < 1 ? -y : 0", "abs(x) < 1 ? x : -x"},
        {"rint(x)", "1"},
        {"x^2"},                                 // blows up in finite time
        {"1/(x - 1)", "sqrt(y)"},                // a pole and a domain edge
    };
    std::vector<std::string> rhs = g.pick(fields);
    ExpressionDef def;
    def.variables.assign(kVars.begin(), kVars.begin() + int(rhs.size()));
    def.parameters = {{"a", g.uniform(0, 3)}, {"b", g.logUniform(1e-2, 1e2)}};
    def.rhs = rhs;
    std::string text;
    for (const auto &r : rhs)
        text += (text.empty() ? "" : ", ") + r;
    return {std::make_unique<ExpressionSystem>(def), "discontinuous field [" + text + "]"};
}

Problem presetProblem(Generator &g)
{
    const PresetInfo &info = g.pick(presetCatalog());
    ParameterValues values;
    std::string text;
    for (const ParameterInfo &p : info.parameters) {
        double v = p.value * g.logUniform(1e-3, 1e3);
        if (g.chance(0.1))
            v = -v;
        if (g.chance(0.05))
            v = 0;
        values[p.name] = v;
        text += " " + p.name + "=" + num(v);
    }
    return {makePreset(info.name, values), "preset " + info.name + text};
}

SolverDef randomSolver(Generator &g)
{
    SolverDef def;
    const MethodInfo &m = g.pick(methodCatalog());
    def.method = m.name;
    def.adaptive = m.adaptiveOnly || (!m.fixedOnly && g.chance(0.5)); // ab4, abm4: fixed only
    def.h = g.chance(0.2) && def.adaptive ? 0 : g.logUniform(1e-4, 1);
    if (g.chance(0.5))
        def.tolerance = Tolerance::absolute(g.logUniform(1e-10, 1e-2));
    else
        def.tolerance = Tolerance::mixed(g.logUniform(1e-10, 1e-2), g.logUniform(1e-10, 1e-2));
    if (g.chance(0.3))
        def.hmin = g.logUniform(1e-14, 1e-4);
    if (g.chance(0.3))
        def.hmax = g.logUniform(1e-3, 10);
    def.newton.mode = g.chance(0.5) ? NewtonMode::Full : NewtonMode::Linearized;
    def.newton.maxIterations = g.integer(1, 30);
    def.maxSteps = g.integer(1, 2000);
    // Now and then a setting that must be refused before the first step.
    if (g.chance(0.03)) {
        switch (g.integer(0, 4)) {
        case 0: def.h = -def.h - 1e-3; def.adaptive = false; break;
        case 1: def.tolerance = Tolerance::absolute(std::numeric_limits<double>::quiet_NaN()); def.adaptive = true; break;
        case 2: def.hmin = 1; def.hmax = 1e-3; def.adaptive = true; break;
        case 3: def.maxSteps = 0; break;
        default: def.newton.maxIterations = 0; def.method = "implicit-euler"; break;
        }
    }
    return def;
}

std::string describe(const SolverDef &d)
{
    std::ostringstream s;
    s << d.method << (d.adaptive ? " adaptive" : " fixed") << " h=" << d.h;
    if (d.tolerance.mode == ToleranceMode::Absolute)
        s << " tol=" << d.tolerance.tol;
    else
        s << " atol=" << d.tolerance.atol << " rtol=" << d.tolerance.rtol;
    s << " hmin=" << d.hmin << " hmax=" << d.hmax << " newton=" << newtonModeName(d.newton.mode) << "/"
      << d.newton.maxIterations << " max-steps=" << d.maxSteps;
    return s.str();
}

/// Cancels the run in progress once it has taken longer than its allowance.
class Watchdog {
public:
    explicit Watchdog(std::chrono::milliseconds allowance) : m_allowance(allowance), m_thread([this] { loop(); }) {}
    ~Watchdog()
    {
        {
            std::lock_guard lock(m_mutex);
            m_quit = true;
        }
        m_wake.notify_all();
        m_thread.join();
    }
    void start(RunControl *control)
    {
        std::lock_guard lock(m_mutex);
        m_control = control;
        m_started = Clock::now();
        m_fired = false;
    }
    /// Whether it had to cancel the run.
    bool stop()
    {
        std::lock_guard lock(m_mutex);
        m_control = nullptr;
        return m_fired;
    }

private:
    void loop()
    {
        std::unique_lock lock(m_mutex);
        while (!m_quit) {
            m_wake.wait_for(lock, std::chrono::milliseconds(20));
            if (m_control && !m_fired && Clock::now() - m_started > m_allowance) {
                m_control->cancel = true;
                m_fired = true;
            }
        }
    }
    std::chrono::milliseconds m_allowance;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    RunControl *m_control = nullptr;
    Clock::time_point m_started;
    bool m_fired = false, m_quit = false;
    std::thread m_thread;
};

std::uint64_t envNumber(const char *name, std::uint64_t fallback)
{
    const QByteArray v = qgetenv(name);
    bool ok = false;
    const qulonglong n = v.toULongLong(&ok);
    return ok ? n : fallback;
}

} // namespace

class TestSoak : public QObject {
    Q_OBJECT

private slots:
    void randomProblems();
};

void TestSoak::randomProblems()
{
    const std::uint64_t seed = envNumber("FIELDLAB_SOAK_SEED", 20261213);
    const int count = int(envNumber("FIELDLAB_SOAK_COUNT", 3000));
    Generator g(seed);
    Watchdog watchdog(std::chrono::milliseconds(10000));
    std::map<std::string, int> statuses, kinds, refused;
    std::map<std::string, int> methods;
    long long steps = 0, samples = 0;
    const auto begin = Clock::now();
    for (int index = 0; index < count; ++index) {
        const Kind kind = std::array{Kind::Typed, Kind::Typed, Kind::Stiff, Kind::Preset, Kind::Jump}[std::size_t(g.integer(0, 4))];
        Problem problem;
        try {
            switch (kind) {
            case Kind::Typed: problem = typedProblem(g); break;
            case Kind::Stiff: problem = stiffProblem(g); break;
            case Kind::Preset: problem = presetProblem(g); break;
            case Kind::Jump: problem = jumpProblem(g); break;
            }
        } catch (const std::exception &e) {
            // A preset may refuse a parameter (a zero mass); the generator's fields are all valid.
            const QString what = QStringLiteral("problem %1 (seed %2, %3): refused: %4")
                                     .arg(index).arg(seed).arg(QString::fromLatin1(kindName(kind)), QString::fromStdString(e.what()));
            QVERIFY2(kind == Kind::Preset, qPrintable(what));
            QVERIFY2(std::string(e.what()).size() > 0, qPrintable(what));
            ++refused[kindName(kind)];
            continue;
        }
        ++kinds[kindName(kind)];
        const int n = problem.system->dimension();
        InitialValueProblem ivp;
        ivp.t0 = g.chance(0.8) ? 0 : g.uniform(-100, 100);
        ivp.t1 = ivp.t0 + (g.chance(0.85) ? 1 : -1) * g.logUniform(1e-3, 50);
        ivp.x0.resize(n);
        for (int i = 0; i < n; ++i)
            ivp.x0[i] = g.chance(0.7) ? g.uniform(-3, 3) : g.seedValue();
        const SolverDef def = randomSolver(g);
        OutputDef output;
        switch (g.integer(0, 2)) {
        case 0: output.kind = OutputDef::Kind::EveryStep; break;
        case 1: output.kind = OutputDef::Kind::Frames; break;
        default: output.kind = OutputDef::Kind::StepsAndFrames; break;
        }
        output.frameInterval = std::abs(ivp.t1 - ivp.t0) / g.integer(1, 400);
        output.frameMode = std::array{FrameMode::Clamp, FrameMode::Linear, FrameMode::Hermite}[std::size_t(g.integer(0, 2))];
        output.recordSteps = g.chance(0.3);
        ++methods[def.method];

        const auto where = [&](const QString &what) {
            std::ostringstream x0;
            for (int i = 0; i < n; ++i)
                x0 << (i ? "," : "") << num(ivp.x0[i]);
            return QStringLiteral("problem %1 (seed %2): %3; x0 = %4, t %5 → %6; %7: %8")
                .arg(index).arg(seed)
                .arg(QString::fromStdString(problem.description), QString::fromStdString(x0.str()))
                .arg(ivp.t0, 0, 'g', 17).arg(ivp.t1, 0, 'g', 17)
                .arg(QString::fromStdString(describe(def)), what);
        };

        Trajectory trajectory;
        RunControl control;
        watchdog.start(&control);
        const RunResult result = integrate(*problem.system, def, ivp, output, trajectory, &control);
        const bool hung = watchdog.stop();
        QVERIFY2(!hung, qPrintable(where(QStringLiteral("still running after 10 s of a %1-step bound").arg(def.maxSteps))));

        const int status = int(result.status);
        QVERIFY2(status >= int(RunStatus::Ok) && status <= int(RunStatus::InvalidInput),
                 qPrintable(where(QStringLiteral("status %1 is not a RunStatus").arg(status))));
        QVERIFY2(result.status != RunStatus::Cancelled, qPrintable(where("cancelled, yet nobody cancelled it")));
        ++statuses[runStatusName(result.status)];
        steps += result.stats.accepted + result.stats.rejected;
        samples += std::int64_t(trajectory.size());
        QVERIFY2(result.stats.accepted + result.stats.rejected <= def.maxSteps || result.status == RunStatus::InvalidInput,
                 qPrintable(where(QStringLiteral("%1 steps past a bound of %2")
                                      .arg(result.stats.accepted + result.stats.rejected).arg(def.maxSteps))));
        QVERIFY2(trajectory.states.size() == trajectory.size() * std::size_t(n), qPrintable(where("samples of the wrong size")));
        if (result.status == RunStatus::Ok) {
            QVERIFY2(std::isfinite(result.tEnd) && std::abs(result.tEnd - ivp.t1) <= 1e-9 * std::max(1.0, std::abs(ivp.t1)),
                     qPrintable(where(QStringLiteral("ok, but ended at t = %1").arg(result.tEnd, 0, 'g', 17))));
            QVERIFY2(trajectory.size() > 0, qPrintable(where("ok without a sample")));
            for (std::size_t i = 0; i < trajectory.size(); ++i) {
                QVERIFY2(std::isfinite(trajectory.times[i]), qPrintable(where(QStringLiteral("ok, sample %1 at a non-finite t").arg(i))));
                for (int j = 0; j < n; ++j)
                    QVERIFY2(std::isfinite(trajectory.states[i * std::size_t(n) + std::size_t(j)]),
                             qPrintable(where(QStringLiteral("ok, but x[%1] of sample %2 (t = %3) is not finite")
                                                  .arg(j).arg(i).arg(trajectory.times[i], 0, 'g', 17))));
            }
        } else {
            QVERIFY2(!result.message.empty(), qPrintable(where(QStringLiteral("%1 without a message").arg(runStatusName(result.status)))));
        }
        if (result.status != RunStatus::InvalidInput) {
            // Every sample lies in the span, in the direction of integration.
            const double lo = std::min(ivp.t0, ivp.t1), hi = std::max(ivp.t0, ivp.t1);
            const double slack = 1e-9 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)));
            for (std::size_t i = 0; i < trajectory.size(); ++i)
                if (std::isfinite(trajectory.times[i]))
                    QVERIFY2(trajectory.times[i] >= lo - slack && trajectory.times[i] <= hi + slack,
                             qPrintable(where(QStringLiteral("sample %1 at t = %2, outside the span").arg(i).arg(trajectory.times[i], 0, 'g', 17))));
        }
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - begin).count();

    QString histogram;
    for (const auto &[name, c] : statuses)
        histogram += QStringLiteral(" %1: %2;").arg(QString::fromStdString(name)).arg(c);
    QString kindText;
    for (const auto &[name, c] : kinds)
        kindText += QStringLiteral(" %1: %2;").arg(QString::fromStdString(name)).arg(c);
    for (const auto &[name, c] : refused)
        kindText += QStringLiteral(" %1 refused: %2;").arg(QString::fromStdString(name)).arg(c);
    qInfo().noquote() << QStringLiteral("soak: %1 problems (seed %2) in %3 s, %4 steps, %5 samples, %6 methods")
                             .arg(count).arg(seed).arg(seconds, 0, 'f', 1).arg(steps).arg(samples).arg(methods.size());
    qInfo().noquote() << "soak: statuses:" << histogram;
    qInfo().noquote() << "soak: problems:" << kindText;
    QCOMPARE(int(methods.size()), int(methodCatalog().size())); // every method was tried
    QVERIFY(statuses["ok"] > count / 10);
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSoak)
#include "test_soak.moc"
