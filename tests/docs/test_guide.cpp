// docs/guide.md is held to the program: a fenced block whose info string is "json scene" must pass
// `fieldlab-cli check`; one whose info string is "text fieldlab-cli ARGS" must be exactly what
// `fieldlab-cli ARGS` prints; each gallery scene has its picture, in the gallery's order; every
// picture the guide or the README shows exists.

#include "cli_process.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

const QString kSource = QStringLiteral(FIELDLAB_SOURCE_DIR);

QString readText(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(file.readAll());
}

struct Block {
    QString info; ///< the fence's info string: "json scene", "text fieldlab-cli render --help"
    QString text; ///< the lines between the fences, each with its newline
    int line = 0; ///< 1-based line of the opening fence
};

QList<Block> fencedBlocks(const QString &markdown)
{
    QList<Block> blocks;
    const QStringList lines = markdown.split(QLatin1Char('\n'));
    for (int i = 0; i < lines.size(); ++i) {
        if (!lines[i].startsWith(QLatin1String("```")))
            continue;
        Block block{lines[i].mid(3).trimmed(), QString(), i + 1};
        for (++i; i < lines.size() && lines[i] != QLatin1String("```"); ++i)
            block.text += lines[i] + QLatin1Char('\n');
        blocks << block;
    }
    return blocks;
}

QList<Block> blocksWithInfo(const QString &prefix)
{
    QList<Block> found;
    for (const Block &b : fencedBlocks(readText(kSource + QStringLiteral("/docs/guide.md"))))
        if (b.info.startsWith(prefix))
            found << b;
    return found;
}

/// The pictures a Markdown file shows: the targets of its ![alt](target) links.
QStringList imageTargets(const QString &markdown)
{
    static const QRegularExpression image(QStringLiteral(R"(!\[[^\]]*\]\(([^)\s]+)\))"));
    QStringList targets;
    for (auto it = image.globalMatch(markdown); it.hasNext();)
        targets << it.next().captured(1);
    return targets;
}

} // namespace

class TestGuide : public QObject {
    Q_OBJECT

private slots:
    void exampleScenesLoad_data()
    {
        QTest::addColumn<QString>("scene");
        const QList<Block> blocks = blocksWithInfo(QStringLiteral("json scene"));
        QCOMPARE(blocks.size(), 1); // the complete example of "Scene files"
        for (const Block &b : blocks)
            QTest::newRow(qPrintable(QStringLiteral("guide.md:%1").arg(b.line))) << b.text;
    }

    void exampleScenesLoad()
    {
        QFETCH(QString, scene);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("example.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(scene.toUtf8());
        file.close();
        const auto o = fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH),
                                                        {QStringLiteral("check"), path}, 60000);
        QCOMPARE(QString::fromUtf8(o.err), QString());
        QCOMPARE(o.exitCode, 0);
        QCOMPARE(QString::fromUtf8(o.out),
                 path + QStringLiteral(": ok: \"A typed oscillator\", 2 seeds, 5 integrators\n"));
    }

    void helpTextsAreCurrent_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        const QList<Block> blocks = blocksWithInfo(QStringLiteral("text fieldlab-cli "));
        // --help, and solve, render, bench, analyze, check, methods, presets, demo, import and
        // export-ode --help.
        QCOMPARE(blocks.size(), 11);
        for (const Block &b : blocks) {
            const QStringList args = b.info.mid(QStringLiteral("text fieldlab-cli ").size()).split(QLatin1Char(' '));
            QTest::newRow(qPrintable(b.info.mid(5))) << args << b.text;
        }
    }

    void helpTextsAreCurrent()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const auto o = fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 60000);
        QCOMPARE(o.exitCode, 0);
        QCOMPARE(QString::fromUtf8(o.out), expected);
    }

    void everyLessonHasItsPictureInOrder()
    {
        const QString guide = readText(kSource + QStringLiteral("/docs/guide.md"));
        const QStringList scenes =
            QDir(kSource + QStringLiteral("/resources/scenes")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY(scenes.size() >= 23);
        qsizetype previous = -1;
        for (const QString &scene : scenes) {
            const QString picture = QStringLiteral("screenshots/%1.png").arg(QFileInfo(scene).completeBaseName());
            const qsizetype at = guide.indexOf(QStringLiteral("](") + picture + QLatin1Char(')'));
            QVERIFY2(at >= 0, qPrintable(QStringLiteral("the guide shows no %1").arg(picture)));
            QVERIFY2(at > previous, qPrintable(QStringLiteral("%1 comes before the lesson before it").arg(picture)));
            previous = at;
        }
    }

    void picturesExist_data()
    {
        QTest::addColumn<QString>("file");
        for (const auto &[markdown, base] : {std::pair{QStringLiteral("/docs/guide.md"), QStringLiteral("/docs/")},
                                             std::pair{QStringLiteral("/README.md"), QStringLiteral("/")}}) {
            const QStringList targets = imageTargets(readText(kSource + markdown));
            QVERIFY(!targets.isEmpty());
            for (const QString &target : targets)
                QTest::newRow(qPrintable(markdown.mid(1) + QStringLiteral(": ") + target)) << kSource + base + target;
        }
    }

    void picturesExist()
    {
        QFETCH(QString, file);
        QVERIFY2(QFileInfo(file).isFile(), qPrintable(file));
        QVERIFY(QFileInfo(file).size() > 1000);
    }
};

QTEST_GUILESS_MAIN(TestGuide)
#include "test_guide.moc"
