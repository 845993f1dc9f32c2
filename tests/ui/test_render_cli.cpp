// fieldlab-cli render as a script uses it: a gallery scene to PNG, SVG and PDF (exit 0, each file
// valid, the PNG exactly --size), --time inside the span draws that frame; and every wrong
// invocation exits 2 with a message naming what is wrong, leaving no picture behind; --presentation
// draws the picture of --scale 1.8.

#include <QDir>
#include <QFile>
#include <QImage>
#include "cli_process.h"

#include <QProcess>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

namespace fieldlab {

namespace {

using Outcome = fieldlab::testing::CliOutcome;

Outcome runCli(const QStringList &args)
{
    return fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 120000);
}

QString scene(const char *name) { return QDir(QStringLiteral(FIELDLAB_SCENES_DIR)).filePath(QLatin1String(name)); }

QString describe(const Outcome &o)
{
    return QStringLiteral("exit %1, stdout '%2', stderr '%3'")
        .arg(o.exitCode)
        .arg(QString::fromUtf8(o.out.trimmed()), QString::fromUtf8(o.err.trimmed()));
}

} // namespace

class TestRenderCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void rendersEachFormat_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("extension");
        QTest::addColumn<QString>("size"); // "" for the default
        QTest::addColumn<QSize>("expected");
        QTest::newRow("png, default size") << scene("01-euler-spiral.json") << "png" << "" << QSize(1600, 1000);
        QTest::newRow("png, 640x400") << scene("01-euler-spiral.json") << "png" << "640x400" << QSize(640, 400);
        QTest::newRow("png, 16x16") << scene("13-spiral-sink.json") << "png" << "16x16" << QSize(16, 16);
        QTest::newRow("png, 2400x1500 (scaled)") << scene("07-van-der-pol.json") << "png" << "2400x1500" << QSize(2400, 1500);
        QTest::newRow("png, a diverging lesson") << scene("03-stiff-drift.json") << "png" << "800x500" << QSize(800, 500);
        QTest::newRow("svg") << scene("01-euler-spiral.json") << "svg" << "1000x700" << QSize(1000, 700);
        QTest::newRow("svg, particles") << scene("21-bouncing-ball.json") << "svg" << "" << QSize(1600, 1000);
        QTest::newRow("pdf") << scene("16-discontinuous.json") << "pdf" << "800x600" << QSize(800, 600);
        QTest::newRow("PNG in capitals") << scene("02-decay-stability.json") << "PNG" << "300x200" << QSize(300, 200);
    }

    void rendersEachFormat()
    {
        QFETCH(QString, file);
        QFETCH(QString, extension);
        QFETCH(QString, size);
        QFETCH(QSize, expected);
        const QString output = m_dir.filePath(QStringLiteral("%1.%2").arg(QString::fromLatin1(QTest::currentDataTag()).replace(' ', '_').replace(',', '_'), extension));
        QStringList args{QStringLiteral("render"), file, QStringLiteral("-o"), output};
        if (!size.isEmpty())
            args << QStringLiteral("--size") << size;
        const Outcome o = runCli(args);
        QVERIFY2(o.exitCode == 0, qPrintable(describe(o)));
        QVERIFY2(o.out.startsWith(output.toUtf8() + ": " + QByteArray::number(expected.width()) + "x" +
                                  QByteArray::number(expected.height())),
                 qPrintable(describe(o)));
        QFile f(output);
        QVERIFY2(f.open(QIODevice::ReadOnly), "the picture was written");
        const QByteArray bytes = f.readAll();
        const QString lower = extension.toLower();
        if (lower == QLatin1String("png")) {
            QImage image;
            QVERIFY2(image.loadFromData(bytes, "PNG"), "the PNG loads");
            QCOMPARE(image.size(), expected);
        } else if (lower == QLatin1String("svg")) {
            QSvgRenderer svg(bytes);
            QVERIFY2(svg.isValid(), "QSvgRenderer accepts the SVG");
            QCOMPARE(svg.viewBoxF().size(), QSizeF(expected));
            QVERIFY2(bytes.contains("<path") || bytes.contains("<polyline"), "the SVG has strokes");
        } else {
            QVERIFY2(bytes.startsWith("%PDF"), qPrintable(QString::fromLatin1(bytes.left(8))));
            QVERIFY(bytes.trimmed().endsWith("%%EOF"));
        }
    }

    void timeInsideTheSpanDrawsThatFrame_data()
    {
        QTest::addColumn<QString>("time");
        QTest::newRow("start") << "0";
        QTest::newRow("middle") << "3";
        QTest::newRow("end") << "6.283185307179586";
    }

    void timeInsideTheSpanDrawsThatFrame()
    {
        QFETCH(QString, time);
        const QString whole = m_dir.filePath(QStringLiteral("whole.png")), frame = m_dir.filePath(QStringLiteral("frame-%1.png").arg(time));
        const Outcome a = runCli({QStringLiteral("render"), scene("01-euler-spiral.json"), QStringLiteral("-o"), whole,
                                  QStringLiteral("--size"), QStringLiteral("800x500")});
        QVERIFY2(a.exitCode == 0, qPrintable(describe(a)));
        const Outcome b = runCli({QStringLiteral("render"), scene("01-euler-spiral.json"), QStringLiteral("-o"), frame,
                                  QStringLiteral("--size"), QStringLiteral("800x500"), QStringLiteral("--time"), time});
        QVERIFY2(b.exitCode == 0, qPrintable(describe(b)));
        QImage wholeImage(whole), frameImage(frame);
        QCOMPARE(frameImage.size(), QSize(800, 500));
        // A frame has the heads at T (and at T < t1 shorter curves): not the whole-run picture.
        QVERIFY2(wholeImage.convertToFormat(QImage::Format_ARGB32) != frameImage.convertToFormat(QImage::Format_ARGB32),
                 "the frame at T differs from the whole trajectories");
    }

    /// --presentation draws at the window's presentation scale: the picture of --scale 1.8, and
    /// not the one at scale 1.
    void presentationIsScale1Point8()
    {
        QStringList files;
        for (const QStringList &extra : {QStringList{QStringLiteral("--presentation")},
                                         QStringList{QStringLiteral("--scale"), QStringLiteral("1.8")}, QStringList{}}) {
            files << m_dir.filePath(QStringLiteral("presentation-%1.png").arg(files.size()));
            const Outcome o = runCli(QStringList{QStringLiteral("render"), scene("07-van-der-pol.json"), QStringLiteral("-o"),
                                                 files.back(), QStringLiteral("--size"), QStringLiteral("900x600")} + extra);
            QVERIFY2(o.exitCode == 0, qPrintable(describe(o)));
        }
        const QImage presentation(files[0]), scaled(files[1]), plain(files[2]);
        QCOMPARE(presentation.size(), QSize(900, 600));
        QVERIFY(presentation == scaled);
        QVERIFY(presentation != plain);
    }

    void badInvocationsExit2_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message"); // stderr contains it
        QTest::addColumn<QString>("output");  // must not exist afterwards ("" for none)
        const QString spiral = scene("01-euler-spiral.json");
        const QString out = m_dir.filePath(QStringLiteral("refused.png"));
        QTest::newRow("size without x") << QStringList{"render", spiral, "-o", out, "--size", "640"} << "--size" << out;
        QTest::newRow("size not a number") << QStringList{"render", spiral, "-o", out, "--size", "axb"} << "size" << out;
        QTest::newRow("size too small") << QStringList{"render", spiral, "-o", out, "--size", "15x100"} << "--size" << out;
        QTest::newRow("size too large") << QStringList{"render", spiral, "-o", out, "--size", "100x16385"} << "--size" << out;
        QTest::newRow("size fractional") << QStringList{"render", spiral, "-o", out, "--size", "640.5x400"} << "--size" << out;
        QTest::newRow("size negative") << QStringList{"render", spiral, "-o", out, "--size", "-640x400"} << "size" << out;
        QTest::newRow("time after the span") << QStringList{"render", spiral, "-o", out, "--time", "7"} << "--time" << out;
        QTest::newRow("time before the span") << QStringList{"render", spiral, "-o", out, "--time", "-0.5"} << "--time" << out;
        QTest::newRow("time not a number") << QStringList{"render", spiral, "-o", out, "--time", "soon"} << "--time" << out;
        const QString bmp = m_dir.filePath(QStringLiteral("refused.bmp"));
        QTest::newRow("unknown extension") << QStringList{"render", spiral, "-o", bmp} << "unknown picture format '.bmp'" << bmp;
        const QString bare = m_dir.filePath(QStringLiteral("refused"));
        QTest::newRow("no extension") << QStringList{"render", spiral, "-o", bare} << "unknown picture format" << bare;
        QTest::newRow("missing -o") << QStringList{"render", spiral} << "-o" << "";
        QTest::newRow("missing -o, with a size") << QStringList{"render", spiral, "--size", "640x400"} << "-o" << "";
        const QString missing = m_dir.filePath(QStringLiteral("no-such-scene.json"));
        QTest::newRow("missing scene file") << QStringList{"render", missing, "-o", out} << missing << out;
        QTest::newRow("no scene at all") << QStringList{"render", "-o", out} << "scene" << out;
        QTest::newRow("presentation and scale")
            << QStringList{"render", spiral, "-o", out, "--presentation", "--scale", "2"} << "--presentation" << out;
        // --camera: only on a 3-D view, two or three numbers within the camera's limits.
        const QString lorenz = scene("26-lorenz-3d.json");
        QTest::newRow("camera on a plane scene")
            << QStringList{"render", spiral, "-o", out, "--camera", "30,20"} << "--camera: the scene has no 3-D view" << out;
        QTest::newRow("camera of one number") << QStringList{"render", lorenz, "-o", out, "--camera", "30"}
                                              << "--camera: expected YAW,PITCH or YAW,PITCH,DIST" << out;
        QTest::newRow("camera of four numbers") << QStringList{"render", lorenz, "-o", out, "--camera", "1,2,3,4"}
                                                << "--camera: expected YAW,PITCH" << out;
        QTest::newRow("camera pitch past 90") << QStringList{"render", lorenz, "-o", out, "--camera", "0,95"}
                                              << "--camera: pitch 95 is outside [-90, 90] degrees" << out;
        QTest::newRow("camera distance inside the box") << QStringList{"render", lorenz, "-o", out, "--camera", "0,10,0.5"}
                                                        << "--camera: distance 0.5 is outside (1, 100]" << out;
        QTest::newRow("camera not a number") << QStringList{"render", lorenz, "-o", out, "--camera", "left,10"}
                                             << "--camera: item 1, 'left', is not a finite number" << out;
    }

    /// --camera turns the 3-D view: the same scene from two cameras gives two pictures, and the
    /// scene's own camera given on the command line gives the scene's picture.
    void cameraTurnsThe3dView()
    {
        const QString lorenz = scene("26-lorenz-3d.json");
        QImage pictures[3];
        const QStringList cameras[3] = {{}, {"--camera", "45,15,2.6"}, {"--camera", "-60,40"}};
        for (int k = 0; k < 3; ++k) {
            const QString out = m_dir.filePath(QStringLiteral("camera%1.png").arg(k));
            const Outcome o = runCli(QStringList{"render", lorenz, "-o", out, "--size", "480x300"} + cameras[k]);
            QVERIFY2(o.exitCode == 0, qPrintable(describe(o)));
            QVERIFY(pictures[k].load(out));
        }
        QVERIFY(pictures[0] == pictures[1]);
        QVERIFY(pictures[0] != pictures[2]);
    }

    void badInvocationsExit2()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QFETCH(QString, output);
        if (!output.isEmpty())
            QFile::remove(output);
        const Outcome o = runCli(args);
        QVERIFY2(o.exitCode == 2, qPrintable(describe(o)));
        // The message line (Qt may add its own warnings about the environment on other lines).
        QString line;
        for (const QByteArray &l : o.err.split('\n'))
            if (l.startsWith("fieldlab-cli render: "))
                line = QString::fromUtf8(l);
        QVERIFY2(!line.isEmpty(), qPrintable(describe(o)));
        QVERIFY2(line.contains(message), qPrintable(QStringLiteral("stderr should name '%1': %2").arg(message, describe(o))));
        QVERIFY2(o.out.isEmpty(), qPrintable(describe(o)));
        if (!output.isEmpty())
            QVERIFY2(!QFile::exists(output), qPrintable(QStringLiteral("%1 was written").arg(output)));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestRenderCli)
#include "test_render_cli.moc"
