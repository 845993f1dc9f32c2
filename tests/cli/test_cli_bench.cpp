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
