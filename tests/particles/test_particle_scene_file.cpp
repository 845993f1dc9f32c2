// Particle scenes in files: they round-trip (parse ∘ serialize is the identity on the text, and the
// system they build is the same), and bad ones are refused with a SceneError naming the JSON path
// of the offending value — the exact messages the reader produces. ParticleSystem refuses the same
// definitions when built in code.

#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <stdexcept>
#include <string>

Q_DECLARE_METATYPE(fieldlab::ParticlesDef)

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// Five particles (the first pinned) and the given effects, as a scene file.
std::string particleScene(const std::string &effects, const std::string &extra = {},
                          const std::string &particles = R"({"x": [0, 0], "fixed": true}, {"x": [1, 0]},
                              {"x": [2, 0], "v": [0, 1]}, {"x": [3, 0], "mass": 2}, {"x": [4, 0]})")
{
    return R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [)" + particles + R"(], "effects": [)" +
           effects + "]}" + (extra.empty() ? "" : ", " + extra) + "}";
}

Scene richScene()
{
    Scene scene;
    scene.title = "Every particle effect";
    scene.description = "Round-trip fixture: five particles, one pinned, and one effect of each kind.";
    ParticlesDef def;
    def.particles = {particle(0, 1.5, 0, 0, 1, true), particle(0.5, 1.25, 0.1, -0.2, 0.3),
                     particle(1.0, 1.0, 0, 0, 2.5), particle(-0.75, 0.5, 1e-3, 0, 0.01), particle(2, 3, -1, 2, 7)};
    DragDef drag;
    drag.k = 0.05;
    ExpressionDef expression;
    expression.rhs = {"-a*y", "a*x + sin(t)"};
    expression.parameters = {{"a", 0.25}};
    FieldForceDef swirl;
    swirl.field = expression;
    swirl.scale = 0.5;
    FieldForceDef preset;
    preset.field = PresetFieldDef{"van-der-pol", {{"mu", 1.5}}};
    preset.scale = -0.1;
    DrawnFieldDef drawn;
    drawn.strokes = {{{0, 0}, {1, 0.5}, {2, 0.25}}};
    drawn.radius = 0.4;
    drawn.speed = 2;
    FieldForceDef painted;
    painted.field = drawn;
    painted.scale = 0.2;
    def.effects = {gravity(0.1, -9.81), drag, spring(0, 1, 300, 0.5, 0.2), spring(1, 2, 1e5, 0.35), spring(2, 4, 12.5, 0),
                   swirl, preset, painted, ground(-0.5, 0.85), ground(-2, 0)};
    scene.field = def;
    scene.view.x = {-3, 3};
    scene.view.y = {-1, 4};
    scene.time = {0, 2.5, 1.0 / 60};
    for (const SolverDef &s : {fixedDef("implicit-euler", 1.0 / 60, NewtonMode::Linearized), fixedDef("rk4", 0.001),
                               adaptiveDef("dopri5", 1e-8)}) {
        IntegratorDef integrator;
        integrator.solver = s;
        scene.integrators.push_back(integrator);
    }
    scene.integrators[1].expect = "non-finite";
    return scene;
}

} // namespace

class TestParticleSceneFile : public QObject {
    Q_OBJECT

private slots:
    void roundTrip_data();
    void roundTrip();
    void refused_data();
    void refused();
    void emptySeedsAccepted();
    void particleLimit();
    void systemRefusesTheSame_data();
    void systemRefusesTheSame();
};

void TestParticleSceneFile::roundTrip_data()
{
    QTest::addColumn<QString>("file"); // empty: the scene built in code

    QTest::newRow("built in code") << QString();
    QTest::newRow("19-stiff-spring-chain") << "19-stiff-spring-chain.json";
    QTest::newRow("20-cloth") << "20-cloth.json";
    QTest::newRow("21-bouncing-ball") << "21-bouncing-ball.json";
    QTest::newRow("28-cloth-3d") << "28-cloth-3d.json"; // "dimension": 3
}

void TestParticleSceneFile::roundTrip()
{
    QFETCH(QString, file);

    const Scene original =
        file.isEmpty() ? richScene() : loadSceneFile(std::string(FIELDLAB_SCENES_DIR) + "/" + file.toStdString());
    const std::string text = serializeScene(original);
    const Scene parsed = parseScene(text);
    const std::string again = serializeScene(parsed);
    QVERIFY2(again == text, "serializeScene(parseScene(text)) differs from text");

    // The particles and effects themselves came back, in order.
    const auto &a = std::get<ParticlesDef>(original.field);
    const auto &b = std::get<ParticlesDef>(parsed.field);
    QCOMPARE(b.dimension, a.dimension);
    QCOMPARE(b.particles.size(), a.particles.size());
    QCOMPARE(b.effects.size(), a.effects.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        QCOMPARE(b.particles[i].x, a.particles[i].x);
        QCOMPARE(b.particles[i].v, a.particles[i].v);
        QCOMPARE(b.particles[i].mass, a.particles[i].mass);
        QCOMPARE(b.particles[i].fixed, a.particles[i].fixed);
    }
    for (std::size_t i = 0; i < a.effects.size(); ++i) {
        QCOMPARE(QString(effectTypeName(b.effects[i])), QString(effectTypeName(a.effects[i])));
        if (const auto *s = std::get_if<SpringDef>(&a.effects[i])) {
            const auto &t = std::get<SpringDef>(b.effects[i]);
            QVERIFY(s->a == t.a && s->b == t.b && s->k == t.k && s->rest == t.rest && s->damping == t.damping);
        }
        if (const auto *g = std::get_if<GroundDef>(&a.effects[i])) {
            const auto &h = std::get<GroundDef>(b.effects[i]);
            QVERIFY(g->y == h.y && g->restitution == h.restitution);
        }
    }
    // And they build the same system: the same f, bit for bit, at the initial state and later.
    const ParticleSystem before(a), after(b);
    QCOMPARE(after.eventCount(), before.eventCount());
    const Vector x = before.initialState();
    QVERIFY(after.initialState() == x);
    Vector fa(x.size()), fb(x.size());
    for (double t : {0.0, 0.7}) {
        before.evaluate(t, x, fa);
        after.evaluate(t, x, fb);
        QVERIFY2(fa == fb, msg(QStringLiteral("f differs at t = %1 by %2").arg(t).arg((fa - fb).cwiseAbs().maxCoeff())));
    }
}

void TestParticleSceneFile::refused_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");

    const std::string spring = R"({"type": "spring", "a": 0, "b": 1, "k": 100})";
    auto row = [](const char *tag, const std::string &text, const char *message) {
        QTest::newRow(tag) << QString::fromStdString(text) << QString::fromUtf8(message);
    };
    row("spring index out of range",
        particleScene(R"({"type": "gravity"}, {"type": "drag"}, {"type": "ground"}, {"type": "spring", "a": 5, "b": 0})"),
        "field.effects[3].a: must be a particle index from 0 to 4");
    row("spring index negative", particleScene(R"({"type": "spring", "a": 0, "b": -1})"),
        "field.effects[0].b: must be a particle index from 0 to 4");
    row("spring index not whole", particleScene(R"({"type": "spring", "a": 1.5, "b": 0})"),
        "field.effects[0].a: must be a particle index from 0 to 4");
    row("spring index not a number", particleScene(R"({"type": "spring", "a": "0", "b": 1})"),
        "field.effects[0].a: must be a number, not a string");
    row("spring end missing", particleScene(R"({"type": "spring", "a": 0})"), "field.effects[0].b: is missing");
    row("spring to itself", particleScene(R"({"type": "spring", "a": 2, "b": 2})"),
        "field.effects[0].b: a spring joins two different particles");
    row("spring stiffness zero", particleScene(R"({"type": "spring", "a": 0, "b": 1, "k": 0})"),
        "field.effects[0].k: must be a positive number");
    row("spring rest negative", particleScene(R"({"type": "spring", "a": 0, "b": 1, "rest": -0.5})"),
        "field.effects[0].rest: must not be negative");
    row("spring damping negative", particleScene(spring + R"(, {"type": "spring", "a": 0, "b": 1, "damping": -1})"),
        "field.effects[1].damping: must not be negative");
    row("mass zero", particleScene("", {}, R"({"x": [0, 0]}, {"x": [1, 0], "mass": 0})"),
        "field.particles[1].mass: must be a positive number");
    row("mass negative", particleScene("", {}, R"({"x": [0, 0], "mass": -2})"),
        "field.particles[0].mass: must be a positive number");
    row("mass not a number", particleScene("", {}, R"({"x": [0, 0], "mass": "heavy"})"),
        "field.particles[0].mass: must be a positive number");
    row("restitution above 1", particleScene(R"({"type": "ground", "y": 0, "restitution": 1.5})"),
        "field.effects[0].restitution: must be between 0 and 1");
    row("restitution negative", particleScene(spring + R"(, {"type": "ground", "restitution": -0.1})"),
        "field.effects[1].restitution: must be between 0 and 1");
    row("unknown effect type", particleScene(R"({"type": "gravity"}, {"type": "magnet", "strength": 3})"),
        "field.effects[1].type: unknown effect 'magnet' (gravity, drag, wind, spring, field-force or ground)");
    row("effect without type", particleScene(R"({"g": [0, -1]})"), "field.effects[0].type: is missing");
    row("unknown key in an effect", particleScene(R"({"type": "gravity", "g": [0, -1], "mass": 2})"),
        "field.effects[0].mass: unknown key");
    row("drag negative", particleScene(R"({"type": "drag", "k": -0.1})"), "field.effects[0].k: must not be negative");
    row("gravity not a vector", particleScene(R"({"type": "gravity", "g": [0, -9.81, 0]})"),
        "field.effects[0].g: has 3 numbers (at most 2)");
    row("seeds given", particleScene(spring, R"("seeds": [[0, 0, 1, 0]])"),
        "seeds: a particle scene takes its initial state from its particles: leave seeds empty");
    row("seeds not an array", particleScene(spring, R"("seeds": {})"),
        "seeds: a particle scene takes its initial state from its particles: leave seeds empty");
    row("field-force with a 3-D field",
        particleScene(R"({"type": "field-force", "field": {"kind": "expression", "variables": ["x", "y", "z"],
                                                            "rhs": ["y", "z", "x"]}})"),
        "field.effects[0].field: must be a 2-D field");
    row("field-force with a 1-D field",
        particleScene(spring + R"(, {"type": "field-force", "field": {"kind": "expression", "variables": ["x"],
                                                                       "rhs": ["-x"]}, "scale": 2})"),
        "field.effects[1].field: must be a 2-D field");
    row("field-force with particles",
        particleScene(R"({"type": "field-force", "field": {"kind": "particles", "particles": [{"x": [0, 0]}]}})"),
        "field.effects[0].field.kind: a field force takes a plane field, not particles");
    row("field-force with a bad expression",
        particleScene(R"({"type": "field-force", "field": {"kind": "expression", "rhs": ["y", "x +"]}})"),
        "field.effects[0].field.rhs[1]: unexpected end of expression at 3"); // the parser's words, under its path
    row("no particles", particleScene("", {}, ""), "field.particles: needs at least one particle");
    row("particle without position", particleScene("", {}, R"({"v": [0, 0]})"), "field.particles[0].x: is missing");
    row("particle position too long", particleScene("", {}, R"({"x": [0, 0, 0]})"),
        "field.particles[0].x: has 3 numbers (at most 2)");
    row("particle position too short", particleScene("", {}, R"({"x": [0]})"),
        "field.particles[0].x: must be a vector [x, y]");
    row("particle unknown key", particleScene("", {}, R"({"x": [0, 0]}, {"x": [1, 0], "charge": 1})"),
        "field.particles[1].charge: unknown key");
    row("fixed not a boolean", particleScene("", {}, R"({"x": [0, 0], "fixed": 1})"),
        "field.particles[0].fixed: must be true or false, not a number");
    row("view axis beyond the state", particleScene(spring, R"("view": {"axes": [0, 20]})"),
        "view.axes[1]: must be a component index from 0 to 19");
}

void TestParticleSceneFile::refused()
{
    QFETCH(QString, text);
    QFETCH(QString, message);

    const std::string got = sceneVerdict(text.toStdString());
    QCOMPARE(QString::fromStdString(got), message);
}

void TestParticleSceneFile::emptySeedsAccepted()
{
    // The converse of "seeds given": an empty list is what the gallery files write.
    const std::string text = particleScene(R"({"type": "spring", "a": 0, "b": 1})", R"("seeds": [])");
    QCOMPARE(QString::fromStdString(sceneVerdict(text)), QStringLiteral("ok"));
    const Scene scene = parseScene(text);
    const auto states = initialStates(scene);
    QCOMPARE(states.size(), std::size_t(1));
    QCOMPARE(states[0].size(), std::size_t(20)); // 4 N for N = 5
    QCOMPARE(states[0][2 * 5 + 5], 1.0);          // vy of particle 2
}

void TestParticleSceneFile::particleLimit()
{
    SceneLimits limits;
    limits.particles = 4;
    QCOMPARE(QString::fromStdString(sceneVerdict(particleScene(""), limits)),
             QStringLiteral("field.particles: has 5 particles (at most 4)"));
    limits.particles = 5;
    limits.effects = 1;
    QCOMPARE(QString::fromStdString(sceneVerdict(particleScene(R"({"type": "gravity"}, {"type": "drag"})"), limits)),
             QStringLiteral("field.effects: has 2 effects (at most 1)"));
}

void TestParticleSceneFile::systemRefusesTheSame_data()
{
    QTest::addColumn<ParticlesDef>("def");
    QTest::addColumn<QString>("message");

    ParticlesDef five;
    for (int i = 0; i < 5; ++i)
        five.particles.push_back(particle(i, 0));

    ParticlesDef outOfRange = five;
    outOfRange.effects = {gravity(0, -1), DragDef{}, spring(0, 5, 10, 1)};
    QTest::newRow("spring index out of range") << outOfRange << "effects[2]: a spring joins two different existing particles";
    ParticlesDef self = five;
    self.effects = {spring(3, 3, 10, 1)};
    QTest::newRow("spring to itself") << self << "effects[0]: a spring joins two different existing particles";
    ParticlesDef massless = five;
    massless.particles[1].mass = 0;
    QTest::newRow("mass zero") << massless << "particles[1].mass: must be a positive number";
    ParticlesDef nanMass = five;
    nanMass.particles[4].mass = std::nan("");
    QTest::newRow("mass NaN") << nanMass << "particles[4].mass: must be a positive number";
    QTest::newRow("no particles") << ParticlesDef{} << "a particle scene needs at least one particle";
    ParticlesDef threeD = five;
    ExpressionDef field;
    field.variables = {"x", "y", "z"};
    field.rhs = {"y", "z", "x"};
    FieldForceDef force;
    force.field = field;
    threeD.effects = {gravity(0, -1), force};
    QTest::newRow("field-force with a 3-D field") << threeD << "effects[1].field: must be a 2-D field";
}

void TestParticleSceneFile::systemRefusesTheSame()
{
    QFETCH(ParticlesDef, def);
    QFETCH(QString, message);

    QString got = QStringLiteral("built without complaint");
    try {
        ParticleSystem system(def);
    } catch (const std::invalid_argument &e) {
        got = QString::fromUtf8(e.what());
    } catch (const std::exception &e) {
        got = QStringLiteral("not std::invalid_argument: ") + e.what();
    }
    QCOMPARE(got, message);
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleSceneFile)
#include "test_particle_scene_file.moc"
