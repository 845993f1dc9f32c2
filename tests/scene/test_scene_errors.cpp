// Bad scene files: each is refused with a SceneError whose message names the JSON path and says
// why ("integrators[2].h: must be a positive number"), and nothing else is ever thrown.

#include "fieldlab/scene_file.h"
#include "step_modes.h"

#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QTest>

#include <string>

Q_DECLARE_METATYPE(fieldlab::SceneLimits)

namespace fieldlab {

namespace {

/// A valid scene (the rotation preset) with `extra` members added at the top level.
QByteArray preset(const QByteArray &extra = {})
{
    QByteArray text = R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"})";
    if (!extra.isEmpty())
        text += ", " + extra;
    return text + "}";
}

/// A scene with the given field object and `extra` members.
QByteArray withField(const QByteArray &field, const QByteArray &extra = {})
{
    QByteArray text = R"({"fieldlab": 1, "field": )" + field;
    if (!extra.isEmpty())
        text += ", " + extra;
    return text + "}";
}

/// A scene racing the given integrator objects (comma-separated).
QByteArray withIntegrators(const QByteArray &list) { return preset(R"("integrators": [)" + list + "]"); }

/// `levels` nested arrays around `inner`.
QByteArray nested(int levels, const QByteArray &inner = {})
{
    return QByteArray(levels, '[') + inner + QByteArray(levels, ']');
}

SceneLimits limits(std::size_t SceneLimits::*bound, std::size_t value)
{
    SceneLimits l;
    l.*bound = value;
    return l;
}

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

/// What parseScene did with text: "ok", "SceneError: …", or a description of anything else thrown.
struct Outcome {
    bool parsed = false;
    bool sceneError = false;
    std::string message;
    Scene scene;
};

Outcome attempt(const std::string &text, const SceneLimits &l = {})
{
    Outcome o;
    try {
        o.scene = parseScene(text, l);
        o.parsed = true;
    } catch (const SceneError &e) {
        o.sceneError = true;
        o.message = e.what();
    } catch (const std::exception &e) {
        o.message = std::string("not a SceneError but ") + typeid(e).name() + ": " + e.what();
    } catch (...) {
        o.message = "not a SceneError but an exception of unknown type";
    }
    return o;
}

} // namespace

// moc reads only this declaration: the slot bodies below hold raw strings it cannot skip.
class TestSceneErrors : public QObject {
    Q_OBJECT

private slots:
    void refused_data();
    void refused();
    void errorCarriesPathAndReason();
    void invalidUtf8IsRefused();
    void everyPrefixIsRefusedCleanly_data();
    void everyPrefixIsRefusedCleanly();
    void mutationsAreRefusedCleanly();
    void stepModeFollowsTheOneRule_data();
    void stepModeFollowsTheOneRule();
};

void TestSceneErrors::refused_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<SceneLimits>("bounds");
    QTest::addColumn<QString>("message");
    const SceneLimits d; // the defaults

    // --- Not JSON at all --------------------------------------------------------------------
    QTest::newRow("not JSON: line and column of the bad token")
        << QByteArray("{\"fieldlab\": 1,\n  \"title\": oops}") << d
        << "not valid JSON, line 2, column 12: syntax error while parsing value - invalid literal; last read: "
           "'\"title\": o'";
    QTest::newRow("truncated JSON: the column is the end of the text")
        << QByteArray(R"({"fieldlab": 1, "field": {"kind": "pre)") << d
        << "not valid JSON, line 1, column 39: syntax error while parsing value - invalid string: missing "
           "closing quote; last read: '\"pre'";
    QTest::newRow("truncated after a member")
        << QByteArray("{\"fieldlab\": 1,\n\n") << d
        << "not valid JSON, line 3, column 1: syntax error while parsing object key - unexpected end of input; "
           "expected string literal";
    QTest::newRow("empty text") << QByteArray() << d
                                << "not valid JSON, line 1, column 1: syntax error while parsing value - "
                                   "unexpected end of input; expected '[', '{', or a literal";
    QTest::newRow("trailing comma") << QByteArray(R"({"fieldlab": 1,})") << d
                                    << "not valid JSON, line 1, column 16: syntax error while parsing object "
                                       "key - unexpected '}'; expected string literal";
    QTest::newRow("number beyond a double") << preset(R"("seeds": [[1e999, 0]])") << d
                                            << "not valid JSON: number overflow parsing '1e999'";
    QTest::newRow("negative number beyond a double") << preset(R"("time": {"t0": -1e400})") << d
                                                     << "not valid JSON: number overflow parsing '-1e400'";

    // --- The document and its version ------------------------------------------------------
    QTest::newRow("top level an array") << QByteArray("[1, 2]") << d
                                        << "(document): must be an object, not an array";
    QTest::newRow("top level a string") << QByteArray(R"("scene")") << d
                                        << "(document): must be an object, not a string";
    QTest::newRow("missing fieldlab") << QByteArray(R"({"title": "x"})") << d
                                      << "fieldlab: is missing: not a FieldLab scene (expected \"fieldlab\": 1)";
    QTest::newRow("version 2") << QByteArray(R"({"fieldlab": 2})") << d
                               << "fieldlab: format version 2 is not supported (this FieldLab reads version 1)";
    QTest::newRow("version 0") << QByteArray(R"({"fieldlab": 0})") << d
                               << "fieldlab: format version 0 is not supported (this FieldLab reads version 1)";
    QTest::newRow("version 2^64 - 1 is not -1")
        << QByteArray(R"({"fieldlab": 18446744073709551615})") << d
        << "fieldlab: format version 18446744073709551615 is not supported (this FieldLab reads version 1)";
    QTest::newRow("version a string") << QByteArray(R"({"fieldlab": "1"})") << d
                                      << "fieldlab: must be the format version, a whole number";
    QTest::newRow("version 1.0") << QByteArray(R"({"fieldlab": 1.0})") << d
                                 << "fieldlab: must be the format version, a whole number";
    QTest::newRow("unknown top-level key") << preset(R"("titel": "typo")") << d << "titel: unknown key";
    QTest::newRow("field missing") << QByteArray(R"({"fieldlab": 1, "title": "t"})") << d << "field: is missing";
    QTest::newRow("title not a string") << preset(R"("title": 3)") << d << "title: must be a string, not a number";
    QTest::newRow("what_to_do not a string") << preset(R"("what_to_do": ["drag"])") << d
                                             << "what_to_do: must be a string, not an array";
    QTest::newRow("what_to_look_for not a string") << preset(R"("what_to_look_for": true)") << d
                                                   << "what_to_look_for: must be a string, not a boolean";

    // --- Fields --------------------------------------------------------------------------------
    QTest::newRow("field an array") << withField("[]") << d << "field: must be an object, not an array";
    QTest::newRow("field kind missing") << withField(R"({"name": "rotation"})") << d << "field.kind: is missing";
    QTest::newRow("unknown field kind")
        << withField(R"({"kind": "vortex"})") << d
        << "field.kind: unknown field kind 'vortex' (preset, expression, drawn or particles)";
    QTest::newRow("unknown preset") << withField(R"({"kind": "preset", "name": "vortex"})") << d
                                    << "field.name: unknown preset 'vortex'";
    QTest::newRow("unknown preset parameter")
        << withField(R"({"kind": "preset", "name": "van-der-pol", "parameters": {"q": 1}})") << d
        << "field.parameters.q: is not a parameter of preset 'van-der-pol'";
    QTest::newRow("preset parameter a string")
        << withField(R"({"kind": "preset", "name": "van-der-pol", "parameters": {"mu": "big"}})") << d
        << "field.parameters.mu: must be a number, not a string";
    QTest::newRow("unknown key in a preset field")
        << withField(R"({"kind": "preset", "name": "rotation", "mu": 1})") << d << "field.mu: unknown key";
    {
        QByteArray many = R"({"kind": "expression", "rhs": ["x", "y"], "parameters": {)";
        for (int i = 0; i < 257; ++i)
            many += (i ? ", " : "") + QByteArray("\"p") + QByteArray::number(i) + "\": 1";
        QTest::newRow("257 parameters") << withField(many + "}}") << d
                                        << "field.parameters: has more than 256 parameters";
    }
    QTest::newRow("expression: unknown variable")
        << withField(R"({"kind": "expression", "rhs": ["-y", "x + z"]})") << d
        << "field.rhs[1]: unknown variable 'z' at 4";
    QTest::newRow("expression: syntax error")
        << withField(R"({"kind": "expression", "rhs": ["x * * y", "x"]})") << d
        << "field.rhs[0]: unexpected operator '*' at 4";
    QTest::newRow("expression: unknown function")
        << withField(R"j({"kind": "expression", "rhs": ["-y", "foo(x)"]})j") << d
        << "field.rhs[1]: unknown function 'foo' at 0";
    QTest::newRow("expression: two values in one component")
        << withField(R"({"kind": "expression", "rhs": ["x, y", "x"]})") << d
        << "field.rhs[0]: has a comma at the top level: one value per component";
    QTest::newRow("expression: empty component")
        << withField(R"({"kind": "expression", "rhs": ["-y", "  "]})") << d << "field.rhs[1]: is empty";
    QTest::newRow("expression: components differ from variables")
        << withField(R"({"kind": "expression", "rhs": ["-y"]})") << d
        << "field: the field has 1 components for 2 variables";
    QTest::newRow("expression: a variable twice")
        << withField(R"({"kind": "expression", "variables": ["x", "x"], "rhs": ["1", "1"]})") << d
        << "field: variable name 'x' is used twice (or is 't')";
    QTest::newRow("expression: rhs missing") << withField(R"({"kind": "expression"})") << d
                                             << "field.rhs: is missing";
    QTest::newRow("expression: rhs not strings")
        << withField(R"({"kind": "expression", "rhs": ["-y", 1]})") << d
        << "field.rhs[1]: must be a string, not a number";
    QTest::newRow("expression: component too long")
        << withField(R"({"kind": "expression", "rhs": [")" + QByteArray(4097, 'x') + R"(", "y"]})") << d
        << "field.rhs[0]: is 4097 characters long (at most 4096)";
    QTest::newRow("bad exact expression")
        << withField(R"({"kind": "expression", "rhs": ["-y", "x"], "exact": ["x0*cos(t) + w", "y0"]})") << d
        << "field.exact[0]: unknown variable 'w' at 12";
    QTest::newRow("exact of the wrong size")
        << withField(R"({"kind": "expression", "rhs": ["-y", "x"], "exact": ["x0"]})") << d
        << "field: the exact solution has 1 components for 2 variables";
    // Slider ranges (issue 15): a parameter's, finite, min below max, around its value (refused,
    // not clamped: which of the two the writer meant is theirs to say).
    {
        const QByteArray head = R"({"kind": "expression", "rhs": ["-k*y", "x"], "parameters": {"k": 3}, "ranges": )";
        QTest::newRow("ranges: of no parameter") << withField(head + R"({"q": [0, 1]}})") << d
                                                 << "field.ranges.q: is not a parameter of the field";
        QTest::newRow("ranges: min above max") << withField(head + R"({"k": [4, 1]}})") << d
                                               << "field.ranges.k: min must be below max";
        QTest::newRow("ranges: min equal to max") << withField(head + R"({"k": [3, 3]}})") << d
                                                  << "field.ranges.k: min must be below max";
        QTest::newRow("ranges: one number") << withField(head + R"({"k": [0]}})") << d
                                            << "field.ranges.k: must be [min, max]";
        QTest::newRow("ranges: three numbers") << withField(head + R"({"k": [0, 1, 2]}})") << d
                                               << "field.ranges.k: has 3 numbers (at most 2)";
        QTest::newRow("ranges: not a number") << withField(head + R"({"k": ["low", 5]}})") << d
                                              << "field.ranges.k[0]: must be a number, not a string";
        QTest::newRow("ranges: value below") << withField(head + R"({"k": [3.5, 10]}})") << d
                                             << "field.ranges.k: must hold the value of k, 3";
        QTest::newRow("ranges: value above") << withField(head + R"({"k": [-1, 2.9999999999999996]}})") << d
                                             << "field.ranges.k: must hold the value of k, 3";
        QTest::newRow("ranges: not an object") << withField(head + R"([0, 1]})") << d
                                               << "field.ranges: must be an object, not an array";
        QTest::newRow("ranges: of a preset")
            << withField(R"({"kind": "preset", "name": "rotation", "ranges": {"omega": [0, 2]}})") << d
            << "field.ranges: unknown key";
    }
    QTest::newRow("drawn: strokes missing") << withField(R"({"kind": "drawn"})") << d << "field.strokes: is missing";
    QTest::newRow("drawn: a point of three numbers")
        << withField(R"({"kind": "drawn", "strokes": [[[0, 0], [1, 2, 3]]]})") << d
        << "field.strokes[0][1]: has 3 numbers (at most 2)";
    QTest::newRow("drawn: a point of one number")
        << withField(R"({"kind": "drawn", "strokes": [[[0]]]})") << d << "field.strokes[0][0]: must be a point [x, y]";
    QTest::newRow("drawn: radius zero")
        << withField(R"({"kind": "drawn", "strokes": [], "radius": 0})") << d
        << "field.radius: must be a positive number";

    // --- Seeds and view --------------------------------------------------------------------------
    QTest::newRow("seed of the wrong dimension") << preset(R"("seeds": [[1, 0], [1, 2, 3]])") << d
                                                 << "seeds[1]: has 3 components, the field has 2";
    QTest::newRow("seed of a 4-D preset with 2 components")
        << withField(R"({"kind": "preset", "name": "arenstorf"})", R"("seeds": [[0.994, 0]])") << d
        << "seeds[0]: has 2 components, the field has 4";
    QTest::newRow("seed with a string") << preset(R"("seeds": [[1, "0"]])") << d
                                        << "seeds[0][1]: must be a number, not a string";
    QTest::newRow("seeds an object") << preset(R"("seeds": {})") << d << "seeds: must be an array, not an object";
    QTest::newRow("view.x reversed") << preset(R"("view": {"x": [2, -2]})") << d << "view.x: min must be below max";
    QTest::newRow("view.y empty range") << preset(R"("view": {"y": [1, 1]})") << d << "view.y: min must be below max";
    QTest::newRow("view.x one number") << preset(R"("view": {"x": [1]})") << d << "view.x: must be [min, max]";
    QTest::newRow("view.axes out of range") << preset(R"("view": {"axes": [0, 2]})") << d
                                            << "view.axes[1]: must be a component index from 0 to 1";
    QTest::newRow("view.axes negative") << preset(R"("view": {"axes": [-1, 1]})") << d
                                        << "view.axes[0]: must be a component index from 0 to 1";
    QTest::newRow("view.axes not whole") << preset(R"("view": {"axes": [0.5, 1]})") << d
                                         << "view.axes[0]: must be a component index from 0 to 1";
    QTest::newRow("log axis with a non-positive range")
        << preset(R"("view": {"log": [true, false]})") << d << "view.x: a log axis needs a positive range";
    QTest::newRow("log y axis from zero") << preset(R"("view": {"y": [0, 1], "log": [false, true]})") << d
                                          << "view.y: a log axis needs a positive range";
    QTest::newRow("view unknown key") << preset(R"("view": {"zoom": 2})") << d << "view.zoom: unknown key";
    QTest::newRow("view.aspect unknown") << preset(R"("view": {"aspect": "square"})") << d
                                         << "view.aspect: must be 'equal' or 'free'";
    QTest::newRow("view.aspect in capitals") << preset(R"("view": {"aspect": "Equal"})") << d
                                             << "view.aspect: must be 'equal' or 'free'";
    QTest::newRow("view.aspect a flag") << preset(R"("view": {"aspect": true})") << d
                                        << "view.aspect: must be a string, not a boolean";
    QTest::newRow("view.aspect equal on a log axis")
        << preset(R"("view": {"x": [0.1, 10], "log": [true, false], "aspect": "equal"})") << d
        << "view.aspect: equal scales need two linear axes (this view has a log axis)";
    QTest::newRow("view.aspect free for particles")
        << withField(R"({"kind": "particles", "particles": [{"x": [0, 0]}]})", R"("view": {"aspect": "free"})") << d
        << "view.aspect: a particle scene is always drawn at equal scales (its axes are space)";

    // --- Time ----------------------------------------------------------------------------------------
    QTest::newRow("time.t1 == t0") << preset(R"("time": {"t0": 1, "t1": 1})") << d << "time.t1: must differ from t0";
    QTest::newRow("time.frame zero") << preset(R"("time": {"frame": 0})") << d << "time.frame: must be a positive number";
    QTest::newRow("time.frame negative") << preset(R"("time": {"frame": -0.04})") << d
                                         << "time.frame: must be a positive number";
    QTest::newRow("too many frames") << preset(R"("time": {"t1": 1e7, "frame": 1})") << d
                                     << "time.frame: gives more than a million frames over the time span";
    QTest::newRow("time.t1 a string") << preset(R"("time": {"t1": "10"})") << d
                                      << "time.t1: must be a number, not a string";
    // The runs the direction makes are checked as integrate() checks them (issue 14).
    QTest::newRow("span overflows") << preset(R"("time": {"t0": -1e308, "t1": 1e308, "frame": 1e303})") << d
                                    << "time.t1: the span t1 − t0 overflows a double (t0 = -1e+308, t1 = 1e+308)";
    QTest::newRow("backward run overflows")
        << preset(R"("time": {"t0": -1.7e308, "t1": -1e308, "frame": 1e303, "direction": "backward"})") << d
        << "time: the run backward from t0 = -1.7e+308 ends at t0 − (t1 − t0) = -inf, which overflows a double";
    QTest::newRow("run both ways overflows")
        << preset(R"("time": {"t0": 1.7e308, "t1": 1e308, "frame": 1e303, "direction": "both"})") << d
        << "time: the run both ways from t0 = 1.7e+308 ends at t0 ± |t1 − t0| = inf, which overflows a double";
    QTest::newRow("frames below the resolution of t")
        << preset(R"("time": {"t0": 1e17, "t1": 1.00000000000001e17, "frame": 1})") << d
        << "time.frame: the interval 1 is too short for times near 1e+17, whose resolution is 16 (at least 64)";
    // Geometric frames (issue 13): each refusal names the key to change.
    const auto geometric = [](const char *keys) {
        return preset(QByteArray(R"("time": {"t1": 1e3, "frames": "geometric", )") + keys + "}");
    };
    QTest::newRow("time.frames unknown") << preset(R"("time": {"frames": "logarithmic"})") << d
                                         << "time.frames: must be 'uniform' or 'geometric'";
    QTest::newRow("time.frames a number") << preset(R"("time": {"frames": 2})") << d
                                          << "time.frames: must be a string, not a number";
    QTest::newRow("geometric without first_frame") << geometric(R"("frame_count": 10)") << d
                                                   << "time.first_frame: is missing";
    QTest::newRow("geometric without frame_count") << geometric(R"("first_frame": 0.001)") << d
                                                   << "time.frame_count: is missing";
    QTest::newRow("geometric with an interval") << geometric(R"("first_frame": 0.001, "frame_count": 10, "frame": 1)") << d
                                                << "time.frame: not with geometric frames: they take time.first_frame and time.frame_count";
    QTest::newRow("frame_count fractional") << geometric(R"("first_frame": 0.001, "frame_count": 10.5)") << d
                                            << "time.frame_count: must be a whole number from 2 to 100000";
    QTest::newRow("frame_count one") << geometric(R"("first_frame": 0.001, "frame_count": 1)") << d
                                     << "time.frame_count: must be a whole number from 2 to 100000";
    QTest::newRow("frame_count too many") << geometric(R"("first_frame": 0.001, "frame_count": 100001)") << d
                                          << "time.frame_count: must be a whole number from 2 to 100000";
    QTest::newRow("frame_count a string") << geometric(R"("first_frame": 0.001, "frame_count": "10")") << d
                                          << "time.frame_count: must be a whole number from 2 to 100000";
    QTest::newRow("first_frame zero") << geometric(R"("first_frame": 0, "frame_count": 10)") << d
                                      << "time.first_frame: must be a positive number";
    QTest::newRow("first_frame past t1") << geometric(R"("first_frame": 2000, "frame_count": 10)") << d
                                         << "time.first_frame: must lie between t0 = 0 and t1 = 1000, got 2000";
    QTest::newRow("first_frame before t0") << geometric(R"("t0": 5, "first_frame": 1, "frame_count": 10)") << d
                                           << "time.first_frame: must lie between t0 = 5 and t1 = 1000, got 1";
    QTest::newRow("geometric from t0 < 0") << geometric(R"("t0": -1, "first_frame": 1, "frame_count": 10)") << d
                                           << "time.t0: geometric frames need t0 ≥ 0 (log t), got -1";
    QTest::newRow("geometric backward in time") << preset(R"("time": {"t0": 10, "t1": 1, "frames": "geometric", "first_frame": 5, "frame_count": 10})") << d
                                                << "time.t1: geometric frames run forward: t1 must exceed t0 = 10";
    QTest::newRow("geometric both ways") << geometric(R"("first_frame": 1, "frame_count": 10, "direction": "both")") << d
                                         << "time.frames: geometric frames run one way, forward: not with time.direction";
    QTest::newRow("geometric frames that round together")
        << preset(R"("time": {"t0": 0, "t1": 1.000001, "frames": "geometric", "first_frame": 1, "frame_count": 100000})") << d
        << "time.frame_count: 100000 geometric frames from the first to t1 are too many: their ratio would be 1 + 1.00001e-11 (at least 1 + 1e-9)";
    QTest::newRow("first_frame with uniform frames") << preset(R"("time": {"first_frame": 1})") << d
                                                     << "time.first_frame: only with \"frames\": \"geometric\" (uniform frames take time.frame)";
    QTest::newRow("frame_count with uniform frames") << preset(R"("time": {"frames": "uniform", "frame_count": 10})") << d
                                                     << "time.frame_count: only with \"frames\": \"geometric\" (uniform frames take time.frame)";

    // --- Integrators ---------------------------------------------------------------------------------
    QTest::newRow("integrators[2].h negative")
        << withIntegrators(R"({"method": "euler", "h": 0.1}, {"method": "rk4", "h": 0.1},
                              {"method": "midpoint", "h": -0.1})")
        << d << "integrators[2].h: must be a positive number";
    QTest::newRow("h missing for a fixed step") << withIntegrators(R"({"method": "euler"})") << d
                                                << "integrators[0].h: is missing: euler is a fixed-step method (or give "
                                                   "\"adaptive\": true to control the step by a tolerance)";
    QTest::newRow("unknown method") << withIntegrators(R"({"method": "rk5", "h": 0.1})") << d
                                    << "integrators[0].method: unknown method 'rk5'";
    QTest::newRow("bad newton mode")
        << withIntegrators(R"({"method": "implicit-euler", "h": 0.1, "newton": "quasi"})") << d
        << "integrators[0].newton: must be 'full' or 'linearized'";
    QTest::newRow("bad colour, five digits") << withIntegrators(R"({"method": "rk4", "h": 0.1, "color": "#12345"})")
                                             << d << "integrators[0].color: must be a colour '#rrggbb'";
    QTest::newRow("bad colour, a name") << withIntegrators(R"({"method": "rk4", "h": 0.1, "color": "red"})") << d
                                        << "integrators[0].color: must be a colour '#rrggbb'";
    QTest::newRow("bad colour, not hex") << withIntegrators(R"({"method": "rk4", "h": 0.1, "color": "#12345g"})")
                                         << d << "integrators[0].color: must be a colour '#rrggbb'";
    QTest::newRow("hmin > hmax")
        << withIntegrators(R"({"method": "dopri5", "adaptive": true, "hmin": 0.1, "hmax": 0.01})") << d
        << "integrators[0].hmin: must not exceed hmax";
    QTest::newRow("rtol below 100 ε")
        << withIntegrators(R"({"method": "dopri5", "adaptive": true, "atol": 1e-300, "rtol": 1e-300})") << d
        << "integrators[0].rtol: 1e-300 is below 100 ε = 2.2e-14 (a double has no more digits; give 0 for a purely "
           "absolute tolerance)";
    QTest::newRow("atol and rtol zero")
        << withIntegrators(R"({"method": "dopri5", "adaptive": true, "atol": 0, "rtol": 0})") << d
        << "integrators[0].atol: atol and rtol cannot both be zero";
    QTest::newRow("atol negative") << withIntegrators(R"({"method": "dopri5", "adaptive": true, "atol": -1e-6})")
                                   << d << "integrators[0].atol: must not be negative";
    QTest::newRow("unknown norm") << withIntegrators(R"({"method": "bs23", "adaptive": true, "norm": "max"})") << d
                                  << "integrators[0].norm: must be 'absolute' or 'mixed'";
    QTest::newRow("radau5 with adaptive false")
        << withIntegrators(R"({"method": "radau5", "adaptive": false})") << d
        << "integrators[0].adaptive: radau5 has no fixed-step mode";
    QTest::newRow("max_steps not whole") << withIntegrators(R"({"method": "rk4", "h": 0.1, "max_steps": 1.5})")
                                         << d << "integrators[0].max_steps: must be a whole number up to 1e9";
    QTest::newRow("unknown expect status")
        << withIntegrators(R"({"method": "rk4", "h": 0.1, "expect": "crash"})") << d
        << "integrators[0].expect: unknown run status 'crash'";
    QTest::newRow("expect cancelled: not a lesson's outcome")
        << withIntegrators(R"({"method": "rk4", "h": 0.1, "expect": "cancelled"})") << d
        << "integrators[0].expect: unknown run status 'cancelled'";
    QTest::newRow("integrator not an object") << withIntegrators("1") << d
                                              << "integrators[0]: must be an object, not a number";
    QTest::newRow("integrator unknown key")
        << withIntegrators(R"({"method": "rk4", "h": 0.1}, {"method": "rk4", "step": 0.1})") << d
        << "integrators[1].step: unknown key";
    QTest::newRow("show flag a number") << preset(R"("show": {"arrows": 1})") << d
                                        << "show.arrows: must be true or false, not a number";

    // --- Bounds --------------------------------------------------------------------------------------
    QTest::newRow("nesting 10000 deep") << preset(R"("title": )" + nested(10000)) << d
                                        << "nesting deeper than 32 levels";
    QTest::newRow("nesting 33 levels around a number") << preset(R"("title": )" + nested(32, "0")) << d
                                                       << "nesting deeper than 32 levels";
    QTest::newRow("nesting 33 levels, the innermost empty") << preset(R"("title": )" + nested(32)) << d
                                                            << "nesting deeper than 32 levels";
    QTest::newRow("nesting 32 levels is allowed (then refused as a title)")
        << preset(R"("title": )" + nested(31)) << d << "title: must be a string, not an array";
    QTest::newRow("nesting limit 1: the field object is level 2")
        << preset() << limits(&SceneLimits::nesting, 1) << "nesting deeper than 1 levels";
    QTest::newRow("too many seeds") << preset(R"("seeds": [[0, 0], [1, 1], [2, 2]])")
                                    << limits(&SceneLimits::seeds, 2) << "seeds: has 3 seeds (at most 2)";
    QTest::newRow("too many integrators")
        << withIntegrators(R"({"method": "euler", "h": 0.1}, {"method": "rk4", "h": 0.1})")
        << limits(&SceneLimits::integrators, 1) << "integrators: has 2 integrators (at most 1)";
    QTest::newRow("too many strokes")
        << withField(R"({"kind": "drawn", "strokes": [[[0, 0], [1, 0]], [[0, 1], [1, 1]]]})")
        << limits(&SceneLimits::strokes, 1) << "field.strokes: has 2 strokes (at most 1)";
    QTest::newRow("too many stroke points in all")
        << withField(R"({"kind": "drawn", "strokes": [[[0, 0], [1, 0]], [[0, 1], [1, 1]]]})")
        << limits(&SceneLimits::strokePoints, 3) << "field.strokes: has more than 3 points in all";
    QTest::newRow("too many points in one stroke")
        << withField(R"({"kind": "drawn", "strokes": [[[0, 0], [1, 0], [2, 0], [3, 0]]]})")
        << limits(&SceneLimits::strokePoints, 3) << "field.strokes[0]: has 4 points (at most 3)";
    QTest::newRow("title too long") << preset(R"("title": "12345678901")") << limits(&SceneLimits::textLength, 10)
                                    << "title: is 11 characters long (at most 10)";
    QTest::newRow("description too long") << preset(R"("description": ")" + QByteArray(10001, 'a') + "\"")
                                          << d << "description: is 10001 characters long (at most 10000)";
    QTest::newRow("what_to_do too long") << preset(R"("what_to_do": ")" + QByteArray(10001, 'a') + "\"")
                                         << d << "what_to_do: is 10001 characters long (at most 10000)";
    QTest::newRow("what_to_look_for too long") << preset(R"("what_to_look_for": ")" + QByteArray(10001, 'a') + "\"")
                                               << d << "what_to_look_for: is 10001 characters long (at most 10000)";
    QTest::newRow("too many variables")
        << withField(R"({"kind": "expression", "variables": ["x", "y"], "rhs": ["-y", "x"]})")
        << limits(&SceneLimits::dimension, 1) << "field.variables: has 2 items (at most 1)";
    QTest::newRow("too many components, default variables")
        << withField(R"({"kind": "expression", "rhs": ["-y", "x"]})") << limits(&SceneLimits::dimension, 1)
        << "field.rhs: has 2 items (at most 1)";
    QTest::newRow("too many seed components")
        << preset(R"("seeds": [[0, 0, 0]])") << limits(&SceneLimits::dimension, 2)
        << "seeds[0]: has 3 numbers (at most 2)";
    // --- Landmarks ------------------------------------------------------------------------
    QTest::newRow("marks not an array") << preset(R"("marks": {"at": [0, 0]})") << d
                                        << "marks: must be an array, not an object";
    QTest::newRow("a mark not an object") << preset(R"("marks": [[0, 0]])") << d
                                          << "marks[0]: must be an object {\"at\": [x, y], \"label\": \"…\"}";
    QTest::newRow("a mark without its point") << preset(R"("marks": [{"at": [0, 0]}, {"label": "Moon"}])") << d
                                              << "marks[1].at: is missing";
    QTest::newRow("a mark at one number") << preset(R"("marks": [{"at": [1]}])") << d
                                          << "marks[0].at: must be a point [x, y] of the drawn axes";
    QTest::newRow("a mark at three numbers") << preset(R"("marks": [{"at": [1, 2, 3]}])") << d
                                             << "marks[0].at: has 3 numbers (at most 2)";
    QTest::newRow("a mark at a text") << preset(R"("marks": [{"at": [1, "y"]}])") << d
                                      << "marks[0].at[1]: must be a number, not a string";
    QTest::newRow("a mark's label a number") << preset(R"("marks": [{"at": [1, 0], "label": 3}])") << d
                                             << "marks[0].label: must be a string, not a number";
    QTest::newRow("a mark's label too long")
        << preset(R"("marks": [{"at": [1, 0], "label": ")" + QByteArray(81, 'a') + "\"}]") << d
        << "marks[0].label: is 81 characters long (at most 80)";
    QTest::newRow("a mark's unknown key") << preset(R"("marks": [{"at": [1, 0], "colour": "red"}])") << d
                                          << "marks[0].colour: unknown key";
    QTest::newRow("too many marks")
        << preset("\"marks\": [" + QByteArray("{\"at\": [0, 0]},").repeated(64) + "{\"at\": [0, 0]}]") << d
        << "marks: has 65 marks (at most 64)";
    QTest::newRow("text longer than the file bound")
        << preset() << limits(&SceneLimits::fileBytes, 40)
        << QStringLiteral("the file is %1 bytes (at most 40)").arg(preset().size());
}

void TestSceneErrors::refused()
{
    QFETCH(QByteArray, text);
    QFETCH(SceneLimits, bounds);
    QFETCH(QString, message);
    const Outcome o = attempt(text.toStdString(), bounds);
    QVERIFY2(!o.parsed, "parsed without an error");
    QVERIFY2(o.sceneError, o.message.c_str());
    QCOMPARE(QString::fromStdString(o.message), message);
}

/// Each method × what the integrator says about its step (issue 15, "the same defaults
/// everywhere"): bs23, dopri5 and radau5 are adaptive unless told "adaptive": false, the others are
/// fixed unless told true; h is the step, or an adaptive run's first try (0: automatic). The table
/// is the course's (step_modes.h), shared with the CLI's suite.
void TestSceneErrors::stepModeFollowsTheOneRule_data()
{
    QTest::addColumn<QByteArray>("integrator");
    QTest::addColumn<QString>("message"); // empty: loads
    QTest::addColumn<bool>("adaptive");
    QTest::addColumn<double>("h");
    for (const testing::StepCase &c : testing::stepCases()) {
        const QString m = QString::fromStdString(c.method);
        QString message;
        switch (c.expect) {
        case testing::StepExpect::Loads:
            break;
        case testing::StepExpect::StepMissing:
            message = QStringLiteral("integrators[0].h: is missing: %1 is a fixed-step method (or give "
                                     "\"adaptive\": true to control the step by a tolerance)")
                          .arg(m);
            break;
        case testing::StepExpect::ToleranceWithoutStep:
            message = QStringLiteral("integrators[0]: %1 is a fixed-step method: give \"h\", or "
                                     "\"adaptive\": true to control the step by the tolerance")
                          .arg(m);
            break;
        case testing::StepExpect::NoFixedMode:
            message = QStringLiteral("integrators[0].adaptive: %1 has no fixed-step mode").arg(m);
            break;
        case testing::StepExpect::FixedWithoutStep:
            message = QStringLiteral("integrators[0].h: is missing: \"adaptive\": false runs %1 at a fixed step").arg(m);
            break;
        case testing::StepExpect::NoAdaptiveMode:
            message = QStringLiteral("integrators[0].adaptive: %1 has no adaptive mode: a multistep method keeps a "
                                     "history of equal steps").arg(m);
            break;
        }
        QTest::newRow(qPrintable(m + QStringLiteral(", ") + QString::fromStdString(c.what)))
            << QByteArray::fromStdString(R"({"method": ")" + c.method + "\"" + c.sceneKeys + "}") << message
            << c.adaptive << c.h;
    }
}

void TestSceneErrors::stepModeFollowsTheOneRule()
{
    QFETCH(QByteArray, integrator);
    QFETCH(QString, message);
    QFETCH(bool, adaptive);
    QFETCH(double, h);
    const Outcome o = attempt(withIntegrators(integrator).toStdString());
    if (!message.isEmpty()) {
        QVERIFY2(!o.parsed, "parsed without an error");
        QVERIFY2(o.sceneError, o.message.c_str());
        QCOMPARE(QString::fromStdString(o.message), message);
        return;
    }
    QVERIFY2(o.parsed, o.message.c_str());
    QCOMPARE(o.scene.integrators.size(), std::size_t(1));
    const SolverDef &s = o.scene.integrators.front().solver;
    QCOMPARE(s.adaptive, adaptive);
    QCOMPARE(s.h, h);
    // What the window writes back says "adaptive", so the file keeps its meaning in any later build.
    const Scene again = parseScene(serializeScene(o.scene));
    QCOMPARE(again.integrators.front().solver.adaptive, adaptive);
    QCOMPARE(again.integrators.front().solver.h, h);
}

/// path() and reason() are the two halves of what(): "path: reason".
void TestSceneErrors::errorCarriesPathAndReason()
{
    try {
        parseScene(withIntegrators(R"({"method": "euler", "h": 0.1}, {"method": "rk4", "h": 0.1},
                                      {"method": "midpoint", "h": 0})")
                       .toStdString());
        QFAIL("parsed without an error");
    } catch (const SceneError &e) {
        QCOMPARE(QString::fromStdString(e.path()), QStringLiteral("integrators[2].h"));
        QCOMPARE(QString::fromStdString(e.reason()), QStringLiteral("must be a positive number"));
        QCOMPARE(QString::fromStdString(e.what()), QStringLiteral("integrators[2].h: must be a positive number"));
    }
    try {
        parseScene("[");
        QFAIL("parsed without an error");
    } catch (const SceneError &e) {
        QVERIFY2(e.path().empty(), e.path().c_str());
        QCOMPARE(QString::fromStdString(e.reason()), QString::fromStdString(e.what()));
    }
}

/// Invalid UTF-8 is refused by the JSON parser (a title that cannot be shown or saved again).
void TestSceneErrors::invalidUtf8IsRefused()
{
    const std::string text = preset(R"("title": "caf)" + QByteArray("\xe9", 1) + "\"").toStdString();
    const Outcome o = attempt(text);
    QVERIFY2(o.sceneError, o.message.c_str());
    // 0xE9 (column 79) opens a 3-byte sequence; the parser stops at the quote after it, column 80.
    QVERIFY2(QString::fromStdString(o.message)
                 .startsWith(QStringLiteral("not valid JSON, line 1, column 80: syntax error while parsing value - "
                                            "invalid string: ill-formed UTF-8 byte")),
             o.message.c_str());
}

/// Every prefix of a gallery file is either a scene or a SceneError: the parser never throws
/// anything else and never returns a half-read scene that the rest of FieldLab cannot use.
void TestSceneErrors::everyPrefixIsRefusedCleanly_data()
{
    QTest::addColumn<QString>("file");
    for (const char *name : {"01-euler-spiral.json", "08-van-der-pol-stiff.json", "16-discontinuous.json"})
        QTest::newRow(name) << QDir(scenesDir()).filePath(QString::fromLatin1(name));
}

void TestSceneErrors::everyPrefixIsRefusedCleanly()
{
    QFETCH(QString, file);
    QFile in(file);
    QVERIFY2(in.open(QIODevice::ReadOnly), qPrintable(file));
    const std::string text = in.readAll().toStdString();
    // The document ends at its closing brace; only what follows it (a newline) may be cut.
    const std::size_t end = text.find_last_of('}') + 1;
    QVERIFY(end > 100);
    int refused = 0;
    for (std::size_t n = 0; n < end; ++n) {
        const Outcome o = attempt(text.substr(0, n));
        QVERIFY2(!o.parsed, qPrintable(QStringLiteral("a prefix of %1 bytes parsed").arg(n)));
        QVERIFY2(o.sceneError, qPrintable(QStringLiteral("prefix of %1 bytes: %2").arg(n).arg(
                                   QString::fromStdString(o.message))));
        QVERIFY2(o.message.rfind("not valid JSON, line ", 0) == 0,
                 qPrintable(QStringLiteral("prefix of %1 bytes: %2").arg(n).arg(QString::fromStdString(o.message))));
        ++refused;
    }
    QCOMPARE(refused, int(end));
    QVERIFY(attempt(text.substr(0, end)).parsed);
}

/// Random edits of every gallery file: each result is a usable scene or a SceneError. A scene
/// that parses must also build its field, and save to text that parses again.
void TestSceneErrors::mutationsAreRefusedCleanly()
{
    const QStringList files = QDir(scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    QVERIFY(!files.isEmpty());
    QRandomGenerator random(20240601u);
    static const char *const fragments[] = {"{", "}", "[", "]", ",", ":", "\"", "0", "-1", "1e308", "1e999",
                                            "-0", "0.5", "true", "null", "\"x\"", "[]", "{}", "\\u0000", "1e-320",
                                            "18446744073709551616", "\"radau5\"", "\"drawn\"", "NaN"};
    int parsed = 0, refused = 0;
    for (const QString &name : files) {
        QFile in(QDir(scenesDir()).filePath(name));
        QVERIFY(in.open(QIODevice::ReadOnly));
        const std::string original = in.readAll().toStdString();
        for (int k = 0; k < 250; ++k) {
            std::string text = original;
            const int edits = 1 + int(random.bounded(3));
            for (int e = 0; e < edits; ++e) {
                const std::size_t at = random.bounded(quint32(text.size()));
                const std::size_t length = random.bounded(4u);
                const char *fragment = fragments[random.bounded(quint32(std::size(fragments)))];
                switch (random.bounded(3)) {
                case 0: text.erase(at, length); break;
                case 1: text.insert(at, fragment); break;
                default: text.replace(at, length, fragment); break;
                }
            }
            const Outcome o = attempt(text);
            const QString where = QStringLiteral("%1, mutation %2: ").arg(name).arg(k);
            QVERIFY2(o.parsed || o.sceneError, qPrintable(where + QString::fromStdString(o.message) +
                                                          QStringLiteral("\n") + QString::fromStdString(text)));
            if (!o.parsed) {
                ++refused;
                continue;
            }
            ++parsed;
            try {
                const auto system = buildSystem(o.scene.field);
                for (const auto &seed : o.scene.seeds)
                    QVERIFY2(int(seed.size()) == system->dimension(), qPrintable(where));
            } catch (const std::exception &e) {
                QFAIL(qPrintable(where + QStringLiteral("parsed, but the field does not build: ") + e.what()));
            }
            const Outcome again = attempt(serializeScene(o.scene));
            QVERIFY2(again.parsed, qPrintable(where + QStringLiteral("saved text refused: ") +
                                              QString::fromStdString(again.message)));
        }
    }
    qInfo("mutations: %d parsed, %d refused", parsed, refused);
    QVERIFY2(parsed > 0 && refused > 0, qPrintable(QStringLiteral("%1 parsed, %2 refused").arg(parsed).arg(refused)));
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestSceneErrors)
#include "test_scene_errors.moc"
