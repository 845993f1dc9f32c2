#pragma once
// Every edit of the scene as one undo step. A command holds the before and after of what it
// changes and applies them through the window's own edit functions, so that an undone or redone
// edit recomputes exactly what the live one did: a moved seed only its runs, a changed integrator
// only its own. Consecutive commands of one gesture (a drag, a slider sweep, a typing run) merge.

#include "fieldlab/scene.h"

#include <QCoreApplication>
#include <QUndoCommand>

#include <vector>

namespace fieldlab {

class MainWindow;

/// QUndoCommand::id() of the commands that merge: the seed moves of a drag (into the seed's
/// addition when the drag placed it), the field edits of a typing run or a slider sweep, the
/// settings of one integrator.
enum SceneCommandId { SeedCommandId = 1, FieldCommandId, IntegratorCommandId, SceneEditCommandId };

/// What the commands share: the window they edit and the gesture they belong to.
class SceneCommand : public QUndoCommand {
public:
    /// gesture: MainWindow::gesture() when the edit was made; commands of different gestures never merge.
    SceneCommand(MainWindow *window, int gesture, const QString &text);

protected:
    MainWindow *m_window;
    int m_gesture;
    bool m_pushed = false; ///< redo() has run once: the push that made the command (the live edit)
};

/// A seed added, moved or removed.
class SeedCommand : public SceneCommand {
public:
    enum class Kind { Add, Move, Remove };
    /// before: the seed before the edit (unused for Add); after: after it (unused for Remove).
    SeedCommand(MainWindow *window, int gesture, Kind kind, std::size_t seed, std::vector<double> before,
                std::vector<double> after);

    void undo() override;
    void redo() override;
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
    /// mergeable: typed and parameter edits merge within a gesture; alreadyApplied: the live edit
    /// was made before the command (a painted stroke), so its first redo() does nothing.
    FieldCommand(MainWindow *window, int gesture, const QString &text, FieldDef before, FieldDef after,
                 bool mergeable, bool alreadyApplied = false);

    void undo() override;
    void redo() override;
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
    IntegratorCommand(MainWindow *window, int gesture, Kind kind, std::size_t row, IntegratorDef before,
                      IntegratorDef after);

    void undo() override;
    void redo() override;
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
    SceneEditCommand(MainWindow *window, int gesture, const QString &text, Scene before, Scene after, bool mergeable,
                     bool panelShowsIt);

    void undo() override;
    void redo() override;
    int id() const override { return m_mergeable ? SceneEditCommandId : -1; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    Scene m_before, m_after;
    bool m_mergeable;
    bool m_panelShowsIt;
};

/// A View menu flag saved in the scene (arrows, streamlines, exact solution, steps, phase layers).
class ShowFlagCommand : public SceneCommand {
public:
    ShowFlagCommand(MainWindow *window, int gesture, bool ShowDef::*flag, bool on);

    void undo() override;
    void redo() override;

    /// "Show Arrows", "Hide Nullclines": the undo text of turning flag on or off.
    static QString flagText(bool ShowDef::*flag, bool on);

private:
    bool ShowDef::*m_flag;
    bool m_on;
};

/// The direction of time (forward, backward, both).
class TimeDirectionCommand : public SceneCommand {
public:
    TimeDirectionCommand(MainWindow *window, int gesture, TimeDirection before, TimeDirection after);

    void undo() override;
    void redo() override;

private:
    TimeDirection m_before, m_after;
};

} // namespace fieldlab
