// Flow mode's tracers (tracer_flow.h): on the rotation field RK4's stay on their circles and
// Euler's spiral out at the closed-form rate; the respawn rules; the same positions on any number
// of threads; the refusals, in the core and in the scene file.

#include "fieldlab/plane_field.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/tracer_flow.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace fieldlab {

namespace {

/// A plane field given by a function, without compiled steps: the general stepper path.
class TestField final : public System {
public:
    using F = std::function<void(double t, const Vector &x, Vector &dxdt)>;
    explicit TestField(F f) : m_f(std::move(f)) {}
    int dimension() const override { return 2; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_f(t, x, dxdt); }
    std::unique_ptr<System> clone() const override { return std::make_unique<TestField>(*this); }

private:
    F m_f;
};

std::unique_ptr<System> rotation() { return buildPlaneField(PresetFieldDef{}); }

FlowSetup setupOf(const std::string &method, double h, double lifetime = 5, int tracers = 2000)
{
    FlowSetup s;
    s.method = method;
    s.h = h;
    s.lifetime = lifetime;
    s.tracers = tracers;
    s.seed = 7;
    return s;
}

/// Steps tracer i has made since its seeding after `advanced` steps: all of them if it was never
/// seeded again (its first age was a head start, not steps), else its age.
std::int64_t stepsMade(const TracerFlow &flow, int i, std::int64_t advanced)
{
    return flow.generation(i) == 0 ? advanced : flow.age(i);
}

const char *sceneWithFlow = R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"},
  "seeds": [[1, 0]], "integrators": [{"method": "euler", "h": 0.1}, {"method": "rk4", "h": 0.1}],
  "show": {"arrows": true, "flow": %1}})";

Scene parseFlow(const QString &flow) { return parseScene(QString(sceneWithFlow).arg(flow).toStdString()); }

} // namespace

class TestTracerFlow : public QObject {
    Q_OBJECT

private slots:
    void radiusDrift_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h");
        QTest::newRow("rk4 h=0.1") << "rk4" << 0.1;
        QTest::newRow("rk4 h=0.25") << "rk4" << 0.25;
        QTest::newRow("euler h=0.05") << "euler" << 0.05;
        QTest::newRow("euler h=0.1") << "euler" << 0.1;
        QTest::newRow("euler h=0.2") << "euler" << 0.2;
    }
    /// On (−y, x) a step multiplies the radius by |R(ih)|: Euler's |1 + ih| = √(1 + h²), so
    /// r(t) = r₀(1 + h²)^(t/2h) (outward); RK4's |1 + ih − h²/2 − ih³/6 + h⁴/24| =
    /// √(1 − h⁶/72 + h⁸/576) ≈ 1 − h⁶/144, an inward drift of t·h⁵/144 after t, under the bound
    /// (h⁴/120)·t of its error constant. Each tracer over one lifetime, to 1e-12 relative.
    void radiusDrift()
    {
        QFETCH(QString, method);
        QFETCH(double, h);
        const auto field = rotation();
        TracerFlow flow(*field, setupOf(method.toStdString(), h));
        const std::int64_t lifetime = flow.lifetimeSteps();
        QCOMPARE(lifetime, std::int64_t(std::ceil(5 / h - 1e-9)));
        flow.advance(lifetime - 1);
        const bool euler = method == "euler";
        const double perStep = euler ? std::sqrt(1 + h * h) : std::sqrt(1 - std::pow(h, 6) / 72 + std::pow(h, 8) / 576);
        int checked = 0, longLived = 0;
        for (int i = 0; i < flow.count(); ++i) {
            const std::int64_t k = stepsMade(flow, i, lifetime - 1);
            const auto o = flow.origin(i);
            const double r0 = std::hypot(o[0], o[1]), r = std::hypot(flow.x(i), flow.y(i));
            if (r0 < 1e-3)
                continue;
            const double expected = std::pow(perStep, double(k));
            QVERIFY2(std::abs(r / r0 - expected) <= 1e-12 * (1 + double(k)) * 10,
                     qPrintable(QString("tracer %1 after %2 steps: r/r0 = %3, closed form %4")
                                    .arg(i).arg(k).arg(r / r0, 0, 'g', 17).arg(expected, 0, 'g', 17)));
            if (!euler) {
                const double t = double(k) * h;
                QVERIFY2(std::abs(r / r0 - 1) <= std::pow(h, 4) / 120 * t + 1e-13,
                         qPrintable(QString("tracer %1: drift %2 over t = %3").arg(i).arg(r / r0 - 1).arg(t)));
            } else if (k > 0) {
                QVERIFY(r > r0); // outward, at every step
            }
            ++checked;
            longLived += k >= lifetime / 2;
        }
        QVERIFY(checked > flow.count() / 2);
        QVERIFY(longLived > flow.count() / 10);
    }

    /// Euler's tracers at h = 0.1 leave a circle by 28 % in one lifetime (1.01^25), RK4's by
    /// 5 t h⁵/144 ≈ 3.5e-7: the picture the overlay shows.
    void eulerDriftsRk4Stays()
    {
        const auto field = rotation();
        TracerFlow euler(*field, setupOf("euler", 0.1)), rk4(*field, setupOf("rk4", 0.1));
        euler.advance(49);
        rk4.advance(49);
        double eulerMax = 0, rk4Max = 0;
        for (int i = 0; i < euler.count(); ++i) {
            const auto o = euler.origin(i);
            if (euler.generation(i) == 0 && std::hypot(o[0], o[1]) > 0.1)
                eulerMax = std::max(eulerMax, std::hypot(euler.x(i), euler.y(i)) / std::hypot(o[0], o[1]) - 1);
            const auto p = rk4.origin(i);
            if (rk4.generation(i) == 0 && std::hypot(p[0], p[1]) > 0.1)
                rk4Max = std::max(rk4Max, std::abs(std::hypot(rk4.x(i), rk4.y(i)) / std::hypot(p[0], p[1]) - 1));
        }
        QVERIFY(std::abs(eulerMax - (std::pow(1.01, 24.5) - 1)) < 1e-9);
        QVERIFY(rk4Max < 5 * std::pow(0.1, 5) / 144 * 1.001);
        QVERIFY(eulerMax > 1e5 * rk4Max);
    }

    /// A tracer that steps out of the view is seeded again in it, at once: on the drift (1, 0) one
    /// step moves x by h exactly, and the tracers past x = 1 are the ones seeded again.
    void respawnOnLeavingTheView()
    {
        const TestField drift([](double, const Vector &, Vector &d) { d << 1, 0; });
        FlowSetup s = setupOf("rk4", 0.1, 1000, 500);
        s.rect = {-1, 1, -0.5, 0.5};
        TracerFlow flow(drift, s);
        int left = 0;
        for (int step = 0; step < 30; ++step) {
            std::vector<double> x(500), y(500);
            std::vector<std::uint32_t> g(500);
            for (int i = 0; i < 500; ++i) {
                x[std::size_t(i)] = flow.x(i);
                y[std::size_t(i)] = flow.y(i);
                g[std::size_t(i)] = flow.generation(i);
            }
            flow.advance(1);
            for (int i = 0; i < 500; ++i) {
                const std::size_t k = std::size_t(i);
                QVERIFY(flow.x(i) >= -1 && flow.x(i) <= 1 && flow.y(i) >= -0.5 && flow.y(i) <= 0.5);
                if (x[k] + 0.1 > 1) {
                    QCOMPARE(flow.generation(i), g[k] + 1);
                    QCOMPARE(flow.age(i), std::int64_t(0));
                    QCOMPARE(flow.trailLength(i), 1);
                    ++left;
                } else {
                    QCOMPARE(flow.generation(i), g[k]);
                    QCOMPARE(flow.x(i), x[k] + 0.1); // RK4 on a constant field: x + h exactly
                    QCOMPARE(flow.y(i), y[k]);
                    QCOMPARE(flow.trailLength(i), std::min(kFlowTrail, int(flow.trailLength(i))));
                }
            }
        }
        QVERIFY(left > 500); // every tracer crosses the view in 20 steps: 30 steps see each leave
        QCOMPARE(flow.respawns(), std::int64_t(left));
    }

    void respawnAfterLifetime_data()
    {
        QTest::addColumn<double>("h");
        QTest::addColumn<double>("lifetime");
        QTest::addColumn<qint64>("steps");
        QTest::newRow("1 / 0.1") << 0.1 << 1.0 << qint64(10);
        QTest::newRow("0.35 / 0.1") << 0.1 << 0.35 << qint64(4);
        QTest::newRow("0.05 / 0.1") << 0.1 << 0.05 << qint64(1);
    }
    /// On the zero field nothing moves: a tracer is seeded again exactly when its age reaches
    /// ceil(lifetime / h) steps, and the first ages are spread over the lifetime.
    void respawnAfterLifetime()
    {
        QFETCH(double, h);
        QFETCH(double, lifetime);
        QFETCH(qint64, steps);
        const TestField still([](double, const Vector &, Vector &d) { d << 0, 0; });
        TracerFlow flow(still, setupOf("euler", h, lifetime, 1000));
        QCOMPARE(flow.lifetimeSteps(), std::int64_t(steps));
        std::vector<int> ageCount(std::size_t(steps), 0);
        for (int i = 0; i < flow.count(); ++i) {
            QVERIFY(flow.age(i) >= 0 && flow.age(i) < steps);
            ++ageCount[std::size_t(flow.age(i))];
        }
        for (int c : ageCount) // spread: every age is someone's (1000 tracers, ≤ 10 ages)
            QVERIFY(c > 0);
        for (int step = 0; step < 2 * steps; ++step) {
            std::vector<std::int64_t> age(1000);
            std::vector<double> x(1000);
            for (int i = 0; i < 1000; ++i) {
                age[std::size_t(i)] = flow.age(i);
                x[std::size_t(i)] = flow.x(i);
            }
            flow.advance(1);
            for (int i = 0; i < 1000; ++i) {
                const std::size_t k = std::size_t(i);
                if (age[k] + 1 == steps) {
                    QCOMPARE(flow.age(i), std::int64_t(0));
                    QVERIFY(flow.x(i) != x[k]); // seeded elsewhere
                } else {
                    QCOMPARE(flow.age(i), age[k] + 1);
                    QCOMPARE(flow.x(i), x[k]);
                }
            }
        }
        for (int i = 0; i < flow.count(); ++i)
            QVERIFY(flow.generation(i) >= 1);
    }

    /// A step to NaN seeds the tracer again: the field is NaN on x > 0, 0 elsewhere.
    void respawnWhenNonFinite()
    {
        const TestField poisoned([](double, const Vector &x, Vector &d) {
            d << (x[0] <= 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN()), 0; // NaN in, NaN out
        });
        TracerFlow flow(poisoned, setupOf("midpoint", 0.1, 1000, 1000));
        for (int step = 0; step < 5; ++step) {
            std::vector<double> x(1000);
            std::vector<std::uint32_t> g(1000);
            for (int i = 0; i < 1000; ++i) {
                x[std::size_t(i)] = flow.x(i);
                g[std::size_t(i)] = flow.generation(i);
            }
            flow.advance(1);
            int reseeded = 0;
            for (int i = 0; i < 1000; ++i) {
                QVERIFY(std::isfinite(flow.x(i)) && std::isfinite(flow.y(i)));
                const bool poisonedStart = x[std::size_t(i)] > 0;
                QCOMPARE(flow.generation(i), g[std::size_t(i)] + (poisonedStart ? 1u : 0u));
                reseeded += poisonedStart;
            }
            QVERIFY(reseeded > 0);
        }
    }

    void sameOnAnyThreadCount_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h");
        QTest::newRow("rk4 (compiled preset)") << "rk4" << 0.1;
        QTest::newRow("euler, respawning") << "euler" << 0.3;
        QTest::newRow("dopri5 (FSAL)") << "dopri5" << 0.2;
        QTest::newRow("midpoint") << "midpoint" << 0.05;
    }
    /// The chunks are contiguous and each tracer's path is its own: 1, 2 and 3 threads give the
    /// same positions, ages and generations bit for bit.
    void sameOnAnyThreadCount()
    {
        QFETCH(QString, method);
        QFETCH(double, h);
        const auto field = rotation();
        TracerFlow one(*field, setupOf(method.toStdString(), h, 2, 3001));
        TracerFlow two(*field, setupOf(method.toStdString(), h, 2, 3001));
        TracerFlow three(*field, setupOf(method.toStdString(), h, 2, 3001));
        one.advance(37, 1);
        two.advance(20, 2);
        two.advance(17, 2);
        three.advance(37, 3);
        QVERIFY(one.respawns() > 0);
        for (const TracerFlow *other : {&two, &three})
            for (int i = 0; i < one.count(); ++i) {
                QCOMPARE(other->x(i), one.x(i));
                QCOMPARE(other->y(i), one.y(i));
                QCOMPARE(other->age(i), one.age(i));
                QCOMPARE(other->generation(i), one.generation(i));
                QCOMPARE(other->trailPoint(i, other->trailLength(i) - 1), one.trailPoint(i, one.trailLength(i) - 1));
            }
        QCOMPARE(two.respawns(), one.respawns());
    }

    /// The same seed seeds the same places, another seed other places; the seeding fills the view.
    void seeding()
    {
        const auto field = rotation();
        FlowSetup s = setupOf("rk4", 0.1, 5, 20000);
        TracerFlow a(*field, s), b(*field, s);
        s.seed = 8;
        TracerFlow c(*field, s);
        int same = 0;
        double mean[2] = {0, 0};
        int quadrant[4] = {0, 0, 0, 0};
        for (int i = 0; i < a.count(); ++i) {
            QCOMPARE(a.x(i), b.x(i));
            QCOMPARE(a.y(i), b.y(i));
            same += a.x(i) == c.x(i);
            mean[0] += a.x(i) / a.count();
            mean[1] += a.y(i) / a.count();
            ++quadrant[(a.x(i) > 0) + 2 * (a.y(i) > 0)];
        }
        QCOMPARE(same, 0);
        // Uniform on [−2, 2]: the mean's standard deviation is (4/√12)/√20000 ≈ 0.008.
        QVERIFY(std::abs(mean[0]) < 0.04 && std::abs(mean[1]) < 0.04);
        for (int q : quadrant) // 5000 ± 61 each (binomial): ±5 σ
            QVERIFY(std::abs(q - 5000) < 310);
    }

    /// advanceTo steps to the grid time floor((t − t0)/h), never back; setStep goes on from the
    /// positions on a new grid.
    void timeGrid()
    {
        const auto field = rotation();
        TracerFlow flow(*field, setupOf("rk4", 0.1, 5, 10));
        QCOMPARE(flow.advanceTo(1.0), std::int64_t(10));
        QCOMPARE(flow.steps(), std::int64_t(10));
        QCOMPARE(flow.advanceTo(1.05), std::int64_t(0));
        QCOMPARE(flow.advanceTo(0.5), std::int64_t(0));
        const double x = flow.x(3);
        flow.setStep(0.05);
        QCOMPARE(flow.x(3), x);
        QCOMPARE(flow.time(), 1.0);
        QCOMPARE(flow.advanceTo(1.5), std::int64_t(10));
        flow.restart();
        QCOMPARE(flow.time(), 0.0);
        QCOMPARE(flow.setup().h, 0.05);
    }

    /// An animation's frames step the flow frame by frame; the still picture at a frame's time
    /// steps it at once: the same step count (floor((t − t0)/h) on the grid) and bit for bit the
    /// same positions and trails, at frame times that are no multiples of h.
    void framesByFrameEqualAtOnce()
    {
        const auto field = rotation();
        TracerFlow frames(*field, setupOf("rk4", 0.03, 2, 200));
        for (int k = 1; k <= 40; ++k) {
            const double t = 7.3 * double(k) / 40.0;
            frames.advanceTo(t);
            TracerFlow once(*field, setupOf("rk4", 0.03, 2, 200));
            once.advanceTo(t);
            QCOMPARE(frames.steps(), once.steps());
            QCOMPARE(frames.steps(), std::int64_t(std::floor(t / 0.03 + 1e-9)));
            for (int i = 0; i < once.count(); ++i) {
                QCOMPARE(frames.x(i), once.x(i));
                QCOMPARE(frames.y(i), once.y(i));
                QCOMPARE(frames.trailLength(i), once.trailLength(i));
                for (int j = 0; j < once.trailLength(i); ++j)
                    QVERIFY(frames.trailPoint(i, j) == once.trailPoint(i, j));
            }
        }
    }

    void refusals_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("tracers");
        QTest::addColumn<double>("h");
        QTest::addColumn<double>("lifetime");
        QTest::addColumn<QString>("message");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("100,001 tracers") << "rk4" << 100001 << 0.1 << 5.0 << "tracers: 100001 is not from 1 to 100000";
        QTest::newRow("no tracer") << "rk4" << 0 << 0.1 << 5.0 << "tracers: 0 is not from 1";
        QTest::newRow("unknown method") << "rk5" << 10 << 0.1 << 5.0 << "unknown method \"rk5\" (flow mode takes euler";
        QTest::newRow("adaptive only") << "radau5" << 10 << 0.1 << 5.0 << "\"radau5\" is implicit";
        QTest::newRow("implicit") << "implicit-euler" << 10 << 0.1 << 5.0 << "\"implicit-euler\" is implicit";
        QTest::newRow("multistep") << "ab4" << 10 << 0.1 << 5.0 << "\"ab4\" is a multistep method";
        QTest::newRow("second order") << "verlet" << 10 << 0.1 << 5.0 << "\"verlet\" steps second-order systems";
        QTest::newRow("h = 0") << "rk4" << 10 << 0.0 << 5.0 << "h: must be a positive number";
        QTest::newRow("h < 0") << "rk4" << 10 << -0.1 << 5.0 << "h: must be a positive number";
        QTest::newRow("h NaN") << "rk4" << 10 << nan << 5.0 << "h: must be a positive number";
        QTest::newRow("h ∞") << "rk4" << 10 << HUGE_VAL << 5.0 << "h: must be a positive number";
        QTest::newRow("lifetime 0") << "rk4" << 10 << 0.1 << 0.0 << "lifetime: must be a positive number";
    }
    void refusals()
    {
        QFETCH(QString, method);
        QFETCH(int, tracers);
        QFETCH(double, h);
        QFETCH(double, lifetime);
        QFETCH(QString, message);
        const auto field = rotation();
        try {
            TracerFlow flow(*field, setupOf(method.toStdString(), h, lifetime, tracers));
            QFAIL("accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString(e.what()).contains(message), e.what());
        }
    }

    void otherRefusals()
    {
        const auto field = rotation();
        TracerFlow flow(*field, setupOf("rk4", 0.1, 5, 10));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, flow.advance(-1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, flow.advance(kMaxFlowSteps + 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, flow.setStep(0));
        const auto threeD = buildPlaneField(PresetFieldDef{"robertson", {}});
        if (threeD->dimension() != 2)
            QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TracerFlow(*threeD, setupOf("rk4", 0.1)));
        FlowSetup empty = setupOf("rk4", 0.1);
        empty.rect = {1, 1, 0, 1};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TracerFlow(*field, empty));
    }

    void sceneKey_data()
    {
        QTest::addColumn<QString>("flow");
        QTest::addColumn<QString>("error");
        QTest::newRow("too many") << R"({"tracers": 200000})"
                                  << "show.flow.tracers: must be a whole number from 1 to 100000, not 200000";
        QTest::newRow("fraction") << R"({"tracers": 2.5})" << "show.flow.tracers: must be a whole number";
        QTest::newRow("bad method") << R"({"method": "radau5"})" << "show.flow.method: \"radau5\" is implicit";
        QTest::newRow("twice") << R"({"method": ["rk4", "rk4"]})" << "show.flow.method: \"rk4\" is named twice";
        QTest::newRow("none") << R"({"method": []})" << "show.flow.method: names no method";
        QTest::newRow("h 0") << R"({"h": 0})" << "show.flow.h: must be a positive number";
        QTest::newRow("lifetime") << R"({"lifetime": -1})" << "show.flow.lifetime: must be a positive number";
        QTest::newRow("seed") << R"({"seed": -1})" << "show.flow.seed: must be a whole number";
        QTest::newRow("typo") << R"({"tracer": 10})" << "show.flow.tracer: unknown key";
        QTest::newRow("not an object") << R"(true)" << "show.flow: must be an object";
    }
    void sceneKey()
    {
        QFETCH(QString, flow);
        QFETCH(QString, error);
        try {
            parseFlow(flow);
            QFAIL("accepted");
        } catch (const SceneError &e) {
            QVERIFY2(QString(e.what()).startsWith(error), e.what());
        }
    }

    /// Read, written back and read again the same; the keys left out take the defaults, and h
    /// left out follows the scene's integrator of the method (the step slider).
    void sceneKeyRoundTrip()
    {
        const Scene a = parseFlow(R"({"tracers": 300, "method": ["euler", "rk4"], "lifetime": 2, "seed": 42})");
        QVERIFY(a.show.flow.has_value());
        QCOMPARE(a.show.flow->tracers, 300);
        QCOMPARE(a.show.flow->methods.size(), std::size_t(2));
        QCOMPARE(a.show.flow->seed, std::uint64_t(42));
        QCOMPARE(sceneFlowStep(a, "rk4"), 0.1);
        QCOMPARE(sceneFlowStep(a, "midpoint"), kDefaultFlowStep);
        const std::string text = serializeScene(a);
        QCOMPARE(serializeScene(parseScene(text)), text);
        const Scene b = parseFlow(R"({"method": "rk4", "h": 0.02})");
        QCOMPARE(b.show.flow->tracers, 5000);
        QCOMPARE(sceneFlowStep(b, "rk4"), 0.02);
        QVERIFY(QString::fromStdString(serializeScene(b)).contains(R"("method": "rk4")"));
        const std::vector<TracerFlow> flows = sceneFlows(a);
        QCOMPARE(flows.size(), std::size_t(2));
        QCOMPARE(flows[0].setup().method, std::string("euler"));
        QCOMPARE(flows[1].count(), 300);
        // A scene without a flow writes no "flow".
        Scene none = a;
        none.show.flow.reset();
        QVERIFY(!QString::fromStdString(serializeScene(none)).contains("flow"));
    }

    void workIsBounded_data()
    {
        QTest::addColumn<QString>("flow");
        QTest::addColumn<QString>("error");
        // tracers × methods × ⌈length/h⌉ over the span (10), a lifetime, one frame: 2e9, 2e9, 5e7.
        QTest::newRow("h = 1e-9 over the span") << R"({"tracers": 100000, "method": "rk4", "h": 1e-9})"
                                               << "show.flow: 100000 tracers stepped over the time span (rk4 h = 1e-09) make 1e+15 tracer steps, more than 2e+09";
        QTest::newRow("two methods, 1e-4") << R"({"tracers": 100000, "method": ["euler", "rk4"], "h": 1e-4})"
                                          << "show.flow: 100000 tracers stepped over the time span (euler h = 0.0001, rk4 h = 0.0001) make 2e+10";
        QTest::newRow("within: 20,000 at 0.01") << R"({"tracers": 20000, "method": "rk4", "h": 0.01})" << "";
    }

    /// A flow whose tracer steps no picture could take in seconds is refused before a step, with
    /// the count and what to change (an export, an animation or the window would stop answering).
    void workIsBounded()
    {
        QFETCH(QString, flow);
        QFETCH(QString, error);
        const Scene scene = parseFlow(flow);
        QCOMPARE(scene.time.t1 - scene.time.t0, 10.0);
        const auto problem = flowWorkProblem(scene);
        if (error.isEmpty()) {
            QVERIFY2(!problem, problem ? problem->c_str() : "");
            QCOMPARE(sceneFlows(scene).size(), std::size_t(1));
            return;
        }
        QVERIFY(problem.has_value());
        QVERIFY2(QString::fromStdString(*problem).startsWith(error), problem->c_str());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sceneFlows(scene));
    }

    /// A flow needs the plane: a particle scene or a 3-D field is refused where the key is.
    void sceneKeyNeedsPlane()
    {
        const std::string text = R"({"fieldlab": 1, "field": {"kind": "preset", "name": "robertson"},
          "seeds": [], "show": {"flow": {}}})";
        try {
            parseScene(text);
            QFAIL("accepted");
        } catch (const SceneError &e) {
            QVERIFY2(QString(e.what()).startsWith("show.flow: needs a plane field of 2 components"), e.what());
        }
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestTracerFlow)
#include "test_tracer_flow.moc"
