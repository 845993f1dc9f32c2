// fieldlab-bench-cloth: the cost of one implicit-euler step of a square cloth, against its size,
// and of radau5 (sparse LU) over the same time.
//
// The cloths are built like the gallery's 20 × 20 cloth (resources/scenes/20-cloth.json, checked
// at startup against the file): structural springs k = 50 N/m, damping 0.01 N·s/m, shear springs
// (both diagonals) k = 10 N/m, mass 0.01 kg per particle, the top corners and the top middle pinned,
// gravity, drag 0.02 kg/s, h = 1/30 s. Sides 16, 32, 64, 128 (--layout spacing: the spacing stays
// 0.2 m and the cloth grows; --layout size: the cloth stays 3.8 m wide and the spacing shrinks).
// --dimension 3: the same sheet in space ("dimension": 3), lying in the x–z plane at y = 2 and
// falling in −y, the same pins and springs: 3N unknowns, 3 × 3 blocks per spring.
//
// What one measurement is: the cloth falls W = 5 steps from its initial state (reduced full
// Newton); from that state one run is reset() + K = 10 consecutive steps of the stepper
// integrate() would use (makeMethod(def, &system): the reduced ReducedImplicit for a
// ParticleSystem, the dense OneStageImplicit for the same particles behind a plain System).
// A run is done once untimed (warm-up and check), then timed R times; the median of the R run
// times ÷ K is "ms/step". A run therefore includes what reset() costs again (the reduced form's
// symbolic analysis, the dense form's first Jacobian and LU), spread over K steps, as in any run.
// Counts per step (Newton iterations, factorisations, force-Jacobian evaluations, f evaluations,
// heap allocations) are those of the timed runs ÷ K.
//
// The split by phase is measured from outside: forceJacobians, the assembly of
// S = M − h ∂F/∂v − h² ∂F/∂x (ReducedMatrixAssembly, as ReducedImplicit::assemble), the sparse
// LDLᵀ factorisation, one solve and one f are each timed alone at the fallen state and multiplied by
// how many of them a step makes; "rest" is what the measured step has beyond their sum. Above
// ReducedImplicit::kIterativeCoordinates unknowns (64² and up) a step solves by conjugate gradients:
// the factorisation column is then the Jacobi preconditioner made at each assembly (LDLᵀ only when
// a solve does not converge), and full Newton's solves are its inexact ones, each to its forcing
// term, found by replaying one step's iteration at the fallen state and timed together.
//
// radau5: one integrate() run at atol = rtol = 1e-3 from the fallen state over 1/30 s (one
// implicit-euler step), timed once: steps, factorisations, wall and CPU time.
//
// This is a measuring tool, not a test: nothing here asserts a timing. The exit status is non-zero
// only when a run fails (a step that is not ok) or the options are wrong.

#include "alloc_counter.h"
#include "bench_arguments.h"

#include "fieldlab/conjugate_gradient.h"
#include "fieldlab/evaluator.h"
#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/particle_system.h"
#include "fieldlab/reduced_implicit.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/stepper.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

#ifndef FIELDLAB_BENCH_BUILD_TYPE
#define FIELDLAB_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef FIELDLAB_SCENES_DIR
#define FIELDLAB_SCENES_DIR ""
#endif

using fieldlab::bench::BenchArguments;

namespace {

using namespace fieldlab;
using Clock = std::chrono::steady_clock;

volatile double g_sink = 0;
void consume(double v) { g_sink = g_sink + v; }

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// CPU time of the calling thread, s: unlike the wall clock, it does not count the time other
/// processes hold the core.
double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Wall and CPU time since construction.
struct Stopwatch {
    Clock::time_point wall = Clock::now();
    double cpu = threadCpuSeconds();
    double wallSeconds() const { return secondsSince(wall); }
    double cpuSeconds() const { return threadCpuSeconds() - cpu; }
};

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// ---- The cloth ----------------------------------------------------------------------------------

enum class Layout { Spacing, Size };

constexpr double kH = 1.0 / 30.0;         ///< the gallery cloth's step
constexpr double kGallerySpacing = 0.2;   ///< m, between neighbours of a row
constexpr double kGalleryWidth = 3.8;     ///< m, 19 spacings
constexpr double kRowFactor = 0.999;      ///< rows start 0.1 % closer than the rest length (1.8002, 1.6004, …)
constexpr double kTop = 2.0;              ///< y of the top row
constexpr double kMass = 0.01;
constexpr double kStructuralK = 50, kStructuralDamping = 0.01;
constexpr double kShearK = 10;
constexpr double kDrag = 0.02;

double spacingFor(int side, Layout layout)
{
    return layout == Layout::Spacing ? kGallerySpacing : kGalleryWidth / double(side - 1);
}

/// side × side particles, row-major from the top-left, effects in the gallery file's order: gravity,
/// drag, then per particle its lower-left shear spring, right and lower structural ones, lower-right
/// shear one.
ParticlesDef makeCloth(int side, Layout layout, int dimension = 2)
{
    const double s = spacingFor(side, layout);
    ParticlesDef def;
    def.dimension = dimension;
    def.particles.reserve(std::size_t(side) * std::size_t(side));
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c) {
            ParticleDef p;
            // In 3-D the rows run along +z, the sheet flat at y = kTop (the Baraff–Witkin picture).
            p.x = dimension == 3 ? SpaceVector{(c - 0.5 * (side - 1)) * s, kTop, kRowFactor * s * r}
                                 : SpaceVector{(c - 0.5 * (side - 1)) * s, kTop - kRowFactor * s * r, 0};
            p.v = {0, 0, 0};
            p.mass = kMass;
            p.fixed = r == 0 && (c == 0 || c == side / 2 || c == side - 1);
            def.particles.push_back(p);
        }
    def.effects.push_back(GravityDef{{0, -9.81}});
    def.effects.push_back(DragDef{kDrag});
    const double diagonal = s * std::sqrt(2.0);
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c) {
            const int i = r * side + c;
            if (r + 1 < side && c > 0)
                def.effects.push_back(SpringDef{i, i + side - 1, kShearK, diagonal, 0.0});
            if (c + 1 < side)
                def.effects.push_back(SpringDef{i, i + 1, kStructuralK, s, kStructuralDamping});
            if (r + 1 < side)
                def.effects.push_back(SpringDef{i, i + side, kStructuralK, s, kStructuralDamping});
            if (r + 1 < side && c + 1 < side)
                def.effects.push_back(SpringDef{i, i + side + 1, kShearK, diagonal, 0.0});
        }
    return def;
}

/// Whether makeCloth(20, spacing) is the gallery cloth: "matches …" or what differs.
std::string checkAgainstGallery()
{
    const std::string file = std::string(FIELDLAB_SCENES_DIR) + "/20-cloth.json";
    Scene scene;
    try {
        scene = loadSceneFile(file);
    } catch (const std::exception &e) {
        return std::string("not checked (") + e.what() + ")";
    }
    const auto *gallery = std::get_if<ParticlesDef>(&scene.field);
    if (gallery == nullptr)
        return "MISMATCH: " + file + " is not a particle scene";
    const ParticlesDef mine = makeCloth(20, Layout::Spacing);
    auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(b)); };
    if (gallery->particles.size() != mine.particles.size() || gallery->effects.size() != mine.effects.size())
        return "MISMATCH: " + std::to_string(gallery->particles.size()) + " particles and " +
               std::to_string(gallery->effects.size()) + " effects in the file";
    for (std::size_t i = 0; i < mine.particles.size(); ++i) {
        const ParticleDef &a = mine.particles[i], &b = gallery->particles[i];
        if (!near(a.x[0], b.x[0]) || !near(a.x[1], b.x[1]) || !near(a.v[0], b.v[0]) || !near(a.v[1], b.v[1]) ||
            !near(a.mass, b.mass) || a.fixed != b.fixed)
            return "MISMATCH at particles[" + std::to_string(i) + "]";
    }
    for (std::size_t e = 0; e < mine.effects.size(); ++e) {
        const EffectDef &a = mine.effects[e], &b = gallery->effects[e];
        bool same = a.index() == b.index();
        if (same && std::holds_alternative<SpringDef>(a)) {
            const SpringDef &p = std::get<SpringDef>(a), &q = std::get<SpringDef>(b);
            same = p.a == q.a && p.b == q.b && near(p.k, q.k) && near(p.rest, q.rest) && near(p.damping, q.damping);
        } else if (same && std::holds_alternative<GravityDef>(a)) {
            same = near(std::get<GravityDef>(a).g[0], std::get<GravityDef>(b).g[0]) &&
                   near(std::get<GravityDef>(a).g[1], std::get<GravityDef>(b).g[1]);
        } else if (same && std::holds_alternative<DragDef>(a)) {
            same = near(std::get<DragDef>(a).k, std::get<DragDef>(b).k);
        }
        if (!same)
            return "MISMATCH at effects[" + std::to_string(e) + "]";
    }
    for (const IntegratorDef &integrator : scene.integrators)
        if (integrator.solver.method == "implicit-euler" && !near(integrator.solver.h, kH))
            return "MISMATCH: the file's implicit-euler h is " + std::to_string(integrator.solver.h);
    return "makeCloth(20) matches resources/scenes/20-cloth.json (particles, springs, effects, h)";
}

/// The particles as a generic first-order system: not a SecondOrderSystem, so integrate() (and
/// makeMethod) give them the dense OneStageImplicit with its 4N × 4N LU.
class DenseView final : public System {
public:
    explicit DenseView(const ParticleSystem &particles) : m_particles(particles) {}
    int dimension() const override { return m_particles.dimension(); }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override { m_particles.evaluate(t, x, dxdt); }
    bool hasJacobian() const override { return true; }
    void jacobian(double t, const Vector &x, Matrix &J) const override { m_particles.jacobian(t, x, J); }
    std::unique_ptr<System> clone() const override { return std::make_unique<DenseView>(m_particles); }

private:
    const ParticleSystem &m_particles;
};

// ---- Settings -----------------------------------------------------------------------------------

struct Settings {
    bool quick = false;
    bool csv = false;
    Layout layout = Layout::Spacing;
    int dimension = 2; ///< --dimension: the cloth in the plane or in space
    std::vector<int> sides{16, 32, 64, 128};
    std::vector<int> denseSides{16, 32};
    int repeats = 0;      ///< 0: chosen from the cost of a run (7, 5 or 3)
    int steps = 10;       ///< K: steps per run
    int fallSteps = 5;    ///< W: steps of falling before the measured state
    double phaseMs = 20;  ///< least duration of one timed batch of a phase
    int phaseBatches = 5;
};

SolverDef solverDef(NewtonMode mode)
{
    SolverDef def = defaultSolverDef();
    def.method = "implicit-euler";
    def.h = kH;
    def.newton.mode = mode;
    return def;
}

// ---- Step timing --------------------------------------------------------------------------------

struct StepTiming {
    bool ok = false;
    std::string error;
    std::string stepperTitle;
    int steps = 0, repeats = 0;
    bool warmupIsSample = false;    ///< one slow run only, timed (no separate warm-up)
    double msPerStep = 0, msMin = 0, msMax = 0; ///< wall clock
    double cpuMsPerStep = 0;        ///< thread CPU time, median
    double newton = 0, factorisations = 0, jacobians = 0, fEvals = 0, allocs = -1; ///< per step
    double integrateMsPerStep = -1; ///< the integrate() run (warm-up and check), ms/step (-1: not run)
    bool integrateMatches = true;
    Vector end;                     ///< the state after the K steps
};

/// K steps of the stepper makeMethod(def, &system) gives, from (t0, x0), after a reset().
class StepRunner {
public:
    StepRunner(const System &system, NewtonMode mode, double t0, const Vector &x0, int steps)
        : m_system(system), m_def(solverDef(mode)), m_method(makeMethod(m_def, &system)), m_t0(t0), m_x0(x0),
          m_steps(steps), m_x(x0.size()), m_x1(x0.size())
    {
    }

    const Stepper &stepper() const { return *m_method.fixed; }
    const SolverDef &def() const { return m_def; }
    int steps() const { return m_steps; }

    /// One run; false (and error) when a step is not ok.
    bool run(RunStats &stats, std::string &error)
    {
        Stepper &stepper = *m_method.fixed;
        Evaluator f(m_system, stats);
        stepper.reset(int(m_x0.size()));
        m_x = m_x0;
        for (int k = 0; k < m_steps; ++k) {
            const double t = m_t0 + k * kH;
            const StepCode code = stepper.step(f, t, m_x, kH, m_x1, nullptr);
            if (code != StepCode::Ok) {
                error = "step " + std::to_string(k + 1) + " failed (code " + std::to_string(int(code)) + ")";
                return false;
            }
            stepper.accept();
            m_x.swap(m_x1);
        }
        consume(m_x[0]);
        return true;
    }

    const Vector &state() const { return m_x; }

private:
    const System &m_system;
    SolverDef m_def;
    MethodInstance m_method;
    double m_t0;
    Vector m_x0;
    int m_steps;
    Vector m_x, m_x1;
};

int repeatsFor(double runSeconds, const Settings &settings)
{
    if (settings.repeats > 0)
        return settings.repeats;
    if (settings.quick)
        return runSeconds < 0.2 ? 3 : 1;
    return runSeconds < 0.5 ? 7 : runSeconds < 2.5 ? 5 : 3;
}

/// Keeps the last sample only.
struct LastSample final : Observer {
    Vector x;
    void onSample(double, const Vector &state) override { x = state; }
};

/// Times runs of `steps` steps from (t0, x0). The warm-up is one integrate() run over the same
/// steps (which must give the same counts and end state as the stepper loop), unless a run is slow
/// enough (over slowSeconds, dense path) to be its own only sample.
StepTiming timeSteps(const System &system, NewtonMode mode, double t0, const Vector &x0, int steps,
                     const Settings &settings, double slowSeconds)
{
    StepTiming timing;
    StepRunner runner(system, mode, t0, x0, steps);
    timing.stepperTitle = runner.stepper().info().title;
    timing.steps = steps;
    const double stepsD = double(steps);

    std::vector<double> wall, cpu;
    RunStats stats;
    std::int64_t runsCounted = 0;
    unsigned long long allocs = 0;
    auto timedRun = [&]() {
        const unsigned long long before = bench::allocationCount();
        const Stopwatch watch;
        if (!runner.run(stats, timing.error))
            return false;
        cpu.push_back(watch.cpuSeconds() * 1e3 / stepsD);
        wall.push_back(watch.wallSeconds() * 1e3 / stepsD);
        allocs += bench::allocationCount() - before;
        ++runsCounted;
        return true;
    };

    std::optional<RunResult> integrated;
    Vector integratedEnd;
    double warmSeconds = 0;
    if (slowSeconds > 0) {
        // Dense path: the first stepper run is the warm-up, or the only sample when it is slow.
        if (!timedRun())
            return timing;
        warmSeconds = wall.back() * stepsD * 1e-3;
        timing.end = runner.state();
        if (warmSeconds > slowSeconds && settings.repeats == 0) {
            timing.warmupIsSample = true;
        } else {
            wall.clear();
            cpu.clear();
            stats = RunStats{};
            runsCounted = 0;
            allocs = 0;
        }
    } else {
        InitialValueProblem ivp;
        ivp.t0 = t0;
        ivp.t1 = t0 + steps * kH;
        ivp.x0 = x0;
        OutputDef output;
        output.kind = OutputDef::Kind::Frames;
        output.frameInterval = ivp.t1 - ivp.t0;
        LastSample last;
        const Stopwatch watch;
        integrated = integrate(system, runner.def(), ivp, output, last);
        warmSeconds = watch.wallSeconds();
        timing.integrateMsPerStep = warmSeconds * 1e3 / stepsD;
        integratedEnd = last.x;
        if (integrated->status != RunStatus::Ok) {
            timing.error = "integrate(): " + integrated->message;
            return timing;
        }
    }
    timing.repeats = timing.warmupIsSample ? 1 : repeatsFor(warmSeconds, settings);
    for (int r = int(wall.size()); r < timing.repeats; ++r)
        if (!timedRun())
            return timing;
    timing.end = runner.state();

    const double stepsTimed = stepsD * double(runsCounted);
    timing.msPerStep = median(wall);
    timing.cpuMsPerStep = median(cpu);
    timing.msMin = *std::min_element(wall.begin(), wall.end());
    timing.msMax = *std::max_element(wall.begin(), wall.end());
    timing.newton = double(stats.newtonIterations) / stepsTimed;
    timing.factorisations = double(stats.luDecompositions) / stepsTimed;
    timing.jacobians = double(stats.jacobianEvals) / stepsTimed;
    timing.fEvals = double(stats.fEvals) / stepsTimed;
    if (bench::allocationCountAvailable())
        timing.allocs = double(allocs) / stepsTimed;

    if (integrated) {
        // integrate() must have taken the very steps of the loop: same counts, same end state.
        const RunStats &s = integrated->stats;
        const double perRun = double(runsCounted);
        const double scale = 1 + timing.end.cwiseAbs().maxCoeff();
        timing.integrateMatches =
            s.accepted == steps && double(s.fEvals) * perRun == double(stats.fEvals) &&
            double(s.newtonIterations) * perRun == double(stats.newtonIterations) &&
            double(s.luDecompositions) * perRun == double(stats.luDecompositions) &&
            integratedEnd.size() == x0.size() && (integratedEnd - timing.end).cwiseAbs().maxCoeff() <= 1e-12 * scale;
        if (!timing.integrateMatches)
            std::cerr << "fieldlab-bench-cloth: check: integrate() differs from the stepper loop (steps "
                      << s.accepted << ", f " << s.fEvals << " vs " << double(stats.fEvals) / perRun << ")\n";
    }
    timing.ok = true;
    return timing;
}

// ---- Phases, timed alone ------------------------------------------------------------------------

struct PerCall {
    double wall = 0, cpu = 0; ///< s per call, medians over the batches
};

/// Seconds per call of fn over batches of at least minMs each (at least one call per batch).
PerCall secondsPerCall(const std::function<void()> &fn, const Settings &settings)
{
    const Stopwatch first;
    fn();
    const double once = std::max(first.wallSeconds(), 1e-9);
    const int calls = std::max(1, int(std::ceil(settings.phaseMs * 1e-3 / once)));
    std::vector<double> wall, cpu;
    for (int b = 0; b < settings.phaseBatches; ++b) {
        const Stopwatch watch;
        for (int c = 0; c < calls; ++c)
            fn();
        cpu.push_back(watch.cpuSeconds() / calls);
        wall.push_back(watch.wallSeconds() / calls);
    }
    return {median(wall), median(cpu)};
}

/// Heap allocations of one call of fn.
double allocationsOf(const std::function<void()> &fn)
{
    if (!bench::allocationCountAvailable())
        return -1;
    const unsigned long long before = bench::allocationCount();
    fn();
    return double(bench::allocationCount() - before);
}

struct Phase {
    double ms = 0;     ///< wall, per call
    double cpuMs = 0;  ///< thread CPU time, per call
    double allocs = -1;
};

Phase measurePhase(const std::function<void()> &fn, const Settings &settings)
{
    const PerCall t = secondsPerCall(fn, settings);
    Phase p;
    p.ms = t.wall * 1e3;
    p.cpuMs = t.cpu * 1e3;
    p.allocs = allocationsOf(fn);
    return p;
}

struct ReducedPhases {
    Phase f, forceJacobians, assembly, analysis, factorisation, solve;
    /// Above kIterativeCoordinates (CG): the Jacobi preconditioner made at each assembly, and the
    /// inexact solves of one full-Newton step, each to its forcing term, timed together.
    bool iterative = false;
    Phase preconditioner, newtonSolves;
    int newtonSolveCount = 0;
    long long nnzS = 0, nnzL = 0;  ///< S and L as stored (S both triangles, L the strict lower part)
    int m = 0;
};

/// The phases of a reduced step at state x, each timed alone. The assembly and the factorisation
/// are the operations of ReducedImplicit::assemble and ::solve (implicit Euler: γ = h).
ReducedPhases measureReducedPhases(const ParticleSystem &particles, double t, const Vector &x, const Settings &settings)
{
    const SecondOrderSystem &system = particles;
    ReducedPhases p;
    const int m = system.coordinates();
    p.m = m;
    const double gamma = kH;
    Vector dxdt(system.dimension());
    SparseMatrix dFdx, dFdv, S;
    Eigen::SimplicialLDLT<SparseMatrix> ldlt;

    auto f = [&] {
        system.evaluate(t, x, dxdt);
        consume(dxdt[0]);
    };
    auto jacobians = [&] { system.forceJacobians(t, x, dFdx, dFdv); };
    ReducedMatrixAssembly assembly;
    auto assemble = [&] { assembly.assemble(system, dFdx, dFdv, gamma, S); };
    auto analyse = [&] { ldlt.analyzePattern(S); };
    auto factor = [&] {
        ldlt.factorize(S);
        consume(ldlt.vectorD()[0]);
    };
    Vector rhs = (dxdt.tail(m).array() * system.masses().array()).matrix();
    // Above kIterativeCoordinates the step solves S by conjugate gradients (ReducedImplicit): the
    // solve phase is then one CG solve to the linearized step's tolerance (full Newton's inexact
    // solves stop earlier, at its forcing terms).
    const bool iterative = m >= ReducedImplicit::kIterativeCoordinates;
    JacobiConjugateGradient cg;
    Vector solution;
    auto solve = [&] {
        Vector r = rhs;
        if (iterative)
            cg.solve(r, solution);
        else
            solution = ldlt.solve(r);
        consume(solution[0]);
    };

    f();
    p.f = measurePhase(f, settings);
    p.forceJacobians = measurePhase(jacobians, settings);
    p.assembly = measurePhase(assemble, settings);
    p.analysis = measurePhase(analyse, settings);
    p.factorisation = measurePhase(factor, settings);
    if (ldlt.info() != Eigen::Success)
        std::cerr << "fieldlab-bench-cloth: the replica LDLT failed at m = " << m << '\n';
    rhs = (dxdt.tail(m).array() * system.masses().array()).matrix();
    p.iterative = iterative;
    if (iterative) {
        cg.setTolerance(ReducedImplicit::kLinearizedSolveTolerance);
        cg.setMaxIterations(ReducedImplicit::cgIterationCap(m));
        p.preconditioner = measurePhase([&] { cg.compute(S); }, settings);
    }
    p.solve = measurePhase(solve, settings);
    if (iterative) {
        // Full Newton's solves are inexact (ReducedImplicit::step): each only to the forcing term
        // ηₖ of its iteration, and after a re-linearisation on a fresh S. One step's iteration from
        // x is replayed as the step does it (implicit Euler: stage x0 + h v0 + h Δv, v0 + Δv; a
        // fresh S at the stage when the rate would not converge within the iterations left) to
        // find each solve's matrix, right-hand side and ηₖ; then those solves are timed together.
        using Cg = decltype(cg);
        const NewtonDef newton = solverDef(NewtonMode::Full).newton;
        const Vector &mass = system.masses();
        const Vector v0 = x.tail(m);
        Vector dv = Vector::Zero(m), stage(x.size()), fStage(x.size());
        std::vector<std::unique_ptr<SparseMatrix>> matrices;
        std::vector<std::unique_ptr<Cg>> solvers; ///< one per matrix, its preconditioner made
        struct Solve {
            std::size_t solver;
            Vector rhs;
            double forcing;
        };
        std::vector<Solve> solves;
        auto linearise = [&](const SparseMatrix &at) {
            matrices.push_back(std::make_unique<SparseMatrix>(at));
            solvers.push_back(std::make_unique<Cg>());
            solvers.back()->setMaxIterations(ReducedImplicit::cgIterationCap(m));
            solvers.back()->compute(*matrices.back());
        };
        linearise(S);
        double forcing = ReducedImplicit::kMaxForcing, previousResidual = 0, previous = 0;
        bool fresh = false;
        for (int k = 0; k < newton.maxIterations; ++k) {
            stage.head(m) = x.head(m) + kH * v0 + gamma * dv;
            stage.tail(m) = v0 + dv;
            system.evaluate(t + kH, stage, fStage);
            Vector r = kH * fStage.tail(m) - dv;
            for (int i = 0; i < m; ++i)
                r[i] = system.isFixed(i) ? 0.0 : r[i] * mass[i];
            const double residual = r.norm();
            forcing = k == 0 ? ReducedImplicit::kMaxForcing
                             : ReducedImplicit::inexactNewtonForcing(forcing, residual, previousResidual);
            previousResidual = residual;
            Cg &solver = *solvers.back();
            solver.setTolerance(forcing);
            Vector delta;
            solver.solve(r, delta);
            solves.push_back({solvers.size() - 1, r, forcing});
            dv += delta;
            const double size = (delta.array().abs() / (1.0 + dv.array().abs() + v0.array().abs())).maxCoeff();
            const double rate = k > 0 ? size / previous : 0.0;
            if (size <= newton.tolerance || (k > 0 && rate >= 1.0 && size < 1e3 * newton.tolerance) ||
                (k > 0 && rate > newton.maxContraction && fresh))
                break; // converged, stagnant at round-off, or diverging
            fresh = false;
            if (k > 0 && size * std::pow(rate, newton.maxIterations - 1 - k) > newton.tolerance) {
                stage.head(m) = x.head(m) + kH * v0 + gamma * dv;
                stage.tail(m) = v0 + dv;
                SparseMatrix dFdxStage, dFdvStage, fresher;
                system.forceJacobians(t + kH, stage, dFdxStage, dFdvStage);
                ReducedMatrixAssembly stageAssembly;
                stageAssembly.assemble(system, dFdxStage, dFdvStage, gamma, fresher);
                linearise(fresher);
                fresh = true;
            }
            previous = size;
        }
        p.newtonSolves = measurePhase(
            [&] {
                for (const Solve &one : solves) {
                    Cg &solver = *solvers[one.solver];
                    solver.setTolerance(one.forcing);
                    solver.solve(one.rhs, solution);
                    consume(solution[0]);
                }
            },
            settings);
        p.newtonSolveCount = int(solves.size());
    }
    p.nnzS = S.nonZeros();
    p.nnzL = ldlt.matrixL().nestedExpression().nonZeros();
    return p;
}

struct DensePhases {
    Phase f, jacobian, factorisation, solve;
    bool measured = false;
};

DensePhases measureDensePhases(const DenseView &system, double t, const Vector &x, const Settings &settings)
{
    DensePhases p;
    const int n = system.dimension();
    Vector dxdt(n);
    Matrix J(n, n);
    IterationMatrix matrix;
    Settings once = settings;
    once.phaseBatches = 1;
    once.phaseMs = 0; // one call per batch: these are slow
    auto f = [&] {
        system.evaluate(t, x, dxdt);
        consume(dxdt[0]);
    };
    auto jacobian = [&] { system.jacobian(t, x, J); };
    auto factor = [&] { matrix.factor(J, kH); };
    Vector rhs = dxdt;
    auto solve = [&] {
        Vector r = rhs;
        matrix.solve(r);
        consume(r[0]);
    };
    f();
    p.f = measurePhase(f, settings);
    p.jacobian = measurePhase(jacobian, once);
    p.factorisation = measurePhase(factor, once);
    rhs = dxdt;
    p.solve = measurePhase(solve, settings);
    p.measured = true;
    return p;
}

// ---- One cloth ----------------------------------------------------------------------------------

/// One radau5 run of integrate() from the fallen state over one implicit-euler step's time, 1/30 s.
struct Radau5Timing {
    bool ok = false;
    std::string error;
    RunStats stats;
    double wallSeconds = 0, cpuSeconds = 0;
    double gap = -1; ///< max |X_radau5 − X_reduced full| ÷ max |X| at the end (implicit Euler's own error)
};

struct ClothResult {
    int side = 0;
    int particles = 0, springs = 0, unknowns = 0;  ///< unknowns: the reduced system's m = dN
    int n = 0;                                      ///< state components, 2m
    double fallTime = 0;
    StepTiming reduced[2];  ///< [full, linearized]
    ReducedPhases phases;
    bool dense = false;
    StepTiming denseTiming[2];
    DensePhases densePhases;
    double gap[2] = {-1, -1};  ///< dense vs reduced end states, relative to max |X|
    Radau5Timing radau5;
};

/// radau5 at atol = rtol = kRadau5Tol over [t0, t0 + kH] from x0, through integrate() (so the
/// ParticleSystem's sparse path: SparseLU of the two m × m Schur complements).
constexpr double kRadau5Tol = 1e-3;

Radau5Timing timeRadau5(const ParticleSystem &particles, double t0, const Vector &x0, const Vector &reducedEnd)
{
    Radau5Timing timing;
    SolverDef def = defaultSolverDef();
    def.method = "radau5";
    def.adaptive = true;
    def.h = 0;
    def.tolerance = Tolerance::mixed(kRadau5Tol, kRadau5Tol);
    InitialValueProblem ivp;
    ivp.t0 = t0;
    ivp.t1 = t0 + kH;
    ivp.x0 = x0;
    OutputDef output;
    output.kind = OutputDef::Kind::Frames;
    output.frameInterval = kH;
    LastSample last;
    const Stopwatch watch;
    const RunResult r = integrate(particles, def, ivp, output, last);
    timing.wallSeconds = watch.wallSeconds();
    timing.cpuSeconds = watch.cpuSeconds();
    timing.stats = r.stats;
    if (r.status != RunStatus::Ok) {
        timing.error = "radau5: " + r.message;
        return timing;
    }
    if (reducedEnd.size() == last.x.size())
        timing.gap = (last.x - reducedEnd).cwiseAbs().maxCoeff() / reducedEnd.cwiseAbs().maxCoeff();
    timing.ok = true;
    return timing;
}

/// A dense run slower than this is timed once, without a warm-up.
double denseSlowSeconds(const Settings &settings) { return settings.quick ? 0.05 : 3.0; }

const NewtonMode kModes[2] = {NewtonMode::Full, NewtonMode::Linearized};

ClothResult measureCloth(int side, bool withDense, const Settings &settings, int &failures)
{
    ClothResult result;
    result.side = side;
    const ParticlesDef def = makeCloth(side, settings.layout, settings.dimension);
    const ParticleSystem particles(def);
    result.n = particles.dimension(); // 4N in the plane, 6N in space
    result.particles = particles.particleCount();
    result.unknowns = particles.coordinates();
    for (const EffectDef &e : def.effects)
        result.springs += std::holds_alternative<SpringDef>(e) ? 1 : 0;

    // The measured state: W steps of falling from rest.
    Vector x = particles.initialState();
    {
        StepRunner fall(particles, NewtonMode::Full, 0.0, x, settings.fallSteps);
        RunStats stats;
        std::string error;
        if (!fall.run(stats, error)) {
            std::cerr << "fieldlab-bench-cloth: " << side << "²: falling: " << error << '\n';
            ++failures;
            return result;
        }
        x = fall.state();
    }
    const double t0 = settings.fallSteps * kH;
    result.fallTime = t0;

    for (int k = 0; k < 2; ++k) {
        result.reduced[k] = timeSteps(particles, kModes[k], t0, x, settings.steps, settings, 0);
        const StepTiming &r = result.reduced[k];
        if (!r.ok) {
            ++failures;
            std::cerr << "fieldlab-bench-cloth: " << side << "² reduced " << newtonModeName(kModes[k]) << ": "
                      << r.error << '\n';
        } else if (r.stepperTitle.find("reduced") == std::string::npos) {
            std::cerr << "fieldlab-bench-cloth: " << side << "²: the ParticleSystem did not get the reduced form ("
                      << r.stepperTitle << ")\n";
            ++failures;
        } else if (!r.integrateMatches) {
            ++failures;
        }
    }
    result.phases = measureReducedPhases(particles, t0, x, settings);
    {
        // implicit-euler's one step of kH from the same state, for the gap.
        StepRunner one(particles, NewtonMode::Full, t0, x, 1);
        RunStats stats;
        std::string error;
        const bool stepped = one.run(stats, error);
        result.radau5 = timeRadau5(particles, t0, x, stepped ? one.state() : Vector());
        if (!result.radau5.ok) {
            ++failures;
            std::cerr << "fieldlab-bench-cloth: " << side << "² " << result.radau5.error << '\n';
        }
    }

    const int n = result.n;
    if (withDense && n > kMaxDenseDimension) {
        // integrate() refuses a dense n × n Jacobian there (denseMethodProblem): not measured.
        std::cerr << "fieldlab-bench-cloth: " << side << "²: no dense path beyond " << kMaxDenseDimension
                  << " state components (" << *denseJacobianProblem(n) << ")\n";
        withDense = false;
    }
    if (withDense) {
        result.dense = true;
        const DenseView view(particles);
        // A dense step costs a 4N × 4N LU (and J) at least now and then: short runs beyond 16².
        const bool small = n <= 2048 && !settings.quick;
        const int steps = small ? settings.steps : std::min(settings.steps, 2);
        for (int k = 0; k < 2; ++k) {
            result.denseTiming[k] = timeSteps(view, kModes[k], t0, x, steps, settings, denseSlowSeconds(settings));
            const StepTiming &d = result.denseTiming[k];
            if (!d.ok) {
                ++failures;
                std::cerr << "fieldlab-bench-cloth: " << side << "² dense " << newtonModeName(kModes[k]) << ": "
                          << d.error << '\n';
                continue;
            }
            if (d.stepperTitle.find("reduced") != std::string::npos) {
                std::cerr << "fieldlab-bench-cloth: the dense view got the reduced form\n";
                ++failures;
            }
            // The reduced end state after the same number of steps.
            StepRunner reduced(particles, kModes[k], t0, x, steps);
            RunStats stats;
            std::string error;
            if (reduced.run(stats, error))
                result.gap[k] = (d.end - reduced.state()).cwiseAbs().maxCoeff() / reduced.state().cwiseAbs().maxCoeff();
        }
        if (n <= 2048)
            result.densePhases = measureDensePhases(view, t0, x, settings);
    }
    return result;
}

// ---- Fits ---------------------------------------------------------------------------------------

/// Least-squares slope of log y against log x.
double logSlope(const std::vector<double> &x, const std::vector<double> &y)
{
    const std::size_t n = x.size();
    if (n < 2)
        return NAN;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += std::log(x[i]);
        my += std::log(y[i]);
    }
    mx /= double(n);
    my /= double(n);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
        sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
    }
    return sxx > 0 ? sxy / sxx : NAN;
}

// ---- Output -------------------------------------------------------------------------------------

std::string fmt(const char *format, double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

/// Milliseconds with about three significant digits.
std::string fmtMs(double ms)
{
    if (std::isnan(ms))
        return "-";
    if (ms < 0)
        return "−" + fmtMs(-ms);
    if (ms >= 100)
        return fmt("%.0f", ms);
    if (ms >= 10)
        return fmt("%.1f", ms);
    if (ms >= 1)
        return fmt("%.2f", ms);
    if (ms >= 0.1)
        return fmt("%.3f", ms);
    return fmt("%.4f", ms);
}

std::string fmtCount(double v) { return v < 0 ? "n/a" : v >= 100 || v == std::floor(v) ? fmt("%.0f", v) : fmt("%.1f", v); }

std::string cpuName()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos)
                return line.substr(colon + 2);
        }
    return "unknown CPU";
}

void printTable(const std::vector<std::string> &header, const std::vector<std::vector<std::string>> &rows,
                std::size_t leftColumns)
{
    std::vector<std::size_t> width(header.size());
    auto length = [](const std::string &s) {
        std::size_t n = 0;
        for (unsigned char c : s)
            n += (c & 0xC0) != 0x80; // count UTF-8 code points
        return n;
    };
    for (std::size_t c = 0; c < header.size(); ++c) {
        width[c] = std::max<std::size_t>(3, length(header[c]));
        for (const auto &row : rows)
            width[c] = std::max(width[c], length(row[c]));
    }
    auto cell = [&](const std::string &s, std::size_t c) {
        const std::string pad(width[c] - length(s), ' ');
        return c < leftColumns ? s + pad : pad + s;
    };
    std::cout << '|';
    for (std::size_t c = 0; c < header.size(); ++c)
        std::cout << ' ' << cell(header[c], c) << " |";
    std::cout << "\n|";
    for (std::size_t c = 0; c < header.size(); ++c)
        std::cout << (c < leftColumns ? ":" + std::string(width[c] + 1, '-') : std::string(width[c] + 1, '-') + ":")
                  << '|';
    std::cout << '\n';
    for (const auto &row : rows) {
        std::cout << '|';
        for (std::size_t c = 0; c < header.size(); ++c)
            std::cout << ' ' << cell(row[c], c) << " |";
        std::cout << '\n';
    }
    std::cout << '\n';
}

/// Per-step time of each phase of a reduced step: phase cost × how many a step makes.
struct Split {
    double jac, assembly, factor, solve, f, analysis, sum;
};

/// In thread CPU time, phases and step alike, each phase charged as the step does it (full: the
/// full-Newton timing). Under CG a step makes no LDLᵀ factorisation nor analysis but when a solve
/// does not converge (then both: ReducedImplicit::solve analyses anew), the preconditioner at each
/// assembly, and full Newton's solves are its inexact ones.
Split splitOf(const ReducedPhases &p, const StepTiming &t, bool full)
{
    Split s{};
    s.jac = p.forceJacobians.cpuMs * t.jacobians;
    s.assembly = p.assembly.cpuMs * t.jacobians;
    s.factor = p.factorisation.cpuMs * t.factorisations;
    s.f = p.f.cpuMs * t.fEvals;
    if (p.iterative) {
        s.factor += p.preconditioner.cpuMs * t.jacobians;
        s.analysis = p.analysis.cpuMs * t.factorisations;
        s.solve = full && p.newtonSolveCount > 0 ? p.newtonSolves.cpuMs / p.newtonSolveCount * t.newton
                                                 : p.solve.cpuMs * t.newton;
    } else {
        s.analysis = p.analysis.cpuMs / t.steps; // once per run (reset)
        s.solve = p.solve.cpuMs * t.newton;
    }
    s.sum = s.jac + s.assembly + s.factor + s.solve + s.f + s.analysis;
    return s;
}

std::string sideName(int side) { return std::to_string(side) + "²"; }

struct CsvWriter {
    void header() const { std::cout << "section,path,mode,side,particles,quantity,value\n"; }
    void row(const std::string &section, const std::string &path, const std::string &mode, int side, int particles,
             const std::string &quantity, double value) const
    {
        std::cout << section << ',' << path << ',' << mode << ',';
        if (side > 0)
            std::cout << side << ',' << particles;
        else
            std::cout << ',';
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.6g", value);
        std::cout << ',' << quantity << ',' << buffer << '\n';
    }
};

void csvStep(const CsvWriter &csv, const ClothResult &c, const char *path, const char *mode, const StepTiming &t)
{
    if (!t.ok) {
        csv.row("step", path, mode, c.side, c.particles, "failed", 1);
        return;
    }
    const std::pair<const char *, double> values[] = {
        {"ms_per_step", t.msPerStep}, {"ms_per_step_min", t.msMin}, {"ms_per_step_max", t.msMax},
        {"cpu_ms_per_step", t.cpuMsPerStep},
        {"newton_per_step", t.newton}, {"factorisations_per_step", t.factorisations},
        {"force_jacobians_per_step", t.jacobians}, {"f_per_step", t.fEvals}, {"allocs_per_step", t.allocs},
        {"steps_per_run", double(t.steps)}, {"repeats", double(t.repeats)}};
    for (const auto &[name, value] : values)
        csv.row("step", path, mode, c.side, c.particles, name, value);
    if (t.integrateMsPerStep >= 0)
        csv.row("step", path, mode, c.side, c.particles, "integrate_ms_per_step", t.integrateMsPerStep);
}

// ---- Options ------------------------------------------------------------------------------------

void usage(std::ostream &out)
{
    out << "usage: fieldlab-bench-cloth [--quick] [--format table|csv] [--layout spacing|size] [--dimension 2|3]\n"
           "                            [--sides 16,32,...] [--dense-sides 16,...] [--repeats N] [--steps K]\n"
           "  --quick         16² and 32² only (dense 16²), 3 repeats: a smoke run, rough figures\n"
           "  --format        table: Markdown tables (default); csv: one row per figure\n"
           "  --dimension     2: the cloth in the plane (default); 3: in space, flat in x–z, falling in −y\n"
           "                  (no dense sides unless --dense-sides is given)\n"
           "  --layout        spacing: 0.2 m between neighbours, the cloth grows (default);\n"
           "                  size: the cloth stays 3.8 m wide, the spacing shrinks\n"
           "  --sides         cloth sides to measure (default 16,32,64,128)\n"
           "  --dense-sides   sides also measured through the dense path (default 16,32; 'none'; at most 32,\n"
           "                  4096 state components: beyond, a dense Jacobian is refused)\n"
           "  --repeats N     timed runs per measurement (default: 7, 5 or 3 by the cost of a run)\n"
           "  --steps K       steps per run (default 10)\n";
}

bool parseSides(const std::string &text, std::vector<int> &sides)
{
    sides.clear();
    if (text == "none")
        return true;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char *end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str() || *end != '\0' || v < 3 || v > 512)
            return false;
        sides.push_back(int(v));
    }
    return !sides.empty();
}

bool parseArgs(int argc, char **argv, Settings &s)
{
    bool sidesGiven = false, denseGiven = false;
    BenchArguments args("fieldlab-bench-cloth", argc, argv);
    while (args.next()) {
        std::string v;
        if (args.is("--quick")) {
            s.quick = true;
        } else if (args.is("--format")) {
            if (!args.choice(v, {"table", "csv"}))
                return false;
            s.csv = v == "csv";
        } else if (args.is("--dimension")) {
            if (!args.choice(v, {"2", "3"}))
                return false;
            s.dimension = v == "3" ? 3 : 2;
        } else if (args.is("--layout")) {
            if (!args.choice(v, {"spacing", "size"}))
                return false;
            s.layout = v == "spacing" ? Layout::Spacing : Layout::Size;
        } else if (args.is("--sides") || args.is("--dense-sides")) {
            if (!args.value(v))
                return false;
            const bool dense = args.is("--dense-sides");
            if (!parseSides(v, dense ? s.denseSides : s.sides) || (!dense && s.sides.empty()))
                return args.fail(args.option() + " takes sides between 3 and 512, comma-separated" +
                                 (dense ? ", or none" : ""));
            (dense ? denseGiven : sidesGiven) = true;
        } else if (args.is("--repeats") || args.is("--steps")) {
            if (!args.integer(args.is("--repeats") ? s.repeats : s.steps, 1, 1000))
                return false;
        } else if (args.isHelp()) {
            usage(std::cout);
            std::exit(0);
        } else {
            return args.unknown(usage);
        }
    }
    // In 3-D the dense path's full Newton (OneStageImplicit) does not converge on the flat sheet's
    // first step at h = 1/30 (measured at 16²: "step 1 failed"), where the reduced form re-assembles
    // and refactors; it is measured there only when asked for.
    if (s.dimension == 3 && !denseGiven)
        s.denseSides.clear();
    if (s.quick) {
        if (!sidesGiven)
            s.sides = {16, 32};
        if (!denseGiven && s.dimension == 2)
            s.denseSides = {16};
        s.phaseMs = 3;
        s.phaseBatches = 3;
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    Settings settings;
    if (!parseArgs(argc, argv, settings))
        return 2;

    const auto wallStart = Clock::now();
    const std::string galleryCheck = checkAgainstGallery();
    int failures = galleryCheck.rfind("MISMATCH", 0) == 0 ? 1 : 0;
    if (failures > 0)
        std::cerr << "fieldlab-bench-cloth: " << galleryCheck << '\n';
    const bool progress = !settings.csv && isatty(STDERR_FILENO) != 0;

    std::vector<ClothResult> results;
    for (int side : settings.sides) {
        if (progress)
            std::cerr << "\rmeasuring " << side << "² …" << std::flush;
        const bool dense = std::find(settings.denseSides.begin(), settings.denseSides.end(), side) != settings.denseSides.end();
        results.push_back(measureCloth(side, dense, settings, failures));
    }
    // Dense sides that are not among the reduced sides are measured too (with their reduced twin).
    for (int side : settings.denseSides)
        if (std::find(settings.sides.begin(), settings.sides.end(), side) == settings.sides.end()) {
            if (progress)
                std::cerr << "\rmeasuring " << side << "² …" << std::flush;
            results.push_back(measureCloth(side, true, settings, failures));
        }
    std::sort(results.begin(), results.end(), [](const ClothResult &a, const ClothResult &b) { return a.side < b.side; });
    if (progress)
        std::cerr << "\r" << std::string(30, ' ') << "\r";
    const double wallSeconds = secondsSince(wallStart);

    // Growth: log(time) against log(particles), over the sides measured.
    struct Growth {
        std::string quantity;
        std::vector<double> values, cpu; ///< wall; thread CPU time (none for nnz)
    };
    std::vector<double> sizes;
    std::vector<Growth> growth;
    for (const char *name : {"step, full Newton", "step, linearized", "forceJacobians (one call)",
                             "assembly of S (one)", "LDLᵀ factorisation (one)", "solve (one)", "f (one evaluation)",
                             "symbolic analysis (one)", "nnz(L)"})
        growth.push_back(Growth{name, {}, {}});
    for (const ClothResult &c : results) {
        if (!c.reduced[0].ok || !c.reduced[1].ok)
            continue;
        sizes.push_back(c.particles);
        const double v[] = {c.reduced[0].msPerStep,     c.reduced[1].msPerStep,  c.phases.forceJacobians.ms,
                            c.phases.assembly.ms,       c.phases.factorisation.ms, c.phases.solve.ms,
                            c.phases.f.ms,              c.phases.analysis.ms,    double(c.phases.nnzL)};
        const double cpu[] = {c.reduced[0].cpuMsPerStep,  c.reduced[1].cpuMsPerStep,  c.phases.forceJacobians.cpuMs,
                              c.phases.assembly.cpuMs,    c.phases.factorisation.cpuMs, c.phases.solve.cpuMs,
                              c.phases.f.cpuMs,           c.phases.analysis.cpuMs,     double(c.phases.nnzL)};
        for (std::size_t g = 0; g < growth.size(); ++g) {
            growth[g].values.push_back(v[g]);
            growth[g].cpu.push_back(cpu[g]);
        }
    }

    const char *modeNames[2] = {"full", "linearized"};
    if (settings.csv) {
        const CsvWriter csv;
        csv.header();
        for (const ClothResult &c : results) {
            for (int k = 0; k < 2; ++k)
                csvStep(csv, c, "reduced", modeNames[k], c.reduced[k]);
            const ReducedPhases &p = c.phases;
            const std::pair<const char *, const Phase *> phases[] = {
                {"f", &p.f}, {"force_jacobians", &p.forceJacobians}, {"assembly", &p.assembly},
                {"analysis", &p.analysis}, {"factorisation", &p.factorisation}, {"solve", &p.solve},
                {"cg_preconditioner", &p.preconditioner}, {"cg_full_newton_solves", &p.newtonSolves}};
            for (const auto &[name, phase] : phases) {
                csv.row("phase", "reduced", "", c.side, c.particles, std::string(name) + "_ms", phase->ms);
                csv.row("phase", "reduced", "", c.side, c.particles, std::string(name) + "_cpu_ms", phase->cpuMs);
                csv.row("phase", "reduced", "", c.side, c.particles, std::string(name) + "_allocs", phase->allocs);
            }
            csv.row("phase", "reduced", "", c.side, c.particles, "nnz_S", double(p.nnzS));
            csv.row("phase", "reduced", "", c.side, c.particles, "nnz_L", double(p.nnzL));
            csv.row("phase", "reduced", "", c.side, c.particles, "unknowns", double(c.unknowns));
            csv.row("phase", "reduced", "", c.side, c.particles, "springs", double(c.springs));
            for (int k = 0; k < 2; ++k)
                if (c.reduced[k].ok) {
                    const Split s = splitOf(p, c.reduced[k], kModes[k] == NewtonMode::Full);
                    const std::pair<const char *, double> parts[] = {
                        {"split_force_jacobians_ms", s.jac}, {"split_assembly_ms", s.assembly},
                        {"split_factorisation_ms", s.factor}, {"split_solves_ms", s.solve}, {"split_f_ms", s.f},
                        {"split_analysis_ms", s.analysis},    {"split_rest_ms", c.reduced[k].cpuMsPerStep - s.sum}};
                    for (const auto &[name, value] : parts)
                        csv.row("split", "reduced", modeNames[k], c.side, c.particles, name, value);
                }
            if (c.radau5.ok) {
                const Radau5Timing &r = c.radau5;
                const std::pair<const char *, double> values[] = {
                    {"accepted", double(r.stats.accepted)},      {"rejected", double(r.stats.rejected)},
                    {"lu_decompositions", double(r.stats.luDecompositions)}, {"f_evals", double(r.stats.fEvals)},
                    {"wall_seconds", r.wallSeconds},             {"cpu_seconds", r.cpuSeconds},
                    {"gap_to_implicit_euler", r.gap}};
                for (const auto &[name, value] : values)
                    csv.row("radau5", "sparse", "", c.side, c.particles, name, value);
            } else {
                csv.row("radau5", "sparse", "", c.side, c.particles, "failed", 1);
            }
            if (c.dense) {
                for (int k = 0; k < 2; ++k) {
                    csvStep(csv, c, "dense", modeNames[k], c.denseTiming[k]);
                    if (c.denseTiming[k].ok && c.reduced[k].ok) {
                        csv.row("dense", "reduced", modeNames[k], c.side, c.particles, "ms_per_step",
                                c.reduced[k].msPerStep);
                        csv.row("dense", "dense", modeNames[k], c.side, c.particles, "ratio_dense_over_reduced",
                                c.denseTiming[k].msPerStep / c.reduced[k].msPerStep);
                        csv.row("dense", "dense", modeNames[k], c.side, c.particles, "end_state_gap", c.gap[k]);
                    }
                }
                const DensePhases &d = c.densePhases;
                const std::pair<const char *, const Phase *> dense[] = {
                    {"f", &d.f}, {"jacobian", &d.jacobian}, {"factorisation", &d.factorisation}, {"solve", &d.solve}};
                if (d.measured)
                    for (const auto &[name, phase] : dense)
                        csv.row("phase", "dense", "", c.side, c.particles, std::string(name) + "_ms", phase->ms);
            }
        }
        for (const Growth &g : growth) {
            std::string name; // "step, full Newton" → "step_full_Newton"
            for (char ch : g.quantity) {
                const bool word = std::isalnum(static_cast<unsigned char>(ch)) != 0;
                if (word)
                    name += ch;
                else if (!name.empty() && name.back() != '_')
                    name += '_';
            }
            while (!name.empty() && name.back() == '_')
                name.pop_back();
            csv.row("growth", "reduced", "", 0, 0, "exponent:" + name, logSlope(sizes, g.values));
            if (g.quantity != "nnz(L)")
                csv.row("growth", "reduced", "", 0, 0, "exponent_cpu:" + name, logSlope(sizes, g.cpu));
        }
        return failures > 0 ? 1 : 0;
    }

    // ---- Markdown ----
    std::string load = "unknown";
    {
        std::ifstream in("/proc/loadavg");
        double one = 0;
        if (in >> one)
            load = fmt("%.1f", one);
    }
    std::cout << "# fieldlab-bench-cloth\n\n";
    std::cout << "- machine: " << cpuName() << ", " << sysconf(_SC_NPROCESSORS_ONLN)
              << " cores (the benchmark uses one), load average " << load << " at the end; build "
              << FIELDLAB_BENCH_BUILD_TYPE << ", "
#ifdef __clang__
              << "clang "
#else
              << "g++ "
#endif
              << __VERSION__ << ", Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.'
              << EIGEN_MINOR_VERSION << "\n";
    std::cout << "- cloth: the gallery's construction (" << galleryCheck << "); "
              << (settings.layout == Layout::Spacing
                      ? "layout `spacing`: neighbours 0.2 m apart at every size, so the cloth grows with its side"
                      : "layout `size`: the cloth stays 3.8 m wide, the spacing is 3.8/(side − 1)")
              << "; pinned at the top corners and the top middle; 0.01 kg per particle; dimension "
              << settings.dimension
              << (settings.dimension == 3 ? " (flat in the x–z plane at y = 2, falling in −y; m = 3N)" : " (m = 2N)")
              << "\n";
    std::cout << "- a step: implicit-euler, h = 1/30 s, from the state after " << settings.fallSteps
              << " steps of falling (t = " << fmt("%.3f", settings.fallSteps * kH) << " s); a run = reset() + "
              << settings.steps << " steps; ms/step = median over the timed runs of run time ÷ " << settings.steps
              << ", after a warm-up run through integrate()" << (settings.quick ? " (--quick: rough figures)" : "")
              << "; total " << fmt("%.1f", wallSeconds) << " s\n";
    std::cout << "- full = Newton to 1e-12 (the reduced form linearises at X0 and re-assembles and refactors "
                 "when an iteration contracts by less than 10×; from m = "
              << ReducedImplicit::kIterativeCoordinates
              << " unknowns inexact Newton, each correction by CG to the Eisenstat–Walker forcing term); "
                 "linearized = one solve with J(X0), the course's formula (by CG from the same size)\n\n";

    std::cout << "## Reduced form (ReducedImplicit: m × m sparse LDLᵀ or CG, m = " << settings.dimension << "N)\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const ClothResult &c : results)
            for (int k = 0; k < 2; ++k) {
                const StepTiming &t = c.reduced[k];
                if (!t.ok) {
                    rows.push_back({sideName(c.side), std::to_string(c.particles), modeNames[k], "FAILED", "-", "-",
                                    "-", "-", "-", "-", "-", "-", "-", "-"});
                    continue;
                }
                rows.push_back({sideName(c.side), std::to_string(c.particles), modeNames[k], fmtMs(t.msPerStep),
                                fmtMs(t.msMin) + "–" + fmtMs(t.msMax), fmtMs(t.cpuMsPerStep),
                                std::to_string(t.repeats), fmt("%.2f", t.newton), fmt("%.2f", t.factorisations),
                                fmt("%.2f", t.fEvals), fmtCount(t.allocs), fmtMs(t.integrateMsPerStep),
                                fmt("%.1f", t.msPerStep * 1e3 / c.particles),
                                k == 0 ? std::to_string(c.phases.nnzS) + " / " + std::to_string(c.phases.nnzL) : ""});
            }
        printTable({"cloth", "particles", "Newton", "ms/step", "min–max", "CPU ms/step", "runs", "Newton it/step",
                    "factorisations/step", "f evals/step", "allocs/step", "integrate() ms/step", "µs/step/particle",
                    "nnz S / L"},
                   rows, 3);
    }
    std::cout << "CPU ms/step: the thread's CPU time (what other processes on the machine do not inflate). "
                 "integrate() ms/step: the warm-up run, one integrate() over the same steps, which must give the "
                 "stepper loop's counts and end state. nnz: S as stored (both triangles), L strictly lower "
                 "(AMD ordering, Eigen's default).\n\n";

    std::cout << "## Where a reduced step's time goes (CPU ms per step)\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const ClothResult &c : results)
            for (int k = 0; k < 2; ++k) {
                const StepTiming &t = c.reduced[k];
                if (!t.ok)
                    continue;
                const Split s = splitOf(c.phases, t, kModes[k] == NewtonMode::Full);
                const double total = t.cpuMsPerStep;
                auto part = [&](double v) { return fmtMs(v) + " (" + fmt("%.0f", 100 * v / total) + " %)"; };
                rows.push_back({sideName(c.side), modeNames[k], part(s.jac), part(s.assembly), part(s.factor),
                                part(s.solve), part(s.f), part(s.analysis), part(total - s.sum), fmtMs(total)});
            }
        printTable({"cloth", "Newton", "forceJacobians", "assembly", "factorisation", "solves", "f", "analysis",
                    "rest", "measured"},
                   rows, 2);
    }
    std::cout << "Measured from outside: each phase is timed alone at the fallen state (median of batches) and "
                 "multiplied by its count per step — forceJacobians and the assembly of S by the force-Jacobian "
                 "evaluations, the LDLᵀ factorisation by the factorisations, a solve by the Newton iterations, f by "
                 "the f evaluations, the symbolic analysis (AMD ordering and elimination tree, once per reset()) by "
                 "1/K. Above " << ReducedImplicit::kIterativeCoordinates
              << " unknowns (conjugate gradients) the factorisation is the Jacobi preconditioner, made at each "
                 "assembly (LDLᵀ and its analysis only where a solve does not converge), and full Newton's solves "
                 "are its inexact ones (each to its forcing term, one step's iteration replayed at the fallen "
                 "state). Rest = measured − their sum: the "
                 "step's vector work, and the caches the phases lose to each other when they run in sequence.\n\n";

    std::cout << "### One call of each phase (wall ms, heap allocations)\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const ClothResult &c : results) {
            const ReducedPhases &p = c.phases;
            auto cell = [](const Phase &ph) { return fmtMs(ph.ms) + " ms, " + fmtCount(ph.allocs); };
            rows.push_back({sideName(c.side), std::to_string(p.m), std::to_string(c.springs), cell(p.f),
                            cell(p.forceJacobians), fmt("%.0f", p.forceJacobians.ms / p.f.ms) + "×", cell(p.assembly),
                            cell(p.analysis), cell(p.factorisation), cell(p.solve),
                            fmt("%.2f", double(p.nnzL) / double((p.nnzS - p.m) / 2))});
        }
        printTable({"cloth", "m", "springs", "f", "forceJacobians", "forceJacobians ÷ f", "assembly", "analysis",
                    "factorisation", "solve", "fill nnz(L) ÷ nnz(strict tril S)"},
                   rows, 1);
    }

    std::cout << "## Growth with the number of particles N\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const Growth &g : growth) {
            std::string local;
            for (std::size_t i = 1; i < sizes.size(); ++i) {
                if (!local.empty())
                    local += ", ";
                local += fmt("%.2f", std::log(g.values[i] / g.values[i - 1]) / std::log(sizes[i] / sizes[i - 1]));
            }
            rows.push_back({g.quantity, fmt("%.2f", logSlope(sizes, g.values)),
                            g.quantity == "nnz(L)" ? "" : fmt("%.2f", logSlope(sizes, g.cpu)), local});
        }
        const std::string span = sizes.empty() ? "" : fmt("%.0f", sizes.front()) + " … " + fmt("%.0f", sizes.back());
        printTable({"quantity", "p (wall time), fit over N = " + span, "p (CPU time)", "wall p between consecutive sizes"},
                   rows, 1);
    }
    std::cout << "p: least-squares slope of log(time) against log(N), time ∝ N^p. Linear in the cloth's size is p = 1; a sparse "
                 "Cholesky of a 2-D grid costs O(N^1.5) flops even with the best (nested-dissection) ordering, and "
                 "its fill is O(N log N).\n\n";

    std::cout << "## radau5 (sparse LU of the m × m Schur complements) over one implicit-euler step, 1/30 s\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        for (const ClothResult &c : results) {
            const Radau5Timing &r = c.radau5;
            if (!r.ok) {
                rows.push_back({sideName(c.side), std::to_string(c.particles), "FAILED", "-", "-", "-", "-", "-", "-",
                                "-", "-", "-"});
                continue;
            }
            const double steps = double(std::max<std::int64_t>(1, r.stats.accepted));
            const double lus = double(std::max<std::int64_t>(1, r.stats.luDecompositions));
            rows.push_back({sideName(c.side), std::to_string(c.particles), std::to_string(c.n),
                            std::to_string(r.stats.accepted) + " / " + std::to_string(r.stats.rejected),
                            std::to_string(r.stats.luDecompositions), std::to_string(r.stats.fEvals),
                            fmt("%.3f", r.wallSeconds), fmt("%.3f", r.cpuSeconds), fmtMs(r.wallSeconds * 1e3 / steps),
                            fmtMs(r.cpuSeconds * 1e3 / lus),
                            c.reduced[0].ok ? fmtMs(c.reduced[0].msPerStep) : "-", fmt("%.1e", r.gap)});
        }
        printTable({"cloth", "particles", "n = " + std::to_string(2 * settings.dimension) + "N", "accepted / rejected", "LU pairs", "f evals", "wall s", "CPU s",
                    "ms/step", "CPU ms per LU pair (all included)", "implicit-euler ms/step (reduced, full)",
                    "gap to implicit Euler"},
                   rows, 2);
    }
    std::cout << "One integrate() run of radau5 at atol = rtol = 1e-3 from the fallen state to t0 + 1/30 s, timed "
                 "once (automatic first step). Its real system γ/h − J and complex system (α + iβ)/h − J are solved "
                 "through their m × m Schur complements c² − c M⁻¹∂F/∂v − M⁻¹∂F/∂x by Eigen's SparseLU (COLAMD), "
                 "never an n × n matrix. CPU ms per LU pair: the run's CPU time ÷ its factorisations (f, Jacobians "
                 "and solves included). Gap: max |X_radau5 − X_implicit-euler| ÷ max |X| after 1/30 s, mostly "
                 "implicit Euler's own O(h²) error.\n\n";

    std::cout << "## Dense path (OneStageImplicit, n × n LU) against the reduced form\n\n";
    {
        std::vector<std::vector<std::string>> rows;
        bool single = false;
        for (const ClothResult &c : results) {
            if (!c.dense)
                continue;
            for (int k = 0; k < 2; ++k) {
                const StepTiming &d = c.denseTiming[k], &r = c.reduced[k];
                if (!d.ok || !r.ok) {
                    rows.push_back({sideName(c.side), modeNames[k], "FAILED", "-", "-", "-", "-", "-", "-", "-", "-"});
                    continue;
                }
                single = single || d.warmupIsSample;
                rows.push_back({sideName(c.side), modeNames[k], fmtMs(d.msPerStep), fmtMs(r.msPerStep),
                                fmt("%.0f", d.msPerStep / r.msPerStep) + "×", std::to_string(d.steps),
                                std::to_string(d.repeats) + (d.warmupIsSample ? "*" : ""), fmt("%.2f", d.newton),
                                fmt("%.2f", d.factorisations), fmt("%.2f", d.fEvals), fmt("%.1e", c.gap[k])});
            }
        }
        if (rows.empty()) {
            std::cout << "(no dense side measured)\n\n";
        } else {
            printTable({"cloth", "Newton", "dense ms/step", "reduced ms/step", "dense ÷ reduced", "steps/run", "runs",
                        "dense Newton it/step", "dense LU/step", "dense f evals/step", "end-state gap"},
                       rows, 2);
            if (single)
                std::cout << "\\* one run only: it took over " << fmt("%g", denseSlowSeconds(settings))
                          << " s, so it is its own warm-up and only sample.\n\n";
        }
        std::vector<std::vector<std::string>> phaseRows;
        for (const ClothResult &c : results)
            if (c.dense && c.densePhases.measured) {
                const DensePhases &d = c.densePhases;
                phaseRows.push_back({sideName(c.side), std::to_string(c.n), fmtMs(d.f.ms),
                                     fmtMs(d.jacobian.ms), fmtMs(d.factorisation.ms), fmtMs(d.solve.ms)});
            }
        if (!phaseRows.empty())
            printTable({"cloth", "n = 4N", "f ms", "jacobian (dense n × n) ms", "LU of I − hJ ms", "solve ms"},
                       phaseRows, 1);
    }
    std::cout << "The dense path: the same particles behind a plain System (not a SecondOrderSystem), so integrate() "
                 "gives them OneStageImplicit. Its full Newton keeps J and the LU from step to step while it "
                 "converges (so it makes more, cheaper iterations), the reduced form assembles and factors at every "
                 "step. End-state gap: max |X_dense − X_reduced| ÷ max |X| after the same steps.\n";
    if (failures > 0)
        std::cout << "\n**" << failures << " failure(s), see stderr.**\n";
    return failures > 0 ? 1 : 0;
}
