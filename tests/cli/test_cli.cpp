// fieldlab-cli as a script sees it: exit statuses, messages that name the option, output shapes.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "cli_process.h"
#include "problem_options.h"
#include "step_modes.h"

#include "fieldlab/expression_system.h"
#include "fieldlab/methods.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

using Outcome = fieldlab::testing::CliOutcome;

Outcome runCli(const QStringList &args)
{
    return fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 60000);
}

QStringList words(const char *text) { return QString::fromUtf8(text).split(QLatin1Char(' '), Qt::SkipEmptyParts); }

/// The solver options of a command line, parsed as solve parses them: the SolverDef, or the
/// UsageError's message in *refused.
fieldlab::SolverDef solverOf(const QString &options, QString *refused)
{
    std::vector<std::string> list;
    for (const QString &w : options.split(QLatin1Char(' '), Qt::SkipEmptyParts))
        list.push_back(w.toStdString());
    try {
        return fieldlab::cli::parseSolver(fieldlab::cli::Arguments("solve", fieldlab::cli::solverOptionSpecs(), list));
    } catch (const fieldlab::cli::UsageError &e) {
        *refused = QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void solveJsonHasTheContractShape()
    {
        const Outcome o = runCli(words("solve --preset rotation --x0 1,0 --t1 6.283185307179586 --method rk4 --h 0.01 "
                                       "--format json"));
        QCOMPARE(o.exitCode, 0);
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        for (const char *key : {"method", "status", "message", "t_end", "stats", "samples", "exact"})
            QVERIFY2(doc.contains(QLatin1String(key)), key);
        QCOMPARE(doc["method"].toString(), QStringLiteral("rk4"));
        QCOMPARE(doc["status"].toString(), QStringLiteral("ok"));
        const QJsonObject stats = doc["stats"].toObject();
        for (const char *key : {"accepted", "rejected", "f_evals", "jacobian_evals", "lu_decompositions",
                                "newton_iterations", "wall_seconds"})
            QVERIFY2(stats.contains(QLatin1String(key)), key);
        // 629 steps of RK4 (628 of 0.01, then the last 0.00318 to land on 2π): 4 evaluations each.
        QCOMPARE(stats["accepted"].toInt(), 629);
        QCOMPARE(stats["f_evals"].toInt(), 4 * 629);
        const QJsonArray samples = doc["samples"].toArray();
        QCOMPARE(samples.size(), 630);
        const QJsonArray exact = doc["exact"].toArray();
        QCOMPARE(exact.size(), samples.size());
        const QJsonArray last = samples.last().toObject()["x"].toArray();
        const QJsonArray lastExact = exact.last().toObject()["x"].toArray();
        QCOMPARE(last.size(), 2);
        // RK4 at h = 0.01 over one turn: error about 2π·h⁴/120 ≈ 5e-10.
        QVERIFY(std::hypot(last[0].toDouble() - lastExact[0].toDouble(), last[1].toDouble() - lastExact[1].toDouble()) < 1e-8);
        QCOMPARE(doc["t_end"].toDouble(), 6.283185307179586);
    }

    void solveCsvHasHeaderAndOneRowPerSample()
    {
        const Outcome o = runCli(words("solve --field -y,x --x0 1,0 --t1 1 --method euler --h 0.25"));
        QCOMPARE(o.exitCode, 0);
        const QList<QByteArray> lines = o.out.trimmed().split('\n');
        QCOMPARE(lines.first(), QByteArray("t,x,y"));
        QCOMPARE(lines.size(), 1 + 5); // t = 0, 0.25, 0.5, 0.75, 1
        QCOMPARE(lines.last().split(',').first().toDouble(), 1.0);
        // Euler on rotation multiplies the radius by √(1 + h²) every step.
        const QList<QByteArray> end = lines.last().split(',');
        QVERIFY(std::abs(std::hypot(end[1].toDouble(), end[2].toDouble()) - std::pow(1 + 0.0625, 2)) < 1e-12);
    }

    void framesLandOnTheFrameTimes()
    {
        const Outcome o = runCli(words("solve --preset harmonic --x0 1,0 --t1 1 --method dopri5 --frames 0.1 "
                                       "--frame-mode hermite --format json"));
        QCOMPARE(o.exitCode, 0);
        const QJsonArray samples = QJsonDocument::fromJson(o.out).object()["samples"].toArray();
        QCOMPARE(samples.size(), 11);
        for (int i = 0; i < samples.size(); ++i)
            QVERIFY(std::abs(samples[i].toObject()["t"].toDouble() - 0.1 * i) < 1e-12);
    }

    void sceneFramesAreTheScenesGeometricFrames()
    {
        // Robertson's frames: t0 = 0, then 1e-6 · 10^(k/20), k = 0 … 340, the last 1e11 exactly;
        // y1(1e11) = 2.08e-8, the published value (Hairer & Wanner).
        const QString file = QStringLiteral(FIELDLAB_SCENES_DIR "/11-robertson.json");
        const Outcome o = runCli({QStringLiteral("solve"), QStringLiteral("--scene"), file, QStringLiteral("--frames"),
                                  QStringLiteral("scene")});
        QCOMPARE(o.exitCode, 0);
        QList<QByteArray> rows;
        for (const QByteArray &line : o.out.split('\n'))
            if (line.startsWith("0,radau5,"))
                rows.append(line);
        QCOMPARE(rows.size(), 342);
        QCOMPARE(rows.first().split(',')[3].toDouble(), 0.0);
        for (int k = 1; k < rows.size(); ++k) {
            const double t = rows[k].split(',')[3].toDouble(), expected = 1e-6 * std::pow(10.0, (k - 1) / 20.0);
            QVERIFY2(std::abs(t / expected - 1) <= 1e-12, qPrintable(QStringLiteral("frame %1 at %2").arg(k).arg(t, 0, 'g', 17)));
        }
        QCOMPARE(rows.last().split(',')[3].toDouble(), 1e11);
        QVERIFY(std::abs(rows.last().split(',')[4].toDouble() / 2.08e-8 - 1) < 0.01);
    }

    void framesOfADivergingRunStayBetweenTheirSteps()
    {
        // x' = x² from 1, rk4 at h = 0.3: steps 1.43, 2.49, 8.93, 1.4e5, 1.2e70, then non-finite.
        // Every frame lies between the steps around it (t = 1 printed −4.3e8), none is past t = 1.5,
        // and the frames the limiter changed are counted and said.
        const Outcome o = runCli(words("solve --field x^2 --x0 1 --t1 2 --method rk4 --h 0.3 --frames 0.25 --format json"));
        QCOMPARE(o.exitCode, 3);
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        const QJsonArray samples = doc["samples"].toArray();
        QCOMPARE(samples.size(), 7); // t = 0, 0.25, …, 1.5
        const double steps[] = {1, 1.4282241018560955, 2.4936089770072396, 8.9280962791383338, 139633.6586282092,
                                1.2198751271550574e+70};
        for (const QJsonValue &v : samples) {
            const double t = v.toObject()["t"].toDouble(), x = v.toObject()["x"].toArray()[0].toDouble();
            QVERIFY(t <= 1.5 + 1e-12);
            const int k = std::min(4, int(std::floor(t / 0.3 + 1e-9)));
            QVERIFY2(x >= steps[k] * (1 - 1e-12) && x <= steps[std::min(5, k + 1)] * (1 + 1e-12),
                     qPrintable(QStringLiteral("x(%1) = %2").arg(t).arg(x, 0, 'g', 17)));
        }
        QVERIFY(doc["limited_frames"].toInt() > 0);
        QVERIFY2(o.err.contains("kept between the two steps around them"), o.err.constData());
    }

    void earlyStopExitsThreeWithSamples_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<QString>("status");
        QTest::newRow("euler diverges on stiff drift")
            << "solve --preset stiff-drift --param k=1e6 --x0 0,1e-5 --t1 10 --method euler --h 0.1 --format json"
            << "non-finite";
        QTest::newRow("adaptive step collapses at a jump")
            << "solve --field -sign(x) --x0 -1 --t1 2 --method dopri5 --tol 1e-9 --hmin 1e-6 --format json"
            << "step-underflow";
        QTest::newRow("step bound")
            << "solve --preset rotation --x0 1,0 --t1 10 --method rk4 --h 0.001 --max-steps 50 --format json"
            << "max-steps";
    }

    void earlyStopExitsThreeWithSamples()
    {
        QFETCH(QString, command);
        QFETCH(QString, status);
        const Outcome o = runCli(command.split(QLatin1Char(' ')));
        QCOMPARE(o.exitCode, 3);
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        QCOMPARE(doc["status"].toString(), status);
        QVERIFY(!doc["samples"].toArray().isEmpty());
        QVERIFY2(o.err.contains(status.toUtf8()), o.err.constData());
    }

    void badInputExitsTwoAndNamesTheOption_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<QString>("message");
        QTest::newRow("no command") << "" << "usage:";
        QTest::newRow("unknown command") << "frobnicate" << "unknown command 'frobnicate'";
        QTest::newRow("unknown option") << "solve --preset rotation --bogus 1" << "unknown option '--bogus'";
        QTest::newRow("missing value") << "solve --preset rotation --x0" << "--x0: needs a value";
        QTest::newRow("malformed number")
            << "solve --preset rotation --x0 1,0 --t1 abc --method rk4 --h 0.1" << "--t1: 'abc' is not a number";
        QTest::newRow("malformed list item")
            << "solve --preset rotation --x0 1,zz --t1 1 --method rk4 --h 0.1" << "--x0: item 2, 'zz'";
        QTest::newRow("wrong dimension")
            << "solve --preset rotation --x0 1,0,0 --t1 1 --method rk4 --h 0.1" << "--x0: has 3 components";
        QTest::newRow("unknown preset") << "solve --preset nope --x0 1 --t1 1 --method rk4 --h 0.1"
                                        << "unknown preset 'nope'";
        QTest::newRow("unknown parameter")
            << "solve --preset decay --param q=1 --x0 1 --t1 1 --method rk4 --h 0.1" << "parameter 'q'";
        QTest::newRow("unknown method")
            << "solve --preset rotation --x0 1,0 --t1 1 --method rk5 --h 0.1" << "unknown method 'rk5'";
        QTest::newRow("negative h") << "solve --preset rotation --x0 1,0 --t1 1 --method rk4 --h -1"
                                    << "--h: must be a positive number";
        QTest::newRow("fixed without h") << "solve --preset rotation --x0 1,0 --t1 1 --method rk4"
                                         << "--h: is missing: rk4 is a fixed-step method (or give --adaptive to "
                                            "control the step by a tolerance)";
        QTest::newRow("zero tolerance")
            << "solve --preset rotation --x0 1,0 --t1 1 --method dopri5 --tol 0" << "--tol: must be a positive";
        QTest::newRow("hmin above hmax")
            << "solve --preset rotation --x0 1,0 --t1 1 --method dopri5 --hmin 1 --hmax 0.1" << "--hmin";
        QTest::newRow("t1 equals t0") << "solve --preset rotation --x0 1,0 --t1 0 --method rk4 --h 0.1"
                                      << "--t1: must differ from t0";
        QTest::newRow("bad expression")
            << "solve --field -y,x+z --x0 1,0 --t1 1 --method rk4 --h 0.1"
            << "component 2 'x+z': unknown variable 'z' at 2";
        QTest::newRow("newton on explicit")
            << "solve --preset rotation --x0 1,0 --t1 1 --method rk4 --h 0.1 --newton full" << "--newton";
        QTest::newRow("bad newton mode")
            << "solve --preset rotation --x0 1,0 --t1 1 --method implicit-euler --h 0.1 --newton half"
            << "--newton: expected 'full' or 'linearized'";
        QTest::newRow("bad format") << "methods --format xml" << "--format: expected 'table' or 'json'";
        QTest::newRow("infinite number")
            << "solve --preset rotation --x0 1,0 --t1 1e999 --method rk4 --h 0.1" << "--t1";
        QTest::newRow("too many frames")
            << "solve --preset rotation --x0 1,0 --t1 1e6 --method rk4 --h 0.1 --frames 1e-9" << "frames:";
    }

    void badInputExitsTwoAndNamesTheOption()
    {
        QFETCH(QString, command);
        QFETCH(QString, message);
        const Outcome o = runCli(command.split(QLatin1Char(' '), Qt::SkipEmptyParts));
        QCOMPARE(o.exitCode, 2);
        QVERIFY2(QString::fromUtf8(o.err).contains(message), o.err.constData());
        QVERIFY(o.out.isEmpty());
    }

    /// Each method × what the options say about the step: the scene files' rule and table
    /// (step_modes.h, issue 15), spelled as options.
    void stepModeFollowsTheOneRule_data()
    {
        QTest::addColumn<QString>("options");
        QTest::addColumn<QString>("message"); // empty: accepted
        QTest::addColumn<bool>("adaptive");
        QTest::addColumn<double>("h");
        using fieldlab::testing::StepExpect;
        for (const fieldlab::testing::StepCase &c : fieldlab::testing::stepCases()) {
            if (c.options == "-")
                continue;
            const QString m = QString::fromStdString(c.method);
            QString message;
            switch (c.expect) {
            case StepExpect::Loads:
                break;
            case StepExpect::StepMissing:
                message = QStringLiteral("--h: is missing: %1 is a fixed-step method (or give --adaptive to control "
                                         "the step by a tolerance)")
                              .arg(m);
                break;
            case StepExpect::ToleranceWithoutStep:
                message = QStringLiteral("%1: %2 is a fixed-step method: give --h, or --adaptive to control the step "
                                         "by the tolerance")
                              .arg(QString::fromStdString(c.toleranceOption), m);
                break;
            case StepExpect::NoFixedMode:
                message = QStringLiteral("--fixed: %1 has no fixed-step mode").arg(m);
                break;
            case StepExpect::FixedWithoutStep:
                message = QStringLiteral("--h: is missing: --fixed runs %1 at a fixed step").arg(m);
                break;
            case StepExpect::NoAdaptiveMode:
                message = QStringLiteral("--adaptive: %1 has no adaptive mode: a multistep method keeps a history of "
                                         "equal steps").arg(m);
                break;
            }
            QTest::newRow(qPrintable(m + QStringLiteral(", ") + QString::fromStdString(c.what)))
                << QStringLiteral("--method %1 %2").arg(m, QString::fromStdString(c.options)) << message << c.adaptive
                << c.h;
        }
    }

    void stepModeFollowsTheOneRule()
    {
        QFETCH(QString, options);
        QFETCH(QString, message);
        QFETCH(bool, adaptive);
        QFETCH(double, h);
        QString refused;
        const fieldlab::SolverDef def = solverOf(options, &refused);
        QCOMPARE(refused, message);
        if (!message.isEmpty())
            return;
        QCOMPARE(def.adaptive, adaptive);
        QCOMPARE(def.h, h);
        QCOMPARE(fieldlab::isAdaptive(def), adaptive);
    }

    /// The same integrator on the command line and in a scene file is the same run: as many steps,
    /// rejections and evaluations (the loader and the options choose the mode by one rule).
    void optionsAndSceneFileRunTheSameSteps_data()
    {
        QTest::addColumn<QString>("options");
        QTest::addColumn<QString>("integrator");
        QTest::newRow("dopri5, a mixed tolerance") << "--method dopri5 --atol 1e-10 --rtol 1e-10"
                                                   << "{\"method\": \"dopri5\", \"atol\": 1e-10, \"rtol\": 1e-10}";
        QTest::newRow("dopri5, defaults") << "--method dopri5" << "{\"method\": \"dopri5\"}";
        QTest::newRow("dopri5, h the first try")
            << "--method dopri5 --h 0.5 --tol 1e-8" << "{\"method\": \"dopri5\", \"h\": 0.5, \"tol\": 1e-8}";
        QTest::newRow("bs23, an absolute tolerance") << "--method bs23 --tol 1e-7" << "{\"method\": \"bs23\", \"tol\": 1e-7}";
        QTest::newRow("radau5, a mixed tolerance")
            << "--method radau5 --atol 1e-8 --rtol 1e-8" << "{\"method\": \"radau5\", \"atol\": 1e-8, \"rtol\": 1e-8}";
        QTest::newRow("dopri5 fixed") << "--method dopri5 --fixed --h 0.1"
                                      << "{\"method\": \"dopri5\", \"adaptive\": false, \"h\": 0.1}";
        QTest::newRow("rk4 step doubling") << "--method rk4 --adaptive --tol 1e-8"
                                           << "{\"method\": \"rk4\", \"adaptive\": true, \"tol\": 1e-8}";
    }

    void optionsAndSceneFileRunTheSameSteps()
    {
        QFETCH(QString, options);
        QFETCH(QString, integrator);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath(QStringLiteral("same.json"));
        {
            QFile out(file);
            QVERIFY(out.open(QIODevice::WriteOnly));
            out.write(("{\"fieldlab\": 1, \"field\": {\"kind\": \"preset\", \"name\": \"van-der-pol\"}, "
                       "\"seeds\": [[2, 0]], \"time\": {\"t0\": 0, \"t1\": 20}, \"integrators\": [" +
                       integrator + "]}")
                          .toUtf8());
        }
        const Outcome scene = runCli({QStringLiteral("solve"), QStringLiteral("--scene"), file, QStringLiteral("--format"),
                                      QStringLiteral("json")});
        QVERIFY2(scene.exitCode == 0, scene.err.constData());
        const Outcome direct = runCli(words("solve --preset van-der-pol --x0 2,0 --t1 20 --format json") +
                                      options.split(QLatin1Char(' ')));
        QVERIFY2(direct.exitCode == 0, direct.err.constData());
        const QJsonObject a = QJsonDocument::fromJson(scene.out).object()[QStringLiteral("runs")].toArray()[0]
                                  .toObject()[QStringLiteral("stats")].toObject();
        const QJsonObject b = QJsonDocument::fromJson(direct.out).object()[QStringLiteral("stats")].toObject();
        QVERIFY2(b[QStringLiteral("accepted")].toInt() > 10, direct.out.left(200).constData());
        for (const char *key : {"accepted", "rejected", "f_evals"})
            QVERIFY2(a[QLatin1String(key)].toInt() == b[QLatin1String(key)].toInt(),
                     qPrintable(QStringLiteral("%1: the scene file %2, the options %3")
                                    .arg(QLatin1String(key))
                                    .arg(a[QLatin1String(key)].toInt())
                                    .arg(b[QLatin1String(key)].toInt())));
    }

    // The same command gives the same bytes in every run. A typed field's Jacobian is derived by
    // GiNaC, which orders a sum's terms by hash values that follow addresses (different in each
    // process); printed in that order, the Jacobian's sums rounded differently from run to run and
    // radau5's steps on Arenstorf's typed field differed in every one of six runs. Printed in the
    // order of the terms' text, every run takes the same steps.
    void solveGivesTheSameBytesInEveryRun_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("step");
        QTest::newRow("radau5, tol 1e-8, to t = 3") << "radau5" << "--t1 3 --tol 1e-8";
        QTest::newRow("rodas4, tol 1e-8, to t = 3") << "rodas4" << "--t1 3 --tol 1e-8";
    }

    void solveGivesTheSameBytesInEveryRun()
    {
        QFETCH(QString, method);
        QFETCH(QString, step);
        // Arenstorf's typed form, as the preset writes it (the compiled preset has a hand-written J).
        const fieldlab::ExpressionDef arenstorf = fieldlab::expressionOfPreset("arenstorf");
        QStringList rhs, variables, args{"solve"};
        for (const std::string &text : arenstorf.rhs)
            rhs << QString::fromStdString(text);
        for (const std::string &name : arenstorf.variables)
            variables << QString::fromStdString(name);
        args << "--field" << rhs.join(", ") << "--vars" << variables.join(',');
        for (const auto &[name, value] : arenstorf.parameters)
            args << "--param" << QStringLiteral("%1=%2").arg(QString::fromStdString(name)).arg(value, 0, 'g', 17);
        args << "--x0" << "0.994,0,0,-2.00158510637908252240537862224" << "--method" << method << step.split(QLatin1Char(' '));
        const Outcome first = runCli(args);
        QCOMPARE(first.exitCode, 0);
        QVERIFY(first.out.count('\n') > 10);
        for (int run = 2; run <= 4; ++run) {
            const Outcome again = runCli(args);
            QCOMPARE(again.exitCode, 0);
            QVERIFY2(again.out == first.out, qPrintable(QStringLiteral("run %1 differs from run 1").arg(run)));
        }
    }

    void catalogsListEverything()
    {
        const Outcome methods = runCli({QStringLiteral("methods"), QStringLiteral("--format"), QStringLiteral("json")});
        QCOMPARE(methods.exitCode, 0);
        const QJsonArray list = QJsonDocument::fromJson(methods.out).array();
        QStringList names;
        for (const QJsonValue &m : list)
            names << m.toObject()["name"].toString();
        // Every method of the catalogue, in its order: the course's ten among them.
        QStringList catalogue;
        for (const fieldlab::MethodInfo &m : fieldlab::methodCatalog())
            catalogue << QString::fromStdString(m.name);
        QCOMPARE(names, catalogue);
        qsizetype at = -1;
        for (const char *name : {"euler", "midpoint", "trapezoid", "rk4", "bs23", "dopri5", "implicit-euler",
                                 "implicit-trapezoid", "implicit-midpoint", "radau5"}) {
            const qsizetype next = names.indexOf(QLatin1String(name));
            QVERIFY2(next > at, name);
            at = next;
        }
        const QJsonObject radau = list[names.indexOf(QLatin1String("radau5"))].toObject();
        QCOMPARE(radau["order"].toInt(), 5);
        QVERIFY(radau["l_stable"].toBool());
        QCOMPARE(list[0].toObject()["real_stability_limit"].toDouble(), 2.0);

        const Outcome presets = runCli({QStringLiteral("presets"), QStringLiteral("--format"), QStringLiteral("json")});
        QCOMPARE(presets.exitCode, 0);
        QStringList presetNames;
        for (const QJsonValue &p : QJsonDocument::fromJson(presets.out).array())
            presetNames << p.toObject()["name"].toString();
        for (const char *name : {"rotation", "decay", "stiff-drift", "harmonic", "damped-spring", "pendulum",
                                 "van-der-pol", "vdpol-testset", "lotka-volterra", "fitzhugh-nagumo", "arenstorf",
                                 "robertson", "brusselator", "saddle", "spiral-sink", "center"})
            QVERIFY2(presetNames.contains(QLatin1String(name)), name);
    }

    void everyCommandHasHelp_data()
    {
        QTest::addColumn<QString>("command");
        for (const char *c : {"solve", "methods", "presets", "demo"})
            QTest::newRow(c) << QString::fromLatin1(c);
    }

    void everyCommandHasHelp()
    {
        QFETCH(QString, command);
        const Outcome o = runCli({command, QStringLiteral("--help")});
        QCOMPARE(o.exitCode, 0);
        QVERIFY(o.out.contains("usage: fieldlab-cli " + command.toUtf8()));
    }

    void demoShowsTheCourseFacts()
    {
        const Outcome o = runCli({QStringLiteral("demo")});
        QCOMPARE(o.exitCode, 0);
        QVERIFY(o.out.contains("diverges (h > 2/k)"));
        QVERIFY(o.out.contains("oscillates (1/k < h < 2/k)"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
