// The method catalogue's geometric and multistep methods (issue 19, METHODS.md §10): symplectic
// Euler, velocity Verlet, Gauss–Legendre 2, AB4 and ABM4 PECE. Their empirical orders on problems
// with closed forms, the energy of the pendulum over long runs against RK4's drift, the refusal
// of a field without the second-order structure, and the multistep methods' real stability
// intervals against theory, their RK4 start and their restarts.

#include "support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/stability_function.h"

#include <QDebug>
#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// x'' = 2x³ typed as a second-order field: from x0 with v0 = x0², x(t) = x0/(1 − x0 t), v = x²
/// (the first integral v = x² gives x'' = 2x x' = 2x³). Nonlinear, a = a(x), blows up at 1/x0.
std::unique_ptr<System> cubicField()
{
    ExpressionDef def;
    def.variables = {"x", "v"};
    def.rhs = {"v", "2*x^3"};
    def.secondOrder = true;
    return std::make_unique<ExpressionSystem>(def);
}

Vector cubicExact(double t)
{
    const double x = 1.0 / (1.0 - t);
    return vec({x, x * x});
}

/// The pendulum's relative energy error |E − E0| / |E0|, E = ω²/2 − (g/L) cos θ (per unit mass and
/// length²; E0 = −9.81 cos 1 ≈ −5.30 from θ0 = 1 at rest), by tenths of the run.
struct EnergyTrace final : Observer {
    double w2 = 9.81;
    double e0 = NAN;
    double t1 = 1;
    std::vector<double> tenthMax = std::vector<double>(10, 0.0); // max |E − E0| in each tenth of the run
    std::vector<double> tenthMean = std::vector<double>(10, 0.0);
    std::vector<int> tenthCount = std::vector<int>(10, 0);
    void onSample(double t, const Vector &x) override
    {
        const double e = 0.5 * x[1] * x[1] - w2 * std::cos(x[0]);
        if (std::isnan(e0))
            e0 = e;
        const int k = std::min(9, int(10 * t / t1));
        const double relative = (e - e0) / std::abs(e0);
        tenthMax[std::size_t(k)] = std::max(tenthMax[std::size_t(k)], std::abs(relative));
        tenthMean[std::size_t(k)] += relative;
        ++tenthCount[std::size_t(k)];
    }
    double maxError() const { return *std::max_element(tenthMax.begin(), tenthMax.end()); }
};

/// The pendulum's period from θ0 (at rest): 4 K(sin(θ0/2)) / ω0, K by the arithmetic–geometric mean.
double pendulumPeriod(double theta0, double w2)
{
    double a = 1, b = std::cos(theta0 / 2);
    for (int i = 0; i < 30; ++i) {
        const double an = (a + b) / 2;
        b = std::sqrt(a * b);
        a = an;
    }
    return 4 * (std::numbers::pi / (2 * a)) / std::sqrt(w2);
}

} // namespace

class TestGeometric : public QObject {
    Q_OBJECT

private slots:
    void empiricalOrder_data()
    {
        QTest::addColumn<QString>("problem");
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("newton");
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("h0");
        struct Row {
            const char *method;
            const char *newton;
            int order;
            double h0;
        };
        const Row rows[] = {{"symplectic-euler", "full", 1, 0.02}, {"verlet", "full", 2, 0.1},
                            {"gauss4", "full", 4, 0.2},           {"gauss4", "linearized", 4, 0.1},
                            {"ab4", "full", 4, 0.05},             {"abm4", "full", 4, 0.05}};
        // The harmonic oscillator (a = −ω²x, ω = 2), the typed cubic x'' = 2x³ (nonlinear) and the
        // damped spring (a depends on v: Verlet's fixed-point last half step keeps order 2).
        for (const char *problem : {"harmonic", "cubic", "damped-spring"})
            for (const Row &r : rows) {
                double h0 = r.h0;
                if (std::string(problem) == "cubic")
                    h0 /= 4; // it blows up at t = 1: the steps must resolve x = 2 at t1 = 0.5
                // gauss4's single linearised Newton step is a W-method: order 4 on a linear field,
                // 2 on a nonlinear one (the full iteration gives the collocation's 4).
                const bool w = std::string(r.newton) == "linearized" && std::string(problem) == "cubic";
                QTest::newRow(qPrintable(QStringLiteral("%1 %2 %3").arg(problem, r.method, r.newton)))
                    << problem << r.method << r.newton << (w ? 2 : r.order) << h0;
            }
    }

    void empiricalOrder()
    {
        QFETCH(QString, problem);
        QFETCH(QString, method);
        QFETCH(QString, newton);
        QFETCH(int, order);
        QFETCH(double, h0);
        QVERIFY(findMethod(method.toStdString())->order == order || newton == QLatin1String("linearized"));
        std::unique_ptr<System> system;
        Vector x0, reference;
        double t1 = 4;
        if (problem == QLatin1String("harmonic")) {
            system = makePreset("harmonic", {{"omega", 2.0}});
            x0 = vec({1, 0.5});
            reference = exact(*system, 0, x0, t1);
        } else if (problem == QLatin1String("cubic")) {
            system = cubicField();
            x0 = vec({1, 1});
            t1 = 0.5;
            reference = cubicExact(t1);
        } else {
            system = makePreset("damped-spring");
            x0 = vec({1, 0});
            reference = exact(*system, 0, x0, t1);
        }
        const OrderMeasurement measured = measureOrder(*system, method.toStdString(), newtonMode(newton), h0, t1, x0, reference);
        QVERIFY2(measured.failure.empty(), measured.failure.c_str());
        const std::vector<double> &errors = measured.errors;
        const double slope = measured.slope;
        qInfo().noquote() << QStringLiteral("order: %1 %2 on %3: %4 (errors %5)")
                                 .arg(method, newton, problem).arg(slope, 0, 'f', 3).arg(list(errors));
        QVERIFY2(std::abs(slope - order) <= 0.2,
                 msg(QStringLiteral("%1 on %2: measured order %3, nominal %4 (±0.2); errors %5 for h = %6 …/16")
                         .arg(method, problem).arg(slope, 0, 'f', 3).arg(order).arg(list(errors)).arg(h0)));
    }

    void pendulumEnergy_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<bool>("bounded");
        // The run is 10,000 periods at h = 0.05 (the closing note measures it); here 1,000
        // periods keep the suite fast, and already separate the bounded from the drifting.
        QTest::newRow("verlet") << "verlet" << true;
        QTest::newRow("gauss4") << "gauss4" << true;
        QTest::newRow("symplectic-euler") << "symplectic-euler" << true;
        QTest::newRow("rk4") << "rk4" << false;
    }

    void pendulumEnergy()
    {
        // θ0 = 1 rad at rest, g/L = 9.81, h = 0.05. A symplectic method keeps a modified energy:
        // its error oscillates within a band that does not widen; RK4's energy decays steadily.
        QFETCH(QString, method);
        QFETCH(bool, bounded);
        const auto system = makePreset("pendulum");
        EnergyTrace trace;
        const double periods = 1000;
        trace.t1 = periods * pendulumPeriod(1.0, 9.81);
        const RunResult result = integrate(*system, fixedDef(method, 0.05), {0, trace.t1, vec({1, 0})}, {}, trace);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const double first = trace.tenthMax.front(), last = trace.tenthMax.back();
        QString means;
        for (int k = 0; k < 10; ++k)
            means += QString::number(trace.tenthMean[std::size_t(k)] / trace.tenthCount[std::size_t(k)], 'e', 2) + " ";
        qInfo().noquote() << QStringLiteral("energy: %1 over %2 periods: max |ΔE/E0| %3, first tenth %4, last %5; "
                                            "mean ΔE/|E0| per tenth %6; %7 f evaluations")
                                 .arg(method).arg(periods).arg(trace.maxError(), 0, 'e', 3).arg(first, 0, 'e', 3)
                                 .arg(last, 0, 'e', 3).arg(means).arg(result.stats.fEvals);
        if (bounded) {
            if (method != QLatin1String("symplectic-euler")) // order 1: its band is O(h), ≈ 0.25 here
                QVERIFY2(trace.maxError() < 1e-2, msg(QStringLiteral("max |ΔE/E0| = %1").arg(trace.maxError())));
            QVERIFY2(last <= 2 * first, msg(QStringLiteral("the band grew: first tenth %1, last %2").arg(first).arg(last)));
            return;
        }
        // RK4: the mean error of each tenth falls, tenth after tenth (a monotone drift), and the
        // last tenth's band is more than twice the first's.
        for (int k = 1; k < 10; ++k)
            QVERIFY2(trace.tenthMean[std::size_t(k)] / trace.tenthCount[std::size_t(k)] <
                         trace.tenthMean[std::size_t(k - 1)] / trace.tenthCount[std::size_t(k - 1)],
                     msg(QStringLiteral("not monotone at tenth %1: %2").arg(k).arg(means)));
        QVERIFY2(last > 2 * first, msg(QStringLiteral("first tenth %1, last %2").arg(first).arg(last)));
    }

    void refusedWithoutStructure_data()
    {
        QTest::addColumn<QString>("method");
        QTest::newRow("verlet") << "verlet";
        QTest::newRow("symplectic-euler") << "symplectic-euler";
    }

    void refusedWithoutStructure()
    {
        // The rotation (−y, x) is not (v, a): refused before a first step, with the reason.
        QFETCH(QString, method);
        const auto rotation = makePreset("rotation");
        QVERIFY(!rotation->secondOrderStructure());
        Trajectory traj;
        const RunResult result = run(*rotation, fixedDef(method, 0.1), 0, 1, vec({1, 0}), traj);
        QCOMPARE(result.status, RunStatus::InvalidInput);
        QVERIFY2(QString::fromStdString(result.message)
                     .startsWith(QStringLiteral("method: %1 steps positions and velocities").arg(method)),
                 result.message.c_str());
        QVERIFY(QString::fromStdString(result.message).contains(QLatin1String("\"second_order\": true")));
        QVERIFY(traj.size() == 0);
        // Without a system there is nothing to step.
        QVERIFY(makeStepper(method.toStdString()) == nullptr);
        QVERIFY(!hasStabilityRegion(method.toStdString()));
        // The Stability tab gets an empty region for it, not an exception.
        const StabilityRegion none = stabilityRegion(method.toStdString());
        QVERIFY(none.modulus.empty() && none.boundary.empty());
    }

    void secondOrderDeclarations()
    {
        // Presets: from their formula. A typed field: only when declared, and then checked.
        QVERIFY(makePreset("harmonic")->secondOrderStructure().has_value());
        QVERIFY(!makePreset("harmonic")->secondOrderStructure()->velocityDependent);
        QVERIFY(!makePreset("pendulum")->secondOrderStructure()->velocityDependent);
        QVERIFY(makePreset("damped-spring")->secondOrderStructure()->velocityDependent);
        QVERIFY(makePreset("van-der-pol")->secondOrderStructure()->velocityDependent);
        QVERIFY(!makePreset("robertson")->secondOrderStructure());
        ExpressionDef def;
        def.variables = {"x", "v"};
        def.rhs = {"v", "-sin(x)"};
        QVERIFY(!ExpressionSystem(def).secondOrderStructure()); // not declared
        def.secondOrder = true;
        QCOMPARE(ExpressionSystem(def).secondOrderStructure()->coordinates, 1);
        def.rhs = {"2*v", "-sin(x)"};
        try {
            ExpressionSystem refused(def);
            QFAIL("a first component other than the velocity was accepted as second order");
        } catch (const ExpressionError &e) {
            QCOMPARE(e.component(), 0);
            QCOMPARE(QString::fromStdString(e.reason()),
                     QStringLiteral("second_order: a second-order field's x' must be its velocity 'v' (positions "
                                    "first, then velocities), not '2*v'"));
        }
        def.variables = {"x", "y", "z"};
        def.rhs = {"y", "z", "x"};
        QVERIFY_THROWS_EXCEPTION(ExpressionError, ExpressionSystem{def});
        // Particles: F depends on v only through drag, wind or a damped spring.
        ParticlesDef particles;
        particles.particles = {ParticleDef{}};
        particles.effects = {GravityDef{}};
        QVERIFY(!ParticleSystem(particles).secondOrderStructure()->velocityDependent);
        particles.effects.push_back(DragDef{});
        QVERIFY(ParticleSystem(particles).secondOrderStructure()->velocityDependent);
    }

    void saysWhenTheForceDependsOnVelocity()
    {
        QVERIFY(!methodNote(fixedDef("verlet", 0.1), *makePreset("pendulum")));
        const auto note = methodNote(fixedDef("verlet", 0.1), *makePreset("damped-spring"));
        QVERIFY(note.has_value());
        QVERIFY2(QString::fromStdString(*note).contains(QLatin1String("neither symplectic nor time-reversible")),
                 note->c_str());
        QVERIFY(!methodNote(fixedDef("rk4", 0.1), *makePreset("damped-spring")));
        // Verlet pays its second evaluation only there.
        for (const char *preset : {"harmonic", "damped-spring"}) {
            Trajectory traj;
            const RunResult result = run(*makePreset(preset), fixedDef("verlet", 0.1), 0, 1, vec({1, 0}), traj);
            QCOMPARE(result.stats.fEvals, std::int64_t(std::string(preset) == "harmonic" ? 10 + 1 : 2 * 10 + 1));
        }
    }

    void multistepRealIntervals_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("theory");
        // AB4 leaves the unit disc through ζ = −1: z = ρ(−1)/σ(−1) = 2/(−160/24) = −3/10 exactly.
        QTest::newRow("ab4") << "ab4" << 0.3;
        // ABM4 PECE through a complex ζ: found below from its recurrence (≈ 1.285; the issue's
        // "≈ 1.25" is the rounder figure of the textbooks).
        QTest::newRow("abm4") << "abm4" << std::numeric_limits<double>::quiet_NaN();
    }

    void multistepRealIntervals()
    {
        QFETCH(QString, method);
        QFETCH(double, theory);
        if (std::isnan(theory)) {
            // Independently of the companion matrix and of the stepper: the PECE recurrence on
            // x' = λx iterated, x₊ = (1 + 28w + 495w²) xₙ − (5w + 531w²) xₙ₋₁ + (w + 333w²) xₙ₋₂
            // − 81w² xₙ₋₃ (w = z/24), its growth per step measured over the second half of 2·10⁵
            // steps, and the z where it turns from decay to growth bisected.
            auto growth = [](double z) {
                const double w = z / 24;
                const double c0 = 1 + 28 * w + 495 * w * w, c1 = -(5 * w + 531 * w * w), c2 = w + 333 * w * w,
                             c3 = -81 * w * w;
                double x[4] = {1, 0.3, -0.7, 0.2}, logScale = 0, half = 0;
                const int steps = 200000;
                for (int n = 0; n < steps; ++n) {
                    const double next = c0 * x[0] + c1 * x[1] + c2 * x[2] + c3 * x[3];
                    x[3] = x[2];
                    x[2] = x[1];
                    x[1] = x[0];
                    x[0] = next;
                    const double size = std::abs(x[0]) + std::abs(x[1]) + std::abs(x[2]) + std::abs(x[3]);
                    if (size > 1e100 || size < 1e-100) {
                        for (double &v : x)
                            v /= size;
                        logScale += std::log(size);
                    }
                    if (n == steps / 2)
                        half = logScale + std::log(size);
                }
                return (logScale + std::log(std::abs(x[0]) + std::abs(x[1]) + std::abs(x[2]) + std::abs(x[3])) - half) /
                       (steps / 2);
            };
            double lo = -1.0, hi = -1.5; // decays at z = −1, grows at z = −1.5
            for (int k = 0; k < 30; ++k) {
                const double mid = (lo + hi) / 2;
                (growth(mid) < 0 ? lo : hi) = mid;
            }
            theory = -lo;
        }
        const double slack = method == QLatin1String("ab4") ? 1e-6 : 1e-4; // the recurrence's resolution
        const double computed = findMethod(method.toStdString())->realStabilityLimit;
        qInfo().noquote() << QStringLiteral("stability: %1 real interval (−%2, 0), theory %3")
                                 .arg(method).arg(computed, 0, 'g', 10).arg(theory, 0, 'g', 10);
        QVERIFY2(std::abs(computed - theory) < slack, msg(QStringLiteral("%1 against %2").arg(computed, 0, 'g', 10).arg(theory, 0, 'g', 10)));
        // The region the Stability tab draws agrees: stable just inside, unstable just outside.
        QVERIFY(hasStabilityRegion(method.toStdString()));
        QVERIFY(isStable(method.toStdString(), {-0.98 * computed, 0}));
        QVERIFY(!isStable(method.toStdString(), {-1.02 * computed, 0}));
        StabilityRegionDef window;
        window.re = {-2, 0.5};
        window.im = {-1.5, 1.5};
        window.columns = window.rows = 101;
        const StabilityRegion region = stabilityRegion(method.toStdString(), window);
        QVERIFY(!region.boundary.empty());
        QVERIFY(region.stableAt(int(std::lround((-0.9 * computed + 2) / 0.025)), 50));
        QVERIFY(!region.stableAt(int(std::lround((-1.1 * computed + 2) / 0.025)), 50));
        // And the stepper itself: decay x' = −x at h = 0.98 and 1.02 times the limit, 2000 steps.
        const auto decay = makePreset("decay");
        for (double factor : {0.98, 1.02}) {
            const double h = factor * computed;
            Trajectory traj;
            const RunResult result = run(*decay, fixedDef(method, h), 0, 2000 * h, vec({1}), traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            const double end = std::abs(lastState(traj)[0]);
            QVERIFY2(factor < 1 ? end < 1e-6 : end > 1e3, msg(QStringLiteral("h = %1 × limit: |x(end)| = %2").arg(factor).arg(end)));
        }
    }

    void multistepRestarts()
    {
        // Started by RK4 (3 steps), said in the statistics. Frames on the step grid (h = 0.01,
        // frames every 0.25) do not restart it; frames off it (h = 0.03: the clamped step of 0.01
        // and the next of 0.03 differ in size) restart it at each: 4 RK4 steps a frame of 9.
        const auto harmonic = makePreset("harmonic");
        for (const char *method : {"ab4", "abm4"}) {
            Trajectory plain;
            const RunResult a = run(*harmonic, fixedDef(method, 0.1), 0, 10, vec({1, 0}), plain);
            QCOMPARE(a.stats.starterSteps, std::int64_t(3));
            OutputDef clamp;
            clamp.kind = OutputDef::Kind::Frames;
            clamp.frameInterval = 0.25;
            clamp.frameMode = FrameMode::Clamp;
            for (double h : {0.01, 0.03}) {
                Trajectory framed;
                const RunResult b = run(*harmonic, fixedDef(method, h), 0, 10, vec({1, 0}), framed, clamp);
                QVERIFY2(b.status == RunStatus::Ok, b.message.c_str());
                qInfo().noquote() << QStringLiteral("restarts: %1 h = %2, clamped frames every 0.25: %3 of %4 steps by RK4")
                                         .arg(method).arg(h).arg(b.stats.starterSteps).arg(b.stats.accepted);
                if (h == 0.01)
                    QCOMPARE(b.stats.starterSteps, std::int64_t(3));
                else
                    QVERIFY2(b.stats.starterSteps >= 3 + 39 * 4 && b.stats.starterSteps < b.stats.accepted,
                             msg(QStringLiteral("%1 starter steps of %2").arg(b.stats.starterSteps).arg(b.stats.accepted)));
                QVERIFY((lastState(framed) - exact(*harmonic, 0, vec({1, 0}), 10)).norm() < 1e-4);
            }
        }
        const ParticleSystem particles(droppedBall());
        Trajectory traj;
        const RunResult ab4 = run(particles, fixedDef("ab4", 0.01), 0, 1.5, particles.initialState(), traj);
        QVERIFY2(ab4.status == RunStatus::Ok, ab4.message.c_str());
        // Free fall from 1 m lands at t = √(2/g) ≈ 0.4515 and again 2·0.8·√(2g)/g ≈ 0.7225 later:
        // two bounces in [0, 1.5], each a restart (the grid starts again at the bounce), and the
        // last step, cut to land on t1, is one more. Gravity alone is exact for RK4 and AB4.
        qInfo().noquote() << QStringLiteral("restarts: ab4 on a bouncing ball, h = 0.01 over 1.5 s: %1 of %2 steps by RK4")
                                 .arg(ab4.stats.starterSteps).arg(ab4.stats.accepted);
        QCOMPARE(ab4.stats.starterSteps, std::int64_t(3 * 3 + 1));
        Trajectory byRk4;
        run(particles, fixedDef("rk4", 0.01), 0, 1.5, particles.initialState(), byRk4);
        QVERIFY2((lastState(traj) - lastState(byRk4)).norm() < 1e-9,
                 msg(QStringLiteral("ab4 and rk4 differ by %1").arg((lastState(traj) - lastState(byRk4)).norm())));
    }

    void multistepIsFixedStepOnly()
    {
        SolverDef def = adaptiveDef("ab4", 1e-6);
        QCOMPARE(QString::fromStdString(validateSolverDef(def).value_or("")),
                 QStringLiteral("adaptive: ab4 has no adaptive mode: a multistep method keeps a history of equal steps"));
        StepSettings given;
        given.adaptive = true;
        given.step = true;
        QCOMPARE(chooseStepControl(*findMethod("abm4"), given).problem, StepProblem::NoAdaptiveMode);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestGeometric)
#include "test_geometric.moc"
