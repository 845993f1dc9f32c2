// fieldlab-cli import and export-ode: exit statuses, messages that name the line, notes on
// standard error, outputs that are never the input and are written whole.

#include "cli_process.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/xpp_file.h"

#include <QTemporaryDir>
#include <QtTest>

using fieldlab::testing::runCliProcess;

class TestCliXpp : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        QFile file(m_dir.filePath(name));
        if (!file.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(name));
        file.write(bytes);
        return file.fileName();
    }

    static QByteArray read(const QString &path)
    {
        QFile file(path);
        return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
    }

    static fieldlab::testing::CliOutcome cli(const QStringList &args)
    {
        return runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 60000);
    }

private slots:
    void importWritesTheSceneAndSaysTheNotes()
    {
        const QString ode = write("vdp.ode", "x'=y\ny'=mu*(1-x^2)*y-x\npar mu=1\ninit x=2\n@ total=20, dt=0.01, nplot=1\n");
        const QString scene = m_dir.filePath("vdp.json");
        const auto o = cli({"import", ode, "-o", scene});
        QCOMPARE(o.exitCode, 0);
        QCOMPARE(o.out, QByteArray());
        QCOMPARE(QString::fromUtf8(o.err), ode + ": line 5: @ nplot: settings of XPPAUT's window, AUTO or output, "
                                                 "not a part of a scene: not used\n");
        const fieldlab::Scene loaded = fieldlab::loadSceneFile(scene.toStdString());
        QCOMPARE(QString::fromStdString(loaded.title), QString("vdp"));
        // Without -o the scene is printed, the same bytes.
        const auto printed = cli({"import", ode});
        QCOMPARE(printed.exitCode, 0);
        QCOMPARE(printed.out, read(scene));
        // And back: export-ode, then import, gives the scene again.
        const QString again = m_dir.filePath("again.ode");
        QCOMPARE(cli({"export-ode", scene, "-o", again}).exitCode, 0);
        const auto back = cli({"import", again});
        QCOMPARE(back.exitCode, 0);
        QCOMPARE(back.out, read(scene));
    }

    /// Every command that opens a scene opens a .ode (the loader imports it), saying the notes.
    void commandsOpenAnOde()
    {
        const QString ode = write("lv.ode", "x'=x-x*y\ny'=-y+x*y\ninit x=2, y=1\n@ total=2, dt=0.1, nplot=1\n");
        const QString scene = m_dir.filePath("lv.json");
        QCOMPARE(cli({"import", ode, "-o", scene}).exitCode, 0);
        const QString note = ode + ": line 4: @ nplot: settings of XPPAUT's window, AUTO or output, not a part of a "
                                   "scene: not used\n";
        const auto fromOde = cli({"solve", "--scene", ode});
        QCOMPARE(fromOde.exitCode, 0);
        QCOMPARE(QString::fromUtf8(fromOde.err), note);
        const auto fromJson = cli({"solve", "--scene", scene});
        QCOMPARE(fromJson.exitCode, 0);
        QVERIFY(fromOde.out.count('\n') > 20);
        QCOMPARE(fromOde.out, fromJson.out);
        const auto checked = cli({"check", ode});
        QCOMPARE(checked.exitCode, 0);
        QVERIFY2(checked.out.startsWith((ode + ": ok: \"lv\", 1 seeds, 1 integrators").toUtf8()), checked.out.constData());
    }

    void refusals_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("says");
        const QString ode = write("w.ode", "x'=y\ny'=-x\nwiener w\n");
        const QString good = write("good.ode", "x'=-x\n");
        const QString drawn = write("drawn.json", R"({"fieldlab": 1, "field": {"kind": "drawn", "strokes": [[[0, 0], [1, 0]]]}})");
        QTest::newRow("a refused line") << QStringList{"import", ode} << 2 << ode + ": line 3: wiener is a Wiener process";
        QTest::newRow("the output is the input") << QStringList{"import", good, "-o", good} << 2 << "the output is the input";
        QTest::newRow("a folder as output") << QStringList{"import", good, "-o", m_dir.path()} << 2 << "it is a folder";
        QTest::newRow("no file") << QStringList{"import", m_dir.filePath("none.ode")} << 2 << "no such file";
        QTest::newRow("two files") << QStringList{"import", good, ode} << 2 << "expected one .ode file";
        QTest::newRow("check a refused .ode") << QStringList{"check", ode} << 2 << ode + ": line 3: wiener";
        QTest::newRow("render a refused .ode") << QStringList{"render", ode, "-o", m_dir.filePath("w.png")} << 2
                                               << "line 3: wiener";
        QTest::newRow("a drawn field") << QStringList{"export-ode", drawn} << 2 << "field: a drawn field";
        QTest::newRow("export over the scene") << QStringList{"export-ode", drawn, "-o", drawn} << 2
                                               << "the output is the input";
    }

    void refusals()
    {
        QFETCH(QStringList, args);
        QFETCH(int, status);
        QFETCH(QString, says);
        const QByteArray before = read(args.at(1));
        const auto o = cli(args);
        QCOMPARE(o.exitCode, status);
        QVERIFY2(QString::fromUtf8(o.err).contains(says), o.err.constData());
        QCOMPARE(o.out, QByteArray());
        QCOMPARE(read(args.at(1)), before); // the input is never written
    }
};

QTEST_GUILESS_MAIN(TestCliXpp)
#include "test_cli_xpp.moc"
