// A ball dropped from rest at height H = 1 m onto the ground y = 0 with restitution e = 0.8,
// g = 9.81 m/s²: impacts are events, located on the step's interpolant by bisection, the normal
// velocity reflected and scaled by e, and the stepper restarted there (METHODS.md §7).
//
// Closed form: the first impact at t1 = √(2H/g) with speed v1 = √(2gH); after impact k the ball
// leaves at e^k v1 and flies 2 e^k v1/g, so impact k is at
//   t_k = t1 (1 + 2e + 2e² + … + 2e^{k−1}),
// and the apex after impact k is at t_k + e^k v1/g with height e^{2k} H: apexes scale by e².
//
// Why the 1e-9 s asserted for RK4 and DOPRI5 (tighter than the 1e-6 s the lesson needs): between
// impacts the path is a parabola. RK4 and DOPRI5 (orders 4 and 5) integrate x' = v, v' = g
// exactly; RK4 has no dense output, and the event is located on the cubic Hermite through both
// ends and their derivatives, which reproduces a parabola (and the linear velocity) exactly;
// DOPRI5's continuous extension is of order 4, exact too. So the bisection (to θ within 1e-15)
// finds the impact to round-off, the velocity at impact is exact, and no error accumulates but
// round-off: ~1e-15 s per impact.
//
// Why Euler is held only to its first impact, with its own closed form: Euler's samples are exact
// samples of the shifted parabola q(t) = H − (g/2) t (t − h) (y_n = H − g h² n(n−1)/2), which
// lands at t_q = h/2 + √(h²/4 + 2H/g) ≈ t1 + h/2: an O(h) error, 5e-3 s at h = 0.01, that no
// tolerance of 1e-6 can meet. The Hermite interpolant between Euler's samples uses f, whose
// velocity −g t_n differs from q'(t_n) by −g h/2 at both ends, so it departs from q by
// (g h²/2)|2θ³ − 3θ² + θ| ≤ (g h²/2)(√3/18), and its slope near the root is at least
// g (t − h): the located impact is within √3 h² / (36 (t1 − h)) ≈ 1.1e-5 s of t_q. After that
// the error compounds impact by impact (the rebound speed is Euler's, not the true one).
//
// Several balls dropped side by side from the same height land at the same instant: every one of
// them must bounce (each is an event of its own, all crossing together), none may sink.
//
// Coming to rest (e = 0.5): the impacts accumulate at t∞ = t1 (1 + 2e/(1 − e)) = 3 t1; an impact
// model cannot go past it, so the run must end there with its own status, not hang: the loop's
// guard (ZenoGuard) stops once the geometric rest of the impacts is below the time resolution, as
// StepUnderflow ("bounces accumulate").
// RK4 and DOPRI5 are exact between impacts, so they stop at t∞ to round-off. Implicit Euler
// dissipates (x_n carries +g h t/2, its rebounds are lower), so it stops earlier than t∞. Euler
// never comes to rest: it settles into a cycle of three steps, leaving the ground at w, at
// y = h w, h(2w − gh), h(3w − 3gh) after each step, landing at the end of the third with
// w − 3gh and leaving again at e(3gh − w): the fixed point w = 3e g h/(1 + e) = g h for
// e = 0.5, with impacts 3h apart, to t1 (Ok). The guard must not take those impacts, which fall
// at the very start of a step three steps after the previous one, for an accumulation.
//
// Any set of grounds and balls (ZenoGuard, METHODS.md §7): a ball dropped from h0 above the ground
// it lands on (the highest under it), restitution e, accumulates at
//   t∞ = t_first + 2 e v1/(g (1 − e)),  v1 = √(2 g h0), t_first = √(2 h0/g),
// whatever the other grounds and balls. On a ground at y = 0 the intervals shrink geometrically to
// the time resolution, and RK4 and DOPRI5 stop at t∞ to 1e-9 s, as above. On a ground at y ≠ 0 the
// height is kept to ulp(y)/2 (5.6e-17 m at 0.5), so the intervals stop shrinking at about
// 2√(2 ulp/g) ≈ 1e-8 s: the run stops within a few such intervals of t∞, held to 1e-7 s (measured
// 2e-8 to 6e-8 s). Radau IIA (tol 1e-10) solves its stages to Newton's tolerance, not exactly: its
// impacts carry their own error (2e-6 s at t∞ on the ground at 0, where no floor arises; 8e-6 s
// for e = 0.9, whose thirty-odd impacts compound it), held to 2e-5 s. The first ball to come to
// rest ends the run (two balls dropped from 1 m and 2 m: the one from 1 m, at 3 t_first).
// Legitimate long sequences must not stop: an elastic ball (e = 1) bounces with the period
// 2 t_first forever, and five such balls from different heights interleave their impacts; each
// reaches t1 with the closed-form number of impacts.
//
// A ground is one-sided: the half-space below it is forbidden. A free particle that starts below a
// ground (below the highest one is below one), under either sign of gravity (rising through it from
// below would cross it the wrong way), is refused as invalid input naming the particle and the
// ground; a particle on the ground itself is in contact and starts; a fixed particle is not
// touched by grounds.

#include "particle_support.h"

#include "fieldlab/particle_system.h"
#include "fieldlab/zeno_guard.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fieldlab {

using namespace fieldlab::testing;

namespace {

constexpr double kH = 1.0, kGravity = 9.81;

ParticlesDef ball(double restitution)
{
    ParticlesDef def;
    def.particles = {particle(0, kH)};
    def.effects = {gravity(0, -kGravity), ground(0, restitution)};
    return def;
}

double firstImpact() { return std::sqrt(2 * kH / kGravity); }

/// t_k of the header, k = 1, 2, …
double impactTime(int k, double e)
{
    double sum = 1, power = 1;
    for (int j = 1; j < k; ++j) {
        power *= e;
        sum += 2 * power;
    }
    return firstImpact() * sum;
}

struct Impact {
    double t, vy;
};

/// Samples of an every-step trajectory that follow an event of particle p: exactly on the ground
/// at height floor (the jump puts the particle there).
std::vector<Impact> impacts(const Trajectory &trajectory, int p = 0, double floor = 0)
{
    std::vector<Impact> list;
    const int m = trajectory.dimension / 2;
    for (std::size_t i = 1; i < trajectory.size(); ++i) {
        const Vector x = trajectory.state(i);
        if (x[2 * p + 1] == floor)
            list.push_back({trajectory.times[i], x[m + 2 * p + 1]});
    }
    return list;
}

SolverDef solverFor(const QString &method, double h)
{
    return h > 0 ? fixedDef(method.toStdString(), h) : adaptiveDef(method.toStdString(), 1e-10);
}

/// "0.5:0.8, 0:0.5" → grounds (height:restitution), in that order, under gravity (0, −g).
ParticlesDef scene(const QString &grounds, const QString &heights)
{
    ParticlesDef def;
    int b = 0;
    for (const QString &h : heights.split(','))
        def.particles.push_back(particle(0.3 * b++, h.toDouble()));
    def.effects = {gravity(0, -kGravity)};
    for (const QString &g : grounds.split(',')) {
        const QStringList parts = g.trimmed().split(':');
        def.effects.push_back(ground(parts[0].toDouble(), parts[1].toDouble()));
    }
    return def;
}

/// The ground a ball starting at y lands on: the highest (the first listed of equal ones, whose
/// jump applies first and leaves the others nothing to reflect).
GroundDef landing(const ParticlesDef &def)
{
    GroundDef top;
    bool any = false;
    for (const EffectDef &e : def.effects)
        if (const auto *g = std::get_if<GroundDef>(&e); g != nullptr && (!any || g->y > top.y)) {
            top = *g;
            any = true;
        }
    return top;
}

/// t∞ = t_first + 2 e v1/(g (1 − e)) of a ball dropped from h0 above its ground, e < 1.
double restTime(double h0, double e)
{
    const double v1 = std::sqrt(2 * kGravity * h0), tFirst = std::sqrt(2 * h0 / kGravity);
    return tFirst + 2 * e * v1 / (kGravity * (1 - e));
}

} // namespace

class TestParticleBounce : public QObject {
    Q_OBJECT

private slots:
    void impactTimes_data();
    void impactTimes();
    void eulerFirstImpact();
    void apexHeights();
    void hermiteFramesAcrossImpacts_data();
    void hermiteFramesAcrossImpacts();
    void landingTogether_data();
    void landingTogether();
    void comesToRest_data();
    void comesToRest();
    void accumulation_data();
    void accumulation();
    void elasticForever_data();
    void elasticForever();
    void zenoGuard_data();
    void zenoGuard();
    void startsBelowGround_data();
    void startsBelowGround();
};

void TestParticleBounce::impactTimes_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h"); // 0: adaptive

    QTest::newRow("rk4 h=0.05") << "rk4" << 0.05;
    QTest::newRow("rk4 h=0.013") << "rk4" << 0.013;
    QTest::newRow("dopri5 adaptive") << "dopri5" << 0.0;
}

void TestParticleBounce::impactTimes()
{
    QFETCH(QString, method);
    QFETCH(double, h);

    const double e = 0.8;
    const ParticleSystem system(ball(e));
    // Up to just before the sixth impact (t6 ≈ 2.88 s): five impacts.
    const double tEnd = 0.5 * (impactTime(5, e) + impactTime(6, e));
    Trajectory trajectory;
    const RunResult result = run(system, solverFor(method, h), 0, tEnd, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    const std::vector<Impact> found = impacts(trajectory);
    QVERIFY2(found.size() == 5, msg(QStringLiteral("%1 impacts, expected 5").arg(found.size())));

    const double v1 = std::sqrt(2 * kGravity * kH);
    std::vector<double> timeErrors, speedErrors;
    double worstTime = 0, worstSpeed = 0;
    for (int k = 1; k <= 5; ++k) {
        const Impact &impact = found[std::size_t(k - 1)];
        timeErrors.push_back(impact.t - impactTime(k, e));
        speedErrors.push_back(impact.vy / (std::pow(e, k) * v1) - 1);
        worstTime = std::max(worstTime, std::abs(timeErrors.back()));
        worstSpeed = std::max(worstSpeed, std::abs(speedErrors.back()));
    }
    const QString report = QStringLiteral("%1: impact time errors %2 s; rebound speed relative errors %3 (%4 steps)")
                               .arg(QTest::currentDataTag(), list(timeErrors, 2), list(speedErrors, 2))
                               .arg(result.stats.accepted);
    qInfo("%s", qPrintable(report));
    QVERIFY2(worstTime <= 1e-9, msg(report));
    QVERIFY2(worstSpeed <= 1e-9, msg(report));
}

void TestParticleBounce::eulerFirstImpact()
{
    const double e = 0.8, h = 0.01;
    const ParticleSystem system(ball(e));
    Trajectory trajectory;
    const RunResult result = run(system, fixedDef("euler", h), 0, 0.6, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    const std::vector<Impact> found = impacts(trajectory);
    QCOMPARE(found.size(), std::size_t(1));
    const double t1 = firstImpact();
    const double tq = h / 2 + std::sqrt(h * h / 4 + 2 * kH / kGravity);
    const double bound = std::sqrt(3.0) * h * h / (36 * (t1 - h));
    const double error = found[0].t - t1, fromShifted = found[0].t - tq;
    const QString report = QStringLiteral("euler h=%1: first impact %2 s, t1 = %3 s: error %4 s (h/2 = %5); "
                                          "%6 s from the shifted parabola's %7 s (bound %8 s)")
                               .arg(h)
                               .arg(found[0].t, 0, 'g', 12)
                               .arg(t1, 0, 'g', 12)
                               .arg(error, 0, 'e', 4)
                               .arg(h / 2)
                               .arg(fromShifted, 0, 'e', 2)
                               .arg(tq, 0, 'g', 12)
                               .arg(bound, 0, 'e', 2);
    qInfo("%s", qPrintable(report));
    QVERIFY2(std::abs(fromShifted) <= bound, msg(report));
    // So the error is h/2 to within that bound and h²/(8 t1) (the shifted root's second term).
    QVERIFY2(std::abs(error - h / 2) <= bound + h * h / (8 * t1), msg(report));
}

void TestParticleBounce::apexHeights()
{
    const double e = 0.8;
    const ParticleSystem system(ball(e));
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = 1e-3;
    output.frameMode = FrameMode::Hermite;
    const double tEnd = 0.5 * (impactTime(5, e) + impactTime(6, e));
    Trajectory trajectory;
    const RunResult result = run(system, adaptiveDef("dopri5", 1e-10), 0, tEnd, system.initialState(), trajectory, output);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));

    // The highest frame between impacts k and k+1, refined by the parabola through it and its two
    // neighbours (exact for a parabola; the highest frame alone is within g Δf²/8 = 1.2e-6 m).
    std::vector<double> apexes, ratios, errors;
    double worst = 0;
    for (int k = 1; k <= 4; ++k) {
        const double a = impactTime(k, e), b = impactTime(k + 1, e);
        std::size_t best = 0;
        double top = -1;
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            if (trajectory.times[i] > a + 0.01 && trajectory.times[i] < b - 0.01 && trajectory.state(i)[1] > top) {
                top = trajectory.state(i)[1];
                best = i;
            }
        QVERIFY2(best > 0 && best + 1 < trajectory.size(), msg(QStringLiteral("no apex after impact %1").arg(k)));
        const double y0 = trajectory.state(best - 1)[1], y1 = top, y2 = trajectory.state(best + 1)[1];
        const double curvature = y0 - 2 * y1 + y2;
        const double apex = y1 - (y2 - y0) * (y2 - y0) / (8 * curvature);
        apexes.push_back(apex);
        if (k > 1)
            ratios.push_back(apex / apexes[apexes.size() - 2]);
        const double expected = std::pow(e, 2 * k) * kH;
        errors.push_back(apex / expected - 1);
        worst = std::max(worst, std::abs(errors.back()));
        worst = std::max(worst, std::abs(top / expected - 1) - 1.2e-6 / expected); // the raw frame too
    }
    const QString report = QStringLiteral("dopri5 frames: apexes %1 m, successive ratios %2 (e² = %3), relative errors %4")
                               .arg(list(apexes, 9), list(ratios, 9))
                               .arg(e * e)
                               .arg(list(errors, 2));
    qInfo("%s", qPrintable(report));
    QVERIFY2(worst <= 1e-4, msg(report));
    for (double r : ratios)
        QVERIFY2(std::abs(r / (e * e) - 1) <= 1e-4, msg(report));
}

// Hermite frames through integrate(), across impacts. The frame sampler takes f at a step's start
// from the step before when that step ended at the same t and x, bit for bit: for N steps in a
// row, N + 1 evaluations instead of 2N. After an impact the next step starts at the impact's time
// with the velocity reflected, so f there must be evaluated afresh. RK4 is exact between impacts,
// and the cubic Hermite through exact ends and derivatives is a parabola's own: every frame lies
// on the closed form to round-off. A frame after an impact interpolated with the derivative from
// before it (the velocity not yet reflected) would be off by up to h·Δv/4, 0.1 m at h = 0.05.
void TestParticleBounce::hermiteFramesAcrossImpacts_data()
{
    QTest::addColumn<double>("h");
    QTest::addColumn<double>("interval"); // between frames, not a multiple of h
    QTest::newRow("h = 0.05, frames every 0.037 s") << 0.05 << 0.037;
    QTest::newRow("h = 0.013, frames every 0.01 s") << 0.013 << 0.01;
}

void TestParticleBounce::hermiteFramesAcrossImpacts()
{
    QFETCH(double, h);
    QFETCH(double, interval);
    const double e = 0.8;
    const ParticleSystem system(ball(e));
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = interval;
    output.frameMode = FrameMode::Hermite;
    const double tEnd = 0.5 * (impactTime(5, e) + impactTime(6, e));
    Trajectory frames;
    const RunResult result = run(system, fixedDef("rk4", h), 0, tEnd, system.initialState(), frames, output);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    QVERIFY(frames.size() >= std::size_t(tEnd / interval));

    // The closed form at t: the height and vertical velocity since the last impact before t.
    const double v1 = std::sqrt(2 * kGravity * kH);
    const auto closedForm = [&](double t) -> std::pair<double, double> {
        int k = 0;
        while (impactTime(k + 1, e) <= t)
            ++k;
        if (k == 0)
            return {kH - 0.5 * kGravity * t * t, -kGravity * t};
        const double tau = t - impactTime(k, e), v0 = std::pow(e, k) * v1;
        return {v0 * tau - 0.5 * kGravity * tau * tau, v0 - kGravity * tau};
    };
    double worst = 0, worstAt = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Vector x = frames.state(i);
        const auto [y, vy] = closedForm(frames.times[i]);
        const double gap = std::max(std::abs(x[1] - y), std::abs(x[3] - vy));
        if (gap > worst) {
            worst = gap;
            worstAt = frames.times[i];
        }
    }
    const double shared = double(result.stats.outputEvals) / double(result.stats.accepted);
    const QString report = QStringLiteral("%1: %2 frames, %3 steps, %4 evaluations for the frames (%5 a step); "
                                          "worst gap to the closed form %6 at t = %7")
                               .arg(QTest::currentDataTag())
                               .arg(frames.size())
                               .arg(result.stats.accepted)
                               .arg(result.stats.outputEvals)
                               .arg(shared, 0, 'f', 3)
                               .arg(worst, 0, 'e', 2)
                               .arg(worstAt);
    qInfo("%s", qPrintable(report));
    QVERIFY2(worst <= 1e-9, msg(report));
    // The ends were shared between steps in a row (about one evaluation a step, not two).
    QVERIFY2(shared < 1.5, msg(report));
}

void TestParticleBounce::landingTogether_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");
    QTest::addColumn<int>("balls");

    QTest::newRow("rk4 h=0.05, 2 balls") << "rk4" << 0.05 << 2;
    QTest::newRow("rk4 h=0.013, 5 balls") << "rk4" << 0.013 << 5;
    QTest::newRow("dopri5 adaptive, 5 balls") << "dopri5" << 0.0 << 5;
}

void TestParticleBounce::landingTogether()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(int, balls);

    const double e = 0.8;
    ParticlesDef def = ball(e);
    def.particles.clear();
    for (int b = 0; b < balls; ++b)
        def.particles.push_back(particle(0.3 * b, kH));
    const ParticleSystem system(def);
    const double tEnd = 0.5 * (impactTime(3, e) + impactTime(4, e)); // three impacts each
    Trajectory trajectory;
    const RunResult result = run(system, solverFor(method, h), 0, tEnd, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    double lowest = 0;
    for (std::size_t i = 0; i < trajectory.size(); ++i)
        for (int b = 0; b < balls; ++b)
            lowest = std::min(lowest, trajectory.state(i)[2 * b + 1]);
    QVERIFY2(lowest >= -1e-12, msg(QStringLiteral("a ball sank to y = %1 m").arg(lowest)));
    QVERIFY2(std::abs(lastState(trajectory)[1] - lastState(trajectory)[2 * balls - 1]) <= 1e-12,
             msg(QStringLiteral("first and last ball apart: y = %1, %2")
                     .arg(lastState(trajectory)[1])
                     .arg(lastState(trajectory)[2 * balls - 1])));
    for (int b = 0; b < balls; ++b) {
        const std::vector<Impact> found = impacts(trajectory, b);
        QVERIFY2(found.size() == 3, msg(QStringLiteral("ball %1: %2 impacts, expected 3").arg(b).arg(found.size())));
        for (int k = 1; k <= 3; ++k)
            QVERIFY2(std::abs(found[std::size_t(k - 1)].t - impactTime(k, e)) <= 1e-9,
                     msg(QStringLiteral("ball %1, impact %2 at %3 s, closed form %4 s")
                             .arg(b)
                             .arg(k)
                             .arg(found[std::size_t(k - 1)].t, 0, 'g', 15)
                             .arg(impactTime(k, e), 0, 'g', 15)));
    }
}

void TestParticleBounce::comesToRest_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");
    QTest::addColumn<int>("expected"); // RunStatus

    QTest::newRow("rk4 h=0.01") << "rk4" << 0.01 << int(RunStatus::StepUnderflow);
    QTest::newRow("dopri5 adaptive") << "dopri5" << 0.0 << int(RunStatus::StepUnderflow);
    QTest::newRow("implicit-euler h=0.01") << "implicit-euler" << 0.01 << int(RunStatus::StepUnderflow);
    QTest::newRow("euler h=0.01") << "euler" << 0.01 << int(RunStatus::Ok);
}

void TestParticleBounce::comesToRest()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(int, expected);

    const double e = 0.5, t1 = 10;
    const ParticleSystem system(ball(e));
    SolverDef def = solverFor(method, h);
    def.maxSteps = 100000;
    Trajectory trajectory;
    const RunResult result = run(system, def, 0, t1, system.initialState(), trajectory);
    const double tRest = firstImpact() * (1 + 2 * e / (1 - e));
    const std::vector<Impact> found = impacts(trajectory);
    const QString report = QStringLiteral("%1: %2 (t∞ = %3 s, tEnd − t∞ = %4 s), %5 impacts, %6 accepted, %7 rejected steps")
                               .arg(QTest::currentDataTag(), describe(result))
                               .arg(tRest, 0, 'g', 12)
                               .arg(result.tEnd - tRest, 0, 'e', 2)
                               .arg(found.size())
                               .arg(result.stats.accepted)
                               .arg(result.stats.rejected);
    qInfo("%s", qPrintable(report));
    QVERIFY2(int(result.status) == expected, msg(report));
    QVERIFY2(result.stats.accepted + result.stats.rejected < def.maxSteps, msg(report));
    if (result.status == RunStatus::StepUnderflow) {
        QVERIFY2(result.message.rfind("bounces accumulate at t = ", 0) == 0, msg(report));
        if (method == "implicit-euler")
            QVERIFY2(result.tEnd > firstImpact() && result.tEnd < tRest, msg(report));
        else
            QVERIFY2(std::abs(result.tEnd - tRest) <= 1e-9, msg(report));
        return;
    }
    // Euler's cycle: impacts to the end, 3h apart, leaving at g h.
    QCOMPARE(result.tEnd, t1);
    QVERIFY2(found.size() >= 2 && found.back().t > t1 - 3 * h - 1e-9, msg(report));
    const double spacing = found.back().t - found[found.size() - 2].t, rebound = found.back().vy;
    const QString cycle = QStringLiteral("last impacts %1 s apart (3h = %2), leaving at %3 m/s (g h = %4)")
                              .arg(spacing, 0, 'g', 12)
                              .arg(3 * h)
                              .arg(rebound, 0, 'g', 12)
                              .arg(kGravity * h);
    qInfo("%s", qPrintable(cycle));
    QVERIFY2(std::abs(spacing / (3 * h) - 1) <= 1e-6 && std::abs(rebound / (kGravity * h) - 1) <= 1e-6, msg(cycle));
}

void TestParticleBounce::accumulation_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");          // 0: adaptive
    QTest::addColumn<QString>("grounds");   // height:restitution, …
    QTest::addColumn<QString>("heights");   // the balls' starting heights
    QTest::addColumn<double>("tolerance");  // on tEnd − t∞, s (header)

    QTest::newRow("rk4 h=0.01, one ground at 0") << "rk4" << 0.01 << "0:0.5" << "1" << 1e-9;
    QTest::newRow("dopri5, one ground at 0, e=0.9") << "dopri5" << 0.0 << "0:0.9" << "1" << 1e-9;
    QTest::newRow("dopri5, one ground at 0, e=0") << "dopri5" << 0.0 << "0:0" << "1" << 1e-9;
    QTest::newRow("dopri5, one ground at 0.5") << "dopri5" << 0.0 << "0.5:0.5" << "1" << 1e-7;
    QTest::newRow("dopri5, grounds at 0 and 0.5") << "dopri5" << 0.0 << "0:0.5, 0.5:0.5" << "1" << 1e-7;
    QTest::newRow("rk4 h=0.01, grounds at 0.5 and 0") << "rk4" << 0.01 << "0.5:0.5, 0:0.5" << "1" << 1e-7;
    QTest::newRow("rk4 h=0.1, grounds at -2 and -1, e=0.7") << "rk4" << 0.1 << "-2:0.7, -1:0.7" << "1" << 1e-7;
    QTest::newRow("rk4 h=0.05, equal grounds at 0, e=0.5 and 0.8") << "rk4" << 0.05 << "0:0.5, 0:0.8" << "1" << 1e-9;
    QTest::newRow("dopri5, two balls from 1 m and 2 m") << "dopri5" << 0.0 << "0:0.5" << "1,2" << 1e-9;
    QTest::newRow("rk4 h=0.01, two balls from 2 m and 1 m, grounds at 0 and -1")
        << "rk4" << 0.01 << "0:0.5, -1:0.8" << "2,1" << 1e-9;
    QTest::newRow("radau5, one ground at 0") << "radau5" << 0.0 << "0:0.5" << "1" << 2e-5;
    QTest::newRow("radau5, one ground at 0.5") << "radau5" << 0.0 << "0.5:0.5" << "1" << 2e-5;
    QTest::newRow("radau5, grounds at 0 and 0.5, e=0.9") << "radau5" << 0.0 << "0:0.9, 0.5:0.9" << "1" << 2e-5;
}

void TestParticleBounce::accumulation()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(QString, grounds);
    QFETCH(QString, heights);
    QFETCH(double, tolerance);

    const ParticlesDef def = scene(grounds, heights);
    const ParticleSystem system(def);
    const GroundDef floor = landing(def);
    double tRest = 1e300;
    for (const ParticleDef &p : def.particles)
        tRest = std::min(tRest, restTime(p.x[1] - floor.y, floor.restitution));
    SolverDef solver = solverFor(method, h);
    solver.maxSteps = 100000;
    Trajectory trajectory;
    const RunResult result = run(system, solver, 0, 20, system.initialState(), trajectory);
    const QString report = QStringLiteral("%1: %2 (t∞ = %3 s, tEnd − t∞ = %4 s), %5 accepted, %6 rejected steps")
                               .arg(QTest::currentDataTag(), describe(result))
                               .arg(tRest, 0, 'g', 12)
                               .arg(result.tEnd - tRest, 0, 'e', 2)
                               .arg(result.stats.accepted)
                               .arg(result.stats.rejected);
    qInfo("%s", qPrintable(report));
    QVERIFY2(result.status == RunStatus::StepUnderflow, msg(report));
    QVERIFY2(result.stats.accepted + result.stats.rejected < solver.maxSteps / 10, msg(report));
    char at[32];
    std::snprintf(at, sizeof at, "%.6g", result.tEnd);
    QCOMPARE(QString::fromStdString(result.message),
             QStringLiteral("bounces accumulate at t = %1 (the body comes to rest: resting contact is beyond an impact model)")
                 .arg(at));
    QVERIFY2(std::abs(result.tEnd - tRest) <= tolerance, msg(report));
}

void TestParticleBounce::elasticForever_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<double>("h");
    QTest::addColumn<QString>("grounds");
    QTest::addColumn<QString>("heights");

    QTest::newRow("rk4 h=0.05, ground at 0") << "rk4" << 0.05 << "0:1" << "1";
    QTest::newRow("dopri5, ground at 0") << "dopri5" << 0.0 << "0:1" << "1";
    QTest::newRow("dopri5, ground at 0.5") << "dopri5" << 0.0 << "0.5:1" << "1";
    QTest::newRow("rk4 h=0.01, grounds at 0.5 and 0") << "rk4" << 0.01 << "0.5:1, 0:1" << "1.5";
    QTest::newRow("dopri5, five balls") << "dopri5" << 0.0 << "0:1" << "0.5,0.8,1.3,1.7,2.2";
}

void TestParticleBounce::elasticForever()
{
    QFETCH(QString, method);
    QFETCH(double, h);
    QFETCH(QString, grounds);
    QFETCH(QString, heights);

    const double t1 = 100;
    const ParticlesDef def = scene(grounds, heights);
    const ParticleSystem system(def);
    const GroundDef floor = landing(def);
    Trajectory trajectory;
    const RunResult result = run(system, solverFor(method, h), 0, t1, system.initialState(), trajectory);
    QVERIFY2(result.status == RunStatus::Ok, msg(describe(result)));
    QCOMPARE(result.tEnd, t1);
    for (int b = 0; b < int(def.particles.size()); ++b) {
        // Impacts at t_first (2k + 1), k = 0, 1, …: floor((t1 − t_first)/(2 t_first)) + 1 of them.
        const double tFirst = std::sqrt(2 * (def.particles[std::size_t(b)].x[1] - floor.y) / kGravity);
        const double periods = (t1 - tFirst) / (2 * tFirst);
        QVERIFY2(std::abs(periods - std::round(periods)) > 1e-3, "t1 too near an impact to count");
        const std::size_t expected = std::size_t(std::floor(periods)) + 1;
        const std::vector<Impact> found = impacts(trajectory, b, floor.y);
        QVERIFY2(found.size() == expected,
                 msg(QStringLiteral("ball %1: %2 impacts, closed form %3").arg(b).arg(found.size()).arg(expected)));
        QVERIFY2(std::abs(found.back().t - tFirst * double(2 * expected - 1)) <= 1e-8,
                 msg(QStringLiteral("ball %1: last impact at %2 s, closed form %3 s")
                         .arg(b)
                         .arg(found.back().t, 0, 'g', 15)
                         .arg(tFirst * double(2 * expected - 1), 0, 'g', 15)));
    }
}

void TestParticleBounce::zenoGuard_data()
{
    QTest::addColumn<QString>("sequence");
    QTest::addColumn<bool>("accumulates");

    QTest::newRow("geometric r=0.5") << "geometric" << true;
    QTest::newRow("geometric, alternating between two functions") << "alternating" << true;
    QTest::newRow("geometric, then stalled at 1e-8 within first steps") << "stalled" << true;
    QTest::newRow("stops dead: intervals of 1e-15") << "dead" << true;
    QTest::newRow("one geometric among nineteen periodic") << "one among many" << true;
    QTest::newRow("constant period 0.9") << "periodic" << false;
    QTest::newRow("twenty functions, incommensurate periods") << "many periodic" << false;
    QTest::newRow("geometric, then 1e-8 apart after whole steps") << "step-resolved" << false;
}

void TestParticleBounce::zenoGuard()
{
    QFETCH(QString, sequence);
    QFETCH(bool, accumulates);

    // A span of 10 s: the time resolution is 1e-11 s.
    ZenoGuard guard(10);
    double t = 0, fired = -1, expected = -1, within = 0;
    // Feeds event i at t; false when the guard said Zeno.
    const auto event = [&](int i) {
        if (fired < 0 && guard.onEvent(i, t))
            fired = t;
        return fired < 0;
    };
    if (sequence == "geometric" || sequence == "alternating") {
        // τ_k = 2 (1 − 2^−k) → 2 (r = 0.5), or τ = Σ 0.7^k → 1/(1 − 0.7) over two functions.
        const double r = sequence == "geometric" ? 0.5 : 0.7;
        double d = sequence == "geometric" ? 1 : r;
        expected = sequence == "geometric" ? 2 : r / (1 - r);
        within = 1e-10;
        for (int k = 0; k < 200 && event(sequence == "geometric" ? 0 : k % 2); ++k, d *= r)
            t += d;
    } else if (sequence == "stalled") {
        double d = 0.45;
        for (int k = 0; k < 10000; ++k) {
            if (!event(0))
                break;
            if (d > 1e-8) {
                d *= 0.5;
            } else if (expected < 0) {
                expected = t; // the floor is reached here: the guard must stop within ten intervals
                within = 10e-8;
            }
            t += d > 1e-8 ? d : 1e-8 * (k % 2 ? 1.01 : 0.99);
        }
    } else if (sequence == "dead") {
        t = 1;
        expected = 1;
        within = 1e-14;
        for (int k = 0; k < 100 && event(0); ++k)
            t += 1e-15;
    } else if (sequence == "one among many") {
        // Ball 0 comes to rest at 2 (intervals 2^−k) while nineteen others bounce every 0.1·(1 + i/20) s.
        double d = 1, next0 = 0;
        std::vector<double> next(20, 0);
        for (int i = 1; i < 20; ++i)
            next[std::size_t(i)] = 0.01 * i;
        expected = 2;
        within = 1e-10;
        for (int k = 0; k < 100000; ++k) {
            int i = 0;
            for (int j = 1; j < 20; ++j)
                if (next[std::size_t(j)] < next[std::size_t(i)])
                    i = j;
            if (next0 <= next[std::size_t(i)])
                i = 0;
            t = i == 0 ? next0 : next[std::size_t(i)];
            if (!event(i))
                break;
            if (i == 0) {
                next0 += d;
                d *= 0.5;
            } else {
                next[std::size_t(i)] += 0.1 * (1 + i / 20.0);
            }
        }
    } else if (sequence == "periodic") {
        for (int k = 0; k < 100000 && event(0); ++k)
            t += 0.9;
    } else if (sequence == "many periodic") {
        std::vector<double> next(20), period(20);
        for (int i = 0; i < 20; ++i) {
            period[std::size_t(i)] = 0.5 + std::sqrt(2.0) * i / 7;
            next[std::size_t(i)] = std::fmod(std::sqrt(3.0) * i, 1.0);
        }
        for (int k = 0; k < 100000; ++k) {
            const auto i = std::size_t(std::min_element(next.begin(), next.end()) - next.begin());
            t = next[i];
            if (!event(int(i)))
                break;
            next[i] += period[i];
        }
    } else if (sequence == "step-resolved") {
        // Euler's cycle, scaled down: impacts 1e-8 apart after the fall, whole steps between them.
        double d = 0.45;
        for (int k = 0; k < 100000 && event(0); ++k) {
            d = std::max(0.5 * d, 1e-8);
            guard.wholeStep();
            guard.wholeStep();
            t += d;
        }
    }
    const QString report = QStringLiteral("%1: %2 (expected at %3 s)")
                               .arg(sequence,
                                    fired < 0 ? QStringLiteral("never fired")
                                              : QStringLiteral("fired at t = %1 s").arg(fired, 0, 'g', 15))
                               .arg(expected, 0, 'g', 15);
    qInfo("%s", qPrintable(report));
    QCOMPARE(fired >= 0, accumulates);
    if (accumulates)
        QVERIFY2(std::abs(fired - expected) <= within, msg(report));
}

void TestParticleBounce::startsBelowGround_data()
{
    QTest::addColumn<double>("gravityY");
    QTest::addColumn<QString>("grounds");
    QTest::addColumn<QString>("heights");
    QTest::addColumn<QString>("message"); // empty: the run starts

    QTest::newRow("below the ground") << -kGravity << "0:0.5" << "1,-1"
                                      << "particles[1]: starts below the ground effects[1] (y = -1 < 0)";
    QTest::newRow("below, rising under upward gravity") << kGravity << "0:0.5" << "-0.5"
                                                        << "particles[0]: starts below the ground effects[1] (y = -0.5 < 0)";
    QTest::newRow("between two grounds: below the higher") << -kGravity << "0:0.5, 2:0.5" << "3,1"
                                                           << "particles[1]: starts below the ground effects[2] (y = 1 < 2)";
    QTest::newRow("a hair below") << -kGravity << "0.5:0.5" << "0.49999999999999994"
                                  << "particles[0]: starts below the ground effects[1] (y = 0.5 < 0.5)";
    QTest::newRow("on the ground: contact, starts") << -kGravity << "0:0.5" << "0" << "";
}

void TestParticleBounce::startsBelowGround()
{
    QFETCH(double, gravityY);
    QFETCH(QString, grounds);
    QFETCH(QString, heights);
    QFETCH(QString, message);

    ParticlesDef def = scene(grounds, heights);
    def.effects[0] = gravity(0, gravityY);
    const ParticleSystem system(def);
    Trajectory trajectory;
    const RunResult result = run(system, fixedDef("rk4", 0.01), 0, 1, system.initialState(), trajectory);
    qInfo("%s: %s", QTest::currentDataTag(), qPrintable(describe(result)));
    if (message.isEmpty()) {
        QVERIFY2(result.status != RunStatus::InvalidInput, msg(describe(result)));
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            QVERIFY2(trajectory.state(i)[1] >= 0, msg(QStringLiteral("sank to %1 m").arg(trajectory.state(i)[1])));
        return;
    }
    QCOMPARE(int(result.status), int(RunStatus::InvalidInput));
    QCOMPARE(QString::fromStdString(result.message), message);
    QCOMPARE(trajectory.size(), std::size_t(0)); // refused before the first sample
    // A fixed particle is not touched by the grounds: pinned below one, it is no refusal.
    def.particles.back().fixed = true;
    const ParticleSystem pinned(def);
    if (def.particles.size() > 1) {
        Trajectory again;
        const RunResult ok = run(pinned, fixedDef("rk4", 0.01), 0, 0.1, pinned.initialState(), again);
        QVERIFY2(ok.status == RunStatus::Ok, msg(describe(ok)));
    }
}

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestParticleBounce)
#include "test_particle_bounce.moc"
