// A new scene is an editable scene: File ▸ New, "Type This Field" turns the preset into its
// formula, and the panel then edits the expressions (applied once typing pauses, or at Enter; an
// invalid text never replaces the field in use), the variables, the parameters and their sliders,
// the title, description and time span — each one undo step. The field panel's Jacobian: the
// formulas of J, and at a seed or an equilibrium its numbers, trace, determinant and eigenvalues.

#include "ui_support.h"
#include "window_fixture.h"

#include "render/gallery_text.h"

#include "widgets/jacobian_view.h"
#include "widgets/number_edit.h"
#include "widgets/phase_analysis.h"
#include "widgets/scene_panel.h"

#include "fieldlab/expression_system.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

const ExpressionDef *expressionOf(const Scene &scene) { return std::get_if<ExpressionDef>(&scene.field); }

} // namespace

class TestFieldEditor : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    ScenePanel *panel() const { return m_window->scenePanel(); }
    JacobianView *jacobian() const { return panel()->jacobianView(); }
    template <typename T>
    T *named(const QString &name) const
    {
        return panel()->findChild<T *>(name);
    }

    void waitForRuns()
    {
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*m_window->engine(), m_window->scene()), kComputeTimeoutMs);
    }

    /// File ▸ New, then "Type This Field": the rotation field as -omega*y, omega*x.
    void newTypedScene()
    {
        QAction *fileNew = m_window->findChild<QAction *>(QStringLiteral("file-new"));
        QVERIFY(fileNew != nullptr);
        fileNew->trigger();
        QVERIFY(std::holds_alternative<PresetFieldDef>(m_window->scene().field));
        auto *type = named<QPushButton>(QStringLiteral("type-field"));
        QVERIFY2(type != nullptr && type->isEnabled(), "a preset field can be typed");
        QTest::mouseClick(type, Qt::LeftButton);
        QVERIFY(expressionOf(m_window->scene()) != nullptr);
    }

    /// Replaces the text of component i by text, key by key, without Enter.
    void typeComponent(int i, const QString &text)
    {
        QLineEdit *edit = panel()->componentEditor(i);
        QVERIFY(edit != nullptr);
        edit->setFocus();
        QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClick(edit, Qt::Key_Delete);
        QTest::keyClicks(edit, text);
    }

    /// Replaces the text of a box by text, key by key, and presses Enter.
    static void type(QLineEdit *box, const QString &text)
    {
        QVERIFY(box != nullptr);
        box->setFocus();
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClick(box, Qt::Key_Delete);
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Return);
    }

    /// Opens a scene file written in dir: the rotation (−k·y, x) with the parameter k and the
    /// extra field keys given (", \"ranges\": …").
    void openRotationWithK(const QTemporaryDir &dir, const QString &k, const QString &extra = QString())
    {
        const QString file = dir.filePath(QStringLiteral("k.json"));
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QStringLiteral("{\"fieldlab\": 1, \"field\": {\"kind\": \"expression\", \"rhs\": [\"-k*y\", \"x\"], "
                                 "\"parameters\": {\"k\": %1}%2}, \"seeds\": [[1, 0]]}")
                      .arg(k, extra)
                      .toUtf8());
        out.close();
        QString problem;
        QVERIFY2(m_window->openScene(file, &problem), qPrintable(problem));
    }

    /// Types name into variable i's name box and presses Enter.
    void typeVariableName(int i, const QString &name)
    {
        QLineEdit *box = panel()->variableNameEditor(i);
        QVERIFY(box != nullptr);
        box->setFocus();
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(box, name);
        QTest::keyClick(box, Qt::Key_Return);
    }

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window, {QSize(), QDir::temp().filePath(QStringLiteral("fieldlab-test-field-editor-recovery.json"))}));
        m_window->setAsker([](const QString &, QMessageBox::StandardButtons) { return QMessageBox::Discard; });
    }

    void cleanup() { m_window.reset(); }

    void typeThisFieldSeedsThePresetFormula_data()
    {
        QTest::addColumn<QString>("lesson");
        QTest::newRow("rotation") << ":/scenes/01-euler-spiral.json";
        QTest::newRow("spiral sink") << ":/scenes/13-spiral-sink.json";
        QTest::newRow("pendulum") << ":/scenes/06-pendulum.json";
        QTest::newRow("van der pol") << ":/scenes/07-van-der-pol.json";
    }

    void typeThisFieldSeedsThePresetFormula()
    {
        QFETCH(QString, lesson);
        QString problem;
        QVERIFY2(m_window->openScene(lesson, &problem), qPrintable(problem));
        const Scene before = m_window->scene();
        const auto *preset = std::get_if<PresetFieldDef>(&before.field);
        QVERIFY(preset != nullptr);
        QVERIFY(panel()->componentEditor(0) == nullptr);
        QTest::mouseClick(named<QPushButton>(QStringLiteral("type-field")), Qt::LeftButton);

        const ExpressionDef expected = expressionOfPreset(preset->name, preset->parameters);
        const ExpressionDef *typed = expressionOf(m_window->scene());
        QVERIFY(typed != nullptr);
        QCOMPARE(typed->rhs, expected.rhs);
        QCOMPARE(typed->variables, expected.variables);
        QCOMPARE(typed->parameters, expected.parameters);
        for (std::size_t i = 0; i < expected.rhs.size(); ++i)
            QCOMPARE(panel()->componentEditor(int(i))->text(), QString::fromStdString(expected.rhs[i]));
        QCOMPARE(m_window->undoStack()->count(), 1);
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Type Field"));
        // The same field: the runs of the typed twin end where the preset's did.
        waitForRuns();
        // The lesson's field was replaced: the window no longer names the lesson.
        QVERIFY2(m_window->windowTitle().startsWith(QStringLiteral("Untitled (from %1)").arg(galleryText(before.title))),
                 qPrintable(m_window->windowTitle()));
        m_window->undoStack()->undo();
        QVERIFY(std::holds_alternative<PresetFieldDef>(m_window->scene().field));
        QVERIFY2(m_window->windowTitle().startsWith(galleryText(before.title)), qPrintable(m_window->windowTitle()));
        QVERIFY(named<QPushButton>(QStringLiteral("type-field")) != nullptr);
        waitForRuns();
    }

    void drawnAndParticleFieldsCannotBeTyped_data()
    {
        QTest::addColumn<QString>("lesson");
        QTest::newRow("drawn") << ":/scenes/15-drawn-field.json";
        QTest::newRow("particles") << ":/scenes/21-bouncing-ball.json";
    }

    void drawnAndParticleFieldsCannotBeTyped()
    {
        QFETCH(QString, lesson);
        QString problem;
        QVERIFY2(m_window->openScene(lesson, &problem), qPrintable(problem));
        QVERIFY(named<QPushButton>(QStringLiteral("type-field")) == nullptr);
        QVERIFY(panel()->componentEditor(0) == nullptr);
        if (lesson.contains(QLatin1String("drawn")))
            QVERIFY2(jacobian()->problem().startsWith(QStringLiteral("finite differences")), qPrintable(jacobian()->problem()));
        m_window->engine()->cancelAll();
        m_window->engine()->waitForIdle();
    }

    // New → type a field → the pause → its runs, and they are the new field's (closed form).
    void newSceneTypedFieldRecomputes()
    {
        newTypedScene();
        emit m_window->canvas()->seedAddRequested(QPointF(1, 0));
        waitForRuns();
        const int started = m_window->engine()->started();
        const int steps = m_window->undoStack()->count();
        QSignalSpy edited(panel(), &ScenePanel::fieldEdited);
        typeComponent(0, QStringLiteral("-x + y"));
        typeComponent(1, QStringLiteral("-x - y"));
        // Before the pause nothing is applied.
        QCOMPARE(edited.count(), 0);
        QCOMPARE(expressionOf(m_window->scene())->rhs, (std::vector<std::string>{"-omega*y", "omega*x"}));
        QCOMPARE(m_window->engine()->started(), started);
        QVERIFY(panel()->hasPendingExpressions());
        QTRY_COMPARE_WITH_TIMEOUT(edited.count(), 1, 10000);
        QCOMPARE(expressionOf(m_window->scene())->rhs, (std::vector<std::string>{"-x + y", "-x - y"}));
        QCOMPARE(m_window->undoStack()->count(), steps + 1); // the paused typing is one step
        QVERIFY(m_window->engine()->started() > started);
        waitForRuns();
        // x(t) = e^−t (x0 cos t + y0 sin t), y(t) = e^−t (y0 cos t − x0 sin t) from (1, 0).
        const Scene &scene = m_window->scene();
        for (const auto &[key, outcome] : m_window->engine()->outcomes()) {
            if (scene.integrators[key.first].solver.method != "rk4")
                continue;
            const Trajectory &t = outcome->trajectory;
            const double end = t.times.back();
            QVERIFY(std::abs(end - scene.time.t1) < 1e-12);
            const Vector x = t.state(t.size() - 1);
            QVERIFY2(std::abs(x[0] - std::exp(-end) * std::cos(end)) < 1e-6, qPrintable(QString::number(x[0])));
            QVERIFY2(std::abs(x[1] + std::exp(-end) * std::sin(end)) < 1e-6, qPrintable(QString::number(x[1])));
        }
    }

    // Saving in the middle of typing saves what was typed (it is applied first), and a text that
    // does not parse is not saved: the file has the field in use.
    void savingWhileTypingSavesTheTypedField_data()
    {
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("saved");
        QTest::newRow("valid") << "-x + y" << "-x + y";
        QTest::newRow("invalid") << "-x +" << "-omega*y";
    }

    void savingWhileTypingSavesTheTypedField()
    {
        QFETCH(QString, typed);
        QFETCH(QString, saved);
        newTypedScene();
        typeComponent(0, typed);
        QVERIFY(panel()->hasPendingExpressions());
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("typed.json"));
        QString problem;
        QVERIFY2(m_window->saveScene(file, &problem), qPrintable(problem));
        QVERIFY(!panel()->hasPendingExpressions());
        const Scene read = loadSceneFile(file.toStdString());
        QVERIFY(expressionOf(read) != nullptr);
        QCOMPARE(QString::fromStdString(expressionOf(read)->rhs[0]), saved);
        QCOMPARE(QString::fromStdString(expressionOf(m_window->scene())->rhs[0]), saved);
        waitForRuns();
    }

    void invalidIntermediateTextNeverCommitted_data()
    {
        QTest::addColumn<int>("component");
        QTest::addColumn<QString>("text");  // typed key by key, then the pause
        QTest::addColumn<QString>("error"); // shown after the pause ("": the text is applied)
        QTest::newRow("sin(x)*y: prefixes sin( and sin(x)* fail") << 0 << "sin(x)*y" << "";
        QTest::newRow("ends open") << 1 << "x*(y" << "dy/dt: missing closing parenthesis at 4";
        QTest::newRow("unknown variable") << 0 << "-q" << "dx/dt: unknown variable 'q' at 1";
        QTest::newRow("two operators") << 1 << "x+*y" << "dy/dt: unexpected operator '*' at 2";
        QTest::newRow("x^2 - y") << 1 << "x^2 - y" << "";
    }

    void invalidIntermediateTextNeverCommitted()
    {
        QFETCH(int, component);
        QFETCH(QString, text);
        QFETCH(QString, error);
        newTypedScene();
        const ExpressionDef committed = *expressionOf(m_window->scene());
        const int steps = m_window->undoStack()->count();
        // Every field the scene takes passes through here: none may be an intermediate text.
        std::vector<FieldDef> taken;
        connect(panel(), &ScenePanel::fieldEdited, this, [&taken](const FieldDef &f) { taken.push_back(f); });
        typeComponent(component, text);
        QVERIFY(taken.empty());
        QTRY_VERIFY_WITH_TIMEOUT(!panel()->hasPendingExpressions(), 10000);
        QCOMPARE(panel()->fieldError(), error);
        if (error.isEmpty()) {
            QCOMPARE(int(taken.size()), 1);
            QCOMPARE(QString::fromStdString(std::get<ExpressionDef>(taken.front()).rhs[std::size_t(component)]), text);
            QCOMPARE(QString::fromStdString(expressionOf(m_window->scene())->rhs[std::size_t(component)]), text);
            QCOMPARE(m_window->undoStack()->count(), steps + 1);
        } else {
            QVERIFY(taken.empty());
            QCOMPARE(expressionOf(m_window->scene())->rhs, committed.rhs);
            QCOMPARE(m_window->undoStack()->count(), steps);
            // Enter on the same text: still refused, still the committed field.
            QTest::keyClick(panel()->componentEditor(component), Qt::Key_Return);
            QCOMPARE(panel()->fieldError(), error);
            QCOMPARE(expressionOf(m_window->scene())->rhs, committed.rhs);
        }
        waitForRuns();
    }

    void endTimeChangesEveryRun_data()
    {
        QTest::addColumn<double>("t1");
        QTest::newRow("shorter") << 3.0;
        QTest::newRow("longer") << 12.5;
        QTest::newRow("backward") << -4.0;
    }

    void endTimeChangesEveryRun()
    {
        QFETCH(double, t1);
        newTypedScene();
        emit m_window->canvas()->seedAddRequested(QPointF(1, 0));
        emit m_window->canvas()->seedAddRequested(QPointF(-0.5, 0.5));
        waitForRuns();
        const double before = m_window->scene().time.t1;
        auto *end = named<NumberEdit>(QStringLiteral("time-end"));
        QVERIFY(end != nullptr && end->isVisibleTo(panel()));
        QCOMPARE(end->value(), before);
        type(end, QString::number(t1, 'g', 17));
        QCOMPARE(m_window->scene().time.t1, t1);
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Change Time Span"));
        waitForRuns();
        QCOMPARE(m_window->engine()->outcomes().size(), std::size_t(4)); // 2 integrators × 2 seeds
        for (const auto &[key, outcome] : m_window->engine()->outcomes())
            QVERIFY2(std::abs(outcome->trajectory.times.back() - t1) < 1e-9,
                     qPrintable(QStringLiteral("run %1/%2 ends at %3").arg(key.first).arg(key.second)
                                    .arg(outcome->trajectory.times.back())));
        m_window->undoStack()->undo();
        QCOMPARE(m_window->scene().time.t1, before);
        QCOMPARE(end->text().toDouble(), before); // the text reads back to the span in use
        waitForRuns();
        for (const auto &[key, outcome] : m_window->engine()->outcomes())
            QVERIFY(std::abs(outcome->trajectory.times.back() - before) < 1e-9);
    }

    void equalTimesAreRefused()
    {
        newTypedScene();
        const TimeDef time = m_window->scene().time;
        const int steps = m_window->undoStack()->count();
        auto *end = named<NumberEdit>(QStringLiteral("time-end"));
        type(end, QString::number(time.t0, 'g', 17));
        QCOMPARE(m_window->scene().time.t1, time.t1);
        QCOMPARE(m_window->undoStack()->count(), steps);
        QVERIFY2(panel()->fieldError().startsWith(QStringLiteral("Change Time Span refused")), qPrintable(panel()->fieldError()));
        QCOMPARE(end->text().toDouble(), time.t1); // the box shows the span in use again
    }

    void timeSpanShowsItsValue_data()
    {
        QTest::addColumn<double>("t1");
        QTest::newRow("an hour") << 3600.0;
        QTest::newRow("2π") << 2 * M_PI;
        QTest::newRow("a tenth of a microsecond") << 1e-7;
        QTest::newRow("a third") << 1.0 / 3.0;
    }

    /// The box shows the end in use, whatever its magnitude: the text reads back to the same
    /// double (a spin box showed 1e11 as 1e9 and 1e-7 as 0.000000).
    void timeSpanShowsItsValue()
    {
        QFETCH(double, t1);
        newTypedScene();
        auto *end = named<NumberEdit>(QStringLiteral("time-end"));
        type(end, QString::number(t1, 'g', 17));
        QCOMPARE(m_window->scene().time.t1, t1);
        QCOMPARE(end->text().toDouble(), t1);
        QCOMPARE(end->value(), t1);
        QVERIFY2(end->text().size() <= 18, qPrintable(end->text())); // the shortest text, not 17 digits always
    }

    /// Lesson 27 runs Robertson to 1e11: the box says so (a spin box capped at 1e9 said 1000000000).
    void lessonEndIsShownExactly()
    {
        QString problem;
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/27-robertson-3d.json"), &problem), qPrintable(problem));
        auto *end = named<NumberEdit>(QStringLiteral("time-end"));
        QVERIFY(end != nullptr && end->isVisibleTo(panel()));
        QCOMPARE(m_window->scene().time.t1, 1e11);
        QTRY_COMPARE(end->text(), QStringLiteral("1e+11"));
        QCOMPARE(end->value(), 1e11);
    }

    void timeSpanRefusesText_data()
    {
        QTest::addColumn<QString>("typed");
        QTest::newRow("a word") << QStringLiteral("soon");
        QTest::newRow("infinity") << QStringLiteral("inf");
        QTest::newRow("not a number") << QStringLiteral("nan");
        QTest::newRow("empty") << QString();
        QTest::newRow("a decimal comma") << QStringLiteral("2,5");
    }

    /// Text that is not a finite number is refused where it was typed; the span stays, and so
    /// does the undo stack.
    void timeSpanRefusesText()
    {
        QFETCH(QString, typed);
        newTypedScene();
        const TimeDef time = m_window->scene().time;
        const int steps = m_window->undoStack()->count();
        auto *end = named<NumberEdit>(QStringLiteral("time-end"));
        type(end, typed);
        QCOMPARE(m_window->scene().time.t1, time.t1);
        QCOMPARE(m_window->undoStack()->count(), steps);
        QCOMPARE(panel()->fieldError(), QStringLiteral("t1: '%1' is not a number").arg(typed));
        QCOMPARE(end->text().toDouble(), time.t1);
    }

    void titleAndDescriptionAreEdited()
    {
        QString problem;
        QVERIFY2(m_window->openScene(QStringLiteral(":/scenes/01-euler-spiral.json"), &problem), qPrintable(problem));
        const std::string lesson = m_window->scene().title;
        QTest::mouseClick(named<QPushButton>(QStringLiteral("type-field")), Qt::LeftButton);
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled (from ")));
        auto *title = named<QLineEdit>(QStringLiteral("scene-title"));
        QVERIFY(title != nullptr);
        QCOMPARE(title->text(), QString::fromStdString(lesson));
        title->setFocus();
        QTest::keyClick(title, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(title, QStringLiteral("My spiral"));
        QCOMPARE(m_window->scene().title, std::string("My spiral"));
        QVERIFY2(m_window->windowTitle().startsWith(QStringLiteral("My spiral[*]")), qPrintable(m_window->windowTitle()));
        QCOMPARE(m_window->undoStack()->count(), 2); // the typing is one step
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Edit Title"));
        auto *description = named<QPlainTextEdit>(QStringLiteral("scene-description"));
        QVERIFY(description != nullptr);
        description->setFocus();
        description->selectAll();
        QTest::keyClicks(description, QStringLiteral("Mine."));
        QCOMPARE(m_window->scene().description, std::string("Mine."));
        QCOMPARE(m_window->undoStack()->count(), 3);
        m_window->undoStack()->undo();
        QVERIFY(m_window->scene().description != "Mine.");
        m_window->undoStack()->undo();
        QCOMPARE(m_window->scene().title, lesson);
        QCOMPARE(title->text(), QString::fromStdString(lesson));
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled (from ")));
        waitForRuns();
    }

    void variablesAreAddedAndRemoved()
    {
        newTypedScene();
        emit m_window->canvas()->seedAddRequested(QPointF(1, 0));
        waitForRuns();
        QVERIFY(named<QToolButton>(QStringLiteral("remove-variable-0")) == nullptr); // the plane is the least
        QTest::mouseClick(named<QPushButton>(QStringLiteral("add-variable")), Qt::LeftButton);
        QTRY_COMPARE(expressionOf(m_window->scene())->variables, (std::vector<std::string>{"x", "y", "z"}));
        QCOMPARE(expressionOf(m_window->scene())->rhs.back(), std::string("0"));
        QCOMPARE(m_window->scene().seeds.front(), (std::vector<double>{1, 0, 0}));
        QTRY_VERIFY(panel()->componentEditor(2) != nullptr);
        QCOMPARE(panel()->componentEditor(2)->text(), QStringLiteral("0"));
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Add Variable z"));
        // dz/dt = -z, and x's line uses z: removing z is then refused.
        typeComponent(2, QStringLiteral("-z"));
        QTest::keyClick(panel()->componentEditor(2), Qt::Key_Return);
        typeComponent(0, QStringLiteral("-omega*y + z"));
        QTest::keyClick(panel()->componentEditor(0), Qt::Key_Return);
        QCOMPARE(expressionOf(m_window->scene())->rhs, (std::vector<std::string>{"-omega*y + z", "omega*x", "-z"}));
        const int steps = m_window->undoStack()->count();
        QTest::mouseClick(named<QToolButton>(QStringLiteral("remove-variable-2")), Qt::LeftButton);
        QTRY_VERIFY(!panel()->fieldError().isEmpty());
        QVERIFY2(panel()->fieldError().startsWith(QStringLiteral("Remove Variable z refused")), qPrintable(panel()->fieldError()));
        QCOMPARE(expressionOf(m_window->scene())->variables.size(), std::size_t(3));
        QCOMPARE(m_window->undoStack()->count(), steps);
        typeComponent(0, QStringLiteral("-omega*y"));
        QTest::keyClick(panel()->componentEditor(0), Qt::Key_Return);
        QTest::mouseClick(named<QToolButton>(QStringLiteral("remove-variable-2")), Qt::LeftButton);
        QTRY_COMPARE(expressionOf(m_window->scene())->variables, (std::vector<std::string>{"x", "y"}));
        QCOMPARE(m_window->scene().seeds.front(), (std::vector<double>{1, 0}));
        QTRY_VERIFY(panel()->componentEditor(2) == nullptr);
        waitForRuns();
        m_window->undoStack()->undo();
        QCOMPARE(expressionOf(m_window->scene())->variables.size(), std::size_t(3));
        QCOMPARE(m_window->scene().seeds.front().size(), std::size_t(3));
        waitForRuns();
    }

    void parametersAreAddedRangedAndRemoved()
    {
        newTypedScene();
        auto *name = named<QLineEdit>(QStringLiteral("new-parameter-name"));
        QVERIFY(name != nullptr);
        name->setText(QStringLiteral("k"));
        QTest::mouseClick(named<QPushButton>(QStringLiteral("add-parameter")), Qt::LeftButton);
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), 1.0);
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Add Parameter k"));
        QTRY_VERIFY(named<NumberEdit>(QStringLiteral("parameter-k")) != nullptr);
        // A taken name, and no name, are refused.
        name->setText(QStringLiteral("x"));
        QTest::mouseClick(named<QPushButton>(QStringLiteral("add-parameter")), Qt::LeftButton);
        QCOMPARE(panel()->fieldError(), QStringLiteral("Add Parameter x refused: 'x' is taken already"));
        QCOMPARE(expressionOf(m_window->scene())->parameters.size(), std::size_t(2));

        // The slider's range: 0 … 10, so that its middle is k = 5.
        type(named<NumberEdit>(QStringLiteral("parameter-max-k")), QString::number(10));
        type(named<NumberEdit>(QStringLiteral("parameter-min-k")), QString::number(0));
        auto *slider = named<QSlider>(QStringLiteral("parameter-slider-k"));
        QCOMPARE(slider->value(), 100); // k = 1 of 0 … 10
        slider->setSliderDown(true);
        slider->setSliderPosition(500);
        slider->setSliderDown(false);
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), 5.0);

        typeComponent(1, QStringLiteral("k*x"));
        QTest::keyClick(panel()->componentEditor(1), Qt::Key_Return);
        const int steps = m_window->undoStack()->count();
        QTest::mouseClick(named<QToolButton>(QStringLiteral("remove-parameter-k")), Qt::LeftButton);
        QTRY_VERIFY(!panel()->fieldError().isEmpty());
        QVERIFY2(panel()->fieldError().startsWith(QStringLiteral("Remove Parameter k refused")), qPrintable(panel()->fieldError()));
        QCOMPARE(m_window->undoStack()->count(), steps);
        typeComponent(1, QStringLiteral("omega*x"));
        QTest::keyClick(panel()->componentEditor(1), Qt::Key_Return);
        QTest::mouseClick(named<QToolButton>(QStringLiteral("remove-parameter-k")), Qt::LeftButton);
        QTRY_COMPARE(expressionOf(m_window->scene())->parameters.count("k"), std::size_t(0));
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Remove Parameter k"));
        QTRY_VERIFY(named<NumberEdit>(QStringLiteral("parameter-k")) == nullptr);
        m_window->undoStack()->undo();
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), 5.0);
        // The range chosen stays with the parameter while the scene is the same.
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-max-k"))->value(), 10.0);
        waitForRuns();
    }

    /// The slider's ends are the scene's (issue 15): one undo step each, saved and read back, the
    /// value's box bounded by them, a value outside moved to the nearer end in the same step.
    void sliderRangeIsSavedInTheScene()
    {
        newTypedScene();
        const int steps = m_window->undoStack()->count();
        QVERIFY(expressionOf(m_window->scene())->ranges.empty());
        auto *to = named<NumberEdit>(QStringLiteral("parameter-max-omega"));
        auto *from = named<NumberEdit>(QStringLiteral("parameter-min-omega"));
        QVERIFY(to != nullptr && from != nullptr);
        QCOMPARE(from->value(), 0.0); // the window's default for omega = 1: 0 … 4
        QCOMPARE(to->value(), 4.0);
        type(to, QStringLiteral("3"));
        const auto range = [this] { return expressionOf(m_window->scene())->ranges.at("omega"); };
        QCOMPARE(range(), (std::array<double, 2>{0, 3}));
        QCOMPARE(m_window->undoStack()->count(), steps + 1);
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Change Slider Range omega"));
        QTRY_VERIFY(m_window->isWindowModified());
        // From 2: omega = 1 is moved to 2 in the same step as the range (each end typed is a
        // gesture of its own: one step each).
        type(from, QStringLiteral("2"));
        QCOMPARE(range(), (std::array<double, 2>{2, 3}));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 2.0);
        QCOMPARE(m_window->undoStack()->count(), steps + 2);
        m_window->undoStack()->undo();
        QCOMPARE(range(), (std::array<double, 2>{0, 3}));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 1.0);
        m_window->undoStack()->redo();
        QCOMPARE(range(), (std::array<double, 2>{2, 3}));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 2.0);
        auto *spin = named<NumberEdit>(QStringLiteral("parameter-omega"));
        auto *slider = named<QSlider>(QStringLiteral("parameter-slider-omega"));
        QCOMPARE(spin->value(), 2.0);
        // The saved range bounds the value too: a value past it is refused where it was typed.
        type(spin, QStringLiteral("3.5"));
        QCOMPARE(panel()->fieldError(), QStringLiteral("omega = 3.5 is outside its slider's range, 2 to 3"));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 2.0);
        QCOMPARE(spin->value(), 2.0);
        QCOMPARE(spin->text(), QStringLiteral("2"));
        QCOMPARE(slider->value(), 0);
        slider->setSliderDown(true);
        slider->setSliderPosition(500);
        slider->setSliderDown(false);
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 2.5);
        // An end past the other is refused by the panel, and nothing changes.
        type(from, QStringLiteral("3.5"));
        QCOMPARE(panel()->fieldError(), QStringLiteral("The slider of omega needs from < to"));
        QCOMPARE(range(), (std::array<double, 2>{2, 3}));
        // The box shows the range the scene holds again, so that editing the other end next
        // cannot save the refused value: to = 5 gives [2, 5], not [3.5, 5].
        QCOMPARE(from->value(), 2.0);
        type(to, QStringLiteral("5"));
        QCOMPARE(range(), (std::array<double, 2>{2, 5}));
        type(to, QStringLiteral("3"));
        QCOMPARE(range(), (std::array<double, 2>{2, 3}));

        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("ranged.json"));
        QString problem;
        QVERIFY2(m_window->saveScene(file, &problem), qPrintable(problem));
        QTRY_VERIFY(!m_window->isWindowModified());
        const Scene read = loadSceneFile(file.toStdString());
        QCOMPARE(expressionOf(read)->ranges.at("omega"), (std::array<double, 2>{2, 3}));
        QCOMPARE(expressionOf(read)->parameters.at("omega"), 2.5);
        QVERIFY2(m_window->openScene(file, &problem), qPrintable(problem));
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-min-omega"))->value(), 2.0);
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-max-omega"))->value(), 3.0);
        QCOMPARE(named<QSlider>(QStringLiteral("parameter-slider-omega"))->value(), 500);
        waitForRuns();
    }

    /// Undoing a range edit brings back the range and the value it moved, and the saved scene.
    void sliderRangeEditIsUndone()
    {
        newTypedScene();
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("plain.json"));
        QString problem;
        QVERIFY2(m_window->saveScene(file, &problem), qPrintable(problem));
        QTRY_VERIFY(!m_window->isWindowModified());
        const int steps = m_window->undoStack()->count();
        type(named<NumberEdit>(QStringLiteral("parameter-min-omega")), QString::number(1.5));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 1.5);
        QTRY_VERIFY(m_window->isWindowModified());
        m_window->undoStack()->undo();
        QCOMPARE(m_window->undoStack()->count(), steps + 1);
        QCOMPARE(m_window->undoStack()->index(), steps);
        QVERIFY(expressionOf(m_window->scene())->ranges.empty());
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("omega"), 1.0);
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-min-omega"))->value(), 0.0);
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-omega"))->value(), 1.0);
        waitForRuns();
    }

    void fileWithoutRangesHasTheDefaultSlider_data()
    {
        QTest::addColumn<QString>("ranges");
        QTest::addColumn<double>("min");
        QTest::addColumn<double>("max");
        QTest::newRow("none: the window's 0 … 4k") << "" << 0.0 << 10.0;
        QTest::newRow("saved") << ", \"ranges\": {\"k\": [-1, 5]}" << -1.0 << 5.0;
    }

    void fileWithoutRangesHasTheDefaultSlider()
    {
        QFETCH(QString, ranges);
        QFETCH(double, min);
        QFETCH(double, max);
        QTemporaryDir dir;
        openRotationWithK(dir, QStringLiteral("2.5"), ranges);
        QString problem;
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-min-k"))->value(), min);
        QCOMPARE(named<NumberEdit>(QStringLiteral("parameter-max-k"))->value(), max);
        QCOMPARE(named<QSlider>(QStringLiteral("parameter-slider-k"))->value(), int(std::round((2.5 - min) / (max - min) * 1000)));
        // Saved again unchanged: no ranges key appears that the file did not have.
        const QString again = dir.filePath(QStringLiteral("again.json"));
        QVERIFY2(m_window->saveScene(again, &problem), qPrintable(problem));
        QCOMPARE(expressionOf(loadSceneFile(again.toStdString()))->ranges.size(), ranges.isEmpty() ? std::size_t(0) : std::size_t(1));
        waitForRuns();
    }

    void parameterIsShownAsHeld_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<QString>("shown");
        QTest::addColumn<double>("typed");
        QTest::newRow("a nanosecond's rate") << 1e-9 << QStringLiteral("1e-09") << 2.5e-9;
        QTest::newRow("Robertson's k2") << 3e7 << QStringLiteral("3e+07") << 4e7;
        QTest::newRow("nine digits") << 1.23456789 << QStringLiteral("1.23456789") << 1.0 / 3.0;
    }

    /// A parameter's box shows the value the field uses, at any magnitude (a spin box with four
    /// or eight decimals showed 1e-9 as 0), and what is typed is taken to the last digit.
    void parameterIsShownAsHeld()
    {
        QFETCH(double, k);
        QFETCH(QString, shown);
        QFETCH(double, typed);
        QTemporaryDir dir;
        openRotationWithK(dir, QString::number(k, 'g', 17));
        auto *box = named<NumberEdit>(QStringLiteral("parameter-k"));
        QVERIFY(box != nullptr);
        QCOMPARE(box->text(), shown);
        type(box, QString::number(typed, 'g', 17));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), typed);
        QCOMPARE(box->text().toDouble(), typed);
        type(box, QStringLiteral("k"));
        QCOMPARE(panel()->fieldError(), QStringLiteral("k: 'k' is not a number"));
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), typed);
        waitForRuns();
    }

    /// Renaming a variable renames its every use, token by token, in one undo step; seeds and view stay.
    void variableIsRenamedEverywhere()
    {
        newTypedScene();
        emit m_window->canvas()->seedAddRequested(QPointF(1, 0.5));
        // xx, a name that begins as x does: a parameter, so that the line parses.
        panel()->findChild<QLineEdit *>(QStringLiteral("new-parameter-name"))->setText(QStringLiteral("xx"));
        QTest::mouseClick(named<QPushButton>(QStringLiteral("add-parameter")), Qt::LeftButton);
        QTRY_VERIFY(named<NumberEdit>(QStringLiteral("parameter-xx")) != nullptr);
        typeComponent(1, QStringLiteral("omega*x + 0*exp(x)*xx"));
        QTest::keyClick(panel()->componentEditor(1), Qt::Key_Return);
        QCOMPARE(expressionOf(m_window->scene())->rhs[1], std::string("omega*x + 0*exp(x)*xx"));
        const Scene before = m_window->scene();
        const int steps = m_window->undoStack()->count();
        typeVariableName(0, QStringLiteral("p"));
        QTRY_COMPARE(expressionOf(m_window->scene())->variables, (std::vector<std::string>{"p", "y"}));
        QCOMPARE(expressionOf(m_window->scene())->rhs, (std::vector<std::string>{"-omega*y", "omega*p + 0*exp(p)*xx"}));
        QCOMPARE(m_window->scene().seeds, before.seeds);
        QCOMPARE(m_window->scene().view.axes, before.view.axes);
        QCOMPARE(m_window->scene().view.x, before.view.x);
        QCOMPARE(m_window->undoStack()->count(), steps + 1);
        QCOMPARE(m_window->undoStack()->undoText(), QStringLiteral("Rename Variable x to p"));
        QTRY_COMPARE(panel()->componentEditor(1)->text(), QStringLiteral("omega*p + 0*exp(p)*xx"));
        QCOMPARE(panel()->variableNameEditor(0)->text(), QStringLiteral("p"));
        QVERIFY(panel()->fieldError().isEmpty());
        waitForRuns();
        m_window->undoStack()->undo();
        QCOMPARE(expressionOf(m_window->scene())->variables, (std::vector<std::string>{"x", "y"}));
        QCOMPARE(expressionOf(m_window->scene())->rhs, expressionOf(before)->rhs);
        QTRY_COMPARE(panel()->variableNameEditor(0)->text(), QStringLiteral("x"));
        waitForRuns();
    }

    void refusedNameKeepsTheOldOne_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("message");
        const QString head = QStringLiteral("Rename Variable x to %1 refused: ");
        QTest::newRow("another variable") << "y" << head.arg("y") + "'y' is a variable already";
        QTest::newRow("a parameter") << "omega" << head.arg("omega") + "'omega' is a parameter";
        QTest::newRow("time") << "t" << head.arg("t") + "'t' is the time";
        QTest::newRow("a constant") << "_pi" << head.arg("_pi") + "'_pi' is a muparser constant";
        QTest::newRow("a function") << "exp" << head.arg("exp") + "'exp' is a function";
        QTest::newRow("not a name") << "2x" << head.arg("2x") + "'2x' is not a name: a letter or _, then letters, digits or _ (at most 64)";
    }

    void refusedNameKeepsTheOldOne()
    {
        QFETCH(QString, name);
        QFETCH(QString, message);
        newTypedScene();
        const std::string before = serializeScene(m_window->scene());
        const int steps = m_window->undoStack()->count();
        typeVariableName(0, name);
        QTRY_COMPARE(panel()->fieldError(), message);
        QCOMPARE(serializeScene(m_window->scene()), before);
        QCOMPARE(m_window->undoStack()->count(), steps);
        QCOMPARE(panel()->variableNameEditor(0)->text(), QStringLiteral("x")); // the box shows the name in use
        waitForRuns();
    }

    void jacobianOfTypedField_data()
    {
        QTest::addColumn<QString>("f");
        QTest::addColumn<QString>("g");
        QTest::addColumn<QStringList>("entries"); // ∂f/∂x, ∂f/∂y, ∂g/∂x, ∂g/∂y ("": the core's text)
        QTest::addColumn<double>("trace");        // at the equilibrium nearest the origin
        QTest::addColumn<double>("determinant");
        QTest::addColumn<double>("re");           // its eigenvalues re ± i·im (im = 0: re and −re2)
        QTest::addColumn<double>("im");
        QTest::addColumn<QString>("lambdas");     // as the summary writes them
        QTest::newRow("spiral sink") << "-x + y" << "-x - y" << QStringList{"-1", "1", "-1", "-1"} << -2.0 << 2.0
                                     << -1.0 << 1.0 << "-1 ± 1i";
        QTest::newRow("centre") << "y" << "-4*x" << QStringList{"0", "1", "-4", "0"} << 0.0 << 4.0 << 0.0 << 2.0
                                << "0 ± 2i";
        QTest::newRow("pendulum") << "y" << "-sin(x) - 0.5*y" << QStringList{"0", "1", "", "-1/2"} << -0.5 << 1.0
                                  << -0.25 << std::sqrt(1 - 0.0625) << "-0.25 ± 0.968246i";
        QTest::newRow("saddle of x - x^3") << "x - x^3" << "-y" << QStringList{"", "0", "0", "-1"} << 0.0 << -1.0
                                           << 0.0 << 0.0 << "1, -1";
    }

    void jacobianOfTypedField()
    {
        QFETCH(QString, f);
        QFETCH(QString, g);
        QFETCH(QStringList, entries);
        QFETCH(double, trace);
        QFETCH(double, determinant);
        QFETCH(double, re);
        QFETCH(double, im);
        QFETCH(QString, lambdas);
        newTypedScene();
        emit m_window->canvas()->seedAddRequested(QPointF(1.5, 0.5));
        typeComponent(0, f);
        typeComponent(1, g);
        QTest::keyClick(panel()->componentEditor(1), Qt::Key_Return);
        QCOMPARE(expressionOf(m_window->scene())->rhs, (std::vector<std::string>{f.toStdString(), g.toStdString()}));

        // The formulas are the core's, the fixed ones as the course writes them.
        const ExpressionSystem typed(*expressionOf(m_window->scene()));
        QVERIFY(typed.symbolicJacobian() != nullptr);
        QCOMPARE(jacobian()->symbolicEntries(), typed.symbolicJacobian()->entries);
        QVERIFY(jacobian()->problem().isEmpty());
        for (int k = 0; k < 4; ++k)
            if (!entries[k].isEmpty())
                QCOMPARE(QString::fromStdString(jacobian()->symbolicEntries()[std::size_t(k)]), entries[k]);

        // At the equilibrium nearest the origin, once View ▸ Equilibria has found it.
        m_window->findChild<QAction *>(QStringLiteral("show-equilibria"))->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->phaseAnalysis()->portrait() != nullptr &&
                                     !m_window->phaseAnalysis()->busy() &&
                                     !m_window->phaseAnalysis()->portrait()->equilibria.empty(),
                                 kComputeTimeoutMs);
        const auto &equilibria = m_window->phaseAnalysis()->portrait()->equilibria;
        QTRY_COMPARE(jacobian()->pointCount(), int(m_window->scene().seeds.size() + equilibria.size()));
        std::size_t nearest = 0;
        for (std::size_t k = 0; k < equilibria.size(); ++k)
            if (equilibria[k].x.norm() < equilibria[nearest].x.norm())
                nearest = k;
        QVERIFY(equilibria[nearest].x.norm() < 1e-8);
        jacobian()->selectPoint(int(m_window->scene().seeds.size() + nearest));
        QVERIFY(std::abs(jacobian()->trace() - trace) < 1e-9);
        QVERIFY(std::abs(jacobian()->determinant() - determinant) < 1e-9);
        const auto &lambda = jacobian()->eigenvalues();
        QCOMPARE(lambda.size(), std::size_t(2));
        if (im != 0) {
            for (const std::complex<double> &l : lambda) {
                QVERIFY(std::abs(l.real() - re) < 1e-9);
                QVERIFY(std::abs(std::abs(l.imag()) - im) < 1e-9);
            }
        } else { // real: their sum is the trace and their product the determinant
            QVERIFY(std::abs(lambda[0].imag()) < 1e-12 && std::abs(lambda[1].imag()) < 1e-12);
            QVERIFY(std::abs(lambda[0].real() + lambda[1].real() - trace) < 1e-9);
            QVERIFY(std::abs(lambda[0].real() * lambda[1].real() - determinant) < 1e-9);
        }
        QVERIFY2(jacobian()->summary().endsWith(QStringLiteral("λ = ") + lambdas), qPrintable(jacobian()->summary()));

        // At the seed (1.5, 0.5): the typed field's J there, which for x - x^3 is 1 − 3·1.5².
        jacobian()->selectPoint(0);
        Matrix J(2, 2);
        typed.jacobian(0, (Vector(2) << 1.5, 0.5).finished(), J);
        const std::vector<double> &numbers = jacobian()->numericEntries();
        QCOMPARE(numbers.size(), std::size_t(4));
        for (int k = 0; k < 4; ++k)
            QCOMPARE(numbers[std::size_t(k)], J(k / 2, k % 2));
        // Selecting the seed on the canvas selects it here too.
        jacobian()->selectPoint(int(m_window->scene().seeds.size()));
        emit m_window->canvas()->seedSelected(0);
        QCOMPARE(jacobian()->currentPoint(), 0);
        // Hovering the equilibrium's marker on the canvas selects it here.
        const Vector &at = equilibria[nearest].x;
        QTest::mouseMove(m_window->canvas(), QPoint(2, 2)); // from elsewhere: a move to where the mouse is is none
        QTest::mouseMove(m_window->canvas(), m_window->canvas()->toPixel(QPointF(at[0], at[1])).toPoint());
        QTRY_COMPARE(jacobian()->currentPoint(), int(m_window->scene().seeds.size() + nearest));
        QVERIFY(std::abs(jacobian()->trace() - trace) < 1e-9);
        waitForRuns();
    }

    // n = 3: Lorenz at the origin, J = [[-10, 10, 0], [28, -1, 0], [0, 0, -8/3]]: λ = -8/3 and the
    // roots of λ² + 11λ − 270, (−11 ± √1201)/2; tr J = −41/3, det J = 720.
    void jacobianOfThreeComponents()
    {
        Scene scene;
        ExpressionDef lorenz;
        lorenz.variables = {"x", "y", "z"};
        lorenz.rhs = {"10*(y-x)", "x*(28-z)-y", "x*y-8/3*z"};
        scene.field = lorenz;
        scene.seeds = {{1, 1, 1}, {0, 0, 0}};
        scene.time = {0, 1, 0.02};
        IntegratorDef rk4;
        rk4.solver.method = "rk4";
        rk4.solver.h = 0.01;
        scene.integrators = {rk4};
        m_window->setScene(scene);
        QCOMPARE(jacobian()->symbolicEntries().size(), std::size_t(9));
        QCOMPARE(jacobian()->symbolicEntries()[2], std::string("0"));
        QCOMPARE(jacobian()->pointCount(), 2);
        emit m_window->canvas()->seedSelected(1);
        QCOMPARE(jacobian()->currentPoint(), 1);
        QVERIFY(std::abs(jacobian()->trace() + 41.0 / 3) < 1e-9);
        QVERIFY(std::abs(jacobian()->determinant() - 720) < 1e-9);
        std::vector<double> lambda;
        for (const std::complex<double> &l : jacobian()->eigenvalues()) {
            QVERIFY(std::abs(l.imag()) < 1e-12);
            lambda.push_back(l.real());
        }
        std::sort(lambda.begin(), lambda.end());
        QCOMPARE(lambda.size(), std::size_t(3));
        QVERIFY(std::abs(lambda[0] - (-11 - std::sqrt(1201.0)) / 2) < 1e-9);
        QVERIFY(std::abs(lambda[1] + 8.0 / 3) < 1e-9);
        QVERIFY(std::abs(lambda[2] - (-11 + std::sqrt(1201.0)) / 2) < 1e-9);
        // At (1, 1, 1): ∂(x(28 − z) − y)/∂z = −x = −1, ∂(xy − 8z/3)/∂x = y = 1.
        emit m_window->canvas()->seedSelected(0);
        QCOMPARE(jacobian()->numericEntries()[5], -1.0);
        QCOMPARE(jacobian()->numericEntries()[6], 1.0);
        waitForRuns();
    }

    // A compiled preset has no formulas of its own: the panel shows its typed twin's, and its
    // numbers are the preset's analytic J.
    void jacobianOfPresetFromItsFormula_data()
    {
        QTest::addColumn<QString>("lesson");
        QTest::newRow("rotation") << ":/scenes/01-euler-spiral.json";
        QTest::newRow("van der pol") << ":/scenes/07-van-der-pol.json";
        QTest::newRow("lotka-volterra") << ":/scenes/09-lotka-volterra.json";
    }

    void jacobianOfPresetFromItsFormula()
    {
        QFETCH(QString, lesson);
        QString problem;
        QVERIFY2(m_window->openScene(lesson, &problem), qPrintable(problem));
        const auto &preset = std::get<PresetFieldDef>(m_window->scene().field);
        const ExpressionSystem twin(expressionOfPreset(preset.name, preset.parameters));
        QVERIFY(twin.symbolicJacobian() != nullptr);
        QVERIFY(jacobian()->fromPresetFormula());
        QCOMPARE(jacobian()->symbolicEntries(), twin.symbolicJacobian()->entries);
        QVERIFY(!m_window->scene().seeds.empty());
        jacobian()->selectPoint(0);
        const std::vector<double> &seed = m_window->scene().seeds.front();
        const Vector x = Eigen::Map<const Vector>(seed.data(), Eigen::Index(seed.size()));
        const std::unique_ptr<System> compiled = makePreset(preset.name, preset.parameters);
        Matrix J(compiled->dimension(), compiled->dimension());
        compiled->jacobian(m_window->scene().time.t0, x, J);
        const std::vector<double> &numbers = jacobian()->numericEntries();
        QCOMPARE(numbers.size(), std::size_t(J.size()));
        for (Eigen::Index i = 0; i < J.rows(); ++i)
            for (Eigen::Index j = 0; j < J.cols(); ++j)
                QVERIFY(std::abs(numbers[std::size_t(i * J.cols() + j)] - J(i, j)) <= 1e-12 * (1 + std::abs(J(i, j))));
        QVERIFY(std::abs(jacobian()->trace() - J.trace()) <= 1e-12 * (1 + J.norm()));
        QVERIFY(std::abs(jacobian()->determinant() - J.determinant()) <= 1e-12 * (1 + J.squaredNorm()));
        m_window->engine()->cancelAll();
        m_window->engine()->waitForIdle();
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestFieldEditor)
#include "test_field_editor.moc"
