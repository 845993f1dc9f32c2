// A scene's runs build each integrator's method once, for all its seeds and both halves of a run
// both ways: the trajectories are bit for bit those of a method built afresh for every run.

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QTest>

#include <cmath>

namespace fieldlab {

namespace {

Scene gallery(const QString &file, TimeDirection direction)
{
    Scene scene = loadSceneFile((QStringLiteral(FIELDLAB_SCENES_DIR "/") + file).toStdString());
    scene.time.direction = direction;
    return scene;
}

/// Every sample and step record the same, to the bit.
bool identical(const Trajectory &a, const Trajectory &b, QString &why)
{
    if (a.times != b.times || a.states != b.states) {
        why = QString("samples differ (%1 against %2)").arg(a.size()).arg(b.size());
        return false;
    }
    if (a.steps.size() != b.steps.size()) {
        why = QString("%1 step records against %2").arg(a.steps.size()).arg(b.steps.size());
        return false;
    }
    for (std::size_t i = 0; i < a.steps.size(); ++i)
        if (a.steps[i].t != b.steps[i].t || a.steps[i].h != b.steps[i].h || a.steps[i].accepted != b.steps[i].accepted) {
            why = QString("step record %1 differs").arg(i);
            return false;
        }
    return true;
}

/// The run of integrator i on seed j both ways, by two integrate() calls that each build the
/// method: the backward samples reversed, then the forward ones after the seed.
Trajectory bothWaysAfresh(const System &system, const Scene &scene, const SolverDef &solver, const Vector &x0,
                          const OutputDef &output)
{
    const std::vector<RunSpan> spans = directionSpans(scene.time);
    Trajectory backward, forward, joined;
    integrate(system, solver, {spans[0].t0, spans[0].t1, x0}, output, backward);
    integrate(system, solver, {spans[1].t0, spans[1].t1, x0}, output, forward);
    for (const StepRecord &step : backward.steps)
        joined.onStep(step);
    for (const StepRecord &step : forward.steps)
        joined.onStep(step);
    for (std::size_t k = backward.size(); k-- > 1;)
        joined.onSample(backward.times[k], backward.state(k));
    for (std::size_t k = 0; k < forward.size(); ++k)
        joined.onSample(forward.times[k], forward.state(k));
    return joined;
}

} // namespace

class TestSceneRuns : public QObject {
    Q_OBJECT

private slots:
    void oneMethodPerIntegrator_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("direction");
        for (const char *file : {"01-euler-spiral.json", "07-van-der-pol.json", "08-van-der-pol-stiff.json",
                                 "10-arenstorf.json", "12-saddle.json"}) {
            QTest::addRow("%s one way", file) << QString(file) << int(TimeDirection::OneWay);
            QTest::addRow("%s both ways", file) << QString(file) << int(TimeDirection::Both);
        }
    }
    void oneMethodPerIntegrator()
    {
        QFETCH(QString, file);
        QFETCH(int, direction);
        const Scene scene = gallery(file, TimeDirection(direction));
        OutputDef output;
        output.kind = OutputDef::Kind::StepsAndFrames;
        output.frameInterval = scene.time.frame;
        output.recordSteps = true;
        const std::vector<SceneRun> runs = solveScene(scene, output);
        QVERIFY(runs.size() >= 2);
        const auto system = buildSystem(scene.field);
        for (const SceneRun &run : runs) {
            const SolverDef &solver = scene.integrators[run.integrator].solver;
            const std::vector<double> &seed = scene.seeds[run.seed];
            const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
            Trajectory afresh;
            if (scene.time.direction == TimeDirection::Both) {
                afresh = bothWaysAfresh(*system, scene, solver, x0, output);
            } else {
                const RunResult result = integrate(*system, solver, {scene.time.t0, scene.time.t1, x0}, output, afresh);
                QCOMPARE(run.result.status, result.status);
                QCOMPARE(run.result.stats.fEvals, result.stats.fEvals);
            }
            QString why;
            QVERIFY2(identical(run.trajectory, afresh, why),
                     qPrintable(QString("%1 on seed %2: %3").arg(QString::fromStdString(solver.method)).arg(run.seed).arg(why)));
        }
    }

    /// Settings no method is built from end each run as integrate() ends it, in both forms.
    void unbuildableSettingsEndAsIntegrateEndsThem()
    {
        Scene scene = gallery("01-euler-spiral.json", TimeDirection::Both);
        scene.integrators[0].solver.h = -0.1;
        const auto system = buildSystem(scene.field);
        const std::vector<double> &seed = scene.seeds[0];
        const Vector x0 = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
        OutputDef output;
        Trajectory direct;
        const RunResult expected = integrate(*system, scene.integrators[0].solver,
                                             {scene.time.t0, directionSpans(scene.time)[0].t1, x0}, output, direct);
        QCOMPARE(expected.status, RunStatus::InvalidInput);
        for (const SceneRun &run : solveScene(scene, output))
            if (run.integrator == 0) {
                QCOMPARE(run.result.status, RunStatus::InvalidInput);
                QCOMPARE(QString::fromStdString(run.result.message), QString::fromStdString(expected.message));
                QCOMPARE(run.trajectory.size(), std::size_t(0));
            }
        Trajectory trajectory;
        const RunResult single = integrateInDirection(*system, scene, scene.integrators[0].solver, x0, output, trajectory);
        QCOMPARE(QString::fromStdString(single.message), QString::fromStdString(expected.message));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSceneRuns)
#include "test_scene_runs.moc"
