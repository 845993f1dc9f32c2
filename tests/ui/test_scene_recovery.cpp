// Nothing lost: unsaved changes are asked about before the window closes or opens another scene
// (Save writes them, Discard drops them, Cancel keeps everything as it was); a failed save says
// why and keeps the changes counted as unsaved; while the scene differs from the saved one it is
// autosaved to a recovery file, which a process killed with SIGKILL leaves behind and the next
// window offers to restore, exactly as it was.

#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/scene_panel.h"
#include "widgets/scene_recovery.h"

#include "fieldlab/scene_file.h"

#include <QApplication>
#include <QEventLoop>
#include <QListWidget>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cstdio>
#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

constexpr double kSeedX = 0.3, kSeedY = -0.2;

/// The scene as saved JSON: two scenes are the same when these are.
std::string json(const Scene &scene) { return serializeScene(scene); }

bool hasSeedAt(const Scene &scene, double x, double y)
{
    for (const auto &seed : scene.seeds)
        if (seed.size() >= 2 && std::abs(seed[0] - x) < 1e-12 && std::abs(seed[1] - y) < 1e-12)
            return true;
    return false;
}

/// The child process of killedWindowIsRecovered: a window that adds a seed, waits for its
/// autosave, says so on stdout and then runs until it is killed.
int runRecoveryChild(int argc, char **argv)
{
    QApplication app(argc, argv);
    MainWindow window;
    window.setRecoveryFile(QString::fromLocal8Bit(argv[2]));
    window.setAutosaveInterval(50);
    window.show();
    emit window.canvas()->seedAddRequested(QPointF(kSeedX, kSeedY));
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &app, [&] {
        if (QFileInfo::exists(window.recovery()->path())) {
            std::fputs("autosaved\n", stdout);
            std::fflush(stdout);
            poll.stop();
        }
    });
    poll.start(20);
    return app.exec();
}

} // namespace

class TestSceneRecovery : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    int m_asked = 0;
    QMessageBox::StandardButtons m_buttons;
    QString m_question;

    /// Every question is answered with answer, and counted.
    void answerWith(QMessageBox::StandardButton answer)
    {
        m_window->setAsker([this, answer](const QString &question, QMessageBox::StandardButtons buttons) {
            ++m_asked;
            m_question = question;
            m_buttons = buttons;
            return answer;
        });
    }

    QString path(const char *name) const { return m_dir.filePath(QLatin1String(name)); }

private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(showWindow(m_window, {QSize(), path("recovery.json")}));
        m_asked = 0;
    }

    void cleanup() { m_window.reset(); }

    void closingUnchangedAsksNothing()
    {
        answerWith(QMessageBox::Cancel);
        QVERIFY(!m_window->isModified());
        QVERIFY(m_window->close());
        QCOMPARE(m_asked, 0);
    }

    void closingWithChanges_data()
    {
        QTest::addColumn<int>("answer");
        QTest::addColumn<bool>("closes");
        QTest::addColumn<bool>("saved");
        QTest::newRow("cancel keeps the window and the changes") << int(QMessageBox::Cancel) << false << false;
        QTest::newRow("discard closes without saving") << int(QMessageBox::Discard) << true << false;
        QTest::newRow("save writes the file, then closes") << int(QMessageBox::Save) << true << true;
    }

    void closingWithChanges()
    {
        QFETCH(int, answer);
        QFETCH(bool, closes);
        QFETCH(bool, saved);
        const QString file = path("lesson.json");
        QString error;
        QVERIFY2(m_window->saveScene(file, &error), qPrintable(error));
        const std::string before = json(loadSceneFile(file.toStdString()));
        emit m_window->canvas()->seedAddRequested(QPointF(kSeedX, kSeedY));
        QVERIFY(m_window->isModified());
        const std::string edited = json(m_window->scene());
        answerWith(QMessageBox::StandardButton(answer));

        QCOMPARE(m_window->close(), closes);
        QCOMPARE(m_asked, 1);
        QCOMPARE(m_buttons, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
        QVERIFY2(m_question.contains(QString::fromStdString(m_window->scene().title)), qPrintable(m_question));
        QCOMPARE(json(m_window->scene()), edited); // the window's scene is never touched by the question
        QCOMPARE(json(loadSceneFile(file.toStdString())), saved ? edited : before);
        QCOMPARE(m_window->isModified(), !saved);
        // A clean close leaves no recovery file behind.
        if (closes)
            QVERIFY2(!QFileInfo::exists(path("recovery.json")), "the recovery file outlived a clean close");
    }

    void openingAnotherSceneAsksFirst()
    {
        emit m_window->canvas()->seedAddRequested(QPointF(kSeedX, kSeedY));
        const std::string edited = json(m_window->scene());
        answerWith(QMessageBox::Cancel);
        QListWidget *gallery = m_window->scenePanel()->gallery();
        QVERIFY(gallery->count() > 1);
        emit gallery->itemClicked(gallery->item(1));
        QCOMPARE(m_asked, 1);
        QCOMPARE(json(m_window->scene()), edited);
        answerWith(QMessageBox::Discard);
        emit gallery->itemClicked(gallery->item(1));
        QVERIFY(json(m_window->scene()) != edited);
        QVERIFY(!m_window->isModified());
    }

    void aFailedSaveSaysWhyAndKeepsTheChanges()
    {
        emit m_window->canvas()->seedAddRequested(QPointF(kSeedX, kSeedY));
        const QString file = path("no-such-folder/lesson.json");
        QString error;
        QVERIFY(!m_window->saveScene(file, &error));
        QVERIFY2(error.contains(QStringLiteral("no-such-folder")), qPrintable(error));
        QVERIFY(m_window->isModified());
        QVERIFY(!QFileInfo::exists(file));
    }

    void autosavesWhileModified()
    {
        m_window->setAutosaveInterval(30);
        QTest::qWait(100);
        QVERIFY2(!QFileInfo::exists(path("recovery.json")), "nothing to recover: nothing changed");
        emit m_window->canvas()->seedAddRequested(QPointF(kSeedX, kSeedY));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(path("recovery.json")), 5000);
        const std::optional<Scene> recovered = SceneRecovery::recover(path("recovery.json"));
        QVERIFY(recovered.has_value());
        QCOMPARE(json(*recovered), json(m_window->scene()));
        // Back to the saved scene: the recovery file goes.
        emit m_window->canvas()->seedRemoveRequested(int(m_window->scene().seeds.size()) - 1);
        QVERIFY(!m_window->isModified());
        QTRY_VERIFY_WITH_TIMEOUT(!QFileInfo::exists(path("recovery.json")), 5000);
    }

    void killedWindowIsRecovered_data()
    {
        QTest::addColumn<bool>("restore");
        QTest::newRow("restore") << true;
        QTest::newRow("decline") << false;
    }

    void killedWindowIsRecovered()
    {
        QFETCH(bool, restore);
        const QString recovery = path("killed.json");
        QProcess child;
        child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--recovery-child"), recovery});
        QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));
        QByteArray said;
        QTRY_VERIFY_WITH_TIMEOUT((said += child.readAllStandardOutput()).contains("autosaved"), 60000);
        child.kill(); // SIGKILL: no close event, no clean-up
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QVERIFY2(QFileInfo::exists(recovery), "the killed window left its recovery file");

        const std::string before = json(m_window->scene());
        m_window->setRecoveryFile(recovery);
        QVERIFY2(QFileInfo::exists(recovery), "a new window keeps an earlier session's recovery file until asked");
        answerWith(restore ? QMessageBox::Yes : QMessageBox::No);
        QCOMPARE(m_window->offerRecovery(), restore);
        QCOMPARE(m_asked, 1);
        QCOMPARE(m_buttons, QMessageBox::Yes | QMessageBox::No);
        if (restore) {
            QVERIFY2(hasSeedAt(m_window->scene(), kSeedX, kSeedY), "the restored scene has the seed added before the kill");
            QVERIFY2(m_window->isModified(), "restored work is unsaved work");
        } else {
            QCOMPARE(json(m_window->scene()), before);
            QVERIFY2(!QFileInfo::exists(recovery), "a declined recovery is removed");
        }
    }

    void aTruncatedRecoveryFileIsNotOpened()
    {
        const QString recovery = path("truncated.json");
        QFile file(recovery);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray::fromStdString(json(m_window->scene())).left(40));
        file.close();
        m_window->setRecoveryFile(recovery);
        answerWith(QMessageBox::Yes);
        const std::string before = json(m_window->scene());
        QVERIFY(!m_window->offerRecovery());
        QCOMPARE(m_asked, 0);
        QCOMPARE(json(m_window->scene()), before);
        QVERIFY2(QFileInfo::exists(recovery), "a file that cannot be read is left for the user to look at");
    }
};

} // namespace fieldlab

int main(int argc, char **argv)
{
    if (argc == 3 && qstrcmp(argv[1], "--recovery-child") == 0)
        return fieldlab::runRecoveryChild(argc, argv);
    QApplication app(argc, argv);
    fieldlab::TestSceneRecovery test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_scene_recovery.moc"
