#include "widgets/window_settings.h"

#include "widgets/export_size_dialog.h"

#include <QDir>
#include <QFileInfo>

namespace fieldlab {

namespace {

const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
const QString kLastFolder = QStringLiteral("files/lastFolder");
const QString kLastScene = QStringLiteral("files/lastScene");
const QString kRecent = QStringLiteral("files/recent");
const QString kExportSize = QStringLiteral("export/size");

/// One spelling per file, so that a file opened as "./a.json" and as "/home/t/a.json" is listed once.
QString absolute(const QString &path)
{
    return path.startsWith(QLatin1Char(':')) ? path : QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

} // namespace

QByteArray WindowSettings::geometry() const { return m_settings.value(kGeometry).toByteArray(); }

QByteArray WindowSettings::windowState() const { return m_settings.value(kState).toByteArray(); }

void WindowSettings::setWindowLayout(const QByteArray &geometry, const QByteArray &state)
{
    m_settings.setValue(kGeometry, geometry);
    m_settings.setValue(kState, state);
}

QString WindowSettings::lastFolder() const { return m_settings.value(kLastFolder).toString(); }

void WindowSettings::setLastFolder(const QString &folder) { m_settings.setValue(kLastFolder, absolute(folder)); }

QString WindowSettings::lastScene() const { return m_settings.value(kLastScene).toString(); }

void WindowSettings::setLastScene(const QString &path) { m_settings.setValue(kLastScene, absolute(path)); }

QSize WindowSettings::exportSize() const
{
    const QSize size = m_settings.value(kExportSize).toSize();
    auto inBounds = [](int side) {
        return side >= ExportSizeDialog::kMinimumSide && side <= ExportSizeDialog::kMaximumSide;
    };
    // A hand-edited or corrupt value is not offered: the dialog falls back to the canvas size.
    return inBounds(size.width()) && inBounds(size.height()) ? size : QSize();
}

void WindowSettings::setExportSize(const QSize &size) { m_settings.setValue(kExportSize, size); }

QStringList WindowSettings::recentScenes() const
{
    QStringList paths;
    for (const QString &path : m_settings.value(kRecent).toStringList())
        if (!path.isEmpty() && !paths.contains(path) && paths.size() < kMaxRecentScenes)
            paths << path;
    return paths;
}

void WindowSettings::addRecentScene(const QString &path)
{
    const QString file = absolute(path);
    QStringList paths = recentScenes();
    paths.removeAll(file);
    paths.prepend(file);
    setRecentScenes(paths.mid(0, kMaxRecentScenes));
}

void WindowSettings::removeRecentScene(const QString &path)
{
    QStringList paths = recentScenes();
    paths.removeAll(absolute(path));
    setRecentScenes(paths);
}

void WindowSettings::clearRecentScenes() { m_settings.remove(kRecent); }

void WindowSettings::setRecentScenes(const QStringList &paths) { m_settings.setValue(kRecent, paths); }

} // namespace fieldlab
