#include "widgets/scene_commands.h"

#include <utility>

// The texts are in one context for the translators (QUndoCommand is not a QObject).

namespace fieldlab {

SceneCommand::SceneCommand(SceneDocument *document, int gesture, const QString &text)
    : m_document(document), m_gesture(gesture)
{
    setText(text);
}

void SceneCommand::redo()
{
    const std::uint64_t before = m_document->revision();
    apply();
    if (m_recorded) {
        m_document->setRevision(m_revisionAfter);
    } else {
        m_revisionBefore = before;
        m_revisionAfter = m_document->revision();
        m_recorded = true;
    }
    m_pushed = true;
}

void SceneCommand::undo()
{
    revert();
    m_document->setRevision(m_revisionBefore);
}

void SceneCommand::recordAppliedEdit(std::uint64_t revisionBefore)
{
    m_revisionBefore = revisionBefore;
    m_revisionAfter = m_document->revision();
    m_recorded = true;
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

SeedCommand::SeedCommand(SceneDocument *document, int gesture, Kind kind, std::size_t seed, std::vector<double> before,
                         std::vector<double> after)
    : SceneCommand(document, gesture, seedText(kind)), m_kind(kind), m_seed(seed), m_before(std::move(before)),
      m_after(std::move(after))
{
}

void SeedCommand::apply()
{
    switch (m_kind) {
    case Kind::Add:
        m_document->insertSeed(m_seed, m_after);
        break;
    case Kind::Move:
        m_document->moveSeed(m_seed, m_after);
        break;
    case Kind::Remove:
        m_document->removeSeed(m_seed);
        break;
    }
}

void SeedCommand::revert()
{
    switch (m_kind) {
    case Kind::Add:
        m_document->removeSeed(m_seed);
        break;
    case Kind::Move:
        m_document->moveSeed(m_seed, m_before);
        break;
    case Kind::Remove:
        m_document->insertSeed(m_seed, m_before);
        break;
    }
}

bool SeedCommand::mergeWith(const QUndoCommand *other)
{
    const auto *move = dynamic_cast<const SeedCommand *>(other);
    if (move == nullptr || move->m_kind != Kind::Move || move->m_seed != m_seed || move->m_gesture != m_gesture)
        return false;
    m_after = move->m_after;
    takeEndOf(*move);
    return true;
}

FieldCommand::FieldCommand(SceneDocument *document, int gesture, const QString &text, FieldDef before, FieldDef after,
                           bool mergeable)
    : SceneCommand(document, gesture, text), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeable(mergeable), m_skipFirstRedo(false)
{
}

FieldCommand::FieldCommand(SceneDocument *document, int gesture, const QString &text, FieldDef before, FieldDef after,
                           std::uint64_t revisionBefore)
    : SceneCommand(document, gesture, text), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeable(false), m_skipFirstRedo(true)
{
    m_pushed = true;
    recordAppliedEdit(revisionBefore);
}

void FieldCommand::apply()
{
    if (m_skipFirstRedo) {
        m_skipFirstRedo = false;
        return;
    }
    // The live edit came from the panel, which shows it already (and is in the middle of its signal).
    m_document->setField(m_after, m_pushed);
}

void FieldCommand::revert() { m_document->setField(m_before, true); }

bool FieldCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const FieldCommand *>(other);
    if (edit == nullptr || !edit->m_mergeable || edit->m_gesture != m_gesture)
        return false;
    m_after = edit->m_after;
    takeEndOf(*edit);
    return true;
}

SceneEditCommand::SceneEditCommand(SceneDocument *document, int gesture, const QString &text, Scene before, Scene after,
                                   bool mergeable, bool panelShowsIt)
    : SceneCommand(document, gesture, text), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeable(mergeable), m_panelShowsIt(panelShowsIt)
{
}

void SceneEditCommand::apply()
{
    m_document->setEditedScene(m_after, m_pushed || !m_panelShowsIt);
}

void SceneEditCommand::revert() { m_document->setEditedScene(m_before, true); }

bool SceneEditCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const SceneEditCommand *>(other);
    if (edit == nullptr || !edit->m_mergeable || edit->m_gesture != m_gesture || edit->text() != text())
        return false;
    m_after = edit->m_after;
    takeEndOf(*edit);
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

IntegratorCommand::IntegratorCommand(SceneDocument *document, int gesture, Kind kind, std::size_t row,
                                     IntegratorDef before, IntegratorDef after)
    : SceneCommand(document, gesture, integratorText(kind, before, after)), m_kind(kind), m_row(row),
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

void IntegratorCommand::apply()
{
    switch (m_kind) {
    case Kind::Add:
        m_document->insertIntegrator(m_row, m_after);
        break;
    case Kind::Remove:
        m_document->removeIntegrator(m_row);
        break;
    case Kind::Edit:
        // The live edit came from the row's own widgets: rebuilding the row under them would
        // delete the sender of the signal.
        m_document->setIntegrator(m_row, m_after, m_pushed);
        break;
    }
}

void IntegratorCommand::revert()
{
    switch (m_kind) {
    case Kind::Add:
        m_document->removeIntegrator(m_row);
        break;
    case Kind::Remove:
        m_document->insertIntegrator(m_row, m_before);
        break;
    case Kind::Edit:
        m_document->setIntegrator(m_row, m_before, true);
        break;
    }
}

bool IntegratorCommand::mergeWith(const QUndoCommand *other)
{
    const auto *edit = dynamic_cast<const IntegratorCommand *>(other);
    if (edit == nullptr || edit->m_kind != Kind::Edit || edit->m_row != m_row || edit->m_gesture != m_gesture)
        return false;
    m_after = edit->m_after;
    takeEndOf(*edit);
    return true;
}

TimeDirectionCommand::TimeDirectionCommand(SceneDocument *document, int gesture, TimeDirection before, TimeDirection after)
    : SceneCommand(document, gesture, QCoreApplication::translate("fieldlab::SceneCommand", "Change Direction of Time")), m_before(before), m_after(after)
{
}

void TimeDirectionCommand::apply() { m_document->setTimeDirection(m_after); }

void TimeDirectionCommand::revert() { m_document->setTimeDirection(m_before); }

} // namespace fieldlab
