#include "widgets/scene_recovery.h"

#include "fieldlab/scene_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace fieldlab {

SceneRecovery::SceneRecovery(const QString &path, QObject *parent) : QObject(parent), m_path(path) {}

QString SceneRecovery::defaultPath()
{
    const QString overridden = qEnvironmentVariable("FIELDLAB_RECOVERY_FILE");
    if (!overridden.isEmpty())
        return overridden;
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath(QStringLiteral("recovery.json"));
}

void SceneRecovery::setBaseline(const Scene &scene)
{
    m_baseline = serializeScene(scene);
    // Only this session's own recovery file: one left by a crashed session waits for
    // offerRecovery(), which the window calls once it is up.
    if (!m_written.empty())
        discard();
    Q_EMIT baselineChanged();
}

bool SceneRecovery::isModified(const Scene &scene) const { return serializeScene(scene) != m_baseline; }

bool SceneRecovery::autosave(const Scene &scene, QString *error)
{
    const std::string text = serializeScene(scene);
    if (text == m_baseline) {
        if (!m_written.empty())
            discard();
        return true;
    }
    if (text == m_written)
        return true;
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    try {
        saveSceneFile(m_path.toStdString(), scene);
    } catch (const std::exception &e) {
        if (error != nullptr)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    m_written = text;
    return true;
}

void SceneRecovery::discard()
{
    QFile::remove(m_path);
    m_written.clear();
}

std::optional<Scene> SceneRecovery::recover(const QString &path, QString *error)
{
    if (!QFileInfo::exists(path))
        return std::nullopt;
    try {
        return loadSceneFile(path.toStdString());
    } catch (const std::exception &e) {
        // A recovery file cut short by the crash itself: say so, never open half a scene.
        if (error != nullptr)
            *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

} // namespace fieldlab
