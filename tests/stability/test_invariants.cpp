// Invariants: the built-in ones are conserved by a tight solve of their preset, Euler's energy on
// the oscillator grows by exactly (1 + h²ω²) per step, and a scene's "invariant" text round-trips
// through the file and is refused, with its JSON path, when it is not an expression of the field.

#include "fieldlab/integrator.h"
#include "fieldlab/invariant.h"
#include "fieldlab/presets.h"
#include "fieldlab/scene_file.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

Scene presetScene(const std::string &name)
{
    Scene scene;
    scene.field = PresetFieldDef{name, {}};
    return scene;
}

Vector presetX0(const PresetInfo &info) { return Eigen::Map<const Vector>(info.x0.data(), Eigen::Index(info.x0.size())); }

/// The largest |I(x(t)) − I(x0)| / |I(x0)| over the samples of a run.
double maxRelativeDrift(const Invariant &invariant, const Trajectory &trajectory)
{
    const double i0 = invariant.value(trajectory.times[0], trajectory.state(0));
    double drift = 0;
    for (std::size_t k = 0; k < trajectory.size(); ++k)
        drift = std::max(drift, std::abs(invariant.value(trajectory.times[k], trajectory.state(k)) - i0) / std::abs(i0));
    return drift;
}

const char *kTypedScene = R"({
  "fieldlab": 1,
  "field": {"kind": "expression", "variables": ["p", "q"], "rhs": ["-w*q", "w*p"], "parameters": {"w": 2}},
  "seeds": [[1, 0]],
  "invariant": "INVARIANT"
})";

std::string typedScene(const std::string &invariant)
{
    std::string text = kTypedScene;
    text.replace(text.find("INVARIANT"), 9, invariant);
    return text;
}

/// The error parseScene refuses text with (path "(accepted)" when it does not).
SceneError refusal(const std::string &text)
{
    try {
        parseScene(text);
    } catch (const SceneError &e) {
        return e;
    }
    return SceneError("(accepted)", "");
}

} // namespace

class TestInvariants : public QObject {
    Q_OBJECT

private slots:
    void conservedByATightSolve_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("name");
        QTest::newRow("harmonic") << "harmonic" << "energy";
        QTest::newRow("pendulum") << "pendulum" << "energy";
        QTest::newRow("arenstorf") << "arenstorf" << "Jacobi constant";
        QTest::newRow("lotka-volterra") << "lotka-volterra" << "first integral";
        QTest::newRow("rotation") << "rotation" << "radius²";
        QTest::newRow("center") << "center" << "x² + 2y²";
    }

    void conservedByATightSolve()
    {
        QFETCH(QString, preset);
        QFETCH(QString, name);
        const PresetInfo *info = findPreset(preset.toStdString());
        const auto invariant = sceneInvariant(presetScene(info->name));
        QVERIFY(invariant != nullptr);
        QCOMPARE(QString::fromStdString(invariant->info().name), name);
        // DOPRI5 at 1e-12 over the preset's own span (one Arenstorf period): the local errors add
        // up to well below 1e-8 of the invariant, while Euler (next test) changes it at O(h).
        SolverDef def;
        def.method = "dopri5";
        def.adaptive = true;
        def.tolerance.mode = ToleranceMode::Mixed;
        def.tolerance.atol = def.tolerance.rtol = 1e-12;
        const auto system = makePreset(info->name);
        Trajectory trajectory;
        const RunResult result = integrate(*system, def, {0, info->t1, presetX0(*info)}, {}, trajectory);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const double drift = maxRelativeDrift(*invariant, trajectory);
        QVERIFY2(drift < 1e-8, qPrintable(QString("relative drift %1").arg(drift)));
    }

    void eulerGainsEnergyByOnePlusHSquaredOmegaSquared()
    {
        // Euler on (v, −ω²x): E_{n+1} = (1 + h²ω²) E_n exactly.
        const double h = 0.05, omega = 1.5;
        Scene scene = presetScene("harmonic");
        scene.field = PresetFieldDef{"harmonic", {{"omega", omega}}};
        const auto invariant = sceneInvariant(scene);
        const auto system = makePreset("harmonic", {{"omega", omega}});
        SolverDef def;
        def.method = "euler";
        def.h = h;
        Vector x0(2);
        x0 << 1, 0.5;
        Trajectory trajectory;
        QCOMPARE(integrate(*system, def, {0, 100 * h, x0}, {}, trajectory).status, RunStatus::Ok);
        QCOMPARE(int(trajectory.size()), 101);
        const double e0 = invariant->value(0, x0);
        QCOMPARE(e0, 0.5 * 0.25 + 0.5 * omega * omega);
        const double expected = e0 * std::pow(1 + h * h * omega * omega, 100);
        QVERIFY(std::abs(invariant->value(trajectory.times.back(), trajectory.state(100)) / expected - 1) < 1e-9);
    }

    void galleryLessonsHaveTheirInvariant()
    {
        for (const char *file : {"04-harmonic-energy.json", "06-pendulum.json", "09-lotka-volterra.json",
                                 "10-arenstorf.json"}) {
            const Scene scene = loadSceneFile(std::string(FIELDLAB_SCENES_DIR "/").append(file));
            QVERIFY2(sceneInvariant(scene) != nullptr, file);
        }
        const Scene stiff = loadSceneFile(FIELDLAB_SCENES_DIR "/03-stiff-drift.json");
        QVERIFY(sceneInvariant(stiff) == nullptr);
    }

    void sceneKeyRoundTrips()
    {
        const Scene scene = parseScene(typedScene("p^2 + q^2"));
        QCOMPARE(QString::fromStdString(scene.invariant), QString("p^2 + q^2"));
        const Scene again = parseScene(serializeScene(scene));
        QCOMPARE(QString::fromStdString(again.invariant), QString("p^2 + q^2"));
        Vector x(2);
        x << 3, 4;
        QCOMPARE(sceneInvariant(again)->value(0, x), 25.0);
        // Without the key the file has none and writes none.
        QVERIFY(serializeScene(defaultScene()).find("invariant") == std::string::npos);
    }

    void badInvariantIsRefusedWithItsPath_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("reason");
        QTest::newRow("unknown variable") << "p^2 + z" << "unknown variable 'z' at 6";
        QTest::newRow("unfinished") << "p^2 +" << "unexpected end of expression at 5";
        QTest::newRow("empty parameter-less text") << "  " << "is empty";
    }

    void badInvariantIsRefusedWithItsPath()
    {
        QFETCH(QString, text);
        QFETCH(QString, reason);
        const SceneError e = refusal(typedScene(text.toStdString()));
        QCOMPARE(QString::fromStdString(e.path()), QString("invariant"));
        QCOMPARE(QString::fromStdString(e.reason()), reason);
    }

    void drawnFieldHasNoNamesForAnInvariant()
    {
        const char *text = R"({"fieldlab": 1, "field": {"kind": "drawn", "strokes": []}, "invariant": "x"})";
        QCOMPARE(QString::fromStdString(refusal(text).path()), QString("invariant"));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestInvariants)
#include "test_invariants.moc"
