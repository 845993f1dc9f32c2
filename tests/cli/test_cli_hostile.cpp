// Hostile input, round two (issue 14): what fieldlab-cli prints can never drive the terminal, an
// SVG is XML whatever the scene's title, the user's files are never overwritten by an output, a
// write that fails is an error that leaves the previous file, and solve streams its samples.

#include "cli_process.h"
#include "terminal_text.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest/QtTest>

#include <sstream>
#include <unistd.h>

using fieldlab::cli::printable;
using fieldlab::testing::CliOutcome;
using fieldlab::testing::runCliProcess;

namespace {

QString cli() { return QStringLiteral(FIELDLAB_CLI_PATH); }

/// A rotation scene with the given title (JSON-escaped by the caller where needed), its seeds and
/// integrators.
QByteArray sceneTitled(const QByteArray &titleJson, const QByteArray &seeds = "[[1, 0]]",
                       const QByteArray &integrators = R"([{"method": "rk4", "h": 0.1}])", const QByteArray &extra = {})
{
    return R"({"fieldlab": 1, "title": )" + titleJson + R"(, "field": {"kind": "preset", "name": "rotation"}, "seeds": )" +
           seeds + R"(, "time": {"t1": 1, "frame": 0.1}, "integrators": )" + integrators + extra + "}";
}

/// Runs a shell command line (for redirections a QProcess cannot make: `>&-`, ulimit).
CliOutcome runShell(const QString &line, int timeoutMs = 120000)
{
    return runCliProcess(QStringLiteral("/bin/bash"), {QStringLiteral("-c"), line}, timeoutMs);
}

QString quoted(const QString &path) { return "'" + path + "'"; }

bool hasControlBytes(const QByteArray &bytes)
{
    for (char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 && u != '\n' && u != '\t') || u == 0x7f)
            return true;
    }
    return bytes.contains("\xc2\x9b");
}

bool builtWithAddressSanitizer()
{
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#endif
#endif
    return false;
}

} // namespace

class TestCliHostile : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void printableShowsControlsAsEscapes_data();
    void printableShowsControlsAsEscapes();
    void printableKeepsASequenceCutInTwo();
    void printedTitlesCannotDriveTheTerminal_data();
    void printedTitlesCannotDriveTheTerminal();
    void svgExportIsXmlForAnyTitle_data();
    void svgExportIsXmlForAnyTitle();
    void theInputIsNeverOverwritten_data();
    void theInputIsNeverOverwritten();
    void outputsThatAreNotFilesAreRefused_data();
    void outputsThatAreNotFilesAreRefused();
    void aFailedPictureWriteKeepsThePreviousFile();
    void aSymlinkedOutputReplacesItsTarget();
    void stdoutWriteErrorsAreErrors_data();
    void stdoutWriteErrorsAreErrors();
    void solveStreamsItsSamples();
    void outOfMemoryIsAnAnswer();
    void sceneSolveJsonIsOneDocument();

private:
    QTemporaryDir m_dir;
    QString file(const QString &name) const { return m_dir.filePath(name); }
    int baseLimitKb();
    CliOutcome solvesUnder(int limitKb, const QString &scene, const QString &command = QStringLiteral("solve"));
    int m_baseLimitKb = 0;
    QString write(const QString &name, const QByteArray &bytes) const
    {
        QFile f(file(name));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return {};
        f.write(bytes);
        return file(name);
    }
    static QByteArray bytesOf(const QString &path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
};

void TestCliHostile::printableShowsControlsAsEscapes_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QByteArray>("shown");
    QTest::newRow("plain text") << QByteArray("Euler spirals out") << QByteArray("Euler spirals out");
    QTest::newRow("newline and tab pass") << QByteArray("a\n\tb") << QByteArray("a\n\tb");
    QTest::newRow("ESC of a colour sequence") << QByteArray("\x1b[31mred") << QByteArray("\\x1b[31mred");
    QTest::newRow("BEL") << QByteArray("ding\a") << QByteArray("ding\\x07");
    QTest::newRow("NUL") << QByteArray("a\0b", 3) << QByteArray("a\\x00b");
    QTest::newRow("carriage return") << QByteArray("ok\rFAKE") << QByteArray("ok\\x0dFAKE");
    QTest::newRow("DEL") << QByteArray("x\x7f") << QByteArray("x\\x7f");
    QTest::newRow("C1 CSI, U+009B") << QByteArray("\xc2\x9b" "2J") << QByteArray("\\u009b2J");
    QTest::newRow("accented letters pass") << QByteArray("chaîne, é") << QByteArray("chaîne, é");
    QTest::newRow("a 4-byte character passes") << QByteArray("\xf0\x9f\x99\x82") << QByteArray("\xf0\x9f\x99\x82");
    QTest::newRow("a byte that is not UTF-8") << QByteArray("a\xff" "b") << QByteArray("a\\xffb");
    QTest::newRow("a sequence cut short at the end") << QByteArray("a\xc3") << QByteArray("a\\xc3");
    QTest::newRow("a sequence cut short by ESC") << QByteArray("\xe2\x82\x1b") << QByteArray("\\xe2\\x82\\x1b");
    QTest::newRow("an overlong '/'") << QByteArray("\xc0\xaf") << QByteArray("\\xc0\\xaf");
    QTest::newRow("an overlong 3-byte NUL") << QByteArray("\xe0\x80\x80") << QByteArray("\\xe0\\x80\\x80");
    QTest::newRow("a surrogate") << QByteArray("\xed\xa0\x80") << QByteArray("\\xed\\xa0\\x80");
}

void TestCliHostile::printableShowsControlsAsEscapes()
{
    QFETCH(QByteArray, text);
    QFETCH(QByteArray, shown);
    QCOMPARE(QByteArray::fromStdString(printable(std::string(text.constData(), std::size_t(text.size())))), shown);
}

void TestCliHostile::printableKeepsASequenceCutInTwo()
{
    // One character written in two pieces, as a stream buffer may hand it over.
    std::stringbuf sink;
    {
        fieldlab::cli::PrintableStreambuf filter(&sink);
        filter.sputn("\xc3", 1);
        filter.sputn("\xa9!", 2);
        filter.sputn("\xc2", 1);
        filter.sputn("\x9b", 1);
    }
    QCOMPARE(QByteArray::fromStdString(sink.str()), QByteArray("\xc3\xa9!\\u009b"));
}

void TestCliHostile::printedTitlesCannotDriveTheTerminal_data()
{
    QTest::addColumn<QString>("command");
    QTest::addColumn<QByteArray>("scene");
    QTest::addColumn<QByteArray>("expected"); // in stdout or stderr, as printed
    const QByteArray hostile = R"("\u001b]0;owned\u0007\u001b[2J\u0000end\u009b")";
    const QByteArray shown = "\\x1b]0;owned\\x07\\x1b[2J\\x00end\\u009b";
    QTest::newRow("check prints the title") << "check" << sceneTitled(hostile) << shown;
    QTest::newRow("analyze prints the title") << "analyze" << sceneTitled(hostile) << shown;
    QTest::newRow("render: the refusal of a scene with that title")
        << "render" << sceneTitled(hostile, "[[1, 0]]", R"([{"method": "rk4", "h": 0.1}])", R"(, "bogus": 1)") << QByteArray("bogus");
    QTest::newRow("an error quotes a method name")
        << "check" << sceneTitled(R"("t")", "[[1, 0]]", R"([{"method": "rk\u001b[31m4"}])") << QByteArray("rk\\x1b[31m4");
    QTest::newRow("solve's JSON escapes the title itself")
        << "solve-json" << sceneTitled(hostile) << QByteArray("\\u001b]0;owned\\u0007");
}

void TestCliHostile::printedTitlesCannotDriveTheTerminal()
{
    QFETCH(QString, command);
    QFETCH(QByteArray, scene);
    QFETCH(QByteArray, expected);
    const QString path = write(QStringLiteral("hostile-title.json"), scene);
    QStringList args;
    if (command == "check")
        args = {"check", path};
    else if (command == "analyze")
        args = {"analyze", "--scene", path};
    else if (command == "render")
        args = {"render", path, "-o", file("hostile.png")};
    else
        args = {"solve", "--scene", path, "--format", "json"};
    const CliOutcome o = runCliProcess(cli(), args, 60000);
    QVERIFY2(o.exitCode == 0 || o.exitCode == 2, o.err.constData());
    QVERIFY2(!hasControlBytes(o.out), o.out.left(400).toHex().constData());
    QVERIFY2(!hasControlBytes(o.err), o.err.left(400).toHex().constData());
    QVERIFY2((o.out + o.err).contains(expected), (o.out + o.err).left(600).constData());
}

void TestCliHostile::svgExportIsXmlForAnyTitle_data()
{
    QTest::addColumn<QByteArray>("titleJson");
    QTest::addColumn<QString>("shownTitle"); // the <title> element's text, once parsed
    QTest::newRow("markup injection") << QByteArray(R"("</title><script>alert(1)</script><title>")")
                                      << QStringLiteral("</title><script>alert(1)</script><title>");
    QTest::newRow("an ordinary title with & and <") << QByteArray(R"("Tom & Jerry <3")") << QStringLiteral("Tom & Jerry <3");
    QTest::newRow("quotes and a CDATA end") << QByteArray(R"("\"it's\" ]]> &amp;")") << QStringLiteral("\"it's\" ]]> &amp;");
    QTest::newRow("NUL and ESC") << QByteArray(R"("a\u0000b\u001bc")") << QStringLiteral("a\\x00b\\x1bc");
    QTest::newRow("C1 control and DEL") << QByteArray(R"("\u0085x\u007f")") << QStringLiteral("\\u0085x\\x7f");
    QTest::newRow("a comment opener") << QByteArray(R"("<!-- x -->")") << QStringLiteral("<!-- x -->");
}

void TestCliHostile::svgExportIsXmlForAnyTitle()
{
    QFETCH(QByteArray, titleJson);
    QFETCH(QString, shownTitle);
    const QString scene = write(QStringLiteral("svg-title.json"), sceneTitled(titleJson));
    const QString svg = file(QStringLiteral("title.svg"));
    QFile::remove(svg);
    const CliOutcome o = runCliProcess(cli(), {"render", scene, "-o", svg, "--size", "320x200"}, 60000);
    QCOMPARE(o.exitCode, 0);
    const QByteArray bytes = bytesOf(svg);
    QVERIFY(!bytes.isEmpty());
    QXmlStreamReader xml(bytes);
    QStringList titles;
    int elements = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            ++elements;
            QVERIFY2(xml.name() != QLatin1String("script"), "no script element");
            if (xml.name() == QLatin1String("title"))
                titles << xml.readElementText();
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString() + QStringLiteral(" at line %1").arg(xml.lineNumber())));
    QVERIFY(elements > 10);
    QCOMPARE(titles, QStringList{shownTitle});
    // The title drawn in the picture is text of a <text> element, never markup.
    QVERIFY(!bytes.contains("<script"));
}

void TestCliHostile::theInputIsNeverOverwritten_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("the same name (.json)") << "same";
    QTest::newRow("another spelling of the path, a scene named .png") << "spelling";
    QTest::newRow("a symlink to the scene") << "symlink";
    QTest::newRow("a hard link to the scene") << "hardlink";
    QTest::newRow("a scene named .png, rendered onto itself") << "png-scene";
    QTest::newRow("a scene named .svg, bench --plot onto itself") << "bench-plot";
}

void TestCliHostile::theInputIsNeverOverwritten()
{
    QFETCH(QString, kind);
    QDir().mkpath(file("own"));
    // The scene has a picture's name where the output is compared by name alone.
    const QString name = kind == "bench-plot" ? "own/lesson.svg" : kind == "same" || kind == "symlink" || kind == "hardlink"
                                                                       ? "own/lesson.json"
                                                                       : "own/lesson.png";
    const QByteArray original = sceneTitled(R"("mine")");
    const QString scene = write(name, original);
    QVERIFY(!scene.isEmpty());
    QString output = scene;
    if (kind == "spelling") {
        output = file("own/../own/./" + QFileInfo(name).fileName());
    } else if (kind == "symlink") {
        output = file("own/picture.png");
        QFile::remove(output);
        QVERIFY(QFile::link(scene, output));
    } else if (kind == "hardlink") {
        output = file("own/picture.png");
        QFile::remove(output);
        QCOMPARE(::link(scene.toLocal8Bit().constData(), output.toLocal8Bit().constData()), 0);
    }
    const QStringList args = kind == "bench-plot" ? QStringList{"bench", "--scene", scene, "--plot", output}
                                                  : QStringList{"render", scene, "-o", output};
    const CliOutcome o = runCliProcess(cli(), args, 60000);
    QCOMPARE(o.exitCode, 2);
    QVERIFY2(o.err.contains("the output is the input scene"), o.err.constData());
    QCOMPARE(bytesOf(scene), original);
    QFile::remove(output);
    QFile::remove(scene);
}

void TestCliHostile::outputsThatAreNotFilesAreRefused_data()
{
    QTest::addColumn<QString>("output");
    QTest::addColumn<QString>("message");
    QTest::newRow("a folder") << "@a-folder" << "it is a folder";
    QTest::newRow("a folder named .png") << "@folder.png" << "it is a folder";
    QTest::newRow("a device") << "/dev/full" << "not a regular file";
    QTest::newRow("a device, as .png") << "/dev/null/x.png" << "is not a folder";
    QTest::newRow("a missing folder") << "@no/such/folder/x.png" << "does not exist";
    QTest::newRow("a file where a folder should be") << "@plain.txt/x.png" << "is not a folder";
    QTest::newRow("a loop of symbolic links") << "@loop.png" << "a loop of symbolic links";
    QTest::newRow("not a picture") << "@picture.bmp" << "unknown picture format '.bmp'";
}

void TestCliHostile::outputsThatAreNotFilesAreRefused()
{
    QFETCH(QString, output);
    QFETCH(QString, message);
    QDir().mkpath(file("a-folder"));
    QDir().mkpath(file("folder.png"));
    write("plain.txt", "text");
    QFile::remove(file("loop.png"));
    QFile::remove(file("loop2.png"));
    QFile::link(file("loop2.png"), file("loop.png"));
    QFile::link(file("loop.png"), file("loop2.png"));
    const QString scene = write("plain-scene.json", sceneTitled(R"("plain")"));
    if (output.startsWith('@'))
        output = file(output.mid(1));
    for (const QStringList &args : {QStringList{"render", scene, "-o", output}, QStringList{"bench", "--scene", scene, "--plot", output}}) {
        const CliOutcome o = runCliProcess(cli(), args, 60000);
        QCOMPARE(o.exitCode, 2);
        QVERIFY2(o.err.contains(message.toUtf8()), o.err.constData());
        QCOMPARE(o.err.count("fieldlab-cli"), 1); // said once
    }
}

void TestCliHostile::aFailedPictureWriteKeepsThePreviousFile()
{
    // A file size limit makes the write fail midway, as a full disk would (SIGXFSZ ignored, so
    // write() says EFBIG); the picture that was there stays whole.
    const QString scene = write("big.json", sceneTitled(R"("big")"));
    const QString picture = file("kept.png");
    QCOMPARE(runCliProcess(cli(), {"render", scene, "-o", picture, "--size", "200x100"}, 60000).exitCode, 0);
    const QByteArray before = bytesOf(picture);
    QVERIFY(before.size() > 1000);
    QVERIFY(before.size() < 64 * 1024);
    const CliOutcome o = runShell(QStringLiteral("trap '' XFSZ; ulimit -f 64; exec %1 render %2 -o %3 --size 3000x2000")
                                      .arg(quoted(cli()), quoted(scene), quoted(picture)));
    QCOMPARE(o.exitCode, 1);
    QVERIFY2(o.err.contains("cannot write the picture: the file is too large"), o.err.constData());
    // One message, and no library's own line (libpng's "Write Error") before it.
    QCOMPARE(o.err.count("fieldlab-cli"), 1);
    QVERIFY2(!o.err.contains("libpng") && !o.err.contains("missing folder"), o.err.constData());
    QCOMPARE(bytesOf(picture), before);
    // No temporary is left beside it.
    const QStringList left = QDir(m_dir.path()).entryList({QStringLiteral(".kept.png*")}, QDir::Files | QDir::Hidden);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(' ')));
}

void TestCliHostile::aSymlinkedOutputReplacesItsTarget()
{
    const QString scene = write("linked.json", sceneTitled(R"("linked")"));
    const QString target = write("target.png", "old");
    const QString link = file("link.png");
    QFile::remove(link);
    QVERIFY(QFile::link(target, link));
    QCOMPARE(runCliProcess(cli(), {"render", scene, "-o", link, "--size", "100x80"}, 60000).exitCode, 0);
    QVERIFY(QFileInfo(link).isSymLink());
    QVERIFY(bytesOf(target).startsWith("\x89PNG"));
}

void TestCliHostile::stdoutWriteErrorsAreErrors_data()
{
    QTest::addColumn<QString>("arguments");
    QTest::addColumn<QString>("redirect");
    QTest::addColumn<QString>("message");
    const QString solve = "solve --preset rotation --x0 1,0 --t1 1 --method rk4 --h 0.01";
    for (const auto &[name, redirect, message] :
         {std::tuple{"full", ">/dev/full", "no space left on the device"}, std::tuple{"closed", ">&-", "standard output is closed"}}) {
        for (const auto &[command, args] :
             {std::pair{"solve", solve}, std::pair{"solve json", solve + " --format json"}, std::pair{"methods", QString("methods")},
              std::pair{"presets", QString("presets")}, std::pair{"demo", QString("demo")},
              std::pair{"check", QString("check @ok.json")}, std::pair{"analyze", QString("analyze --preset saddle")},
              std::pair{"bench", QString("bench --preset decay --x0 1 --t1 1 --methods euler")},
              std::pair{"render", QString("render @ok.json -o @ok-out.png --size 100x80")}})
            QTest::newRow(qPrintable(QString("%1, stdout %2").arg(command, name))) << args << QString(redirect) << QString(message);
    }
}

void TestCliHostile::stdoutWriteErrorsAreErrors()
{
    QFETCH(QString, arguments);
    QFETCH(QString, redirect);
    QFETCH(QString, message);
    write("ok.json", sceneTitled(R"("ok")"));
    arguments.replace("@", m_dir.path() + "/");
    const CliOutcome o = runShell(quoted(cli()) + " " + arguments + " " + redirect);
    QCOMPARE(o.exitCode, 1);
    QVERIFY2(o.err.contains("cannot write the output: " + message.toUtf8()), o.err.constData());
}

/// 10,000 falling particles (40,000 state components), `t1` seconds at 100 frames a second.
QByteArray dustScene(const QByteArray &t1)
{
    QByteArray scene = R"({"fieldlab": 1, "title": "dust", "field": {"kind": "particles", "particles": [)";
    for (int i = 0; i < 10000; ++i)
        scene += (i ? ", " : "") + QByteArray(R"({"x": [)") + QByteArray::number(i % 100) + ", " +
                 QByteArray::number(i / 100) + "]}";
    return scene + R"(], "effects": [{"type": "gravity", "g": [0, -9.81]}]}, "time": {"t1": )" + t1 +
           R"(, "frame": 0.01}, "integrators": [{"method": "euler", "h": 0.01}]})";
}

/// The smallest address-space limit, in steps of 8 MB, under which `fieldlab-cli solve --scene`
/// solves one frame of the dust scene: the program's own size, with its libraries and the scene.
int TestCliHostile::baseLimitKb()
{
    if (m_baseLimitKb > 0)
        return m_baseLimitKb;
    const QString oneFrame = write("dust-one-frame.json", dustScene("0.01"));
    for (int kb = 48 * 1024; kb < 2 * 1024 * 1024; kb += 8 * 1024)
        if (solvesUnder(kb, oneFrame).exitCode == 0)
            return m_baseLimitKb = kb;
    return 0;
}

CliOutcome TestCliHostile::solvesUnder(int limitKb, const QString &scene, const QString &command)
{
    const QString run = command == "render" ? QStringLiteral("render %1 -o %2 --size 200x100").arg(quoted(scene), quoted(file("dust.png")))
                                            : QStringLiteral("solve --scene %1 >/dev/null").arg(quoted(scene));
    return runShell(QStringLiteral("ulimit -v %1; exec %2 %3").arg(limitKb).arg(quoted(cli()), run), 30000);
}

void TestCliHostile::solveStreamsItsSamples()
{
    if (builtWithAddressSanitizer())
        QSKIP("AddressSanitizer reserves terabytes of address space: ulimit -v cannot be applied");
    // 40,000 components × 201 frames: 64 MB if held (more while a vector grows). Streamed, the run
    // needs about one frame more than the one-frame run: 24 MB of room is plenty, 64 MB is not.
    const int base = baseLimitKb();
    QVERIFY2(base > 0, "the one-frame solve runs under some limit");
    const CliOutcome o = solvesUnder(base + 24 * 1024, write("dust.json", dustScene("2")));
    QVERIFY2(o.exitCode == 0, qPrintable(QStringLiteral("base %1 kB: %2").arg(base).arg(QString::fromUtf8(o.err))));
}

void TestCliHostile::outOfMemoryIsAnAnswer()
{
    if (builtWithAddressSanitizer())
        QSKIP("AddressSanitizer reserves terabytes of address space: ulimit -v cannot be applied");
    // render keeps the frames it draws: 1,001 frames of 40,000 numbers, 320 MB, within the scene
    // budget, under a limit 128 MB above solve's own size (render's Qt needs about 30 MB more).
    // Memory runs out while solving: the answer is a message and exit 1, never an abort.
    const int base = baseLimitKb();
    QVERIFY2(base > 0, "the one-frame solve runs under some limit");
    const CliOutcome o = solvesUnder(base + 128 * 1024, write("dust-long.json", dustScene("10")), "render");
    QCOMPARE(o.exitCode, 1);
    QVERIFY2(o.err.contains("fieldlab-cli render: out of memory while running 'render'"), o.err.constData());
}

void TestCliHostile::sceneSolveJsonIsOneDocument()
{
    // Written in pieces as the runs go, the JSON is still one document with every run whole.
    const QString scene = write("two.json", sceneTitled(R"("two")", "[[1, 0], [0, 2]]"));
    const CliOutcome o = runCliProcess(cli(), {"solve", "--scene", scene, "--format", "json"}, 60000);
    QCOMPARE(o.exitCode, 0);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(o.out, &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QJsonArray runs = doc.object()["runs"].toArray();
    QCOMPARE(runs.size(), 2);
    for (const QJsonValue &run : runs) {
        const QJsonObject r = run.toObject();
        QCOMPARE(r["status"].toString(), QStringLiteral("ok"));
        QCOMPARE(r["samples"].toArray().size(), 11); // t = 0, 0.1, …, 1
        QCOMPARE(r["samples"].toArray().last().toObject()["t"].toDouble(), 1.0);
        QCOMPARE(r["stats"].toObject()["accepted"].toInt(), 10);
    }
    QCOMPARE(doc.object()["scene"].toString(), QStringLiteral("two"));
}

QTEST_GUILESS_MAIN(TestCliHostile)
#include "test_cli_hostile.moc"
