// Step-size control (METHODS.md §3): the local error estimates have the order theory gives them,
// the global error falls with the tolerance at the rate theory predicts, the controller never
// evaluates f outside [t0, t1], and DOPRI5 on the Arenstorf orbit does what Hairer's code does.

#include "support.h"

#include "method_theory.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/step_controller.h"
#include "fieldlab/tolerance.h"

#include <QDebug>
#include <QList>
#include <QPointF>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

/// A field that remembers where it was evaluated (f itself stays a pure function of (x, t)).
class RecordingSystem final : public System {
public:
    explicit RecordingSystem(std::unique_ptr<System> inner) : m_inner(std::move(inner)) {}
    int dimension() const override { return m_inner->dimension(); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override
    {
        times.push_back(t);
        m_inner->evaluate(t, x, dxdt);
    }
    bool hasJacobian() const override { return m_inner->hasJacobian(); }
    void jacobian(double t, const Vector &x, Matrix &J) const override
    {
        times.push_back(t);
        m_inner->jacobian(t, x, J);
    }
    std::unique_ptr<System> clone() const override { return std::make_unique<RecordingSystem>(m_inner->clone()); }

    mutable std::vector<double> times;

private:
    std::unique_ptr<System> m_inner;
};

/// f(x) = J x with one entry per row of J, each a power of two (so f is exact in double): two
/// rotations (rates 1 and 2) and a decay (rate 1/2), the first n components.
class ExactLinearSystem final : public System {
public:
    explicit ExactLinearSystem(int n) : m_n(n) {}
    int dimension() const override { return m_n; }
    void evaluate(double, const Vector &x, Vector &dxdt) const override
    {
        dxdt.resize(m_n);
        for (int i = 0; i < m_n; ++i)
            dxdt[i] = rate(i) * x[partner(i)];
    }
    std::unique_ptr<System> clone() const override { return std::make_unique<ExactLinearSystem>(m_n); }

    /// (J x)ᵢ = rate(i) · x[partner(i)].
    static int partner(int i) { return i == 4 ? 4 : i ^ 1; }
    static double rate(int i)
    {
        static const double rates[] = {-1, 1, -2, 2, -0.5};
        return rates[i];
    }

private:
    int m_n;
};

/// A pair as its authors publish it: A with the FSAL stage's row last (= b), and b̂ over the
/// s stages, FSAL included (Bogacki & Shampine 1989; Dormand & Prince 1980, Hairer's DOPRI5).
struct PublishedPair {
    std::vector<std::vector<long double>> a;
    std::vector<long double> bHat;
};

/// The published pair of an embedded explicit method of the catalogue, or nullptr.
const PublishedPair *publishedPair(const QString &method)
{
    static const PublishedPair bs23{{{},
                                     {1.0L / 2},
                                     {0, 3.0L / 4},
                                     {2.0L / 9, 1.0L / 3, 4.0L / 9}},
                                    {7.0L / 24, 1.0L / 4, 1.0L / 3, 1.0L / 8}};
    static const PublishedPair dopri5{{{},
                                       {1.0L / 5},
                                       {3.0L / 40, 9.0L / 40},
                                       {44.0L / 45, -56.0L / 15, 32.0L / 9},
                                       {19372.0L / 6561, -25360.0L / 2187, 64448.0L / 6561, -212.0L / 729},
                                       {9017.0L / 3168, -355.0L / 33, 46732.0L / 5247, 49.0L / 176, -5103.0L / 18656},
                                       {35.0L / 384, 0, 500.0L / 1113, 125.0L / 192, -2187.0L / 6784, 11.0L / 84}},
                                      {5179.0L / 57600, 0, 7571.0L / 16695, 393.0L / 640, -92097.0L / 339200,
                                       187.0L / 2100, 1.0L / 40}};
    if (method == QLatin1String("bs23"))
        return &bs23;
    if (method == QLatin1String("dopri5"))
        return &dopri5;
    return nullptr;
}

} // namespace

class TestAdaptive : public QObject {
    Q_OBJECT

private slots:
    void internalToleranceNeverLooser_data()
    {
        QTest::addColumn<QString>("mode");
        QTest::addColumn<double>("a");
        QTest::addColumn<double>("r");
        QTest::addColumn<double>("exponent");
        QTest::addColumn<double>("expectA");
        QTest::addColumn<double>("expectR");
        // rtol' = rtol^e, atol' = rtol'·atol/rtol; a tightening exponent never loosens a tolerance
        // above 1, and rtol' stops at 100 ε (kSmallestRtol).
        QTest::newRow("mixed 1e-6, e 3/2") << "mixed" << 1e-9 << 1e-6 << 1.5 << 1e-12 << 1e-9;
        QTest::newRow("mixed 1e-10, e 3/2: floored at 100 ε") << "mixed" << 1e-12 << 1e-10 << 1.5
                                                              << kSmallestRtol * 1e-2 << kSmallestRtol;
        QTest::newRow("absolute 10, e 3/2: kept") << "absolute" << 10.0 << 0.0 << 1.5 << 10.0 << 0.0; // rtol unused
        QTest::newRow("absolute 1e-4, e 3/2") << "absolute" << 1e-4 << 0.0 << 1.5 << 1e-6 << 0.0;
        QTest::newRow("atol only 2, e 4/3: kept") << "mixed" << 2.0 << 0.0 << 4.0 / 3.0 << 2.0 << 0.0;
        QTest::newRow("mixed rtol 3, e 4/3: kept") << "mixed" << 3e-3 << 3.0 << 4.0 / 3.0 << 3e-3 << 3.0;
    }

    /// Tolerance::scaled, the internal tolerance of bdf and rosenbrock23: tighter, never looser
    /// than the user's, and never below what a double resolves.
    void internalToleranceNeverLooser()
    {
        QFETCH(QString, mode);
        QFETCH(double, a);
        QFETCH(double, r);
        QFETCH(double, exponent);
        QFETCH(double, expectA);
        QFETCH(double, expectR);
        const Tolerance user = mode == QLatin1String("absolute") ? Tolerance::absolute(a) : Tolerance::mixed(a, r);
        const Tolerance internal = user.scaled(1, exponent);
        const double gotA = mode == QLatin1String("absolute") ? internal.tol : internal.atol;
        QVERIFY2(std::abs(gotA - expectA) <= 1e-12 * expectA, qPrintable(QStringLiteral("a' = %1").arg(gotA, 0, 'g', 17)));
        if (mode == QLatin1String("mixed"))
            QVERIFY2(std::abs(internal.rtol - expectR) <= 1e-12 * expectR,
                     qPrintable(QStringLiteral("r' = %1").arg(internal.rtol, 0, 'g', 17)));
    }

    void embeddedEstimateOrder_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("estimateOrder"); // err = x1 − x̂1 = O(h^{q+1}), q the embedded order
        QTest::addColumn<int>("order");         // true local error of x1 = O(h^{p+1})
        QTest::addColumn<double>("h0");         // largest of five halvings, asymptotic range
        QTest::newRow("bs23") << "bs23" << 2 << 3 << 0.2;
        QTest::newRow("dopri5") << "dopri5" << 4 << 5 << 0.4;
    }

    void embeddedEstimateOrder()
    {
        // The pitfall of METHODS.md §9 (a flipped sign among DOPRI5's error coefficients): a wrong
        // e_i breaks Σ e_i = 0 or the order conditions of the embedded solution, and the estimate
        // drops to O(h) or O(h²). Measure it on single steps of a 2-D linear
        // system: ‖err‖ must shrink like h^{q+1}, and dominate the true local error of x1, which
        // shrinks like h^{p+1} (the estimate is conservative, as local extrapolation intends).
        // (The damped spring, not a scalar field: at a single point of a scalar field the leading
        // coefficient of the estimate can nearly vanish, which says nothing about the method.)
        QFETCH(QString, method);
        QFETCH(int, estimateOrder);
        QFETCH(int, order);
        QFETCH(double, h0);
        const auto system = makePreset("damped-spring");
        const Vector x0 = vec({1.0, 0.0});
        const double t0 = 0.7;
        std::vector<double> hs, estimates, trueErrors;
        for (int k = 0; k < 5; ++k) {
            const double h = h0 / double(1 << k);
            RunStats stats;
            Evaluator f(*system, stats);
            auto stepper = makeStepper(method.toStdString());
            stepper->reset(2);
            Vector x1(2), err(2);
            QVERIFY(stepper->step(f, t0, x0, h, x1, &err) == StepCode::Ok);
            hs.push_back(h);
            estimates.push_back(err.norm());
            trueErrors.push_back((x1 - exact(*system, t0, x0, t0 + h)).norm());
        }
        const double estimateSlope = logLogSlope(hs, estimates);
        const double trueSlope = logLogSlope(hs, trueErrors);
        QVERIFY2(std::abs(estimateSlope - (estimateOrder + 1)) <= 0.2,
                 msg(QStringLiteral("%1: ‖err‖ ∝ h^%2, expected h^%3; estimates %4")
                         .arg(method).arg(estimateSlope, 0, 'f', 3).arg(estimateOrder + 1).arg(list(estimates))));
        QVERIFY2(std::abs(trueSlope - (order + 1)) <= 0.3,
                 msg(QStringLiteral("%1: local error ∝ h^%2, expected h^%3; errors %4")
                         .arg(method).arg(trueSlope, 0, 'f', 3).arg(order + 1).arg(list(trueErrors))));
        for (std::size_t i = 0; i < hs.size(); ++i)
            QVERIFY2(estimates[i] > trueErrors[i],
                     msg(QStringLiteral("%1, h = %2: estimate %3 below the true local error %4")
                             .arg(method).arg(hs[i]).arg(estimates[i]).arg(trueErrors[i])));
    }

    void embeddedEstimateIsPublishedPair_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<int>("n"); // 2: the small-state path; 5: the general one
        QTest::addColumn<double>("h");
        // Every embedded explicit pair of the catalogue, each with its published coefficients here;
        // but dop853, whose code publishes its estimates as weights (ER, b − BHH) rather than a b̂,
        // and whose FSAL stage waits for acceptance: test_dop853 checks each estimate against the
        // true local error of x1 minus it (a flipped sign doubles that error).
        for (const std::string &name : catalogMethods(
                 [](const MethodInfo &i) { return i.errorOrder > 0 && !i.implicit && i.name != "dop853"; })) {
            const QString method = QString::fromStdString(name);
            QVERIFY2(publishedPair(method) != nullptr, qPrintable(method + QStringLiteral(": no published pair here")));
            for (int n : {2, 5})
                for (double h : {0.5, 0.2})
                    QTest::newRow(qPrintable(QStringLiteral("%1 n=%2 h=%3").arg(method).arg(n).arg(h))) << method << n << h;
        }
    }

    void embeddedEstimateIsPublishedPair()
    {
        // err is x1 − x̂1 of the published pair, sign included (METHODS.md §9): on f = J x, x1 and
        // x̂1 recomputed in long double from the papers' A, b and b̂ (not from e = b − b̂ as the
        // stepper has it). Agreement to 1e-15·|x0| is rounding (k in double is off by ~1e-16·|x|,
        // times |eᵢ| < 0.1); a coefficient wrong in its 14th digit, or a flipped sign, is not.
        QFETCH(QString, method);
        QFETCH(int, n);
        QFETCH(double, h);
        const PublishedPair &pair = *publishedPair(method);
        const ExactLinearSystem system(n);
        Vector x0(n);
        const double start[] = {0.6, 0.8, -0.3, 1.1, 0.9};
        for (int i = 0; i < n; ++i)
            x0[i] = start[i];
        const double t0 = 0.3;

        using Long = std::vector<long double>;
        const auto field = [&](const Long &x) {
            Long fx(std::size_t(n), 0);
            for (int i = 0; i < n; ++i)
                fx[std::size_t(i)] = (long double)ExactLinearSystem::rate(i) * x[std::size_t(ExactLinearSystem::partner(i))];
            return fx;
        };
        const auto combination = [&](const std::vector<Long> &k, const Long &w) {
            Long out(static_cast<std::size_t>(n), 0.0L);
            for (int i = 0; i < n; ++i) {
                long double sum = 0;
                for (std::size_t j = 0; j < w.size() && j < k.size(); ++j)
                    sum += w[j] * k[j][std::size_t(i)];
                out[std::size_t(i)] = (long double)x0[i] + (long double)h * sum;
            }
            return out;
        };
        const std::size_t s = pair.a.size();
        std::vector<Long> k;
        Long x(x0.data(), x0.data() + n);
        k.push_back(field(x));
        for (std::size_t i = 1; i < s; ++i) // the last, FSAL stage is evaluated at x1 = its row's sum
            k.push_back(field(combination(k, pair.a[i])));
        const Long x1Published = combination(k, pair.a[s - 1]);
        const Long xHat = combination(k, pair.bHat);

        RunStats stats;
        Evaluator f(system, stats);
        auto stepper = makeStepper(method.toStdString());
        stepper->reset(n);
        Vector x1(n), err(n);
        QVERIFY(stepper->step(f, t0, x0, h, x1, &err) == StepCode::Ok);
        QCOMPARE(stats.fEvals, std::int64_t(s)); // a first step: k1 and the FSAL stage included
        const double scale = x0.norm();
        double x1Gap = 0, errGap = 0, errSize = 0;
        for (int i = 0; i < n; ++i) {
            const long double published = x1Published[std::size_t(i)] - xHat[std::size_t(i)];
            x1Gap = std::max(x1Gap, double(std::abs((long double)x1[i] - x1Published[std::size_t(i)])));
            errGap = std::max(errGap, double(std::abs((long double)err[i] - published)));
            errSize = std::max(errSize, double(std::abs(published)));
        }
        QVERIFY2(errSize > 1e-9 * scale, msg(QStringLiteral("%1: the estimate %2 is too small to say anything").arg(method).arg(errSize)));
        QVERIFY2(x1Gap <= 1e-15 * scale, msg(QStringLiteral("%1: x1 is %2 from the published b's").arg(method).arg(x1Gap)));
        QVERIFY2(errGap <= 1e-15 * scale,
                 msg(QStringLiteral("%1: err is %2 from x1 − x̂1 = %3 (published b̂)").arg(method).arg(errGap).arg(errSize)));
    }

    void globalErrorFallsWithTolerance_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("slope");   // d log(global error) / d log(tol), from theory
        QTest::addColumn<double>("tightest");

        // Error per step control with h ∝ tol^{1/(q+1)} (q + 1 the order of the estimate):
        // - embedded pairs advance with the higher order p = q + 1 (local extrapolation): local
        //   error ∝ h^{p+1} ∝ tol^{(p+1)/p}, N ∝ tol^{-1/p} steps → global ∝ tol¹;
        // - step doubling estimates and keeps the two half steps of an order-p method:
        //   local error ∝ h^{p+1} ∝ tol, N ∝ tol^{-1/(p+1)} → global ∝ tol^{p/(p+1)};
        // - radau5 controls an O(h⁴) estimate against rtol' = 0.1·rtol^{2/3} and advances with
        //   order 5: h ∝ rtol^{1/6}, local ∝ h⁶ ∝ rtol → global ∝ rtol^{5/6}.
        // Every method of the catalogue; an order-1 method stops at 1e-6 (below, its steps number millions).
        for (const MethodInfo &info : methodCatalog()) {
            if (info.fixedOnly)
                continue; // ab4, abm4: no adaptive mode
            const testing::MethodTheory *theory = testing::methodTheory(info.name);
            QVERIFY2(theory != nullptr, qPrintable(QString::fromStdString(info.name + ": no row in method_theory.h")));
            const double p = theory->order;
            const bool doubling = !theory->embedded;
            // An embedded pair: h ∝ tol^α for its controller's exponent α (1/(q+1) for an estimate of
            // order q), global ∝ h^p: 1 for bs23, dopri5, rodas4 (p = q + 1) and dop853 (its combined
            // estimate is O(h⁸), α = 1/8); 2/3 for rosenbrock23, which advances with its lower order,
            // times the exponent of its internal tolerance (MethodEntry::toleranceExponent, 3/2): 1.
            // bdf, adams: a local error per step of the current order, h ∝ tol^{1/(q+1)}, N ∝ tol^{−1/(q+1)}
            // (CVODE's error-per-step test) → global ∝ tol^{q/(q+1)} at order q, near 1 as q rises;
            // bdf's test works to tol^{4/3} (its toleranceExponent): 0.9 · 4/3.
            const bool variableOrder = info.minOrder > 0;
            const MethodEntry &entry = *findMethodEntry(info.name);
            const double exponent = entry.controller.exponent;
            const double alpha = exponent > 0 ? exponent : 1.0 / (info.errorOrder + 1);
            const double slope = info.name == "radau5" ? 5.0 / 6.0
                                 : variableOrder       ? 0.9 * entry.toleranceExponent
                                 : doubling            ? p / (p + 1)
                                                       : p * alpha * entry.toleranceExponent;
            const QString row = QString::fromStdString(info.name) +
                                (variableOrder ? QStringLiteral(" (variable order)")
                                               : doubling ? QStringLiteral(" (step doubling)") : QString());
            QTest::newRow(qPrintable(row)) << QString::fromStdString(info.name) << slope << (p == 1 ? 1e-6 : 1e-9);
        }
    }

    void globalErrorFallsWithTolerance()
    {
        // The damped spring over ten time units: smooth, well conditioned (errors are damped,
        // not amplified), so the global error follows the local tolerance without distortion.
        QFETCH(QString, method);
        QFETCH(double, slope);
        QFETCH(double, tightest);
        const auto system = makePreset("damped-spring");
        const Vector x0 = vec({1, 0});
        const double t1 = 10;
        const Vector reference = exact(*system, 0, x0, t1);
        std::vector<double> tols, errors, steps;
        for (double tol = 1e-3; tol >= tightest * 0.999; tol /= 10) {
            Trajectory traj;
            const RunResult result = run(*system, adaptiveDef(method, Tolerance::mixed(tol, tol)), 0, t1, x0, traj);
            QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
            tols.push_back(tol);
            errors.push_back((lastState(traj) - reference).norm());
            steps.push_back(double(result.stats.accepted));
        }
        for (std::size_t i = 1; i < errors.size(); ++i)
            QVERIFY2(errors[i] < errors[i - 1],
                     msg(QStringLiteral("%1: error %2 at tol %3 is not below %4 at tol %5")
                             .arg(method).arg(errors[i]).arg(tols[i]).arg(errors[i - 1]).arg(tols[i - 1])));
        const double measured = logLogSlope(tols, errors);
        qInfo().noquote() << QStringLiteral("%1: error vs tol slope %2 (theory %3); errors %4; steps %5")
                                 .arg(method, -20).arg(measured, 0, 'f', 3).arg(slope, 0, 'f', 3)
                                 .arg(list(errors, 2)).arg(list(steps, 2));
        // ±0.15: the safety factor and the integer number of steps bend the line a little.
        QVERIFY2(std::abs(measured - slope) <= 0.15,
                 msg(QStringLiteral("%1: global error ∝ tol^%2, theory tol^%3; errors %4 for tol %5")
                         .arg(method).arg(measured, 0, 'f', 3).arg(slope, 0, 'f', 3).arg(list(errors)).arg(list(tols, 0))));
    }

    void neverEvaluatesOutsideTheSpan_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("t1");
        for (const char *method : adaptiveMethods())
            for (double t1 : {0.3, -0.3})
                QTest::newRow(qPrintable(QStringLiteral("%1 to %2").arg(method).arg(t1))) << QString::fromLatin1(method) << t1;
    }

    void neverEvaluatesOutsideTheSpan()
    {
        // SciPy #17341 (METHODS.md §9): a first step that ignores hmax or the span evaluates f
        // beyond t1. Here the span is short and hmax shorter; the automatic first step, every
        // stage, every finite-difference Jacobian must stay inside [t0, t1], and every attempted
        // |h| within hmax.
        QFETCH(QString, method);
        QFETCH(double, t1);
        RecordingSystem system(makePreset("van-der-pol"));
        SolverDef def = adaptiveDef(method, Tolerance::mixed(1e-6, 1e-6));
        def.hmax = 0.05;
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(system, def, 0, t1, vec({2, 0}), traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        // The one slack allowed: a stage at t + (t1 − t) may round one ulp past t1.
        const double slack = 4 * std::numeric_limits<double>::epsilon() * std::abs(t1);
        const auto [lo, hi] = std::minmax_element(system.times.begin(), system.times.end());
        QVERIFY2(*lo >= std::min(0.0, t1) - slack && *hi <= std::max(0.0, t1) + slack,
                 msg(QStringLiteral("%1: f evaluated at t in [%2, %3], span [0, %4]")
                         .arg(method).arg(*lo, 0, 'g', 17).arg(*hi, 0, 'g', 17).arg(t1)));
        for (const StepRecord &s : traj.steps)
            QVERIFY2(std::abs(s.h) <= def.hmax * (1 + 1e-12) && s.h * t1 > 0,
                     msg(QStringLiteral("%1: attempted h = %2 at t = %3 (hmax %4)").arg(method).arg(s.h).arg(s.t).arg(def.hmax)));
    }

    void respectsHmin_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("h"); // the first step asked for; 0: automatic
        for (const char *method : adaptiveMethods())
            for (double h : {0.0, 1e-8})
                QTest::newRow(qPrintable(QStringLiteral("%1 h=%2").arg(method).arg(h))) << QString::fromLatin1(method) << h;
    }

    void respectsHmin()
    {
        // hmin is "the smallest |h| of an adaptive run" (solver_def.h): no attempt may be shorter,
        // the first one included — whether it is automatic (HINIT for explicit methods, RADAU5's
        // 1e-6 for implicit ones) or asked for below hmin. Only the last step, shortened to land
        // on t1, is exempt. The estimate works to 1e-6 (a user's tolerance of 1e-6^{1/e}, e the
        // method's MethodEntry::toleranceExponent): bdf's order-1 start cannot meet 1e-8 at h = hmin.
        QFETCH(QString, method);
        QFETCH(double, h);
        const auto system = makePreset("van-der-pol");
        const double tol = std::pow(1e-6, 1.0 / findMethodEntry(method.toStdString())->toleranceExponent);
        SolverDef def = adaptiveDef(method, Tolerance::mixed(tol, tol));
        def.h = h;
        def.hmin = 1e-4;
        const double t1 = 1;
        Trajectory traj;
        OutputDef output;
        output.recordSteps = true;
        const RunResult result = run(*system, def, 0, t1, vec({2, 0}), traj, output);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        for (const StepRecord &s : traj.steps)
            QVERIFY2(std::abs(s.h) >= def.hmin || s.t + s.h == t1,
                     msg(QStringLiteral("%1: attempted h = %2 at t = %3, below hmin = %4").arg(method).arg(s.h).arg(s.t).arg(def.hmin)));
    }

    void predictiveControl_data()
    {
        // Attempts (err, h) before the last one, whether the run restarts before it, the last.
        QTest::addColumn<QList<QPointF>>("before");
        QTest::addColumn<bool>("restart");
        QTest::addColumn<QPointF>("last");
        QTest::addColumn<double>("acceptedH");     // h_acc the prediction reads; 0: none
        QTest::addColumn<double>("acceptedError"); // err_acc, max(1e-2, err)
        QTest::addColumn<bool>("afterRejection");
        QTest::newRow("the first acceptance: the plain rule") << QList<QPointF>{} << false << QPointF(0.5, 0.1)
                                                              << 0.0 << 0.0 << false;
        QTest::newRow("a growing error: the prediction cuts")
            << QList<QPointF>{{0.01, 0.1}} << false << QPointF(0.5, 0.2) << 0.1 << 0.01 << false;
        QTest::newRow("a falling error: the plain rule stands")
            << QList<QPointF>{{0.5, 0.1}} << false << QPointF(0.1, 0.1) << 0.1 << 0.5 << false;
        QTest::newRow("err_acc at least 1e-2")
            << QList<QPointF>{{1e-6, 0.1}} << false << QPointF(0.5, 0.1) << 0.1 << 1e-2 << false;
        QTest::newRow("a rejection between: the last accepted step, no growth")
            << QList<QPointF>{{0.01, 0.1}, {4.0, 0.2}} << false << QPointF(0.5, 0.15) << 0.1 << 0.01 << true;
        QTest::newRow("backward: |h|") << QList<QPointF>{{0.01, -0.1}} << false << QPointF(0.5, -0.2) << 0.1 << 0.01
                                       << false;
        QTest::newRow("a new run forgets") << QList<QPointF>{{0.01, 0.1}} << true << QPointF(0.5, 0.2) << 0.0 << 0.0
                                           << false;
    }

    void predictiveControl()
    {
        // rodas.f's step size after an accepted step (PRED): with FAC1 = 5, FAC2 = 1/6, SAFE = 0.9,
        // quot = max(FAC2, min(FAC1, err^¼/SAFE)) and, after a first acceptance, Gustafsson's
        // facgus = (h_acc/h)(err²/err_acc)^¼/SAFE in the same bounds: h_new = h/max(quot, facgus),
        // at most |h| right after a rejection. rodas4's controller must give it (to rounding).
        QFETCH(QList<QPointF>, before);
        QFETCH(bool, restart);
        QFETCH(QPointF, last);
        QFETCH(double, acceptedH);
        QFETCH(double, acceptedError);
        QFETCH(bool, afterRejection);
        const MethodEntry *rodas4 = findMethodEntry("rodas4");
        QVERIFY(rodas4 != nullptr && rodas4->controller.predictive);
        StepController controller(rodas4->controller, rodas4->info.errorOrder);
        for (const QPointF &attempt : before)
            controller.decide(attempt.x(), attempt.y());
        if (restart)
            controller.startRun();
        const double err = last.x(), h = last.y();
        const StepDecision decision = controller.decide(err, h);
        QVERIFY(decision.accepted);
        const auto bounded = [](double q) { return std::max(1.0 / 6.0, std::min(5.0, q)); };
        double quot = bounded(std::pow(err, 0.25) / 0.9);
        if (acceptedH > 0)
            quot = std::max(quot, bounded((acceptedH / std::abs(h)) * std::pow(err * err / acceptedError, 0.25) / 0.9));
        double expected = std::abs(h) / quot;
        if (afterRejection)
            expected = std::min(expected, std::abs(h));
        QVERIFY2(std::abs(decision.hNext - std::copysign(expected, h)) <= 1e-13 * expected,
                 msg(QStringLiteral("h_new = %1, rodas.f's %2").arg(decision.hNext, 0, 'g', 17).arg(std::copysign(expected, h), 0, 'g', 17)));
    }

    void piControl_data()
    {
        // Attempts (err, h) in turn.
        QTest::addColumn<QList<QPointF>>("attempts");
        QTest::newRow("the first acceptance: FACOLD = 1e-4") << QList<QPointF>{{0.5, 0.1}};
        QTest::newRow("a zero error: the largest growth") << QList<QPointF>{{0.0, 0.1}, {0.3, 1.0}};
        QTest::newRow("a tiny error: growth bounded by 10") << QList<QPointF>{{1e-12, 0.1}};
        QTest::newRow("FACOLD from the step before") << QList<QPointF>{{0.3, 0.1}, {0.8, 0.2}, {0.05, 0.15}, {0.9, 0.3}};
        QTest::newRow("FACOLD at least 1e-4") << QList<QPointF>{{1e-6, 0.1}, {0.5, 0.2}};
        QTest::newRow("after a rejection: no growth")
            << QList<QPointF>{{0.3, 0.1}, {4.0, 0.2}, {0.01, 0.15}, {0.01, 0.15}};
        QTest::newRow("a rejection shrinks at most fivefold") << QList<QPointF>{{1e9, 0.1}, {2.0, 0.02}};
        QTest::newRow("backward: |h|") << QList<QPointF>{{0.3, -0.1}, {0.5, -0.12}, {3.0, -0.2}};
    }

    void piControl()
    {
        // dopri5.f's step size (Hairer's 1996 code; its BETA = 0.04, SAFE = 0.9, FAC1 = 0.2,
        // FAC2 = 10): EXPO1 = 0.2 − 0.75·BETA, FAC11 = err^EXPO1; accepted: FAC = FAC11/FACOLD^BETA,
        // FAC = max(1/FAC2, min(1/FAC1, FAC/SAFE)), h_new = h/FAC, at most |h| after a rejection,
        // then FACOLD = max(err, 1e-4); rejected: h_new = h/min(1/FAC1, FAC11/SAFE). FACOLD starts
        // at 1e-4. dopri5's controller, which takes the factor by exp and log, must give it (to rounding).
        QFETCH(QList<QPointF>, attempts);
        const MethodEntry *dopri5 = findMethodEntry("dopri5");
        QVERIFY(dopri5 != nullptr);
        QCOMPARE(dopri5->controller.beta, 0.04);
        StepController controller(dopri5->controller, dopri5->info.errorOrder);
        const double beta = 0.04, expo1 = 0.2 - 0.75 * beta, safe = 0.9, facc1 = 1 / 0.2, facc2 = 1 / 10.0;
        double facold = 1e-4;
        bool reject = false;
        for (const QPointF &attempt : attempts) {
            const double err = attempt.x(), h = attempt.y();
            const double fac11 = std::pow(err, expo1);
            double expected;
            const bool accepted = err <= 1.0;
            if (accepted) {
                const double fac = std::max(facc2, std::min(facc1, fac11 / std::pow(facold, beta) / safe));
                expected = std::abs(h) / fac;
                if (reject)
                    expected = std::min(expected, std::abs(h));
                facold = std::max(err, 1e-4);
                reject = false;
            } else {
                expected = std::abs(h) / std::min(facc1, fac11 / safe);
                reject = true;
            }
            const StepDecision decision = controller.decide(err, h);
            QCOMPARE(decision.accepted, accepted);
            QVERIFY2(std::abs(decision.hNext - std::copysign(expected, h)) <= 1e-13 * expected,
                     msg(QStringLiteral("err %1: h_new = %2, dopri5.f's %3").arg(err).arg(decision.hNext, 0, 'g', 17)
                             .arg(std::copysign(expected, h), 0, 'g', 17)));
        }
    }

    void logFloorIsLnOneTenThousandth()
    {
        // FACOLD's floor 1e-4, kept as its logarithm (a literal, for a constexpr).
        QVERIFY(std::abs(StepControllerMemory::kLogNoPreviousError - std::log(1e-4)) <=
                2 * std::numeric_limits<double>::epsilon() * std::abs(std::log(1e-4)));
    }

    void arenstorfOrbitCloses()
    {
        // Hairer's DOPRI5 (the 1996 Fortran code, compiled and run on this problem) at atol =
        // rtol = 1e-7 makes 216 accepted and 24 rejected attempts (it reports 22: the rejections
        // of the first step are not counted), 1442 evaluations of f, and closes the orbit to
        // |Δ(x, y)| = 9.16e-6. The same method, controller (PI, β = 0.04), norm and starting step
        // (HINIT, whose f(t0, y0) is the first stage's k1) take exactly its steps.
        const auto system = makePreset("arenstorf");
        const Vector x0 = presetX0("arenstorf");
        const double period = 17.0652165601579625588917206249;
        Trajectory traj;
        const RunResult result = run(*system, adaptiveDef("dopri5", Tolerance::mixed(1e-7, 1e-7)), 0, period, x0, traj);
        QVERIFY2(result.status == RunStatus::Ok, result.message.c_str());
        const Vector end = lastState(traj);
        const double positionError = (end.head(2) - x0.head(2)).norm();
        const double velocityError = (end.tail(2) - x0.tail(2)).norm();
        qInfo().noquote() << QStringLiteral("arenstorf dopri5 1e-7: accepted %1, rejected %2, f_evals %3; "
                                            "position error %4, velocity error %5")
                                 .arg(result.stats.accepted).arg(result.stats.rejected).arg(result.stats.fEvals)
                                 .arg(positionError, 0, 'e', 3).arg(velocityError, 0, 'e', 3);
        QCOMPARE(result.stats.accepted, std::int64_t(216));
        QCOMPARE(result.stats.rejected, std::int64_t(24));
        QCOMPARE(result.stats.fEvals, std::int64_t(1442));
        // FSAL: 6 new evaluations per attempt, plus the two of the initial step guess, the first
        // of which is the first step's k1.
        QCOMPARE(result.stats.fEvals, 6 * (result.stats.accepted + result.stats.rejected) + 2);
        QVERIFY2(positionError <= 9.17e-6, msg(QStringLiteral("orbit closes to |Δ(x, y)| = %1 (Hairer: 9.16e-6)").arg(positionError)));
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestAdaptive)
#include "test_adaptive.moc"
