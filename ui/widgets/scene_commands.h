#pragma once
// Every edit of the scene as one undo step. A command holds the before and after of what it
// changes and applies them through the document's edit functions (scene_document.h), whose
// signals tell the window what to recompute, so that an undone or redone edit recomputes exactly
// what the live one did: a moved seed only its runs, a changed integrator only its own. Each
// command records the document's revision before and after it, so that an undo back to the saved
// scene is unmodified without comparing scenes. Consecutive commands of one gesture (a drag, a
// slider sweep, a typing run) merge.

#include "widgets/scene_document.h"

#include <QCoreApplication>
#include <QUndoCommand>

#include <vector>

namespace fieldlab {

/// QUndoCommand::id() of the commands that merge: the seed moves of a drag (into the seed's
/// addition when the drag placed it), the field edits of a typing run or a slider sweep, the
/// settings of one integrator.
enum SceneCommandId { SeedCommandId = 1, FieldCommandId, IntegratorCommandId, SceneEditCommandId };

/// What the commands share: the document they edit, the gesture they belong to, and the
/// document's revisions before and after them.
class SceneCommand : public QUndoCommand {
public:
    /// gesture: MainWindow::gesture() when the edit was made; commands of different gestures never merge.
    SceneCommand(SceneDocument *document, int gesture, const QString &text);

    /// Applies the edit (apply()) and returns the document to the revision it made the first time.
    void redo() final;
    /// Takes the edit back (revert()) and returns the document to the revision before it.
    void undo() final;

protected:
    virtual void apply() = 0;
    virtual void revert() = 0;
    /// The edit was made live before the command (a painted stroke): revisionBefore is the
    /// document's revision before it, the present one the revision after it.
    void recordAppliedEdit(std::uint64_t revisionBefore);
    /// After a merge with other: this command now ends where other does.
    void takeEndOf(const SceneCommand &other) { m_revisionAfter = other.m_revisionAfter; }

    SceneDocument *m_document;
    int m_gesture;
    bool m_pushed = false; ///< redo() has run once: the push that made the command (the live edit)

private:
    bool m_recorded = false;
    std::uint64_t m_revisionBefore = 0, m_revisionAfter = 0;
};

/// A seed added, moved or removed.
class SeedCommand : public SceneCommand {
public:
    enum class Kind { Add, Move, Remove };
    /// before: the seed before the edit (unused for Add); after: after it (unused for Remove).
    SeedCommand(SceneDocument *document, int gesture, Kind kind, std::size_t seed, std::vector<double> before,
                std::vector<double> after);

    void apply() override;
    void revert() override;
    int id() const override { return m_kind == Kind::Remove ? -1 : SeedCommandId; }
    /// A move of the same seed in the same gesture: this command now ends where that one does.
    bool mergeWith(const QUndoCommand *other) override;

private:
    Kind m_kind;
    std::size_t m_seed;
    std::vector<double> m_before, m_after;
};

/// The field replaced: typed expressions, parameters, strokes drawn or erased.
class FieldCommand : public SceneCommand {
public:
    /// mergeable: typed and parameter edits merge within a gesture.
    FieldCommand(SceneDocument *document, int gesture, const QString &text, FieldDef before, FieldDef after,
                 bool mergeable);
    /// The live edit was made before the command (a painted stroke), from the document's
    /// revisionBefore: its first redo() does nothing.
    FieldCommand(SceneDocument *document, int gesture, const QString &text, FieldDef before, FieldDef after,
                 std::uint64_t revisionBefore);

    void apply() override;
    void revert() override;
    int id() const override { return m_mergeable ? FieldCommandId : -1; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    FieldDef m_before, m_after;
    bool m_mergeable;
    bool m_skipFirstRedo;
};

/// An integrator added, removed, or its settings changed (method, h, tolerance, colour, …).
class IntegratorCommand : public SceneCommand {
public:
    enum class Kind { Add, Remove, Edit };
    IntegratorCommand(SceneDocument *document, int gesture, Kind kind, std::size_t row, IntegratorDef before,
                      IntegratorDef after);

    void apply() override;
    void revert() override;
    int id() const override { return m_kind == Kind::Edit ? IntegratorCommandId : -1; }
    /// Another edit of the same row in the same gesture (the h slider swept).
    bool mergeWith(const QUndoCommand *other) override;

    /// The undo text of an edit: what differs between before and after ("Change Method").
    static QString editText(const IntegratorDef &before, const IntegratorDef &after);

private:
    Kind m_kind;
    std::size_t m_row;
    IntegratorDef m_before, m_after;
};

/// An edit of the scene beyond its field alone: its title, description or time span typed in the
/// panel, or a variable added or removed (which reshapes the seeds too). Holds both whole scenes.
class SceneEditCommand : public SceneCommand {
public:
    /// mergeable: the typing of one gesture in one box (same text) is one step; panelShowsIt: the
    /// live edit came from a panel box that already shows it (rebuilding it would take its focus).
    SceneEditCommand(SceneDocument *document, int gesture, const QString &text, Scene before, Scene after, bool mergeable,
                     bool panelShowsIt);

    void apply() override;
    void revert() override;
    int id() const override { return m_mergeable ? SceneEditCommandId : -1; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    Scene m_before, m_after;
    bool m_mergeable;
    bool m_panelShowsIt;
};

/// The direction of time (forward, backward, both).
class TimeDirectionCommand : public SceneCommand {
public:
    TimeDirectionCommand(SceneDocument *document, int gesture, TimeDirection before, TimeDirection after);

    void apply() override;
    void revert() override;

private:
    TimeDirection m_before, m_after;
};

} // namespace fieldlab
