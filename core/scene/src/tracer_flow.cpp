#include "fieldlab/tracer_flow.h"

#include "fieldlab/evaluator.h"
#include "fieldlab/method_registry.h"
#include "fieldlab/step_kernel.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace fieldlab {

namespace {

/// SplitMix64's finaliser (Steele, Lea & Flood 2014): a counter-based generator, so that tracer
/// i's g-th seeding is a function of (seed, i, g) alone, whatever thread or order makes it.
std::uint64_t mix(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// A uniform double in [0, 1) from the top 53 bits.
double unit(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

bool flowMethodAccepted(const MethodEntry &e)
{
    const MethodInfo &m = e.info;
    return e.fixed != nullptr && !m.implicit && !m.linearlyImplicit && !m.adaptiveOnly && m.multistepSteps == 0 &&
           !m.secondOrder && m.minOrder == 0;
}

std::string acceptedMethods()
{
    std::string list;
    for (const MethodEntry &e : methodRegistry())
        if (flowMethodAccepted(e))
            list += (list.empty() ? "" : ", ") + e.info.name;
    return list;
}

bool positiveFinite(double v) { return v > 0 && std::isfinite(v); }

} // namespace

std::optional<std::string> flowMethodProblem(const std::string &method)
{
    const MethodEntry *e = findMethodEntry(method);
    if (e == nullptr)
        return "unknown method \"" + method + "\" (flow mode takes " + acceptedMethods() + ")";
    if (flowMethodAccepted(*e))
        return std::nullopt;
    const MethodInfo &m = e->info;
    const char *why = m.implicit || m.linearlyImplicit ? "is implicit"
                      : m.secondOrder                         ? "steps second-order systems only"
                      : m.adaptiveOnly || e->fixed == nullptr ? "has no fixed-step mode"
                                                              : "is a multistep method (its history is one trajectory's)";
    return "\"" + method + "\" " + why + ": flow mode steps tracers with explicit one-step methods at a fixed step (" +
           acceptedMethods() + ")";
}

std::optional<std::string> flowProblem(const FlowDef &def)
{
    if (def.tracers < 1 || def.tracers > kMaxFlowTracers)
        return "tracers: " + std::to_string(def.tracers) + " is not from 1 to " + std::to_string(kMaxFlowTracers) +
               " (more than flow mode advects and draws in 100 ms a frame)";
    if (def.methods.empty())
        return std::string("method: names no method");
    if (def.methods.size() > kMaxFlowMethods)
        return "method: " + std::to_string(def.methods.size()) + " methods (at most " + std::to_string(kMaxFlowMethods) +
               " overlaid)";
    for (std::size_t i = 0; i < def.methods.size(); ++i) {
        if (auto problem = flowMethodProblem(def.methods[i]))
            return "method: " + *problem;
        for (std::size_t j = 0; j < i; ++j)
            if (def.methods[j] == def.methods[i])
                return "method: \"" + def.methods[i] + "\" is named twice";
    }
    if (def.h != 0 && !positiveFinite(def.h))
        return std::string("h: must be a positive number");
    if (!positiveFinite(def.lifetime))
        return std::string("lifetime: must be a positive number");
    return std::nullopt;
}

/// What one thread steps with: its own copy of the field and its own stepper (a stepper keeps
/// scratch vectors, and System asks for a clone per thread).
struct TracerFlow::Worker {
    std::unique_ptr<System> field;
    RunStats stats;
    std::unique_ptr<Evaluator> evaluator;
    std::unique_ptr<Stepper> stepper;
    const StepKernel *kernel = nullptr; // RK4's compiled step on a preset
    bool resetEachStep = false;         // FSAL: its cached stage is the previous tracer's
    Vector x = Vector::Zero(2), x1 = Vector::Zero(2);
};

/// The helper threads of a flow and its current batch: `chunks` contiguous ranges of tracers, each
/// stepped `steps` times, taken one at a time under the mutex (a few dozen a batch).
struct TracerFlow::Pool {
    std::mutex mutex;
    std::condition_variable wake, finished;
    std::vector<std::thread> threads;
    bool stop = false;
    std::uint64_t batch = 0; // bumped for each advance: a late helper cannot take the next one's chunks
    TracerFlow *owner = nullptr; // set for each batch: the flow may have moved since the last
    std::int64_t steps = 0;
    int chunks = 0, next = 0, done = 0;

    ~Pool()
    {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            stop = true;
        }
        wake.notify_all();
        for (std::thread &t : threads)
            t.join();
    }
};

void TracerFlow::takeChunks(Pool &pool, std::uint64_t seen, int k)
{
    for (;;) {
        int c = 0;
        std::int64_t steps = 0;
        {
            const std::lock_guard<std::mutex> lock(pool.mutex);
            if (pool.batch != seen || pool.next >= pool.chunks)
                return;
            c = pool.next++;
            steps = pool.steps;
        }
        const auto bound = [&](int j) { return int(std::int64_t(m_setup.tracers) * j / pool.chunks); };
        stepChunk(*m_workers[std::size_t(k)], bound(c), bound(c + 1), steps);
        bool last = false;
        {
            const std::lock_guard<std::mutex> lock(pool.mutex);
            last = ++pool.done == pool.chunks;
        }
        if (last)
            pool.finished.notify_all();
    }
}

void TracerFlow::helperLoop(Pool &pool, int k)
{
    std::uint64_t seen = 0;
    for (;;) {
        TracerFlow *owner = nullptr;
        {
            std::unique_lock<std::mutex> lock(pool.mutex);
            pool.wake.wait(lock, [&] { return pool.stop || pool.batch != seen; });
            if (pool.stop)
                return;
            seen = pool.batch;
            owner = pool.owner;
        }
        owner->takeChunks(pool, seen, k);
    }
}

TracerFlow::TracerFlow(const System &field, const FlowSetup &setup) : m_setup(setup)
{
    if (field.dimension() != 2)
        throw std::invalid_argument("flow mode needs a plane field of 2 components, this one has " +
                                    std::to_string(field.dimension()));
    if (auto problem = flowMethodProblem(setup.method))
        throw std::invalid_argument(*problem);
    if (setup.tracers < 1 || setup.tracers > kMaxFlowTracers)
        throw std::invalid_argument("tracers: " + std::to_string(setup.tracers) + " is not from 1 to " +
                                    std::to_string(kMaxFlowTracers));
    if (!positiveFinite(setup.h))
        throw std::invalid_argument("h: must be a positive number");
    if (!positiveFinite(setup.lifetime))
        throw std::invalid_argument("lifetime: must be a positive number");
    const FlowRect &r = setup.rect;
    if (!(r.x0 < r.x1) || !(r.y0 < r.y1) || !std::isfinite(r.x1 - r.x0) || !std::isfinite(r.y1 - r.y0))
        throw std::invalid_argument("the flow's rectangle is empty or not finite");
    if (!((setup.axes[0] == 0 && setup.axes[1] == 1) || (setup.axes[0] == 1 && setup.axes[1] == 0)))
        throw std::invalid_argument("flow mode draws the field's two components against each other");
    if (!std::isfinite(setup.t0))
        throw std::invalid_argument("t0: must be a finite number");
    m_field = field.clone();
    m_entry = findMethodEntry(setup.method);
    const std::size_t n = std::size_t(setup.tracers);
    m_pos.resize(2 * n);
    m_origin2.resize(2 * n);
    m_age.resize(n);
    m_generation.resize(n);
    m_trail.resize(2 * n * kFlowTrail);
    m_trailHead.resize(n);
    m_trailLength.resize(n);
    restart();
}

TracerFlow::~TracerFlow() = default;
TracerFlow::TracerFlow(TracerFlow &&) noexcept = default;
TracerFlow &TracerFlow::operator=(TracerFlow &&) noexcept = default;

const MethodInfo &TracerFlow::method() const { return static_cast<const MethodEntry *>(m_entry)->info; }

void TracerFlow::restart()
{
    m_origin = m_setup.t0;
    m_steps = 0;
    m_respawns = 0;
    m_lifetimeSteps = std::max<std::int64_t>(1, std::int64_t(std::ceil(m_setup.lifetime / m_setup.h - 1e-9)));
    for (int i = 0; i < m_setup.tracers; ++i) {
        m_generation[std::size_t(i)] = 0;
        spawn(i, true);
    }
}

void TracerFlow::restartAt(double t0)
{
    if (!std::isfinite(t0))
        throw std::invalid_argument("t0: must be a finite number");
    m_setup.t0 = t0;
    restart();
}

void TracerFlow::setStep(double h)
{
    if (!positiveFinite(h))
        throw std::invalid_argument("h: must be a positive number");
    m_origin = time();
    m_steps = 0;
    m_setup.h = h;
    m_lifetimeSteps = std::max<std::int64_t>(1, std::int64_t(std::ceil(m_setup.lifetime / h - 1e-9)));
    for (std::int64_t &a : m_age)
        a = std::min(a, m_lifetimeSteps - 1);
}

void TracerFlow::spawn(int i, bool first)
{
    const std::size_t k = std::size_t(i);
    const std::uint64_t base =
        mix(mix(m_setup.seed) ^ ((std::uint64_t(std::uint32_t(i)) << 32) | m_generation[k]));
    const FlowRect &r = m_setup.rect;
    const double x = r.x0 + (r.x1 - r.x0) * unit(mix(base));
    const double y = r.y0 + (r.y1 - r.y0) * unit(mix(base + 1));
    m_pos[2 * k] = m_origin2[2 * k] = x;
    m_pos[2 * k + 1] = m_origin2[2 * k + 1] = y;
    // The first tracers start at ages spread over the lifetime, so that the respawns are spread too.
    m_age[k] = first ? std::min(m_lifetimeSteps - 1, std::int64_t(unit(mix(base + 2)) * double(m_lifetimeSteps))) : 0;
    m_trailHead[k] = 0;
    m_trailLength[k] = 1;
    m_trail[k * kFlowTrail * 2] = float(x);
    m_trail[k * kFlowTrail * 2 + 1] = float(y);
}

TracerFlow::Worker &TracerFlow::worker(int k)
{
    while (int(m_workers.size()) <= k) {
        auto w = std::make_unique<Worker>();
        w->field = m_field->clone();
        w->evaluator = std::make_unique<Evaluator>(*w->field, w->stats);
        const auto *entry = static_cast<const MethodEntry *>(m_entry);
        w->stepper = entry->fixed(*entry, NewtonDef{});
        w->stepper->reset(2);
        w->resetEachStep = entry->info.fsal;
        if (entry->info.name == "rk4")
            w->kernel = w->field->stepKernel();
        m_workers.push_back(std::move(w));
    }
    return *m_workers[std::size_t(k)];
}

void TracerFlow::stepChunk(Worker &w, int begin, int end, std::int64_t steps)
{
    const FlowRect &r = m_setup.rect;
    const double h = m_setup.h;
    // The state in the field's order: (x, y) drawn as axes (0, 1) or swapped.
    const int ax = m_setup.axes[0], ay = m_setup.axes[1];
    for (std::int64_t s = 0; s < steps; ++s) {
        const double t = m_origin + double(m_steps + s) * h;
        for (int i = begin; i < end; ++i) {
            const std::size_t k = std::size_t(i);
            double in[2], out[2];
            in[ax] = m_pos[2 * k];
            in[ay] = m_pos[2 * k + 1];
            bool finite = true;
            if (w.kernel != nullptr) {
                w.kernel->rk4Step(t, in, h, out);
            } else {
                if (w.resetEachStep)
                    w.stepper->reset(2);
                w.x[0] = in[0];
                w.x[1] = in[1];
                finite = w.stepper->step(*w.evaluator, t, w.x, h, w.x1, nullptr) == StepCode::Ok;
                out[0] = w.x1[0];
                out[1] = w.x1[1];
            }
            const double x = out[ax], y = out[ay];
            finite = finite && std::isfinite(x) && std::isfinite(y);
            const bool inside = finite && x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1;
            if (!inside || ++m_age[k] >= m_lifetimeSteps) {
                ++m_generation[k];
                spawn(i, false);
                continue;
            }
            m_pos[2 * k] = x;
            m_pos[2 * k + 1] = y;
            const int head = (m_trailHead[k] + 1) % kFlowTrail;
            m_trailHead[k] = std::uint8_t(head);
            m_trailLength[k] = std::uint8_t(std::min(kFlowTrail, m_trailLength[k] + 1));
            m_trail[(k * kFlowTrail + std::size_t(head)) * 2] = float(x);
            m_trail[(k * kFlowTrail + std::size_t(head)) * 2 + 1] = float(y);
        }
    }
}

void TracerFlow::advance(std::int64_t steps, int threads)
{
    if (steps < 0 || steps > kMaxFlowSteps)
        throw std::invalid_argument("flow: " + std::to_string(steps) + " steps is not from 0 to " +
                                    std::to_string(kMaxFlowSteps));
    if (steps == 0)
        return;
    if (threads <= 0)
        threads = int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, m_setup.tracers);
    for (int c = 0; c < threads; ++c)
        worker(c); // made here, on one thread: the registry and clone() are not asked concurrently
    if (threads == 1) {
        stepChunk(*m_workers[0], 0, m_setup.tracers, steps);
    } else {
        if (m_pool == nullptr || int(m_pool->threads.size()) != threads - 1) {
            m_pool.reset();
            m_pool = std::make_unique<Pool>();
            for (int k = 1; k < threads; ++k)
                m_pool->threads.emplace_back([pool = m_pool.get(), k] { helperLoop(*pool, k); });
        }
        Pool &pool = *m_pool;
        std::uint64_t seen = 0;
        {
            const std::lock_guard<std::mutex> lock(pool.mutex);
            pool.owner = this;
            pool.steps = steps;
            pool.chunks = std::min(m_setup.tracers, 16 * threads);
            pool.next = pool.done = 0;
            seen = ++pool.batch;
        }
        pool.wake.notify_all();
        takeChunks(pool, seen, 0);
        // Only the chunks a helper is stepping now are waited for.
        std::unique_lock<std::mutex> lock(pool.mutex);
        pool.finished.wait(lock, [&] { return pool.done == pool.chunks; });
    }
    std::int64_t generations = 0;
    for (std::uint32_t g : m_generation)
        generations += g;
    m_respawns = generations;
    m_steps += steps;
}

std::int64_t TracerFlow::advanceTo(double t, int threads)
{
    if (!std::isfinite(t))
        return 0;
    // The step is counted from the grid's origin, not from time(): stepping to t₁ and then to t₂
    // makes the same steps in all as stepping to t₂ at once (an animation's frames and the still
    // picture at t₂), which (t₂ − time())/h, rounded differently, need not.
    const double ahead = (t - m_origin) / m_setup.h - double(m_steps);
    if (!(ahead >= 1 - 1e-9))
        return 0;
    const double target = std::floor((t - m_origin) / m_setup.h + 1e-9);
    // Bounded in double before the conversion: (t − origin)/h can pass 2⁶³.
    const std::int64_t steps = std::int64_t(std::min(double(kMaxFlowSteps), target - double(m_steps)));
    if (steps < 1)
        return 0;
    advance(steps, threads);
    return steps;
}

double sceneFlowStep(const Scene &scene, const std::string &method)
{
    if (scene.show.flow && scene.show.flow->h > 0)
        return scene.show.flow->h;
    for (const IntegratorDef &def : scene.integrators)
        if (def.enabled && def.solver.method == method && !isAdaptive(def.solver) && positiveFinite(def.solver.h))
            return def.solver.h;
    return kDefaultFlowStep;
}

double flowStillTime(const Scene &scene)
{
    const double lifetime = scene.show.flow ? scene.show.flow->lifetime : 0;
    return std::min(scene.time.t0 + lifetime, std::max(scene.time.t0, scene.time.t1));
}

std::optional<std::string> flowWorkProblem(const Scene &scene)
{
    if (!scene.show.flow)
        return std::nullopt;
    const FlowDef &def = *scene.show.flow;
    const auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", v);
        return std::string(text);
    };
    const double span = std::abs(scene.time.t1 - scene.time.t0);
    const double frame = scene.time.frame > 0 ? scene.time.frame : span;
    struct Reach {
        const char *over;
        double length, bound;
    };
    for (const Reach &reach : {Reach{"the time span", span, kMaxFlowWork}, Reach{"a lifetime", def.lifetime, kMaxFlowWork},
                               Reach{"one frame", frame, kMaxFlowFrameWork}}) {
        double work = 0;
        std::string steps;
        for (const std::string &method : def.methods) {
            const double h = sceneFlowStep(scene, method);
            work += double(def.tracers) * std::ceil(reach.length / h);
            steps += (steps.empty() ? "" : ", ") + method + " h = " + number(h);
        }
        if (!(work <= reach.bound))
            return "show.flow: " + std::to_string(def.tracers) + " tracers stepped over " + reach.over + " (" + steps +
                   ") make " + number(work) + " tracer steps, more than " + number(reach.bound) +
                   " (about " + (reach.bound == kMaxFlowWork ? "10 s" : "a quarter of a second") +
                   "): give a larger h, fewer tracers or a shorter " +
                   (reach.over[0] == 'a' ? "lifetime" : reach.over[0] == 'o' ? "frame" : "span");
    }
    return std::nullopt;
}

std::vector<TracerFlow> sceneFlows(const Scene &scene, const FlowRect *rect)
{
    std::vector<TracerFlow> flows;
    if (!scene.show.flow)
        return flows;
    const FlowDef &def = *scene.show.flow;
    if (auto problem = flowProblem(def))
        throw std::invalid_argument("show.flow." + *problem);
    if (auto problem = flowWorkProblem(scene))
        throw std::invalid_argument(*problem);
    const std::unique_ptr<System> field = buildSystem(scene.field);
    FlowSetup setup;
    setup.tracers = def.tracers;
    setup.lifetime = def.lifetime;
    setup.seed = def.seed;
    setup.t0 = scene.time.t0;
    setup.axes = scene.view.axes;
    setup.rect = rect != nullptr ? *rect : FlowRect{scene.view.x[0], scene.view.x[1], scene.view.y[0], scene.view.y[1]};
    for (const std::string &method : def.methods) {
        setup.method = method;
        setup.h = sceneFlowStep(scene, method);
        flows.emplace_back(*field, setup);
    }
    return flows;
}

} // namespace fieldlab
