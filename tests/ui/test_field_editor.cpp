// A new scene is an editable scene: File ▸ New, "Type This Field" turns the preset into its
// formula, and the panel then edits the expressions (applied once typing pauses, or at Enter; an
// invalid text never replaces the field in use), the variables, the parameters and their sliders,
// the title, description and time span — each one undo step. The field panel's Jacobian: the
// formulas of J, and at a seed or an equilibrium its numbers, trace, determinant and eigenvalues.

#include "ui_support.h"
#include "window_fixture.h"

#include "render/gallery_text.h"

#include "widgets/jacobian_view.h"
#include "widgets/phase_analysis.h"
#include "widgets/scene_panel.h"

#include "fieldlab/expression_system.h"

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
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
        auto *end = named<QDoubleSpinBox>(QStringLiteral("time-end"));
        QVERIFY(end != nullptr && end->isVisibleTo(panel()));
        QVERIFY(std::abs(end->value() - before) < 1e-6);
        end->setValue(t1);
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
        QVERIFY(std::abs(end->value() - before) < 1e-6); // shown to 6 decimals
        waitForRuns();
        for (const auto &[key, outcome] : m_window->engine()->outcomes())
            QVERIFY(std::abs(outcome->trajectory.times.back() - before) < 1e-9);
    }

    void equalTimesAreRefused()
    {
        newTypedScene();
        const TimeDef time = m_window->scene().time;
        const int steps = m_window->undoStack()->count();
        auto *end = named<QDoubleSpinBox>(QStringLiteral("time-end"));
        end->setValue(time.t0);
        QCOMPARE(m_window->scene().time.t1, time.t1);
        QCOMPARE(m_window->undoStack()->count(), steps);
        QVERIFY2(panel()->fieldError().startsWith(QStringLiteral("Change Time Span refused")), qPrintable(panel()->fieldError()));
        QVERIFY(std::abs(end->value() - time.t1) < 1e-6); // the box shows the span in use again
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
        QTRY_VERIFY(named<QDoubleSpinBox>(QStringLiteral("parameter-k")) != nullptr);
        // A taken name, and no name, are refused.
        name->setText(QStringLiteral("x"));
        QTest::mouseClick(named<QPushButton>(QStringLiteral("add-parameter")), Qt::LeftButton);
        QCOMPARE(panel()->fieldError(), QStringLiteral("Add Parameter x refused: 'x' is taken already"));
        QCOMPARE(expressionOf(m_window->scene())->parameters.size(), std::size_t(2));

        // The slider's range: 0 … 10, so that its middle is k = 5.
        named<QDoubleSpinBox>(QStringLiteral("parameter-max-k"))->setValue(10);
        named<QDoubleSpinBox>(QStringLiteral("parameter-min-k"))->setValue(0);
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
        QTRY_VERIFY(named<QDoubleSpinBox>(QStringLiteral("parameter-k")) == nullptr);
        m_window->undoStack()->undo();
        QCOMPARE(expressionOf(m_window->scene())->parameters.at("k"), 5.0);
        // The range chosen stays with the parameter while the scene is the same.
        QCOMPARE(named<QDoubleSpinBox>(QStringLiteral("parameter-max-k"))->value(), 10.0);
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
