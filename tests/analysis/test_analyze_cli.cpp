// fieldlab-cli analyze as a script sees it: the JSON contract on a gallery scene and on presets
// whose equilibria, nullclines and periods are known in closed form, and bad input refused by name.

#include "cli_process.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using Outcome = fieldlab::testing::CliOutcome;

/// The Van der Pol cycle's period at μ = 1 (Hairer, Nørsett and Wanner).
constexpr double kVanDerPolPeriod = 6.6632868593231;

Outcome analyze(const QStringList &args)
{
    return fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH), QStringList{"analyze"} + args, 120000);
}

QJsonObject analyzeJson(const QStringList &args)
{
    const Outcome o = analyze(args + QStringList{"--format", "json"});
    if (o.exitCode != 0)
        qWarning("exit %d: %s", o.exitCode, o.err.constData());
    return QJsonDocument::fromJson(o.out).object();
}

/// Complete elliptic integral of the first kind by the arithmetic–geometric mean: K = π / (2 AGM(1, k')).
double ellipticK(double k)
{
    double a = 1, b = std::sqrt(1 - k * k);
    for (int i = 0; i < 40; ++i) {
        const double m = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = m;
    }
    return std::numbers::pi / (2 * a);
}

} // namespace

class TestAnalyzeCli : public QObject {
    Q_OBJECT

private slots:
    void vanDerPolSceneHasTheContractShapeAndNumbers()
    {
        const QJsonObject doc = analyzeJson({"--scene", QStringLiteral(FIELDLAB_SCENES_DIR "/07-van-der-pol.json")});
        for (const char *key : {"equilibria", "nullclines", "orbits"})
            QVERIFY2(doc[QLatin1String(key)].isArray(), key);
        // One equilibrium, the origin: J = [[0, 1], [−1, μ]], λ = (μ ± i√(4 − μ²))/2 at μ = 1.
        const QJsonArray equilibria = doc["equilibria"].toArray();
        QCOMPARE(equilibria.size(), 1);
        const QJsonObject origin = equilibria[0].toObject();
        QCOMPARE(origin["kind"].toString(), QStringLiteral("unstable focus"));
        QVERIFY(std::hypot(origin["x"].toArray()[0].toDouble(), origin["x"].toArray()[1].toDouble()) < 1e-10);
        const QJsonArray lambda = origin["eigenvalues"].toArray();
        QCOMPARE(lambda.size(), 2);
        for (const QJsonValue &l : lambda) {
            QVERIFY(std::abs(l.toArray()[0].toDouble() - 0.5) < 1e-9);
            QVERIFY(std::abs(std::abs(l.toArray()[1].toDouble()) - std::sqrt(3.0) / 2) < 1e-9);
        }
        // f_x = y: the x axis across the view [-4, 4]; f_y = 0 on y = x/(1 − x²): three branches.
        const QJsonArray nullclines = doc["nullclines"].toArray();
        QCOMPARE(nullclines.size(), 2);
        QCOMPARE(nullclines[0].toObject()["component"].toInt(), 0);
        QCOMPARE(nullclines[0].toObject()["branches"].toInt(), 1);
        QVERIFY(std::abs(nullclines[0].toObject()["lengths"].toArray()[0].toDouble() - 8) < 1e-9);
        QCOMPARE(nullclines[1].toObject()["component"].toInt(), 1);
        QCOMPARE(nullclines[1].toObject()["branches"].toInt(), 3);
        // Both seeds, inside and outside, settle on the same attracting cycle.
        const QJsonArray orbits = doc["orbits"].toArray();
        QCOMPARE(orbits.size(), 2);
        for (int j = 0; j < 2; ++j) {
            const QJsonObject orbit = orbits[j].toObject();
            QCOMPARE(orbit["seed"].toInt(), j);
            QVERIFY2(std::abs(orbit["period"].toDouble() - kVanDerPolPeriod) < 1e-6 * kVanDerPolPeriod,
                     qPrintable(QString::number(orbit["period"].toDouble(), 'g', 15)));
            QCOMPARE(orbit["stable"].toBool(), true);
            QCOMPARE(orbit["stability"].toString(), QStringLiteral("attracting"));
        }
    }

    void aParticleSceneAtRestHasNoIsolatedEquilibrium()
    {
        // The chain's drawn plane is particle 0's position, whose f is its velocity, held at 0:
        // f_x = f_y = 0 everywhere in the view, a continuum, not 144 equilibria; no seeds, no orbits.
        const QJsonObject doc = analyzeJson({"--scene", QStringLiteral(FIELDLAB_SCENES_DIR "/19-stiff-spring-chain.json")});
        QCOMPARE(doc["equilibria_continuum"].toBool(), true);
        QCOMPARE(doc["equilibria"].toArray().size(), 0);
        QCOMPARE(doc["orbits"].toArray().size(), 0);
        QCOMPARE(doc["nullclines"].toArray()[0].toObject()["branches"].toInt(), 0);
        QCOMPARE(analyzeJson({"--preset", "van-der-pol"})["equilibria_continuum"].toBool(), false);
    }

    void pendulumPresetSaddlesCentreAndPeriod()
    {
        const QJsonObject doc = analyzeJson({"--preset", "pendulum", "--view", "-4:4:-4:4", "--x0", "1,0"});
        // θ = −π, 0, π: saddles λ = ±√(g/L), a centre λ = ±i√(g/L) (g = 9.81, L = 1).
        const double w = std::sqrt(9.81);
        const QJsonArray equilibria = doc["equilibria"].toArray();
        QCOMPARE(equilibria.size(), 3);
        const char *kinds[] = {"saddle", "centre", "saddle"};
        for (int k = 0; k < 3; ++k) {
            const QJsonObject e = equilibria[k].toObject();
            QCOMPARE(e["kind"].toString(), QString::fromLatin1(kinds[k]));
            QVERIFY(std::abs(e["x"].toArray()[0].toDouble() - (k - 1) * std::numbers::pi) < 1e-9);
            for (const QJsonValue &l : e["eigenvalues"].toArray())
                QVERIFY(std::abs(std::hypot(l.toArray()[0].toDouble(), l.toArray()[1].toDouble()) - w) < 1e-7);
        }
        // f_θ = ω: the θ axis; f_ω = −(g/L) sin θ: the lines θ = −π, 0, π, each the view's height.
        const QJsonArray nullclines = doc["nullclines"].toArray();
        QCOMPARE(nullclines[0].toObject()["branches"].toInt(), 1);
        QCOMPARE(nullclines[1].toObject()["branches"].toInt(), 3);
        for (const QJsonValue &length : nullclines[1].toObject()["lengths"].toArray())
            QVERIFY(std::abs(length.toDouble() - 8) < 1e-9);
        // Amplitude 1 rad: T = 4 K(sin ½)/√(g/L), one of the centre's neutral orbits.
        const QJsonArray orbits = doc["orbits"].toArray();
        QCOMPARE(orbits.size(), 1);
        const QJsonObject orbit = orbits[0].toObject();
        const double period = 4 * ellipticK(std::sin(0.5)) / w;
        QVERIFY2(std::abs(orbit["period"].toDouble() - period) < 1e-8 * period,
                 qPrintable(QStringLiteral("%1 against %2").arg(orbit["period"].toDouble(), 0, 'g', 15).arg(period, 0, 'g', 15)));
        QCOMPARE(orbit["stable"].toBool(), false);
        QCOMPARE(orbit["stability"].toString(), QStringLiteral("neutral"));
    }

    void aRepellingCycleOfATypedField()
    {
        // Van der Pol with time reversed: the same cycle, repelling; the focus at the origin attracts.
        const QJsonObject doc = analyzeJson({"--field", "-y, -((1 - x^2)*y - x)", "--x0", "0.1,0", "--grid", "50"});
        QCOMPARE(doc["equilibria"].toArray()[0].toObject()["kind"].toString(), QStringLiteral("stable focus"));
        const QJsonObject orbit = doc["orbits"].toArray()[0].toObject();
        QVERIFY(std::abs(orbit["period"].toDouble() - kVanDerPolPeriod) < 1e-6 * kVanDerPolPeriod);
        QCOMPARE(orbit["stable"].toBool(), false);
        QCOMPARE(orbit["stability"].toString(), QStringLiteral("repelling"));
        QCOMPARE(orbit["backward"].toBool(), true);
    }

    void aStronglyAttractingCycleHasItsPositiveMultiplier_data()
    {
        QTest::addColumn<QString>("rhs");
        QTest::addColumn<double>("logMultiplier");
        // The Hopf normal form r' = r(μ − r²), θ' = ω: the cycle r = √μ, div f = −2μ on it, so
        // ln m = −4πμ/ω (a difference of returns gave −8e-12 for such an m).
        QTest::newRow("μ = 3, ω = 1: ln m = −12π") << "3*x - y - x*(x^2 + y^2), x + 3*y - y*(x^2 + y^2)"
                                                   << -12 * std::numbers::pi;
        QTest::newRow("μ = 5, ω = 2: ln m = −10π") << "5*x - 2*y - x*(x^2 + y^2), 2*x + 5*y - y*(x^2 + y^2)"
                                                   << -10 * std::numbers::pi;
        // Time reversed: found backward, repelling, ln m = +4πμ/ω = 2π at μ = 1, ω = 2.
        QTest::newRow("μ = 1, ω = 2 reversed: ln m = 2π") << "-(x - 2*y - x*(x^2 + y^2)), -(2*x + y - y*(x^2 + y^2))"
                                                          << 2 * std::numbers::pi;
    }

    void aStronglyAttractingCycleHasItsPositiveMultiplier()
    {
        QFETCH(QString, rhs);
        QFETCH(double, logMultiplier);
        const QJsonObject doc = analyzeJson({"--field", rhs, "--x0", "0.5,0", "--grid", "20"});
        const QJsonArray orbits = doc["orbits"].toArray();
        QCOMPARE(orbits.size(), 1);
        const QJsonObject orbit = orbits[0].toObject();
        QCOMPARE(orbit["multiplier_method"].toString(), QStringLiteral("divergence integral"));
        const double lm = orbit["log_multiplier"].toDouble();
        QVERIFY2(std::abs(lm - logMultiplier) < 1e-7 * std::abs(logMultiplier), qPrintable(QString::number(lm, 'g', 15)));
        QVERIFY(orbit["multiplier"].toDouble() > 0);
        QVERIFY(std::abs(orbit["multiplier"].toDouble() - std::exp(logMultiplier)) < 1e-6 * std::exp(logMultiplier));
        QVERIFY(std::abs(orbit["characteristic_exponent"].toDouble() - lm / orbit["period"].toDouble()) < 1e-12 * std::abs(lm));
        QCOMPARE(orbit["stable"].toBool(), logMultiplier < 0);
        QCOMPARE(orbit["backward"].toBool(), logMultiplier > 0);
    }

    void crossingNullclinesAreWholeLines_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QList<double>>("fx"); // lengths of the f_x branches, ascending
        QTest::addColumn<QList<double>>("fy");
        // x = 0 and y = 0.3 in the ±4 view: two lines of length 8 (the tracer said 7.68 and 8.28).
        QTest::newRow("x(y − 0.3)") << QStringList{"--field", "x*(y - 0.3), 1"} << QList<double>{8, 8} << QList<double>{};
        // Lotka–Volterra: x = 0 and y = α/β; y = 0 and x = γ/δ, each crossing the other.
        QTest::newRow("Lotka–Volterra, ±4") << QStringList{"--preset", "lotka-volterra"} << QList<double>{8, 8}
                                            << QList<double>{8, 8};
        QTest::newRow("Lotka–Volterra from the origin")
            << QStringList{"--preset", "lotka-volterra", "--view", "0:6:0:6"} << QList<double>{6, 6} << QList<double>{6, 6};
    }

    void crossingNullclinesAreWholeLines()
    {
        QFETCH(QStringList, args);
        QFETCH(QList<double>, fx);
        QFETCH(QList<double>, fy);
        const QJsonArray nullclines = analyzeJson(args + QStringList{"--x0", "1,1"})["nullclines"].toArray();
        const QList<double> expected[2] = {fx, fy};
        for (int c = 0; c < 2; ++c) {
            const QJsonObject nc = nullclines[c].toObject();
            QCOMPARE(nc["branches"].toInt(), int(expected[c].size()));
            QList<double> lengths;
            for (const QJsonValue &v : nc["lengths"].toArray())
                lengths.push_back(v.toDouble());
            std::sort(lengths.begin(), lengths.end());
            for (qsizetype k = 0; k < lengths.size(); ++k)
                QVERIFY2(std::abs(lengths[k] - expected[c][k]) < 1e-9, qPrintable(QString::number(lengths[k], 'g', 15)));
        }
    }

    void nullclinesOfOtherAxesNameTheirComponent()
    {
        // x' = y, y' = z − x, z' = x² + y² − 1 drawn in (x, z) at y = 0.5: f_x = 0.5 never vanishes;
        // f_z = 0 on x² = 0.75, the lines x = ±√0.75 across the view's height 4.
        const QJsonObject doc = analyzeJson({"--field", "y, z - x, x^2 + y^2 - 1", "--vars", "x,y,z", "--axes", "0,2",
                                             "--x0", "0,0.5,0", "--view", "-2:2:-2:2", "--grid", "64"});
        QCOMPARE(doc["axes"].toArray()[1].toInt(), 2);
        const QJsonArray nullclines = doc["nullclines"].toArray();
        QCOMPARE(nullclines[0].toObject()["component"].toInt(), 0);
        QCOMPARE(nullclines[0].toObject()["branches"].toInt(), 0);
        const QJsonObject fz = nullclines[1].toObject();
        QCOMPARE(fz["component"].toInt(), 1);
        QCOMPARE(fz["index"].toInt(), 2);
        QCOMPARE(fz["variable"].toString(), QStringLiteral("z"));
        QCOMPARE(fz["branches"].toInt(), 2);
        for (const QJsonValue &length : fz["lengths"].toArray())
            QVERIFY(std::abs(length.toDouble() - 4) < 1e-9);
    }

    void equilibriaCarryTheirJacobian()
    {
        // J at each equilibrium, its trace and determinant, from the symbolic Jacobian of the typed
        // field: the double well (y, x − x³ − 0.3y) has foci at (±1, 0) with J = [[0, 1], [−2, −0.3]],
        // λ = −0.15 ± i√1.9775 — the same to rounding at both (differences gave 1.4062360951 and
        // 1.4062361269).
        const QJsonObject doc = analyzeJson({"--field", "y, x - x^3 - 0.3*y", "--view", "-2:2:-2:2"});
        QCOMPARE(doc["jacobian_method"].toString(), QStringLiteral("symbolic"));
        const QJsonArray symbolic = doc["jacobian_symbolic"].toArray();
        QCOMPARE(symbolic[0].toArray()[0].toString(), QStringLiteral("0"));
        QCOMPARE(symbolic[0].toArray()[1].toString(), QStringLiteral("1"));
        QCOMPARE(symbolic[1].toArray()[0].toString(), QStringLiteral("1 - 3*x^2"));
        QCOMPARE(symbolic[1].toArray()[1].toString(), QStringLiteral("-3/10"));
        const QJsonArray equilibria = doc["equilibria"].toArray();
        QCOMPARE(equilibria.size(), 3);
        int foci = 0;
        for (const QJsonValue &value : equilibria) {
            const QJsonObject e = value.toObject();
            const double x = e["x"].toArray()[0].toDouble();
            const QJsonArray J = e["jacobian"].toArray();
            QCOMPARE(J.size(), 2);
            QVERIFY(std::abs(J[1].toArray()[0].toDouble() - (1 - 3 * x * x)) <= 1e-12);
            QVERIFY(std::abs(e["trace"].toDouble() + 0.3) <= 1e-12);
            if (std::abs(x) < 0.5) {
                QVERIFY(std::abs(e["determinant"].toDouble() + 1) <= 1e-12);
                continue;
            }
            ++foci;
            QVERIFY(std::abs(e["determinant"].toDouble() - 2) <= 1e-12);
            for (const QJsonValue &lambda : e["eigenvalues"].toArray())
                QVERIFY2(std::abs(std::abs(lambda.toArray()[1].toDouble()) - std::sqrt(1.9775)) <= 1e-12,
                         qPrintable(QString::number(lambda.toArray()[1].toDouble(), 'g', 17)));
        }
        QCOMPARE(foci, 2);
        // A compiled preset's Jacobian is its own, written by hand.
        QCOMPARE(analyzeJson({"--preset", "van-der-pol"})["jacobian_method"].toString(), QStringLiteral("analytic"));
    }

    void seedsWithoutAnOrbitSayWhy()
    {
        // A saddle: every trajectory but the stable manifold leaves; nothing closes.
        const QJsonObject doc = analyzeJson({"--field", "x, -y", "--x0", "1,1", "--orbit-time", "50"});
        QCOMPARE(doc["orbits"].toArray().size(), 0);
        const QJsonArray none = doc["no_orbit"].toArray();
        QCOMPARE(none.size(), 1);
        QCOMPARE(none[0].toObject()["seed"].toInt(), 0);
        QVERIFY(!none[0].toObject()["message"].toString().isEmpty());
    }

    void tableNamesEachPart()
    {
        const Outcome o = analyze({"--preset", "van-der-pol"});
        QCOMPARE(o.exitCode, 0);
        const QString text = QString::fromUtf8(o.out);
        QVERIFY2(text.contains("equilibria: 1") && text.contains("unstable focus"), o.out.constData());
        QVERIFY2(text.contains("Jacobian: analytic") && text.contains("trace 1, det 1"), o.out.constData());
        QVERIFY2(text.contains("dy/dt = 0: 3 branches"), o.out.constData());
        QVERIFY2(text.contains("period 6.66328685"), o.out.constData());
        QVERIFY2(text.contains("attracting"), o.out.constData());
    }

    void curvesOfEquilibriaInJson_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<int>("curves");
        QTest::addColumn<double>("length"); // exact, in the view [-4, 4]²
        QTest::addColumn<int>("isolated");
        QTest::newRow("line y = x") << "x - y, 2*(x - y)" << 1 << 8 * std::sqrt(2.0) << 0;
        QTest::newRow("x axis") << "y, -y" << 1 << 8.0 << 0;
        QTest::newRow("x axis of y(x^2+y^2-1), -y") << "y*(x^2+y^2-1), -y" << 1 << 8.0 << 0;
        QTest::newRow("circle") << "x^2+y^2-1, 0" << 1 << 2 * std::numbers::pi << 0;
        // (x − 1)(y − x), (x − 1)(x + y): the line x = 1 (height 8), and off it y = x = −y, the origin,
        // with J = [[1, −1], [−1, −1]]: λ = ±√2, an isolated saddle.
        QTest::newRow("line x = 1 and a saddle") << "(x-1)*(y-x), (x-1)*(x+y)" << 1 << 8.0 << 1;
    }

    void curvesOfEquilibriaInJson()
    {
        QFETCH(QString, field);
        QFETCH(int, curves);
        QFETCH(double, length);
        QFETCH(int, isolated);
        const QJsonObject doc = analyzeJson({"--field", field});
        QCOMPARE(doc["equilibria_continuum"].toBool(), true);
        QCOMPARE(doc["equilibria_whole_view"].toBool(), false);
        const QJsonArray found = doc["equilibrium_curves"].toArray();
        QCOMPARE(found.size(), curves);
        double total = 0;
        for (const QJsonValue &c : found) {
            const QJsonArray points = c.toObject()["points"].toArray();
            QVERIFY(points.size() >= 2);
            // The JSON's length is the chords' sum of its points.
            double chords = 0;
            for (qsizetype k = 1; k < points.size(); ++k)
                chords += std::hypot(points[k].toArray()[0].toDouble() - points[k - 1].toArray()[0].toDouble(),
                                     points[k].toArray()[1].toDouble() - points[k - 1].toArray()[1].toDouble());
            if (c.toObject()["closed"].toBool())
                chords += std::hypot(points.first().toArray()[0].toDouble() - points.last().toArray()[0].toDouble(),
                                     points.first().toArray()[1].toDouble() - points.last().toArray()[1].toDouble());
            QVERIFY(std::abs(chords - c.toObject()["length"].toDouble()) <= 1e-9 * chords);
            total += chords;
        }
        // Chords of 0.0113 (10⁻³ of the diagonal) under-run the unit circle by 5e-6 of its length.
        QVERIFY2(std::abs(total - length) <= 1e-4 * length, qPrintable(QString::number(total, 'g', 12)));
        const QJsonArray points = doc["equilibria"].toArray();
        QCOMPARE(points.size(), isolated);
        for (const QJsonValue &e : points)
            QVERIFY(std::hypot(e.toObject()["x"].toArray()[0].toDouble(), e.toObject()["x"].toArray()[1].toDouble()) < 1e-12);
    }

    void kindsTheLinearisationLeavesOpen_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("kind");
        QTest::newRow("star") << "-x, -y" << "stable star node";
        QTest::newRow("Jordan") << "x+y, y" << "unstable degenerate node";
        QTest::newRow("saddle-node") << "x^2, -y" << "saddle-node";
        QTest::newRow("weak focus, r' = r^3") << "-y + x*(x^2+y^2), x + y*(x^2+y^2)" << "unstable weak focus";
        QTest::newRow("weak focus, r' = -r^3") << "-y - x*(x^2+y^2), x - y*(x^2+y^2)" << "stable weak focus";
        QTest::newRow("harmonic oscillator") << "y, -x" << "centre";
    }

    void kindsTheLinearisationLeavesOpen()
    {
        QFETCH(QString, field);
        QFETCH(QString, kind);
        const QJsonObject doc = analyzeJson({"--field", field, "--view", "-1:1:-1:1"});
        const QJsonArray equilibria = doc["equilibria"].toArray();
        QCOMPARE(equilibria.size(), 1);
        const QJsonObject e = equilibria[0].toObject();
        QCOMPARE(e["kind"].toString(), kind);
        if (kind.contains(QStringLiteral("weak focus")) || kind == QStringLiteral("centre") || kind == QStringLiteral("saddle-node"))
            QVERIFY(!e["evidence"].toString().isEmpty());
        if (kind.contains(QStringLiteral("weak focus")))
            QVERIFY(std::abs(std::abs(e["lyapunov_coefficient"].toDouble()) - 1) <= 1e-9); // r' = ±r³: a = ±1
    }

    void aDrawnFieldsZeroAreaIsNotListedPointByPoint()
    {
        // The drawn field vanishes far from its strokes: an area of equilibria, not 44 "degenerate"
        // points nor continuation curves wandering in it; its one vortex stays, undecided or not.
        const QJsonObject doc = analyzeJson({"--scene", QStringLiteral(FIELDLAB_SCENES_DIR "/15-drawn-field.json")});
        QCOMPARE(doc["equilibria_area"].toBool(), true);
        QCOMPARE(doc["equilibria_continuum"].toBool(), true);
        for (const QJsonValue &e : doc["equilibria"].toArray())
            QVERIFY(e.toObject()["kind"].toString() != QStringLiteral("non-isolated"));
        QVERIFY(doc["equilibria"].toArray().size() <= 2);
        QVERIFY(doc["equilibrium_curves"].toArray().size() <= 4);
    }

    void aHugeViewFindsTheUnitScaleOrigin()
    {
        // ±1e300: the view's own grid starts at ±8e298; the nested grids around 0 find the focus.
        const QJsonObject doc = analyzeJson({"--preset", "van-der-pol", "--view=-1e300:1e300:-1e300:1e300"});
        const QJsonArray equilibria = doc["equilibria"].toArray();
        QCOMPARE(equilibria.size(), 1);
        QCOMPARE(equilibria[0].toObject()["kind"].toString(), QStringLiteral("unstable focus"));
        QVERIFY(std::hypot(equilibria[0].toObject()["x"].toArray()[0].toDouble(), equilibria[0].toObject()["x"].toArray()[1].toDouble()) < 1e-12);
    }

    void aSceneWiderThanADoubleIsRefusedByAnalyzeAndRender()
    {
        // view.x = ±1.7e308: max − min = inf, every point would map to the picture's corner.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("huge.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"fieldlab": 1, "field": {"kind": "preset", "name": "van-der-pol"},
                      "view": {"x": [-1.7e308, 1.7e308], "y": [-4, 4]}})");
        file.close();
        const Outcome a = analyze({"--scene", path});
        QCOMPARE(a.exitCode, 2);
        QVERIFY2(a.err.contains("view.x") && a.err.contains("wider than a double"), a.err.constData());
        const Outcome r = fieldlab::testing::runCliProcess(QStringLiteral(FIELDLAB_CLI_PATH),
                                                           {"render", path, "-o", dir.filePath(QStringLiteral("huge.png"))}, 120000);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("view.x"), r.err.constData());
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("huge.png"))));
    }

    void badInputIsRefusedByName_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        QTest::newRow("no field") << QStringList{} << "--preset or --field";
        QTest::newRow("view of three numbers") << QStringList{"--preset", "rotation", "--view", "0:1:2"} << "--view";
        QTest::newRow("empty view") << QStringList{"--preset", "rotation", "--view", "1:0:0:1"} << "XMIN must be below";
        QTest::newRow("seed of the wrong size") << QStringList{"--preset", "rotation", "--x0", "1,2,3"} << "--x0: seed 0";
        QTest::newRow("axes out of range") << QStringList{"--preset", "rotation", "--axes", "0,2"} << "--axes";
        QTest::newRow("grid too fine") << QStringList{"--preset", "rotation", "--grid", "5000"} << "--grid";
        QTest::newRow("orbit time") << QStringList{"--preset", "rotation", "--orbit-time", "0"} << "--orbit-time";
        QTest::newRow("a line, not a plane") << QStringList{"--preset", "decay"} << "a phase plane needs 2";
        QTest::newRow("scene and preset") << QStringList{"--scene", FIELDLAB_SCENES_DIR "/07-van-der-pol.json", "--preset", "rotation"} << "--preset: not with --scene";
        QTest::newRow("missing scene") << QStringList{"--scene", "/nonexistent.json"} << "--scene";
        QTest::newRow("format") << QStringList{"--preset", "rotation", "--format", "csv"} << "--format";
        QTest::newRow("view wider than a double") << QStringList{"--preset", "van-der-pol", "--view=-1.7e308:1.7e308:-1:1"}
                                                  << "--view -1.7e+308:1.7e+308:-1:1: its width or diagonal overflows";
    }

    void badInputIsRefusedByName()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        const Outcome o = analyze(args);
        QCOMPARE(o.exitCode, 2);
        QVERIFY2(QString::fromUtf8(o.err).contains(named), o.err.constData());
        QVERIFY(o.out.isEmpty());
    }

    void helpDocumentsTheDefaults()
    {
        const Outcome o = analyze({"--help"});
        QCOMPARE(o.exitCode, 0);
        for (const char *word : {"--view", "-4:4:-4:4", "--x0", "repeatable", "--scene", "\"orbits\"", "repels"})
            QVERIFY2(o.out.contains(word), word);
    }
};

QTEST_GUILESS_MAIN(TestAnalyzeCli)
#include "test_analyze_cli.moc"
