#pragma once
// The File menu's work, apart from the menu itself: opening a scene file or a lesson of the
// gallery (after asking about unsaved changes), saving and saving as, Revert, the recent scenes
// and the last folder, the recovery offered after a crash, and exporting the runs as CSV. It
// acts on the document; the window shows what it says (statusMessage) and keeps the menus.

#include <QFileDialog>
#include <QMessageBox>
#include <QObject>
#include <QString>

#include <functional>
#include <string>
#include <vector>

namespace fieldlab {

class ComputeEngine;
class SceneDocument;
class WindowSettings;

class SceneFileController : public QObject {
    Q_OBJECT

public:
    /// How a question is asked: QMessageBox by default; tests answer without a dialog.
    using Asker = std::function<QMessageBox::StandardButton(const QString &question, QMessageBox::StandardButtons buttons)>;
    /// How a failure is said (a file not opened, saved or exported): QMessageBox::warning by default.
    using Warner = std::function<void(const QString &title, const QString &message)>;
    /// How a file is asked for: QFileDialog by default. start: the last folder used, with a
    /// suggested file name when saving. "" means cancelled.
    using FileChooser = std::function<QString(QFileDialog::AcceptMode mode, const QString &caption,
                                              const QString &start, const QString &filter)>;

    /// dialogParent: the window the default dialogs belong to.
    SceneFileController(SceneDocument *document, WindowSettings *settings, QWidget *dialogParent);

    void setAsker(Asker asker) { m_ask = std::move(asker); }
    void setWarner(Warner warner) { m_warn = std::move(warner); }
    void setFileChooser(FileChooser chooser) { m_chooseFile = std::move(chooser); }
    /// Says that something failed, as the Warner does.
    void warn(const QString &title, const QString &message) const { m_warn(title, message); }

    /// The gallery, in order: the scenes compiled in as resources.
    static QStringList galleryPaths();
    /// The scene's place in galleryPaths(), or −1 for a scene from a file or made in the window.
    int galleryIndex() const { return m_galleryIndex; }

    /// Opens a scene file or a ":/scenes/…" resource and remembers it as the last (and, for a
    /// file, a recent) scene; on failure keeps the current scene and says why.
    bool openScene(const QString &path, QString *error = nullptr);
    /// Opens path without remembering it as the last or a recent scene.
    bool loadScene(const QString &path, QString *error = nullptr);
    /// Saves the scene (atomically: a failed save leaves the old file as it was) and makes it
    /// the baseline of the unsaved-changes check.
    bool saveScene(const QString &fileName, QString *error = nullptr);
    /// Asks about unsaved changes (Save, Discard, Cancel) if there are any; true to go on.
    bool confirmDiscardChanges();
    /// If an earlier session left a recovery file, offers to restore it; true if it was restored.
    bool offerRecovery();

    // The File menu's actions.
    void newScene();
    void openFileDialog();
    /// Asks about unsaved changes, then opens path; says why if it could not.
    bool openAfterAsking(const QString &path);
    /// A recent scene: one that no longer exists leaves the list, and the status bar says so.
    void openRecentScene(const QString &path);
    bool saveToCurrentFile();
    bool saveFileDialog();
    void revertToSaved();
    /// Export ▸ Data: asks where, then writes the engine's runs (writeRunsCsv).
    void exportCsvDialog(const std::vector<std::string> &variables, const ComputeEngine &engine);

    /// What a save or export dialog proposes: the scene file's name, or its title, with suffix.
    QString suggestedFileName(const QString &suffix) const;
    /// The FileChooser, starting in the last folder used (which it then remembers).
    QString chooseFile(QFileDialog::AcceptMode mode, const QString &caption, const QString &filter,
                       const QString &suggestedName = QString());

signals:
    /// A sentence for the status bar, for timeout milliseconds (0: until the next one).
    void statusMessage(const QString &message, int timeout);
    /// A scene was opened (the window title names it, or the lesson it came from).
    void sceneOpened();
    /// The recent scenes changed (the window rebuilds its menu).
    void recentScenesChanged();
    /// About to save: whatever is being typed is committed first (Ctrl+S in the middle of typing
    /// saves what was typed).
    void aboutToSave();

private:
    bool openOrWarn(const QString &path);
    bool saveOrWarn(const QString &path);
    void rememberScene(const QString &path);

    SceneDocument *m_document;
    WindowSettings *m_settings;
    int m_galleryIndex = -1;
    Asker m_ask;
    Warner m_warn;
    FileChooser m_chooseFile;
};

} // namespace fieldlab
