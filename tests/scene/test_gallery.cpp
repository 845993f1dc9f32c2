// The gallery of lessons (resources/scenes): every scene loads, builds, says what it teaches, and
// when solved ends every run exactly as its integrator's "expect" says.

#include "fieldlab/integrator_style.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "stiff_references.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fieldlab {

namespace {

QString scenesDir() { return QStringLiteral(FIELDLAB_SCENES_DIR); }

QStringList galleryFiles()
{
    return QDir(scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
}

/// Sentences: runs of text ending in '.', '!' or '?' followed by a space or the end ("6.663" is
/// not an end).
int sentenceCount(const std::string &text)
{
    static const QRegularExpression end(QStringLiteral("[.!?](\\s|$)"));
    return int(QString::fromStdString(text).count(end));
}

void addSceneRows()
{
    QTest::addColumn<QString>("file");
    for (const QString &f : galleryFiles())
        QTest::newRow(qPrintable(f)) << QDir(scenesDir()).filePath(f);
}

} // namespace

class TestGallery : public QObject {
    Q_OBJECT

    double m_solveSeconds = 0;
    int m_solved = 0;

private slots:
    void galleryHasItsLessons()
    {
        const QStringList files = galleryFiles();
        QVERIFY2(files.size() >= 16, qPrintable(QStringLiteral("%1 scenes in %2").arg(files.size()).arg(scenesDir())));
        QVERIFY2(files.first().startsWith(QStringLiteral("01-")), qPrintable(files.first()));
        const Scene first = loadSceneFile(QDir(scenesDir()).filePath(files.first()).toStdString());
        const auto *preset = std::get_if<PresetFieldDef>(&first.field);
        QVERIFY2(preset != nullptr && preset->name == "rotation",
                 qPrintable(files.first() + QStringLiteral(": not the rotation preset")));
        bool euler = false;
        for (const IntegratorDef &i : first.integrators)
            euler |= i.solver.method == "euler";
        QVERIFY2(euler, qPrintable(files.first() + QStringLiteral(": races no Euler integrator")));
        QVERIFY2(QString::fromStdString(first.title).contains(QStringLiteral("Euler")), first.title.c_str());
    }

    void integratorsKeepTheirStepMode_data() { addSceneRows(); }

    /// The gallery loads to the runs it always had (issue 15, the same defaults everywhere): an
    /// integrator's mode is its "adaptive" key where it has one, and otherwise what builds before
    /// the one rule gave a file without it (fixed, but for radau5); h is the file's, or 0 (automatic).
    void integratorsKeepTheirStepMode()
    {
        QFETCH(QString, file);
        QFile raw(file);
        QVERIFY(raw.open(QIODevice::ReadOnly));
        const QJsonArray written = QJsonDocument::fromJson(raw.readAll()).object()[QStringLiteral("integrators")].toArray();
        const Scene scene = loadSceneFile(file.toStdString());
        QCOMPARE(scene.integrators.size(), std::size_t(written.size()));
        for (qsizetype i = 0; i < written.size(); ++i) {
            const QJsonObject keys = written[i].toObject();
            const SolverDef &s = scene.integrators[std::size_t(i)].solver;
            const bool before = keys.contains(QStringLiteral("adaptive")) ? keys[QStringLiteral("adaptive")].toBool()
                                                                          : s.method == "radau5";
            QVERIFY2(s.adaptive == before, qPrintable(QStringLiteral("integrators[%1] (%2): adaptive %3, was %4")
                                                          .arg(i).arg(QString::fromStdString(s.method))
                                                          .arg(s.adaptive).arg(before)));
            QCOMPARE(s.h, keys[QStringLiteral("h")].toDouble(0));
        }
    }

    void sceneIsComplete_data() { addSceneRows(); }

    void sceneIsComplete()
    {
        QFETCH(QString, file);
        Scene scene;
        try {
            scene = loadSceneFile(file.toStdString());
        } catch (const SceneError &e) {
            QFAIL(e.what());
        }
        std::unique_ptr<System> system;
        try {
            system = buildSystem(scene.field);
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("the field does not build: ") + e.what()));
        }
        QVERIFY2(!QString::fromStdString(scene.title).trimmed().isEmpty(), "no title");
        QVERIFY2(scene.title != "Untitled", "the title is the default");
        // The seeds, or for a particle scene the one state its particles give (what solveScene runs).
        const std::vector<std::vector<double>> starts = initialStates(scene);
        const bool particles = std::get_if<ParticlesDef>(&scene.field) != nullptr;
        QVERIFY2(particles || !scene.seeds.empty(), "no seed");
        QVERIFY2(!starts.empty(), "no initial state");
        QVERIFY2(!scene.integrators.empty(), "no integrator");
        for (std::size_t i = 0; i < starts.size(); ++i)
            QVERIFY2(int(starts[i].size()) == system->dimension(),
                     qPrintable(QStringLiteral("initial state %1 has %2 components, the field %3")
                                    .arg(i).arg(starts[i].size()).arg(system->dimension())));
        // One colour per method in every lesson: no lesson picks its own, and two rows of one
        // method differ by their dashes.
        QSet<QPair<QString, int>> looks;
        for (std::size_t i = 0; i < scene.integrators.size(); ++i) {
            QVERIFY2(scene.integrators[i].color.empty(),
                     qPrintable(QStringLiteral("integrators[%1] chooses the colour %2, not its method's").arg(i).arg(QString::fromStdString(scene.integrators[i].color))));
            const IntegratorStyle style = integratorStyle(scene.integrators, i);
            QCOMPARE(style.color, methodColor(scene.integrators[i].solver.method));
            const QPair<QString, int> look{QString::fromStdString(style.color), style.variant};
            QVERIFY2(!looks.contains(look), qPrintable(QStringLiteral("integrators[%1] looks like an earlier row").arg(i)));
            looks.insert(look);
        }
    }

    void descriptionSaysWhatItTeaches_data() { addSceneRows(); }

    /// At least two sentences: what is on screen, and what to look for.
    void descriptionSaysWhatItTeaches()
    {
        QFETCH(QString, file);
        const Scene scene = loadSceneFile(file.toStdString());
        const int sentences = sentenceCount(scene.description);
        QVERIFY2(sentences >= 2, qPrintable(QStringLiteral("%1 sentence(s): \"%2\"")
                                                .arg(sentences).arg(QString::fromStdString(scene.description))));
    }

    void lessonTextsAreWritten_data() { addSceneRows(); }

    /// What a student does and what they should see, shown over the canvas (View ▸ What to Look
    /// For): both present, each at least one whole sentence.
    void lessonTextsAreWritten()
    {
        QFETCH(QString, file);
        const Scene scene = loadSceneFile(file.toStdString());
        for (const auto &[key, text] : {std::pair{"what_to_do", &scene.whatToDo}, std::pair{"what_to_look_for", &scene.whatToLookFor}}) {
            QVERIFY2(!QString::fromStdString(*text).trimmed().isEmpty(), qPrintable(QStringLiteral("no \"%1\"").arg(key)));
            QVERIFY2(sentenceCount(*text) >= 1,
                     qPrintable(QStringLiteral("\"%1\" is not a sentence: \"%2\"").arg(key, QString::fromStdString(*text))));
        }
    }

    void solvesAsTheLessonSays_data() { addSceneRows(); }

    /// Every step kept: each run ends with exactly the status its integrator expects; each "ok"
    /// run reaches t1 exactly with finite samples only.
    void solvesAsTheLessonSays()
    {
        QFETCH(QString, file);
        const Scene scene = loadSceneFile(file.toStdString());
        OutputDef output;
        output.kind = OutputDef::Kind::EveryStep;
        QElapsedTimer timer;
        timer.start();
        const std::vector<SceneRun> runs = solveScene(scene, output);
        const double seconds = timer.nsecsElapsed() * 1e-9;
        m_solveSeconds += seconds;
        ++m_solved;

        std::size_t enabled = 0;
        for (const IntegratorDef &i : scene.integrators)
            enabled += i.enabled;
        const std::vector<std::vector<double>> starts = initialStates(scene);
        QCOMPARE(runs.size(), enabled * starts.size());
        QString summary;
        for (const SceneRun &run : runs) {
            const IntegratorDef &def = scene.integrators[run.integrator];
            const QString who = QStringLiteral("integrators[%1] (%2) on initial state %3")
                                    .arg(run.integrator).arg(QString::fromStdString(def.solver.method)).arg(run.seed);
            const std::string status = runStatusName(run.result.status);
            summary += QStringLiteral(" %1:%2").arg(QString::fromStdString(def.solver.method), QString::fromStdString(status));
            QVERIFY2(status == def.expect,
                     qPrintable(QStringLiteral("%1 ended '%2' (%3), the lesson expects '%4'")
                                    .arg(who, QString::fromStdString(status), QString::fromStdString(run.result.message),
                                         QString::fromStdString(def.expect))));
            if (def.expect != "ok")
                continue;
            const Trajectory &t = run.trajectory;
            QVERIFY2(t.size() >= 2, qPrintable(who + QStringLiteral(": %1 samples").arg(t.size())));
            QVERIFY2(t.times.front() == scene.time.t0, qPrintable(who + QStringLiteral(": starts at %1").arg(t.times.front())));
            QVERIFY2(std::equal(starts[run.seed].begin(), starts[run.seed].end(), t.states.begin()),
                     qPrintable(who + QStringLiteral(": the first sample is not the initial state")));
            for (std::size_t k = 0; k < t.states.size(); ++k)
                QVERIFY2(std::isfinite(t.states[k]),
                         qPrintable(who + QStringLiteral(": sample %1 at t = %2 is %3")
                                              .arg(k / std::size_t(t.dimension)).arg(t.times[k / std::size_t(t.dimension)])
                                              .arg(t.states[k])));
            for (double time : t.times)
                QVERIFY2(std::isfinite(time), qPrintable(who + QStringLiteral(": a non-finite time")));
            QVERIFY2(t.times.back() == scene.time.t1 && run.result.tEnd == scene.time.t1,
                     qPrintable(who + QStringLiteral(": ends at t = %1 (tEnd %2), not t1 = %3")
                                          .arg(t.times.back(), 0, 'g', 17).arg(run.result.tEnd, 0, 'g', 17)
                                          .arg(scene.time.t1, 0, 'g', 17)));
        }
        qInfo("%.1f ms:%s", seconds * 1e3, qPrintable(summary));
    }

    /// Lesson 25, the 8th-order pair on Arenstorf at 1e-10: its numbers as the window makes them
    /// (displayOutput: frames every 0.02 on each pair's dense output, where dop853 pays 3 more
    /// evaluations on each step that holds a frame), and the texts that state them.
    void arenstorfDop853Lesson()
    {
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("25-arenstorf-dop853.json")).toStdString());
        struct Figures {
            std::int64_t fEvals = 0, accepted = 0, rejected = 0;
            double closing = NAN;
        };
        const auto solve = [&scene](const std::string &method) {
            Figures figures;
            for (const SceneRun &run : solveScene(scene, [&scene](const IntegratorDef &i) { return displayOutput(scene, i); }))
                if (scene.integrators[run.integrator].solver.method == method) {
                    const RunStats &stats = run.result.stats;
                    figures = {stats.fEvals, stats.accepted, stats.rejected, NAN};
                    const Trajectory &t = run.trajectory;
                    const double *end = &t.states[t.states.size() - std::size_t(t.dimension)];
                    figures.closing = std::hypot(end[0] - scene.seeds[0][0], end[1] - scene.seeds[0][1]);
                }
            return figures;
        };
        const Figures high = solve("dop853"), low = solve("dopri5");
        qInfo("1e-10: dop853 %lld f (%lld accepted, %lld rejected), closing %.3g; dopri5 %lld f (%lld, %lld), closing %.3g",
              (long long)high.fEvals, (long long)high.accepted, (long long)high.rejected, high.closing,
              (long long)low.fEvals, (long long)low.accepted, (long long)low.rejected, low.closing);
        const QString look = QString::fromStdString(scene.whatToLookFor);
        for (const QString &claim : {QString::number(high.fEvals), QString::number(high.accepted),
                                     QString::number(high.rejected), QString::number(low.fEvals)})
            QVERIFY2(look.contains(claim), qPrintable(QStringLiteral("what_to_look_for does not say %1: %2").arg(claim, look)));
        // "… 1.7 times as many": dopri5's count over dop853's, as the text rounds it.
        const QString ratio = QString::number(double(low.fEvals) / double(high.fEvals), 'f', 1);
        QVERIFY2(look.contains(ratio + QStringLiteral(" times")), qPrintable(QStringLiteral("no \"%1 times\" in %2").arg(ratio, look)));
        QVERIFY(high.fEvals < low.fEvals);
        // dopri5 ends farther from its start: "(1.6e-8 against 5.5e-9)".
        const auto sci = [](double v) {
            const int e = int(std::floor(std::log10(v)));
            return QString::number(v / std::pow(10.0, e), 'f', 1) + QStringLiteral("e") + QString::number(e);
        };
        QVERIFY2(high.closing < low.closing && look.contains(QStringLiteral("(%1 against %2)").arg(sci(low.closing), sci(high.closing))),
                 qPrintable(QStringLiteral("closing errors %1 (dop853) and %2 (dopri5)").arg(high.closing).arg(low.closing)));
        // What to do next: both at 1e-6, where the 8th order no longer pays and dopri5 needs fewer.
        for (IntegratorDef &i : scene.integrators)
            i.solver.tolerance = Tolerance::mixed(1e-6, 1e-6);
        const Figures loose8 = solve("dop853"), loose5 = solve("dopri5");
        qInfo("1e-6: dop853 %lld f, dopri5 %lld f", (long long)loose8.fEvals, (long long)loose5.fEvals);
        QVERIFY(loose5.fEvals < loose8.fEvals);
        for (const QString &claim : {QString::number(loose8.fEvals), QString::number(loose5.fEvals)})
            QVERIFY2(look.contains(claim), qPrintable(QStringLiteral("what_to_look_for does not say %1: %2").arg(claim, look)));
    }

    /// Lesson 24 (bdf against radau5 on Robertson): both reach the published y(1e11) within the
    /// tolerance (both within it: each works to an internal tolerance that makes it a bound on the
    /// global error, MethodEntry::toleranceExponent),
    /// bdf takes more steps than radau5 but fewer f evaluations per step, and the texts give the
    /// counts the runs make.
    void robertsonBdfLessonHoldsItsNumbers()
    {
        const Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("24-robertson-bdf.json")).toStdString());
        OutputDef output;
        output.kind = OutputDef::Kind::EveryStep;
        const std::vector<SceneRun> runs = solveScene(scene, output);
        QCOMPARE(runs.size(), std::size_t(2));
        const auto &reference = kRobertsonEnd;
        const QString texts = QString::fromStdString(scene.description + " " + scene.whatToLookFor);
        // 1234567 as the lessons write it: 1,234,567.
        auto grouped = [](std::int64_t v) {
            QString digits = QString::number(v);
            for (qsizetype at = digits.size() - 3; at > 0; at -= 3)
                digits.insert(at, QLatin1Char(','));
            return digits;
        };
        const RunStats *bdf = nullptr, *radau5 = nullptr;
        for (const SceneRun &run : runs) {
            const SolverDef &def = scene.integrators[run.integrator].solver;
            QVERIFY2(run.result.status == RunStatus::Ok, run.result.message.c_str());
            const Vector end = run.trajectory.state(run.trajectory.size() - 1);
            for (int i = 0; i < 3; ++i) {
                const double allowed = def.tolerance.atol + def.tolerance.rtol * std::abs(reference[i]);
                QVERIFY2(std::abs(end[i] - reference[i]) <= allowed,
                         qPrintable(QStringLiteral("%1: y%2 = %3, reference %4").arg(QString::fromStdString(def.method))
                                        .arg(i + 1).arg(end[i], 0, 'g', 16).arg(reference[i], 0, 'g', 16)));
            }
            const RunStats &stats = run.result.stats;
            (def.method == "bdf" ? bdf : radau5) = &stats;
            for (const std::int64_t count : {stats.accepted, stats.fEvals})
                QVERIFY2(texts.contains(grouped(count)),
                         qPrintable(QStringLiteral("%1's %2 is not in the lesson's texts")
                                        .arg(QString::fromStdString(def.method), grouped(count))));
        }
        QVERIFY(bdf != nullptr && radau5 != nullptr);
        QVERIFY2(bdf->accepted > 2 * radau5->accepted, "bdf takes more steps");
        QVERIFY2(double(bdf->fEvals) / double(bdf->accepted) < 0.5 * double(radau5->fEvals) / double(radau5->accepted),
                 "each bdf step is cheaper");
        QVERIFY2(texts.contains(grouped(bdf->orderChanges)) && texts.contains(grouped(bdf->luDecompositions)),
                 "bdf's order changes and LU decompositions are in the texts");
    }

    /// Lesson 26, Lorenz in 3-D: RK4 at h = 0.01 and dopri5 at 1e-9 from one seed, measured at the
    /// window's frames (displayOutput). Their distance stays below 0.1 up to t = 15, about the
    /// attractor's size after t = 25 (a mean of 5 to 20 over [25, 30]), grows tenfold in about 4 time
    /// units on [10, 20] (between 3 and 5.3), and the texts give the figures at t = 15 and 20 as the
    /// runs make them; halving RK4's h parts the runs later, but still before t1.
    void lorenzLessonPartsWaysAfterT20()
    {
        Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("26-lorenz-3d.json")).toStdString());
        QVERIFY(view3dActive(scene));
        // The distance between the two runs at each frame of the scene (both runs hold every frame).
        const auto distances = [&scene] {
            std::vector<std::pair<double, double>> d;
            const std::vector<SceneRun> runs =
                solveScene(scene, [&scene](const IntegratorDef &i) { return displayOutput(scene, i); });
            if (runs.size() != 2)
                return d;
            const Trajectory &a = runs[0].trajectory, &b = runs[1].trajectory;
            std::size_t j = 0;
            for (std::size_t i = 0; i < a.size(); ++i) {
                while (j < b.size() && b.times[j] < a.times[i])
                    ++j;
                if (j < b.size() && b.times[j] == a.times[i]) {
                    const Vector u = a.state(i), v = b.state(j);
                    d.emplace_back(a.times[i], (u - v).norm());
                }
            }
            return d;
        };
        const auto at = [](const std::vector<std::pair<double, double>> &d, double t) {
            for (const auto &[time, value] : d)
                if (std::abs(time - t) < 1e-9)
                    return value;
            return std::nan("");
        };
        const auto d = distances();
        QVERIFY(d.size() > 1000);
        double before15 = 0, late = 0;
        int lateCount = 0;
        double firstApart = NAN; // the first frame 1 unit apart
        for (const auto &[t, value] : d) {
            if (t <= 15)
                before15 = std::max(before15, value);
            if (t >= 25) {
                late += value;
                ++lateCount;
            }
            if (std::isnan(firstApart) && value > 1)
                firstApart = t;
        }
        late /= lateCount;
        const double d15 = at(d, 15), d20 = at(d, 20);
        const double tenfold = std::log(10.0) * 10 / std::log(d20 / at(d, 10));
        qInfo("Lorenz: max distance to t = 15 %.3g, d(15) %.3g, d(20) %.3g, mean on [25, 30] %.3g, 1 apart at t = %.4g, "
              "tenfold every %.3g", before15, d15, d20, late, firstApart, tenfold);
        QVERIFY2(before15 < 0.1 && d15 < 2e-2, qPrintable(QStringLiteral("%1, %2").arg(before15).arg(d15)));
        QVERIFY2(late > 5 && late < 20, qPrintable(QString::number(late)));
        QVERIFY2(firstApart > 17 && firstApart < 23, qPrintable(QString::number(firstApart)));
        QVERIFY2(tenfold > 3 && tenfold < 5.3, qPrintable(QString::number(tenfold)));
        const QString look = QString::fromStdString(scene.whatToLookFor);
        for (const QString &claim : {QStringLiteral("%1 apart at t = 15").arg(d15, 0, 'g', 2),
                                     QStringLiteral("within %1 of each other up to t = 15").arg(std::pow(10.0, std::ceil(std::log10(before15)))),
                                     QStringLiteral("%1 apart at t = 20").arg(d20, 0, 'g', 2),
                                     QStringLiteral("%1 apart on average after t = 25").arg(qRound(late)),
                                     QStringLiteral("tenfold every %1 time units").arg(qRound(tenfold))})
            QVERIFY2(look.contains(claim), qPrintable(QStringLiteral("what_to_look_for does not say \"%1\"").arg(claim)));
        // Halving h moves the parting later, not away.
        scene.integrators[0].solver.h /= 2;
        double halvedApart = NAN;
        for (const auto &[t, value] : distances())
            if (std::isnan(halvedApart) && value > 1)
                halvedApart = t;
        qInfo("h = 0.005: 1 apart at t = %.4g", halvedApart);
        QVERIFY2(halvedApart > firstApart && halvedApart < scene.time.t1, qPrintable(QString::number(halvedApart)));
    }

    /// Lesson 27, Robertson in 3-D with u = 10⁴ y2: the peak of u and its time, the run on the slow
    /// manifold 0.04 y1 = u y3 + 0.3 u² from t = 0.01 (within 0.02 %), the mass y1 + u/10⁴ + y3 = 1
    /// (to 1e-13), and the fast relaxation −∂u'/∂u = 10⁴ y3 + 6000 u above 1e3 on the manifold: the
    /// texts' figures, as the window's frames give them.
    void robertson3dLessonFollowsTheSlowManifold()
    {
        const Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("27-robertson-3d.json")).toStdString());
        QVERIFY(view3dActive(scene));
        const std::vector<SceneRun> runs =
            solveScene(scene, [&scene](const IntegratorDef &i) { return displayOutput(scene, i); });
        QCOMPARE(runs.size(), std::size_t(1));
        QVERIFY2(runs[0].result.status == RunStatus::Ok, runs[0].result.message.c_str());
        const Trajectory &t = runs[0].trajectory;
        double peak = 0, peakAt = 0, offManifold = 0, mass = 0, slowest = INFINITY;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const Vector x = t.state(i);
            const double y1 = x[0], u = x[1], y3 = x[2];
            if (u > peak) {
                peak = u;
                peakAt = t.times[i];
            }
            mass = std::max(mass, std::abs(y1 + 1e-4 * u + y3 - 1));
            if (t.times[i] >= 0.01) {
                offManifold = std::max(offManifold, std::abs(0.04 * y1 - u * y3 - 0.3 * u * u) / (0.04 * y1));
                slowest = std::min(slowest, 1e4 * y3 + 6000 * u);
            }
        }
        qInfo("Robertson 3-D: u peaks at %.4g at t = %.3g; off the manifold %.3g; mass %.3g; fastest rate at least %.3g",
              peak, peakAt, offManifold, mass, slowest);
        const QString look = QString::fromStdString(scene.whatToLookFor);
        QVERIFY(look.contains(QStringLiteral("By t = %1 u has climbed to %2").arg(peakAt, 0, 'g', 2).arg(peak, 0, 'g', 3)));
        QVERIFY(look.contains(QStringLiteral("y2 = %1e-5").arg(peak * 10, 0, 'g', 3)));
        QVERIFY2(offManifold < 2e-4, qPrintable(QString::number(offManifold)));
        QVERIFY2(mass < 1e-13, qPrintable(QString::number(mass)));
        QVERIFY2(slowest > 1e3, qPrintable(QString::number(slowest))); // "relaxes in under 1e-3 time units"
        QCOMPARE(scene.time.t1, 1e11);
    }

    /// Lesson 28, the cloth in 3-D (Baraff–Witkin's picture): a 3-D particle scene of 2,400
    /// components; implicit Euler's linearised step at h = 1/30 stays bounded for the whole span
    /// (one factorisation a step) while explicit Euler at the same h, and the RK4 row the lesson
    /// asks to add, end non-finite; the texts give the steps, where the sheet hangs and when each
    /// explicit run ends.
    void cloth3dLessonHoldsItsNumbers()
    {
        const Scene scene = loadSceneFile(QDir(scenesDir()).filePath(QStringLiteral("28-cloth-3d.json")).toStdString());
        const auto *particles = std::get_if<ParticlesDef>(&scene.field);
        QVERIFY(particles != nullptr);
        QCOMPARE(particles->dimension, 3);
        QVERIFY(view3dActive(scene)); // drawn in 3-D, y up
        QCOMPARE(scene.view.view3d->axes, (std::array<int, 3>{0, 2, 1}));
        const int count = int(particles->particles.size());
        QCOMPARE(count, 400);
        int pins = 0, springs = 0;
        for (const ParticleDef &p : particles->particles)
            pins += p.fixed ? 1 : 0;
        for (const EffectDef &e : particles->effects)
            springs += std::holds_alternative<SpringDef>(e) ? 1 : 0;
        QCOMPARE(pins, 2); // hanging from two corners
        const QString texts = QString::fromStdString(scene.description + " " + scene.whatToLookFor);
        QVERIFY2(QString::fromStdString(scene.whatToDo).contains(QStringLiteral("RK4 at h = 1/30")), scene.whatToDo.c_str());
        QVERIFY2(texts.contains(QStringLiteral("2,400 components")) && texts.contains(QStringLiteral("1,200 × 1,200")),
                 "the state's and the reduced system's sizes");
        OutputDef output;
        output.kind = OutputDef::Kind::EveryStep;
        Scene withRk4 = scene; // what_to_do: the row the student adds
        IntegratorDef rk4;
        rk4.solver = defaultSolverDef();
        rk4.solver.method = "rk4";
        rk4.solver.h = 1.0 / 30;
        withRk4.integrators.push_back(rk4);
        const std::vector<SceneRun> runs = solveScene(withRk4, output);
        QCOMPARE(runs.size(), std::size_t(3));
        auto says = [&texts](const QString &claim) {
            return texts.contains(claim) ? QString() : QStringLiteral("the texts do not say \"%1\"").arg(claim);
        };
        for (const SceneRun &run : runs) {
            const SolverDef &def = withRk4.integrators[run.integrator].solver;
            const RunStats &stats = run.result.stats;
            const QString who = QString::fromStdString(def.method);
            QCOMPARE(def.h, 1.0 / 30);
            QVERIFY(!def.adaptive);
            if (def.method == "implicit-euler") {
                QVERIFY2(run.result.status == RunStatus::Ok, qPrintable(who + ": " + QString::fromStdString(run.result.message)));
                QCOMPARE(def.newton.mode, NewtonMode::Linearized);
                QCOMPARE(stats.accepted, std::int64_t(std::llround((scene.time.t1 - scene.time.t0) * 30)));
                QCOMPARE(stats.luDecompositions, stats.accepted); // the course's one solve a step
                QString problem = says(QStringLiteral("takes %1 steps with one factorisation each").arg(stats.accepted));
                QVERIFY2(problem.isEmpty(), qPrintable(problem));
                // Bounded: every sample finite and within the sheet's reach from its pins.
                double lowest = 0, farthest = 0;
                for (std::size_t k = 0; k < run.trajectory.size(); ++k) {
                    const Vector X = run.trajectory.state(k);
                    QVERIFY2(X.allFinite(), "implicit Euler: a non-finite sample");
                    for (int i = 0; i < count; ++i)
                        farthest = std::max(farthest, (X.segment<3>(3 * i) - X.segment<3>(0)).norm());
                }
                const Vector end = run.trajectory.state(run.trajectory.size() - 1);
                for (int i = 0; i < count; ++i)
                    lowest = std::min(lowest, end[3 * i + 1]);
                // The soft springs stretch under the sheet's weight (it hangs 4.8 m below pins 3.8 m
                // apart), by less than half: a bound a run that diverged would cross.
                const double diagonal = 19 * 0.2 * std::sqrt(2.0);
                QVERIFY2(farthest <= 1.5 * diagonal, qPrintable(QStringLiteral("%1 m from the pin, the diagonal is %2 m").arg(farthest).arg(diagonal)));
                problem = says(QStringLiteral("lowest point at y = −%1 m").arg(-lowest, 0, 'f', 2));
                QVERIFY2(problem.isEmpty(), qPrintable(problem));
                // The middle of the pinned edge (particles 9 and 10, symmetric) sags between the pins.
                problem = says(QStringLiteral("sagging to y = %1 between the pins").arg(end[3 * 10 + 1], 0, 'f', 2));
                QVERIFY2(problem.isEmpty(), qPrintable(problem));
                qInfo("implicit Euler: %lld steps, %lld LU, lowest y %.3f, top middle y %.3f, farthest %.3f m",
                      (long long)stats.accepted, (long long)stats.luDecompositions, lowest, end[3 * 10 + 1], farthest);
            } else {
                QVERIFY2(run.result.status == RunStatus::NonFinite, qPrintable(who + ": " + QString::fromStdString(run.result.message)));
                QVERIFY(run.result.tEnd < scene.time.t1);
                const QString problem = says(QStringLiteral("non-finite%1 at t = %2").arg(def.method == "rk4" ? " sooner," : "")
                                                 .arg(run.result.tEnd, 0, 'f', 2));
                QVERIFY2(problem.isEmpty(), qPrintable(problem));
                qInfo("%s: non-finite at t = %.4f after %lld steps", def.method.c_str(), run.result.tEnd, (long long)stats.accepted);
            }
        }
        QVERIFY(springs > 0);
    }

    void cleanupTestCase()
    {
        qInfo("solveScene on %d gallery scenes: %.2f s in all", m_solved, m_solveSeconds);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestGallery)
#include "test_gallery.moc"
