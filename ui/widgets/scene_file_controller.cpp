#include "widgets/scene_file_controller.h"

#include "widgets/runs_csv.h"
#include "widgets/scene_document.h"
#include "widgets/scene_recovery.h"
#include "widgets/window_settings.h"

#include "render/gallery_text.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/xpp_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QWidget>

namespace fieldlab {

namespace {

/// A file name made of a scene's title: the characters that some file system refuses replaced by '-'.
QString fileNameFromTitle(const std::string &title, const QString &suffix)
{
    QString name = QString::fromStdString(title).trimmed();
    for (QChar &c : name)
        if (c.unicode() < 0x20 || QStringLiteral("/\\:*?\"<>|").contains(c))
            c = QLatin1Char('-');
    if (name.isEmpty() || name.startsWith(QLatin1Char('.')))
        name.prepend(QStringLiteral("scene"));
    return name + QLatin1Char('.') + suffix;
}

} // namespace

SceneFileController::SceneFileController(SceneDocument *document, WindowSettings *settings, QWidget *dialogParent)
    : QObject(dialogParent), m_document(document), m_settings(settings)
{
    m_ask = [dialogParent](const QString &question, QMessageBox::StandardButtons buttons) {
        return QMessageBox::question(dialogParent, tr("FieldLab"), question, buttons);
    };
    m_warn = [dialogParent](const QString &title, const QString &message) {
        QMessageBox::warning(dialogParent, title, message);
    };
    m_chooseFile = [dialogParent](QFileDialog::AcceptMode mode, const QString &caption, const QString &start,
                                  const QString &filter) {
        return mode == QFileDialog::AcceptOpen ? QFileDialog::getOpenFileName(dialogParent, caption, start, filter)
                                               : QFileDialog::getSaveFileName(dialogParent, caption, start, filter);
    };
    // Another scene is a lesson only when openScene says so.
    connect(m_document, &SceneDocument::sceneReplaced, this, [this] { m_galleryIndex = -1; });
}

QStringList SceneFileController::galleryPaths()
{
    QStringList paths;
    for (const QString &name : QDir(QStringLiteral(":/scenes")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        paths << QStringLiteral(":/scenes/") + name;
    return paths;
}

bool SceneFileController::openScene(const QString &path, QString *error)
{
    if (!loadScene(path, error))
        return false;
    rememberScene(path);
    return true;
}

bool SceneFileController::loadScene(const QString &path, QString *error)
{
    Scene scene;
    // An XPPAUT file is imported, not opened: the scene has no file of its own, so Save asks where
    // to write it and the .ode is never written over.
    const bool xpp = path.endsWith(QLatin1String(".ode"), Qt::CaseInsensitive);
    QStringList notes;
    try {
        if (xpp) {
            const XppImport imported = loadXppFile(path.toStdString());
            scene = imported.scene;
            for (const std::string &note : imported.notes)
                notes << QString::fromStdString(note);
        } else if (path.startsWith(QLatin1Char(':'))) {
            QFile file(path);
            if (!file.open(QIODevice::ReadOnly))
                throw SceneError("", "cannot open " + path.toStdString());
            scene = parseScene(file.readAll().toStdString());
        } else {
            scene = loadSceneFile(path.toStdString());
        }
        buildSystem(scene.field);
    } catch (const std::exception &e) {
        const QString message = tr("Cannot open %1: %2").arg(path, QString::fromUtf8(e.what()));
        emit statusMessage(message, 10000);
        if (error != nullptr)
            *error = message;
        return false;
    }
    m_document->adopt(scene, path.startsWith(QLatin1Char(':')) || xpp ? QString() : QFileInfo(path).absoluteFilePath());
    m_galleryIndex = int(galleryPaths().indexOf(path)); // Page Down goes on from a lesson
    emit sceneOpened();
    if (xpp)
        emit statusMessage(tr("Imported %1 from XPPAUT: save it as a scene to keep it. %2")
                               .arg(QDir::toNativeSeparators(path), notes.join(QStringLiteral("; "))),
                           15000);
    return true;
}

void SceneFileController::rememberScene(const QString &path)
{
    m_settings->setLastScene(path);
    if (path.startsWith(QLatin1Char(':')))
        return; // a lesson of the gallery is in the gallery, not among the recent files
    m_settings->addRecentScene(path);
    emit recentScenesChanged();
}

void SceneFileController::newScene()
{
    if (!confirmDiscardChanges())
        return;
    // A blank board for the class: the rotation field, Euler against RK4 at h = 0.1, and no seeds
    // until the teacher clicks them in.
    Scene scene = defaultScene();
    scene.title = tr("Untitled").toStdString();
    scene.description.clear();
    scene.seeds.clear();
    m_document->adopt(scene, QString());
    emit statusMessage(tr("A new scene: click the canvas to drop seeds."), 6000);
}

bool SceneFileController::saveScene(const QString &fileName, QString *error)
{
    emit aboutToSave();
    try {
        saveSceneFile(fileName.toStdString(), m_document->scene());
    } catch (const std::exception &e) {
        if (error != nullptr)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    m_document->markSaved(QFileInfo(fileName).absoluteFilePath());
    rememberScene(m_document->filePath());
    emit statusMessage(tr("Saved %1").arg(fileName), 5000);
    return true;
}

bool SceneFileController::confirmDiscardChanges()
{
    if (!m_document->isModified())
        return true;
    const auto answer = m_ask(tr("The scene '%1' has changes that are not saved. Save them?")
                                  .arg(galleryText(m_document->scene().title)),
                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Discard)
        return true;
    if (answer != QMessageBox::Save)
        return false;
    return saveToCurrentFile();
}

bool SceneFileController::offerRecovery()
{
    QString error;
    const std::optional<Scene> recovered = SceneRecovery::recover(m_document->recovery()->path(), &error);
    if (!recovered) {
        if (!error.isEmpty())
            emit statusMessage(tr("The recovery file could not be read (%1); it was left at %2")
                                         .arg(error, m_document->recovery()->path()), 10000);
        return false;
    }
    const auto answer = m_ask(tr("FieldLab did not close properly last time. Restore the scene '%1' "
                                 "as it was at its last autosave?")
                                  .arg(galleryText(recovered->title)),
                              QMessageBox::Yes | QMessageBox::No);
    if (answer != QMessageBox::Yes) {
        m_document->recovery()->discard();
        return false;
    }
    // Restored work is unsaved work: the baseline stays what it was, so it counts as modified.
    m_document->restore(*recovered);
    emit statusMessage(tr("Restored from %1").arg(m_document->recovery()->path()), 8000);
    return true;
}

QString SceneFileController::suggestedFileName(const QString &suffix) const
{
    if (m_document->filePath().isEmpty())
        return fileNameFromTitle(m_document->scene().title, suffix);
    return QFileInfo(m_document->filePath()).completeBaseName() + QLatin1Char('.') + suffix;
}

QString SceneFileController::chooseFile(QFileDialog::AcceptMode mode, const QString &caption, const QString &filter,
                                       const QString &suggestedName)
{
    const QString folder = m_settings->lastFolder();
    const QString start = suggestedName.isEmpty() ? folder : folder.isEmpty() ? suggestedName : QDir(folder).filePath(suggestedName);
    const QString path = m_chooseFile(mode, caption, start, filter);
    if (!path.isEmpty())
        m_settings->setLastFolder(QFileInfo(path).absolutePath());
    return path;
}

void SceneFileController::openFileDialog()
{
    if (!confirmDiscardChanges())
        return;
    const QString path = chooseFile(QFileDialog::AcceptOpen, tr("Open Scene"),
                                    tr("FieldLab scenes and XPPAUT files (*.json *.ode);;FieldLab scenes (*.json);;"
                                       "XPPAUT files (*.ode)"));
    if (!path.isEmpty())
        openOrWarn(path);
}

bool SceneFileController::openOrWarn(const QString &path)
{
    QString error;
    if (openScene(path, &error))
        return true;
    m_warn(tr("Open Scene"), error);
    return false;
}

bool SceneFileController::openAfterAsking(const QString &path) { return confirmDiscardChanges() && openOrWarn(path); }

void SceneFileController::openRecentScene(const QString &path)
{
    if (!QFileInfo::exists(path)) {
        m_settings->removeRecentScene(path);
        emit recentScenesChanged();
        emit statusMessage(tr("%1 no longer exists; it was removed from the recent scenes.")
                                     .arg(QDir::toNativeSeparators(path)), 10000);
        return;
    }
    openAfterAsking(path);
}

bool SceneFileController::saveOrWarn(const QString &path)
{
    QString error;
    if (saveScene(path, &error))
        return true;
    m_warn(tr("Save Scene"), error);
    return false;
}

bool SceneFileController::saveToCurrentFile()
{
    return m_document->filePath().isEmpty() ? saveFileDialog() : saveOrWarn(m_document->filePath());
}

bool SceneFileController::saveFileDialog()
{
    QString path = chooseFile(QFileDialog::AcceptSave, tr("Save Scene"), tr("FieldLab scenes (*.json)"),
                              suggestedFileName(QStringLiteral("json")));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty()) {
        // Typed without its suffix: the Open dialog lists *.json files only. The dialog asked
        // about replacing the name typed, not this one.
        path += QStringLiteral(".json");
        if (QFileInfo::exists(path)
            && m_ask(tr("%1 already exists. Replace it?").arg(QDir::toNativeSeparators(path)),
                     QMessageBox::Yes | QMessageBox::No) != QMessageBox::Yes)
            return false;
    }
    return saveOrWarn(path);
}

void SceneFileController::revertToSaved()
{
    if (m_document->filePath().isEmpty() || !m_document->isModified())
        return;
    // Saving first would make Revert a no-op: the question is only whether to drop the changes.
    const auto answer = m_ask(tr("Discard the changes to '%1' and reload it as it was last saved?")
                                  .arg(QFileInfo(m_document->filePath()).fileName()),
                              QMessageBox::Discard | QMessageBox::Cancel);
    if (answer != QMessageBox::Discard)
        return;
    QString error;
    if (!openScene(m_document->filePath(), &error))
        m_warn(tr("Revert"), error);
}

void SceneFileController::exportCsvDialog(const std::vector<std::string> &variables, const ComputeEngine &engine)
{
    const QString path = chooseFile(QFileDialog::AcceptSave, tr("Export Data"), tr("CSV (*.csv)"),
                                    suggestedFileName(QStringLiteral("csv")));
    if (path.isEmpty())
        return;
    QString error;
    if (!writeRunsCsv(path, m_document->scene(), variables, engine, &error))
        m_warn(tr("Export Data"), error);
}

} // namespace fieldlab
