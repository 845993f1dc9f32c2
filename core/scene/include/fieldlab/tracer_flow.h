#pragma once
// Flow mode (issue 21, part 2): thousands of tracer particles seeded uniformly over the view,
// advected by a plane field with a fixed-step method, respawned when they leave the view, become
// non-finite or grow old, each with a short trail. Every tracer is independent of the others, so
// a batch step splits them into contiguous chunks, one per thread, and the result does not depend
// on the number of threads; the seeding is a counter-based hash of (seed, tracer, generation), so
// the same seed gives the same picture in the window, the tests and the exports.

#include "fieldlab/method_info.h"
#include "fieldlab/scene.h"
#include "fieldlab/system.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fieldlab {

/// The most tracers of one flow: 100,000 are advected and drawn in about 100 ms a frame.
constexpr int kMaxFlowTracers = 100000;
/// The most methods overlaid in one flow.
constexpr std::size_t kMaxFlowMethods = 4;
/// The step of a flow whose method no integrator of the scene gives one.
constexpr double kDefaultFlowStep = 0.05;
/// Positions kept per tracer for its trail (the current one included).
constexpr int kFlowTrail = 16;
/// The most steps one advance makes per tracer (a window that fell far behind restarts instead).
constexpr std::int64_t kMaxFlowSteps = 1000000;
/// The most tracer steps (tracers × methods × steps) a scene's flow may take over its span or a
/// lifetime: about 10 s of RK4 on this 2-core machine (≈ 5 ns a tracer step).
constexpr double kMaxFlowWork = 2e9;
/// The most tracer steps one animation frame may take: about a quarter of a second.
constexpr double kMaxFlowFrameWork = 5e7;

/// Why flow mode cannot step with method, or nothing: it takes the explicit one-step methods with a
/// fixed-step mode (euler, midpoint, trapezoid, rk3, rk4, the embedded pairs' higher weights);
/// implicit, adaptive-only, multistep (their history is one tracer's, not the batch's) and
/// second-order methods are refused, naming the ones it takes.
std::optional<std::string> flowMethodProblem(const std::string &method);

/// Why def cannot be a flow, or nothing; the message starts with the key it is about ("tracers: …").
std::optional<std::string> flowProblem(const FlowDef &def);
/// Why the scene's flow would take too long to draw, or nothing: tracers × methods × steps of h
/// (sceneFlowStep) over the span t0…t1 or over a lifetime beyond kMaxFlowWork, or over one frame
/// beyond kMaxFlowFrameWork (an export, an animation and the window would stop answering).
std::optional<std::string> flowWorkProblem(const Scene &scene);

/// The rectangle tracers live in, in the drawn axes: [x0, x1] × [y0, y1].
struct FlowRect {
    double x0 = -2, x1 = 2, y0 = -2, y1 = 2;
};

/// Everything one flow of one method needs.
struct FlowSetup {
    int tracers = 5000;
    std::string method = "rk4";
    double h = kDefaultFlowStep;
    double lifetime = 5;
    std::uint64_t seed = 1;
    double t0 = 0;                  ///< the time of step 0
    FlowRect rect;                  ///< seeding and respawn region
    std::array<int, 2> axes{0, 1};  ///< the state components drawn across and up
};

/// N tracers of one method on a plane field.
class TracerFlow {
public:
    /// Seeds setup.tracers tracers over setup.rect at t0, with ages spread over the lifetime (so
    /// that they do not all respawn at once). Throws std::invalid_argument naming what is wrong: a
    /// field not of 2 components, a refused method (flowMethodProblem), N outside 1 … 100,000,
    /// h or the lifetime not positive and finite, an empty rectangle, axes not (0, 1) or (1, 0).
    TracerFlow(const System &field, const FlowSetup &setup);
    ~TracerFlow();
    TracerFlow(TracerFlow &&) noexcept;
    TracerFlow &operator=(TracerFlow &&) noexcept;

    const FlowSetup &setup() const { return m_setup; }
    const MethodInfo &method() const;
    int count() const { return m_setup.tracers; }
    /// The flow's time: origin + steps·h on its grid (origin t0 until setStep moves it).
    double time() const { return m_origin + double(m_steps) * m_setup.h; }
    /// Steps made on the current grid.
    std::int64_t steps() const { return m_steps; }
    /// Steps a tracer lives: ceil(lifetime / h), at least 1.
    std::int64_t lifetimeSteps() const { return m_lifetimeSteps; }
    /// Respawns since the start, all causes together.
    std::int64_t respawns() const { return m_respawns; }

    /// Steps every tracer `steps` times (0 ≤ steps ≤ kMaxFlowSteps), on `threads` threads (0: as
    /// many as the machine has cores). The tracers are split into contiguous chunks (16 a thread)
    /// that the calling thread and the flow's own helper threads take in turn: the caller never
    /// waits for a helper the system has not scheduled yet (on a loaded machine it may do every
    /// chunk itself), and as each tracer's path is its own, the positions are bit for bit the same
    /// for any thread count. Throws std::invalid_argument on a negative or too large count.
    void advance(std::int64_t steps, int threads = 0);
    /// The steps that bring the flow to step floor((t − origin) / h) of its grid (origin: t0, or
    /// where setStep began the grid), none when t is behind: returns how many it made (capped at
    /// kMaxFlowSteps). Stepping to t₁ then t₂ gives the positions stepping to t₂ at once gives.
    std::int64_t advanceTo(double t, int threads = 0);
    /// Goes on from the current positions with step h (the step slider): a new grid from time().
    void setStep(double h);
    /// Back to the seeding at t0 with the setup's step.
    void restart();
    /// The seeding at t0 instead of the setup's (a window that jumped far ahead seeds a lifetime
    /// before the time it shows rather than stepping there from the start).
    void restartAt(double t0);

    /// Tracer i's position in the drawn axes.
    double x(int i) const { return m_pos[std::size_t(2 * i)]; }
    double y(int i) const { return m_pos[std::size_t(2 * i + 1)]; }
    /// Where tracer i was last (re)seeded, in the drawn axes.
    std::array<double, 2> origin(int i) const
    {
        return {m_origin2[std::size_t(2 * i)], m_origin2[std::size_t(2 * i + 1)]};
    }
    /// Steps since tracer i was (re)seeded (its age is age(i)·h).
    std::int64_t age(int i) const { return m_age[std::size_t(i)]; }
    /// How many times tracer i was seeded again.
    std::uint32_t generation(int i) const { return m_generation[std::size_t(i)]; }
    /// Points of tracer i's trail, 1 … kFlowTrail (the current position included).
    int trailLength(int i) const { return m_trailLength[std::size_t(i)]; }
    /// The trail's point j steps ago (j < trailLength(i); 0: the current position), drawn axes.
    std::array<float, 2> trailPoint(int i, int j) const
    {
        const std::size_t slot = std::size_t((m_trailHead[std::size_t(i)] + kFlowTrail - j) % kFlowTrail);
        const std::size_t at = (std::size_t(i) * kFlowTrail + slot) * 2;
        return {m_trail[at], m_trail[at + 1]};
    }

private:
    struct Worker;
    struct Pool;
    void spawn(int i, bool first);
    /// Takes chunks of the pool's current batch (seen) and steps them with worker k until none is left.
    void takeChunks(Pool &pool, std::uint64_t seen, int k);
    /// A helper thread's life: each batch's chunks, with worker k of the batch's flow.
    static void helperLoop(Pool &pool, int k);
    void stepChunk(Worker &worker, int begin, int end, std::int64_t steps);
    Worker &worker(int k);

    FlowSetup m_setup;
    std::unique_ptr<System> m_field;
    const void *m_entry = nullptr; // the method's registry entry
    std::vector<std::unique_ptr<Worker>> m_workers;
    std::unique_ptr<Pool> m_pool; // the helper threads, made by the first advance on several threads
    double m_origin = 0;
    std::int64_t m_steps = 0;
    std::int64_t m_lifetimeSteps = 1;
    std::int64_t m_respawns = 0;
    std::vector<double> m_pos, m_origin2;
    std::vector<std::int64_t> m_age;
    std::vector<std::uint32_t> m_generation;
    std::vector<float> m_trail;            // tracer-major ring buffers of kFlowTrail (x, y) pairs
    std::vector<std::uint8_t> m_trailHead; // the slot of the current position
    std::vector<std::uint8_t> m_trailLength;
};

/// The flows a scene shows: one per method of scene.show.flow, seeded over rect (the scene's view
/// when null), each method's h as FlowDef::h says. Empty without show.flow. Throws
/// std::invalid_argument (as TracerFlow) or what buildSystem throws.
std::vector<TracerFlow> sceneFlows(const Scene &scene, const FlowRect *rect = nullptr);

/// The step of method in scene's flow: show.flow.h when set, else the h of the scene's first
/// enabled fixed-step integrator of that method, else kDefaultFlowStep.
double sceneFlowStep(const Scene &scene, const std::string &method);

/// The time a picture without an animation time shows the flow at: t0 + one lifetime (the trails
/// and ages developed), within the scene's span.
double flowStillTime(const Scene &scene);

} // namespace fieldlab
