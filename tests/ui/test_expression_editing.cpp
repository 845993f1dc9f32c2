// Typing a field: a bad expression, typed key by key into ScenePanel::componentEditor(i), shows
// the error (component, reason, position) while the previous field stays in use — the scene's
// field unchanged, no run restarted, the canvas still paints; fixing it puts the new field in use
// and its runs are recomputed from it.
//
// The typed suffixes are chosen so that every prefix is invalid too: the panel tries the field once
// typing pauses (ScenePanel::kTypingPauseMs) or at Enter, and no intermediate text may sneak into
// use before the check however the keys are timed.

#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/scene_panel.h"

#include "fieldlab/scene_solver.h"

#include <QLineEdit>
#include <QTest>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// x' = 10(y − x), y' = x(28 − z) − y, z' = xy − 8z/3: a typed field of three components.
Scene lorenzScene()
{
    Scene scene;
    scene.title = "Lorenz";
    ExpressionDef field;
    field.variables = {"x", "y", "z"};
    field.rhs = {"10*(y-x)", "x*(28-z)-y", "x*y-8/3*z"};
    scene.field = field;
    scene.view.x = {-20, 20};
    scene.view.y = {-30, 30};
    scene.seeds = {{1, 1, 1}, {-1, 2, 20}};
    scene.time = {0, 2, 0.02};
    IntegratorDef euler, rk4;
    euler.solver.method = "euler";
    euler.solver.h = 0.005;
    euler.color = "#d55e00";
    rk4.solver.method = "rk4";
    rk4.solver.h = 0.01;
    rk4.color = "#0072b2";
    scene.integrators = {euler, rk4};
    scene.show.exact = false;
    return scene;
}

const ExpressionDef *expressionOf(const Scene &scene) { return std::get_if<ExpressionDef>(&scene.field); }

} // namespace

class TestExpressionEditing : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window));
    }

    void cleanup() { m_window.reset(); }

    void badExpressionKeepsThePreviousField_data()
    {
        QTest::addColumn<QString>("scene");      // a gallery resource, or "lorenz"
        QTest::addColumn<int>("component");
        QTest::addColumn<QString>("typed");      // appended to the component's text
        QTest::addColumn<QString>("error");      // ScenePanel::fieldError() after typing it
        QTest::addColumn<int>("backspaces");     // then erased …
        QTest::addColumn<QString>("fix");        // … and this typed instead
        QTest::addColumn<QString>("fixed");      // the component's final text

        const QString discontinuous = QStringLiteral(":/scenes/16-discontinuous.json");
        QTest::newRow("two operators") << discontinuous << 1 << "+*2" << "dy/dt: unexpected operator '*' at 9" << 2 << "2"
                                       << "-sign(y)+2";
        QTest::newRow("unknown variable") << discontinuous << 1 << "+z" << "dy/dt: unknown variable 'z' at 9" << 1 << "y"
                                          << "-sign(y)+y";
        QTest::newRow("open parenthesis") << discontinuous << 1 << "*(" << "dy/dt: unexpected end of expression at 10" << 1
                                          << "3" << "-sign(y)*3";
        QTest::newRow("unknown function") << discontinuous << 0 << "+foo(y)" << "dx/dt: unknown function 'foo' at 2" << 6
                                          << "x" << "1+x";
        QTest::newRow("number then variable") << discontinuous << 0 << "y" << "dx/dt: unexpected variable 'y' at 1" << 1
                                              << "+y" << "1+y";
        QTest::newRow("lorenz, closing parenthesis") << "lorenz" << 2 << "+)" << "dz/dt: unexpected parenthesis at 10" << 1
                                                     << "1" << "x*y-8/3*z+1";
        // Two values where one is wanted: no single position to point at.
        QTest::newRow("lorenz, comma") << "lorenz" << 0 << ",x"
                                       << "dx/dt: has a comma at the top level: one value per component" << 2 << "-x"
                                       << "10*(y-x)-x";
        QTest::newRow("lorenz, unknown variable") << "lorenz" << 1 << "+w*2" << "dy/dt: unknown variable 'w' at 11" << 4
                                                  << "+1" << "x*(28-z)-y+1";
    }

    void badExpressionKeepsThePreviousField()
    {
        QFETCH(QString, scene);
        QFETCH(int, component);
        QFETCH(QString, typed);
        QFETCH(QString, error);
        QFETCH(int, backspaces);
        QFETCH(QString, fix);
        QFETCH(QString, fixed);
        if (scene == QLatin1String("lorenz")) {
            m_window->setScene(lorenzScene());
        } else {
            QString problem;
            QVERIFY2(m_window->openScene(scene, &problem), qPrintable(problem));
        }
        ComputeEngine &engine = *m_window->engine();
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(engine, m_window->scene()), kComputeTimeoutMs);
        QVERIFY(expressionOf(m_window->scene()) != nullptr);
        const ExpressionDef original = *expressionOf(m_window->scene());
        const auto outcomes = engine.outcomes();
        const int started = engine.started();

        QLineEdit *edit = m_window->scenePanel()->componentEditor(component);
        QVERIFY2(edit != nullptr, "the panel has an editor per component");
        QCOMPARE(edit->text(), QString::fromStdString(original.rhs[std::size_t(component)]));
        QVERIFY(m_window->scenePanel()->fieldError().isEmpty());
        QTest::keyClick(edit, Qt::Key_End);
        QTest::keyClicks(edit, typed);

        QCOMPARE(edit->text(), QString::fromStdString(original.rhs[std::size_t(component)]) + typed);
        // The error once typing has paused.
        QTRY_COMPARE_WITH_TIMEOUT(m_window->scenePanel()->fieldError(), error, 10000);
        QVERIFY(!m_window->scenePanel()->hasPendingExpressions());
        const ExpressionDef *inUse = expressionOf(m_window->scene());
        QVERIFY2(inUse != nullptr && inUse->rhs == original.rhs && inUse->variables == original.variables,
                 "the scene still has the previous field");
        QCOMPARE(engine.started(), started);
        QCOMPARE(engine.pending(), 0);
        QVERIFY2(engine.outcomes() == outcomes, "the previous runs stay");
        // The window keeps drawing (the field under the arrows is the previous one).
        const QPixmap shot = m_window->canvas()->grab();
        QVERIFY(!shot.isNull());
        QTest::qWait(50);
        QCOMPARE(engine.started(), started);

        for (int k = 0; k < backspaces; ++k)
            QTest::keyClick(edit, Qt::Key_Backspace);
        QTest::keyClicks(edit, fix);
        QCOMPARE(edit->text(), fixed);
        QTest::keyClick(edit, Qt::Key_Return); // Enter applies it without waiting for the pause
        QCOMPARE(m_window->scenePanel()->fieldError(), QString());
        inUse = expressionOf(m_window->scene());
        QVERIFY(inUse != nullptr);
        QCOMPARE(QString::fromStdString(inUse->rhs[std::size_t(component)]), fixed);
        for (std::size_t c = 0; c < original.rhs.size(); ++c)
            if (int(c) != component)
                QCOMPARE(inUse->rhs[c], original.rhs[c]);
        QVERIFY2(engine.started() > started, "the new field's runs were started");
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(engine, m_window->scene()), kComputeTimeoutMs);

        // The runs are the new field's: each equals a run integrated here from the fixed field.
        const Scene &now = m_window->scene();
        const std::unique_ptr<System> field = buildSystem(now.field);
        for (const auto &[key, outcome] : engine.outcomes()) {
            const IntegratorDef &integrator = now.integrators[key.first];
            const std::vector<double> &seed = now.seeds[key.second];
            Trajectory expected;
            const InitialValueProblem ivp{now.time.t0, now.time.t1, Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()))};
            const RunResult result = integrate(*field, integrator.solver, ivp, displayOutput(now, integrator), expected);
            QCOMPARE(int(outcome->result.status), int(result.status));
            QCOMPARE(outcome->trajectory.size(), expected.size());
            QVERIFY2(outcome->trajectory.states == expected.states,
                     qPrintable(QStringLiteral("integrator %1, seed %2: the run differs from the fixed field's")
                                    .arg(key.first).arg(key.second)));
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestExpressionEditing)
#include "test_expression_editing.moc"
