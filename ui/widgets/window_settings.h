#pragma once
// What the explorer remembers between sessions: where its window and docks were, the folder its
// file dialogs last used, the scene it last showed, the recent scene files and the size of the
// last exported picture. Every QSettings key of the window is read and written here, nowhere else.

#include <QByteArray>
#include <QSettings>
#include <QSize>
#include <QString>
#include <QStringList>

namespace fieldlab {

class WindowSettings {
public:
    /// The application's QSettings (organisation and application "FieldLab", set in main.cpp);
    /// tests redirect them with QSettings::setPath to a temporary folder.
    WindowSettings() = default;

    /// The Recent Scenes submenu holds at most this many files.
    static constexpr int kMaxRecentScenes = 8;

    /// QMainWindow::saveGeometry() and saveState() of the last session ("" before the first).
    QByteArray geometry() const;
    QByteArray windowState() const;
    void setWindowLayout(const QByteArray &geometry, const QByteArray &state);

    /// The folder the open, save and export dialogs start in ("" before the first was used).
    QString lastFolder() const;
    void setLastFolder(const QString &folder);

    /// The scene last opened or saved: a file, or a ":/scenes/…" lesson of the gallery.
    QString lastScene() const;
    void setLastScene(const QString &path);

    /// The size of the last exported picture; invalid before the first export or when the stored
    /// value is outside ExportSizeDialog's bounds (16 to 8192 px a side).
    QSize exportSize() const;
    void setExportSize(const QSize &size);

    /// Scene files, most recent first, at most kMaxRecentScenes, each an absolute path once.
    QStringList recentScenes() const;
    /// Puts path first (moving it there if it was listed) and drops the oldest past the cap.
    void addRecentScene(const QString &path);
    void removeRecentScene(const QString &path);
    void clearRecentScenes();

private:
    void setRecentScenes(const QStringList &paths);

    QSettings m_settings;
};

} // namespace fieldlab
