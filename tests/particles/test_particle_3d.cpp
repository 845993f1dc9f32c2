// Particles in space ("dimension": 3, METHODS.md §11): X = (positions, velocities), 3 components
// per particle, every effect in its 3-D form, held to the same closed forms as in the plane.
//
// Theory:
// - Projectile: p(t) = p0 + v0 t + g t²/2, v(t) = v0 + g t, exact for every method of order ≥ 2
//   (the solution is a quadratic in t); implicit Euler's positions carry exactly +g h t/2 in every
//   component (test_particle_projectile.cpp derives it), its velocities none. What is left is
//   round-off: 100 steps on a state of size ≤ 10 stay below 1e-12. Only gravity is named, so only
//   gravity is evaluated: once per f evaluation, every other type exactly zero times.
// - A tilted ground n̂·x = d: the height along the normal, η = n̂·x − d, obeys η'' = g·n̂ (a
//   constant), whatever the tangential motion does; the impact maps η' → −e η'. So η is the 1-D
//   bouncing ball under g_n = g·n̂: dropped from η = H at rest (along n̂), its apex after impact k
//   is e^{2k} H, and the ratio of successive apexes is e² exactly.
// - A free spring pair: F_a = −F_b, so the momentum Σ m v is constant in all three components.
//   Every Runge–Kutta method keeps linear invariants exactly; the reduced implicit forms do too
//   (the columns of ∂F/∂x and ∂F/∂v sum to zero over the two ends, so Σ M Δv = h Σ F = 0), up to
//   round-off: 1e-12 relative.
// - The 3-D cloth (k/m = 5000 s⁻², ω ≈ 71 s⁻¹): at h = 1/30, hω ≈ 2.4, explicit Euler amplifies
//   every spring mode (|1 + i hω| > 1) and ends non-finite; implicit Euler is stable at any h.

#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>
#include <string>

Q_DECLARE_METATYPE(fieldlab::ParticlesDef)

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

constexpr double kG = -9.81;

SpaceVector unit(const SpaceVector &v)
{
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / length, v[1] / length, v[2] / length};
}

double dot(const SpaceVector &a, const SpaceVector &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Scene sceneOf(const ParticlesDef &particles, double t1, const SolverDef &solver)
{
    Scene scene;
    scene.title = "particles in 3-D";
    scene.field = particles;
    scene.time.t0 = 0;
    scene.time.t1 = t1;
    IntegratorDef integrator;
    integrator.solver = solver;
    scene.integrators.push_back(integrator);
    return scene;
}

/// A particle scene file of the given dimension key (empty: none), particles and effects.
std::string sceneText(const std::string &dimension, const std::string &particles, const std::string &effects)
{
    return R"({"fieldlab": 1, "field": {"kind": "particles", )" + (dimension.empty() ? "" : "\"dimension\": " + dimension + ", ") +
           R"("particles": [)" + particles + R"(], "effects": [)" + effects + "]}}";
}

/// The scene files of the gallery and of the fuzz corpus (which holds the hostile and edge cases).
QStringList sceneFiles()
{
    QStringList files;
    for (const QString &dir : {QStringLiteral(FIELDLAB_SCENES_DIR), QStringLiteral(FIELDLAB_CORPUS_DIR)})
        for (const QString &f : QDir(dir).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
            files << QDir(dir).filePath(f);
    return files;
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestParticle3d : public QObject {
    Q_OBJECT

private slots:
    void projectile_data();
    void projectile();
    void tiltedGroundApexRatio_data();
    void tiltedGroundApexRatio();
    void springPairKeepsMomentum_data();
    void springPairKeepsMomentum();
    void clothImplicitBoundedExplicitBlowsUp();
    void reducedMatchesDense_data();
    void reducedMatchesDense();
    void badInput_data();
    void badInput();
    void builtInCodeRefused_data();
    void builtInCodeRefused();
    void threeDimensionalRoundTrip();
    void planeScenesSaveAsBefore_data();
    void planeScenesSaveAsBefore();
    void goldenPlaneScene();
};

void TestParticle3d::projectile_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");    // 0: adaptive
    QTest::addColumn<double>("bias"); // position error = bias · g · h · t / 2 per component

    QTest::newRow("rk4 h=0.01") << "rk4" << 0.01 << 0.0;
    QTest::newRow("dopri5 adaptive") << "dopri5" << 0.0 << 0.0;
    QTest::newRow("implicit-euler h=0.01 (reduced)") << "implicit-euler" << 0.01 << 1.0;
    QTest::newRow("implicit-trapezoid h=0.01 (reduced)") << "implicit-trapezoid" << 0.01 << 0.0;
    QTest::newRow("implicit-midpoint h=0.01 (reduced)") << "implicit-midpoint" << 0.01 << 0.0;
    QTest::newRow("radau5 adaptive") << "radau5" << 0.0 << 0.0;
}

void TestParticle3d::projectile()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(double, bias);

    const SpaceVector p0{0.5, 1, -2}, v0{3, 4, -1.5}, g{0.7, kG, 1.2};
    ParticlesDef def;
    def.dimension = 3;
    def.particles = {particle3(p0, v0)};
    def.effects = {GravityDef{g}};
    const double t1 = 1.0;
    const SolverDef solver = h > 0 ? fixedDef(method.toStdString(), h) : adaptiveDef(method.toStdString(), 1e-8);
    const std::vector<SceneRun> runs = solveScene(sceneOf(def, t1, solver), OutputDef{});
    QCOMPARE(runs.size(), std::size_t(1));
    const SceneRun &run = runs[0];
    QVERIFY2(run.result.status == RunStatus::Ok, msg(describe(run.result)));
    QCOMPARE(run.trajectory.dimension, 6);
    QCOMPARE(run.trajectory.times.back(), t1);

    const Vector x = lastState(run.trajectory);
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
        const double position = p0[c] + v0[c] * t1 + 0.5 * g[c] * t1 * t1 + bias * g[c] * h * t1 / 2;
        worst = std::max({worst, std::abs(x[c] - position), std::abs(x[3 + c] - (v0[c] + g[c] * t1))});
    }
    const auto &e = run.effectEvaluations;
    const QString report = QStringLiteral("%1: final (%2, %3, %4), worst residual %5; gravity %6 evaluations, fEvals %7")
                               .arg(method)
                               .arg(x[0], 0, 'g', 17).arg(x[1], 0, 'g', 17).arg(x[2], 0, 'g', 17)
                               .arg(worst, 0, 'e', 2)
                               .arg(e.at("gravity")).arg(run.result.stats.fEvals);
    qInfo("%s", qPrintable(report));
    QVERIFY2(worst <= 1e-12, msg(report));
    // Only gravity is built and evaluated: once per f evaluation; nothing else, ever.
    QVERIFY2(e.at("gravity") > 0 && e.at("gravity") == run.result.stats.fEvals, msg(report));
    for (const char *type : {"drag", "wind", "spring", "field-force", "ground"})
        QVERIFY2(e.at(type) == 0, msg(report + " " + type));
}

void TestParticle3d::tiltedGroundApexRatio_data()
{
    QTest::addColumn<double>("nx");
    QTest::addColumn<double>("ny");
    QTest::addColumn<double>("nz");
    QTest::addColumn<double>("restitution");

    QTest::newRow("level plane, e = 0.8") << 0.0 << 1.0 << 0.0 << 0.8;
    QTest::newRow("tilted (1, 2, 0.5), e = 0.8") << 1.0 << 2.0 << 0.5 << 0.8;
    QTest::newRow("tilted (-0.3, 1, 0.6), e = 0.6") << -0.3 << 1.0 << 0.6 << 0.6;
}

void TestParticle3d::tiltedGroundApexRatio()
{
    QFETCH(double, nx);
    QFETCH(double, ny);
    QFETCH(double, nz);
    QFETCH(double, restitution);

    const double e = restitution, H = 1.0, offset = -0.25;
    const SpaceVector n = unit({nx, ny, nz});
    // Released at height H along the normal above a point of the plane, moving along the plane
    // (its velocity ⟂ n̂): the normal motion is the 1-D drop, the tangential one only slides.
    SpaceVector foot{0.3, 0, -0.2};
    const double off = dot(foot, n);
    for (int c = 0; c < 3; ++c)
        foot[c] += (offset - off) * n[c]; // on the plane: n̂·foot = offset
    const SpaceVector p0{foot[0] + H * n[0], foot[1] + H * n[1], foot[2] + H * n[2]};
    SpaceVector slide{n[1], -n[0], 0}; // ⟂ n̂
    if (dot(slide, slide) == 0)
        slide = {1, 0, 0};
    slide = unit(slide);
    const SpaceVector v0{0.4 * slide[0], 0.4 * slide[1], 0.4 * slide[2]};

    ParticlesDef def;
    def.dimension = 3;
    def.particles = {particle3(p0, v0)};
    GroundDef ground;
    ground.normal = {nx, ny, nz}; // not unit: the system normalises it
    ground.y = offset; // along the unit normal
    ground.restitution = e;
    def.effects = {GravityDef{{0, kG, 0}}, ground};
    const ParticleSystem system(def);

    const double gn = kG * n[1]; // g·n̂ < 0
    const double vImpact = std::sqrt(2 * -gn * H);
    std::vector<double> impacts{std::sqrt(2 * H / -gn)};
    for (int k = 1; k <= 5; ++k)
        impacts.push_back(impacts.back() + 2 * std::pow(e, k) * vImpact / -gn);
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = 1e-3;
    output.frameMode = FrameMode::Hermite;
    Trajectory trajectory;
    const RunResult result = run(system, adaptiveDef("dopri5", 1e-10), 0, 0.5 * (impacts[4] + impacts[5]),
                                 system.initialState(), trajectory, output);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));

    auto height = [&](std::size_t i) {
        const Vector s = trajectory.state(i);
        return n[0] * s[0] + n[1] * s[1] + n[2] * s[2] - offset;
    };
    double lowest = 0;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        lowest = std::min(lowest, height(i));
    }
    // The highest frame between impacts k and k+1, refined by the parabola through it and its
    // neighbours (exact for a parabola; the frame alone is within |g_n| Δf²/8 of the apex).
    std::vector<double> apexes, ratios;
    double worst = 0;
    for (int k = 1; k <= 4; ++k) {
        std::size_t best = 0;
        double top = -1;
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            if (trajectory.times[i] > impacts[k - 1] + 0.01 && trajectory.times[i] < impacts[k] - 0.01 && height(i) > top) {
                top = height(i);
                best = i;
            }
        QVERIFY2(best > 0 && best + 1 < trajectory.size(), msg(QStringLiteral("no apex after impact %1").arg(k)));
        const double y0 = height(best - 1), y1 = top, y2 = height(best + 1);
        const double apex = y1 - (y2 - y0) * (y2 - y0) / (8 * (y0 - 2 * y1 + y2));
        apexes.push_back(apex);
        if (k > 1)
            ratios.push_back(apex / apexes[apexes.size() - 2]);
        worst = std::max(worst, std::abs(apex / (std::pow(e, 2 * k) * H) - 1));
    }
    const QString report = QStringLiteral("n = (%1, %2, %3): apexes along n %4 m, ratios %5 (e² = %6), worst relative error %7, lowest %8 m")
                               .arg(n[0]).arg(n[1]).arg(n[2])
                               .arg(list(apexes, 9), list(ratios, 9))
                               .arg(e * e)
                               .arg(worst, 0, 'e', 2)
                               .arg(lowest, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    // The motion between impacts is a quadratic, which dopri5 and the Hermite frames reproduce to
    // round-off; what is left is where the impacts are located (to about 1e-12 s, measured 4e-14
    // relative on the apexes): 1e-9 with margin, 1e5 times tighter than the plane's frame test.
    QVERIFY2(worst <= 1e-9, msg(report));
    for (double r : ratios)
        QVERIFY2(std::abs(r / (e * e) - 1) <= 1e-9, msg(report));
    QVERIFY2(lowest >= -1e-9, msg(report)); // never through the plane
}

void TestParticle3d::springPairKeepsMomentum_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("newton");

    QTest::newRow("rk4") << "rk4" << "full";
    QTest::newRow("dopri5") << "dopri5" << "full";
    QTest::newRow("implicit-euler linearized (reduced)") << "implicit-euler" << "linearized";
    QTest::newRow("implicit-euler full Newton (reduced)") << "implicit-euler" << "full";
    QTest::newRow("implicit-midpoint linearized (reduced)") << "implicit-midpoint" << "linearized";
    QTest::newRow("radau5") << "radau5" << "full";
}

void TestParticle3d::springPairKeepsMomentum()
{
    QFETCH(QString, method);
    QFETCH(QString, newton);

    ParticlesDef def;
    def.dimension = 3;
    def.particles = {particle3({0, 0.2, -0.1}, {0.3, -1.1, 0.8}, 1.0), particle3({0.9, -0.4, 0.5}, {-0.5, 0.7, 1.9}, 2.5)};
    def.effects = {spring(0, 1, 40, 0.6, 0.3)};
    const ParticleSystem system(def);
    const bool adaptive = method == "dopri5" || method == "radau5";
    const SolverDef solver = adaptive ? adaptiveDef(method.toStdString(), 1e-9)
                                      : fixedDef(method.toStdString(), 0.01, newtonMode(newton));
    Trajectory trajectory;
    const RunResult result = run(system, solver, 0, 3, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    const double masses[2] = {1.0, 2.5};
    auto momentum = [&](const Vector &X) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int i = 0; i < 2; ++i)
            p += masses[i] * X.segment<3>(6 + 3 * i);
        return p;
    };
    const Eigen::Vector3d p0 = momentum(system.initialState());
    double drift = 0;
    for (std::size_t i = 0; i < trajectory.size(); ++i)
        drift = std::max(drift, (momentum(trajectory.state(i)) - p0).cwiseAbs().maxCoeff() / p0.norm());
    // The spring did work: the ends moved apart and back (so that a constant momentum is not trivial).
    const Vector end = lastState(trajectory);
    const double length = (end.segment<3>(0) - end.segment<3>(3)).norm();
    const QString report = QStringLiteral("%1 (%2): p0 = (%3, %4, %5), largest relative drift %6 over %7 samples, end length %8")
                               .arg(method, newton)
                               .arg(p0[0]).arg(p0[1]).arg(p0[2])
                               .arg(drift, 0, 'e', 2)
                               .arg(trajectory.size())
                               .arg(length);
    qInfo("%s", qPrintable(report));
    QVERIFY2(drift <= 1e-12, msg(report));
    QVERIFY2(std::abs(length - (Eigen::Vector3d(0, 0.2, -0.1) - Eigen::Vector3d(0.9, -0.4, 0.5)).norm()) > 1e-3, msg(report));
}

void TestParticle3d::clothImplicitBoundedExplicitBlowsUp()
{
    const int side = 10;
    const double s = 0.2, h = 1.0 / 30, t1 = 10;
    const ParticlesDef def = cloth3d(side, s);
    const ParticleSystem system(def);
    QCOMPARE(system.dimension(), 6 * side * side);
    // The farthest a particle can hang from the pin at the origin: the diagonal, 50 % stretched.
    const double reach = 1.5 * std::sqrt(2.0) * (side - 1) * s;

    Trajectory implicitRun;
    const RunResult implicitResult = run(system, fixedDef("implicit-euler", h, NewtonMode::Linearized), 0, t1,
                                         system.initialState(), implicitRun);
    QVERIFY2(implicitResult.status == RunStatus::Ok, msg(describe(implicitResult)));
    QCOMPARE(implicitRun.times.back(), t1);
    double farthest = 0, lowest = 0, depth = 0;
    for (std::size_t i = 0; i < implicitRun.size(); ++i) {
        const Vector X = implicitRun.state(i);
        QVERIFY2(X.allFinite(), msg(QStringLiteral("implicit Euler: non-finite at t = %1").arg(implicitRun.times[i])));
        for (int p = 0; p < side * side; ++p)
            farthest = std::max(farthest, X.segment<3>(3 * p).norm());
    }
    const Vector end = lastState(implicitRun);
    for (int p = 0; p < side * side; ++p) {
        lowest = std::min(lowest, end[3 * p + 1]);
        depth = std::max(depth, std::abs(end[3 * p + 2]));
    }
    Trajectory explicitRun;
    const RunResult explicitResult = run(system, fixedDef("euler", h), 0, t1, system.initialState(), explicitRun);
    const QString report = QStringLiteral("3-D cloth %1 x %1, h = 1/30: implicit Euler %2 steps, farthest %3 m (reach %4), lowest y %5 m; "
                                          "explicit Euler %6 at t = %7 (%8)")
                               .arg(side).arg(implicitResult.stats.accepted)
                               .arg(farthest, 0, 'f', 3).arg(reach, 0, 'f', 3).arg(lowest, 0, 'f', 3)
                               .arg(QString::fromStdString(runStatusName(explicitResult.status)))
                               .arg(explicitResult.tEnd, 0, 'f', 3)
                               .arg(QString::fromStdString(explicitResult.message));
    qInfo("%s", qPrintable(report));
    QVERIFY2(farthest <= reach, msg(report));
    QVERIFY2(lowest < -0.5 * (side - 1) * s, msg(report)); // it fell and hangs below its pins
    QVERIFY2(depth > 0, msg(report));                      // still a sheet in space, not a line
    QVERIFY2(explicitResult.status == RunStatus::NonFinite, msg(report));
    QVERIFY2(explicitResult.tEnd < t1, msg(report));
}

void TestParticle3d::reducedMatchesDense_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("newton");

    QTest::newRow("implicit-euler linearized") << "implicit-euler" << "linearized";
    QTest::newRow("implicit-euler full") << "implicit-euler" << "full";
    QTest::newRow("implicit-trapezoid linearized") << "implicit-trapezoid" << "linearized";
    QTest::newRow("implicit-midpoint full") << "implicit-midpoint" << "full";
}

/// The reduced 3N × 3N form (3 × 3 blocks per spring, ReducedImplicit) and the dense 6N × 6N
/// OneStageImplicit on the same particles (DenseView) solve the same equations: their runs agree
/// to round-off (1e-10 relative over 100 steps, as test_particle_reduced holds the plane's).
void TestParticle3d::reducedMatchesDense()
{
    QFETCH(QString, method);
    QFETCH(QString, newton);

    ParticlesDef def;
    def.dimension = 3;
    def.particles = {particle3({0, 0, 0}, {0, 0, 0}, 1, true), particle3({0.8, -0.3, 0.4}, {0.2, 0.5, -0.3}, 0.7),
                     particle3({1.5, -0.9, -0.2}, {-0.4, 0.1, 0.6}, 1.3)};
    def.effects = {GravityDef{{0, kG, 0}}, spring(0, 1, 200, 0.7, 0.4), spring(1, 2, 150, 0.8, 0.2), DragDef{0.05}};
    const ParticleSystem particles(def);
    const DenseView view(particles);
    const SolverDef solver = fixedDef(method.toStdString(), 0.01, newtonMode(newton));
    Trajectory reduced, dense;
    const RunResult r = run(particles, solver, 0, 1, particles.initialState(), reduced);
    const RunResult d = run(view, solver, 0, 1, particles.initialState(), dense);
    QVERIFY2(r.status == RunStatus::Ok, msg("reduced: " + describe(r)));
    QVERIFY2(d.status == RunStatus::Ok, msg("dense: " + describe(d)));
    QCOMPARE(reduced.size(), dense.size());
    double gap = 0, scale = 1;
    for (std::size_t i = 0; i < reduced.size(); ++i) {
        gap = std::max(gap, (reduced.state(i) - dense.state(i)).cwiseAbs().maxCoeff());
        scale = std::max(scale, reduced.state(i).cwiseAbs().maxCoeff());
    }
    const QString report = QStringLiteral("%1 (%2): max |reduced − dense| / max |X| = %3; Newton iterations %4 / %5")
                               .arg(method, newton).arg(gap / scale, 0, 'e', 2)
                               .arg(r.stats.newtonIterations).arg(d.stats.newtonIterations);
    qInfo("%s", qPrintable(report));
    QVERIFY2(gap / scale <= 1e-10, msg(report));
}

void TestParticle3d::badInput_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    const std::string ball = R"({"x": [0, 1, 0]})";
    auto row = [](const char *tag, const std::string &text, const char *message) {
        QTest::newRow(tag) << QString::fromStdString(text) << QString::fromUtf8(message);
    };
    row("dimension 4", sceneText("4", ball, ""), "field.dimension: must be 2 or 3 (the plane or space)");
    row("dimension 2.5", sceneText("2.5", ball, ""), "field.dimension: must be 2 or 3 (the plane or space)");
    row("dimension a word", sceneText("\"3\"", ball, ""), "field.dimension: must be a number, not a string");
    row("gravity of 2 components in 3-D", sceneText("3", ball, R"({"type": "gravity", "g": [0, -9.81]})"),
        "field.effects[0].g: must be a vector [x, y, z] (the scene's dimension is 3)");
    row("wind of 4 components in 3-D", sceneText("3", ball, R"({"type": "gravity"}, {"type": "wind", "w": [1, 0, 0, 0], "k": 0.1})"),
        "field.effects[1].w: must be a vector [x, y, z] (the scene's dimension is 3)");
    row("position of 2 in 3-D", sceneText("3", R"({"x": [0, 1, 0]}, {"x": [0, 1]})", ""),
        "field.particles[1].x: must be a vector [x, y, z] (the scene's dimension is 3)");
    row("velocity of 2 in 3-D", sceneText("3", R"({"x": [0, 1, 0], "v": [1, 0]})", ""),
        "field.particles[0].v: must be a vector [x, y, z] (the scene's dimension is 3)");
    row("position of 3 in 2-D", sceneText("", R"({"x": [0, 1, 0]})", ""), "field.particles[0].x: has 3 numbers (at most 2)");
    row("zero ground normal", sceneText("3", ball, R"({"type": "ground", "normal": [0, 0, 0], "offset": 0})"),
        "field.effects[0].normal: must be a non-zero vector (the plane's normal)");
    row("ground without normal in 3-D", sceneText("3", ball, R"({"type": "ground", "offset": 0})"),
        "field.effects[0].normal: is missing");
    row("ground height y in 3-D", sceneText("3", ball, R"({"type": "ground", "normal": [0, 1, 0], "y": 0})"),
        "field.effects[0].y: unknown key");
    row("ground normal in 2-D", sceneText("", R"({"x": [0, 1]})", R"({"type": "ground", "normal": [0, 1]})"),
        "field.effects[0].normal: unknown key");
    // (1, 1, 0)/√2 · (0, −0.5, 0) = −0.354 < 0.1: below, though y = −0.5 is above a level floor at −1.
    row("particle below a tilted ground", sceneText("3", R"({"x": [0, 2, 0]}, {"x": [0, -0.5, 0]})",
                                                    R"({"type": "ground", "normal": [1, 1, 0], "offset": 0.1})"),
        "field.particles[1]: starts below the ground effects[0] (n·x = -0.353553 < 0.1)");
    row("field-force of a plane field in 3-D",
        sceneText("3", ball, R"({"type": "field-force", "field": {"kind": "expression", "rhs": ["-y", "x"]}})"),
        "field.effects[0].field: must be a 3-D field");
    row("field-force of 3 components in 3-D",
        sceneText("3", ball, R"({"type": "field-force", "field": {"kind": "expression", "variables": ["x", "y", "z"], "rhs": ["-y", "x", "-z"]}})"),
        "ok");
    row("a tilted ground, above it", sceneText("3", ball, R"({"type": "ground", "normal": [1, 1, 0], "offset": 0.1})"), "ok");
}

void TestParticle3d::badInput()
{
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(QString::fromStdString(sceneVerdict(text.toStdString())), message);
}

void TestParticle3d::builtInCodeRefused_data()
{
    QTest::addColumn<ParticlesDef>("def");
    QTest::addColumn<QString>("message");
    ParticlesDef four;
    four.dimension = 4;
    four.particles = {particle3({0, 0, 0})};
    QTest::newRow("dimension 4") << four << "dimension: must be 2 or 3, not 4";
    ParticlesDef flat = four;
    flat.dimension = 3;
    GroundDef ground;
    ground.normal = {0, 0, 0};
    flat.effects = {GravityDef{}, ground};
    QTest::newRow("zero ground normal") << flat << "effects[1].normal: must be a non-zero vector";
    ParticlesDef plane = flat;
    FieldForceDef force;
    ExpressionDef field;
    field.rhs = {"-y", "x"};
    force.field = field;
    plane.effects = {force};
    QTest::newRow("plane field force in 3-D") << plane << "effects[0].field: must be a 3-D field";
}

void TestParticle3d::builtInCodeRefused()
{
    QFETCH(ParticlesDef, def);
    QFETCH(QString, message);
    QCOMPARE(buildVerdict(def), message);
}

void TestParticle3d::threeDimensionalRoundTrip()
{
    // Every effect in its 3-D form; saved with "dimension": 3 and three numbers a vector, the
    // ground's normal unit; parse ∘ serialize is the identity on the text.
    const std::string text = sceneText(
        "3", R"({"x": [0, 2, 0.5], "fixed": true}, {"x": [0.5, 1.5, -0.25], "v": [0.1, 0, -0.3], "mass": 0.5})",
        R"({"type": "gravity", "g": [0, -9.81, 0.5]}, {"type": "drag", "k": 0.05}, {"type": "wind", "w": [1, 0, -2], "k": 0.1},
           {"type": "spring", "a": 0, "b": 1, "k": 30, "rest": 0.5},
           {"type": "field-force", "field": {"kind": "expression", "variables": ["x", "y", "z"], "rhs": ["-y", "x", "-z"]}},
           {"type": "ground", "normal": [0, 2, 0], "offset": -1, "restitution": 0.7})");
    const Scene scene = parseScene(text);
    const auto &def = std::get<ParticlesDef>(scene.field);
    QCOMPARE(def.dimension, 3);
    QCOMPARE(def.particles[1].x, (SpaceVector{0.5, 1.5, -0.25}));
    QCOMPARE(std::get<GroundDef>(def.effects[5]).normal, (SpaceVector{0, 1, 0}));
    const std::string saved = serializeScene(scene);
    QVERIFY2(saved.find("\"dimension\": 3") != std::string::npos, saved.c_str());
    QVERIFY2(saved.find("\"offset\": -1.0") != std::string::npos, saved.c_str());
    QCOMPARE(serializeScene(parseScene(saved)), saved);
    const ParticleSystem system(std::get<ParticlesDef>(parseScene(saved).field));
    QCOMPARE(system.dimension(), 12);
    QCOMPARE(system.variableNames()[2], std::string("z0"));
    QCOMPARE(system.variableNames()[11], std::string("vz1"));
}

void TestParticle3d::planeScenesSaveAsBefore_data()
{
    QTest::addColumn<QString>("file");
    for (const QString &f : sceneFiles())
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

/// Every 2-D scene of the gallery and the corpus saves as it did before "dimension" existed: no
/// such key, and a 2-D particle scene that says "dimension": 2 saves byte for byte as one that
/// does not (the golden file below pins those bytes to the ones written before this change).
void TestParticle3d::planeScenesSaveAsBefore()
{
    QFETCH(QString, file);
    Scene scene;
    try {
        scene = loadSceneFile(file.toStdString());
    } catch (const SceneError &) {
        QSKIP("a refused file (the corpus's hostile cases): nothing to save");
    }
    const std::string saved = serializeScene(scene);
    const auto *particles = std::get_if<ParticlesDef>(&scene.field);
    if (particles != nullptr && particles->dimension == 3) { // a scene in space says so
        QVERIFY2(saved.find("\"dimension\": 3") != std::string::npos, qPrintable(file));
        return;
    }
    QVERIFY2(saved.find("\"dimension\"") == std::string::npos, qPrintable(file));
    if (particles == nullptr)
        return;
    QCOMPARE(particles->dimension, 2);
    std::string explicitTwo = readBytes(file).toStdString();
    const std::size_t kind = explicitTwo.find("\"kind\": \"particles\"");
    QVERIFY(kind != std::string::npos);
    explicitTwo.insert(kind, "\"dimension\": 2, ");
    QCOMPARE(serializeScene(parseScene(explicitTwo)), saved);
}

void TestParticle3d::goldenPlaneScene()
{
    // every-effect-2d.saved.json is what the saver wrote of every-effect-2d.json before particles
    // had a dimension (every 2-D effect, a pinned particle, defaults filled in).
    const QString dir = QStringLiteral(FIELDLAB_PARTICLE_DATA_DIR);
    const Scene scene = loadSceneFile(QDir(dir).filePath(QStringLiteral("every-effect-2d.json")).toStdString());
    const QByteArray golden = readBytes(QDir(dir).filePath(QStringLiteral("every-effect-2d.saved.json")));
    QVERIFY(!golden.isEmpty());
    QCOMPARE(QByteArray::fromStdString(serializeScene(scene)), golden);
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticle3d)
#include "test_particle_3d.moc"
