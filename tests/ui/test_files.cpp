// The File menu and what the window remembers: New, Open, Recent Scenes, Save, Save As and Revert
// through the menu's own actions; a scene file dropped on the window; the [*] marker; and the
// settings one window leaves for the next (geometry and docks, last folder, last scene, export
// size, recent files). No test opens a real file dialog or touches the user's settings: QSettings
// live in a temporary folder, and the dialogs and questions are answered through the window's hooks.

#include "ui_support.h"

#include "widgets/analysis_dock.h"
#include "widgets/export_size_dialog.h"
#include "widgets/integrators_panel.h"
#include "widgets/scene_panel.h"
#include "widgets/time_series_dock.h"
#include "widgets/window_settings.h"

#include "fieldlab/scene_file.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUrl>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// The scene as saved JSON: two scenes are the same when these are.
std::string json(const Scene &scene) { return serializeScene(scene); }

std::string fileJson(const QString &path) { return json(loadSceneFile(path.toStdString())); }

QByteArray bytesOf(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

const QString kFirstLesson = QStringLiteral(":/scenes/01-euler-spiral.json");
const QString kVanDerPol = QStringLiteral(":/scenes/07-van-der-pol.json");

/// The edits a teacher makes, each through the signal or action the window reacts to.
enum class Edit { SeedAdded, IntegratorAdded, FieldTyped, LayerShown, DirectionChanged };

} // namespace

class TestFiles : public QObject {
    Q_OBJECT

    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<MainWindow> m_window;
    QStringList m_warnings;  ///< "title: message", in order
    QStringList m_questions; ///< what the window asked, in order
    QMessageBox::StandardButton m_answer = QMessageBox::Cancel;
    QStringList m_chooserStarts;   ///< where each file dialog would have started
    QStringList m_chooserCaptions; ///< and its caption
    QStringList m_chosen;          ///< what the next file dialogs answer ("" cancels)

    QString path(const QString &name) const { return m_dir->filePath(name); }

    /// A window as the tests use it: its questions, warnings and file dialogs answered here.
    std::unique_ptr<MainWindow> makeWindow()
    {
        auto window = std::make_unique<MainWindow>();
        window->setRecoveryFile(path(QStringLiteral("recovery-%1.json").arg(quintptr(window.get()))));
        window->setAsker([this](const QString &question, QMessageBox::StandardButtons) {
            m_questions << question;
            return m_answer;
        });
        window->setWarner([this](const QString &title, const QString &message) { m_warnings << title + QStringLiteral(": ") + message; });
        window->setFileChooser([this](QFileDialog::AcceptMode, const QString &caption, const QString &start, const QString &) {
            m_chooserCaptions << caption;
            m_chooserStarts << start;
            return m_chosen.isEmpty() ? QString() : m_chosen.takeFirst();
        });
        return window;
    }

    static QAction *action(const MainWindow &window, const char *name)
    {
        auto *a = window.findChild<QAction *>(QLatin1String(name));
        if (a == nullptr)
            qFatal("no action %s", name);
        return a;
    }

    static QMenu *recentMenu(const MainWindow &window) { return window.findChild<QMenu *>(QStringLiteral("file-recent")); }

    /// Recent Scenes ▸ Clear Recent as the menu shows it now (the entries it replaced linger until deleted).
    static QAction *clearRecent(const MainWindow &window) { return recentMenu(window)->actions().constLast(); }

    /// The Recent Scenes submenu as it reads ("" for a separator).
    static QStringList recentTexts(const MainWindow &window)
    {
        QStringList texts;
        for (const QAction *a : recentMenu(window)->actions())
            texts << a->text();
        return texts;
    }

    /// A scene file in the temporary folder: a lesson of the gallery saved under name.
    QString writeLesson(const QString &name, const QString &lesson = kVanDerPol)
    {
        QDir().mkpath(QFileInfo(path(name)).absolutePath());
        saveSceneFile(path(name).toStdString(), resourceScene(lesson));
        return path(name);
    }

    static void edit(MainWindow &window, Edit what)
    {
        switch (what) {
        case Edit::SeedAdded:
            emit window.canvas()->seedAddRequested(QPointF(0.25, -0.5));
            break;
        case Edit::IntegratorAdded:
            emit window.integratorsPanel()->integratorAddRequested();
            break;
        case Edit::FieldTyped:
        {
            ExpressionDef duffing;
            duffing.rhs = {"y", "x - x^3"};
            emit window.scenePanel()->fieldEdited(duffing);
        }
            break;
        case Edit::LayerShown:
            action(window, "show-equilibria")->trigger();
            break;
        case Edit::DirectionChanged:
            action(window, "direction-both")->trigger();
            break;
        }
    }

    static void drag(MainWindow &window, const QList<QUrl> &urls, bool *accepted)
    {
        QMimeData mime;
        mime.setUrls(urls);
        QDragEnterEvent enter(QPoint(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &enter);
        *accepted = enter.isAccepted();
        if (!*accepted)
            return;
        QDropEvent drop(QPointF(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&window, &drop);
    }

private slots:
    void init()
    {
        QSettings().clear(); // each test starts as a first session
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        m_warnings.clear();
        m_questions.clear();
        m_chooserStarts.clear();
        m_chooserCaptions.clear();
        m_chosen.clear();
        m_answer = QMessageBox::Cancel;
        m_window = makeWindow();
    }

    void cleanup()
    {
        m_window.reset();
        m_dir.reset();
    }

    void settingsStayInTheTestFolder()
    {
        WindowSettings().setLastFolder(path(QStringLiteral("here")));
        const QString file = QSettings().fileName();
        QVERIFY2(file.startsWith(qEnvironmentVariable("FIELDLAB_TEST_SETTINGS")), qPrintable(file));
        QCOMPARE(QSettings().value(QStringLiteral("files/lastFolder")).toString(), path(QStringLiteral("here")));
    }

    void fileMenuReadsInOrder()
    {
        const QMenu *file = nullptr;
        for (QAction *a : m_window->menuBar()->actions())
            if (a->text() == QStringLiteral("&File"))
                file = a->menu();
        QVERIFY(file != nullptr);
        QStringList texts;
        for (const QAction *a : file->actions())
            texts << a->text();
        QCOMPARE(texts, QStringList({"&New", "&Open…", "&Recent Scenes", "", "&Save", "Save &As…", "Re&vert", "",
                                     "&Export Image…", "Export Ani&mation…", "Export &Data (CSV)…", "", "&Quit"}));
        QCOMPARE(action(*m_window, "file-new")->shortcut(), QKeySequence(QKeySequence::New));
        QCOMPARE(action(*m_window, "file-save")->shortcut(), QKeySequence(QKeySequence::Save));
        QCOMPARE(action(*m_window, "file-save-as")->shortcut(), QKeySequence(QKeySequence::SaveAs));
        QCOMPARE(recentTexts(*m_window), QStringList({"No recent scenes", "", "&Clear Recent"}));
        QVERIFY(!clearRecent(*m_window)->isEnabled());
        QVERIFY2(!action(*m_window, "file-revert")->isEnabled(), "nothing to revert on a lesson of the gallery");
        QCOMPARE(m_window->windowTitle(), QStringLiteral("Euler spirals out[*] — FieldLab"));
    }

    void saveThroughTheMenuReloadsIdentically()
    {
        const QString file = writeLesson(QStringLiteral("lesson.json"));
        QVERIFY(m_window->openScene(file));
        edit(*m_window, Edit::SeedAdded);
        edit(*m_window, Edit::IntegratorAdded);
        QVERIFY(m_window->isModified());
        action(*m_window, "file-save")->trigger();
        QCOMPARE(m_chooserStarts, QStringList()); // saved to its file, no dialog
        QCOMPARE(m_warnings, QStringList());
        QVERIFY(!m_window->isModified());
        QVERIFY(!m_window->isWindowModified());

        const auto second = makeWindow();
        QVERIFY(second->openScene(file));
        QCOMPARE(json(second->scene()), json(m_window->scene()));
        QCOMPARE(second->scene().seeds.back(), std::vector<double>({0.25, -0.5}));
        QCOMPARE(second->scene().integrators.size(), resourceScene(kVanDerPol).integrators.size() + 1);
    }

    /// An XPPAUT file is imported: its scene has no file, so Save asks where (never over the .ode),
    /// and a refused one says its line.
    void openAnXppFile()
    {
        const QString ode = path(QStringLiteral("vdp.ode")), bad = path(QStringLiteral("bad.ode"));
        QFile file(ode);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("x'=y\ny'=mu*(1-x^2)*y-x\npar mu=2\ninit x=1\n@ total=10, dt=0.01, nplot=1\n");
        file.close();
        QFile refused(bad);
        QVERIFY(refused.open(QIODevice::WriteOnly));
        refused.write("x'=y\nwiener w\n");
        refused.close();
        QVERIFY(m_window->openScene(ode));
        const auto *field = std::get_if<ExpressionDef>(&m_window->scene().field);
        QVERIFY(field != nullptr);
        QCOMPARE(field->rhs.at(1), std::string("mu*(1-x^2)*y-x"));
        QCOMPARE(field->parameters.at("mu"), 2.0);
        QCOMPARE(m_window->document()->filePath(), QString());
        QString error;
        QVERIFY(!m_window->openScene(bad, &error));
        QVERIFY2(error.contains(QStringLiteral("line 2: wiener")), qPrintable(error));
        QCOMPARE(field->rhs.at(1), std::string("mu*(1-x^2)*y-x")); // the imported scene stays
    }

    void saveWithoutAFileIsSaveAs_data()
    {
        QTest::addColumn<bool>("fresh");
        QTest::addColumn<QString>("answer");
        QTest::addColumn<QString>("suggested");
        QTest::addColumn<QString>("written");
        QTest::newRow("a new scene") << true << "board.json" << "Untitled.json" << "board.json";
        QTest::newRow("a lesson of the gallery") << false << "spiral.json" << "Euler spirals out.json" << "spiral.json";
        QTest::newRow("typed without .json") << true << "board" << "Untitled.json" << "board.json";
    }

    void saveWithoutAFileIsSaveAs()
    {
        QFETCH(bool, fresh);
        QFETCH(QString, answer);
        QFETCH(QString, suggested);
        QFETCH(QString, written);
        if (fresh)
            action(*m_window, "file-new")->trigger();
        const std::size_t seeds = m_window->scene().seeds.size();
        edit(*m_window, Edit::SeedAdded);
        m_chosen << path(answer);
        action(*m_window, "file-save")->trigger();
        QCOMPARE(m_chooserCaptions, QStringList({"Save Scene"}));
        QCOMPARE(m_chooserStarts, QStringList({suggested})); // no folder used yet
        QCOMPARE(m_warnings, QStringList());
        QCOMPARE(fileJson(path(written)), json(m_window->scene()));
        QCOMPARE(m_window->windowTitle(), written + QStringLiteral("[*] — FieldLab"));
        QVERIFY(!m_window->isWindowModified());
        // From now on Save goes to that file without asking where.
        edit(*m_window, Edit::SeedAdded);
        action(*m_window, "file-save")->trigger();
        QCOMPARE(m_chooserStarts.size(), 1);
        QCOMPARE(fileJson(path(written)), json(m_window->scene()));
        QCOMPARE(m_window->scene().seeds.size(), seeds + 2);
    }

    void saveAsToAnUnwritablePathKeepsTheFile_data()
    {
        QTest::addColumn<QString>("target");
        QTest::newRow("a folder that does not exist") << "no-such-folder/copy.json";
        QTest::newRow("a file where the folder should be") << "lesson.json/copy.json";
    }

    void saveAsToAnUnwritablePathKeepsTheFile()
    {
        QFETCH(QString, target);
        const QString file = writeLesson(QStringLiteral("lesson.json"));
        const QByteArray before = bytesOf(file);
        QVERIFY(m_window->openScene(file));
        edit(*m_window, Edit::SeedAdded);
        const std::string edited = json(m_window->scene());
        m_chosen << path(target);
        action(*m_window, "file-save-as")->trigger();
        QCOMPARE(m_warnings, QStringList({QStringLiteral("Save Scene: cannot write '%1.saving~': the folder is missing or read-only")
                                              .arg(path(target))}));
        QCOMPARE(bytesOf(file), before);
        QVERIFY(!QFileInfo::exists(path(target)));
        QCOMPARE(json(m_window->scene()), edited);
        QVERIFY(m_window->isModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("lesson.json[*] — FieldLab"));
        // Save still means the file it came from.
        action(*m_window, "file-save")->trigger();
        QCOMPARE(m_chooserStarts.size(), 1);
        QCOMPARE(fileJson(file), edited);
    }

    void revert_data()
    {
        QTest::addColumn<int>("answer");
        QTest::addColumn<bool>("reverted");
        QTest::newRow("cancel keeps the changes") << int(QMessageBox::Cancel) << false;
        QTest::newRow("discard reloads the file") << int(QMessageBox::Discard) << true;
    }

    void revert()
    {
        QFETCH(int, answer);
        QFETCH(bool, reverted);
        const QString file = writeLesson(QStringLiteral("lesson.json"));
        QVERIFY(m_window->openScene(file));
        QAction *revert = action(*m_window, "file-revert");
        QVERIFY2(!revert->isEnabled(), "nothing to revert before an edit");
        edit(*m_window, Edit::SeedAdded);
        edit(*m_window, Edit::FieldTyped);
        QTRY_VERIFY(revert->isEnabled());
        const std::string edited = json(m_window->scene());
        m_answer = QMessageBox::StandardButton(answer);
        revert->trigger();
        QCOMPARE(m_questions, QStringList({"Discard the changes to 'lesson.json' and reload it as it was last saved?"}));
        QCOMPARE(json(m_window->scene()), reverted ? fileJson(file) : edited);
        QCOMPARE(m_window->isWindowModified(), !reverted);
        QCOMPARE(revert->isEnabled(), !reverted);
        QCOMPARE(m_warnings, QStringList());
    }

    void revertNeedsAFile()
    {
        edit(*m_window, Edit::SeedAdded);
        QTRY_VERIFY(m_window->isWindowModified());
        QVERIFY2(!action(*m_window, "file-revert")->isEnabled(), "a lesson of the gallery has no file to go back to");
    }

    void newScene_data()
    {
        QTest::addColumn<bool>("edited");
        QTest::addColumn<int>("answer");
        QTest::addColumn<int>("questions");
        QTest::addColumn<bool>("replaced");
        QTest::newRow("unchanged: no question") << false << int(QMessageBox::Cancel) << 0 << true;
        QTest::newRow("changes, cancel") << true << int(QMessageBox::Cancel) << 1 << false;
        QTest::newRow("changes, discard") << true << int(QMessageBox::Discard) << 1 << true;
    }

    void newScene()
    {
        QFETCH(bool, edited);
        QFETCH(int, answer);
        QFETCH(int, questions);
        QFETCH(bool, replaced);
        if (edited)
            edit(*m_window, Edit::SeedAdded);
        const std::string before = json(m_window->scene());
        m_answer = QMessageBox::StandardButton(answer);
        action(*m_window, "file-new")->trigger();
        QCOMPARE(m_questions.size(), questions);
        if (!replaced) {
            QCOMPARE(json(m_window->scene()), before);
            return;
        }
        const Scene &scene = m_window->scene();
        QCOMPARE(scene.title, std::string("Untitled"));
        QCOMPARE(scene.description, std::string());
        QCOMPARE(scene.seeds.size(), 0u);
        QCOMPARE(std::get<PresetFieldDef>(scene.field).name, std::string("rotation"));
        QCOMPARE(scene.integrators.size(), 2u);
        QCOMPARE(scene.integrators[0].solver.method, std::string("euler"));
        QCOMPARE(scene.integrators[1].solver.method, std::string("rk4"));
        QCOMPARE(scene.integrators[0].solver.h, 0.1);
        QCOMPARE(scene.integrators[1].solver.h, 0.1);
        QCOMPARE(m_window->windowTitle(), QStringLiteral("Untitled[*] — FieldLab"));
        QVERIFY(!m_window->isModified());
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(!action(*m_window, "file-revert")->isEnabled());
    }

    void markerFollowsEdits_data()
    {
        QTest::addColumn<int>("what");
        QTest::newRow("a seed dropped on the canvas") << int(Edit::SeedAdded);
        QTest::newRow("an integrator added") << int(Edit::IntegratorAdded);
        QTest::newRow("a field typed") << int(Edit::FieldTyped);
        QTest::newRow("View ▸ Direction of time ▸ Both") << int(Edit::DirectionChanged);
    }

    void markerFollowsEdits()
    {
        QFETCH(int, what);
        const QString file = writeLesson(QStringLiteral("lesson.json"));
        QVERIFY(m_window->openScene(file));
        QCOMPARE(m_window->windowTitle(), QStringLiteral("lesson.json[*] — FieldLab"));
        QVERIFY(!m_window->isWindowModified());
        edit(*m_window, Edit(what));
        QVERIFY(m_window->isModified());
        QTRY_VERIFY(m_window->isWindowModified());
        action(*m_window, "file-save")->trigger();
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(fileJson(file), json(m_window->scene()));
    }

    /// A layer turned on is not an edit: no modified mark (Page Down does not ask), but a save
    /// writes the layers as they are shown.
    void layerLeavesTheMarkerOff()
    {
        const QString file = writeLesson(QStringLiteral("lesson.json"));
        QVERIFY(m_window->openScene(file));
        QVERIFY(!m_window->scene().show.equilibria);
        edit(*m_window, Edit::LayerShown);
        QVERIFY(m_window->scene().show.equilibria);
        QVERIFY(!m_window->isModified());
        QTest::qWait(200); // past the modified check's pause
        QVERIFY(!m_window->isWindowModified());
        action(*m_window, "file-save")->trigger();
        QCOMPARE(fileJson(file), json(m_window->scene()));
        QVERIFY(loadSceneFile(file.toStdString()).show.equilibria);
    }

    void markerClearsWhenTheEditIsTakenBack()
    {
        edit(*m_window, Edit::SeedAdded);
        QTRY_VERIFY(m_window->isWindowModified());
        emit m_window->canvas()->seedRemoveRequested(int(m_window->scene().seeds.size()) - 1);
        QTRY_VERIFY(!m_window->isWindowModified());
    }

    void recentScenesMostRecentFirstAtMostEight()
    {
        for (int i = 0; i < 10; ++i)
            QVERIFY(m_window->openScene(writeLesson(QStringLiteral("s%1.json").arg(i))));
        QStringList expected;
        for (int i = 0; i < 8; ++i)
            expected << QStringLiteral("&%1 s%2.json").arg(i + 1).arg(9 - i);
        QCOMPARE(recentTexts(*m_window), expected + QStringList({"", "&Clear Recent"}));
        QVERIFY(clearRecent(*m_window)->isEnabled());
        // Opening one again (here from the menu) moves it to the top; saving counts as using it.
        recentMenu(*m_window)->actions().at(4)->trigger(); // s5
        QCOMPARE(m_window->windowTitle(), QStringLiteral("s5.json[*] — FieldLab"));
        QCOMPARE(recentTexts(*m_window).mid(0, 3), QStringList({"&1 s5.json", "&2 s9.json", "&3 s8.json"}));
        QVERIFY(m_window->saveScene(path(QStringLiteral("saved.json"))));
        QCOMPARE(recentTexts(*m_window).mid(0, 3), QStringList({"&1 saved.json", "&2 s5.json", "&3 s9.json"}));
        QCOMPARE(recentTexts(*m_window).size(), 8 + 2);
        // The next window lists the same files.
        const auto second = makeWindow();
        QCOMPARE(recentTexts(*second), recentTexts(*m_window));
        clearRecent(*second)->trigger();
        QCOMPARE(recentTexts(*second), QStringList({"No recent scenes", "", "&Clear Recent"}));
        QCOMPARE(WindowSettings().recentScenes(), QStringList());
    }

    void aMissingRecentFileIsRemoved()
    {
        const QString kept = writeLesson(QStringLiteral("kept.json"), kFirstLesson);
        const QString gone = writeLesson(QStringLiteral("gone.json"));
        QVERIFY(m_window->openScene(gone));
        QVERIFY(m_window->openScene(kept));
        edit(*m_window, Edit::SeedAdded); // no question: nothing is opened
        const std::string before = json(m_window->scene());
        QVERIFY(QFile::remove(gone));
        QCOMPARE(recentTexts(*m_window).at(1), QStringLiteral("&2 gone.json"));
        recentMenu(*m_window)->actions().at(1)->trigger();
        QCOMPARE(m_window->statusBar()->currentMessage(),
                 QStringLiteral("%1 no longer exists; it was removed from the recent scenes.").arg(gone));
        QCOMPARE(recentTexts(*m_window), QStringList({"&1 kept.json", "", "&Clear Recent"}));
        QCOMPARE(WindowSettings().recentScenes(), QStringList({kept}));
        QCOMPARE(json(m_window->scene()), before);
        QCOMPARE(m_questions, QStringList());
        QCOMPARE(m_warnings, QStringList());
    }

    void recentEntriesNameTheirFiles_data()
    {
        QTest::addColumn<QStringList>("files");
        QTest::addColumn<QStringList>("entries");
        QTest::newRow("an ampersand is shown, not a shortcut") << QStringList({"waves & tides.json"})
                                                               << QStringList({"&1 waves && tides.json"});
        QTest::newRow("the same name in two folders") << QStringList({"a/lesson.json", "b/lesson.json", "c.json"})
                                                      << QStringList({"&1 c.json", "&2 lesson.json (<b>)", "&3 lesson.json (<a>)"});
    }

    void recentEntriesNameTheirFiles()
    {
        QFETCH(QStringList, files);
        QFETCH(QStringList, entries);
        for (const QString &file : files)
            QVERIFY(m_window->openScene(writeLesson(file)));
        for (QString &entry : entries)
            for (const char *folder : {"a", "b"})
                entry.replace(QStringLiteral("<%1>").arg(QLatin1String(folder)), path(QLatin1String(folder)));
        QCOMPARE(recentTexts(*m_window), entries + QStringList({"", "&Clear Recent"}));
    }

    void dropAFile_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<bool>("accepted");
        QTest::addColumn<bool>("opens");
        QTest::newRow("a scene file") << "scene" << true << true;
        QTest::newRow("a file that is no scene") << "bad" << true << false;
        QTest::newRow("two files") << "two" << false << false;
        QTest::newRow("a web link") << "web" << false << false;
    }

    void dropAFile()
    {
        QFETCH(QString, kind);
        QFETCH(bool, accepted);
        QFETCH(bool, opens);
        const QString scene = writeLesson(QStringLiteral("dropped.json"));
        const QString bad = path(QStringLiteral("bad.json"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray::fromStdString(json(resourceScene(kVanDerPol))).replace("\"rk4\"", "\"rk5\""));
        file.close();
        const QMap<QString, QList<QUrl>> urls{
            {"scene", {QUrl::fromLocalFile(scene)}},
            {"bad", {QUrl::fromLocalFile(bad)}},
            {"two", {QUrl::fromLocalFile(scene), QUrl::fromLocalFile(bad)}},
            {"web", {QUrl(QStringLiteral("https://example.org/lesson.json"))}}};
        const std::string before = json(m_window->scene());
        bool wasAccepted = false;
        drag(*m_window, urls[kind], &wasAccepted);
        QCOMPARE(wasAccepted, accepted);
        if (opens) {
            QTRY_COMPARE(json(m_window->scene()), fileJson(scene));
            QCOMPARE(m_window->windowTitle(), QStringLiteral("dropped.json[*] — FieldLab"));
        } else if (kind == QLatin1String("bad")) {
            QTRY_COMPARE(m_warnings.size(), 1);
            QCOMPARE(m_warnings, QStringList({QStringLiteral("Open Scene: Cannot open %1: integrators[0].method: unknown method 'rk5'").arg(bad)}));
        }
        QTest::qWait(0);
        if (!opens)
            QCOMPARE(json(m_window->scene()), before);
        if (kind != QLatin1String("bad"))
            QCOMPARE(m_warnings, QStringList());
    }

    void dropAsksAboutUnsavedChanges()
    {
        const QString scene = writeLesson(QStringLiteral("dropped.json"));
        edit(*m_window, Edit::SeedAdded);
        const std::string edited = json(m_window->scene());
        bool accepted = false;
        m_answer = QMessageBox::Cancel;
        drag(*m_window, {QUrl::fromLocalFile(scene)}, &accepted);
        QTRY_COMPARE(m_questions.size(), 1);
        QCOMPARE(json(m_window->scene()), edited);
        m_answer = QMessageBox::Discard;
        drag(*m_window, {QUrl::fromLocalFile(scene)}, &accepted);
        QTRY_COMPARE(json(m_window->scene()), fileJson(scene));
        QCOMPARE(m_questions.size(), 2);
    }

    void startUp_data()
    {
        QTest::addColumn<QString>("last");     // the last scene of the previous session
        QTest::addColumn<QString>("argument"); // fieldlab FILE
        QTest::addColumn<QString>("title");
        QTest::addColumn<QString>("error");
        QTest::newRow("first start: the first lesson") << "" << "" << "Euler spirals out[*] — FieldLab" << "";
        QTest::newRow("the last scene, a file") << "last.json" << "" << "last.json[*] — FieldLab" << "";
        QTest::newRow("the last scene, a lesson") << kVanDerPol << "" << "Van der Pol, μ = 1: a limit cycle[*] — FieldLab" << "";
        QTest::newRow("the last scene was deleted") << "deleted.json" << "" << "Euler spirals out[*] — FieldLab" << "";
        QTest::newRow("FILE wins over the last scene") << "last.json" << "asked.json" << "asked.json[*] — FieldLab" << "";
        QTest::newRow("a bad FILE: the first lesson and why") << "last.json" << "missing.json" << "Euler spirals out[*] — FieldLab"
                                                            << "Cannot open <missing.json>: cannot open '<missing.json>': no such file";
    }

    void startUp()
    {
        QFETCH(QString, last);
        QFETCH(QString, argument);
        QFETCH(QString, title);
        QFETCH(QString, error);
        writeLesson(QStringLiteral("last.json"));
        writeLesson(QStringLiteral("asked.json"), kFirstLesson);
        if (!last.isEmpty())
            WindowSettings().setLastScene(last.startsWith(QLatin1Char(':')) ? last : path(last));
        const auto window = makeWindow();
        QString reported;
        QCOMPARE(window->startUp(argument.isEmpty() ? QString() : path(argument), &reported), error.isEmpty());
        QCOMPARE(reported, QString(error).replace(QStringLiteral("<missing.json>"), path(QStringLiteral("missing.json"))));
        QCOMPARE(window->windowTitle(), title);
        QVERIFY(!window->isModified());
        if (title.startsWith(QStringLiteral("Euler")))
            QCOMPARE(json(window->scene()), json(resourceScene(kFirstLesson)));
    }

    void settingsRoundTrip()
    {
        const QString lesson = writeLesson(QStringLiteral("lessons/a.json"));
        auto first = makeWindow();
        QVERIFY(first->startUp());
        first->show();
        QVERIFY(QTest::qWaitForWindowExposed(first.get()));
        first->resize(1500, 950); // not the 1400 × 900 of a first start, and above the docks' minimum
        auto *analysis = first->findChild<AnalysisDock *>();
        analysis->show();
        first->addDockWidget(Qt::LeftDockWidgetArea, first->timeSeriesDock());
        m_chosen << lesson;
        action(*first, "file-open")->trigger();
        QCOMPARE(first->windowTitle(), QStringLiteral("a.json[*] — FieldLab"));
        // An export through the dialog, at a typed size.
        QDir().mkpath(path(QStringLiteral("pictures")));
        m_chosen << path(QStringLiteral("pictures/out.png"));
        QSize offered, canvas;
        QTimer::singleShot(0, this, [&offered, &canvas] {
            auto *dialog = qobject_cast<ExportSizeDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog != nullptr);
            offered = dialog->chosenSize();
            canvas = dialog->presets()->itemData(0).toSize();
            dialog->widthBox()->setValue(640);
            dialog->heightBox()->setValue(480);
            dialog->accept();
        });
        action(*first, "file-export-image")->trigger();
        QCOMPARE(m_warnings, QStringList());
        QVERIFY(canvas.isValid());
        QCOMPARE(offered, canvas); // nothing exported before: the canvas size
        QCOMPARE(QImage(path(QStringLiteral("pictures/out.png"))).size(), QSize(640, 480));
        QCOMPARE(first->size(), QSize(1500, 950));
        QVERIFY(first->close());
        first.reset();

        const auto second = makeWindow();
        QVERIFY(second->startUp());
        second->show();
        QVERIFY(QTest::qWaitForWindowExposed(second.get()));
        QCOMPARE(second->size(), QSize(1500, 950));
        QVERIFY2(second->findChild<AnalysisDock *>()->isVisible(), "the analysis dock was open");
        QCOMPARE(second->dockWidgetArea(second->timeSeriesDock()), Qt::LeftDockWidgetArea);
        QCOMPARE(second->windowTitle(), QStringLiteral("a.json[*] — FieldLab"));
        QCOMPARE(json(second->scene()), fileJson(lesson));
        // The dialogs start where the last one was used, and the export offers the last size.
        m_chooserStarts.clear();
        m_chosen << path(QStringLiteral("pictures/again.png"));
        QTimer::singleShot(0, this, [&offered] {
            auto *dialog = qobject_cast<ExportSizeDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog != nullptr);
            offered = dialog->chosenSize();
            dialog->reject();
        });
        action(*second, "file-export-image")->trigger();
        QCOMPARE(offered, QSize(640, 480));
        QVERIFY2(!QFileInfo::exists(path(QStringLiteral("pictures/again.png"))), "the export was cancelled");
        action(*second, "file-open")->trigger(); // cancelled: m_chosen is empty
        QCOMPARE(m_chooserStarts, QStringList({path(QStringLiteral("pictures/a.png")), path(QStringLiteral("pictures"))}));
    }

    void everyDockAndToolBarHasAName()
    {
        for (const QDockWidget *dock : m_window->findChildren<QDockWidget *>())
            QVERIFY2(!dock->objectName().isEmpty(), qPrintable(dock->windowTitle()));
        for (const QToolBar *bar : m_window->findChildren<QToolBar *>())
            QVERIFY2(!bar->objectName().isEmpty(), qPrintable(bar->windowTitle()));
        QCOMPARE(m_window->findChildren<QDockWidget *>().size(), 4);
        QCOMPARE(m_window->findChildren<QToolBar *>().size(), 2);
    }
};

} // namespace fieldlab

int main(int argc, char **argv)
{
    // Never the user's settings: QSettings in a folder of this run, QStandardPaths in test mode.
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    qputenv("FIELDLAB_TEST_SETTINGS", settings.path().toLocal8Bit());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FieldLab"));
    QApplication::setApplicationName(QStringLiteral("FieldLab"));
    fieldlab::TestFiles test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_files.moc"
