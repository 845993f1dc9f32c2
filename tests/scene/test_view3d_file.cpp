// The scene key view.3d: {"axes": [i, j, k], "camera": [yaw, pitch, distance]} is read, written
// back as read, refused with a message naming the key and the reason, and absent from the file of a
// scene without it (which saves as before).

#include "fieldlab/scene_file.h"

#include <QTest>

#include <string>

namespace fieldlab {

namespace {

/// A Lorenz scene (an expression field of three components) with the given "view" object.
std::string lorenz(const std::string &view)
{
    return R"j({"fieldlab": 1, "field": {"kind": "expression", "variables": ["x", "y", "z"],
               "rhs": ["10*(y - x)", "x*(28 - z) - y", "x*y - 8/3*z"], "parameters": {}},
               "view": )j" + view + R"j(, "seeds": [[1, 1, 1]]})j";
}

/// A 3-D particle scene (one ball under gravity) with the given "view" object; dimension 2 or 3.
std::string ball(const std::string &view, int dimension = 3)
{
    const std::string vector = dimension == 3 ? "[0, 1, 0]" : "[0, 1]";
    return R"j({"fieldlab": 1, "field": {"kind": "particles", "dimension": )j" + std::to_string(dimension) +
           R"j(, "particles": [{"x": )j" + vector + R"j(, "v": )j" + vector +
           R"j(, "mass": 1}], "effects": [{"type": "gravity", "g": )j" + (dimension == 3 ? "[0, -9.81, 0]" : "[0, -9.81]") +
           R"j(}]}, "view": )j" + view + R"j(, "seeds": []})j";
}

} // namespace

class TestView3dFile : public QObject {
    Q_OBJECT

private slots:
    void readsWhatItWrites_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<QList<double>>("expected"); ///< i, j, k, yaw, pitch, distance
        QTest::newRow("axes and camera") << R"({"3d": {"axes": [2, 0, 1], "camera": [30, -45.5, 4]}})"
                                         << QList<double>{2, 0, 1, 30, -45.5, 4};
        QTest::newRow("axes only: the default camera") << R"({"3d": {"axes": [0, 1, 2]}})"
                                                       << QList<double>{0, 1, 2, -35, 20, 3};
        QTest::newRow("empty: the default axes and camera") << R"({"3d": {}})" << QList<double>{0, 1, 2, -35, 20, 3};
        QTest::newRow("limits: pitch ±90, yaw ±360, distance 100")
            << R"({"3d": {"camera": [-360, 90, 100]}})" << QList<double>{0, 1, 2, -360, 90, 100};
    }
    void readsWhatItWrites()
    {
        QFETCH(QString, view);
        QFETCH(QList<double>, expected);
        const Scene scene = parseScene(lorenz(view.toStdString()));
        QVERIFY(scene.view.view3d.has_value());
        QVERIFY(view3dActive(scene));
        const View3dDef &v = *scene.view.view3d;
        QCOMPARE(v.axes[0], int(expected[0]));
        QCOMPARE(v.axes[1], int(expected[1]));
        QCOMPARE(v.axes[2], int(expected[2]));
        QCOMPARE(v.yaw, expected[3]);
        QCOMPARE(v.pitch, expected[4]);
        QCOMPARE(v.distance, expected[5]);
        const std::string text = serializeScene(scene);
        QVERIFY(text.find("\"3d\"") != std::string::npos);
        const Scene again = parseScene(text);
        QVERIFY(again.view.view3d == scene.view.view3d);
        QCOMPARE(serializeScene(again), text);
    }

    void theProjectionIsWrittenOnlyWhenSet_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<bool>("set");
        QTest::addColumn<bool>("orthographic");
        QTest::newRow("not said: perspective, not written") << R"({"3d": {"axes": [0, 1, 2]}})" << false << false;
        QTest::newRow("perspective, said") << R"({"3d": {"projection": "perspective"}})" << true << false;
        QTest::newRow("orthographic") << R"({"3d": {"camera": [10, 20, 4], "projection": "orthographic"}})" << true << true;
    }
    void theProjectionIsWrittenOnlyWhenSet()
    {
        QFETCH(QString, view);
        QFETCH(bool, set);
        QFETCH(bool, orthographic);
        const Scene scene = parseScene(lorenz(view.toStdString()));
        QCOMPARE(scene.view.view3d->projection.has_value(), set);
        QCOMPARE(scene.view.view3d->orthographic(), orthographic);
        const std::string text = serializeScene(scene);
        QCOMPARE(text.find("\"projection\"") != std::string::npos, set);
        QCOMPARE(text.find("orthographic") != std::string::npos, orthographic);
        const Scene again = parseScene(text);
        QVERIFY(again.view.view3d == scene.view.view3d);
        QCOMPARE(serializeScene(again), text);
    }

    void aParticleSceneIn3dHasPositionAxes()
    {
        // y up: box axes i, j, k are the positions' x, z, y.
        const Scene scene = parseScene(ball(R"({"3d": {"axes": [0, 2, 1], "camera": [-30, 15, 3]}})"));
        QVERIFY(view3dActive(scene));
        QCOMPARE(scene.view.view3d->axes, (std::array<int, 3>{0, 2, 1}));
        const std::string text = serializeScene(scene);
        QCOMPARE(serializeScene(parseScene(text)), text);
        // Without the key the 3-D particle scene is drawn in its plane, as before.
        QVERIFY(!view3dActive(parseScene(ball(R"({"axes": [0, 1]})"))));
    }

    void aSceneWithoutItSavesAsBefore()
    {
        const Scene scene = parseScene(lorenz(R"({"axes": [0, 2]})"));
        QVERIFY(!scene.view.view3d.has_value());
        QVERIFY(!view3dActive(scene));
        const std::string text = serializeScene(scene);
        QVERIFY(text.find("3d") == std::string::npos);
        QCOMPARE(serializeScene(parseScene(text)), text);
    }

    void refusals_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("reason"); ///< a part of the message
        auto row = [](const char *name, const std::string &text, const char *path, const char *reason) {
            QTest::newRow(name) << QString::fromStdString(text) << path << reason;
        };
        row("an axis past the dimension", lorenz(R"({"3d": {"axes": [0, 1, 3]}})"), "view.3d.axes[2]",
            "must be a component index from 0 to 2");
        row("a negative axis", lorenz(R"({"3d": {"axes": [-1, 1, 2]}})"), "view.3d.axes[0]", "from 0 to 2");
        row("a fractional axis", lorenz(R"({"3d": {"axes": [0, 1.5, 2]}})"), "view.3d.axes[1]", "from 0 to 2");
        row("a repeated axis", lorenz(R"({"3d": {"axes": [0, 2, 2]}})"), "view.3d.axes[2]",
            "repeats component 2: the three axes must be different");
        row("two axes", lorenz(R"({"3d": {"axes": [0, 1]}})"), "view.3d.axes", "must be three component indices");
        // JSON has no NaN or infinity: past the largest double the parser stops, naming the number.
        row("a non-finite yaw", lorenz(R"({"3d": {"camera": [1e999, 20, 3]}})"), "", "number overflow parsing '1e999'");
        row("a null pitch", lorenz(R"({"3d": {"camera": [0, null, 3]}})"), "view.3d.camera[1]",
            "must be a number, not null");
        row("a camera of two numbers", lorenz(R"({"3d": {"camera": [0, 20]}})"), "view.3d.camera",
            "must be [yaw, pitch, distance]");
        row("a pitch past 90°", lorenz(R"({"3d": {"camera": [0, 91, 3]}})"), "view.3d.camera",
            "pitch 91 is outside [-90, 90] degrees");
        row("a yaw past 360°", lorenz(R"({"3d": {"camera": [400, 0, 3]}})"), "view.3d.camera",
            "yaw 400 is outside [-360, 360] degrees");
        row("the eye inside the box's sphere", lorenz(R"({"3d": {"camera": [0, 0, 1]}})"), "view.3d.camera",
            "distance 1 is outside (1, 100]");
        row("a string for the camera", lorenz(R"({"3d": {"camera": "front"}})"), "view.3d.camera", "must be an array");
        row("an unknown key", lorenz(R"({"3d": {"axes": [0, 1, 2], "zoom": 2}})"), "view.3d.zoom", "unknown key");
        row("not an object", lorenz(R"({"3d": [0, 1, 2]})"), "view.3d", "must be an object");
        row("a bad projection", lorenz(R"({"3d": {"projection": "fisheye"}})"), "view.3d.projection",
            "must be 'perspective' or 'orthographic'");
        row("a projection not a string", lorenz(R"({"3d": {"projection": 1}})"), "view.3d.projection", "must be a string");
        row("a 2-D particle scene", ball(R"({"3d": {}})", 2), "view.3d", "needs a 3-D particle scene");
        row("a particle axis past z", ball(R"({"3d": {"axes": [0, 3, 1]}})"), "view.3d.axes[1]",
            "must be a component index from 0 to 2");
        row("a plane field", R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"}, "view": {"3d": {}}})",
            "view.3d", "needs a field of three or more components (this one has 2)");
    }
    void refusals()
    {
        QFETCH(QString, text);
        QFETCH(QString, path);
        QFETCH(QString, reason);
        try {
            parseScene(text.toStdString());
            QFAIL("accepted");
        } catch (const SceneError &e) {
            QCOMPARE(QString::fromStdString(e.path()), path);
            QVERIFY2(QString::fromStdString(e.reason()).contains(reason), e.what());
        }
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestView3dFile)
#include "test_view3d_file.moc"
