// fieldlab-bench-ui: how fast the window answers.
//
//   1. A seed moved (MainWindow::moveSeed, what a drag calls) until the repaint that shows its new
//      trajectories, on the default scene (":/scenes/01-euler-spiral.json"): the moveSeed() call
//      itself, the call until every integrator's runFinished for that seed, and the paintEvent of
//      the next (forced) repaint of the canvas. Median over moves of the seed along a circle.
//   2. A full recompute of 100 seeds × 6 integrators (van der Pol, μ = 1, built here):
//      ComputeEngine::setScene until allFinished, on an engine alone and inside a shown window
//      (where every delivery also updates the panels and the canvas repaints as runs arrive).
//   3. SceneRenderer::paint of 1,000 trajectories (200 seeds × 5 integrators, every step, 315
//      points each) into a 1920×1080 QImage, arrows off and on; with how it scales in the number
//      of runs and what plain QPainter strokes of the same polylines cost; and the 3-D view
//      (view.3d) of 1,000 Lorenz trajectories repainted while the camera turns 1° a frame.
//   5. Flow mode (tracer_flow.h): 5,000, 20,000 and 100,000 RK4 tracers on the rotation field, one
//      step each (TracerFlow::advance on every core, and on one for the ratio), then
//      SceneRenderer::paint of the frame at 1920×1080; `--flow` runs this section alone.
//
// `--check-targets` prints only the interactive targets of issues 18, 20 and 21, each with what was
// measured, its bound and its verdict (met, missed, not measured), and says so in its exit status;
// `--only` measures some sections alone (a profiler's run of the engine: --only engine).
//
// Runs under the offscreen platform (set in main() before QApplication): it needs no display.
// This is a measuring tool, not a test: nothing here asserts a timing. Without --check-targets the
// exit status is non-zero only when something does not work (a run fails, a wait times out, an
// option is wrong).

#include "bench_arguments.h"
#include "render/render_input.h"
#include "fieldlab/scene_solution.h"
#include "render/flow_painter.h"
#include "render/scene_renderer.h"
#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"
#include "widgets/integrators_panel.h"
#include "widgets/main_window.h"

#include "fieldlab/integrator.h"
#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/tracer_flow.h"

#include <QApplication>
#include <QEvent>
#include <QEventLoop>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QtGlobal>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <time.h>
#include <unistd.h>

#ifndef FIELDLAB_BENCH_BUILD_TYPE
#define FIELDLAB_BENCH_BUILD_TYPE "unknown"
#endif

using fieldlab::bench::BenchArguments;

namespace {

using namespace fieldlab;
using Clock = std::chrono::steady_clock;

constexpr double kFrameMs = 1000.0 / 60.0;  ///< one 60 Hz frame: the issue's target for a seed move
constexpr double kInstantMs = 100.0;        ///< "feels instantaneous" (assumed target of a recompute)
constexpr int kWaitTimeoutMs = 60000;       ///< a wait for the engine longer than this is a failure
constexpr const char *kDefaultScene = ":/scenes/01-euler-spiral.json";
constexpr const char *kComparisonScene = ":/scenes/07-van-der-pol.json";
constexpr int kCanvasWidth = 1920, kCanvasHeight = 1080; ///< the canvas of every window case (the issue's)
constexpr double kMoveTargetMs = 8.0;       ///< the issue: seed drag → the repaint that shows it, 10 seeds × 6 integrators
constexpr double kFullRedrawMs = 50.0;      ///< the issue: a full redraw after a change, 1,000 trajectories
constexpr double kRotateFrameMs = 1000.0 / 30.0; ///< issue 20: the 3-D view of 1,000 trajectories rotating at 30 frames a second

double msSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string fmt(const char *format, ...)
{
    char buffer[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    return buffer;
}

/// Milliseconds with three significant figures or so.
std::string ms(double v)
{
    if (!std::isfinite(v))
        return "n/a";
    return std::abs(v) >= 100 ? fmt("%.0f", v) : std::abs(v) >= 10 ? fmt("%.1f", v) : fmt("%.2f", v);
}

struct Summary {
    double median = NAN, min = NAN, p90 = NAN, max = NAN;
    int n = 0;
};

Summary summarise(std::vector<double> v)
{
    Summary s;
    s.n = int(v.size());
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    s.median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    s.min = v.front();
    s.max = v.back();
    s.p90 = v[std::min(n - 1, std::size_t(std::ceil(0.9 * double(n))) - 1)];
    return s;
}

// ---- Settings -----------------------------------------------------------------------------------

struct Settings {
    bool quick = false;
    bool csv = false;
    int moves = 30;          ///< seed moves of benchmark 1
    int recomputes = 7;      ///< repeats of the engine-alone recompute
    int windowSeeds = 100;   ///< seeds of the recompute in the window (one run: it is slow)
    int paintSeeds = 200;    ///< × 5 integrators: the trajectories painted
    int paints = 9;          ///< most repeats of each paint (fewer when a paint is slow)
    double paintBudgetMs = 2000; ///< timed paints of one case stop after about this long (≥ 3 of them)
    int flowFrames = 21;     ///< timed frames of each flow case
    /// --only: the sections measured (empty: all of them), a profiler's run of one case.
    std::set<std::string> only;
    bool checkTargets = false; ///< --check-targets: the interactive targets' verdicts alone, and the exit status
    bool wants(const char *section) const { return only.empty() || only.count(section) > 0; }
};

/// The sections --only can choose, each named once here.
constexpr const char *kSectionMoves = "moves", *kSectionEngine = "engine", *kSectionWindow = "window",
                     *kSectionPaint = "paint", *kSectionCanvas = "canvas", *kSection3d = "3d",
                     *kSectionReferences = "references", *kSectionFlow = "flow";
/// In the order they run.
constexpr const char *kSections[] = {kSectionMoves,  kSectionEngine, kSectionWindow,     kSectionPaint,
                                     kSectionCanvas, kSection3d,     kSectionReferences, kSectionFlow};

/// "moves, engine, …, flow".
std::string sectionList()
{
    std::string list;
    for (const char *name : kSections)
        list += std::string(list.empty() ? "" : ", ") + name;
    return list;
}

bool parseArgs(int argc, char **argv, Settings &s)
{
    int moves = 0, repeats = 0;
    BenchArguments args("fieldlab-bench-ui", argc, argv);
    while (args.next()) {
        std::string v;
        if (args.is("--quick")) {
            s.quick = true;
        } else if (args.is("--format")) {
            if (!args.choice(v, {"table", "csv"}))
                return false;
            s.csv = v == "csv";
        } else if (args.is("--flow")) {
            s.only.insert(kSectionFlow);
        } else if (args.is("--check-targets")) {
            s.checkTargets = true;
        } else if (args.is("--only")) {
            std::string list;
            if (!args.value(list))
                return false;
            for (std::size_t at = 0; at <= list.size();) {
                const std::size_t comma = std::min(list.find(',', at), list.size());
                const std::string name = list.substr(at, comma - at);
                if (std::find(std::begin(kSections), std::end(kSections), name) == std::end(kSections)) {
                    std::cerr << "fieldlab-bench-ui: --only: '" << name << "' is not a section (" << sectionList() << ")\n";
                    return false;
                }
                s.only.insert(name);
                at = comma + 1;
            }
        } else if (args.is("--moves")) {
            if (!args.integer(moves, 1, 1000))
                return false;
        } else if (args.is("--repeats")) {
            if (!args.integer(repeats, 1, 1000))
                return false;
        } else if (args.isHelp()) {
            std::cout << "usage: fieldlab-bench-ui [--quick] [--flow] [--only LIST] [--check-targets] [--format table|csv]\n"
                         "                         [--moves N] [--repeats N]\n"
                         "  --quick      few repeats, rough figures (a few seconds)\n"
                         "  --flow       flow mode's frames alone (tracers advected and painted)\n"
                         "  --only LIST  only these sections, comma-separated (a profiler's run of one case):\n"
                         "               "
                      << sectionList()
                      << "\n"
                         "  --check-targets  print each interactive target (issues 18, 20, 21) with its bound and\n"
                         "               verdict: met, missed, or not measured (a section left out by --only or\n"
                         "               in which something did not work, a smaller case of --quick); exit\n"
                         "               status 1 when one is missed or something did not work, else 3 when\n"
                         "               one is not measured, else 0\n"
                         "  --moves N    seed moves of benchmark 1 (default 30, quick 5)\n"
                         "  --repeats N  repeats of the engine recompute and of each paint (default 7 and at most 9\n"
                         "               within ~2 s per case; quick 2 and 1)\n";
            std::exit(0);
        } else {
            return args.unknown();
        }
    }
    if (s.quick) {
        s.moves = 5;
        s.recomputes = 2;
        s.windowSeeds = 2;
        s.paintSeeds = 10;
        s.paints = 1;
        s.paintBudgetMs = 0;
        s.flowFrames = 3;
    }
    if (moves > 0)
        s.moves = moves;
    if (repeats > 0) {
        s.recomputes = repeats;
        s.paints = repeats;
    }
    return true;
}

// ---- Probes: what the UI thread spends, measured from outside the widgets ----------------------

/// Times the paint events of one widget: the event is handed to the widget from inside the
/// filter (within the repaint manager's painting context), so the figure is paintEvent() itself.
class PaintProbe : public QObject {
public:
    explicit PaintProbe(QWidget *target) : m_target(target) { target->installEventFilter(this); }
    int count = 0;
    double totalMs = 0, lastMs = 0;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (watched != m_target || event->type() != QEvent::Paint || m_inside)
            return false;
        m_inside = true;
        const auto start = Clock::now();
        static_cast<QObject *>(m_target)->event(event);
        lastMs = msSince(start);
        m_inside = false;
        ++count;
        totalMs += lastMs;
        return true;
    }

private:
    QWidget *m_target;
    bool m_inside = false;
};

/// Times the queued deliveries of an engine (its QMetaCallEvents: deliver() and every slot
/// connected directly to runFinished, progressChanged and allFinished), i.e. the UI thread's
/// share of each finished run.
class DeliveryProbe : public QObject {
public:
    explicit DeliveryProbe(QObject *engine) : m_engine(engine) { engine->installEventFilter(this); }
    int count = 0;
    double totalMs = 0, maxMs = 0;
    int paintsInside = 0;            ///< canvas paints that happened inside a delivery (synchronous repaints)
    PaintProbe *paints = nullptr;    ///< the canvas's probe, to count them
    void reset() { count = 0, totalMs = maxMs = 0, paintsInside = 0; }
    /// Called before each delivery (a deadline can cancel the engine there).
    std::function<void()> before;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (watched != m_engine || event->type() != QEvent::MetaCall || m_inside)
            return false;
        if (before)
            before();
        m_inside = true;
        const int paintsBefore = paints != nullptr ? paints->count : 0;
        const auto start = Clock::now();
        m_engine->event(event);
        const double t = msSince(start);
        if (paints != nullptr)
            paintsInside += paints->count - paintsBefore;
        m_inside = false;
        ++count;
        totalMs += t;
        maxMs = std::max(maxMs, t);
        return true;
    }

private:
    QObject *m_engine;
    bool m_inside = false;
};

/// Runs the event loop until done() holds (checked whenever one of the engine's signals fires),
/// or the timeout passes. Returns whether done() holds.
bool waitFor(const ComputeEngine *engine, const std::function<bool()> &done, int timeoutMs = kWaitTimeoutMs)
{
    if (done())
        return true;
    QEventLoop loop;
    auto check = [&] {
        if (done())
            loop.quit();
    };
    const auto a = QObject::connect(engine, &ComputeEngine::runFinished, &loop, check);
    const auto b = QObject::connect(engine, &ComputeEngine::allFinished, &loop, check);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    QObject::disconnect(a);
    QObject::disconnect(b);
    return done();
}

/// Lets every posted event (pending repaints, late signals) run.
void drainEvents()
{
    for (int i = 0; i < 3; ++i) {
        QCoreApplication::sendPostedEvents();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
}

std::size_t enabledIntegrators(const Scene &scene)
{
    std::size_t n = 0;
    for (const IntegratorDef &i : scene.integrators)
        n += i.enabled ? 1 : 0;
    return n;
}

bool allComplete(const ComputeEngine &engine, const Scene &scene)
{
    if (engine.pending() != 0)
        return false;
    return engine.outcomes().size() == enabledIntegrators(scene) * initialStates(scene).size();
}

/// CPU time of the whole process (every thread), ms.
double processCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

/// Diagnosis only: the window's progress bar stops following the engine (and is hidden), to see
/// what it costs. Returns whether there was a connection to remove.
bool unhookProgressBar(MainWindow &window)
{
    const bool removed = QObject::disconnect(window.engine(), &ComputeEngine::progressChanged, &window, nullptr);
    for (QProgressBar *bar : window.findChildren<QProgressBar *>())
        bar->hide();
    return removed;
}

IntegratorDef fixedStep(const std::string &method, double h)
{
    IntegratorDef i;
    i.solver.method = method;
    i.solver.h = h;
    return i;
}

/// euler, midpoint, rk4 at h, dopri5 adaptive (mixed tolerance 1e-6), implicit-euler, implicit-midpoint at h.
std::vector<IntegratorDef> sixIntegrators(double h)
{
    IntegratorDef dopri5;
    dopri5.solver.method = "dopri5";
    dopri5.solver.adaptive = true;
    dopri5.solver.h = 0;
    dopri5.solver.tolerance = Tolerance::mixed(1e-6, 1e-6);
    return {fixedStep("euler", h), fixedStep("midpoint", h), fixedStep("rk4", h), dopri5, fixedStep("implicit-euler", h),
            fixedStep("implicit-midpoint", h)};
}

/// Paints with f() into image (cleared before each): one warm-up, then up to `repeats` timed
/// paints, fewer once they have taken budgetMs (but at least 3, or `repeats` if fewer).
Summary timePaints(QImage &image, int repeats, double budgetMs, const std::function<void(QPainter &)> &f)
{
    std::vector<double> times;
    double spent = 0;
    for (int k = 0; k < 1 + repeats; ++k) {
        image.fill(Qt::white);
        const auto t0 = Clock::now();
        {
            QPainter painter(&image);
            f(painter);
        }
        const double t = msSince(t0);
        if (k == 0)
            continue;
        times.push_back(t);
        spent += t;
        if (spent >= budgetMs && int(times.size()) >= std::min(3, repeats))
            break;
    }
    return summarise(times);
}

// ---- 1. A seed moved → the repaint that shows it -------------------------------------------------

struct MoveResult {
    std::string scene;           ///< resource path
    bool unhooked = false;       ///< diagnosis: the progress bar disconnected
    std::string title;
    int integrators = 0, seeds = 0;
    int canvasWidth = 0, canvasHeight = 0;
    Summary call, delivered, paintEvent, repaint, sum;
    double intermediatePaints = 0;   ///< paints of the canvas between the call and the last delivery, per move
    double deliveryUiMs = 0;         ///< UI thread time in deliveries, per move
    double paintsInDeliveries = 0;   ///< of the paints, those inside a delivery (synchronous), per move
    int runsRestarted = 0;           ///< per move (must be the enabled integrators)
    bool ok = true;
    /// What the canvas's picture costs, SceneRenderer::paint into a QImage of the canvas's size.
    std::vector<std::pair<std::string, Summary>> breakdown;
    /// What a delivery's slots cost, each called alone (ms), and the canvas paints they caused.
    std::vector<std::tuple<std::string, Summary, double>> slotCalls;
};

/// The slots a delivery runs, timed one by one on the window as it is: the integrators panel's
/// statistics, and the progress bar's setValue() with the canvas dirty (as after a runFinished,
/// whose slot calls canvas->update()) and clean.
std::vector<std::tuple<std::string, Summary, double>> slotCosts(MainWindow &window, int repeats)
{
    std::vector<std::tuple<std::string, Summary, double>> rows;
    CanvasWidget *canvas = window.canvas();
    PaintProbe paints(canvas);
    drainEvents();
    // The figures must change for the table to do anything: every call alternates between the
    // window's outcomes and none.
    const ComputeEngine none;
    std::vector<double> times;
    for (int k = 0; k < repeats; ++k) {
        const auto t0 = Clock::now();
        window.integratorsPanel()->showStatistics(window.scene(), k % 2 == 0 ? none : *window.engine());
        times.push_back(msSince(t0));
        drainEvents();
    }
    rows.emplace_back("IntegratorsPanel::showStatistics, figures changed (every runFinished and allFinished)",
                      summarise(times), 0.0);
    times.clear();
    for (int k = 0; k < repeats; ++k) {
        const auto t0 = Clock::now();
        window.integratorsPanel()->showStatistics(window.scene(), (k + repeats) % 2 == 0 ? none : *window.engine());
        QCoreApplication::processEvents();
        times.push_back(msSince(t0));
        drainEvents();
    }
    rows.emplace_back("the same, and the event-loop pass after it (the table's relayout and repaint)", summarise(times), 0.0);
    window.integratorsPanel()->showStatistics(window.scene(), *window.engine());
    drainEvents();
    for (bool dirty : {true, false}) {
        times.clear();
        const int before = paints.count;
        for (int k = 0; k < repeats; ++k) {
            if (dirty)
                canvas->update();
            const auto t0 = Clock::now();
            window.statusBar()->showMessage(QStringLiteral("%1 run(s) reached t = 6.283").arg(k));
            times.push_back(msSince(t0));
            drainEvents();
        }
        rows.emplace_back(dirty ? "QStatusBar::showMessage (allFinished), canvas dirty" : "QStatusBar::showMessage, canvas clean",
                          summarise(times), double(paints.count - before) / repeats);
    }
    QProgressBar *bar = window.findChild<QProgressBar *>();
    if (bar == nullptr)
        return rows;
    const bool wasVisible = bar->isVisible();
    bar->setRange(0, 4 * repeats + 4);
    bar->setVisible(true);
    drainEvents();
    for (bool dirty : {true, false}) {
        times.clear();
        const int before = paints.count;
        for (int k = 0; k < repeats; ++k) {
            if (dirty)
                canvas->update();
            const auto t0 = Clock::now();
            bar->setValue(bar->value() + 2); // a new percentage: the bar repaints itself
            times.push_back(msSince(t0));
            if (!dirty)
                drainEvents();
        }
        drainEvents();
        rows.emplace_back(dirty ? "QProgressBar::setValue, canvas dirty (as in a delivery)"
                                : "QProgressBar::setValue, canvas clean",
                          summarise(times), double(paints.count - before) / repeats);
    }
    bar->setVisible(wasVisible);
    drainEvents();
    return rows;
}

/// The canvas's picture after the moves, drawn into an image of its size with parts left out.
std::vector<std::pair<std::string, Summary>> paintBreakdown(const MainWindow &window, int repeats)
{
    std::vector<std::pair<std::string, Summary>> rows;
    const CanvasWidget *canvas = window.canvas();
    const std::unique_ptr<System> field = buildSystem(window.scene().field);
    QImage image(canvas->size(), QImage::Format_ARGB32_Premultiplied);
    const SceneRenderer renderer(canvas->renderStyle());
    struct Part {
        const char *name;
        bool runs, exact, arrows;
    };
    for (const Part &part : {Part{"all of it (as the canvas paints it)", true, true, true},
                             Part{"arrows off", true, true, false}, Part{"exact curves off", true, false, true},
                             Part{"trajectories and exact curves off", false, false, true},
                             Part{"only the frame: background, axes, legend, seeds", false, false, false}}) {
        Scene scene = window.scene();
        scene.show.arrows = scene.show.arrows && part.arrows;
        scene.show.exact = scene.show.exact && part.exact;
        RenderInput input = window.engine()->renderInput(scene, field.get(), std::nan(""));
        if (!part.runs)
            input.runs.clear();
        if (!part.exact)
            input.exact.clear();
        rows.emplace_back(part.name, timePaints(image, repeats, 1000, [&](QPainter &p) {
                              renderer.paint(p, QRectF(0, 0, image.width(), image.height()), input);
                          }));
    }
    // What the canvas paints per frame: the overlay over its cached field layer.
    const RenderInput input = window.engine()->renderInput(window.scene(), field.get(), std::nan(""));
    rows.emplace_back("overlay only (the canvas keeps the field layer in an image)",
                      timePaints(image, repeats, 1000, [&](QPainter &p) {
                          renderer.paintOverlay(p, QRectF(0, 0, image.width(), image.height()), input);
                      }));
    return rows;
}

/// The window's canvas made kCanvasWidth × kCanvasHeight (the issue's 1080p), the docks as they are.
bool resizeCanvas(MainWindow &window)
{
    window.show();
    drainEvents();
    const QSize want(kCanvasWidth, kCanvasHeight);
    for (int k = 0; k < 3 && window.canvas()->size() != want; ++k) {
        window.resize(window.size() + want - window.canvas()->size());
        drainEvents();
    }
    return window.canvas()->size() == want;
}

/// The target case of benchmark 1: the default scene with 10 seeds on a ring and the six
/// integrators at the scene's h.
void tenSeedsSixIntegrators(Scene &scene)
{
    scene.title = "Euler spirals out, 10 seeds, 6 integrators";
    scene.seeds.clear();
    for (int j = 0; j < 10; ++j) {
        const double angle = 2 * std::numbers::pi * j / 10, radius = 0.6 + 0.1 * j;
        scene.seeds.push_back({radius * std::cos(angle), radius * std::sin(angle)});
    }
    scene.integrators = sixIntegrators(scene.integrators.empty() ? 0.1 : scene.integrators.front().solver.h);
}

/// edit (if any) changes the opened scene before the moves (MainWindow::setScene).
MoveResult measureMoves(const QString &path, int moves, bool unhook, int &failures,
                        const std::function<void(Scene &)> &edit = nullptr)
{
    MoveResult r;
    r.scene = path.toStdString() + (edit ? " edited" : "");
    r.unhooked = unhook;
    MainWindow window;
    if (!resizeCanvas(window)) {
        std::cerr << "fieldlab-bench-ui: the canvas could not be made " << kCanvasWidth << "×" << kCanvasHeight << '\n';
        ++failures;
    }
    if (unhook && !unhookProgressBar(window)) {
        std::cerr << "fieldlab-bench-ui: the window's progressChanged connection was not found\n";
        ++failures;
    }
    QString error;
    if (!window.openScene(path, &error)) {
        std::cerr << "fieldlab-bench-ui: " << error.toStdString() << '\n';
        ++failures;
        r.ok = false;
        return r;
    }
    if (edit) {
        Scene edited = window.scene();
        edit(edited);
        window.setScene(edited);
    }
    ComputeEngine *engine = window.engine();
    CanvasWidget *canvas = window.canvas();
    const Scene &scene = window.scene();
    r.title = scene.title;
    r.integrators = int(enabledIntegrators(scene));
    r.seeds = int(scene.seeds.size());
    if (!waitFor(engine, [&] { return allComplete(*engine, scene); })) {
        std::cerr << "fieldlab-bench-ui: " << r.scene << ": the first computation did not finish\n";
        ++failures;
        r.ok = false;
        return r;
    }
    drainEvents();
    r.canvasWidth = canvas->width();
    r.canvasHeight = canvas->height();
    PaintProbe paints(canvas);
    DeliveryProbe deliveries(engine);
    deliveries.paints = &paints;
    canvas->repaint(); // warm: fonts, glyph caches
    drainEvents();

    // The seed moves on the circle about the origin through its start, one step per move.
    const std::vector<double> start = scene.seeds.front();
    const int ax = scene.view.axes[0], ay = scene.view.axes[1];
    const double cx = 0, cy = 0;
    const double radius = std::max(0.3, std::hypot(start[std::size_t(ax)] - cx, start[std::size_t(ay)] - cy));
    const double phase = std::atan2(start[std::size_t(ay)] - cy, start[std::size_t(ax)] - cx);
    const int warmUp = 2;
    const std::size_t expected = enabledIntegrators(scene);
    std::vector<double> call, delivered, paintEvent, repaint, sum;
    double intermediate = 0, deliveryUi = 0, inside = 0;
    int restarted = 0;
    // A drag, as the mouse makes it: a press on the seed, then moves with the button held (the canvas
    // draws the dragged seed highlighted, over the others).
    auto mouse = [&](QEvent::Type type, const QPointF &world) {
        const QPointF at = canvas->toPixel(world);
        const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
        const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
        QMouseEvent event(type, at, canvas->mapToGlobal(at), button, held, Qt::NoModifier);
        QCoreApplication::sendEvent(canvas, &event);
    };
    mouse(QEvent::MouseButtonPress, QPointF(start[std::size_t(ax)], start[std::size_t(ay)]));
    drainEvents();
    QPointF last(start[std::size_t(ax)], start[std::size_t(ay)]);
    for (int k = 0; k < warmUp + moves; ++k) {
        const double angle = phase + 2 * std::numbers::pi * double(k + 1) / double(moves);
        const QPointF to(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
        std::size_t arrived = 0;
        Clock::time_point lastArrival;
        const auto connection = QObject::connect(engine, &ComputeEngine::runFinished, canvas,
                                                 [&](std::size_t, std::size_t seed) {
                                                     if (seed == 0) {
                                                         ++arrived;
                                                         lastArrival = Clock::now();
                                                     }
                                                 });
        const int startedBefore = engine->started();
        const int paintsBefore = paints.count;
        deliveries.reset();
        const auto t0 = Clock::now();
        mouse(QEvent::MouseMove, to); // the canvas asks MainWindow::moveSeed for it
        last = to;
        const double tCall = msSince(t0);
        const bool done = waitFor(engine, [&] { return arrived >= expected; });
        QObject::disconnect(connection);
        if (!done) {
            std::cerr << "fieldlab-bench-ui: " << r.scene << ": move " << k << " was not delivered\n";
            ++failures;
            r.ok = false;
            return r;
        }
        const double tDelivered = std::chrono::duration<double, std::milli>(lastArrival - t0).count();
        const int between = paints.count - paintsBefore;
        const double uiMs = deliveries.totalMs;
        const int paintsInDeliveries = deliveries.paintsInside;
        // The repaint that shows the new trajectories, forced now.
        const int paintsBeforeRepaint = paints.count;
        const auto t1 = Clock::now();
        canvas->repaint();
        const double tRepaint = msSince(t1);
        if (paints.count != paintsBeforeRepaint + 1) {
            std::cerr << "fieldlab-bench-ui: canvas->repaint() did not paint the canvas once ("
                      << paints.count - paintsBeforeRepaint << " paints)\n";
            ++failures;
            r.ok = false;
            return r;
        }
        const double tPaint = paints.lastMs;
        const int runs = engine->started() - startedBefore;
        drainEvents(); // the update() the deliveries asked for, untimed
        if (k < warmUp)
            continue;
        call.push_back(tCall);
        delivered.push_back(tDelivered);
        paintEvent.push_back(tPaint);
        repaint.push_back(tRepaint);
        sum.push_back(tDelivered + tPaint);
        intermediate += between;
        deliveryUi += uiMs;
        inside += paintsInDeliveries;
        restarted = runs;
        if (std::size_t(runs) != expected) {
            std::cerr << "fieldlab-bench-ui: a move restarted " << runs << " runs, expected " << expected << '\n';
            ++failures;
        }
    }
    mouse(QEvent::MouseButtonRelease, last);
    engine->waitForIdle();
    drainEvents();
    r.call = summarise(call);
    r.delivered = summarise(delivered);
    r.paintEvent = summarise(paintEvent);
    r.repaint = summarise(repaint);
    r.sum = summarise(sum);
    r.intermediatePaints = intermediate / moves;
    r.deliveryUiMs = deliveryUi / moves;
    r.paintsInDeliveries = inside / moves;
    r.runsRestarted = restarted;
    if (!unhook) {
        r.breakdown = paintBreakdown(window, std::max(3, moves));
        r.slotCalls = slotCosts(window, std::max(5, moves));
    }
    return r;
}

// ---- 2. Full recompute of 100 seeds × 6 integrators ---------------------------------------------

Scene recomputeScene(bool exact)
{
    Scene scene;
    scene.title = "Van der Pol, 100 seeds, 6 integrators";
    scene.field = PresetFieldDef{"van-der-pol", {{"mu", 1.0}}};
    scene.view.x = {-4, 4};
    scene.view.y = {-4, 4};
    scene.time = {0, 20, 0.04};
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 10; ++i)
            scene.seeds.push_back({-3.6 + 0.8 * i, -3.6 + 0.8 * j});
    scene.integrators = sixIntegrators(0.05);
    scene.show.arrows = true;
    scene.show.exact = exact;
    return scene;
}

struct WindowRecompute {
    std::string name;
    int runs = 0;
    double wallMs = NAN, callMs = NAN, uiMs = NAN, uiMaxMs = NAN, paintMs = NAN;
    int paints = 0, deliveries = 0;
    int paintsInside = 0;   ///< of the paints, those inside a delivery (synchronous repaints)
    bool stopped = false;   ///< not finished within the cap: cancelled, wallMs is the cap
    int delivered = 0;      ///< runs delivered when stopped
    double finalPaintMs = NAN; ///< the canvas's paintEvent in a repaint forced after allFinished (what shows them)
};

/// A recompute through the window is stopped after this long: it can take a minute, and the
/// deliveries are queued events, so only a check between them can stop it.
constexpr double kWindowCapMs = 40000;

struct RecomputeResult {
    int runs = 0;
    long long samples = 0;         ///< trajectory samples delivered, all runs
    Summary engineWall, engineCall, engineUi, engineCpu;
    double engineUiMaxMs = 0;      ///< the longest single delivery
    double callPerJobSmallUs = NAN; ///< setScene() call ÷ jobs with 25 seeds (150 jobs)
    std::vector<WindowRecompute> window;
    double exactCallMs = NAN;      ///< MainWindow::setScene() with the exact (reference) curves shown
    double oneThreadMs = NAN;      ///< the same recompute by an engine of one worker thread: the work
    std::vector<std::pair<std::string, double>> workPerIntegrator; ///< Σ run wall time, ms
    int poolThreads = 0;
};

/// One recompute in a shown window: MainWindow::setScene(scene) until the engine's allFinished.
WindowRecompute windowRecompute(MainWindow &window, const Scene &scene, const std::string &name, int &failures)
{
    WindowRecompute w;
    w.name = name;
    w.runs = int(enabledIntegrators(scene) * scene.seeds.size());
    ComputeEngine *engine = window.engine();
    PaintProbe paints(window.canvas());
    DeliveryProbe deliveries(engine);
    deliveries.paints = &paints;
    QEventLoop loop;
    bool finished = false;
    const auto connection = QObject::connect(engine, &ComputeEngine::allFinished, &loop, [&] {
        finished = true;
        loop.quit();
    });
    const auto t0 = Clock::now();
    deliveries.before = [&] {
        if (!w.stopped && msSince(t0) > kWindowCapMs) {
            w.stopped = true;
            w.delivered = int(engine->outcomes().size());
            engine->cancelAll(); // the deliveries still queued are dropped by the engine
            loop.quit();
        }
    };
    QTimer::singleShot(int(kWindowCapMs) + 10 * kWaitTimeoutMs, &loop, &QEventLoop::quit);
    window.setScene(scene);
    w.callMs = msSince(t0);
    if (!finished)
        loop.exec();
    w.wallMs = msSince(t0);
    QObject::disconnect(connection);
    const int paintsBefore = paints.count;
    window.canvas()->repaint();
    if (paints.count > paintsBefore) // else it stays unmeasured
        w.finalPaintMs = paints.lastMs;
    deliveries.before = nullptr;
    if (w.stopped) {
        engine->waitForIdle();
    } else if (!finished || !allComplete(*engine, scene)) {
        std::cerr << "fieldlab-bench-ui: the recompute in the window (" << name << ") did not deliver every run\n";
        ++failures;
    }
    w.paints = paints.count;
    w.paintMs = paints.totalMs;
    w.uiMs = deliveries.totalMs;
    w.uiMaxMs = deliveries.maxMs;
    w.deliveries = deliveries.count;
    w.paintsInside = deliveries.paintsInside;
    drainEvents();
    return w;
}

Scene withSeeds(Scene scene, int seeds)
{
    scene.seeds.resize(std::min(scene.seeds.size(), std::size_t(seeds)));
    return scene;
}

/// One engine.setScene(scene) until allFinished, every run in: the call's ms and the whole
/// recompute's (setScene → allFinished); false when it did not finish.
bool recomputeOnce(ComputeEngine &engine, const Scene &scene, double &callMs, double &wallMs)
{
    bool finished = false;
    const auto connection = QObject::connect(&engine, &ComputeEngine::allFinished, &engine, [&] { finished = true; });
    const auto t0 = Clock::now();
    engine.setScene(scene);
    callMs = msSince(t0);
    const bool done = waitFor(&engine, [&] { return finished; });
    wallMs = msSince(t0);
    QObject::disconnect(connection);
    return done && allComplete(engine, scene);
}

/// The speed-up's reference: the same recompute, the same jobs (runs, their step records and
/// stability checks, deliveries), by an engine of one worker thread; the median of 3 after a warm-up.
void measureOneThread(RecomputeResult &r, int &failures)
{
    if (std::isfinite(r.oneThreadMs))
        return;
    const Scene scene = recomputeScene(false);
    ComputeEngine engine;
    engine.setWorkerThreads(1);
    std::vector<double> wall;
    for (int k = 0; k < 4; ++k) {
        double callMs = NAN, wallMs = NAN;
        if (!recomputeOnce(engine, scene, callMs, wallMs)) {
            std::cerr << "fieldlab-bench-ui: the recompute on one worker thread did not finish\n";
            ++failures;
            return;
        }
        if (k > 0)
            wall.push_back(wallMs);
    }
    r.oneThreadMs = summarise(wall).median;
}

RecomputeResult recomputeCase()
{
    RecomputeResult r;
    const Scene scene = recomputeScene(false);
    r.runs = int(enabledIntegrators(scene) * scene.seeds.size());
    r.poolThreads = QThread::idealThreadCount();
    return r;
}

/// The recompute on an engine alone (section "engine").
void measureEngineRecompute(const Settings &settings, RecomputeResult &r, int &failures)
{
    const Scene scene = recomputeScene(false);
    {
        ComputeEngine engine;
        DeliveryProbe deliveries(&engine);
        std::vector<double> wall, call, ui, cpu;
        for (int k = 0; k < 1 + settings.recomputes; ++k) {
            deliveries.reset();
            const double cpu0 = processCpuMs();
            double tCall = NAN, tWall = NAN;
            const bool complete = recomputeOnce(engine, scene, tCall, tWall);
            const double tCpu = processCpuMs() - cpu0;
            if (!complete) {
                std::cerr << "fieldlab-bench-ui: the recompute did not finish\n";
                ++failures;
                return;
            }
            if (k == 0) { // warm-up; also the check and the counts
                std::vector<double> work(scene.integrators.size(), 0.0);
                r.samples = 0;
                for (const auto &[key, outcome] : engine.outcomes()) {
                    r.samples += (long long)outcome->trajectory.size();
                    work[key.first] += outcome->result.stats.wallSeconds * 1e3;
                    if (outcome->result.status != RunStatus::Ok) {
                        std::cerr << "fieldlab-bench-ui: " << scene.integrators[key.first].solver.method << " on seed "
                                  << key.second << ": " << outcome->result.message << '\n';
                        ++failures;
                    }
                }
                for (std::size_t i = 0; i < scene.integrators.size(); ++i)
                    r.workPerIntegrator.emplace_back(scene.integrators[i].solver.method, work[i]);
                continue;
            }
            wall.push_back(tWall);
            call.push_back(tCall);
            ui.push_back(deliveries.totalMs);
            cpu.push_back(tCpu);
            r.engineUiMaxMs = std::max(r.engineUiMaxMs, deliveries.maxMs);
        }
        // How the call grows with the seeds: the jobs share one snapshot of the scene, so the call's
        // cost per job is the queueing and freeing the previous runs.
        const Scene small = withSeeds(scene, 25);
        std::vector<double> smallCall;
        for (int k = 0; k < 3; ++k) {
            double callMs = NAN, wallMs = NAN;
            const bool complete = recomputeOnce(engine, small, callMs, wallMs);
            smallCall.push_back(callMs);
            if (!complete) {
                std::cerr << "fieldlab-bench-ui: the 25-seed recompute did not finish\n";
                ++failures;
                return;
            }
        }
        r.callPerJobSmallUs = 1e3 * summarise(smallCall).median / double(enabledIntegrators(small) * small.seeds.size());
        r.engineWall = summarise(wall);
        r.engineCall = summarise(call);
        r.engineUi = summarise(ui);
        r.engineCpu = summarise(cpu);
    }

    measureOneThread(r, failures);
}

/// The recompute in a shown window (section "window"): the panels follow every delivery, the
/// canvas repaints as runs arrive. Once each (the first of them takes tens of seconds with 100 seeds).
void measureWindowRecompute(const Settings &settings, RecomputeResult &r, int &failures)
{
    const Scene scene = recomputeScene(false);
    measureOneThread(r, failures);
    {
        MainWindow window;
        window.show();
        ComputeEngine *engine = window.engine();
        if (!waitFor(engine, [&] { return allComplete(*engine, window.scene()); })) {
            std::cerr << "fieldlab-bench-ui: the window's first scene did not finish\n";
            ++failures;
            return;
        }
        drainEvents();
        const Scene windowScene = withSeeds(scene, settings.windowSeeds);
        const std::string seeds = std::to_string(windowScene.seeds.size()) + " seeds";
        r.window.push_back(windowRecompute(window, windowScene, "in the shown window, " + seeds, failures));

        // With the exact curves shown: the window computes a reference solution per seed in
        // setScene(). Only the call is timed; the runs it starts are cancelled.
        const Scene withExact = withSeeds(recomputeScene(true), settings.windowSeeds);
        const auto t0 = Clock::now();
        window.setScene(withExact);
        r.exactCallMs = msSince(t0);
        engine->cancelAll();
        engine->waitForIdle();
        drainEvents();

        // Diagnosis: the same without the progress bar.
        if (!unhookProgressBar(window)) {
            std::cerr << "fieldlab-bench-ui: the window's progressChanged connection was not found\n";
            ++failures;
        }
        r.window.push_back(windowRecompute(window, windowScene,
                                           "diagnosis: in the window, " + seeds + ", progress bar disconnected", failures));
    }
}

// ---- 4. Reference solves off the UI thread --------------------------------------------------------

/// Stiff scenes whose dashed reference curves are tight solves (no closed form).
constexpr const char *kStiffScenes[] = {":/scenes/08-van-der-pol-stiff.json", ":/scenes/11-robertson.json"};

struct ReferenceCalls {
    std::string scene;
    double openMs = NAN;       ///< MainWindow::openScene(), the UI thread blocked
    Summary moveCall;          ///< MainWindow::moveSeed(), the UI thread blocked
    double longestDeliveryMs = NAN; ///< the longest single delivery (its slots included) while they ran
    double settleMs = NAN;     ///< openScene() until allFinished (the solves, in the pool)
};

/// What the UI thread spends on a stiff scene's reference solves: if they ran there, opening the
/// scene or moving a seed would block it for the solve.
std::vector<ReferenceCalls> measureReferenceCalls(int moves, int &failures)
{
    std::vector<ReferenceCalls> rows;
    for (const char *path : kStiffScenes) {
        ReferenceCalls row;
        row.scene = path;
        MainWindow window;
        resizeCanvas(window);
        ComputeEngine *engine = window.engine();
        if (!waitFor(engine, [&] { return allComplete(*engine, window.scene()); })) {
            ++failures;
            return rows;
        }
        drainEvents();
        DeliveryProbe deliveries(engine);
        QString error;
        const auto t0 = Clock::now();
        if (!window.openScene(QString::fromLatin1(path), &error)) {
            std::cerr << "fieldlab-bench-ui: " << error.toStdString() << '\n';
            ++failures;
            return rows;
        }
        row.openMs = msSince(t0);
        if (!waitFor(engine, [&] { return allComplete(*engine, window.scene()) && engine->references().size() >= window.scene().seeds.size(); })) {
            std::cerr << "fieldlab-bench-ui: " << path << ": the runs did not finish\n";
            ++failures;
            return rows;
        }
        row.settleMs = msSince(t0);
        drainEvents();
        std::vector<double> calls;
        const std::vector<double> start = window.scene().seeds.front();
        const int ax = window.scene().view.axes[0], ay = window.scene().view.axes[1];
        for (int k = 0; k < moves; ++k) {
            const double f = 1.0 + 0.02 * (k % 2 == 0 ? 1 : -1);
            const QPointF to(start[std::size_t(ax)] * f, start[std::size_t(ay)] * f);
            const auto t1 = Clock::now();
            window.moveSeed(0, to, false);
            calls.push_back(msSince(t1));
            if (!waitFor(engine, [&] { return engine->pending() == 0; })) {
                ++failures;
                return rows;
            }
            drainEvents();
        }
        row.moveCall = summarise(calls);
        row.longestDeliveryMs = deliveries.maxMs;
        rows.push_back(row);
    }
    return rows;
}

// ---- 3. Painting 1,000 trajectories at 1920×1080 -------------------------------------------------

Scene paintScene(int seeds)
{
    Scene scene;
    scene.title = "Rotation, " + std::to_string(seeds) + " seeds, 5 integrators";
    scene.field = PresetFieldDef{"rotation", {}};
    scene.view.x = {-5, 5};
    scene.view.y = {-3, 3};
    scene.time = {0, 2 * std::numbers::pi, 0.04};
    // Rows of 20 seeds, 0.3 apart, centred on the origin.
    const int rows = (seeds + 19) / 20;
    for (int k = 0; k < seeds; ++k)
        scene.seeds.push_back({-2.85 + 0.3 * (k % 20), -0.15 * (rows - 1) + 0.3 * (k / 20)});
    const double h = 0.02;
    for (const char *method : {"euler", "midpoint", "rk4", "implicit-euler", "implicit-midpoint"})
        scene.integrators.push_back(fixedStep(method, h));
    scene.show.exact = false;
    return scene;
}

struct PaintCase {
    std::string name;
    int runs = 0;
    long long points = 0;
    bool arrows = false;
    bool reference = false; ///< plain QPainter, not the renderer
    bool summary = false;   ///< one of the target rows
    bool window = false;    ///< the canvas of a shown window (its paintEvent), not SceneRenderer::paint
    double target = kFrameMs; ///< the verdict's bound of a summary row
    Summary time;
};

struct PaintResult {
    std::vector<PaintCase> cases;
    double solveMs = 0;
    int pointsPerRun = 0;
    int runs = 0;
};

PaintResult measurePaint(const Settings &settings, int &failures)
{
    PaintResult r;
    Scene scene = paintScene(settings.paintSeeds);
    OutputDef every;
    every.kind = OutputDef::Kind::EveryStep;
    const auto t0 = Clock::now();
    const std::vector<SceneRun> runs = solveScene(scene, every);
    r.solveMs = msSince(t0);
    for (const SceneRun &run : runs)
        if (run.result.status != RunStatus::Ok) {
            std::cerr << "fieldlab-bench-ui: paint scene: " << scene.integrators[run.integrator].solver.method << ": "
                      << run.result.message << '\n';
            ++failures;
        }
    r.pointsPerRun = runs.empty() ? 0 : int(runs.front().trajectory.size());
    r.runs = int(runs.size());
    const std::unique_ptr<System> field = buildSystem(scene.field);
    const std::size_t seedsTotal = scene.seeds.size();
    const std::string all = fmt("%d trajectories", r.runs);

    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    const QRectF target(0, 0, image.width(), image.height());
    const SceneRenderer renderer;

    // The first `seeds` seeds of every integrator: seeds × 5 runs.
    auto inputFor = [&](std::size_t seeds, double time) {
        RenderInput input;
        input.scene = &scene;
        input.field = field.get();
        input.time = time;
        for (const SceneRun &run : runs)
            if (run.seed < seeds)
                input.runs.push_back({run.integrator, run.seed, &run.trajectory, run.result.status});
        return input;
    };
    const double budget = settings.paintBudgetMs;
    auto renderCase = [&](const std::string &name, std::size_t seeds, bool arrows, double time, bool summary) {
        scene.show.arrows = arrows;
        const RenderInput input = inputFor(seeds, time);
        PaintCase c;
        c.name = name;
        c.runs = int(input.runs.size());
        for (const RenderRun &run : input.runs)
            c.points += (long long)run.trajectory->size();
        c.arrows = arrows;
        c.summary = summary;
        c.time = timePaints(image, settings.paints, budget, [&](QPainter &p) { renderer.paint(p, target, input); });
        r.cases.push_back(c);
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    renderCase(all + ", arrows off", seedsTotal, false, nan, true);
    renderCase(all + ", arrows on", seedsTotal, true, nan, true);
    renderCase(all + ", arrows on, an animation frame (curves up to t = span/2, heads)", seedsTotal, true,
               scene.time.t1 / 2, true);
    renderCase("no trajectories, arrows off (background, axes, legend)", 0, false, nan, false);
    renderCase("no trajectories, arrows on", 0, true, nan, false);
    if (!settings.quick)
        for (std::size_t seeds : {20u, 50u, 100u})
            if (seeds < seedsTotal)
                renderCase(fmt("%zu trajectories, arrows off", seeds * 5), seeds, false, nan, false);

    // The floor: the same polylines already in pixels, stroked by QPainter alone.
    std::vector<QPolygonF> lines;
    const ViewTransform view = renderer.transform(scene, target);
    long long points = 0;
    for (const SceneRun &run : runs) {
        QPolygonF line;
        for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
            const QPointF w = SceneRenderer::worldPoint(run.trajectory, i, scene.view);
            line << view.toPixel(w.x(), w.y());
        }
        points += line.size();
        lines.push_back(line);
    }
    const QRectF plot = view.plot();
    auto reference = [&](const std::string &name, bool antialiased, double width) {
        PaintCase c;
        c.name = name;
        c.runs = int(lines.size());
        c.points = points;
        c.reference = true;
        c.time = timePaints(image, settings.paints, budget, [&](QPainter &p) {
            p.setRenderHint(QPainter::Antialiasing, antialiased);
            p.setClipRect(plot);
            for (std::size_t k = 0; k < lines.size(); ++k) {
                QPen pen(QColor(QString::fromStdString(scene.integrators[k / seedsTotal].color)), width,
                         Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
                pen.setCosmetic(width == 0);
                p.setPen(pen);
                p.drawPolyline(lines[k]);
            }
        });
        r.cases.push_back(c);
    };
    reference("QPainter alone: 2 px round-joined pen, antialiased (what the renderer asks for)", true, 2.0);
    reference("QPainter alone: 2 px pen, aliased", false, 2.0);
    reference("QPainter alone: 1 px pen, antialiased", true, 1.0);
    reference("QPainter alone: 1.5 px pen, antialiased", true, 1.5);
    return r;
}

/// The 3-D view of 1,000 trajectories (Lorenz, 200 seeds × the 5 integrators of paintScene, h = 0.01
/// for t ∈ [0, 3.14], every step: 315 points each) repainted at 1920×1080 while the camera turns 1°
/// of yaw a paint, as a drag does: whole curves, and an animation frame (curves to t = 1.57, heads).
void measurePaint3d(const Settings &settings, PaintResult &r, int &failures)
{
    Scene scene;
    scene.title = "Lorenz in 3-D, " + std::to_string(settings.paintSeeds) + " seeds, 5 integrators";
    ExpressionDef lorenz;
    lorenz.variables = {"x", "y", "z"};
    lorenz.rhs = {"10*(y - x)", "x*(28 - z) - y", "x*y - 8/3*z"};
    scene.field = lorenz;
    scene.view.view3d = View3dDef{};
    scene.time = {0, 3.14, 0.02};
    for (int k = 0; k < settings.paintSeeds; ++k)
        scene.seeds.push_back({-10 + 0.1 * (k % 20), -10 + 0.1 * (k / 20), 25});
    for (const char *method : {"euler", "midpoint", "rk4", "implicit-euler", "implicit-midpoint"})
        scene.integrators.push_back(fixedStep(method, 0.01));
    scene.show.exact = false;
    OutputDef every;
    every.kind = OutputDef::Kind::EveryStep;
    const std::vector<SceneRun> runs = solveScene(scene, every);
    for (const SceneRun &run : runs)
        if (run.result.status != RunStatus::Ok) {
            std::cerr << "fieldlab-bench-ui: 3-D scene: " << scene.integrators[run.integrator].solver.method << ": "
                      << run.result.message << '\n';
            ++failures;
        }
    QImage image(kCanvasWidth, kCanvasHeight, QImage::Format_ARGB32_Premultiplied);
    const QRectF target(0, 0, image.width(), image.height());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Antialiased (the picture after the drag, and the exports), then the canvas's draft while
    // it turns (aliased curves), whole and at an animation frame.
    for (const auto &[time, draft] : {std::pair{nan, false}, std::pair{nan, true}, std::pair{scene.time.t1 / 2, true}}) {
        RenderStyle style;
        style.draft = draft;
        const SceneRenderer renderer(style);
        RenderInput input;
        input.scene = &scene;
        input.time = time;
        for (const SceneRun &run : runs)
            input.runs.push_back({run.integrator, run.seed, &run.trajectory, run.result.status});
        // The box the curves are drawn in, scanned once as the window's engine and renderInput()
        // do (it depends on the runs and the axes, not on the camera): a turn does not scan again.
        input.box3d = SceneRenderer::scanBox3d(input);
        PaintCase c;
        c.name = fmt("the 3-D view (view.3d) of %zu Lorenz trajectories, turning 1° a paint%s%s", input.runs.size(),
                     draft ? ", draft (the canvas during a drag: curves aliased)" : ", antialiased (after the drag, exports)",
                     std::isnan(time) ? "" : ", an animation frame (curves up to t = span/2, heads)");
        c.runs = int(input.runs.size());
        for (const RenderRun &run : input.runs)
            c.points += (long long)run.trajectory->size();
        c.summary = true;
        c.target = kRotateFrameMs;
        // At least 30 turns: the median over a twelfth of a revolution or more.
        c.time = timePaints(image, std::max(settings.paints, 30), settings.paintBudgetMs, [&](QPainter &p) {
            scene.view.view3d = rotated(*scene.view.view3d, 1.0, 0.0);
            renderer.paint(p, target, input);
        });
        r.cases.push_back(c);
    }
}

/// The same trajectories in a shown window: its engine computes the paint scene, the canvas is
/// 1920×1080, and canvas->repaint() is timed (its paintEvent) with nothing changed, after the
/// animation time moved, after a layer was shown and after it was hidden (the exact curves) and after the view
/// was zoomed (in and out): what a frame of a drag, a hover or an animation costs on screen.
void measureCanvasPaints(const Settings &settings, PaintResult &r, int &failures)
{
    MainWindow window;
    if (!resizeCanvas(window)) {
        std::cerr << "fieldlab-bench-ui: the canvas could not be made " << kCanvasWidth << "×" << kCanvasHeight << '\n';
        ++failures;
    }
    ComputeEngine *engine = window.engine();
    CanvasWidget *canvas = window.canvas();
    Scene scene = paintScene(settings.paintSeeds);
    for (const bool arrows : {false, true}) {
        scene.show.arrows = arrows;
        window.setScene(scene);
        if (!waitFor(engine, [&] { return allComplete(*engine, window.scene()); })) {
            std::cerr << "fieldlab-bench-ui: the window's paint scene did not finish\n";
            ++failures;
            return;
        }
        drainEvents();
        int runs = 0;
        long long points = 0;
        for (const auto &[key, outcome] : engine->outcomes()) {
            ++runs;
            points += (long long)outcome->trajectory.size();
        }
        PaintProbe probe(canvas);
        const std::string all = fmt("%d trajectories, arrows %s", runs, arrows ? "on" : "off");
        // change(k) makes the k-th change and says whether its repaint is one of the case's (a case
        // of one direction of a toggle times every other repaint).
        auto timed = [&](const std::string &name, double target, const std::function<bool(int)> &change) {
            std::vector<double> times;
            double spent = 0;
            for (int k = 0; times.size() < std::size_t(std::max(3, settings.paints)); ++k) {
                const bool counted = change(k);
                canvas->repaint();
                if (k == 0 || !counted)
                    continue;
                times.push_back(probe.lastMs);
                spent += probe.lastMs;
                if (spent >= settings.paintBudgetMs && times.size() >= 3)
                    break;
            }
            drainEvents();
            PaintCase c;
            c.name = "canvas (window, paintEvent): " + all + ", " + name;
            c.runs = runs;
            c.points = points;
            c.arrows = arrows;
            c.summary = true;
            c.window = true;
            c.target = target;
            c.time = summarise(times);
            r.cases.push_back(c);
        };
        timed("a repaint with nothing changed", kFrameMs, [](int) { return true; });
        const double t1 = scene.time.t1;
        timed("after the animation time moved", kFullRedrawMs, [&](int k) {
            canvas->setTime(t1 * (k % 2 == 0 ? 0.4 : 0.6));
            return true;
        });
        canvas->setTime(std::numeric_limits<double>::quiet_NaN());
        // Shown and hidden apart: showing 200 exact curves costs what hiding them does not, and a
        // median over the two alternating would hide the dearer.
        for (const bool shown : {true, false})
            timed(shown ? "after a layer was shown (exact curves)" : "after a layer was hidden (exact curves)",
                  kFullRedrawMs, [&](int k) {
                      window.document()->setShowFlag(&ShowDef::exact, k % 2 == 0 ? !shown : shown);
                      return k % 2 == 1;
                  });
        window.document()->setShowFlag(&ShowDef::exact, false);
        const ViewDef view = window.scene().view;
        timed("after the view was zoomed", kFullRedrawMs, [&](int k) {
            ViewDef zoomed = view;
            const double f = k % 2 == 0 ? 0.9 : 1.0;
            zoomed.x = {view.x[0] * f, view.x[1] * f};
            zoomed.y = {view.y[0] * f, view.y[1] * f};
            window.changeView(zoomed);
            return true;
        });
        engine->cancelAll();
        engine->waitForIdle();
        drainEvents();
    }
}

// ---- Output -------------------------------------------------------------------------------------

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

std::string loadAverage()
{
    std::ifstream in("/proc/loadavg");
    double one = 0;
    return in >> one ? fmt("%.1f", one) : std::string("unknown");
}

std::string verdict(double value, double target)
{
    if (!std::isfinite(value))
        return "not measured";
    return value <= target ? fmt("**met** (%.0f %% of it)", 100 * value / target)
                           : fmt("**not met** (%.1f× over)", value / target);
}

void csvRow(const std::string &section, const std::string &name, const std::string &quantity, double value,
            const std::string &unit)
{
    auto quoted = [](const std::string &s) {
        if (s.find_first_of(",\"") == std::string::npos)
            return s;
        std::string out = "\"";
        for (char c : s)
            out += c == '"' ? std::string("\"\"") : std::string(1, c);
        return out + "\"";
    };
    std::cout << section << ',' << quoted(name) << ',' << quantity << ',' << fmt("%.6g", value) << ',' << unit << '\n';
}

void csvSummary(const std::string &section, const std::string &name, const std::string &quantity, const Summary &s)
{
    csvRow(section, name, quantity + "_median", s.median, "ms");
    csvRow(section, name, quantity + "_min", s.min, "ms");
    csvRow(section, name, quantity + "_max", s.max, "ms");
}

std::string moveName(const MoveResult &m)
{
    return m.scene + (m.unhooked ? " (diagnosis: progress bar disconnected)" : "");
}

void printCsv(const std::vector<MoveResult> &moves, const RecomputeResult &rc, const PaintResult &paint)
{
    std::cout << "section,case,quantity,value,unit\n";
    for (const MoveResult &m : moves) {
        const std::string name = moveName(m);
        csvSummary("seed-move", name, "call", m.call);
        csvSummary("seed-move", name, "delivered", m.delivered);
        csvSummary("seed-move", name, "paint_event", m.paintEvent);
        csvSummary("seed-move", name, "repaint", m.repaint);
        csvSummary("seed-move", name, "sum", m.sum);
        csvRow("seed-move", name, "sum_p90", m.sum.p90, "ms");
        csvRow("seed-move", name, "intermediate_paints", m.intermediatePaints, "per move");
        csvRow("seed-move", name, "delivery_ui", m.deliveryUiMs, "ms per move");
        csvRow("seed-move", name, "paints_inside_deliveries", m.paintsInDeliveries, "per move");
        csvRow("seed-move", name, "moves", m.sum.n, "count");
        csvRow("seed-move", name, "integrators", m.integrators, "count");
        csvRow("seed-move", name, "canvas_width", m.canvasWidth, "px");
        csvRow("seed-move", name, "canvas_height", m.canvasHeight, "px");
        for (const auto &[part, t] : m.breakdown)
            csvSummary("canvas-picture", m.scene + ": " + part, "paint", t);
        for (const auto &[call, t, paintsPerCall] : m.slotCalls) {
            csvSummary("delivery-slot", m.scene + ": " + call, "call", t);
            csvRow("delivery-slot", m.scene + ": " + call, "canvas_paints_per_call", paintsPerCall, "count");
        }
    }
    csvSummary("recompute", "engine", "wall", rc.engineWall);
    csvSummary("recompute", "engine", "set_scene_call", rc.engineCall);
    csvSummary("recompute", "engine", "delivery_ui", rc.engineUi);
    csvSummary("recompute", "engine", "cpu", rc.engineCpu);
    csvRow("recompute", "engine", "runs", rc.runs, "count");
    csvRow("recompute", "engine", "samples", double(rc.samples), "count");
    csvRow("recompute", "engine", "pool_threads", rc.poolThreads, "count");
    csvRow("recompute", "engine", "set_scene_call_per_job", 1e3 * rc.engineCall.median / rc.runs, "us");
    csvRow("recompute", "engine 25 seeds", "set_scene_call_per_job", rc.callPerJobSmallUs, "us");
    csvRow("recompute", "engine", "one_thread_wall", rc.oneThreadMs, "ms");
    for (const auto &[method, work] : rc.workPerIntegrator)
        csvRow("recompute", method, "work", work, "ms");
    for (const WindowRecompute &w : rc.window) {
        csvRow("recompute", w.name, "wall", w.wallMs, "ms");
        csvRow("recompute", w.name, "set_scene_call", w.callMs, "ms");
        csvRow("recompute", w.name, "delivery_ui", w.uiMs, "ms");
        csvRow("recompute", w.name, "delivery_ui_max", w.uiMaxMs, "ms");
        csvRow("recompute", w.name, "paints", w.paints, "count");
        csvRow("recompute", w.name, "paints_inside_deliveries", w.paintsInside, "count");
        csvRow("recompute", w.name, "paint_time", w.paintMs, "ms");
        csvRow("recompute", w.name, "runs", w.runs, "count");
        csvRow("recompute", w.name, "stopped_at_cap", w.stopped ? 1 : 0, "bool");
        if (w.stopped)
            csvRow("recompute", w.name, "delivered_when_stopped", w.delivered, "count");
    }
    csvRow("recompute", "window with exact curves", "set_scene_call", rc.exactCallMs, "ms");
    for (const PaintCase &c : paint.cases) {
        const char *section = c.reference ? "paint-reference" : "paint";
        csvSummary(section, c.name, "paint", c.time);
        csvRow(section, c.name, "repeats", c.time.n, "count");
        csvRow(section, c.name, "runs", c.runs, "count");
        csvRow(section, c.name, "points", double(c.points), "count");
    }
}

// ---- The interactive targets (--check-targets) -------------------------------------------------

/// One interactive target of the issues, with what was measured against it.
struct Target {
    std::string issue; ///< "18", "20", "21"
    std::string what;
    double bound = NAN;  ///< ms
    double value = NAN;  ///< ms; NaN: not measured
    bool atLeast = false; ///< value is a lower bound (a run stopped at its cap)
    std::string note;    ///< what the row adds (the speed-up over one core)
    const char *section = nullptr; ///< the section that measures it (kSections)
};

enum class Verdict { Met, Missed, NotMeasured };

Verdict judge(const Settings &settings, const Target &t)
{
    if (settings.quick || !std::isfinite(t.value))
        return Verdict::NotMeasured; // --quick measures smaller cases than the targets'
    return t.value <= t.bound && !t.atLeast ? Verdict::Met : Verdict::Missed;
}

struct TargetCounts {
    int met = 0, missed = 0, unmeasured = 0;
};

/// Every target, measured or not, in one table (--check-targets, and the full report's summary).
TargetCounts printTargetRows(const Settings &settings, const std::vector<Target> &targets)
{
    TargetCounts n;
    std::cout << "| issue | target | measured | bound | verdict |\n|---|---|---:|---:|---|\n";
    for (const Target &t : targets) {
        const Verdict v = judge(settings, t);
        (v == Verdict::Met ? n.met : v == Verdict::Missed ? n.missed : n.unmeasured) += 1;
        const std::string measured = std::isfinite(t.value) ? (t.atLeast ? "> " : "") + ms(t.value) + " ms" : "—";
        std::cout << "| " << t.issue << " | " << t.what << (t.note.empty() ? "" : " (" + t.note + ")") << " | " << measured
                  << " | ≤ " << ms(t.bound) << " ms | "
                  << (v == Verdict::Met ? "met" : v == Verdict::Missed ? "**missed**" : "not measured") << " |\n";
    }
    return n;
}

/// --check-targets: the targets' table; returns the exit status (1: one missed; else 3: one not
/// measured; else 0).
int printTargets(const Settings &settings, const std::vector<Target> &targets)
{
    std::cout << "# fieldlab-bench-ui --check-targets\n\n- load average " << loadAverage() << " at the end; build "
              << FIELDLAB_BENCH_BUILD_TYPE << "; " << QThread::idealThreadCount() << " threads"
              << (settings.quick ? "; --quick: smaller cases than the targets', none judged" : "") << "\n\n";
    const TargetCounts n = printTargetRows(settings, targets);
    std::cout << "\n" << n.met << " met, " << n.missed << " missed, " << n.unmeasured << " not measured, of "
              << targets.size() << " targets\n";
    return n.missed > 0 ? 1 : n.unmeasured > 0 ? 3 : 0;
}

const PaintCase *findCase(const PaintResult &paint, const std::string &prefix)
{
    for (const PaintCase &c : paint.cases)
        if (c.name.rfind(prefix, 0) == 0)
            return &c;
    return nullptr;
}

void printTable(const Settings &settings, const std::vector<Target> &targets, const std::vector<MoveResult> &moves,
                const RecomputeResult &rc, const PaintResult &paint, const std::vector<ReferenceCalls> &references,
                double totalSeconds)
{
    std::cout << "# fieldlab-bench-ui\n\n";
    std::cout << "- machine: " << cpuName() << ", " << sysconf(_SC_NPROCESSORS_ONLN) << " cores, load average "
              << loadAverage() << " at the end; build " << FIELDLAB_BENCH_BUILD_TYPE << ", Qt " << qVersion()
              << ", platform " << QGuiApplication::platformName().toStdString() << "; the engine's pool has "
              << QThread::idealThreadCount() << " threads\n";
    std::cout << "- " << (settings.quick ? "**--quick: rough figures, smaller cases**; " : "") << settings.moves
              << " seed moves; " << settings.recomputes << " engine recomputes, one in the window; up to "
              << settings.paints << " paints per case; each after a warm-up; medians; total " << fmt("%.1f", totalSeconds)
              << " s\n\n";

    std::cout << "## Summary: the interactive targets (issues 18, 20, 21; --check-targets)\n\n";
    printTargetRows(settings, targets);
    std::cout << '\n';

    if (!moves.empty()) {
        const MoveResult &m = moves.front();
        std::cout << "## 1. A seed moved → the repaint that shows its new trajectories\n\n";
        std::cout << "A drag of seed 0 by mouse events sent to the canvas (a press on the seed, then moves with the button "
                     "held: the canvas calls MainWindow::moveSeed and draws the seed highlighted), p stepping along the circle about the origin "
                     "through the seed, the engine idle before each move. *delivered*: from the call to the last of "
                     "the seed's runFinished, the event loop running as in the app; *paintEvent*: the canvas's "
                     "paintEvent in a canvas->repaint() forced right after (*repaint()*: that whole call).\n\n";
        std::cout << "| scene | integrators × seeds | canvas | moveSeed() call | delivered | paintEvent | repaint() | "
                     "**delivered + paintEvent** | p90 | max | canvas paints before the last delivery (inside "
                     "deliveries) | UI time in deliveries |\n";
        std::cout << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        for (const MoveResult &mv : moves)
            std::cout << "| " << moveName(mv) << " | " << mv.integrators << " × " << mv.seeds << " | " << mv.canvasWidth
                      << "×" << mv.canvasHeight << " | " << ms(mv.call.median) << " | " << ms(mv.delivered.median) << " | "
                      << ms(mv.paintEvent.median) << " | " << ms(mv.repaint.median) << " | **" << ms(mv.sum.median)
                      << "** | " << ms(mv.sum.p90) << " | " << ms(mv.sum.max) << " | " << fmt("%.1f", mv.intermediatePaints)
                      << " (" << fmt("%.1f", mv.paintsInDeliveries) << ") | " << ms(mv.deliveryUiMs) << " |\n";
        std::cout << "\nms, medians over the moves (" << m.sum.n << " on the target scene). The first row is the "
                     "target (10 seeds × 6 integrators); the second the default scene as it is; the third, for "
                     "comparison, a scene without a closed-form solution (each move also starts its dashed reference "
                     "curve's solve, in the pool). The last repeats the second with the window's progress bar "
                     "disconnected from the engine, to show what it costs; the app never runs like that. *UI time in deliveries*: the UI thread inside the engine's queued deliveries (deliver() "
                     "and every slot it signals), per move.\n\n";
        for (const MoveResult &mv : moves) {
            if (mv.breakdown.empty())
                continue;
            std::cout << "What the picture of " << mv.scene << " costs: SceneRenderer::paint into a " << mv.canvasWidth << "×"
                      << mv.canvasHeight << " QImage after the moves, parts left out (ms)\n\n"
                      << "| picture | median | min | max |\n|---|---:|---:|---:|\n";
            for (const auto &[name, t] : mv.breakdown)
                std::cout << "| " << name << " | " << ms(t.median) << " | " << ms(t.min) << " | " << ms(t.max) << " |\n";
            std::cout << '\n';
            if (mv.slotCalls.empty())
                continue;
            std::cout << "What a delivery's slots cost on " << mv.scene << ", each called alone on the window (ms)\n\n"
                      << "| call | median | min | max | canvas paints per call |\n|---|---:|---:|---:|---:|\n";
            for (const auto &[name, t, paintsPerCall] : mv.slotCalls)
                std::cout << "| " << name << " | " << ms(t.median) << " | " << ms(t.min) << " | " << ms(t.max) << " | "
                          << fmt("%.2f", paintsPerCall) << " |\n";
            std::cout << '\n';
        }
    }

    if (rc.engineWall.n > 0 || !rc.window.empty()) {
        std::cout << "## 2. Full recompute: 100 seeds × 6 integrators\n\n";
        std::cout << "Van der Pol μ = 1, t ∈ [0, 20], a 10 × 10 grid of seeds over [−3.6, 3.6]²; euler, midpoint, rk4, "
                     "implicit-euler, implicit-midpoint at h = 0.05 and dopri5 adaptive (mixed tolerance 1e-6); the "
                     "engine's display output (every step, and the frames inside longer steps): "
                  << rc.runs << " runs, " << rc.samples << " samples; exact curves off.\n\n";
        std::cout << "| variant | runs | wall: setScene → allFinished | setScene() call (UI thread blocked) | UI time in "
                     "deliveries | longest delivery | canvas paints during (inside deliveries) | their paint time |\n";
        std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
        if (rc.engineWall.n > 0)
            std::cout << "| ComputeEngine alone (median of " << rc.engineWall.n << "; min " << ms(rc.engineWall.min) << ", max "
                  << ms(rc.engineWall.max) << ") | " << rc.runs << " | " << ms(rc.engineWall.median) << " | "
                  << ms(rc.engineCall.median) << " | " << ms(rc.engineUi.median) << " | " << ms(rc.engineUiMaxMs)
                  << " | — | — |\n";
        for (const WindowRecompute &w : rc.window)
            std::cout << "| " << w.name << " (MainWindow::setScene, once) | " << w.runs << " | "
                      << (w.stopped ? fmt("> %.0f (stopped: %d runs delivered)", w.wallMs, w.delivered) : ms(w.wallMs)) << " | "
                      << ms(w.callMs) << " | " << ms(w.uiMs) << " | " << ms(w.uiMaxMs) << " | " << w.paints << " ("
                      << w.paintsInside << ") | "
                      << ms(w.paintMs) << " (last, forced after allFinished: " << ms(w.finalPaintMs) << ") |\n";
        std::cout << "\nms. *UI time in deliveries*: the UI thread inside the engine's queued deliveries (deliver() and "
                     "every slot connected to its signals, the panels' included), summed over the recompute.\n\n";
        std::cout << "- CPU time of the process during an engine recompute: " << ms(rc.engineCpu.median) << " ms, i.e. "
                  << fmt("%.2f", rc.engineCpu.median / rc.engineWall.median) << " cores busy on average\n";
        std::cout << "- the setScene() call queues one job per run: " << fmt("%.1f", 1e3 * rc.engineCall.median / rc.runs)
                  << " µs per job with 100 seeds, " << fmt("%.1f", rc.callPerJobSmallUs)
                  << " µs with 25 (the call also frees the previous recompute's runs)\n";
        std::cout << "- the same recompute by an engine of one worker thread: " << ms(rc.oneThreadMs)
                  << " ms, so the engine's " << rc.poolThreads << " threads give " << fmt("%.2f", rc.oneThreadMs / rc.engineWall.median)
                  << "×\n";
        std::cout << "- MainWindow::setScene() with the exact curves shown (the reference solves now run in the pool, "
                  << (rc.window.empty() ? 0 : rc.window.front().runs / 6) << " seeds): " << ms(rc.exactCallMs)
                  << " ms in the call, on the UI thread\n";
        std::cout << "- work per integrator (Σ of its runs' wall time, RunStats, warm-up recompute): ";
        for (std::size_t i = 0; i < rc.workPerIntegrator.size(); ++i)
            std::cout << (i > 0 ? ", " : "") << rc.workPerIntegrator[i].first << " " << ms(rc.workPerIntegrator[i].second)
                      << " ms";
        std::cout << "\n\n";
    }

    if (!references.empty()) {
        std::cout << "## 4. Reference solves (stiff scenes: tight solves, no closed form)\n\n";
        std::cout << "| scene | openScene() call | openScene() → every run and reference in | moveSeed() call, median (max) | "
                     "longest delivery |\n|---|---:|---:|---:|---:|\n";
        for (const ReferenceCalls &row : references)
            std::cout << "| " << row.scene << " | " << ms(row.openMs) << " | " << ms(row.settleMs) << " | " << ms(row.moveCall.median)
                      << " (" << ms(row.moveCall.max) << ") | " << ms(row.longestDeliveryMs) << " |\n";
        std::cout << "\nms; the calls block the UI thread, the settling time is the pool's.\n\n";
    }
    if (!paint.cases.empty()) {
        std::cout << "## 3. Painting trajectories at 1920×1080\n\n";
        std::cout << "SceneRenderer::paint into a 1920×1080 QImage (ARGB32 premultiplied), default style (2 px "
                     "antialiased curves); rotation field, "
                  << paint.runs / 5 << " seeds × 5 fixed-step integrators at h = 0.02 over one period, every step: "
                  << paint.pointsPerRun << " points per run (solved once, " << ms(paint.solveMs)
                  << " ms). Below the renderer's rows, the same polylines already in pixels stroked by QPainter alone.\n\n";
        std::cout << "| case | runs | points | median | min | max | paints | µs per run | verdict |\n"
                     "|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
        const PaintCase *base = findCase(paint, "no trajectories, arrows off");
        const PaintCase *baseArrows = findCase(paint, "no trajectories, arrows on");
        for (const PaintCase &c : paint.cases) {
            const PaintCase *under = c.reference ? nullptr : c.arrows ? baseArrows : base;
            const double perRun = c.runs > 0 && !c.window ? 1e3 * (c.time.median - (under != nullptr ? under->time.median : 0)) / c.runs : NAN;
            std::cout << "| " << c.name << " | " << c.runs << " | " << c.points << " | " << ms(c.time.median) << " | "
                      << ms(c.time.min) << " | " << ms(c.time.max) << " | " << c.time.n << " | "
                      << (std::isfinite(perRun) ? fmt("%.1f", perRun) : "—") << " | "
                      << (c.summary ? verdict(c.time.median, c.target) + " against " + ms(c.target) + " ms" : "—") << " |\n";
        }
        std::cout << "\nms. *µs per run*: the renderer's rows less the same picture without trajectories. *verdict*: "
                     "against one frame (16.7 ms, assumed: a drag or an animation repaints every frame), a full "
                     "redraw (50 ms, the issue's) or 30 frames a second while the 3-D view turns (issue 20).\n";
    }
}

// ---- 5. Flow mode ------------------------------------------------------------------------------

struct FlowCase {
    int tracers = 0;
    double target = 0;                 ///< ms a frame (the issue: 33 for 20,000, 100 for 100,000)
    Summary advance, advanceOne, paint, frame; ///< ms: all cores, one core, SceneRenderer::paint, both
    Summary flowImage, bare; ///< ms: paintFlows alone (the flow's image drawn), paint without the flow
};

/// Frames of flow mode: each one RK4 step of every tracer (h = 0.01 on the rotation, lifetime 5),
/// then the picture at 1920×1080 (arrows off, the default style), after 20 warm-up steps (trails full).
std::vector<FlowCase> measureFlow(const Settings &settings)
{
    std::vector<FlowCase> cases;
    Scene scene = defaultScene();
    scene.integrators.clear();
    scene.seeds.clear();
    scene.show.arrows = false;
    scene.show.exact = false;
    const std::unique_ptr<System> field = buildSystem(scene.field);
    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    const QRectF target(0, 0, image.width(), image.height());
    const SceneRenderer renderer;
    for (const auto &[tracers, goal] : {std::pair{5000, 33.0}, std::pair{20000, 33.0}, std::pair{100000, 100.0}}) {
        FlowSetup setup;
        setup.tracers = tracers;
        setup.h = 0.01;
        setup.rect = {scene.view.x[0], scene.view.x[1], scene.view.y[0], scene.view.y[1]};
        TracerFlow flow(*field, setup), single(*field, setup);
        flow.advance(20);
        single.advance(20, 1);
        RenderInput input;
        input.scene = &scene;
        input.flows = {&flow};
        std::vector<double> advance, one, paint, frame, imageOnly, bare;
        RenderInput without = input;
        without.flows.clear();
        const ViewTransform view = ViewTransform::ofScene(scene, renderer.plotRect(target));
        for (int k = 0; k < settings.flowFrames; ++k) {
            const auto start = Clock::now();
            flow.advance(1);
            const double a = msSince(start);
            image.fill(Qt::white);
            const auto painted = Clock::now();
            {
                QPainter p(&image);
                renderer.paint(p, target, input);
            }
            const double b = msSince(painted);
            const auto alone = Clock::now();
            single.advance(1, 1);
            one.push_back(msSince(alone));
            advance.push_back(a);
            paint.push_back(b);
            frame.push_back(a + b);
            {
                QPainter p(&image);
                const auto start2 = Clock::now();
                paintFlows(p, view, input.flows, renderer.style().scale);
                imageOnly.push_back(msSince(start2));
                const auto start3 = Clock::now();
                renderer.paint(p, target, without);
                bare.push_back(msSince(start3));
            }
        }
        cases.push_back({tracers, goal, summarise(advance), summarise(one), summarise(paint), summarise(frame),
                         summarise(imageOnly), summarise(bare)});
    }
    return cases;
}

void printFlow(const std::vector<FlowCase> &cases)
{
    std::cout << "## 5. Flow mode: tracers advected and painted at 1920×1080\n\n";
    std::cout << "Rotation field, RK4 at h = 0.01 (the preset's compiled step), one step per tracer a frame, "
                 "lifetime 5, trails of "
              << kFlowTrail << " points; the advance on " << std::max(1u, std::thread::hardware_concurrency())
              << " threads (one chunk each) and, for the ratio, on one; then SceneRenderer::paint of the whole "
                 "frame (axes, grid, the flow's image). Load average "
              << loadAverage() << ".\n\n";
    std::cout << "| tracers | advance (all cores) | advance (1 core) | speed-up | paint | of which the tracers "
                 "(paintFlows) | paint without the flow | **advance + paint** | p90 | target | verdict |\n"
                 "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (const FlowCase &c : cases)
        std::cout << "| " << c.tracers << " | " << ms(c.advance.median) << " | " << ms(c.advanceOne.median) << " | "
                  << fmt("%.2f", c.advanceOne.median / c.advance.median) << "× | " << ms(c.paint.median) << " | "
                  << ms(c.flowImage.median) << " | " << ms(c.bare.median) << " | **"
                  << ms(c.frame.median) << "** | " << ms(c.frame.p90) << " | ≤ " << ms(c.target) << " ms | "
                  << verdict(c.frame.median, c.target) << " |\n";
    std::cout << "\nms, medians of " << (cases.empty() ? 0 : cases.front().frame.n) << " frames.\n\n";
}

/// Every interactive target, with what its section measured; a section in which something did not
/// work (failed) measured none of its targets.
std::vector<Target> interactiveTargets(const std::vector<MoveResult> &moves, const RecomputeResult &rc,
                                       const PaintResult &paint, const std::vector<ReferenceCalls> &references,
                                       const std::vector<FlowCase> &flow, const std::set<std::string> &failed)
{
    std::vector<Target> targets;
    auto add = [&](const char *section, Target t) {
        t.section = section;
        if (failed.count(section) > 0) {
            t.value = NAN;
            t.note = "something did not work in --only " + std::string(section) + ": see the messages";
        }
        targets.push_back(std::move(t));
    };
    // Issue 18.
    {
        Target t{"18", "seed drag → the repaint that shows it, 10 seeds × 6 integrators at 1920×1080", kMoveTargetMs};
        if (!moves.empty() && moves.front().ok)
            t.value = moves.front().sum.median;
        add(kSectionMoves, t);
    }
    const char *const changes[] = {"a repaint with nothing changed", "after the animation time moved",
                                   "after a layer was shown (exact curves)", "after a layer was hidden (exact curves)",
                                   "after the view was zoomed"};
    for (const bool arrows : {false, true})
        for (const char *change : changes) {
            const bool nothing = change == changes[0];
            Target t{"18",
                     fmt("1,000 trajectories in the window, arrows %s: %s", arrows ? "on" : "off",
                         nothing ? "a repaint with nothing changed" : (std::string("a full redraw ") + change).c_str()),
                     nothing ? kFrameMs : kFullRedrawMs};
            const std::string suffix = std::string(", ") + change;
            for (const PaintCase &c : paint.cases)
                if (c.window && c.arrows == arrows && c.name.size() >= suffix.size() &&
                    c.name.compare(c.name.size() - suffix.size(), suffix.size(), suffix) == 0)
                    t.value = c.time.median;
            add(kSectionCanvas, t);
        }
    // A recompute of wallMs against the same engine on one worker thread (empty: either unmeasured).
    const auto againstOneThread = [&rc](double wallMs, const char *ratio) {
        return std::isfinite(rc.oneThreadMs) && std::isfinite(wallMs)
                   ? fmt(ratio, rc.oneThreadMs / wallMs) + ": the same engine on one worker thread takes " +
                         ms(rc.oneThreadMs) + " ms"
                   : std::string();
    };
    const double engineMs = rc.engineWall.n > 0 ? rc.engineWall.median : NAN;
    add(kSectionEngine, {"18", "100 seeds × 6 integrators recomputed, the engine (setScene → allFinished)", 40.0,
                         engineMs, false, againstOneThread(engineMs, "speed-up over one core %.2f×")});
    {
        Target t{"18", "the same through the shown window (setScene → allFinished + the repaint that shows them)",
                 kInstantMs};
        if (!rc.window.empty() && rc.window.front().runs == 600) {
            const WindowRecompute &w = rc.window.front();
            t.value = w.wallMs + w.finalPaintMs; // a repaint that did not paint leaves it unmeasured
            t.atLeast = w.stopped;
            // Not a speed-up: the window's deliveries and paints are not in the one-thread engine's time.
            t.note = againstOneThread(t.value, "%.2f× as fast as the engine alone on one worker thread");
        }
        add(kSectionWindow, t);
    }
    for (const char *scene : kStiffScenes) {
        Target t{"18", fmt("reference solves off the UI thread (%s): the moveSeed() call", scene), kFrameMs};
        for (const ReferenceCalls &row : references)
            if (row.scene == scene)
                t.value = row.moveCall.median;
        add(kSectionReferences, t);
    }
    // Issue 20: the 3-D view rotating.
    for (const auto &[style, frame] : {std::pair{"antialiased", false}, std::pair{"draft", false}, std::pair{"draft", true}}) {
        Target t{"20",
                 fmt("the 3-D view of 1,000 Lorenz trajectories turning, %s%s", style, frame ? ", an animation frame" : ""),
                 kRotateFrameMs};
        for (const PaintCase &c : paint.cases)
            if (c.target == kRotateFrameMs && c.name.find(style) != std::string::npos &&
                (c.name.find("animation frame") != std::string::npos) == frame)
                t.value = c.time.median;
        add(kSection3d, t);
    }
    // Issue 21: flow mode's frames.
    for (const auto &[tracers, bound] : {std::pair{20000, 33.0}, std::pair{100000, 100.0}}) {
        Target t{"21", fmt("flow mode, %d tracers: a frame (advance + paint)", tracers), bound};
        for (const FlowCase &c : flow)
            if (c.tracers == tracers)
                t.value = c.frame.median;
        add(kSectionFlow, t);
    }
    return targets;
}

/// The offscreen platform's chatter (a dock's size hints, no XDG runtime directory) is dropped;
/// everything else goes to stderr as usual.
void quietMessages(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (message.contains(QLatin1String("propagateSizeHints")) || message.contains(QLatin1String("XDG_RUNTIME_DIR")))
        return;
    std::cerr << qFormatLogMessage(type, context, message).toStdString() << '\n';
}

} // namespace

int main(int argc, char **argv)
{
    Settings settings;
    if (!parseArgs(argc, argv, settings))
        return 2;
    qputenv("QT_QPA_PLATFORM", "offscreen");
    qInstallMessageHandler(quietMessages);
    QApplication app(argc, argv);
    const auto wallStart = Clock::now();
    const bool progress = !settings.csv && isatty(STDERR_FILENO) != 0;
    int failures = 0;

    std::vector<MoveResult> moves;
    RecomputeResult recompute = recomputeCase();
    PaintResult paint;
    std::vector<ReferenceCalls> references;
    std::vector<FlowCase> flow;
    try {
        if (settings.only.size() == 1 && settings.wants(kSectionFlow) && !settings.checkTargets) {
            printFlow(measureFlow(settings));
            return 0;
        }
        const auto chosen = std::count_if(std::begin(kSections), std::end(kSections),
                                          [&](const char *name) { return settings.wants(name); });
        int step = 0;
        std::set<std::string> failed; ///< sections in which something did not work: their targets are not measured
        // The sections --only chose, in kSections' order, each with its progress line.
        auto run = [&](const char *name, const std::function<void()> &measure) {
            if (!settings.wants(name))
                return;
            if (progress)
                std::cerr << "\r" << ++step << "/" << chosen << " " << name << " …          " << std::flush;
            const int before = failures;
            measure();
            if (failures > before)
                failed.insert(name);
        };
        run(kSectionMoves, [&] {
            moves.push_back(measureMoves(QString::fromLatin1(kDefaultScene), settings.moves, false, failures, tenSeedsSixIntegrators));
            moves.push_back(measureMoves(QString::fromLatin1(kDefaultScene), settings.moves, false, failures));
            moves.push_back(measureMoves(QString::fromLatin1(kComparisonScene), std::max(3, settings.moves / 2), false, failures));
            moves.push_back(measureMoves(QString::fromLatin1(kDefaultScene), settings.moves, true, failures));
        });
        run(kSectionEngine, [&] { measureEngineRecompute(settings, recompute, failures); });
        run(kSectionWindow, [&] { measureWindowRecompute(settings, recompute, failures); });
        run(kSectionPaint, [&] { paint = measurePaint(settings, failures); });
        run(kSectionCanvas, [&] { measureCanvasPaints(settings, paint, failures); });
        run(kSection3d, [&] { measurePaint3d(settings, paint, failures); });
        run(kSectionReferences, [&] { references = measureReferenceCalls(std::max(3, settings.moves / 5), failures); });
        run(kSectionFlow, [&] { flow = measureFlow(settings); });
        if (progress)
            std::cerr << "\r                              \r" << std::flush;
        const double seconds = msSince(wallStart) / 1e3;
        const std::vector<Target> targets = interactiveTargets(moves, recompute, paint, references, flow, failed);
        if (settings.checkTargets) {
            const int status = printTargets(settings, targets);
            return failures > 0 ? 1 : status;
        }
        if (settings.csv) {
            printCsv(moves, recompute, paint);
        } else {
            printTable(settings, targets, moves, recompute, paint, references, seconds);
            if (!flow.empty())
                printFlow(flow);
        }
    } catch (const std::exception &e) {
        std::cerr << "fieldlab-bench-ui: " << e.what() << '\n';
        return 1;
    }
    return failures > 0 ? 1 : 0;
}
