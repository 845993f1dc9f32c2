#pragma once
// The scene being edited, as a document: the Scene, its undo stack, the file it came from, the
// baseline it is compared with (the scene as last opened or saved) and its recovery file. Every
// change goes through here and is announced by kind, so that the window recomputes only what
// changed and the undo commands (scene_commands.h) need no window.

#include "fieldlab/scene.h"

#include <QObject>
#include <QString>

#include <cstdint>
#include <vector>

class QTimer;
class QUndoStack;

namespace fieldlab {

class SceneRecovery;

/// One of the View menu's flags saved in the scene (ShowDef::arrows, ShowDef::nullclines, …).
using ShowFlag = bool ShowDef::*;

class SceneDocument : public QObject {
    Q_OBJECT

public:
    /// recoveryPath: where the scene is autosaved while modified (SceneRecovery::defaultPath() in the window).
    explicit SceneDocument(const QString &recoveryPath, QObject *parent = nullptr);
    ~SceneDocument() override;

    const Scene &scene() const { return m_scene; }
    /// Every edit of the scene, one command each; a new scene clears it.
    QUndoStack *undoStack() const { return m_undo; }
    /// The file the scene came from or was saved to ("" for a gallery scene or a new one).
    const QString &filePath() const { return m_filePath; }
    /// The scene as it was opened or saved last.
    const Scene &baseline() const { return m_baseline; }

    /// Another scene to edit (opened, new, restored, set by a test): the undo steps of the previous
    /// one no longer apply. The baseline and the file stay.
    void setScene(const Scene &scene);
    /// The scene opened from filePath ("" for none): it is the baseline, unmodified.
    void adopt(const Scene &scene, const QString &filePath);
    /// The scene was written to filePath: it becomes the baseline.
    void markSaved(const QString &filePath);
    /// Restored from the recovery file: unsaved work, of no file; the baseline stays.
    void restore(const Scene &scene);

    /// The state of the scene, one number per state: each edit makes a new one, an undo or redo
    /// returns to the one its command recorded (scene_commands.h).
    std::uint64_t revision() const { return m_revision; }
    void setRevision(std::uint64_t revision);
    /// The scene differs from the baseline. The revision decides without looking at the scene when it
    /// is the saved one; otherwise the scene is compared as saved JSON once per revision (an edit
    /// taken back by hand, a seed added then removed, is no change).
    bool isModified() const;

    // The edits, without an undo step: the commands apply them, and a live edit that needs no
    // step (a pan, a stroke being painted) calls them directly. Each says what it changed.
    void insertSeed(std::size_t seed, const std::vector<double> &x);
    void moveSeed(std::size_t seed, const std::vector<double> &x);
    void removeSeed(std::size_t seed);
    void setView(const ViewDef &view);
    /// showInPanel: the panel must show the new field (false while its own widgets are the ones editing).
    void setField(const FieldDef &field, bool showInPanel);
    void insertIntegrator(std::size_t row, const IntegratorDef &integrator);
    void removeIntegrator(std::size_t row);
    void setIntegrator(std::size_t row, const IntegratorDef &integrator, bool showInPanel);
    /// A View layer on or off. Not an edit of the lesson: no new revision, so turning layers on
    /// and off neither marks the scene modified nor asks to save it; it is saved with the scene
    /// when the scene is (the layers as they are shown).
    void setShowFlag(ShowFlag flag, bool on);
    /// Flow mode on (its tracers) or off (nullopt): a View layer like setShowFlag, no new revision.
    void setFlow(const std::optional<FlowDef> &flow);
    void setTimeDirection(TimeDirection direction);
    /// The whole scene replaced by an edit (title, description, time span, a variable or parameter
    /// added or removed, a preset typed). The layers shown stay as they are: they are not part of
    /// an edit, so undoing one does not turn a layer off.
    void setEditedScene(const Scene &scene, bool showInPanel);

    /// Pushes an edit of the whole scene as one undo step, after the loader's own checks (what the
    /// document accepts, the file accepts when read back). False with the reason, "<text> refused: …",
    /// when refused: the scene and the stack are then as they were.
    bool pushSceneEdit(const Scene &after, const QString &text, int gesture, bool mergeable, bool panelShowsIt,
                       QString *error = nullptr);

    // The panel's edits of the whole scene, each one undo step through pushSceneEdit (gesture: the
    // user's gesture, see MainWindow::gesture()). True when pushed or when there is nothing to do
    // (the same time span, a variable asked of a field that has none); false with the reason when
    // refused, the scene and the stack as they were.
    bool editTitle(const QString &title, int gesture, QString *error = nullptr);
    bool editDescription(const QString &description, int gesture, QString *error = nullptr);
    bool editTimeSpan(double t0, double t1, int gesture, QString *error = nullptr);
    /// A typed field gains a variable (z, w, u, v, then x4, x5, …) at rest (its line "0"), and
    /// every seed a 0 for it; the exact solution, of the smaller system, is dropped.
    bool addVariable(int gesture, QString *error = nullptr);
    /// A typed field of three variables or more loses one; the seeds lose its component, and a
    /// drawn axis on it moves to the first free one.
    bool removeVariable(int component, int gesture, QString *error = nullptr);
    /// Refused unless name is an identifier not yet taken (t, a variable or a parameter).
    bool addParameter(const QString &name, double value, int gesture, QString *error = nullptr);
    /// Refused (by the field's own error) while a formula still uses it; its slider's range goes with it.
    bool removeParameter(const QString &name, int gesture, QString *error = nullptr);
    /// The slider of a typed field's parameter runs from min to max, saved in the scene; a value
    /// outside moves to the nearer end in the same step. Refused as the file would refuse it
    /// (min < max, finite). The steps of one gesture on one parameter merge.
    bool editParameterRange(const QString &name, double min, double max, int gesture, QString *error = nullptr);
    /// A typed field's variable renamed (renameVariable of expression_names.h) in every right-hand
    /// side, the exact solution and the invariant; seeds and view unchanged. Refused, with why,
    /// unless the name is free (an identifier, not t, a variable, a parameter, a muparser constant
    /// or function).
    bool renameVariable(int component, const QString &name, int gesture, QString *error = nullptr);

    SceneRecovery *recovery() const { return m_recovery; }
    /// Autosaves to path from now on; the scene as it is becomes the baseline.
    void setRecoveryFile(const QString &path);
    /// The autosave period, 30 s by default.
    void setAutosaveInterval(int milliseconds);
    /// Writes the recovery file if the scene is modified (SceneRecovery::autosave).
    bool autosave(QString *error = nullptr);

signals:
    /// Another scene altogether (setScene, adopt, restore).
    void sceneReplaced();
    void seedInserted(std::size_t seed);
    void seedMoved(std::size_t seed);
    void seedRemoved(std::size_t seed);
    void viewChanged();
    void fieldChanged(bool showInPanel);
    void integratorInserted(std::size_t row);
    void integratorRemoved(std::size_t row);
    void integratorChanged(std::size_t row, bool showInPanel);
    void showFlagChanged(fieldlab::ShowFlag flag);
    void flowChanged();
    void timeDirectionChanged();
    /// A whole-scene edit: runsChanged, whether anything the runs depend on changed (not only the
    /// texts); spanChanged, whether t0 or t1 did.
    void sceneEdited(bool runsChanged, bool spanChanged, bool showInPanel);
    /// The file the scene belongs to changed (opened, saved elsewhere, restored).
    void pathChanged();
    /// isModified() changed: at once when the scene returns to the saved revision, otherwise at most
    /// 10 times a second (a drag or a typing run is compared once per pause, not once per event).
    void modifiedChanged(bool modified);
    void autosaveFailed(const QString &error);

private:
    /// A new revision: the scene changed.
    void touch();
    void scheduleModifiedCheck();
    void reportModified();
    void watchRecovery();

    Scene m_scene;
    Scene m_baseline;
    QString m_filePath;
    QUndoStack *m_undo;
    SceneRecovery *m_recovery = nullptr;
    QTimer *m_autosave;
    QTimer *m_modifiedCheck;
    std::uint64_t m_revision = 0, m_lastRevision = 0, m_savedRevision = 0;
    mutable std::uint64_t m_comparedRevision = 0; ///< the revision m_comparedModified was found for
    mutable bool m_comparedModified = false;
    bool m_reportedModified = false;
};

} // namespace fieldlab
