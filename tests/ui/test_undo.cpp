// Undo and redo: every edit of the scene is one step of the window's stack, made through the
// entry points the user has (canvas mouse events, the panels' widgets and signals, the View menu).
// For each kind of edit: the step is one (a drag of several moves too), Edit ▸ Undo names it,
// undo brings the scene back to exactly the JSON it had and the runs to exactly those it had
// (recomputing only what the live edit did: a moved seed only its runs), redo to exactly the
// JSON and runs after the edit, the panels show the restored values, and undoing back to the
// saved scene makes it unmodified. Opening another scene clears the stack; a focused field
// editor keeps Ctrl+Z for itself.

#include "ui_support.h"
#include "window_fixture.h"

#include "fieldlab/scene_file.h"
#include "widgets/integrators_panel.h"
#include "widgets/scene_file_controller.h"
#include "widgets/scene_panel.h"
#include "widgets/scene_recovery.h"
#include "widgets/step_size_editor.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include "widgets/number_edit.h"

#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <map>
#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

IntegratorDef integrator(const char *method, double h, const char *colour)
{
    IntegratorDef i;
    i.solver.method = method;
    i.solver.h = h;
    i.color = colour;
    return i;
}

/// x' = a·x − y, y' = x + a·y with a = −0.1: a sink spiral, two seeds, Euler and RK4.
Scene spiralScene()
{
    Scene scene;
    scene.title = "Spiral";
    ExpressionDef field;
    field.variables = {"x", "y"};
    field.rhs = {"a*x - y", "x + a*y"};
    field.parameters = {{"a", -0.1}};
    scene.field = field;
    scene.view.x = {-2, 2};
    scene.view.y = {-2, 2};
    scene.seeds = {{1, 0}, {-0.5, 0.8}};
    scene.time = {0, 4, 0.04};
    scene.integrators = {integrator("euler", 0.05, "#d55e00"), integrator("rk4", 0.1, "#0072b2")};
    return scene;
}

/// The spiral's seeds and integrators in a field drawn as two strokes: one along y = 1 from
/// x = −1.5 to 0, one along x = 1 from y = −1.5 to 0.
Scene drawnScene()
{
    Scene scene = spiralScene();
    scene.title = "Drawn";
    DrawnFieldDef field;
    std::vector<DrawnFieldDef::Point> across, up;
    for (int k = 0; k <= 6; ++k) {
        across.push_back({-1.5 + 0.25 * k, 1.0});
        up.push_back({1.0, -1.5 + 0.25 * k});
    }
    field.strokes = {across, up};
    scene.field = field;
    scene.seeds = {{0, 0.5}, {0.5, -0.5}};
    return scene;
}

/// Every run and reference curve of the engine, exactly: times, states and status.
struct Runs {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<double>> runs;
    std::map<std::size_t, std::vector<double>> references;
};

std::vector<double> samples(const Trajectory &t)
{
    std::vector<double> all = t.times;
    all.insert(all.end(), t.states.begin(), t.states.end());
    return all;
}

Runs runsOf(const ComputeEngine &engine)
{
    Runs r;
    for (const auto &[key, outcome] : engine.outcomes()) {
        r.runs[key] = samples(outcome->trajectory);
        r.runs[key].push_back(double(int(outcome->result.status)));
    }
    for (const auto &[seed, curve] : engine.references())
        r.references[seed] = samples(*curve);
    return r;
}

/// "" when a and b are the same runs, else the first difference in words.
QString compareRuns(const Runs &a, const Runs &b)
{
    if (a.runs.size() != b.runs.size())
        return QStringLiteral("%1 runs against %2").arg(a.runs.size()).arg(b.runs.size());
    for (const auto &[key, values] : a.runs) {
        const auto it = b.runs.find(key);
        if (it == b.runs.end())
            return QStringLiteral("no run for integrator %1, seed %2").arg(key.first).arg(key.second);
        if (it->second != values)
            return QStringLiteral("integrator %1, seed %2: %3 values against %4, or different ones")
                .arg(key.first).arg(key.second).arg(values.size()).arg(it->second.size());
    }
    if (a.references.size() != b.references.size())
        return QStringLiteral("%1 reference curves against %2").arg(a.references.size()).arg(b.references.size());
    for (const auto &[seed, values] : a.references)
        if (b.references.count(seed) == 0 || b.references.at(seed) != values)
            return QStringLiteral("the reference curve of seed %1 differs").arg(seed);
    return {};
}

} // namespace

class TestUndo : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    CanvasWidget *canvas() const { return m_window->canvas(); }
    ComputeEngine *engine() const { return m_window->engine(); }
    const Scene &scene() const { return m_window->scene(); }
    QUndoStack *stack() const { return m_window->undoStack(); }
    QTableWidget *table() const { return m_window->integratorsPanel()->table(); }

    QAction *menuAction(const QString &name) const
    {
        for (QAction *a : m_window->menuBar()->findChildren<QAction *>())
            if (a->objectName() == name)
                return a;
        return nullptr;
    }

    QPoint pixelOf(double x, double y) const { return canvas()->toPixel(QPointF(x, y)).toPoint(); }

    /// What the panels and the View menu show: the typed components, the parameters, each
    /// integrator row's settings, the checks.
    QString panelState() const
    {
        QStringList parts;
        for (int i = 0; m_window->scenePanel()->componentEditor(i) != nullptr; ++i)
            parts << m_window->scenePanel()->componentEditor(i)->text();
        for (const NumberEdit *number : m_window->scenePanel()->findChildren<NumberEdit *>())
            parts << number->objectName() + QLatin1Char('=') + number->text();
        for (int row = 0; row < table()->rowCount(); ++row) {
            parts << QStringLiteral("row %1").arg(row)
                  << (qobject_cast<QCheckBox *>(table()->cellWidget(row, 0))->isChecked() ? QStringLiteral("on") : QStringLiteral("off"))
                  << qobject_cast<QComboBox *>(table()->cellWidget(row, 2))->currentText()
                  << QString::number(qobject_cast<StepSizeEditor *>(table()->cellWidget(row, 3))->value(), 'g', 17);
        }
        for (const char *name : {"show-Arrows", "show-Step markers", "direction-forward", "direction-backward"})
            parts << QStringLiteral("%1=%2").arg(QLatin1String(name)).arg(menuAction(QLatin1String(name))->isChecked());
        return parts.join(QLatin1Char('|'));
    }

    void waitForRuns() { QTRY_VERIFY_WITH_TIMEOUT(allComplete(*engine(), scene()), kComputeTimeoutMs); }

    /// The edit a row names, through the entry point the user has.
    void perform(const QString &edit)
    {
        if (edit == QLatin1String("add seed by a click")) {
            QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixelOf(1.2, -1.1));
        } else if (edit == QLatin1String("add seed by a press and a drag")) {
            const QPoint from = pixelOf(1.2, -1.1), to = pixelOf(0.4, -1.5);
            QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
            for (int k = 1; k <= 4; ++k)
                QTest::mouseMove(canvas(), from + (to - from) * k / 4);
            QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
        } else if (edit == QLatin1String("move seed by a drag")) {
            const QPoint from = pixelOf(1, 0), to = pixelOf(1.5, 1.2);
            QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
            for (int k = 1; k <= 6; ++k)
                QTest::mouseMove(canvas(), from + (to - from) * k / 6);
            QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
        } else if (edit == QLatin1String("remove seed")) {
            QTest::mouseClick(canvas(), Qt::RightButton, Qt::NoModifier, pixelOf(1, 0));
        } else if (edit == QLatin1String("draw stroke")) {
            canvas()->setMode(CanvasWidget::Mode::DrawField);
            QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, pixelOf(-1.5, -1.5));
            for (int k = 1; k <= 5; ++k)
                QTest::mouseMove(canvas(), pixelOf(-1.5 + 0.3 * k, -1.5 + 0.1 * k));
            QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, pixelOf(0, -1));
        } else if (edit == QLatin1String("erase stroke")) {
            canvas()->setMode(CanvasWidget::Mode::EraseStrokes);
            QTest::mouseClick(canvas(), Qt::LeftButton, Qt::NoModifier, pixelOf(-1, 1));
        } else if (edit == QLatin1String("typed field")) {
            // Applied at Enter (not at each key, though "+0", "+0.", "+0.5" and "+0.5*x" all parse): one step.
            QTest::keyClicks(m_window->scenePanel()->componentEditor(0), QStringLiteral("+0.5*x"));
            QTest::keyClick(m_window->scenePanel()->componentEditor(0), Qt::Key_Return);
        } else if (edit == QLatin1String("parameter slider")) {
            auto *slider = m_window->scenePanel()->findChild<QSlider *>();
            QVERIFY(slider != nullptr);
            slider->setSliderDown(true);
            for (int position : {470, 460, 450, 440, 430})
                slider->setSliderPosition(position); // a = −0.06 … −0.14, one field edit each
            slider->setSliderDown(false);
        } else if (edit == QLatin1String("add integrator")) {
            emit m_window->integratorsPanel()->integratorAddRequested();
        } else if (edit == QLatin1String("remove integrator")) {
            emit m_window->integratorsPanel()->integratorRemoveRequested(0);
        } else if (edit == QLatin1String("change method")) {
            qobject_cast<QComboBox *>(table()->cellWidget(0, 2))->setCurrentText(QStringLiteral("midpoint"));
        } else if (edit == QLatin1String("h slider")) {
            QSlider *slider = qobject_cast<StepSizeEditor *>(table()->cellWidget(1, 3))->slider();
            slider->setSliderDown(true);
            for (int k = 1; k <= 4; ++k)
                slider->setSliderPosition(slider->value() - 1);
            slider->setSliderDown(false);
        } else if (edit == QLatin1String("disable integrator")) {
            qobject_cast<QCheckBox *>(table()->cellWidget(1, 0))->setChecked(false);
        } else if (edit == QLatin1String("time direction")) {
            menuAction(QStringLiteral("direction-backward"))->trigger();
        } else {
            QFAIL(qPrintable(QStringLiteral("no such edit: ") + edit));
        }
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void init()
    {
        QVERIFY(showWindow(m_window, {QSize(1200, 800), m_dir.filePath(QStringLiteral("recovery.json"))}));
    }

    void cleanup() { m_window.reset(); }

    void layersAreNotEditsAndOutliveTheLesson_data()
    {
        QTest::addColumn<QString>("action"); // the View menu's check
        QTest::addColumn<QString>("flag");   // what it shows
        QTest::newRow("arrows off") << QStringLiteral("show-Arrows") << QStringLiteral("arrows");
        QTest::newRow("step markers on") << QStringLiteral("show-Step markers") << QStringLiteral("steps");
        QTest::newRow("nullclines on") << QStringLiteral("show-nullclines") << QStringLiteral("nullclines");
        QTest::newRow("equilibria on") << QStringLiteral("show-equilibria") << QStringLiteral("equilibria");
    }

    /// Turning a View layer on or off is not an edit of the lesson: no undo step, nothing to
    /// save, Page Down does not ask. A layer turned on stays on in the next lessons; one turned
    /// off is back to what each lesson says.
    void layersAreNotEditsAndOutliveTheLesson()
    {
        QFETCH(QString, action);
        QFETCH(QString, flag);
        const std::map<QString, bool ShowDef::*> flags{{"arrows", &ShowDef::arrows}, {"steps", &ShowDef::steps},
                                                       {"nullclines", &ShowDef::nullclines}, {"equilibria", &ShowDef::equilibria}};
        const auto shown = flags.at(flag);
        int asked = 0;
        m_window->setAsker([&asked](const QString &, QMessageBox::StandardButtons) {
            ++asked;
            return QMessageBox::Cancel;
        });
        const QStringList lessons = SceneFileController::galleryPaths();
        QVERIFY(m_window->openScene(lessons[0]));
        QCOMPARE(m_window->scenePanel()->gallery()->currentRow(), 0);
        const bool lessonSays = scene().show.*shown;

        menuAction(action)->trigger();
        QCOMPARE(scene().show.*shown, !lessonSays);
        QCOMPARE(stack()->count(), 0);
        QVERIFY2(!m_window->isModified(), "a layer toggled marks the lesson modified");

        // Page Down, twice: no question, and the highlight follows.
        for (int k = 1; k <= 2; ++k) {
            m_window->openAdjacentLesson(+1);
            QCOMPARE(asked, 0);
            QCOMPARE(m_window->scenePanel()->gallery()->currentRow(), k);
            QFile file(lessons[k]);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const Scene own = parseScene(file.readAll().toStdString());
            const bool expected = lessonSays ? own.show.*shown : true; // on stays on; off gives the lesson's own
            QCOMPARE(scene().show.*shown, expected);
            QCOMPARE(menuAction(action)->isChecked(), expected);
            QVERIFY(!m_window->isModified());
        }
        // Turned off again: the next lesson shows it as it says.
        if (!lessonSays) {
            menuAction(action)->trigger();
            m_window->openAdjacentLesson(+1);
            QFile file(lessons[3]);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QCOMPARE(scene().show.*shown, parseScene(file.readAll().toStdString()).show.*shown);
        }
        QCOMPARE(asked, 0);
    }

    void editIsOneStepUndoneAndRedoneExactly_data()
    {
        QTest::addColumn<QString>("edit");
        QTest::addColumn<bool>("drawn");      // starts from drawnScene(), else spiralScene()
        QTest::addColumn<QString>("undoText"); // Edit ▸ Undo after the edit
        QTest::addColumn<int>("undoRuns");     // runs the undo starts (what it recomputes)
        QTest::addColumn<int>("redoRuns");     // runs the redo starts

        // Two seeds × two integrators: 4 runs when everything is recomputed.
        QTest::newRow("add seed (click)") << QStringLiteral("add seed by a click") << false << QStringLiteral("Undo Add Seed") << 0 << 2;
        QTest::newRow("add seed (press and drag)") << QStringLiteral("add seed by a press and a drag") << false << QStringLiteral("Undo Add Seed") << 0 << 2;
        QTest::newRow("move seed (drag of 6 moves)") << QStringLiteral("move seed by a drag") << false << QStringLiteral("Undo Move Seed") << 2 << 2;
        QTest::newRow("remove seed") << QStringLiteral("remove seed") << false << QStringLiteral("Undo Remove Seed") << 2 << 0;
        QTest::newRow("draw stroke") << QStringLiteral("draw stroke") << false << QStringLiteral("Undo Draw Stroke") << 4 << 4;
        QTest::newRow("erase stroke") << QStringLiteral("erase stroke") << true << QStringLiteral("Undo Erase Stroke") << 4 << 4;
        QTest::newRow("typed field") << QStringLiteral("typed field") << false << QStringLiteral("Undo Edit Field") << 4 << 4;
        QTest::newRow("parameter slider") << QStringLiteral("parameter slider") << false << QStringLiteral("Undo Change Parameter a") << 4 << 4;
        QTest::newRow("add integrator") << QStringLiteral("add integrator") << false << QStringLiteral("Undo Add Integrator") << 0 << 2;
        QTest::newRow("remove integrator") << QStringLiteral("remove integrator") << false << QStringLiteral("Undo Remove Integrator") << 4 << 2;
        QTest::newRow("change method") << QStringLiteral("change method") << false << QStringLiteral("Undo Change Method") << 2 << 2;
        QTest::newRow("h slider") << QStringLiteral("h slider") << false << QStringLiteral("Undo Change Step Size") << 2 << 2;
        QTest::newRow("disable integrator") << QStringLiteral("disable integrator") << false << QStringLiteral("Undo Disable Integrator") << 2 << 0;
        QTest::newRow("time direction") << QStringLiteral("time direction") << false << QStringLiteral("Undo Change Direction of Time") << 4 << 4;
    }

    void editIsOneStepUndoneAndRedoneExactly()
    {
        QFETCH(QString, edit);
        QFETCH(bool, drawn);
        QFETCH(QString, undoText);
        QFETCH(int, undoRuns);
        QFETCH(int, redoRuns);
        m_window->setScene(drawn ? drawnScene() : spiralScene());
        m_window->recovery()->setBaseline(scene()); // as if just saved
        waitForRuns();
        QCOMPARE(stack()->count(), 0);
        QCOMPARE(m_window->undoAction()->text(), QStringLiteral("Undo"));
        QVERIFY(!m_window->undoAction()->isEnabled());
        const std::string before = serializeScene(scene());
        const Runs runsBefore = runsOf(*engine());
        const QString panelBefore = panelState();

        perform(edit);
        waitForRuns();
        const std::string after = serializeScene(scene());
        QVERIFY2(after != before, "the edit changed the scene");
        QCOMPARE(stack()->count(), 1);
        QCOMPARE(m_window->undoAction()->text(), undoText);
        QVERIFY(m_window->isModified());
        const Runs runsAfter = runsOf(*engine());
        const QString panelAfter = panelState();

        int started = engine()->started();
        m_window->undoAction()->trigger();
        waitForRuns();
        QCOMPARE(serializeScene(scene()), before);
        QCOMPARE(engine()->started() - started, undoRuns);
        QString difference = compareRuns(runsOf(*engine()), runsBefore);
        QVERIFY2(difference.isEmpty(), qPrintable(QStringLiteral("after undo: ") + difference));
        QCOMPARE(panelState(), panelBefore);
        QVERIFY2(!m_window->isModified(), "undone back to the saved scene");
        QCOMPARE(m_window->redoAction()->text(), QStringLiteral("Redo") + undoText.mid(4));
        QVERIFY(stack()->isClean());

        started = engine()->started();
        m_window->redoAction()->trigger();
        waitForRuns();
        QCOMPARE(serializeScene(scene()), after);
        QCOMPARE(engine()->started() - started, redoRuns);
        difference = compareRuns(runsOf(*engine()), runsAfter);
        QVERIFY2(difference.isEmpty(), qPrintable(QStringLiteral("after redo: ") + difference));
        QCOMPARE(panelState(), panelAfter);
        QVERIFY(m_window->isModified());
        QCOMPARE(m_window->undoAction()->text(), undoText);
    }

    void twoDragsAreTwoSteps()
    {
        m_window->setScene(spiralScene());
        waitForRuns();
        const std::string start = serializeScene(scene());
        std::vector<std::string> states;
        QPoint at = pixelOf(1, 0);
        for (const QPointF &target : {QPointF(1.4, 0.6), QPointF(0.2, 1.5)}) {
            const QPoint to = pixelOf(target.x(), target.y());
            QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, at);
            for (int k = 1; k <= 3; ++k)
                QTest::mouseMove(canvas(), at + (to - at) * k / 3);
            QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, to);
            at = to;
            states.push_back(serializeScene(scene()));
        }
        QCOMPARE(stack()->count(), 2);
        m_window->undoAction()->trigger();
        QCOMPARE(serializeScene(scene()), states[0]);
        m_window->undoAction()->trigger();
        QCOMPARE(serializeScene(scene()), start);
        QVERIFY(!m_window->undoAction()->isEnabled());
        waitForRuns();
    }

    void openingOrSettingASceneClearsTheStack_data()
    {
        QTest::addColumn<bool>("open"); // openScene from the gallery, else setScene
        QTest::newRow("openScene") << true;
        QTest::newRow("setScene") << false;
    }

    void openingOrSettingASceneClearsTheStack()
    {
        QFETCH(bool, open);
        m_window->setScene(spiralScene());
        emit canvas()->seedAddRequested(QPointF(0.5, 0.5));
        emit m_window->integratorsPanel()->integratorAddRequested();
        QCOMPARE(stack()->count(), 2);
        if (open)
            QVERIFY(m_window->openScene(QStringLiteral(":/scenes/02-decay-stability.json")));
        else
            m_window->setScene(drawnScene());
        QCOMPARE(stack()->count(), 0);
        QVERIFY(!m_window->undoAction()->isEnabled());
        QVERIFY(!m_window->redoAction()->isEnabled());
        QCOMPARE(m_window->undoAction()->text(), QStringLiteral("Undo"));
        waitForRuns();
    }

    void editMenuFollowsFile()
    {
        const QList<QAction *> menus = m_window->menuBar()->actions();
        QVERIFY(menus.size() >= 3);
        QCOMPARE(menus[0]->text(), QStringLiteral("&File"));
        QCOMPARE(menus[1]->text(), QStringLiteral("&Edit"));
        const QList<QAction *> items = menus[1]->menu()->actions();
        QCOMPARE(items.size(), 2);
        QCOMPARE(items[0], m_window->undoAction());
        QCOMPARE(items[1], m_window->redoAction());
        QVERIFY(m_window->undoAction()->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Z)));
        QCOMPARE(m_window->redoAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)); // the one shown
        QVERIFY(m_window->redoAction()->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
    }

    void fieldEditorKeepsItsOwnUndoKeys()
    {
        m_window->setScene(spiralScene());
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        QLineEdit *editor = m_window->scenePanel()->componentEditor(0);
        editor->setFocus();
        QTRY_VERIFY(editor->hasFocus());
        QTest::keyClicks(editor, QStringLiteral("+0.5*x"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCOMPARE(stack()->count(), 1);
        QSignalSpy undone(m_window->undoAction(), &QAction::triggered);
        QSignalSpy redone(m_window->redoAction(), &QAction::triggered);

        // In the editor: its own undo takes the typing back; the scene's stack is not touched.
        QTest::keyClick(editor, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(undone.count(), 0);
        QCOMPARE(editor->text(), QStringLiteral("a*x - y"));
        QTest::keyClick(editor, Qt::Key_Y, Qt::ControlModifier);
        QTest::keyClick(editor, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(redone.count(), 0);
        QCOMPARE(undone.count(), 0);

        // On the canvas the same keys are the window's.
        canvas()->setFocus();
        QTRY_VERIFY(canvas()->hasFocus());
        emit canvas()->seedAddRequested(QPointF(0.5, 0.5));
        const int steps = stack()->count();
        QCOMPARE(scene().seeds.size(), std::size_t(3));
        QTest::keyClick(canvas(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(undone.count(), 1);
        QCOMPARE(scene().seeds.size(), std::size_t(2));
        QTest::keyClick(canvas(), Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(redone.count(), 1);
        QCOMPARE(scene().seeds.size(), std::size_t(3));
        QTest::keyClick(canvas(), Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(redone.count(), 2);
        QCOMPARE(scene().seeds.size(), std::size_t(3));
        QCOMPARE(stack()->index(), steps);
        waitForRuns();
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestUndo)
#include "test_undo.moc"
