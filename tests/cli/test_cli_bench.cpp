// fieldlab-cli bench as a script sees it: the JSON contract (every key, h or tol null where it
// does not apply), failed points kept with their status, the table and CSV forms, a scene's seed
// and integrators, and --plot writing a picture of the default size — against theory where the
// numbers allow: Euler's error halves with h, RK4 costs four times Euler's evaluations at the same
// h, DOPRI5 closes the Arenstorf orbit at 1e-7 with about Hairer's 1430 evaluations.

#include "cli_process.h"

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

using Outcome = fieldlab::testing::CliOutcome;

Outcome runCli(const QStringList &args)
{
    return fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), args, 120000);
}

QStringList words(const QString &text) { return text.split(QLatin1Char(' '), Qt::SkipEmptyParts); }

QString scene(const char *file) { return QStringLiteral(FIELDLAB_SCENES_DIR "/") + QLatin1String(file); }

QList<QJsonObject> pointsOf(const QJsonObject &doc, const QString &method)
{
    QList<QJsonObject> list;
    for (const QJsonValue &v : doc["points"].toArray())
        if (v.toObject()["method"].toString() == method)
            list << v.toObject();
    return list;
}

} // namespace

class TestCliBench : public QObject {
    Q_OBJECT

private slots:
    void jsonHasTheContractShape()
    {
        const Outcome o = runCli(words("bench --preset rotation --x0 1,0 --t1 6.283185307179586 "
                                       "--methods euler,rk4,dopri5 --format json"));
        QVERIFY2(o.exitCode == 0, o.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        QCOMPARE(doc["problem"].toString(), QString("preset rotation"));
        QCOMPARE(doc["reference"].toString(), QString("exact"));
        const QJsonArray points = doc["points"].toArray();
        // The default sweeps (6 values of h, 7 tolerances) come first; each may continue past them
        // until its order shows.
        QVERIFY(pointsOf(doc, "euler").size() >= 6 && pointsOf(doc, "rk4").size() >= 6);
        QVERIFY(pointsOf(doc, "dopri5").size() >= 7);
        for (const QJsonValue &v : points) {
            const QJsonObject p = v.toObject();
            for (const char *key : {"method", "h", "tol", "error", "max_error", "f_evals", "jacobian_evals",
                                    "lu_decompositions", "wall_seconds", "status"})
                QVERIFY2(p.contains(QLatin1String(key)), key);
            const bool adaptive = p["method"].toString() == "dopri5";
            QCOMPARE(p["h"].isNull(), adaptive);
            QCOMPARE(p["tol"].isNull(), !adaptive);
            QCOMPARE(p["status"].toString(), QString("ok"));
            QVERIFY(p["error"].toDouble() > 0 && p["max_error"].toDouble() >= p["error"].toDouble());
            QCOMPARE(p["jacobian_evals"].toInt(), 0);
        }
        const auto euler = pointsOf(doc, "euler"), rk4 = pointsOf(doc, "rk4");
        for (int i = 0; i < 6; ++i) { // the same h for both: RK4 pays 4 evaluations per step, Euler 1
            QCOMPARE(rk4[i]["h"].toDouble(), euler[i]["h"].toDouble());
            QCOMPARE(rk4[i]["f_evals"].toInt(), 4 * euler[i]["f_evals"].toInt());
        }
        // Halving h halves Euler's error and divides RK4's by 16 (METHODS.md §2), at the small end.
        const double eulerRatio = euler[4]["error"].toDouble() / euler[5]["error"].toDouble();
        const double rk4Ratio = rk4[4]["error"].toDouble() / rk4[5]["error"].toDouble();
        QVERIFY2(std::abs(eulerRatio - 2) < 0.2, qPrintable(QString::number(eulerRatio)));
        QVERIFY2(std::abs(rk4Ratio - 16) < 1.6, qPrintable(QString::number(rk4Ratio)));
    }

    void failedPointKeepsItsStatus()
    {
        // Euler on decay k = 100: h = 0.1 and 0.05 are past 2/k and overflow over t ∈ [0, 40].
        const Outcome o = runCli(words("bench --preset decay --param k=100 --x0 1 --t1 40 --methods euler "
                                       "--sweep 0.1:0.003125:6 --format json"));
        QVERIFY2(o.exitCode == 0, o.err.constData()); // failed points are data, not a failure of bench
        const auto points = pointsOf(QJsonDocument::fromJson(o.out).object(), "euler");
        QCOMPARE(points.size(), 6);
        for (int i : {0, 1}) {
            QCOMPARE(points[i]["status"].toString(), QString("non-finite"));
            QVERIFY(points[i]["error"].isNull());
            QVERIFY(points[i]["max_error"].isNull());
            QVERIFY(points[i]["f_evals"].toInt() > 0);
        }
        QCOMPARE(points[5]["status"].toString(), QString("ok")); // h = 0.003125 < 1/k
        QVERIFY(points[5]["error"].isDouble());
    }

    void tableAndCsv()
    {
        const QString problem = "bench --preset harmonic --x0 1,0 --t1 10 --methods midpoint,dopri5";
        const Outcome csv = runCli(words(problem + " --format csv"));
        QCOMPARE(csv.exitCode, 0);
        const QList<QByteArray> lines = csv.out.trimmed().split('\n');
        QCOMPARE(lines.first(), QByteArray("method,h,tol,error,max_error,f_evals,jacobian_evals,lu_decompositions,"
                                           "wall_seconds,status"));
        QVERIFY(lines.size() >= 1 + 6 + 7);
        QVERIFY(lines[1].startsWith("midpoint,0.5,,")); // span/20, no tolerance
        QCOMPARE(int(std::count_if(lines.begin(), lines.end(), [](const QByteArray &l) { return l.startsWith("dopri5,,0.001,"); })), 1);
        for (int i = 1; i < lines.size(); ++i)
            QCOMPARE(lines[i].split(',').size(), 10);

        const Outcome table = runCli(words(problem));
        QCOMPARE(table.exitCode, 0);
        const QString text = QString::fromUtf8(table.out);
        QVERIFY(text.contains("errors against exact"));
        QVERIFY(text.count(QRegularExpression("^midpoint ", QRegularExpression::MultilineOption)) >= 6);
        QVERIFY(text.count(QRegularExpression("^dopri5 ", QRegularExpression::MultilineOption)) >= 7);
        QVERIFY2(text.contains(QRegularExpression("midpoint: 2\\.0\\d \\(order 2\\)")), table.out.constData());
    }

    void sceneUsesItsSeedSpanAndIntegrators()
    {
        const Outcome o = runCli({"bench", "--scene", scene("10-arenstorf.json"), "--format", "json"});
        QVERIFY2(o.exitCode == 0, o.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        QCOMPARE(doc["problem"].toString(), QString("Arenstorf orbit: fixed steps versus adaptive"));
        // dopri5 at 1e-10 first, tightened as the sweeps reached its accuracy.
        QVERIFY2(doc["reference"].toString().startsWith("dopri5 at 1e-1"), qPrintable(doc["reference"].toString()));
        QCOMPARE(doc["t1"].toDouble(), 17.065216560157964);
        const auto rk4 = pointsOf(doc, "rk4"), dopri5 = pointsOf(doc, "dopri5");
        QVERIFY(rk4.size() >= 6);
        QVERIFY(dopri5.size() >= 7);
        // Swept through the scene's own settings: rk4's h = 0.01 third, dopri5's 1e-7 fifth (the
        // decades from 1e-3 down to 1e-9, as tight as a sweep goes against a 1e-10 reference).
        QVERIFY(std::abs(rk4[2]["h"].toDouble() / 0.01 - 1) < 1e-9);
        QVERIFY(std::abs(dopri5[4]["tol"].toDouble() / 1e-7 - 1) < 1e-9);
        QVERIFY(std::abs(dopri5[6]["tol"].toDouble() / 1e-9 - 1) < 1e-9);
        const int evaluations = dopri5[4]["f_evals"].toInt();
        QVERIFY2(std::abs(evaluations - 1430) < 0.05 * 1430, qPrintable(QString::number(evaluations)));

        const Outcome methods = runCli({"bench", "--scene", scene("10-arenstorf.json"), "--methods", "bs23",
                                        "--sweep", "1e-4:1e-6:3", "--format", "csv"});
        QCOMPARE(methods.exitCode, 0);
        QCOMPARE(methods.out.trimmed().split('\n').size(), 1 + 3);
        QVERIFY(methods.out.contains("\nbs23,,0.0001,"));
    }

    // Per method the fitted order, the points it used and why the others were left out; the
    // reference's tolerance and its own estimated error. Each row: the problem, a method, its
    // nominal order, and whether it must show it (fixed steps on a smooth closed form) or may say
    // "no asymptotic range" (Stiff drift, where every error is at round-off or diverged).
    void jsonReportsEachFit_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("nominal");
        QTest::addColumn<bool>("mustFit");
        QTest::addColumn<double>("tolerance"); // of the fitted order around the nominal one
        const QStringList gaussian = words("--field -2*t*x --vars x --x0 1 --t1 2");
        QTest::newRow("gaussian rk4") << gaussian + words("--methods rk4") << "rk4" << 4 << true << 0.1;
        QTest::newRow("gaussian midpoint") << gaussian + words("--methods midpoint") << "midpoint" << 2 << true << 0.3;
        QTest::newRow("logistic euler") << words("--field x*(1-x) --vars x --x0 0.1 --t1 6 --methods euler")
                                        << "euler" << 1 << true << 0.3;
        QTest::newRow("stiff drift euler") << QStringList{"--scene", scene("03-stiff-drift.json"), "--methods", "euler"}
                                           << "euler" << 1 << false << 0.3;
    }
    void jsonReportsEachFit()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, method);
        QFETCH(int, nominal);
        QFETCH(bool, mustFit);
        QFETCH(double, tolerance);
        const Outcome o = runCli(QStringList{"bench"} + args + words("--format json"));
        QVERIFY2(o.exitCode == 0, o.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(o.out).object();
        for (const char *key : {"reference_tolerance", "reference_error", "reference_max_error", "reference_solves",
                                "solution_scale"})
            QVERIFY2(doc.contains(QLatin1String(key)), key);
        const bool exact = doc["reference"].toString() == "exact";
        QCOMPARE(doc["reference_tolerance"].isNull(), exact);
        if (!exact) // a solve's error is estimated, and below its tolerance's size
            QVERIFY(doc["reference_error"].toDouble() > 0 && doc["reference_error"].toDouble() < 1e-8);
        const QJsonArray points = doc["points"].toArray();
        const QJsonArray orders = doc["orders"].toArray();
        QCOMPARE(orders.size(), 1);
        const QJsonObject fit = orders[0].toObject();
        QCOMPARE(fit["method"].toString(), method);
        QCOMPARE(fit["nominal_order"].toInt(), nominal);
        QCOMPARE(fit["against"].toString(), QString("h"));
        // Every point of the method once: used, or left out with its reason.
        QList<int> seen;
        for (const QJsonValue &v : fit["points_used"].toArray()) {
            seen << v.toInt();
            QCOMPARE(points[v.toInt()].toObject()["fit"].toString(), QString("used"));
        }
        for (const QJsonValue &v : fit["left_out"].toArray()) {
            const QJsonObject left = v.toObject();
            seen << left["point"].toInt();
            QVERIFY(!left["reason"].toString().isEmpty());
            QCOMPARE(points[left["point"].toInt()].toObject()["fit"].toString(), left["reason"].toString());
            // Within 10 × the reference's error: left out as at the reference's accuracy.
            const QJsonObject p = points[left["point"].toInt()].toObject();
            if (p["error"].isDouble() && p["error"].toDouble() <= 10 * doc["reference_error"].toDouble())
                QCOMPARE(left["reason"].toString(), QString("at the reference's accuracy"));
        }
        std::sort(seen.begin(), seen.end());
        QCOMPARE(seen.size(), points.size());
        for (int i = 0; i < seen.size(); ++i)
            QCOMPARE(seen[i], i);
        const bool asymptotic = fit["asymptotic"].toBool();
        QCOMPARE(fit["fitted_order"].isNull(), !asymptotic);
        if (mustFit)
            QVERIFY2(asymptotic, qPrintable(fit["label"].toString()));
        if (asymptotic) {
            const double order = fit["fitted_order"].toDouble();
            QVERIFY2(std::abs(order - nominal) <= tolerance, qPrintable(fit["label"].toString()));
            QVERIFY(fit["points_used"].toArray().size() >= 4);
            QCOMPARE(fit["label"].toString(),
                     QString("%1: %2 (order %3)").arg(method).arg(order, 0, 'f', 2).arg(nominal));
        } else {
            QCOMPARE(fit["label"].toString(), method + ": no asymptotic range in this sweep");
            QVERIFY(fit["points_used"].toArray().isEmpty());
        }
    }

    // bench and solve run an adaptive method the same way (its own first step): the same f.
    void adaptiveCostsWhatSolveCosts_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("problem");
        QTest::newRow("dopri5 harmonic") << "dopri5" << "--preset harmonic --x0 1,0 --t1 10";
        QTest::newRow("bs23 harmonic") << "bs23" << "--preset harmonic --x0 1,0 --t1 10";
        QTest::newRow("radau5 van der pol") << "radau5" << "--preset van-der-pol --x0 2,0 --t1 5";
    }
    void adaptiveCostsWhatSolveCosts()
    {
        QFETCH(QString, method);
        QFETCH(QString, problem);
        const Outcome bench = runCli(words("bench " + problem + " --methods " + method +
                                           " --sweep 1e-6:1e-6:2 --format json"));
        QVERIFY2(bench.exitCode == 0, bench.err.constData());
        const int benchEvals = QJsonDocument::fromJson(bench.out).object()["points"].toArray()[0].toObject()["f_evals"].toInt();
        const Outcome solve = runCli(words("solve " + problem + " --method " + method +
                                           " --atol 1e-6 --rtol 1e-6 --format json"));
        QVERIFY2(solve.exitCode == 0, solve.err.constData());
        const int solveEvals = QJsonDocument::fromJson(solve.out).object()["stats"].toObject()["f_evals"].toInt();
        QVERIFY(solveEvals > 0);
        QCOMPARE(benchEvals, solveEvals);
    }

    void helpNamesTheNorm()
    {
        const Outcome o = runCli(words("bench --help"));
        QCOMPARE(o.exitCode, 0);
        QVERIFY(o.out.contains("||x(t1) - x_ref(t1)||_inf"));
        QVERIFY(o.out.contains("asymptotic range"));
    }

    void badInputNamesTheOption_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("option");
        QTest::newRow("seed past the seeds") << QStringList{"--scene", scene("01-euler-spiral.json"), "--seed", "5"} << "--seed";
        QTest::newRow("unknown method") << words("--preset rotation --x0 1,0 --t1 1 --methods euler,rk5") << "--methods";
        QTest::newRow("sweep count") << words("--preset rotation --x0 1,0 --t1 1 --sweep 0.1:0.01:1") << "--sweep";
        QTest::newRow("sweep shape") << words("--preset rotation --x0 1,0 --t1 1 --sweep 0.1:0.01") << "--sweep";
        QTest::newRow("plot extension") << words("--preset rotation --x0 1,0 --t1 1 --plot out.gif") << "--plot";
        QTest::newRow("format") << words("--preset rotation --x0 1,0 --t1 1 --format xml") << "--format";
    }

    void badInputNamesTheOption()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, option);
        const Outcome o = runCli(QStringList{"bench"} + args);
        QCOMPARE(o.exitCode, 2);
        QVERIFY2(o.err.contains(option.toUtf8()), o.err.constData());
    }

    void plotWritesThePictureAtTheDefaultSize()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath("bench.png"), svg = dir.filePath("bench.svg");
        const Outcome o = runCli(words("bench --preset rotation --x0 1,0 --t1 6.283185307179586 --methods euler,rk4 "
                                       "--plot " + png));
        QVERIFY2(o.exitCode == 0, o.err.constData());
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 800));
        // Not blank: the curves' colours are there (Okabe–Ito vermillion, Euler's).
        bool vermillion = false;
        for (int y = 0; y < image.height() && !vermillion; y += 2)
            for (int x = 0; x < image.width() && !vermillion; x += 2)
                vermillion = image.pixelColor(x, y) == QColor("#d55e00");
        QVERIFY(vermillion);
        QCOMPARE(runCli(words("bench --preset rotation --x0 1,0 --t1 1 --methods rk4 --plot " + svg)).exitCode, 0);
        QFile file(svg);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("<svg"));
    }
};

QTEST_MAIN(TestCliBench)
#include "test_cli_bench.moc"
