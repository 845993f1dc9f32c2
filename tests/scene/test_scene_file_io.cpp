// Scene files on disk: what loadSceneFile says about files it cannot read, and saveSceneFile's
// promise that a failed save leaves the old file as it was and a successful one leaves nothing else.

#include "scene_compare.h"

#include "fieldlab/scene_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fieldlab {

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

bool writeAll(const QString &path, const QByteArray &data)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(data) == data.size();
}

/// The names in a folder, hidden ones included.
QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

/// The SceneError message of calling f, or "<no error>" / "<other exception: …>".
template <typename F> QString errorOf(F &&f)
{
    try {
        f();
        return QStringLiteral("<no error>");
    } catch (const SceneError &e) {
        return QString::fromStdString(e.what());
    } catch (const std::exception &e) {
        return QStringLiteral("<other exception: %1>").arg(QString::fromUtf8(e.what()));
    }
}

Scene sampleScene(const std::string &title)
{
    Scene s = defaultScene();
    s.title = title;
    s.seeds.push_back({-0.5, 0.25});
    return s;
}

const QByteArray kOldContent = "old content that a failed save must not touch\n";

} // namespace

class TestSceneFileIo : public QObject {
    Q_OBJECT

private slots:
    void loadRefuses_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("missing file") << "missing";
        QTest::newRow("a directory") << "directory";
        QTest::newRow("unreadable (mode 000)") << "unreadable";
        QTest::newRow("a FIFO") << "fifo";
        QTest::newRow("larger than the bound given") << "oversized";
        QTest::newRow("larger than the default 8 MiB") << "oversized-default";
        QTest::newRow("a file that is not a scene") << "not-json";
        // An XPPAUT file (.ode) within the caller's bounds as a JSON scene is, with its message.
        QTest::newRow(".ode larger than the bound given") << "oversized-ode";
        QTest::newRow(".ode making a scene past a scene bound") << "dimension-ode";
    }

    void loadRefuses()
    {
        QFETCH(QString, kind);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(kind.endsWith(QLatin1String("-ode")) ? QStringLiteral("scene.ode")
                                                                               : QStringLiteral("scene.json"));
        const std::string p = path.toStdString();
        SceneLimits limits;
        QString expected;
        if (kind == "missing") {
            expected = QStringLiteral("cannot open '%1': no such file").arg(path);
        } else if (kind == "directory") {
            QVERIFY(QDir().mkdir(path));
            expected = QStringLiteral("cannot open '%1': it is a directory").arg(path);
        } else if (kind == "unreadable") {
            if (geteuid() == 0)
                QSKIP("running as root: a mode-000 file is still readable, so there is nothing to refuse");
            QVERIFY(writeAll(path, serializeScene(defaultScene()).c_str()));
            QVERIFY(::chmod(p.c_str(), 0) == 0);
            expected = QStringLiteral("cannot read '%1': permission denied or unreadable").arg(path);
        } else if (kind == "fifo") {
            QVERIFY(::mkfifo(p.c_str(), 0600) == 0); // opening it would block: must be refused before
            expected = QStringLiteral("cannot open '%1': not a regular file").arg(path);
        } else if (kind == "oversized") {
            QVERIFY(writeAll(path, QByteArray(200, ' ') + serializeScene(defaultScene()).c_str()));
            limits.fileBytes = 100;
            expected = QStringLiteral("'%1' is %2 bytes (at most 100)").arg(path).arg(QFileInfo(path).size());
        } else if (kind == "oversized-default") {
            // A valid scene followed by spaces, one byte over 8 MiB: the size alone refuses it.
            const QByteArray scene = serializeScene(defaultScene()).c_str();
            QVERIFY(writeAll(path, scene + QByteArray(qsizetype(8u << 20) + 1 - scene.size(), ' ')));
            expected = QStringLiteral("'%1' is 8388609 bytes (at most 8388608)").arg(path);
        } else if (kind == "oversized-ode") {
            QVERIFY(writeAll(path, QByteArray(200, '#') + "\nx'=y\ny'=-x\n"));
            limits.fileBytes = 100;
            expected = QStringLiteral("'%1' is %2 bytes (at most 100)").arg(path).arg(QFileInfo(path).size());
        } else if (kind == "dimension-ode") {
            QVERIFY(writeAll(path, "x'=y\ny'=z\nz'=-x\n"));
            limits.dimension = 2;
            expected = QStringLiteral("the scene it makes is refused: field.variables: has 3 items (at most 2)");
        } else if (kind == "not-json") {
            QVERIFY(writeAll(path, "title = 'a TOML file'\n"));
            // 't' could start "true"; the 'i' after it (column 2) is where the literal breaks.
            expected = QStringLiteral("not valid JSON, line 1, column 2: syntax error while parsing value - invalid "
                                      "literal; last read: 'ti'");
        }
        try {
            loadSceneFile(p, limits);
            QFAIL(qPrintable(QStringLiteral("loaded; expected: ") + expected));
        } catch (const SceneError &e) {
            QCOMPARE(QString::fromStdString(e.what()), expected);
            // No refusal here is at a place in a scene's JSON: the file's own (missing, unreadable, not
            // a regular file, too large, not JSON) name none, and an .ode file's quotes the refusal of
            // the scene it makes in its message ("field.variables: …").
            QVERIFY2(e.path().empty(), e.path().c_str());
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("not a SceneError: ") + e.what()));
        }
    }

    /// Exactly at the bound is allowed: the bound is "at most".
    void loadAcceptsAFileAtTheBound()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("scene.json"));
        const std::string text = serializeScene(sampleScene("at the bound"));
        QVERIFY(writeAll(path, text.c_str()));
        SceneLimits limits;
        limits.fileBytes = text.size();
        const Scene loaded = loadSceneFile(path.toStdString(), limits);
        const std::string difference = testing::sceneDifference(loaded, sampleScene("at the bound"));
        QVERIFY2(difference.empty(), difference.c_str());
    }

    void saveReplacesTheFileAndLeavesNothingElse()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lesson.json"));
        QVERIFY(writeAll(path, kOldContent));
        const Scene scene = sampleScene("Saved over the old file");
        saveSceneFile(path.toStdString(), scene);
        QCOMPARE(readAll(path), QByteArray::fromStdString(serializeScene(scene)));
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("lesson.json")});
        const std::string difference = testing::sceneDifference(loadSceneFile(path.toStdString()), scene);
        QVERIFY2(difference.empty(), difference.c_str());

        // A second save over the first, and a save to a new name.
        const Scene other = sampleScene("Saved again");
        saveSceneFile(path.toStdString(), other);
        QCOMPARE(readAll(path), QByteArray::fromStdString(serializeScene(other)));
        saveSceneFile(dir.filePath(QStringLiteral("new.json")).toStdString(), scene);
        QCOMPARE(entries(dir.path()), (QStringList{QStringLiteral("lesson.json"), QStringLiteral("new.json")}));
    }

    /// Every failing save throws SceneError with a reason, leaves an existing target byte for byte
    /// as it was, and leaves no temporary file behind.
    void failedSaveLeavesTheTargetUntouched_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("the folder is missing") << "missing-folder";
        QTest::newRow("the parent is a regular file") << "parent-is-file";
        QTest::newRow("the folder is read-only") << "read-only";
        QTest::newRow("the temporary name is taken by a folder") << "temporary-blocked";
        QTest::newRow("the target is a folder (rename fails)") << "target-is-folder";
        QTest::newRow("the write fails half-way (file size limit)") << "write-fails";
    }

    void failedSaveLeavesTheTargetUntouched()
    {
        QFETCH(QString, kind);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QString target = dir.filePath(QStringLiteral("lesson.json"));
        QString watched = target; // the file that must not change
        QString reason;
        if (kind == "missing-folder") {
            target = dir.filePath(QStringLiteral("no-such-folder/lesson.json"));
            QVERIFY(writeAll(watched, kOldContent)); // a file of the same name elsewhere is not touched
            reason = QStringLiteral("the folder is missing or read-only");
        } else if (kind == "parent-is-file") {
            QVERIFY(writeAll(watched, kOldContent));
            target = watched + QStringLiteral("/lesson.json");
            reason = QStringLiteral("the folder is missing or read-only");
        } else if (kind == "read-only") {
            if (geteuid() == 0)
                QSKIP("running as root: a read-only folder is still writable (the parent-is-file row covers this)");
            QVERIFY(writeAll(watched, kOldContent));
            QVERIFY(::chmod(dir.path().toLocal8Bit().constData(), 0555) == 0);
            reason = QStringLiteral("the folder is missing or read-only");
        } else if (kind == "temporary-blocked") {
            QVERIFY(writeAll(watched, kOldContent));
            QVERIFY(QDir().mkdir(target + QStringLiteral(".saving~")));
            reason = QStringLiteral("cannot write");
        } else if (kind == "target-is-folder") {
            QVERIFY(QDir().mkdir(target));
            watched = target + QStringLiteral("/inside.txt");
            QVERIFY(writeAll(watched, kOldContent));
            reason = QStringLiteral("cannot replace");
        } else if (kind == "write-fails") {
            QVERIFY(writeAll(watched, kOldContent));
            reason = QStringLiteral("the disk may be full");
        }
        const QStringList before = entries(dir.path());

        QString message;
        if (kind == "write-fails") {
            // Files may not grow past 64 bytes for the moment: the write of the ~1 KiB scene fails
            // with EFBIG (SIGXFSZ ignored), as on a full disk.
            rlimit old{};
            QVERIFY(::getrlimit(RLIMIT_FSIZE, &old) == 0);
            const auto previous = std::signal(SIGXFSZ, SIG_IGN);
            rlimit small = old;
            small.rlim_cur = 64;
            QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
            message = errorOf([&] { saveSceneFile(target.toStdString(), sampleScene("too big to write")); });
            ::setrlimit(RLIMIT_FSIZE, &old);
            std::signal(SIGXFSZ, previous);
        } else {
            message = errorOf([&] { saveSceneFile(target.toStdString(), sampleScene("must not land")); });
        }
        if (kind == "read-only")
            ::chmod(dir.path().toLocal8Bit().constData(), 0700);

        QVERIFY2(!message.startsWith(QLatin1Char('<')), qPrintable(message));
        QVERIFY2(message.contains(reason), qPrintable(QStringLiteral("'%1' does not say '%2'").arg(message, reason)));
        QVERIFY2(message.contains(target), qPrintable(QStringLiteral("'%1' does not name '%2'").arg(message, target)));
        QCOMPARE(readAll(watched), kOldContent);
        QCOMPARE(entries(dir.path()), before); // no temporary left, nothing created
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSceneFileIo)
#include "test_scene_file_io.moc"
