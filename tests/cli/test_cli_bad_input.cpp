// The bad-input table of issue 6, through fieldlab-cli as a script meets it: one row per kind of
// bad expression, setting, file and command line, each asserting the exit status (2 for bad input,
// 3 for a run that ends early) and the message that names what is wrong and where. No input may
// crash the CLI (an exit by a signal is reported as 128). Rows already in test_cli (unknown option,
// missing value, malformed number, unknown preset, method and parameter, negative h, zero
// tolerance, hmin > hmax, t1 = t0, a bad list item, an infinite number, too many frames) and the
// scene loader's own table (tests/scene/test_scene_errors) are not repeated here.

#include "cli_process.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest/QtTest>

using fieldlab::testing::runCliProcess;

namespace {

QString cli() { return QStringLiteral(FIELDLAB_CLI_PATH); }

QByteArray rotationScene(const QByteArray &extra = {})
{
    return R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation"})" + extra + "}";
}

} // namespace

class TestCliBadInput : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void refused_data();
    void refused();
    void longTextIsNotEchoedWhole();

private:
    QTemporaryDir m_dir;
    QString file(const QString &name) const { return m_dir.filePath(name); }
    void write(const QString &name, const QByteArray &bytes) const
    {
        QFile f(file(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }
    bool m_permissionsBite = true;
};

void TestCliBadInput::initTestCase()
{
    QVERIFY(m_dir.isValid());
    write("not-json.json", "hello, scene");
    write("truncated.json", R"({"fieldlab": 1, "field": {"kind": "preset", "na)");
    write("wrong-type.json", rotationScene(R"(, "seeds": "many")"));
    write("version-7.json", R"({"fieldlab": 7, "field": {"kind": "preset", "name": "rotation"}})");
    write("unknown-method.json", rotationScene(R"(, "integrators": [{"method": "rk9", "h": 0.1}])"));
    write("unknown-preset.json", R"({"fieldlab": 1, "field": {"kind": "preset", "name": "vortex"}})");
    QByteArray seeds = R"(, "seeds": [)";
    for (int i = 0; i < 10001; ++i)
        seeds += i ? ", [0, 0]" : "[0, 0]";
    write("oversized-seeds.json", rotationScene(seeds + "]"));
    write("deep.json", R"({"fieldlab": 1, "title": )" + QByteArray(100000, '[') + QByteArray(100000, ']') + "}");
    write("huge.json", rotationScene(R"(, "title": ")" + QByteArray(9 << 20, 'a') + "\""));
    write("seed-dimension.json", rotationScene(R"(, "seeds": [[1, 0], [1, 2, 3]])"));
    write("frames.json", rotationScene(R"(, "time": {"t1": 1e9, "frame": 1e-3})"));
    write("expression.json", R"({"fieldlab": 1, "field": {"kind": "expression", "rhs": ["y", "x/"]}})");
    write("nan.json", rotationScene(R"(, "time": {"t1": NaN})"));
    write("particles.json", R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [)" +
                                QByteArray("{\"x\": [0, 0]}, ").repeated(20000) + R"({"x": [0, 0]}]}})");
    // A ground is one-sided: particle 1 starts below the higher of two grounds (effects[2]), and
    // particle 2 below a ground under upward gravity (it would rise through it).
    write("below-ground.json", R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [{"x": [0, 1]},
        {"x": [1, 0.25]}], "effects": [{"type": "gravity"}, {"type": "ground", "y": 0},
        {"type": "ground", "y": 0.5}]}})");
    write("rising-through-ground.json", R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [{"x": [0, 1]},
        {"x": [0, 2]}, {"x": [1, -1]}], "effects": [{"type": "gravity", "g": [0, 9.81]}, {"type": "ground", "y": 0}]}})");
    // 1025 particles: 4100 state components, past analyze's dense-Jacobian bound of 4096.
    write("analyze-particles.json", R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [)" +
                                        QByteArray("{\"x\": [0, 0]}, ").repeated(1024) + R"({"x": [0, 0]}]}})");
    QVERIFY(QDir(m_dir.path()).mkdir("a-directory.json"));
    // Issue 14: expressions only read, keys are given once, limits count characters and their product.
    write("assignment-invariant.json", rotationScene(R"(, "invariant": "x=100")"));
    write("assignment-exact.json", R"json({"fieldlab": 1, "field": {"kind": "expression", "rhs": ["y", "-x"],
                                           "exact": ["x0*cos(t) + y0*sin(t)", "y=0"]}})json");
    write("nul-in-rhs.json", R"({"fieldlab": 1, "field": {"kind": "expression", "rhs": ["y\u0000 + 1e9", "-x"]}})");
    write("control-in-rhs.json", R"({"fieldlab": 1, "field": {"kind": "expression", "rhs": ["y", "-x\u0001"]}})");
    write("assignment-particle-force.json",
          R"({"fieldlab": 1, "field": {"kind": "particles", "particles": [{"x": [0, 0]}],
              "effects": [{"type": "field-force", "field": {"kind": "expression", "rhs": ["x=1", "0"]}}]}})");
    write("duplicate-key.json", R"({"fieldlab": 1, "title": "a", "title": "b", "field": {"kind": "preset", "name": "rotation"}})");
    write("duplicate-nested-key.json", rotationScene(R"(, "integrators": [{"method": "rk4", "h": 0.1}, {"method": "euler", "h": 0.1, "h": 0.2}])"));
    write("duplicate-field-key.json", R"({"fieldlab": 1, "field": {"kind": "preset", "name": "rotation", "name": "saddle"}})");
    QByteArray accented;
    for (int i = 0; i < 10000; ++i)
        accented += "\u00e9";
    write("title-10000-characters.json", rotationScene(R"(, "title": ")" + accented + "\"") );
    write("title-10001-characters.json", rotationScene(R"(, "title": ")" + accented + "e\""));
    QByteArray manySeeds = R"(, "seeds": [)";
    for (int i = 0; i < 100; ++i)
        manySeeds += i ? ", [1, 0]" : "[1, 0]";
    QByteArray manyIntegrators = R"(, "integrators": [)";
    for (int i = 0; i < 32; ++i)
        manyIntegrators += i ? R"(, {"method": "dopri5", "adaptive": true})" : R"({"method": "dopri5", "adaptive": true})";
    write("budget-frames.json", rotationScene(manySeeds + "]" + manyIntegrators + R"(], "time": {"t1": 900, "frame": 0.001})"));
    write("budget-steps.json", rotationScene(R"(, "seeds": [[1, 0]], "integrators": [{"method": "euler", "h": 1e-8, "max_steps": 1000000000}], "time": {"t1": 10})"));
    QByteArray twoHundredSeeds = R"(, "seeds": [)";
    for (int i = 0; i < 200; ++i)
        twoHundredSeeds += i ? ", [1, 0]" : "[1, 0]";
    write("budget-seeds.json", rotationScene(twoHundredSeeds + R"(], "integrators": [{"method": "rk4", "h": 1e-5}], "time": {"t1": 10})"));
    QFile::link(file("loop-b.json"), file("loop-a.json"));
    QFile::link(file("loop-a.json"), file("loop-b.json"));
    write("valid.json", rotationScene());
    write("geometric.json", rotationScene(R"(, "time": {"t1": 100, "frames": "geometric", "first_frame": 0.01, "frame_count": 10})"));
    write("backward-overflow.json", rotationScene(R"(, "time": {"t0": -1.7e308, "t1": -1e308, "frame": 1e303, "direction": "backward"})"));
    write("both-overflow.json", rotationScene(R"(, "time": {"t0": 1.7e308, "t1": 1e308, "frame": 1e303, "direction": "both"})"));
    write("span-overflow.json", rotationScene(R"(, "time": {"t0": 1e308, "t1": -1e308, "frame": 1e303, "direction": "both"})"));
    write("fine-frames.json", rotationScene(R"(, "time": {"t0": 1e17, "t1": 1.00000000000001e17, "frame": 1})"));
    write("large-time.json", rotationScene(R"(, "seeds": [[1, 0]], "integrators": [{"method": "rk4", "h": 0.01}], "time": {"t0": 1e17, "t1": 1.00000000000001e17, "frame": 100})"));
    write("tiny-rtol.json", rotationScene(R"(, "integrators": [{"method": "dopri5", "adaptive": true, "atol": 1e-9, "rtol": 1e-16}])"));
    write("unreadable.json", rotationScene());
    QFile::setPermissions(file("unreadable.json"), QFileDevice::Permissions());
    QFile probe(file("unreadable.json"));
    m_permissionsBite = !probe.open(QIODevice::ReadOnly); // root reads it anyway
}

void TestCliBadInput::refused_data()
{
    QTest::addColumn<QStringList>("args"); // "@" starts the name of a file made by initTestCase
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message"); // a part of stderr that names what and where

    const auto solve = [](const QString &field, const QString &x0, const QString &more = {}) {
        QStringList a{"solve", "--field", field, "--x0", x0, "--t1", "1", "--method", "rk4", "--h", "0.1"};
        if (!more.isEmpty())
            a += more.split(' ');
        return a;
    };
    const auto rotation = [](const QString &more) {
        return QStringList{"solve", "--preset", "rotation", "--x0", "1,0", "--t1", "1"} + more.split(' ');
    };
    const auto check = [](const QString &name) { return QStringList{"check", "@" + name}; };
    const auto typed = [](const QString &rhs, const QString &x0, const QString &more) {
        return QStringList{"solve", "--field", rhs, "--x0", x0} + more.split(' ');
    };

    // Expressions.
    QTest::newRow("expression: syntax error") << solve("y, x+", "1,0") << 2
                                              << "--field component 2 ' x+': unexpected end of expression at 3";
    QTest::newRow("expression: unknown variable") << solve("y, q", "1,0") << 2
                                                  << "--field component 2 ' q': unknown variable 'q' at 1";
    QTest::newRow("expression: unknown function") << solve("y, foo(x)", "1,0") << 2
                                                  << "--field component 2 ' foo(x)': unknown function 'foo' at 1";
    QTest::newRow("expression: fewer components than variables") << solve("y", "1,0", "--vars x,y") << 2
                                                                 << "--field: the field has 1 components for 2 variables";
    QTest::newRow("expression: more components than the state") << solve("y, x, 1", "1,0") << 2
                                                               << "--x0: has 2 components, the field has 3";
    QTest::newRow("expression: empty component") << solve("y,, x", "1,0,0", "--vars x,y,z") << 2
                                                 << "--field component 2 '': is empty";
    QTest::newRow("expression: blank component") << solve("y, ", "1,0") << 2 << "--field component 2 ' ': is empty";
    QTest::newRow("expression: absurd length") << solve(QString("x+").repeated(3000) + "1, y", "1,0") << 2
                                               << "is 6001 characters long (at most 4096)";
    QTest::newRow("expression: absurd component count") << solve(QString("1,").repeated(64) + "1", "1") << 2
                                                        << "--field: too many variables: 65 (at most 64)";
    QTest::newRow("expression: a variable named as a constant") << solve("1", "1", "--vars _e") << 2
                                                                << "--field: variable name '_e' is a built-in constant";
    QTest::newRow("expression: a parameter named as a constant") << solve("y, -x", "1,0", "--param _pi=3") << 2
                                                                 << "--field: parameter name '_pi' is a built-in constant";
    QTest::newRow("expression: a variable twice") << solve("y, x", "0,0", "--vars x,x") << 2
                                                  << "--field: variable name 'x' is used twice";
    QTest::newRow("expression: a comma at the top level of a scene's component") << check("expression.json") << 2
                                                                                 << "field.rhs[1]: unexpected end of expression at 2";
    // Expressions only read (issue 14): muparser's assignments would write the state or t.
    const QString assignment = "assignment '=' is not allowed: an expression only reads its variables (for a comparison write '==')";
    QTest::newRow("expression: an assignment to a variable") << solve("x=5, x", "1,0") << 2
                                                             << "--field component 1 'x=5': " + assignment + " at 1";
    QTest::newRow("expression: an assignment to t") << solve("y, (t=t+1)*0+t", "1,0") << 2
                                                    << "--field component 2 ' (t=t+1)*0+t': " + assignment + " at 3";
    QTest::newRow("expression: a compound assignment") << solve("x+=1, y", "1,0") << 2
                                                       << "--field component 1 'x+=1': assignment '+=' is not allowed: an expression only reads its variables at 1";
    QTest::newRow("expression: a compound assignment /=") << solve("y, x/=2", "1,0") << 2
                                                          << "--field component 2 ' x/=2': assignment '/=' is not allowed";
    QTest::newRow("expression: an assignment (analyze)") << QStringList{"analyze", "--field", "x=0, y"} << 2
                                                         << "--field component 1 'x=0': " + assignment + " at 1";
    QTest::newRow("expression: an assignment (bench)")
        << QStringList{"bench", "--field", "x=1", "--x0", "1", "--t1", "1", "--methods", "euler"} << 2
        << "--field component 1 'x=1': " + assignment + " at 1";
    QTest::newRow("expression: an assigned invariant") << check("assignment-invariant.json") << 2
                                                       << "invariant: " + assignment + " at 1";
    QTest::newRow("expression: an assignment in the exact solution") << check("assignment-exact.json") << 2
                                                                     << "field.exact[1]: " + assignment + " at 1";
    QTest::newRow("expression: an assignment in a particle field force") << check("assignment-particle-force.json") << 2
                                                                         << "field.effects[0].field.rhs[0]: " + assignment + " at 1";
    QTest::newRow("expression: a NUL inside") << check("nul-in-rhs.json") << 2
                                              << "field.rhs[0]: control character U+0000 is not allowed at 1";
    QTest::newRow("expression: a control character inside") << check("control-in-rhs.json") << 2
                                                             << "field.rhs[1]: control character U+0001 is not allowed at 2";
    QTest::newRow("expression: a carriage return") << solve("y,\r-x", "1,0") << 2
                                                  << "control character U+000D is not allowed at 0";
    QTest::newRow("expression: an escape sequence") << solve("y, -x\x1b[2J", "1,0") << 2
                                                   << "control character U+001B is not allowed at 3";

    // Keys once, characters not bytes, and the product of the limits (issue 14).
    QTest::newRow("file: a key twice") << check("duplicate-key.json") << 2 << "title: is given twice: a key may appear once in an object";
    QTest::newRow("file: a key twice, nested") << check("duplicate-nested-key.json") << 2 << "integrators[1].h: is given twice";
    QTest::newRow("file: a key twice in the field") << check("duplicate-field-key.json") << 2 << "field.name: is given twice";
    QTest::newRow("file: a title of 10,001 characters") << check("title-10001-characters.json") << 2
                                                        << "title: is 10001 characters long (at most 10000)";
    QTest::newRow("file: a loop of symbolic links") << check("loop-a.json") << 2 << "a loop of symbolic links";
    QTest::newRow("memory: seeds × integrators × frames")
        << check("budget-frames.json") << 2
        << "the runs would keep about 8.64e+09 numbers in memory (3200 runs of up to 9e+05 samples, 3 numbers each); at most 2e+08 (1.6 GB)";
    QTest::newRow("memory: Euler at h = 1e-8") << check("budget-steps.json") << 2 << "the runs would keep about 3e+09 numbers in memory";
    QTest::newRow("memory: 200 seeds × 1e6 steps") << check("budget-seeds.json") << 2 << "the runs would keep about 6e+08 numbers in memory";
    QTest::newRow("memory: solve refuses it too") << QStringList{"solve", "--scene", "@budget-steps.json"} << 2
                                                  << "the runs would keep about 3e+09";
    QTest::newRow("memory: render refuses it too") << QStringList{"render", "@budget-seeds.json", "-o", "@budget.png"} << 2
                                                   << "the runs would keep about 6e+08";

    // Run-time faults of a valid expression end the run (exit 3), they are not errors of it.
    // Each says its cause (issue 14): where f is not finite and which component, a blow-up and
    // when, a time too large for the step; not "discontinuous or too stiff".
    QTest::newRow("run time: division by zero") << solve("1/x, 0", "0,0") << 3
                                                << "rk4: non-finite: the field is not finite at t = 0, x = (0, 0): f[0] = inf";
    QTest::newRow("run time: overflow")
        << typed("x^2, 0", "1,0", "--t1 2 --method rk4 --h 0.01") << 3
        << "rk4: non-finite: the solution blows up near t = 1.02 (|x| = 4.77518e+173)";
    QTest::newRow("run time: square root of a negative") << solve("sqrt(-1 - x^2), 0", "0,0") << 3
                                                         << "rk4: non-finite: the field is not finite at t = 0, x = (0, 0): f[0] = nan";
    QTest::newRow("run time: NaN at the start (adaptive)")
        << typed("sqrt(-1-x^2)", "0", "--t1 1 --method dopri5") << 3
        << "dopri5: non-finite: the field is not finite at t = 0, x = (0): f[0] = nan";
    QTest::newRow("run time: NaN in part of the plane")
        << typed("-1, sqrt(x)", "1,0", "--t1 2 --method dopri5") << 3
        << "dopri5: non-finite: the field is not finite at t = 1, x = (";
    QTest::newRow("run time: blow-up (adaptive)")
        << typed("x^2", "1", "--t1 2 --method dopri5") << 3
        << "dopri5: step-underflow: the solution blows up near t = 1 (|x| = ";
    QTest::newRow("run time: blow-up of tan t (adaptive)")
        << typed("1 + x^2", "0", "--t1 2 --method dopri5") << 3
        << "dopri5: step-underflow: the solution blows up near t = 1.5708 (|x| = ";
    QTest::newRow("run time: time too large for the step")
        << typed("1", "0", "--t0 1e17 --t1 2e17 --method rk4 --h 0.01") << 3
        << "rk4: step-underflow: time too large for this step: t = 1e+17 has a resolution of 16, the step is 0.01";
    QTest::newRow("run time: time too large for the step (scene)") << QStringList{"solve", "--scene", "@large-time.json"} << 3
        << "integrator 0 (rk4), seed 0: step-underflow: time too large for this step: t = 1e+17 has a resolution of 16, the step is 0.01";
    QTest::newRow("run time: tolerance below the round-off")
        << typed("x", "1", "--t1 1 --method dopri5 --tol 1e-300") << 3
        << ": the tolerance 1e-300 of x[0] = 1 is below its round-off (100 ε |x| = 2.22045e-14), no step can meet it";

    // Spans, tolerances and frames a run cannot make are bad input (exit 2), refused alike by
    // check, solve, render and bench with the same message.
    QTest::newRow("span overflows") << typed("1", "0", "--t0 -1e308 --t1 1e308 --method dopri5") << 2 << "--t1: the span t1 − t0 overflows a double (t0 = -1e+308, t1 = 1e+308)";
    QTest::newRow("span overflows (bench)") << QStringList{"bench", "--field", "1", "--x0", "0", "--t0", "-1e308", "--t1", "1e308"}
                                            << 2 << "--t1: the span t1 − t0 overflows a double (t0 = -1e+308, t1 = 1e+308)";
    const QString backward = "time: the run backward from t0 = -1.7e+308 ends at t0 − (t1 − t0) = -inf, which overflows a double";
    QTest::newRow("backward run overflows (check)") << check("backward-overflow.json") << 2 << backward;
    QTest::newRow("backward run overflows (solve)") << QStringList{"solve", "--scene", "@backward-overflow.json"} << 2 << backward;
    QTest::newRow("backward run overflows (render)") << QStringList{"render", "@backward-overflow.json", "-o", "@out.png"} << 2
                                                     << backward;
    QTest::newRow("backward run overflows (bench)") << QStringList{"bench", "--scene", "@backward-overflow.json"} << 2 << backward;
    QTest::newRow("backward run overflows (analyze)") << QStringList{"analyze", "--scene", "@backward-overflow.json"} << 2
                                                      << backward;
    const QString both = "time: the run both ways from t0 = 1.7e+308 ends at t0 ± |t1 − t0| = inf, which overflows a double";
    QTest::newRow("run both ways overflows (check)") << check("both-overflow.json") << 2 << both;
    QTest::newRow("run both ways overflows (solve)") << QStringList{"solve", "--scene", "@both-overflow.json"} << 2 << both;
    QTest::newRow("span of a scene overflows (solve)") << QStringList{"solve", "--scene", "@span-overflow.json"} << 2
                                                       << "time.t1: the span t1 − t0 overflows a double (t0 = 1e+308, t1 = -1e+308)";
    const QString fine = "time.frame: the interval 1 is too short for times near 1e+17, whose resolution is 16 (at least 64)";
    QTest::newRow("frames below the resolution of t (check)") << check("fine-frames.json") << 2 << fine;
    QTest::newRow("frames below the resolution of t (solve)") << QStringList{"solve", "--scene", "@fine-frames.json"} << 2 << fine;
    QTest::newRow("--frames below the resolution of t (solve --scene)")
        << QStringList{"solve", "--scene", "@large-time.json", "--frames", "1"} << 2
        << "--frames: the interval 1 is too short for times near 1e+17, whose resolution is 16 (at least 64)";
    QTest::newRow("--frames past 1e7 frames (solve --scene)") << QStringList{"solve", "--scene", "@valid.json", "--frames", "1e-7"}
                                                              << 2 << "--frames: 1e+08 frames is too many (at most 1e+07)";
    QTest::newRow("--frames below the resolution of t (solve)")
        << typed("1", "0", "--t0 1e17 --t1 1.0000000000001e17 --method rk4 --h 1000 --frames 1") << 2
        << "fieldlab-cli solve: --frames: the interval 1 is too short for times near 1e+17, whose resolution is 16";
    QTest::newRow("rtol below 100 ε") << rotation("--method dopri5 --atol 1e-300 --rtol 1e-300") << 2
                                      << "--rtol: 1e-300 is below 100 ε = 2.2e-14 (a double has no more digits; give 0 for a "
                                         "purely absolute tolerance)";
    QTest::newRow("rtol below 100 ε (scene)") << check("tiny-rtol.json") << 2 << "integrators[0].rtol: 1e-16 is below 100 ε = 2.2e-14";
    QTest::newRow("rtol below 100 ε (bench sweep)")
        << QStringList{"bench", "--preset", "decay", "--x0", "1", "--t1", "1", "--methods", "dopri5", "--sweep", "1e-6:1e-16:3"}
        << 2 << "--sweep: dopri5 at 1e-16: rtol: 1e-16 is below 100 ε = 2.2e-14";
    QTest::newRow("subnormal hmin") << rotation("--method dopri5 --hmin 1e-320") << 2
                                    << "--hmin: '1e-320' is below the smallest normal double (2.2e-308)";
    QTest::newRow("hmin that rounds to 0") << rotation("--method dopri5 --hmin 1e-400") << 2
                                           << "--hmin: '1e-400' is below the smallest normal double (2.2e-308)";
    QTest::newRow("subnormal tolerance") << rotation("--method dopri5 --tol 4e-320") << 2
                                         << "--tol: '4e-320' is below the smallest normal double (2.2e-308)";
    QTest::newRow("subnormal x0 item") << QStringList{"solve", "--preset", "rotation", "--x0", "1,1e-310", "--t1", "1", "--method",
                                                      "rk4", "--h", "0.1"}
                                       << 2 << "--x0: item 2, '1e-310', is below the smallest normal double (2.2e-308)";
    QTest::newRow("subnormal parameter") << rotation("--param omega=-1e-315 --method rk4 --h 0.1") << 2
                                         << "--param omega: '-1e-315' is below the smallest normal double (2.2e-308)";

    // Settings.
    QTest::newRow("h = 0") << rotation("--method rk4 --h 0") << 2 << "--h: must be a positive number, got 0";
    QTest::newRow("h longer than the span") << rotation("--method rk4 --h 5") << 2
                                            << "--h: 5 is longer than the time span |t1 - t0| = 1";
    QTest::newRow("tol < 0") << rotation("--method dopri5 --tol -1") << 2 << "--tol: must be a positive number, got -1";
    QTest::newRow("atol NaN") << rotation("--method dopri5 --atol nan --rtol 1e-6") << 2 << "--atol: 'nan' is not a finite number";
    QTest::newRow("hmin NaN") << rotation("--method dopri5 --hmin nan") << 2 << "--hmin: 'nan' is not a finite number";
    QTest::newRow("hmax infinite") << rotation("--method dopri5 --hmax inf") << 2 << "--hmax: 'inf' is not a finite number";
    QTest::newRow("h infinite") << rotation("--method rk4 --h inf") << 2 << "--h: 'inf' is not a finite number";
    QTest::newRow("h beyond a double") << rotation("--method rk4 --h 1e999") << 2 << "--h: '1e999' is not a finite number";
    QTest::newRow("t1 NaN") << QStringList{"solve", "--preset", "rotation", "--x0", "1,0", "--t1", "nan", "--method", "rk4", "--h", "0.1"}
                            << 2 << "--t1: 'nan' is not a finite number";
    QTest::newRow("t0 -inf") << rotation("--t0 -inf --method rk4 --h 0.1") << 2 << "--t0: '-inf' is not a finite number";
    QTest::newRow("x0 with NaN") << QStringList{"solve", "--preset", "rotation", "--x0", "1,nan", "--t1", "1", "--method", "rk4", "--h", "0.1"}
                                 << 2 << "--x0: item 2, 'nan', is not a finite number";
    QTest::newRow("parameter NaN") << rotation("--param omega=nan --method rk4 --h 0.1") << 2
                                   << "--param omega: 'nan' is not a finite number";
    QTest::newRow("parameter infinite") << solve("y, -k*x", "1,0", "--param k=inf") << 2 << "--param k: 'inf' is not a finite number";
    QTest::newRow("seed of the wrong dimension (analyze)") << QStringList{"analyze", "--preset", "rotation", "--x0", "1,0,0"} << 2
                                                           << "--x0: seed 0 '1,0,0' has 3 components, the field has 2";
    QTest::newRow("seed of the wrong dimension (scene)") << check("seed-dimension.json") << 2
                                                         << "seeds[1]: has 3 components, the field has 2";
    QTest::newRow("absurd step count") << rotation("--method rk4 --h 0.1 --max-steps 99999999999") << 2
                                       << "--max-steps: must be between 1 and 1000000000, got 99999999999";
    QTest::newRow("step count not whole") << rotation("--method rk4 --h 0.1 --max-steps 1.5") << 2
                                          << "--max-steps: '1.5' is not a whole number";
    QTest::newRow("step count negative") << rotation("--method rk4 --h 0.1 --max-steps -1") << 2
                                         << "--max-steps: must be between 1 and 1000000000, got -1";
    QTest::newRow("absurd frame count (scene)") << check("frames.json") << 2
                                                << "time.frame: gives more than a million frames over the time span";
    QTest::newRow("absurd seed count (scene)") << check("oversized-seeds.json") << 2 << "seeds: has 10001 seeds (at most 10000)";
    QTest::newRow("absurd particle count (scene)") << check("particles.json") << 2
                                                   << "field.particles: has 20001 particles (at most 20000)";
    const QString below = QStringLiteral("field.particles[1]: starts below the ground effects[2] (y = 0.25 < 0.5)");
    QTest::newRow("particle below a ground (check)") << check("below-ground.json") << 2 << below;
    QTest::newRow("particle below a ground (solve)") << QStringList{"solve", "--scene", "@below-ground.json"} << 2 << below;
    QTest::newRow("particle below a ground (render)")
        << QStringList{"render", "@below-ground.json", "-o", "@out.png"} << 2 << below;
    QTest::newRow("particle rising through a ground (check)")
        << check("rising-through-ground.json") << 2 << "field.particles[2]: starts below the ground effects[1] (y = -1 < 0)";
    QTest::newRow("analyze: a particle scene beyond the dense bound")
        << QStringList{"analyze", "--scene", "@analyze-particles.json"} << 2
        << "analyze: 4100 state components; phase-plane analysis needs a 2-D field (or at most 4096 components: "
           "its dense 4100 × 4100 Jacobian would take 134 MB)";
    QTest::newRow("absurd sweep count (bench)")
        << QStringList{"bench", "--preset", "decay", "--x0", "1", "--t1", "1", "--methods", "euler", "--sweep", "0.1:0.001:1000000"}
        << 2 << "--sweep: COUNT must be a whole number from 2 to 100";

    // Files.
    QTest::newRow("file: not JSON") << check("not-json.json") << 2 << "not valid JSON, line 1, column 1";
    QTest::newRow("file: truncated") << check("truncated.json") << 2 << "not valid JSON, line 1, column 48";
    QTest::newRow("file: NaN is not JSON") << check("nan.json") << 2 << "not valid JSON";
    QTest::newRow("file: wrong type") << check("wrong-type.json") << 2 << "seeds: must be an array, not a string";
    QTest::newRow("file: unknown version") << check("version-7.json") << 2
                                           << "fieldlab: format version 7 is not supported (this FieldLab reads version 1)";
    QTest::newRow("file: unknown method") << check("unknown-method.json") << 2 << "integrators[0].method: unknown method 'rk9'";
    QTest::newRow("file: unknown preset") << check("unknown-preset.json") << 2 << "field.name: unknown preset 'vortex'";
    QTest::newRow("file: deep nesting") << check("deep.json") << 2 << "nesting deeper than 32 levels";
    QTest::newRow("file: too large") << check("huge.json") << 2 << "bytes (at most 8388608)";
    QTest::newRow("file: a directory") << check("a-directory.json") << 2 << "it is a directory";
    QTest::newRow("file: a directory (solve --scene)") << QStringList{"solve", "--scene", "@a-directory.json"} << 2
                                                       << "--scene: cannot open";
    QTest::newRow("file: missing") << check("missing.json") << 2 << "no such file";
    QTest::newRow("file: missing (render)") << QStringList{"render", "@missing.json", "-o", "@out.png"} << 2 << "no such file";
    QTest::newRow("file: a device") << QStringList{"check", "/dev/zero"} << 2 << "cannot open '/dev/zero': not a regular file";
    QTest::newRow("file: unreadable") << check("unreadable.json") << 2 << "cannot open";

    // The command line.
    QTest::newRow("cli: empty value") << rotation("--method rk4 --h=") << 2 << "--h: a number is missing";
    QTest::newRow("cli: trailing letters") << rotation("--method rk4 --h 0.1abc") << 2 << "--h: '0.1abc' is not a number";
    QTest::newRow("cli: option twice") << rotation("--method rk4 --h 0.1 --h 0.2") << 2 << "--h: given more than once";
    QTest::newRow("cli: stray argument") << rotation("--method rk4 --h 0.1 extra") << 2 << "solve: unexpected argument 'extra'";
    QTest::newRow("cli: single dash") << QStringList{"solve", "-x"} << 2 << "unknown option '-x' for 'solve'";
    QTest::newRow("cli: bare double dash") << QStringList{"solve", "--"} << 2 << "unknown option '--' for 'solve'";
    QTest::newRow("cli: list with a trailing comma") << QStringList{"solve", "--preset", "rotation", "--x0", "1,0,", "--t1", "1"}
                                                     << 2 << "--x0: expected comma-separated numbers, got '1,0,'";
    QTest::newRow("cli: empty list") << QStringList{"solve", "--preset", "rotation", "--x0", "", "--t1", "1"} << 2
                                     << "--x0: expected comma-separated numbers, got ''";
    QTest::newRow("cli: unknown option (render)") << QStringList{"render", "--bogus", "x"} << 2 << "unknown option '--bogus' for 'render'";
    QTest::newRow("cli: unknown option (bench)") << QStringList{"bench", "--bogus"} << 2 << "unknown option '--bogus' for 'bench'";
    QTest::newRow("cli: unknown option (analyze)") << QStringList{"analyze", "--bogus"} << 2 << "unknown option '--bogus' for 'analyze'";
    QTest::newRow("cli: unknown option (check)") << QStringList{"check", "--bogus", "x"} << 2 << "unknown option '--bogus' for 'check'";
    QTest::newRow("cli: missing value at the end (render)") << QStringList{"render", "@missing.json", "-o"} << 2
                                                            << "--output: needs a value (OUT)";
    QTest::newRow("cli: malformed view (analyze)") << QStringList{"analyze", "--preset", "rotation", "--view", "1:2:3"} << 2
                                                   << "--view: expected XMIN:XMAX:YMIN:YMAX, got '1:2:3'";
    QTest::newRow("cli: NaN in a view (analyze)") << QStringList{"analyze", "--preset", "rotation", "--view", "-1:1:nan:1"} << 2
                                                  << "--view: 'nan' is not a finite number";
    QTest::newRow("cli: malformed sweep (bench)")
        << QStringList{"bench", "--preset", "decay", "--x0", "1", "--t1", "1", "--methods", "euler", "--sweep", "a:b:c"} << 2
        << "--sweep: 'a' is not a number";
    QTest::newRow("cli: NaN time (render)") << QStringList{"render", "@valid.json", "-o", "@out.png", "--time", "nan"} << 2
                                            << "--time: 'nan' is not a finite number";
    QTest::newRow("cli: a frame past the last (render)") << QStringList{"render", "@geometric.json", "-o", "@out.png", "--frame", "11"} << 2
                                                         << "--frame: 11 is not a frame of the scene: from 0 to 10";
    QTest::newRow("cli: a fractional frame (render)") << QStringList{"render", "@geometric.json", "-o", "@out.png", "--frame", "2.5"} << 2
                                                      << "--frame: 2.5 is not a frame of the scene: from 0 to 10";
    QTest::newRow("cli: --frame and --time (render)")
        << QStringList{"render", "@geometric.json", "-o", "@out.png", "--frame", "2", "--time", "1"} << 2
        << "--frame: sets the time itself; give it or --time, not both";
    QTest::newRow("cli: --frames scene without a scene (solve)")
        << QStringList{"solve", "--preset", "decay", "--x0", "1", "--t1", "1", "--method", "rk4", "--h", "0.1", "--frames", "scene"} << 2
        << "--frames scene: only with --scene (the scene's own frames)";
    QTest::newRow("cli: check without a file") << QStringList{"check"} << 2 << "check: expected one scene file";
    QTest::newRow("cli: check with two files") << QStringList{"check", "a.json", "b.json"} << 2 << "check: expected one scene file";
}

void TestCliBadInput::refused()
{
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    if (QString::fromLatin1(QTest::currentDataTag()).contains("unreadable") && !m_permissionsBite)
        QSKIP("running as root: a file without permissions is still readable");
    for (QString &a : args)
        if (a.startsWith('@'))
            a = file(a.mid(1));
    const auto o = runCliProcess(cli(), args, 60000);
    const QString err = QString::fromUtf8(o.err);
    QVERIFY2(o.exitCode >= 0 && o.exitCode < 128, qPrintable(QStringLiteral("crashed or hung (%1): %2").arg(o.exitCode).arg(err)));
    QVERIFY2(err.contains(message), qPrintable(QStringLiteral("stderr '%1' lacks '%2'").arg(err.left(400), message)));
    QCOMPARE(o.exitCode, exitCode);
    QVERIFY2(err.size() < 600, qPrintable(QStringLiteral("a message of %1 characters").arg(err.size())));
    QVERIFY(!QFile::exists(file("out.png"))); // nothing written for a refused input
}

void TestCliBadInput::longTextIsNotEchoedWhole()
{
    // The message quotes the start of an over-long component, not all of it (a finding of issue 6:
    // a 6,000-character field came back whole on stderr).
    const auto o = runCliProcess(cli(), {"solve", "--field", QString("x+").repeated(3000) + "1, y", "--x0", "1,0", "--t1", "1",
                                         "--method", "rk4", "--h", "0.1"}, 60000);
    const QString err = QString::fromUtf8(o.err);
    QCOMPARE(o.exitCode, 2);
    QVERIFY2(err.contains("--field component 1 'x+x+x+") && err.contains("...': is 6001 characters long"), qPrintable(err));
    QVERIFY2(err.size() < 200, qPrintable(err));
    // Cut at a character, not inside one: a component of 3,000 two-byte letters.
    const auto u = runCliProcess(cli(), {"solve", "--field", QString::fromUtf8("é").repeated(3000) + ", y", "--x0", "1,0",
                                         "--t1", "1", "--method", "rk4", "--h", "0.1"}, 60000);
    QCOMPARE(u.exitCode, 2);
    QVERIFY2(QString::fromUtf8(u.err).toUtf8() == u.err, "the quoted start is not valid UTF-8");
}

QTEST_GUILESS_MAIN(TestCliBadInput)
#include "test_cli_bad_input.moc"
