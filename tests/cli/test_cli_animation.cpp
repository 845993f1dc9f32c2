// render --animate (issue 21, part 1): the files read back by the libraries that wrote them
// (giflib's DGifSlurp; libavformat and libavcodec), their frame counts and durations, their first
// and last frames against `render --time t0` and `--time t1`, the GIF's palettes, the refusals,
// and no temporary left behind.

#include "animation_read_back.h"
#include "cli_process.h"
#include "flow_scene.h"

#include "render/animation_export.h"
#include "render/animation_writer.h"

#include "fieldlab/integrator_style.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"

#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <set>

using namespace fieldlab;
using fieldlab::testing::ReadBack;
using fieldlab::testing::readGif;
using fieldlab::testing::readVideo;

namespace {

const QString kCli = QStringLiteral(FIELDLAB_CLI_PATH);
const QString kScenes = QStringLiteral(FIELDLAB_SCENES_DIR);

testing::CliOutcome runCli(const QStringList &args) { return testing::runCliProcess(kCli, args, 300000); }

/// The files of dir, hidden ones (the writers' temporaries, ".NAME.XXXXXX") included.
QStringList filesIn(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

QRgb parseHex(const std::string &hex) { return QColor(QString::fromStdString(hex)).rgb(); }

/// Mean |a − b| over the pixels' channels, in levels of 255.
double meanAbsDifference(const QImage &a, const QImage &b)
{
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
        }
    return sum / (3.0 * a.width() * a.height());
}

/// Pixels of `picture` in one of `colors` that `frame` does not have exactly, and how many there are.
std::pair<int, int> reservedMismatches(const QImage &picture, const QImage &frame, const std::set<QRgb> &colors)
{
    int wrong = 0, reserved = 0;
    for (int y = 0; y < picture.height(); ++y)
        for (int x = 0; x < picture.width(); ++x) {
            const QRgb p = picture.pixel(x, y) | 0xff000000u;
            if (colors.contains(p)) {
                ++reserved;
                wrong += (frame.pixel(x, y) | 0xff000000u) != p;
            }
        }
    return {wrong, reserved};
}

} // namespace

class TestCliAnimation : public QObject {
    Q_OBJECT

private slots:
    void readsBack_data();
    void readsBack();
    void refusals_data();
    void refusals();
    void missingEncoder_data();
    void missingEncoder();
    void paletteKeepsReservedColours();
    void failedAndCancelledExportsLeaveNothing();
};

/// The frames' size: small, so that the suite stays short (each row renders its frames and two
/// stills); the method colours, the legend and the axes' ink are all in it.
constexpr int kWidth = 192, kHeight = 128;

void TestCliAnimation::readsBack_data()
{
    QTest::addColumn<QString>("scene"); // "flow": kFlowSceneJson
    QTest::addColumn<double>("frameStep"); // > 0: the scene's time.frame, in a copy beside the outputs
    QTest::addColumn<QString>("extension");
    QTest::addColumn<int>("fps");
    QTest::addColumn<double>("duration"); // 0: every frame of the scene
    QTest::addColumn<int>("expectedFrames"); // 0: the scene's frame count
    // The decoded video's mean |difference| from the pictures, levels of 255: 4:2:0 halves the
    // chroma of 2-px coloured curves. Measured at 192×128, first and last frames: euler spiral
    // 0.82 and 0.94 (VP9, crf 18), 0.97 and 1.00 (x264, crf 16); pendulum 0.89 and 1.27 (VP9)
    // (at 600×400: 0.98–1.28 and pendulum 2.02): the bound is 3, and the last frame differs more
    // from the first picture than from its own.
    QTest::addColumn<double>("videoTolerance");
    QTest::newRow("gif euler spiral, 0.6 s at 10 fps") << "01-euler-spiral.json" << 0.0 << "gif" << 10 << 0.6 << 6 << 0.0;
    QTest::newRow("gif lotka-volterra, every frame (of 5)") << "09-lotka-volterra.json" << 5.0 << "gif" << 25 << 0.0 << 6 << 0.0;
    QTest::newRow("gif robertson, geometric frames, 0.75 s") << "11-robertson.json" << 0.0 << "gif" << 8 << 0.75 << 6 << 0.0;
    QTest::newRow("gif flows of euler and rk4, 0.5 s at 10 fps") << "flow" << 0.0 << "gif" << 10 << 0.5 << 5 << 0.0;
    QTest::newRow("webm euler spiral, 0.6 s at 10 fps") << "01-euler-spiral.json" << 0.0 << "webm" << 10 << 0.6 << 6 << 3.0;
    QTest::newRow("mp4 euler spiral, 0.5 s at 12 fps") << "01-euler-spiral.json" << 0.0 << "mp4" << 12 << 0.5 << 6 << 3.0;
    QTest::newRow("webm pendulum, 0.2 s at 30 fps") << "06-pendulum.json" << 0.0 << "webm" << 30 << 0.2 << 6 << 3.0;
}

void TestCliAnimation::readsBack()
{
    QFETCH(QString, scene);
    QFETCH(double, frameStep);
    QFETCH(QString, extension);
    QFETCH(int, fps);
    QFETCH(double, duration);
    QFETCH(int, expectedFrames);
    QFETCH(double, videoTolerance);
    QTemporaryDir dir;
    const bool copied = scene == QLatin1String("flow") || frameStep > 0;
    const QString scenePath = copied ? QDir(dir.path()).absoluteFilePath(QStringLiteral("scene.json"))
                                     : kScenes + QLatin1Char('/') + scene;
    if (scene == QLatin1String("flow")) {
        QFile file(scenePath);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(testing::kFlowSceneJson);
    } else if (frameStep > 0) {
        Scene fewer = loadSceneFile((kScenes + QLatin1Char('/') + scene).toStdString());
        fewer.time.frame = frameStep;
        saveSceneFile(scenePath.toStdString(), fewer);
    }
    const Scene loaded = loadSceneFile(scenePath.toStdString());
    const FrameTimes frames = animationFrames(loaded.time);
    if (expectedFrames == 0)
        expectedFrames = int(frames.size());
    QCOMPARE(int(animationFrameCount(frames, fps, duration > 0 ? std::optional<double>(duration) : std::nullopt)), expectedFrames);
    const QString out = dir.filePath(QStringLiteral("anim.") + extension);
    const QString size = QStringLiteral("%1x%2").arg(kWidth).arg(kHeight);
    QStringList args{QStringLiteral("render"), scenePath, QStringLiteral("--animate"), out, QStringLiteral("--size"),
                     size, QStringLiteral("--fps"), QString::number(fps)};
    if (duration > 0)
        args << QStringLiteral("--duration") << QString::number(duration);
    const auto animated = runCli(args);
    QVERIFY2(animated.exitCode == 0, animated.err.constData());
    QVERIFY2(animated.err.contains(QStringLiteral("frame %1/%1").arg(expectedFrames).toUtf8()), animated.err.constData());
    const QString first = dir.filePath(QStringLiteral("first.png")), last = dir.filePath(QStringLiteral("last.png"));
    for (const auto &[time, png] : {std::pair{frames.t0(), first}, std::pair{frames.t1(), last}}) {
        const auto still = runCli({QStringLiteral("render"), scenePath, QStringLiteral("-o"), png, QStringLiteral("--size"),
                                   size, QStringLiteral("--time"), QString::number(time, 'g', 17)});
        QVERIFY2(still.exitCode == 0, still.err.constData());
    }
    QStringList written{QStringLiteral("anim.") + extension, QStringLiteral("first.png"), QStringLiteral("last.png")};
    if (copied)
        written << QStringLiteral("scene.json");
    QCOMPARE(filesIn(dir.path()), written);
    const bool gif = extension == QLatin1String("gif");
    const ReadBack back = gif ? readGif(out) : readVideo(out);
    QCOMPARE(back.frames, expectedFrames);
    // The file lasts frames/fps: to the centisecond for GIF (delays add up exactly), to 1 ms in video.
    QVERIFY2(std::abs(back.seconds - double(expectedFrames) / fps) <= (gif ? 0.005 : 1e-3),
             qPrintable(QStringLiteral("%1 s for %2 frames at %3 fps").arg(back.seconds).arg(expectedFrames).arg(fps)));
    const QImage firstPicture = QImage(first).convertToFormat(QImage::Format_RGB32);
    const QImage lastPicture = QImage(last).convertToFormat(QImage::Format_RGB32);
    QCOMPARE(back.first.size(), firstPicture.size());
    QCOMPARE(back.last.size(), lastPicture.size());
    if (gif) {
        QVERIFY(back.loops);
        // After the first, each image holds only what changed (the arrows and the legend stay).
        QVERIFY2(back.pixels < std::int64_t(expectedFrames) * kWidth * kHeight,
                 qPrintable(QStringLiteral("%1 pixels stored").arg(back.pixels)));
        qInfo("gif: %.2f of the frames' pixels stored", double(back.pixels) / (double(expectedFrames) * kWidth * kHeight));
        // Every method colour is in every frame's palette exactly (the scene file's colours, from
        // the core, not from the writer's own list).
        for (std::size_t k = 0; k < back.palettes.size(); ++k)
            for (std::size_t i = 0; i < loaded.integrators.size(); ++i) {
                const QRgb color = parseHex(integratorStyle(loaded.integrators, i).color);
                QVERIFY2(std::find(back.palettes[k].begin(), back.palettes[k].end(), color) != back.palettes[k].end(),
                         qPrintable(QStringLiteral("frame %1 has no %2").arg(k).arg(QString::fromStdString(integratorStyle(loaded.integrators, i).color))));
            }
        // The pixels of a reserved colour (methods, background, ink) are that colour exactly, and
        // the quantised rest stays within a level on average.
        std::set<QRgb> reserved;
        for (QRgb c : animationReservedColors(loaded))
            reserved.insert(c | 0xff000000u);
        for (const auto &[picture, frame] : {std::pair{firstPicture, back.first}, std::pair{lastPicture, back.last}}) {
            const auto [wrong, count] = reservedMismatches(picture, frame, reserved);
            QVERIFY(count > 0);
            QCOMPARE(wrong, 0);
            const double mad = meanAbsDifference(picture, frame);
            QVERIFY2(mad <= 1.0, qPrintable(QStringLiteral("mean |difference| %1").arg(mad)));
        }
    } else {
        QVERIFY2(std::abs(back.containerSeconds - double(expectedFrames) / fps) <= 1.0 / fps,
                 qPrintable(QStringLiteral("container says %1 s").arg(back.containerSeconds)));
        const double firstError = meanAbsDifference(firstPicture, back.first);
        const double lastError = meanAbsDifference(lastPicture, back.last);
        qInfo("%s: mean |difference| first %.3f, last %.3f", qPrintable(extension), firstError, lastError);
        QVERIFY2(firstError <= videoTolerance, qPrintable(QString::number(firstError)));
        QVERIFY2(lastError <= videoTolerance, qPrintable(QString::number(lastError)));
        // And the frames are these pictures, not any picture: the first against the last differs more.
        QVERIFY(meanAbsDifference(firstPicture, back.last) > lastError);
    }
}

void TestCliAnimation::refusals_data()
{
    QTest::addColumn<QStringList>("options"); // SCENE stands for the scene, DIR for the folder
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown extension") << QStringList{"--animate", "DIR/out.avi"} << "unknown animation format";
    QTest::newRow("the scene itself") << QStringList{"--animate", "SCENE"} << "the output is the input scene";
    QTest::newRow("a folder that is not") << QStringList{"--animate", "DIR/none/out.gif"} << "does not exist";
    QTest::newRow("too many frames") << QStringList{"--animate", "DIR/out.gif", "--duration", "3600", "--fps", "25"}
                                     << "90000 frames: an animation has from 2 to 10000";
    QTest::newRow("one frame") << QStringList{"--animate", "DIR/out.webm", "--duration", "0.02", "--fps", "25"}
                               << "1 frames: an animation has from 2 to 10000";
    QTest::newRow("pixels over the budget")
        << QStringList{"--animate", "DIR/out.mp4", "--size", "4000x4000", "--duration", "10", "--fps", "25"}
        << "250 frames of 4000×4000 are 4e+09 pixels, more than the budget of 2e+09";
    QTest::newRow("odd size for video") << QStringList{"--animate", "DIR/out.webm", "--size", "601x400"}
                                        << "a video needs an even width and height";
    QTest::newRow("gif too fast") << QStringList{"--animate", "DIR/out.gif", "--fps", "60"}
                                  << "60 frames per second: a whole number from 1 to 50";
    QTest::newRow("fractional fps") << QStringList{"--animate", "DIR/out.mp4", "--fps", "29.97"}
                                    << "29.97 frames per second: a whole number";
    QTest::newRow("with -o") << QStringList{"--animate", "DIR/out.gif", "-o", "DIR/out.png"} << "give it or -o, not both";
    QTest::newRow("with --time") << QStringList{"--animate", "DIR/out.gif", "--time", "1"} << "--time: an animation draws every time";
    QTest::newRow("fps without --animate") << QStringList{"-o", "DIR/out.png", "--fps", "10"} << "--fps: only with --animate";
    QTest::newRow("duration zero") << QStringList{"--animate", "DIR/out.gif", "--duration", "0"}
                                   << "--duration: must be more than 0";
}

void TestCliAnimation::refusals()
{
    QFETCH(QStringList, options);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString scene = dir.filePath(QStringLiteral("scene.json"));
    QVERIFY(QFile::copy(kScenes + QStringLiteral("/01-euler-spiral.json"), scene));
    QFile original(scene);
    QVERIFY(original.open(QIODevice::ReadOnly));
    const QByteArray before = original.readAll();
    original.close();
    QStringList args{QStringLiteral("render"), scene};
    for (QString option : options)
        args << (option == QLatin1String("SCENE") ? scene : option.replace(QStringLiteral("DIR"), dir.path()));
    const auto outcome = runCli(args);
    QCOMPARE(outcome.exitCode, 2);
    QVERIFY2(QString::fromUtf8(outcome.err).contains(message), outcome.err.constData());
    // Refused before anything is written: the scene is as it was, nothing else is there.
    QCOMPARE(filesIn(dir.path()), QStringList{QStringLiteral("scene.json")});
    QVERIFY(original.open(QIODevice::ReadOnly));
    QCOMPARE(original.readAll(), before);
}

void TestCliAnimation::missingEncoder_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("present");
    QTest::addColumn<QString>("chosen"); // empty: refused
    QTest::addColumn<QString>("message");
    QTest::newRow("mp4, all") << "a.mp4" << QStringList{"libvpx-vp9", "libx264", "libaom-av1"} << "libx264" << "";
    QTest::newRow("mp4, av1 only") << "a.mp4" << QStringList{"libaom-av1"} << "libaom-av1" << "";
    QTest::newRow("mp4, svt-av1 only") << "a.mp4" << QStringList{"libsvtav1"} << "libsvtav1" << "";
    QTest::newRow("mp4, none") << "a.mp4" << QStringList{"libvpx-vp9"} << ""
                               << "this FFmpeg has no MP4 encoder (libx264, libaom-av1, libsvtav1); write .gif or .webm instead";
    QTest::newRow("webm, none") << "a.webm" << QStringList{"libx264"} << ""
                                << "this FFmpeg has no WebM encoder (libvpx-vp9); write .gif or .mp4 instead";
    QTest::newRow("webm, nothing at all") << "a.webm" << QStringList{} << ""
                                          << "this FFmpeg has no WebM encoder (libvpx-vp9); write .gif instead";
    QTest::newRow("gif needs no FFmpeg") << "a.gif" << QStringList{} << "giflib" << "";
}

void TestCliAnimation::missingEncoder()
{
    QFETCH(QString, file);
    QFETCH(QStringList, present);
    QFETCH(QString, chosen);
    QFETCH(QString, message);
    QString error;
    const QString encoder = animationEncoderFor(*animationFormatOf(file),
                                                [&](const char *name) { return present.contains(QLatin1String(name)); }, &error);
    QCOMPARE(encoder, chosen);
    QCOMPARE(error, message);
}

void TestCliAnimation::paletteKeepsReservedColours()
{
    // 64 × 64 grey-blue gradient pixels (4,096 colours: median cut) around stripes of two reserved
    // colours and one that is only one level off one of them.
    QImage image(128, 64, QImage::Format_RGB32);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 128; ++x)
            image.setPixel(x, y, qRgb(x * 2, y * 4, 128));
    const QRgb vermillion = qRgb(0xd5, 0x5e, 0x00), blue = qRgb(0x00, 0x72, 0xb2), nearly = qRgb(0xd5, 0x5e, 0x01);
    for (int y = 0; y < 64; ++y) {
        image.setPixel(10, y, vermillion);
        image.setPixel(20, y, blue);
        image.setPixel(30, y, nearly);
    }
    const PalettedFrame frame = paletteFrame(image, {vermillion, blue});
    QCOMPARE(frame.palette.size(), std::size_t(256));
    QCOMPARE(frame.palette.at(0), vermillion);
    QCOMPARE(frame.palette.at(1), blue);
    double error = 0;
    for (int y = 0; y < 64; ++y) {
        QCOMPARE(frame.indices.at(std::size_t(y * 128 + 10)), std::uint8_t(0));
        QCOMPARE(frame.indices.at(std::size_t(y * 128 + 20)), std::uint8_t(1));
        for (int x = 40; x < 128; ++x) {
            const QRgb want = image.pixel(x, y), got = frame.palette.at(frame.indices.at(std::size_t(y * 128 + x)));
            error += std::abs(qRed(want) - qRed(got)) + std::abs(qGreen(want) - qGreen(got)) + std::abs(qBlue(want) - qBlue(got));
        }
    }
    // 8,192 colours in 254 boxes: each about 6 × 6 levels wide, so under 3 levels off on average.
    QVERIFY2(error / (3.0 * 64 * 88) < 3.0, qPrintable(QString::number(error / (3.0 * 64 * 88))));
}

void TestCliAnimation::failedAndCancelledExportsLeaveNothing()
{
    const Scene scene = loadSceneFile((kScenes + QStringLiteral("/01-euler-spiral.json")).toStdString());
    const SceneSolution solution = solveForDisplay(scene);
    const FrameTimes frames = animationFrames(scene.time);
    for (const QString &name : {QStringLiteral("a.gif"), QStringLiteral("a.webm"), QStringLiteral("a.mp4")}) {
        QTemporaryDir dir;
        const QString out = dir.filePath(name);
        {
            // Cancelled after two frames.
            AnimationExport animation(renderInput(solution, scene, std::nan("")), RenderStyle(), QSize(64, 48),
                                      animationTimes(frames, 10, 1.0));
            QString error;
            QVERIFY2(animation.start(out, 10, {}, &error), qPrintable(error));
            QVERIFY(animation.writeNext(&error));
            QVERIFY(animation.writeNext(&error));
            QCOMPARE(filesIn(dir.path()).size(), 1); // the temporary, hidden
            QVERIFY(filesIn(dir.path()).front().startsWith(QLatin1Char('.')));
            animation.cancel();
            QCOMPARE(filesIn(dir.path()), QStringList());
            // Finished too early: refused, nothing written.
            QVERIFY(animation.start(out, 10, {}, &error));
            QVERIFY(animation.writeNext(&error));
            QVERIFY(!animation.finish(&error));
            QCOMPARE(filesIn(dir.path()), QStringList());
        }
        {
            // A frame of the wrong size fails the writer, which removes its temporary at once.
            QString error;
            auto writer = AnimationWriter::open(out, QSize(64, 48), 10, 10, {}, {}, &error);
            QVERIFY2(writer != nullptr, qPrintable(error));
            QImage wrong(32, 32, QImage::Format_RGB32);
            wrong.fill(Qt::white);
            QVERIFY(!writer->addFrame(wrong, &error));
            QVERIFY2(error.contains(QStringLiteral("a frame of 32×32 in an animation of 64×48")), qPrintable(error));
            QCOMPARE(filesIn(dir.path()), QStringList());
            QVERIFY(!writer->finish(&error));
            QCOMPARE(filesIn(dir.path()), QStringList());
        }
        {
            // Dropped unfinished.
            QString error;
            auto writer = AnimationWriter::open(out, QSize(64, 48), 10, 10, {}, {}, &error);
            QImage white(64, 48, QImage::Format_RGB32);
            white.fill(Qt::white);
            QVERIFY(writer->addFrame(white, &error));
            writer.reset();
            QCOMPARE(filesIn(dir.path()), QStringList());
        }
    }
}

QTEST_MAIN(TestCliAnimation)
#include "test_cli_animation.moc"
