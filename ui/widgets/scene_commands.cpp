#include "widgets/scene_commands.h"

#include "widgets/main_window.h"

#include <utility>

// The texts are in one context for the translators (QUndoCommand is not a QObject).

namespace fieldlab {

SceneCommand::SceneCommand(MainWindow *window, int gesture, const QString &text)
    : m_window(window), m_gesture(gesture)
{
    setText(text);
}

namespace {

QString seedText(SeedCommand::Kind kind)
{
    switch (kind) {
    case SeedCommand::Kind::Add:
        return QCoreApplication::translate("fieldlab::SceneCommand", "Add Seed");
    case SeedCommand::Kind::Move:
        return QCoreApplication::translate("fieldlab::SceneCommand", "Move Seed");
    case SeedCommand::Kind::Remove:
        break;
    }
    return QCoreApplication::translate("fieldlab::SceneCommand", "Remove Seed");
}

} // namespace

SeedCommand::SeedCommand(MainWindow *window, int gesture, Kind kind, std::size_t seed, std::vector<double> before,
                         std::vector<double> after)
    : SceneCommand(window, gesture, seedText(kind)), m_kind(kind), m_seed(seed), m_before(std::move(before)),
      m_after(std::move(after))
{
}

void SeedCommand::redo()
{
    switch (m_kind) {
    case Kind::Add:
        m_window->insertSeedAt(m_seed, m_after);
        break;
    case Kind::Move:
        m_window->placeSeed(m_seed, m_after);
        break;
    case Kind::Remove:
        m_window->eraseSeedAt(m_seed);
        break;
    }
    m_pushed = true;
}

void SeedCommand::undo()
{
    switch (m_kind) {
    case Kind::Add:
        m_window->eraseSeedAt(m_seed);
        break;
    case Kind::Move:
        m_window->placeSeed(m_seed, m_before);
        break;
    case Kind::Remove:
        m_window->insertSeedAt(m_seed, m_before);
        break;
    }
}

bool SeedCommand::mergeWith(const QUndoCommand *other)
{
    const auto *move = dynamic_cast<const SeedCommand *>(other);
    if (move == nullptr || move->m_kind != Kind::Move || move->m_seed != m_seed || move->m_gesture != m_gesture)
        return false;
    m_after = move->m_after;
    return true;
}

FieldCommand::FieldCommand(MainWindow *window, int gesture, const QString &text, FieldDef before, FieldDef after,
                           bool mergeable, bool alreadyApplied)
    : SceneCommand(window, gesture, text), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeable(mergeable)
{
    m_pushed = alreadyApplied;
    m_skipFirstRedo = alreadyApplied;
}

void FieldCommand::redo()
{
    if (m_skipFirstRedo) {
        m_skipFirstRedo = false;
        return;
    }
    // The live edit came from the panel, which shows it already (and is in the middle of its signal).
    m_window->applyField(m_after, m_pushed);
    m_pushed = true;
}

void FieldCommand::undo() { m_window->applyField(m_before, true); }

bool FieldCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const FieldCommand *>(other);
    if (edit == nullptr || !edit->m_mergeable || edit->m_gesture != m_gesture)
        return false;
    m_after = edit->m_after;
    return true;
}

SceneEditCommand::SceneEditCommand(MainWindow *window, int gesture, const QString &text, Scene before, Scene after,
                                   bool mergeable, bool panelShowsIt)
    : SceneCommand(window, gesture, text), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeable(mergeable), m_panelShowsIt(panelShowsIt)
{
}

void SceneEditCommand::redo()
{
    m_window->applyEditedScene(m_after, m_pushed || !m_panelShowsIt);
    m_pushed = true;
}

void SceneEditCommand::undo() { m_window->applyEditedScene(m_before, true); }

bool SceneEditCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const SceneEditCommand *>(other);
    if (edit == nullptr || !edit->m_mergeable || edit->m_gesture != m_gesture || edit->text() != text())
        return false;
    m_after = edit->m_after;
    return true;
}

namespace {

QString integratorText(IntegratorCommand::Kind kind, const IntegratorDef &before, const IntegratorDef &after)
{
    switch (kind) {
    case IntegratorCommand::Kind::Add:
        return QCoreApplication::translate("fieldlab::SceneCommand", "Add Integrator");
    case IntegratorCommand::Kind::Remove:
        return QCoreApplication::translate("fieldlab::SceneCommand", "Remove Integrator");
    case IntegratorCommand::Kind::Edit:
        break;
    }
    return IntegratorCommand::editText(before, after);
}

} // namespace

IntegratorCommand::IntegratorCommand(MainWindow *window, int gesture, Kind kind, std::size_t row,
                                     IntegratorDef before, IntegratorDef after)
    : SceneCommand(window, gesture, integratorText(kind, before, after)), m_kind(kind), m_row(row),
      m_before(std::move(before)), m_after(std::move(after))
{
}

QString IntegratorCommand::editText(const IntegratorDef &before, const IntegratorDef &after)
{
    const SolverDef &a = before.solver, &b = after.solver;
    if (before.enabled != after.enabled)
        return after.enabled ? QCoreApplication::translate("fieldlab::SceneCommand", "Enable Integrator") : QCoreApplication::translate("fieldlab::SceneCommand", "Disable Integrator");
    if (a.method != b.method)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Method");
    if (a.h != b.h)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Step Size");
    if (a.adaptive != b.adaptive)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Adaptivity");
    if (a.tolerance.tol != b.tolerance.tol || a.tolerance.atol != b.tolerance.atol || a.tolerance.rtol != b.tolerance.rtol)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Tolerance");
    if (a.newton.mode != b.newton.mode)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Newton Mode");
    if (before.color != after.color)
        return QCoreApplication::translate("fieldlab::SceneCommand", "Change Colour");
    return QCoreApplication::translate("fieldlab::SceneCommand", "Change Integrator");
}

void IntegratorCommand::redo()
{
    switch (m_kind) {
    case Kind::Add:
        m_window->insertIntegratorAt(m_row, m_after);
        break;
    case Kind::Remove:
        m_window->eraseIntegratorAt(m_row);
        break;
    case Kind::Edit:
        // The live edit came from the row's own widgets: rebuilding the row under them would
        // delete the sender of the signal.
        m_window->applyIntegrator(m_row, m_after, m_pushed);
        break;
    }
    m_pushed = true;
}

void IntegratorCommand::undo()
{
    switch (m_kind) {
    case Kind::Add:
        m_window->eraseIntegratorAt(m_row);
        break;
    case Kind::Remove:
        m_window->insertIntegratorAt(m_row, m_before);
        break;
    case Kind::Edit:
        m_window->applyIntegrator(m_row, m_before, true);
        break;
    }
}

bool IntegratorCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const IntegratorCommand *>(other);
    if (edit == nullptr || edit->m_kind != Kind::Edit || edit->m_row != m_row || edit->m_gesture != m_gesture)
        return false;
    m_after = edit->m_after;
    return true;
}

QString ShowFlagCommand::flagText(bool ShowDef::*flag, bool on)
{
    // Whole phrases for the translators, one pair per flag.
    struct Texts {
        bool ShowDef::*flag;
        const char *show, *hide;
    };
    static const Texts texts[] = {
        {&ShowDef::arrows, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Arrows"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Arrows")},
        {&ShowDef::streamlines, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Streamlines"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Streamlines")},
        {&ShowDef::exact, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Exact Solution"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Exact Solution")},
        {&ShowDef::steps, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Step Markers"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Step Markers")},
        {&ShowDef::error, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Error"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Error")},
        {&ShowDef::nullclines, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Nullclines"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Nullclines")},
        {&ShowDef::equilibria, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Equilibria"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Equilibria")},
        {&ShowDef::manifolds, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Manifolds"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Manifolds")},
        {&ShowDef::periods, QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Show Periods"),
         QT_TRANSLATE_NOOP("fieldlab::SceneCommand", "Hide Periods")},
    };
    for (const Texts &t : texts)
        if (t.flag == flag)
            return QCoreApplication::translate("fieldlab::SceneCommand", on ? t.show : t.hide);
    return QCoreApplication::translate("fieldlab::SceneCommand", "Change View Flag");
}

ShowFlagCommand::ShowFlagCommand(MainWindow *window, int gesture, bool ShowDef::*flag, bool on)
    : SceneCommand(window, gesture, flagText(flag, on)), m_flag(flag), m_on(on)
{
}

void ShowFlagCommand::redo() { m_window->applyShowFlag(m_flag, m_on); }

void ShowFlagCommand::undo() { m_window->applyShowFlag(m_flag, !m_on); }

TimeDirectionCommand::TimeDirectionCommand(MainWindow *window, int gesture, TimeDirection before, TimeDirection after)
    : SceneCommand(window, gesture, QCoreApplication::translate("fieldlab::SceneCommand", "Change Direction of Time")), m_before(before), m_after(after)
{
}

void TimeDirectionCommand::redo() { m_window->applyTimeDirection(m_after); }

void TimeDirectionCommand::undo() { m_window->applyTimeDirection(m_before); }

} // namespace fieldlab
