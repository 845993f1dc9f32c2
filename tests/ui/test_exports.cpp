// What the window writes: MainWindow::exportImage as PNG (loads back at the requested size), SVG
// (QSvgRenderer accepts it, it has strokes, its view box is the size), PDF (a PDF, its page the
// size at 96 dpi), and exportCsv (a header, then exactly one row per sample of the engine's runs,
// in the runs' own numbers). Failures say which file and why. exportAnimation (File ▸ Export
// Animation…, issue 21) writes GIF, WebM and MP4 files of the right frame count and duration (read
// back by giflib and libavformat); Cancel in its progress dialog leaves neither the file nor its
// temporary, and Cancel while it waits for runs still computing leaves the file there before as it
// was; the scene's own file is refused; the dialog gives back what it shows.

#include "animation_read_back.h"
#include "cli_process.h"
#include "flow_scene.h"
#include "ui_support.h"
#include "window_fixture.h"

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QProgressDialog>
#include <QSpinBox>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <memory>

namespace fieldlab {

using namespace testing;

namespace {

/// The files of dir, hidden ones (the writers' temporaries, ".NAME.XXXXXX") included.
QStringList filesInDir(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

} // namespace

class TestExports : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    std::unique_ptr<QTemporaryDir> m_dir;

    void openAndWait(const QString &scene, int extraSeeds)
    {
        QString error;
        QVERIFY2(m_window->openScene(scene, &error), qPrintable(error));
        const ViewDef &view = m_window->scene().view;
        for (int k = 0; k < extraSeeds; ++k) {
            const double u = (k + 1.0) / (extraSeeds + 1.0);
            m_window->addSeed(QPointF(view.x[0] + u * (view.x[1] - view.x[0]), view.y[0] + (1 - u) * (view.y[1] - view.y[0])));
        }
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(*m_window->engine(), m_window->scene()), kComputeTimeoutMs);
    }

private slots:
    void init()
    {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        QVERIFY(showWindow(m_window));
    }

    void cleanup()
    {
        m_window.reset();
        m_dir.reset();
    }

    void pngHasTheRequestedSize_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("640x400") << QSize(640, 400);
        QTest::newRow("1920x1200 (scaled up)") << QSize(1920, 1200);
        QTest::newRow("smallest, 16x16") << QSize(16, 16);
        QTest::newRow("tall, 300x900") << QSize(300, 900);
    }

    void pngHasTheRequestedSize()
    {
        QFETCH(QSize, size);
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 0);
        const QString file = m_dir->filePath(QStringLiteral("picture.png"));
        QString error;
        QVERIFY2(m_window->exportImage(file, size, &error), qPrintable(error));
        QImage image;
        QVERIFY2(image.load(file, "PNG"), "the PNG loads");
        QCOMPARE(image.size(), size);
        // Not a blank page: something besides the white background was drawn.
        int inked = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                inked += image.pixel(x, y) != qRgb(255, 255, 255) ? 1 : 0;
        QVERIFY2(inked > 0, "the picture has ink");
    }

    void svgParsesAndHasStrokes()
    {
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 1);
        const QString file = m_dir->filePath(QStringLiteral("picture.svg"));
        const QSize size(1200, 800);
        QString error;
        QVERIFY2(m_window->exportImage(file, size, &error), qPrintable(error));
        QSvgRenderer svg(file);
        QVERIFY2(svg.isValid(), "QSvgRenderer accepts the SVG");
        QCOMPARE(svg.viewBoxF().size(), QSizeF(size));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY2(text.contains("<path") || text.contains("<polyline"), "the SVG has strokes");
        QVERIFY2(text.contains("Euler spirals out"), "the SVG carries the scene's title");
    }

    void pdfIsAPdfOfTheSize()
    {
        openAndWait(QStringLiteral(":/scenes/16-discontinuous.json"), 0);
        const QString file = m_dir->filePath(QStringLiteral("picture.pdf"));
        const QSize size(960, 600);
        QString error;
        QVERIFY2(m_window->exportImage(file, size, &error), qPrintable(error));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        QVERIFY2(bytes.startsWith("%PDF"), qPrintable(QStringLiteral("starts with '%1'").arg(QString::fromLatin1(bytes.left(8)))));
        QVERIFY2(bytes.trimmed().endsWith("%%EOF"), "ends with %%EOF");
        // The page is the picture at 96 dpi: 960×600 px = 720×450 pt.
        static const QRegularExpression box(QStringLiteral("/MediaBox\\s*\\[\\s*0\\s+0\\s+([0-9.]+)\\s+([0-9.]+)\\s*\\]"));
        const auto match = box.match(QString::fromLatin1(bytes));
        QVERIFY2(match.hasMatch(), "the PDF has a MediaBox");
        const double w = match.captured(1).toDouble(), h = match.captured(2).toDouble();
        QVERIFY2(std::abs(w - 720) <= 1 && std::abs(h - 450) <= 1,
                 qPrintable(QStringLiteral("MediaBox %1 × %2 pt, expected 720 × 450").arg(w).arg(h)));
    }

    void csvHasOneRowPerSample_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<int>("extraSeeds");
        QTest::addColumn<QString>("header");
        QTest::newRow("euler spiral") << ":/scenes/01-euler-spiral.json" << 0 << "integrator,method,seed,t,x,y";
        QTest::newRow("euler spiral, 3 seeds") << ":/scenes/01-euler-spiral.json" << 2 << "integrator,method,seed,t,x,y";
        QTest::newRow("discontinuous (a run that stops early)") << ":/scenes/16-discontinuous.json" << 0
                                                                << "integrator,method,seed,t,x,y";
        QTest::newRow("pendulum") << ":/scenes/06-pendulum.json" << 1 << "";
    }

    void csvHasOneRowPerSample()
    {
        QFETCH(QString, scene);
        QFETCH(int, extraSeeds);
        QFETCH(QString, header);
        openAndWait(scene, extraSeeds);
        const QString file = m_dir->filePath(QStringLiteral("runs.csv"));
        QString error;
        QVERIFY2(m_window->exportCsv(file, &error), qPrintable(error));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QVERIFY2(!lines.isEmpty() && lines.last().isEmpty(), "the file ends with a newline");
        const QList<QByteArray> rows = lines.mid(0, lines.size() - 1);

        const auto &outcomes = m_window->engine()->outcomes();
        QVERIFY(!outcomes.empty());
        std::size_t samples = 0;
        int dimension = outcomes.begin()->second->trajectory.dimension;
        for (const auto &[key, outcome] : outcomes)
            samples += outcome->trajectory.size();
        QVERIFY2(std::size_t(rows.size()) == samples + 1,
                 qPrintable(QStringLiteral("%1 lines for %2 samples plus the header").arg(rows.size()).arg(samples)));
        const QList<QByteArray> columns = rows.first().split(',');
        QCOMPARE(columns.size(), 4 + dimension);
        QCOMPARE(columns.mid(0, 4), (QList<QByteArray>{"integrator", "method", "seed", "t"}));
        if (!header.isEmpty())
            QCOMPARE(QString::fromLatin1(rows.first()), header);

        // Row by row, the runs in the engine's order, every number as the run has it.
        int line = 1;
        for (const auto &[key, outcome] : outcomes) {
            const Trajectory &t = outcome->trajectory;
            const std::string &method = m_window->scene().integrators[key.first].solver.method;
            for (std::size_t i = 0; i < t.size(); ++i, ++line) {
                const QList<QByteArray> cells = rows[line].split(',');
                QVERIFY2(cells.size() == 4 + dimension, qPrintable(QStringLiteral("line %1 has %2 cells").arg(line + 1).arg(cells.size())));
                QCOMPARE(cells[0].toULongLong(), qulonglong(key.first));
                QCOMPARE(cells[1].toStdString(), method);
                QCOMPARE(cells[2].toULongLong(), qulonglong(key.second));
                QCOMPARE(cells[3].toDouble(), t.times[i]);
                for (int c = 0; c < dimension; ++c)
                    QCOMPARE(cells[4 + c].toDouble(), t.states[i * std::size_t(dimension) + std::size_t(c)]);
            }
        }
    }

    void failuresNameTheFile_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("why");
        QTest::newRow("missing folder, png") << "no/such/folder/picture.png" << QSize(400, 300) << "no/such/folder' does not exist";
        QTest::newRow("missing folder, svg") << "no/such/folder/picture.svg" << QSize(400, 300) << "no/such/folder' does not exist";
        QTest::newRow("missing folder, pdf") << "no/such/folder/picture.pdf" << QSize(400, 300) << "no/such/folder' does not exist";
        QTest::newRow("unknown format") << "picture.bmp" << QSize(400, 300) << "unknown picture format '.bmp'";
        QTest::newRow("a file where the folder should be") << "plain.txt/picture.png" << QSize(400, 300)
                                                           << "a part of the path is not a folder";
        QTest::newRow("a folder") << "a-folder.png" << QSize(400, 300) << "it is a folder";
        QTest::newRow("too small") << "picture.png" << QSize(15, 300) << "outside 16";
        QTest::newRow("too large") << "picture.png" << QSize(400, 20000) << "outside 16";
    }

    void failuresNameTheFile()
    {
        QFETCH(QString, name);
        QFETCH(QSize, size);
        QFETCH(QString, why);
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 0);
        const QString file = m_dir->filePath(name);
        QFile plain(m_dir->filePath(QStringLiteral("plain.txt")));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        plain.close();
        QDir().mkpath(m_dir->filePath(QStringLiteral("a-folder.png")));
        QString error;
        QVERIFY2(!m_window->exportImage(file, size, &error), "the export is refused");
        QVERIFY2(error.startsWith(file + QStringLiteral(": ")) && error.contains(why),
                 qPrintable(QStringLiteral("error '%1'").arg(error)));
        QVERIFY2(!QFileInfo(file).isFile(), "nothing is written");
    }

    void csvFailureNamesTheFile()
    {
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 0);
        const QString file = m_dir->filePath(QStringLiteral("no/such/folder/runs.csv"));
        QString error;
        QVERIFY2(!m_window->exportCsv(file, &error), "the export is refused");
        QVERIFY2(error.startsWith(file + QStringLiteral(": ")), qPrintable(QStringLiteral("error '%1'").arg(error)));
    }

    void menuHasTheAction()
    {
        auto *action = m_window->findChild<QAction *>(QStringLiteral("file-export-animation"));
        QVERIFY(action != nullptr);
        QCOMPARE(action->text().remove(QLatin1Char('&')), QStringLiteral("Export Animation…"));
    }

    void writesTheFrames_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("fps");
        QTest::addColumn<double>("duration");
        QTest::addColumn<int>("frames");
        QTest::newRow("gif, 1 s at 10 fps") << "a.gif" << 10 << 1.0 << 10;
        QTest::newRow("gif, 0.5 s at 20 fps") << "a.gif" << 20 << 0.5 << 10;
        QTest::newRow("webm, 1 s at 12 fps") << "a.webm" << 12 << 1.0 << 12;
        QTest::newRow("mp4, 1 s at 8 fps") << "a.mp4" << 8 << 1.0 << 8;
    }

    void writesTheFrames()
    {
        QFETCH(QString, name);
        QFETCH(int, fps);
        QFETCH(double, duration);
        QFETCH(int, frames);
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 0);
        const QString file = m_dir->filePath(name);
        QString error;
        QCOMPARE(m_window->exportAnimation(file, QSize(320, 200), fps, duration, &error), AnimationOutcome::Written);
        QCOMPARE(filesInDir(m_dir->path()), QStringList{name});
        const ReadBack back = name.endsWith(QLatin1String(".gif")) ? readGif(file) : readVideo(file);
        QCOMPARE(back.frames, frames);
        QVERIFY2(std::abs(back.seconds - duration) <= 0.005, qPrintable(QString::number(back.seconds)));
        QCOMPARE(back.first.size(), QSize(320, 200));
        // The heads move: the last frame is not the first.
        QVERIFY(back.first != back.last);
    }

    /// The window's export draws the window's runs (no solve: the engine starts no run, and none
    /// is solved in the export) and the flows as render --animate does: the two GIFs are the same
    /// bytes, so every frame is the same pixels. Then an edit during an export changes nothing of it.
    void equalsTheCli_data()
    {
        QTest::addColumn<QString>("scene"); // "flow": kFlowSceneJson
        QTest::newRow("lesson 1") << "01-euler-spiral.json";
        QTest::newRow("flows of euler and rk4") << "flow";
        QTest::newRow("lotka-volterra, equal scales") << "09-lotka-volterra.json";
    }

    void equalsTheCli()
    {
        QFETCH(QString, scene);
        const QString path = m_dir->filePath(QStringLiteral("scene.json"));
        if (scene == QLatin1String("flow")) {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(kFlowSceneJson);
        } else {
            QVERIFY(QFile::copy(QStringLiteral(":/scenes/") + scene, path));
        }
        openAndWait(path, 0);
        const int started = m_window->engine()->started();
        const QString window = m_dir->filePath(QStringLiteral("window.gif")), cli = m_dir->filePath(QStringLiteral("cli.gif"));
        QString error;
        // An edit once the first frames are written: the export keeps the runs it started with.
        QTimer timer;
        bool edited = false;
        connect(&timer, &QTimer::timeout, this, [&] {
            auto *progress = m_window->findChild<QProgressDialog *>();
            if (progress == nullptr || progress->value() < 2 || edited)
                return;
            edited = true;
            m_window->addSeed(QPointF(0.5, 0.5));
        });
        timer.start(0);
        QCOMPARE(m_window->exportAnimation(window, QSize(160, 100), 10, 0.3, &error), AnimationOutcome::Written);
        QVERIFY(edited);
        QCOMPARE(m_window->engine()->started() - started, int(enabledIntegrators(m_window->scene()))); // the new seed's runs only
        const auto outcome = runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH),
                                           {QStringLiteral("render"), path, QStringLiteral("--animate"), cli, QStringLiteral("--size"),
                                            QStringLiteral("160x100"), QStringLiteral("--fps"), QStringLiteral("10"),
                                            QStringLiteral("--duration"), QStringLiteral("0.3")},
                                           60000);
        QVERIFY2(outcome.exitCode == 0, outcome.err.constData());
        QFile a(window), b(cli);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray bytesA = a.readAll(), bytesB = b.readAll();
        if (bytesA != bytesB) {
            const ReadBack x = readGif(window), y = readGif(cli);
            QFAIL(qPrintable(QStringLiteral("the window's GIF (%1 bytes, %2 frames) is not the CLI's (%3 bytes, %4 frames); "
                                            "first frames %5, last frames %6")
                                 .arg(bytesA.size()).arg(x.frames).arg(bytesB.size()).arg(y.frames)
                                 .arg(x.first == y.first ? "equal" : "differ").arg(x.last == y.last ? "equal" : "differ")));
        }
        QCOMPARE(readGif(window).frames, 3);
    }

    void cancelLeavesNothing_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("gif") << "a.gif";
        QTest::newRow("webm") << "a.webm";
    }

    void cancelLeavesNothing()
    {
        QFETCH(QString, name);
        openAndWait(QStringLiteral(":/scenes/01-euler-spiral.json"), 0);
        bool sawTemporary = false;
        int cancelled = 0;
        // The progress dialog's Cancel, pressed once a few frames are in the temporary.
        QTimer timer;
        connect(&timer, &QTimer::timeout, this, [&] {
            auto *progress = m_window->findChild<QProgressDialog *>();
            if (progress == nullptr || progress->value() < 3 || cancelled > 0)
                return;
            const QStringList files = filesInDir(m_dir->path());
            sawTemporary = files.size() == 1 && files.front().startsWith(QLatin1Char('.'));
            ++cancelled;
            progress->cancel();
        });
        timer.start(0);
        QString error;
        QCOMPARE(m_window->exportAnimation(m_dir->filePath(name), QSize(320, 200), 25, 4.0, &error),
                 AnimationOutcome::Cancelled);
        QCOMPARE(cancelled, 1);
        QVERIFY(sawTemporary);
        QCOMPARE(filesInDir(m_dir->path()), QStringList());
    }

    /// Runs still computing are waited for under a dialog of their own whose Cancel stops the
    /// wait: nothing is written, the file there before is as it was. Not cancelled, the wait ends
    /// when the runs have arrived and the file is the one an export of the finished runs writes.
    void theWaitForRunsHasACancel()
    {
        const Scene lesson = resourceScene(QStringLiteral(":/scenes/01-euler-spiral.json"));
        const QString target = m_dir->filePath(QStringLiteral("a.gif"));
        const QByteArray users = "the user's file, not a GIF\n";
        {
            QFile file(target);
            QVERIFY(file.open(QIODevice::WriteOnly) && file.write(users) == users.size());
        }
        // The runs are delivered through the window's events: none has arrived before the export.
        m_window->setScene(lesson);
        QVERIFY(m_window->engine()->pending() > 0);
        QString label;
        QTimer timer;
        connect(&timer, &QTimer::timeout, this, [&] {
            auto *progress = m_window->findChild<QProgressDialog *>();
            if (progress == nullptr || !label.isEmpty())
                return;
            label = progress->labelText();
            progress->cancel();
        });
        timer.start(0);
        QString error;
        QCOMPARE(m_window->exportAnimation(target, QSize(160, 100), 10, 0.3, &error), AnimationOutcome::Cancelled);
        timer.stop();
        QVERIFY2(label.startsWith(QStringLiteral("Waiting for the runs, reference curves and phase-plane layers still computing (")),
                 qPrintable(label));
        QCOMPARE(filesInDir(m_dir->path()), QStringList{QStringLiteral("a.gif")});
        QFile kept(target);
        QVERIFY(kept.open(QIODevice::ReadOnly));
        QCOMPARE(kept.readAll(), users);
        kept.close();
        // Not cancelled: written once the runs are in, as after they are.
        m_window->setScene(lesson);
        QVERIFY(m_window->engine()->pending() > 0);
        QCOMPARE(m_window->exportAnimation(target, QSize(160, 100), 10, 0.3, &error), AnimationOutcome::Written);
        QVERIFY(allComplete(*m_window->engine(), m_window->scene()));
        const QString after = m_dir->filePath(QStringLiteral("after.gif"));
        QCOMPARE(m_window->exportAnimation(after, QSize(160, 100), 10, 0.3, &error), AnimationOutcome::Written);
        QFile waited(target), finished(after);
        QVERIFY(waited.open(QIODevice::ReadOnly) && finished.open(QIODevice::ReadOnly));
        QCOMPARE(waited.readAll(), finished.readAll());
        QCOMPARE(readGif(target).frames, 3);
    }

    /// A refused export says why at once: it does not wait for the runs still computing first.
    void aRefusedExportDoesNotWait()
    {
        // The runs are delivered through the window's events: none has arrived before the export.
        m_window->setScene(resourceScene(QStringLiteral(":/scenes/01-euler-spiral.json")));
        QVERIFY(m_window->engine()->pending() > 0);
        bool waited = false;
        QTimer timer;
        connect(&timer, &QTimer::timeout, this, [&] {
            if (auto *progress = m_window->findChild<QProgressDialog *>(); progress != nullptr && progress->isVisible()) {
                waited = true;
                progress->cancel();
            }
        });
        timer.start(0);
        QString error;
        QCOMPARE(m_window->exportAnimation(m_dir->filePath(QStringLiteral("a.avi")), QSize(320, 200), 10, 1.0, &error),
                 AnimationOutcome::Failed);
        timer.stop();
        QVERIFY2(error.contains(QStringLiteral("unknown animation format '.avi'")), qPrintable(error));
        QVERIFY(!waited);
        QCOMPARE(filesInDir(m_dir->path()), QStringList());
    }

    void refusals_data()
    {
        QTest::addColumn<QString>("output"); // SCENE: the open scene's own file
        QTest::addColumn<QSize>("size");
        QTest::addColumn<int>("fps");
        QTest::addColumn<QString>("message");
        QTest::newRow("the scene itself") << "SCENE" << QSize(320, 200) << 10 << "the output is the input scene";
        QTest::newRow("unknown extension") << "a.avi" << QSize(320, 200) << 10 << "unknown animation format '.avi'";
        QTest::newRow("over the budget") << "a.gif" << QSize(8000, 8000) << 50 << "more than the budget";
        QTest::newRow("odd video size") << "a.mp4" << QSize(321, 200) << 10 << "even width and height";
    }

    void refusals()
    {
        QFETCH(QString, output);
        QFETCH(QSize, size);
        QFETCH(int, fps);
        QFETCH(QString, message);
        const QString scene = m_dir->filePath(QStringLiteral("scene.json"));
        QVERIFY(QFile::copy(QStringLiteral(":/scenes/01-euler-spiral.json"), scene));
        QFile::setPermissions(scene, QFile::ReadOwner | QFile::WriteOwner);
        openAndWait(scene, 0);
        QFile file(scene);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray before = file.readAll();
        file.close();
        QString error;
        const QString target = output == QLatin1String("SCENE") ? scene : m_dir->filePath(output);
        QCOMPARE(m_window->exportAnimation(target, size, fps, 10.0, &error), AnimationOutcome::Failed);
        QVERIFY2(error.contains(message), qPrintable(error));
        QVERIFY2(error.startsWith(target), qPrintable(error));
        QCOMPARE(filesInDir(m_dir->path()), QStringList{QStringLiteral("scene.json")});
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), before);
    }

    void dialogGivesWhatItShows()
    {
        AnimationExportDialog dialog(QStringLiteral("/tmp/lesson.gif"), QSize(640, 400));
        QCOMPARE(dialog.fileName(), QStringLiteral("/tmp/lesson.gif"));
        QCOMPARE(dialog.chosenSize(), QSize(640, 400));
        QCOMPARE(dialog.fps(), 25);
        QVERIFY(!dialog.duration().has_value()); // every frame of the scene
        dialog.fpsBox()->setValue(12);
        dialog.durationBox()->setValue(2.5);
        dialog.widthBox()->setValue(800);
        dialog.heightBox()->setValue(500);
        dialog.fileEdit()->setText(QStringLiteral("  /tmp/lesson.webm "));
        QCOMPARE(dialog.fps(), 12);
        QCOMPARE(dialog.duration().value_or(0), 2.5);
        QCOMPARE(dialog.chosenSize(), QSize(800, 500));
        QCOMPARE(dialog.fileName(), QStringLiteral("/tmp/lesson.webm"));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestExports)
#include "test_exports.moc"
