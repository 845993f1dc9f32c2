// Round trip of scene files: load → serialize → parse → serialize gives the same text, the same
// scene field by field (doubles bit for bit), and nothing the file said is lost on the way.

#include "scene_compare.h"

#include "fieldlab/scene_file.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

Q_DECLARE_METATYPE(fieldlab::Scene)

namespace fieldlab {

namespace {

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

QStringList galleryFiles()
{
    return QDir(scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
}

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

/// Where `file` says something that `saved` does not say the same way ("" when file ⊆ saved).
/// Numbers are compared as doubles, bit for bit; keys the file omits are the saver's to choose.
QString lostIn(const QJsonValue &file, const QJsonValue &saved, const QString &path)
{
    if (file.isObject()) {
        if (!saved.isObject())
            return path + QStringLiteral(": an object became something else");
        const QJsonObject f = file.toObject(), s = saved.toObject();
        for (auto it = f.begin(); it != f.end(); ++it) {
            const QString p = path.isEmpty() ? it.key() : path + QLatin1Char('.') + it.key();
            if (!s.contains(it.key()))
                return p + QStringLiteral(": dropped on saving");
            const QString lost = lostIn(it.value(), s.value(it.key()), p);
            if (!lost.isEmpty())
                return lost;
        }
        return {};
    }
    if (file.isArray()) {
        if (!saved.isArray() || saved.toArray().size() != file.toArray().size())
            return path + QStringLiteral(": an array of %1 became %2").arg(file.toArray().size()).arg(
                              QString::fromUtf8(QJsonDocument(QJsonArray{saved}).toJson(QJsonDocument::Compact)));
        const QJsonArray f = file.toArray(), s = saved.toArray();
        for (qsizetype i = 0; i < f.size(); ++i) {
            const QString lost = lostIn(f[i], s[i], path + QStringLiteral("[%1]").arg(i));
            if (!lost.isEmpty())
                return lost;
        }
        return {};
    }
    if (file.isDouble()) {
        if (!saved.isDouble() || bits(file.toDouble()) != bits(saved.toDouble()))
            return path + QStringLiteral(": %1 became %2")
                              .arg(file.toDouble(), 0, 'g', 17)
                              .arg(saved.toDouble(), 0, 'g', 17);
        return {};
    }
    if (file != saved)
        return path + QStringLiteral(": changed on saving");
    return {};
}

/// The keys written at indent spaces in pretty-printed JSON text, in the order they appear.
QStringList keysAt(const QString &text, int indent)
{
    QStringList keys;
    const QRegularExpression key(QStringLiteral("^%1\"([^\"]+)\":").arg(QString(indent, QLatin1Char(' '))),
                                 QRegularExpression::MultilineOption);
    auto it = key.globalMatch(text);
    while (it.hasNext())
        keys << it.next().captured(1);
    return keys;
}

/// The top-level keys of pretty-printed JSON text, in the order they appear.
QStringList topLevelKeys(const std::string &text) { return keysAt(QString::fromStdString(text), 2); }

/// The keys of the field object in pretty-printed scene text, in the order they appear.
QStringList fieldKeys(const std::string &text)
{
    const QString all = QString::fromStdString(text);
    const qsizetype start = all.indexOf(QStringLiteral("\n  \"field\": {"));
    const qsizetype end = all.indexOf(QStringLiteral("\n  },"), start);
    return keysAt(all.mid(start, end - start), 4);
}

/// A scene that sets every field away from its default, with doubles that are hard to print.
Scene everySettingScene()
{
    Scene s;
    s.title = "Quotes \" backslash \\ newline\n tab\t unicode \xc2\xb5 \xe2\x80\x93 control \x01 end";
    s.description = "Two sentences. And a second one!";
    s.whatToDo = "Drag the seed to (2, 0).\nThen set h = 1/60 \"exactly\" \xe2\x80\x94 and press Space.";
    s.whatToLookFor = "The radius grows by \xe2\x88\x9a(1 + h\xc2\xb2) a step: 1.005 at h = 0.1.";
    ExpressionDef e;
    e.variables = {"u", "v"};
    e.rhs = {"-w*v", "w*u + eps"};
    e.parameters = {{"w", 1.0 / 3.0}, {"eps", 5e-324}};
    e.ranges = {{"w", {-0.1, 1.0 / 3.0}}, {"eps", {-5e-324, 1e-300}}}; // a value on a range's end
    e.exact = {"u0*cos(w*(t-t0)) - v0*sin(w*(t-t0))", "u0*sin(w*(t-t0)) + v0*cos(w*(t-t0))"};
    s.field = e;
    s.view.x = {-1e-300, 1e300};
    s.view.y = {0.1, 0.30000000000000004};
    s.view.axes = {1, 0};
    s.view.logScale = {false, true};
    s.seeds = {{-0.0, 5e-324}, {std::numeric_limits<double>::max(), -std::numeric_limits<double>::min()},
               {0.1 + 0.2, 1.0 / 7.0}};
    s.time = {1.0 / 3.0, -2.5, 1.0 / 1024.0};
    IntegratorDef a;
    a.solver.method = "radau5";
    a.solver.adaptive = true;
    a.solver.h = 0;
    a.solver.tolerance.mode = ToleranceMode::Absolute;
    a.solver.tolerance.tol = 1.2345678901234567e-9;
    a.solver.tolerance.atol = 0;
    a.solver.tolerance.rtol = 0;
    a.solver.hmin = 1e-14;
    a.solver.hmax = 0.125;
    a.solver.newton.mode = NewtonMode::Linearized;
    a.solver.maxSteps = 123456789;
    a.color = "#ABCdef";
    a.enabled = false;
    a.expect = "newton-failure";
    IntegratorDef b;
    b.solver.method = "implicit-trapezoid";
    b.solver.h = 0.1;
    b.solver.adaptive = true;
    b.solver.tolerance = Tolerance::mixed(0, 1e-3);
    b.color = "#000000";
    b.expect = "singular-matrix";
    s.integrators = {a, b};
    s.show = {false, true, false, true, true};
    return s;
}

Scene drawnScene()
{
    Scene s = defaultScene();
    DrawnFieldDef d;
    d.strokes = {{{0.1, 0.2}, {1.0 / 3.0, -1e-17}, {2.5, 2.5}}, {{-4, -4}}, {}};
    d.radius = 0.7071067811865476;
    d.speed = -2.0;
    s.field = d;
    s.seeds = {{0.0, 0.0}};
    return s;
}

} // namespace

class TestSceneRoundTrip : public QObject {
    Q_OBJECT

private slots:
    void galleryFileRoundTrips_data()
    {
        QTest::addColumn<QString>("file");
        const QStringList files = galleryFiles();
        QVERIFY2(!files.isEmpty(), qPrintable(QStringLiteral("no scenes in ") + scenesDir()));
        for (const QString &f : files)
            QTest::newRow(qPrintable(f)) << QDir(scenesDir()).filePath(f);
    }

    void galleryFileRoundTrips()
    {
        QFETCH(QString, file);
        Scene first;
        try {
            first = loadSceneFile(file.toStdString());
        } catch (const SceneError &e) {
            QFAIL(qPrintable(QStringLiteral("cannot load: ") + QString::fromStdString(e.what())));
        }
        const std::string text1 = serializeScene(first);
        const Scene second = parseScene(text1);
        const std::string text2 = serializeScene(second);
        QVERIFY2(text1 == text2, "serialize(parse(serialize(scene))) differs from serialize(scene)");
        const std::string difference = testing::sceneDifference(first, second);
        QVERIFY2(difference.empty(), difference.c_str());

        // Nothing the file says is lost or altered by loading and saving it.
        QFile in(file);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonParseError error{};
        const QJsonDocument original = QJsonDocument::fromJson(in.readAll(), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonDocument saved = QJsonDocument::fromJson(QByteArray::fromStdString(text1), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QString lost = lostIn(original.object(), saved.object(), QString());
        QVERIFY2(lost.isEmpty(), qPrintable(lost));

        // Keys in the documented order.
        QStringList order{"fieldlab", "title", "description", "what_to_do", "what_to_look_for", "field",
                          "view",     "seeds", "time",        "integrators", "show"};
        if (!first.marks.empty())
            order << QStringLiteral("marks"); // written only when the scene has some
        QCOMPARE(topLevelKeys(text1), order);
    }

    void constructedSceneRoundTrips_data()
    {
        QTest::addColumn<Scene>("scene");
        QTest::newRow("defaultScene") << defaultScene();
        QTest::newRow("every setting, awkward doubles and text") << everySettingScene();
        QTest::newRow("drawn field, degenerate strokes") << drawnScene();
    }

    void constructedSceneRoundTrips()
    {
        QFETCH(Scene, scene);
        const std::string text1 = serializeScene(scene);
        Scene parsed;
        try {
            parsed = parseScene(text1);
        } catch (const SceneError &e) {
            QFAIL(qPrintable(QStringLiteral("the serializer wrote what the parser refuses: ") +
                             QString::fromStdString(e.what()) + QStringLiteral("\n") +
                             QString::fromStdString(text1)));
        }
        const std::string difference = testing::sceneDifference(scene, parsed);
        QVERIFY2(difference.empty(), difference.c_str());
        QVERIFY2(serializeScene(parsed) == text1, "the second serialization differs from the first");
    }

    void arenstorfDigitsSurvive()
    {
        const Scene loaded = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("10-arenstorf.json")).toStdString());
        const Scene again = parseScene(serializeScene(loaded));
        // The literals of Hairer, Nørsett & Wanner, rounded to the nearest double by the compiler.
        const double seed = -2.00158510637908252240537862224;
        const double t1 = 17.0652165601579625588917206249;
        for (const Scene *s : {&loaded, &again}) {
            QVERIFY2(s->seeds.size() == 1 && s->seeds[0].size() == 4,
                     qPrintable(QStringLiteral("seeds: %1").arg(s->seeds.size())));
            QVERIFY2(bits(s->seeds[0][3]) == bits(seed),
                     (testing::exactText(s->seeds[0][3]) + " vs " + testing::exactText(seed)).c_str());
            QVERIFY2(bits(s->seeds[0][0]) == bits(0.994), testing::exactText(s->seeds[0][0]).c_str());
            QVERIFY2(bits(s->time.t1) == bits(t1), (testing::exactText(s->time.t1) + " vs " + testing::exactText(t1)).c_str());
        }
    }

    void negativeZeroAndDenormalsSurvive()
    {
        const Scene s = parseScene(serializeScene(everySettingScene()));
        QVERIFY2(std::signbit(s.seeds[0][0]) && s.seeds[0][0] == 0, testing::exactText(s.seeds[0][0]).c_str());
        QVERIFY2(bits(s.seeds[0][1]) == 1, testing::exactText(s.seeds[0][1]).c_str());
        QVERIFY2(s.seeds[1][0] == std::numeric_limits<double>::max(), testing::exactText(s.seeds[1][0]).c_str());
    }

    void typedFieldKeysInTheDocumentedOrder_data()
    {
        QTest::addColumn<bool>("withRanges");
        QTest::addColumn<bool>("withExact");
        QTest::addColumn<QStringList>("keys");
        const QStringList head{"kind", "variables", "rhs", "parameters"};
        QTest::newRow("no ranges: written as before") << false << false << head;
        QTest::newRow("ranges") << true << false << (head + QStringList{"ranges"});
        QTest::newRow("ranges and exact") << true << true << (head + QStringList{"ranges", "exact"});
        QTest::newRow("exact only") << false << true << (head + QStringList{"exact"});
    }

    /// The typed field's keys in the guide's order; "ranges" only when a slider's range was chosen,
    /// so that a file of a build without ranges is written as that build wrote it.
    void typedFieldKeysInTheDocumentedOrder()
    {
        QFETCH(bool, withRanges);
        QFETCH(bool, withExact);
        QFETCH(QStringList, keys);
        Scene scene = defaultScene();
        ExpressionDef e;
        e.rhs = {"-w*y", "w*x"};
        e.parameters = {{"w", 2}, {"a", -1}};
        if (withRanges)
            e.ranges = {{"w", {0, 4}}, {"a", {-2, 0}}};
        if (withExact)
            e.exact = {"x0*cos(w*(t-t0)) - y0*sin(w*(t-t0))", "x0*sin(w*(t-t0)) + y0*cos(w*(t-t0))"};
        scene.field = e;
        const std::string text = serializeScene(scene);
        QCOMPARE(fieldKeys(text), keys);
        const Scene parsed = parseScene(text);
        const auto &ranges = std::get<ExpressionDef>(parsed.field).ranges;
        QCOMPARE(ranges.size(), withRanges ? std::size_t(2) : std::size_t(0));
        if (withRanges) {
            QCOMPARE(ranges.at("w")[1], 4.0);
            QCOMPARE(ranges.at("a")[0], -2.0);
        }
    }

    void lessonTextsWrittenOnlyWhenSet_data()
    {
        QTest::addColumn<QString>("whatToDo");
        QTest::addColumn<QString>("whatToLookFor");
        QTest::addColumn<QStringList>("keys");
        const QString head = QStringLiteral("fieldlab,title,description");
        const QString tail = QStringLiteral("field,view,seeds,time,integrators,show");
        QTest::newRow("neither") << QString() << QString() << (head + "," + tail).split(',');
        QTest::newRow("what to do only") << QStringLiteral("Drag the seed.") << QString()
                                         << (head + ",what_to_do," + tail).split(',');
        QTest::newRow("what to look for only") << QString() << QStringLiteral("It spirals out.")
                                               << (head + ",what_to_look_for," + tail).split(',');
        QTest::newRow("both") << QStringLiteral("Drag the seed.") << QStringLiteral("It spirals out.")
                              << (head + ",what_to_do,what_to_look_for," + tail).split(',');
    }

    /// A scene without lesson texts is written without their keys: builds that do not know
    /// them refuse unknown keys, and still read it.
    void lessonTextsWrittenOnlyWhenSet()
    {
        QFETCH(QString, whatToDo);
        QFETCH(QString, whatToLookFor);
        QFETCH(QStringList, keys);
        Scene scene = defaultScene();
        scene.whatToDo = whatToDo.toStdString();
        scene.whatToLookFor = whatToLookFor.toStdString();
        const std::string text = serializeScene(scene);
        QCOMPARE(topLevelKeys(text), keys);
        const Scene parsed = parseScene(text);
        QCOMPARE(QString::fromStdString(parsed.whatToDo), whatToDo);
        QCOMPARE(QString::fromStdString(parsed.whatToLookFor), whatToLookFor);
    }

    void marksWrittenOnlyWhenSet_data()
    {
        QTest::addColumn<int>("count");
        QTest::addColumn<bool>("labelled");
        QTest::newRow("none: no key") << 0 << true;
        QTest::newRow("one with a label") << 1 << true;
        QTest::newRow("three without labels") << 3 << false;
    }

    /// "marks" appears only when the scene has some, after "show"; each survives bit for bit, and
    /// a mark without a label is written without the key.
    void marksWrittenOnlyWhenSet()
    {
        QFETCH(int, count);
        QFETCH(bool, labelled);
        Scene scene = defaultScene();
        for (int i = 0; i < count; ++i)
            scene.marks.push_back({{0.1 * i - 1.0 / 3, -0.012277471 * i}, labelled ? "Moon" : ""});
        const std::string text = serializeScene(scene);
        QStringList keys = QStringLiteral("fieldlab,title,description,field,view,seeds,time,integrators,show").split(',');
        if (count > 0)
            keys << QStringLiteral("marks");
        QCOMPARE(topLevelKeys(text), keys);
        QCOMPARE(text.find("\"label\"") != std::string::npos, count > 0 && labelled);
        const Scene parsed = parseScene(text);
        const std::string diff = testing::sceneDifference(scene, parsed);
        QVERIFY2(diff.empty(), diff.c_str());
    }

    void oneDimensionalSceneWithoutAViewRoundTrips_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::newRow("typed") << QByteArray(R"({"fieldlab": 1, "field": {"kind": "expression", "variables": ["x"], "rhs": ["-k*x"],
            "parameters": {"k": 2}}, "seeds": [[1]], "integrators": [{"method": "rk4", "h": 0.1}]})");
        QTest::newRow("preset") << QByteArray(R"({"fieldlab": 1, "field": {"kind": "preset", "name": "decay"}, "seeds": [[1]]})");
    }

    void oneDimensionalSceneWithoutAViewRoundTrips()
    {
        // A fuzz finding (issue 6, fuzz_scene): a 1-D scene without "view" loaded with the default
        // axes [0, 1]; the renderer read component 1 of a 1-D state (past the end of the last one)
        // and the saved scene, axes [0, 1], was refused on reload ("view.axes[1]: must be a
        // component index from 0 to 0"). Its axes are [0, 0], and it loads again as saved.
        QFETCH(QByteArray, text);
        const Scene scene = parseScene(text.toStdString());
        QCOMPARE(scene.view.axes[0], 0);
        QCOMPARE(scene.view.axes[1], 0);
        const std::string saved = serializeScene(scene);
        Scene again;
        try {
            again = parseScene(saved);
        } catch (const SceneError &e) {
            QFAIL(e.what());
        }
        QCOMPARE(serializeScene(again), saved);
    }

    void viewAspectWrittenOnlyWhenSet_data()
    {
        QTest::addColumn<int>("aspect"); // a ViewAspect
        QTest::addColumn<QString>("written"); // the value of "view.aspect", "" for no key
        QTest::newRow("not said") << int(ViewAspect::Auto) << QString();
        QTest::newRow("equal") << int(ViewAspect::Equal) << QStringLiteral("equal");
        QTest::newRow("free") << int(ViewAspect::Free) << QStringLiteral("free");
    }

    /// An old scene (no "aspect") is written as before; a said aspect is written and read back.
    void viewAspectWrittenOnlyWhenSet()
    {
        QFETCH(int, aspect);
        QFETCH(QString, written);
        Scene scene = defaultScene();
        scene.view.aspect = ViewAspect(aspect);
        const std::string text = serializeScene(scene);
        const QJsonObject view = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object()["view"].toObject();
        QCOMPARE(view.contains("aspect"), !written.isEmpty());
        QCOMPARE(view["aspect"].toString(), written);
        const QStringList keys = view.keys();
        QCOMPARE(keys.size(), written.isEmpty() ? 4 : 5);
        QCOMPARE(int(parseScene(text).view.aspect), aspect);
    }

    void framesWrittenOnlyWhenGeometric_data()
    {
        QTest::addColumn<bool>("geometric");
        QTest::addColumn<QStringList>("keys"); // of "time", in the written order
        QTest::newRow("uniform: written as before") << false << QStringList{"t0", "t1", "frame"};
        QTest::newRow("geometric") << true << QStringList{"t0", "t1", "frames", "first_frame", "frame_count"};
    }

    /// A uniform scene is written as scenes were before geometric frames; geometric ones are
    /// written with their keys and read back.
    void framesWrittenOnlyWhenGeometric()
    {
        QFETCH(bool, geometric);
        QFETCH(QStringList, keys);
        Scene scene = defaultScene();
        if (geometric) {
            scene.time.frames = FrameSpacing::Geometric;
            scene.time.firstFrame = 1e-3;
            scene.time.frameCount = 120;
        }
        const std::string text = serializeScene(scene);
        // The keys of the "time" object (it holds no nested object), in the order written.
        const QString all = QString::fromStdString(text);
        const qsizetype at = all.indexOf(QStringLiteral("\"time\""));
        QVERIFY(at >= 0);
        const qsizetype open = all.indexOf('{', at);
        const QString time = all.mid(open + 1, all.indexOf('}', open) - open - 1);
        QStringList written;
        QRegularExpressionMatchIterator it = QRegularExpression(QStringLiteral("\"(\\w+)\"\\s*:")).globalMatch(time);
        while (it.hasNext())
            written.append(it.next().captured(1));
        QCOMPARE(written, keys);
        const Scene back = parseScene(text);
        QCOMPARE(int(back.time.frames), int(scene.time.frames));
        QCOMPARE(back.time.firstFrame, scene.time.firstFrame);
        QCOMPARE(back.time.frameCount, scene.time.frameCount);
        QCOMPARE(serializeScene(back), text);
    }

    void equalScalesByScene_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<bool>("equal");
        const auto scene = [](const char *field, const char *view) {
            return QByteArray(R"({"fieldlab": 1, "field": )") + field + R"(, "view": )" + view + "}";
        };
        const char *rotation = R"({"kind": "preset", "name": "rotation"})";
        const char *drift = R"({"kind": "preset", "name": "stiff-drift"})";
        QTest::newRow("a plane field: equal") << scene(rotation, "{}") << true;
        QTest::newRow("a plane field, said free") << scene(rotation, R"({"aspect": "free"})") << false;
        QTest::newRow("a log axis: free") << scene(rotation, R"({"x": [0.1, 10], "log": [true, false]})") << false;
        QTest::newRow("a log y axis: free") << scene(rotation, R"({"y": [0.1, 10], "log": [false, true]})") << false;
        QTest::newRow("t on an axis (x' = 1, a preset): free") << scene(drift, "{}") << false;
        QTest::newRow("t on an axis, said equal") << scene(drift, R"({"aspect": "equal"})") << true;
        QTest::newRow("t on the y axis (typed y' = 1): free")
            << scene(R"({"kind": "expression", "rhs": ["-x", " 1 "]})", "{}") << false;
        QTest::newRow("a typed rate 1 + x is no clock")
            << scene(R"({"kind": "expression", "rhs": ["1 + x", "-y"]})", "{}") << true;
        QTest::newRow("a 1-D field, x against itself: free")
            << scene(R"({"kind": "preset", "name": "decay"})", "{}") << false;
        QTest::newRow("two positions of a 4-D field: equal")
            << scene(R"({"kind": "preset", "name": "arenstorf"})", R"({"axes": [0, 1]})") << true;
        QTest::newRow("particles: equal") << scene(R"({"kind": "particles", "particles": [{"x": [0, 0]}]})", "{}") << true;
        QTest::newRow("particles, said equal")
            << scene(R"({"kind": "particles", "particles": [{"x": [0, 0]}]})", R"({"aspect": "equal"})") << true;
        // The gallery: Robertson's log axes (lessons 11 and 24), the clocks of the drift lessons
        // (3 and 23) and the lessons that say "free" (θ against ω; x against a y a thousand times
        // larger) are free, the rest equal.
        const QStringList free = {"02-decay-stability.json", "03-stiff-drift.json", "06-pendulum.json",
                                  "08-van-der-pol-stiff.json", "11-robertson.json", "16-discontinuous.json",
                                  "22-leapfrog-energy.json", "23-adams-start.json", "24-robertson-bdf.json"};
        for (const QString &f : galleryFiles()) {
            QFile in(QDir(scenesDir()).filePath(f));
            QVERIFY(in.open(QIODevice::ReadOnly));
            QTest::newRow(qPrintable(QStringLiteral("gallery ") + f)) << in.readAll() << !free.contains(f);
        }
    }

    void equalScalesByScene()
    {
        QFETCH(QByteArray, text);
        QFETCH(bool, equal);
        QCOMPARE(equalScales(parseScene(text.toStdString())), equal);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSceneRoundTrip)
#include "test_scene_roundtrip.moc"
