// The scene document without a window: each kind of edit says what it changed (one signal of its
// kind, nothing else), undo and redo bring back exactly the JSON before and after it, the
// "modified" mark follows the revision (an undo back to the saved scene is unmodified, a redo
// past it modified again), the recovery file is written while modified and reads back as the
// scene, and an edit the file would refuse is refused with the scene, the stack and the revision
// as they were.

#include "widgets/scene_commands.h"
#include "widgets/scene_document.h"
#include "widgets/scene_recovery.h"

#include "fieldlab/scene_file.h"

#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

namespace fieldlab {

namespace {

/// The oscillator's field with v' = vRhs and damping c.
FieldDef oscillatorField(const char *vRhs, double c)
{
    ExpressionDef field;
    field.variables = {"x", "v"};
    field.rhs = {"v", vRhs};
    field.parameters = {{"c", c}};
    return field;
}

/// A damped oscillator x' = v, v' = −x − c·v with c = 0.2: two seeds, midpoint and RK4.
Scene oscillatorScene()
{
    Scene scene;
    scene.title = "Damped oscillator";
    scene.field = oscillatorField("-x - c*v", 0.2);
    scene.seeds = {{1, 0}, {0, 1.5}};
    scene.time = {0, 6, 0.05};
    for (const char *method : {"midpoint", "rk4"}) {
        IntegratorDef integrator;
        integrator.solver.method = method;
        integrator.solver.h = 0.05;
        scene.integrators.push_back(integrator);
    }
    scene.integrators[1].color = "#009e73";
    return scene;
}

/// The names of the document's signals, in the order they came.
class SignalLog {
public:
    explicit SignalLog(SceneDocument &d)
    {
        auto log = [this](const char *name) { return [this, name] { m_names << QString::fromLatin1(name); }; };
        QObject::connect(&d, &SceneDocument::sceneReplaced, &d, log("sceneReplaced"));
        QObject::connect(&d, &SceneDocument::seedInserted, &d, log("seedInserted"));
        QObject::connect(&d, &SceneDocument::seedMoved, &d, log("seedMoved"));
        QObject::connect(&d, &SceneDocument::seedRemoved, &d, log("seedRemoved"));
        QObject::connect(&d, &SceneDocument::viewChanged, &d, log("viewChanged"));
        QObject::connect(&d, &SceneDocument::fieldChanged, &d, log("fieldChanged"));
        QObject::connect(&d, &SceneDocument::integratorInserted, &d, log("integratorInserted"));
        QObject::connect(&d, &SceneDocument::integratorRemoved, &d, log("integratorRemoved"));
        QObject::connect(&d, &SceneDocument::integratorChanged, &d, log("integratorChanged"));
        QObject::connect(&d, &SceneDocument::showFlagChanged, &d, log("showFlagChanged"));
        QObject::connect(&d, &SceneDocument::timeDirectionChanged, &d, log("timeDirectionChanged"));
        QObject::connect(&d, &SceneDocument::sceneEdited, &d, log("sceneEdited"));
        QObject::connect(&d, &SceneDocument::pathChanged, &d, log("pathChanged"));
    }
    /// The signals since the last take().
    QStringList take() { return std::exchange(m_names, {}); }

private:
    QStringList m_names;
};

/// One undo step of each kind, made on d as the window's live edits make it.
QUndoCommand *makeEdit(SceneDocument &d, const QString &kind, int gesture = 1)
{
    const Scene &s = d.scene();
    if (kind == "add seed")
        return new SeedCommand(&d, gesture, SeedCommand::Kind::Add, s.seeds.size(), {}, {0.25, -0.5});
    if (kind == "move seed")
        return new SeedCommand(&d, gesture, SeedCommand::Kind::Move, 0, s.seeds[0], {0.25 + 0.5 * gesture, 0.125});
    if (kind == "remove seed")
        return new SeedCommand(&d, gesture, SeedCommand::Kind::Remove, 1, s.seeds[1], {});
    if (kind == "field")
        return new FieldCommand(&d, gesture, "Change Parameter c", s.field, oscillatorField("-x - c*v", 0.5), true);
    IntegratorDef midpoint;
    midpoint.solver.method = "midpoint";
    midpoint.solver.h = 0.05;
    if (kind == "add integrator")
        return new IntegratorCommand(&d, gesture, IntegratorCommand::Kind::Add, s.integrators.size(), {}, midpoint);
    if (kind == "remove integrator")
        return new IntegratorCommand(&d, gesture, IntegratorCommand::Kind::Remove, 0, s.integrators[0], {});
    if (kind == "edit integrator")
        return new IntegratorCommand(&d, gesture, IntegratorCommand::Kind::Edit, 1, s.integrators[1], midpoint);
    if (kind == "time direction")
        return new TimeDirectionCommand(&d, gesture, s.time.direction, TimeDirection::Both);
    Scene after = s;
    after.title = "Damped oscillator, retitled";
    return new SceneEditCommand(&d, gesture, "Edit Title", s, after, true, false);
}

} // namespace

class TestSceneDocument : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void editSaysWhatChangedAndUndoRedoRestoreExactly_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("signal");     // of the edit and of its redo
        QTest::addColumn<QString>("undoSignal"); // of its undo
        QTest::newRow("seed added") << "add seed" << "seedInserted" << "seedRemoved";
        QTest::newRow("seed moved") << "move seed" << "seedMoved" << "seedMoved";
        QTest::newRow("seed removed") << "remove seed" << "seedRemoved" << "seedInserted";
        QTest::newRow("parameter changed") << "field" << "fieldChanged" << "fieldChanged";
        QTest::newRow("integrator added") << "add integrator" << "integratorInserted" << "integratorRemoved";
        QTest::newRow("integrator removed") << "remove integrator" << "integratorRemoved" << "integratorInserted";
        QTest::newRow("integrator edited") << "edit integrator" << "integratorChanged" << "integratorChanged";
        QTest::newRow("direction of time") << "time direction" << "timeDirectionChanged" << "timeDirectionChanged";
        QTest::newRow("title typed") << "title" << "sceneEdited" << "sceneEdited";
    }

    void editSaysWhatChangedAndUndoRedoRestoreExactly()
    {
        QFETCH(QString, kind);
        QFETCH(QString, signal);
        QFETCH(QString, undoSignal);
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        SignalLog log(d);
        const std::string before = serializeScene(d.scene());

        d.undoStack()->push(makeEdit(d, kind));
        const std::string after = serializeScene(d.scene());
        QVERIFY2(after != before, "the edit changed the scene");
        QCOMPARE(log.take(), QStringList({signal}));
        QCOMPARE(d.undoStack()->count(), 1);

        d.undoStack()->undo();
        QCOMPARE(serializeScene(d.scene()), before);
        QCOMPARE(log.take(), QStringList({undoSignal}));
        d.undoStack()->redo();
        QCOMPARE(serializeScene(d.scene()), after);
        QCOMPARE(log.take(), QStringList({signal}));
    }

    /// A View layer turned on or off is not an edit of the lesson: no undo step, not modified, and
    /// an edit undone afterwards leaves the layer as it is.
    void layerIsNotAnEdit()
    {
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        SignalLog log(d);
        const std::uint64_t revision = d.revision();
        d.setShowFlag(&ShowDef::nullclines, true);
        QCOMPARE(log.take(), QStringList({"showFlagChanged"}));
        QVERIFY(d.scene().show.nullclines);
        QCOMPARE(d.undoStack()->count(), 0);
        QCOMPARE(d.revision(), revision);
        QVERIFY2(!d.isModified(), "a layer turned on marks the scene modified");

        d.undoStack()->push(makeEdit(d, "title"));
        QVERIFY(d.isModified());
        d.setShowFlag(&ShowDef::streamlines, true);
        d.undoStack()->undo();
        QVERIFY2(!d.isModified(), "back at the saved revision");
        QVERIFY2(d.scene().show.nullclines && d.scene().show.streamlines, "undoing an edit turned a layer off");
    }

    void viewChangeIsNoStep()
    {
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        SignalLog log(d);
        ViewDef view = d.scene().view;
        view.x = {-4, 4};
        d.setView(view);
        QCOMPARE(log.take(), QStringList({"viewChanged"}));
        QCOMPARE(d.scene().view.x, (std::array<double, 2>{-4, 4}));
        QCOMPARE(d.undoStack()->count(), 0);
        QVERIFY2(d.isModified(), "a view change is saved with the scene");
    }

    void modifiedFollowsTheRevision_data()
    {
        // steps: e = an edit (a new gesture each), m = a seed move in the gesture of the last edit
        // (it merges), u = undo, r = redo, s = save.
        QTest::addColumn<QString>("steps");
        QTest::addColumn<bool>("modified");
        QTest::addColumn<bool>("atSavedRevision");
        QTest::newRow("nothing") << "" << false << true;
        QTest::newRow("edit") << "e" << true << false;
        QTest::newRow("edit, undo back to the baseline") << "eu" << false << true;
        QTest::newRow("edit, undo, redo") << "eur" << true << false;
        QTest::newRow("edit, save") << "es" << false << true;
        QTest::newRow("edit, save, undo") << "esu" << true << false;
        QTest::newRow("edit, save, undo, redo back to the save") << "esur" << false << true;
        QTest::newRow("two edits, save, two undos, two redos") << "eesuurr" << false << true;
        // QUndoStack merges nothing into the step at its clean index: a move of the same gesture
        // after a save is a step of its own, and undoing it returns to the save.
        QTest::newRow("save, then a move of the same gesture") << "esm" << true << false;
        QTest::newRow("that move undone: back to the save") << "esmu" << false << true;
        QTest::newRow("two moves of one gesture merged, undone at once") << "emu" << false << true;
    }

    void modifiedFollowsTheRevision()
    {
        QFETCH(QString, steps);
        QFETCH(bool, modified);
        QFETCH(bool, atSavedRevision);
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        bool reported = false;
        connect(&d, &SceneDocument::modifiedChanged, this, [&reported](bool on) { reported = on; });
        std::uint64_t saved = d.revision();
        int gesture = 0;
        for (const QChar step : steps) {
            switch (step.toLatin1()) {
            case 'e':
                d.undoStack()->push(makeEdit(d, "move seed", ++gesture));
                break;
            case 'm':
                d.undoStack()->push(new SeedCommand(&d, gesture, SeedCommand::Kind::Move, 0, d.scene().seeds[0], {-1.5, 0.5}));
                break;
            case 'u':
                d.undoStack()->undo();
                break;
            case 'r':
                d.undoStack()->redo();
                break;
            case 's':
                saveSceneFile(path("saved.json").toStdString(), d.scene());
                d.markSaved(path("saved.json"));
                saved = d.revision();
                break;
            }
        }
        QCOMPARE(d.isModified(), modified);
        QCOMPARE(d.revision() == saved, atSavedRevision);
        // The signal follows within a pause of the edits (at most 10 times a second).
        QTRY_COMPARE(reported, modified);
    }

    void editTakenBackByHandIsUnmodified()
    {
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        d.undoStack()->push(makeEdit(d, "add seed"));
        QVERIFY(d.isModified());
        d.undoStack()->push(new SeedCommand(&d, 2, SeedCommand::Kind::Remove, 2, d.scene().seeds[2], {}));
        QCOMPARE(d.undoStack()->count(), 2);
        QVERIFY2(!d.isModified(), "the scene is the saved one again, though by two steps");
    }

    void recoveryWrittenAndReadBack_data()
    {
        QTest::addColumn<QString>("steps"); // e = an edit, u = undo
        QTest::addColumn<bool>("written");
        QTest::newRow("unchanged: nothing to recover") << "" << false;
        QTest::newRow("an edit") << "e" << true;
        QTest::newRow("two edits") << "ee" << true;
        QTest::newRow("undone back to the baseline: removed") << "eu" << false;
    }

    void recoveryWrittenAndReadBack()
    {
        QFETCH(QString, steps);
        QFETCH(bool, written);
        const QString file = path("recovery-" + steps + ".json");
        SceneDocument d(path("unused.json"));
        d.adopt(oscillatorScene(), QString());
        d.setRecoveryFile(file);
        QCOMPARE(d.recovery()->path(), file);
        int gesture = 0;
        for (const QChar step : steps) {
            if (step == QLatin1Char('e')) {
                const QString kind = gesture % 2 == 0 ? "add seed" : "field";
                d.undoStack()->push(makeEdit(d, kind, ++gesture));
            } else
                d.undoStack()->undo();
            QString error;
            QVERIFY2(d.autosave(&error), qPrintable(error)); // after each step, as the timer would
        }
        QCOMPARE(QFileInfo::exists(file), written);
        const std::optional<Scene> recovered = SceneRecovery::recover(file);
        QCOMPARE(recovered.has_value(), written);
        if (recovered)
            QCOMPARE(serializeScene(*recovered), serializeScene(d.scene()));
    }

    void restoredSceneIsUnsavedWork()
    {
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), path("oscillator.json"));
        Scene restored = oscillatorScene();
        restored.seeds.push_back({0.5, 0.5});
        d.restore(restored);
        QCOMPARE(serializeScene(d.scene()), serializeScene(restored));
        QVERIFY(d.isModified());
        QCOMPARE(d.filePath(), QString());
        QCOMPARE(d.baseline().seeds.size(), 2u);
    }

    void badEditIsRefused_data()
    {
        QTest::addColumn<QString>("what");
        QTest::addColumn<QString>("reason"); // a part of the message
        QTest::newRow("a formula that does not parse") << "formula" << "field";
        QTest::newRow("an unknown symbol") << "symbol" << "q";
        QTest::newRow("a seed of the wrong dimension") << "seed" << "seeds[3]";
        QTest::newRow("a frame interval of zero") << "frame" << "time.frame";
    }

    void badEditIsRefused()
    {
        QFETCH(QString, what);
        QFETCH(QString, reason);
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        d.undoStack()->push(makeEdit(d, "add seed"));
        SignalLog log(d);
        const std::string before = serializeScene(d.scene());
        const std::uint64_t revision = d.revision();
        Scene after = d.scene();
        if (what == "formula")
            after.field = oscillatorField("-x -* c*v", 0.2);
        else if (what == "symbol")
            after.field = oscillatorField("-x - q*v", 0.2);
        else if (what == "seed")
            after.seeds.push_back({1, 2, 3});
        else
            after.time.frame = 0;
        QString error;
        QVERIFY(!d.pushSceneEdit(after, "Edit Scene", 7, false, false, &error));
        QVERIFY2(error.startsWith("Edit Scene refused: "), qPrintable(error));
        QVERIFY2(error.contains(reason), qPrintable(error));
        QCOMPARE(serializeScene(d.scene()), before);
        QCOMPARE(d.revision(), revision);
        QCOMPARE(d.undoStack()->count(), 1);
        QCOMPARE(log.take(), QStringList());
        // The same edit made good is accepted.
        after = d.scene();
        after.title = "Damped oscillator, retitled";
        QVERIFY2(d.pushSceneEdit(after, "Edit Title", 8, true, false, &error), qPrintable(error));
        QCOMPARE(log.take(), QStringList({"sceneEdited"}));
        QCOMPARE(d.undoStack()->count(), 2);
    }

    /// A variable renamed in every formula that reads it: the right-hand sides, the closed form (its
    /// initial value too) and the invariant, token by token; seeds and view as they were.
    void renameReachesEveryFormula()
    {
        SceneDocument d(path("recovery.json"));
        Scene scene = oscillatorScene();
        auto &field = std::get<ExpressionDef>(scene.field);
        field.rhs = {"v", "-x - c*v + 0*xx"};
        field.parameters["xx"] = 1;
        field.exact = {"x0*cos(t-t0) + v0*sin(t-t0)", "-x0*sin(t-t0) + v0*cos(t-t0)"};
        scene.invariant = "v^2/2 + x^2/2 + 0*exp(x)*xx";
        scene.view.axes = {1, 0};
        d.adopt(scene, QString());
        const std::string before = serializeScene(d.scene());
        SignalLog log(d);
        QString error;
        QVERIFY2(d.renameVariable(0, " pos ", 1, &error), qPrintable(error));
        QCOMPARE(log.take(), QStringList({"sceneEdited"}));
        const auto &renamed = std::get<ExpressionDef>(d.scene().field);
        QCOMPARE(renamed.variables, (std::vector<std::string>{"pos", "v"}));
        QCOMPARE(renamed.rhs, (std::vector<std::string>{"v", "-pos - c*v + 0*xx"}));
        QCOMPARE(renamed.exact, (std::vector<std::string>{"pos0*cos(t-t0) + v0*sin(t-t0)", "-pos0*sin(t-t0) + v0*cos(t-t0)"}));
        QCOMPARE(d.scene().invariant, std::string("v^2/2 + pos^2/2 + 0*exp(pos)*xx"));
        QCOMPARE(d.scene().seeds, scene.seeds);
        QCOMPARE(d.scene().view.axes, scene.view.axes);
        QCOMPARE(d.undoStack()->count(), 1);
        QVERIFY(d.isModified());
        d.undoStack()->undo();
        QCOMPARE(serializeScene(d.scene()), before);
        QVERIFY(!d.isModified());
        // With a closed form, a name that is another variable's initial value is refused.
        QVERIFY(!d.renameVariable(0, "v0", 2, &error));
        QCOMPARE(error, QStringLiteral("Rename Variable x to v0 refused: 'v0' is the initial value of v in the exact solution"));
        QCOMPARE(serializeScene(d.scene()), before);
    }

    /// A slider's range is the scene's: one undo step (a gesture's edits of one parameter merge),
    /// saved, a value outside moved to the nearer end with it; a range alone recomputes nothing.
    void sliderRangeIsOneStepOfTheScene()
    {
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString()); // c = 0.2
        const std::string before = serializeScene(d.scene());
        QSignalSpy edited(&d, &SceneDocument::sceneEdited);
        const auto field = [&d] { return std::get<ExpressionDef>(d.scene().field); };
        QString error;
        QVERIFY2(d.editParameterRange("c", 0.5, 2, 1, &error), qPrintable(error));
        QCOMPARE(field().parameters.at("c"), 0.5); // moved into the range
        QCOMPARE(field().ranges.at("c"), (std::array<double, 2>{0.5, 2}));
        QCOMPARE(edited.takeFirst().at(0).toBool(), true); // the value moved: the runs change
        QVERIFY(d.isModified());
        QVERIFY2(d.editParameterRange("c", 0.5, 3, 1, &error), qPrintable(error)); // the same gesture
        QCOMPARE(d.undoStack()->count(), 1);
        QCOMPARE(edited.takeFirst().at(0).toBool(), false); // the range alone: nothing to recompute
        QVERIFY2(d.editParameterRange("c", 0, 3, 2, &error), qPrintable(error));
        QCOMPARE(d.undoStack()->count(), 2);
        QCOMPARE(field().parameters.at("c"), 0.5);
        QVERIFY(d.editParameterRange("c", 0, 3, 3, &error)); // the range in use: nothing to do
        QCOMPARE(d.undoStack()->count(), 2);
        const Scene read = parseScene(serializeScene(d.scene()));
        QCOMPARE(std::get<ExpressionDef>(read.field).ranges.at("c"), (std::array<double, 2>{0, 3}));
        // Removing the parameter takes its range along (c still used: first drop it from the line).
        Scene unused = d.scene();
        std::get<ExpressionDef>(unused.field).rhs[1] = "-x";
        QVERIFY2(d.pushSceneEdit(unused, "Edit Field", 4, false, false, &error), qPrintable(error));
        QVERIFY2(d.removeParameter("c", 5, &error), qPrintable(error));
        QVERIFY(field().ranges.empty());
        d.undoStack()->undo();
        QCOMPARE(field().ranges.at("c"), (std::array<double, 2>{0, 3}));
        while (d.undoStack()->canUndo())
            d.undoStack()->undo();
        QCOMPARE(serializeScene(d.scene()), before);
        QVERIFY(!d.isModified());
    }

    void panelEdits_data()
    {
        QTest::addColumn<QString>("edit");
        QTest::addColumn<bool>("accepted");
        QTest::addColumn<QString>("expected"); // the message when refused; the field's variables, the first seed and the undo text when accepted
        QTest::newRow("add variable") << "add variable" << true << "x,v,z | 1,0,0 | Add Variable z";
        QTest::newRow("add parameter") << "add parameter k" << true << "x,v | 1,0 | Add Parameter k";
        QTest::newRow("time span") << "time span" << true << "x,v | 1,0 | Change Time Span";
        QTest::newRow("parameter not a name") << "add parameter 2k" << false
                                              << "Add Parameter 2k refused: '2k' is not a name: a letter, then letters, digits or _";
        QTest::newRow("parameter taken by a variable") << "add parameter v" << false << "Add Parameter v refused: 'v' is taken already";
        QTest::newRow("parameter still used") << "remove parameter c" << false << "Remove Parameter c refused: ";
        QTest::newRow("two variables are the fewest") << "remove variable" << true << "x,v | 1,0 | ";
        QTest::newRow("rename a variable") << "rename x to q" << true << "q,v | 1,0 | Rename Variable x to q";
        QTest::newRow("rename to a variable") << "rename x to v" << false
                                              << "Rename Variable x to v refused: 'v' is a variable already";
        QTest::newRow("rename to a function") << "rename x to sqrt" << false
                                              << "Rename Variable x to sqrt refused: 'sqrt' is a function";
        QTest::newRow("rename to the same") << "rename x to x" << true << "x,v | 1,0 | ";
        QTest::newRow("slider range") << "range c 0 1" << true << "x,v | 1,0 | Change Slider Range c";
        QTest::newRow("slider range of no width") << "range c 1 1" << false
                                                  << "Change Slider Range c refused: field.ranges.c: min must be below max";
        QTest::newRow("slider range backwards") << "range c 1 0" << false
                                                << "Change Slider Range c refused: field.ranges.c: min must be below max";
    }

    void panelEdits()
    {
        QFETCH(QString, edit);
        QFETCH(bool, accepted);
        QFETCH(QString, expected);
        SceneDocument d(path("recovery.json"));
        d.adopt(oscillatorScene(), QString());
        const std::string before = serializeScene(d.scene());
        QString error;
        bool ok = false;
        if (edit == "add variable")
            ok = d.addVariable(1, &error);
        else if (edit == "remove variable")
            ok = d.removeVariable(0, 1, &error);
        else if (edit == "time span")
            ok = d.editTimeSpan(0, 3, 1, &error);
        else if (edit.startsWith("rename x to "))
            ok = d.renameVariable(0, edit.mid(12), 1, &error);
        else if (edit.startsWith("range c "))
            ok = d.editParameterRange("c", edit.split(' ')[2].toDouble(), edit.split(' ')[3].toDouble(), 1, &error);
        else if (edit.startsWith("add parameter "))
            ok = d.addParameter(edit.mid(14), 0.5, 1, &error);
        else
            ok = d.removeParameter(edit.mid(17), 1, &error);
        QCOMPARE(ok, accepted);
        if (!accepted) {
            QVERIFY2(error.startsWith(expected), qPrintable(error));
            QCOMPARE(serializeScene(d.scene()), before);
            QCOMPARE(d.undoStack()->count(), 0);
            return;
        }
        const auto &field = std::get<ExpressionDef>(d.scene().field);
        QStringList variables, seed;
        for (const std::string &v : field.variables)
            variables << QString::fromStdString(v);
        for (double x : d.scene().seeds[0])
            seed << QString::number(x);
        const QString undoText = d.undoStack()->count() > 0 ? d.undoStack()->text(0) : QString();
        QCOMPARE(variables.join(',') + " | " + seed.join(',') + " | " + undoText, expected);
        if (d.undoStack()->count() > 0) {
            d.undoStack()->undo();
            QCOMPARE(serializeScene(d.scene()), before);
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestSceneDocument)
#include "test_scene_document.moc"
