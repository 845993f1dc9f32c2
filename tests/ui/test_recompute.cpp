// Editing one integrator recomputes only its runs: ComputeEngine::started() grows by exactly the
// number of seeds, the other integrators keep the very same RunOutcome objects, and the edited
// integrator's new runs use the new step. The edit goes through the integrators panel's h cell
// (the StepSizeEditor the user types into) or through its integratorEdited signal.

#include "ui_support.h"
#include "window_fixture.h"

#include "widgets/integrators_panel.h"

#include "fieldlab/methods.h"

#include <QAbstractButton>
#include "widgets/step_size_editor.h"
#include <QHeaderView>
#include <QTableWidget>
#include <QTest>

#include <memory>
#include <optional>

namespace fieldlab {

using namespace testing;

namespace {

using Outcomes = std::map<std::pair<std::size_t, std::size_t>, std::shared_ptr<const RunOutcome>>;

} // namespace

class TestRecompute : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

private slots:
    void init()
    {
        QVERIFY(showWindow(m_window));
    }

    void cleanup() { m_window.reset(); }

    void changingOneStepRecomputesOnlyThatIntegrator_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<int>("extraSeeds");
        QTest::addColumn<int>("row");
        QTest::addColumn<bool>("throughSpinBox");
        QTest::addColumn<double>("h");
        QTest::newRow("euler spiral, rk4, spin box, 1 seed") << ":/scenes/01-euler-spiral.json" << 0 << 1 << true << 0.05;
        QTest::newRow("euler spiral, euler, spin box, 4 seeds") << ":/scenes/01-euler-spiral.json" << 3 << 0 << true << 0.03;
        QTest::newRow("euler spiral, implicit midpoint, signal, 3 seeds")
            << ":/scenes/01-euler-spiral.json" << 2 << 3 << false << 0.2;
        QTest::newRow("discontinuous, euler, spin box, 2 seeds") << ":/scenes/16-discontinuous.json" << 0 << 2 << true << 0.03;
        QTest::newRow("discontinuous, rk4, signal, 5 seeds") << ":/scenes/16-discontinuous.json" << 3 << 1 << false << 0.11;
        QTest::newRow("stiff drift, implicit euler, spin box") << ":/scenes/03-stiff-drift.json" << 1 << 2 << true << 0.05;
    }

    void changingOneStepRecomputesOnlyThatIntegrator()
    {
        QFETCH(QString, scene);
        QFETCH(int, extraSeeds);
        QFETCH(int, row);
        QFETCH(bool, throughSpinBox);
        QFETCH(double, h);
        QString error;
        QVERIFY2(m_window->openScene(scene, &error), qPrintable(error));
        const ViewDef &view = m_window->scene().view;
        const std::size_t initialSeeds = m_window->scene().seeds.size();
        for (int k = 0; k < extraSeeds; ++k) {
            // Seeds spread over the view's lower half.
            const double u = (k + 1.0) / (extraSeeds + 1.0);
            m_window->addSeed(QPointF(view.x[0] + u * (view.x[1] - view.x[0]), view.y[0] + 0.3 * (view.y[1] - view.y[0])));
        }
        ComputeEngine &engine = *m_window->engine();
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(engine, m_window->scene()), kComputeTimeoutMs);
        const std::size_t seeds = m_window->scene().seeds.size();
        QCOMPARE(seeds, initialSeeds + std::size_t(extraSeeds));
        const Outcomes before = engine.outcomes();
        QCOMPARE(before.size(), seeds * enabledIntegrators(m_window->scene()));
        const IntegratorDef original = m_window->scene().integrators[std::size_t(row)];
        QVERIFY2(!isAdaptive(original.solver), "the row edited is a fixed-step integrator");
        QVERIFY2(original.solver.h != h, "the new h differs");
        const int started = engine.started();

        if (throughSpinBox) {
            QTableWidget *table = m_window->integratorsPanel()->table();
            const int column = columnNamed(*table, QStringLiteral("h"));
            QVERIFY2(column >= 0, "the table has an h column");
            auto *spin = qobject_cast<StepSizeEditor *>(table->cellWidget(row, column));
            QVERIFY2(spin != nullptr, "the h cell is a StepSizeEditor");
            QCOMPARE(spin->value(), original.solver.h);
            spin->setValue(h);
        } else {
            IntegratorDef edited = original;
            edited.solver.h = h;
            emit m_window->integratorsPanel()->integratorEdited(row, edited);
        }

        // Started at once, one run per seed, and no more once everything has arrived.
        QVERIFY2(engine.started() - started == int(seeds),
                 qPrintable(QStringLiteral("%1 runs started for %2 seeds").arg(engine.started() - started).arg(seeds)));
        QTRY_VERIFY_WITH_TIMEOUT(allComplete(engine, m_window->scene()), kComputeTimeoutMs);
        QCOMPARE(engine.started() - started, int(seeds));
        QCOMPARE(m_window->scene().integrators[std::size_t(row)].solver.h, h);

        const Outcomes &after = engine.outcomes();
        QCOMPARE(after.size(), before.size());
        const TimeDef &time = m_window->scene().time;
        for (const auto &[key, outcome] : before) {
            const auto it = after.find(key);
            QVERIFY2(it != after.end(), qPrintable(QStringLiteral("outcome (%1, %2) is gone").arg(key.first).arg(key.second)));
            if (int(key.first) != row) {
                QVERIFY2(it->second == outcome,
                         qPrintable(QStringLiteral("integrator %1, seed %2 was recomputed").arg(key.first).arg(key.second)));
                continue;
            }
            QVERIFY2(it->second != outcome,
                     qPrintable(QStringLiteral("integrator %1, seed %2 was not recomputed").arg(key.first).arg(key.second)));
            // The new run took steps of the new size: ⌈(t1 − t0)/h⌉ of them, the last one shortened.
            const double span = std::abs(time.t1 - time.t0);
            const auto accepted = it->second->result.stats.accepted;
            if (it->second->result.status == RunStatus::Ok)
                QVERIFY2(std::abs(double(accepted) - span / h) <= 1.0,
                         qPrintable(QStringLiteral("integrator %1, seed %2: %3 steps over %4 at h = %5")
                                        .arg(key.first).arg(key.second).arg(accepted).arg(span).arg(h)));
            const std::vector<double> &seed = m_window->scene().seeds[key.second];
            QCOMPARE(it->second->trajectory.states[0], seed[0]);
            QCOMPARE(it->second->trajectory.states[1], seed[1]);
        }
    }

    void editingHKeepsEveryOtherSetting_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<int>("row");
        QTest::addColumn<double>("h");
        // Each row has a setting the table shows rounded: atol ≠ rtol (the table shows one
        // tolerance), or an h with more than the spin box's six decimals.
        QTest::newRow("robertson, implicit euler (atol 1e-10, rtol 1e-3)") << ":/scenes/11-robertson.json" << 1 << 2e-6;
        QTest::newRow("robertson, radau5 (atol 1e-10, rtol 1e-6)") << ":/scenes/11-robertson.json" << 0 << 1e-3;
        QTest::newRow("euler spiral, rk4") << ":/scenes/01-euler-spiral.json" << 1 << 0.05;
    }

    void editingHKeepsEveryOtherSetting()
    {
        QFETCH(QString, scene);
        QFETCH(int, row);
        QFETCH(double, h);
        QString error;
        QVERIFY2(m_window->openScene(scene, &error), qPrintable(error));
        const IntegratorDef original = m_window->scene().integrators[std::size_t(row)];
        QTableWidget *table = m_window->integratorsPanel()->table();
        auto *spin = qobject_cast<StepSizeEditor *>(table->cellWidget(row, columnNamed(*table, QStringLiteral("h"))));
        QVERIFY(spin != nullptr);

        std::optional<IntegratorDef> emitted;
        connect(m_window->integratorsPanel(), &IntegratorsPanel::integratorEdited, this,
                [&](int r, const IntegratorDef &def) {
                    if (r == row)
                        emitted = def;
                });
        spin->setValue(h);
        QVERIFY2(emitted.has_value(), "the panel emitted the edit");
        const SolverDef &a = original.solver, &b = emitted->solver;
        QCOMPARE(b.h, h);
        QCOMPARE(b.method, a.method);
        QCOMPARE(b.adaptive, a.adaptive);
        QCOMPARE(int(b.tolerance.mode), int(a.tolerance.mode));
        QVERIFY2(b.tolerance.atol == a.tolerance.atol && b.tolerance.rtol == a.tolerance.rtol && b.tolerance.tol == a.tolerance.tol,
                 qPrintable(QStringLiteral("tolerance was atol %1, rtol %2, tol %3; the edit of h made it atol %4, rtol %5, tol %6")
                                .arg(a.tolerance.atol).arg(a.tolerance.rtol).arg(a.tolerance.tol)
                                .arg(b.tolerance.atol).arg(b.tolerance.rtol).arg(b.tolerance.tol)));
        QCOMPARE(b.hmin, a.hmin);
        QCOMPARE(b.hmax, a.hmax);
        QCOMPARE(b.maxSteps, a.maxSteps);
        QCOMPARE(int(b.newton.mode), int(a.newton.mode));
        QCOMPARE(emitted->color, original.color);
        QCOMPARE(emitted->enabled, original.enabled);
        // And the window took it over.
        QCOMPARE(m_window->scene().integrators[std::size_t(row)].solver.h, h);
        QCOMPARE(m_window->scene().integrators[std::size_t(row)].solver.tolerance.atol, a.tolerance.atol);
    }

    void editingAnotherSettingKeepsAPreciseH()
    {
        // h = 1/60 has more digits than the spin box shows; toggling the row's method back and
        // forth must not round it to 0.016667.
        Scene scene = defaultScene();
        scene.integrators[1].solver.h = 1.0 / 60.0;
        m_window->setScene(scene);
        QTableWidget *table = m_window->integratorsPanel()->table();
        auto *enabled = qobject_cast<QAbstractButton *>(table->cellWidget(1, columnNamed(*table, QStringLiteral("On"))));
        QVERIFY(enabled != nullptr);
        enabled->click(); // off
        QCOMPARE(m_window->scene().integrators[1].enabled, false);
        enabled->click(); // on again
        QCOMPARE(m_window->scene().integrators[1].enabled, true);
        QVERIFY2(m_window->scene().integrators[1].solver.h == 1.0 / 60.0,
                 qPrintable(QStringLiteral("h became %1").arg(m_window->scene().integrators[1].solver.h, 0, 'g', 17)));
    }
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestRecompute)
#include "test_recompute.moc"
