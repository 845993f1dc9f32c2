#pragma once
// Nothing lost: the scene as last opened or saved (the baseline), whether the window's scene
// differs from it, and a recovery file written while it does — every 30 s of changes — so that
// the work of a session killed by a crash or a power cut is offered back at the next start.

#include "fieldlab/scene.h"

#include <QObject>
#include <QString>

#include <optional>
#include <string>

namespace fieldlab {

class SceneRecovery : public QObject {
    Q_OBJECT

public:
    /// path: the recovery file (defaultPath() in the window; a temporary file in tests).
    explicit SceneRecovery(const QString &path, QObject *parent = nullptr);

    /// Where the window keeps its recovery file: $FIELDLAB_RECOVERY_FILE if set, otherwise
    /// recovery.json in the application's local data folder (~/.local/share/FieldLab/FieldLab).
    static QString defaultPath();

    const QString &path() const { return m_path; }
    /// The scene as it was opened or saved; this session's recovery file is removed (nothing to
    /// recover), one left by an earlier session is kept for offerRecovery.
    void setBaseline(const Scene &scene);
    /// The scene differs from the baseline (compared as saved JSON, so every edit counts).
    bool isModified(const Scene &scene) const;
    /// Writes the recovery file atomically if the scene differs from the baseline and from what
    /// was last written; removes its own file if the scene is back to the baseline. False with a reason
    /// when the write failed (the previous recovery file is then intact).
    bool autosave(const Scene &scene, QString *error = nullptr);
    /// Removes the recovery file: after a clean exit there is nothing to recover.
    void discard();

    /// The scene in a recovery file left by an earlier session, if there is a readable one.
    static std::optional<Scene> recover(const QString &path, QString *error = nullptr);

signals:
    /// setBaseline() ran: the scene given is now the one compared with.
    void baselineChanged();

private:
    QString m_path;
    std::string m_baseline; ///< serializeScene() of the baseline
    std::string m_written;  ///< serializeScene() of what the recovery file holds ("" for none)
};

} // namespace fieldlab
