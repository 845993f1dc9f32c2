#include "arguments.h"
#include "commands.h"
#include "offscreen_application.h"

#include "render/animation_export.h"
#include "render/scene_export.h"
#include "fieldlab/scene_solution.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/tracer_flow.h"

#include "fieldlab/output_file.h"

#include <cmath>
#include <memory>
#include <optional>
#include <ostream>

namespace fieldlab::cli {

namespace {

QSize parseSize(const std::string &text)
{
    const auto x = text.find('x');
    if (x == std::string::npos)
        throw UsageError("--size: expected WIDTHxHEIGHT, e.g. 1600x1000, got '" + text + "'");
    const double w = parseNumber("size", text.substr(0, x)), h = parseNumber("size", text.substr(x + 1));
    if (w != std::floor(w) || h != std::floor(h) || w < 16 || h < 16 || w > 16384 || h > 16384)
        throw UsageError("--size: width and height must be whole numbers from 16 to 16384, got '" + text + "'");
    return {int(w), int(h)};
}

/// render --animate once checked and solved: the frames, their progress on err, the summary on out.
int writeAnimation(const RenderInput &input, const RenderStyle &style, const QSize &size, std::vector<double> times,
                   std::vector<TracerFlow> flows, double fps, const std::string &output, const std::string &scenePath,
                   std::ostream &out, std::ostream &err)
{
    AnimationExport animation(input, style, size, std::move(times), std::move(flows));
    QString error;
    auto fail = [&] {
        err << "fieldlab-cli render: " << error.toStdString() << "\n";
        return kExitFailure;
    };
    if (!animation.start(QString::fromStdString(output), fps, {scenePath}, &error))
        return fail();
    const std::size_t total = animation.total();
    std::size_t said = 0;
    while (animation.written() < total) {
        if (!animation.writeNext(&error))
            return fail();
        // A line at every tenth of the frames: a log stays short, a terminal shows it moving.
        const std::size_t tenth = animation.written() * 10 / total;
        if (tenth > said || animation.written() == total) {
            said = tenth;
            err << "fieldlab-cli render: frame " << animation.written() << "/" << total << "\n" << std::flush;
        }
    }
    const QString encoder = animation.encoder();
    if (!animation.finish(&error))
        return fail();
    out << output << ": " << size.width() << "x" << size.height() << ", " << total << " frames at " << fps
        << " fps (" << encoder.toStdString() << ")\n";
    return kExitOk;
}

} // namespace

int runRender(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = {
        {"output", "OUT", "the picture: OUT.png, OUT.svg or OUT.pdf (also -o)"},
        {"size", "WxH", "picture size in pixels (default 1600x1000)"},
        {"time", "T", "draw the animation frame at time T, heads included (default: whole trajectories)"},
        {"frame", "K", "draw the scene's animation frame K (0: the start; as the frame keys step, geometric frames included)"},
        {"scale", "S", "line, font and marker scale (default 1; 1.6 for a projector)"},
        {"presentation", "", "draw at the window's presentation scale, 1.8 (instead of --scale)"},
        {"aspect", "A", "equal: 1 unit across = 1 unit up; free: each range fills its side (default: the scene's)"},
        {"animate", "OUT", "the animation from t0 to t1 instead: OUT.gif, OUT.webm or OUT.mp4"},
        {"fps", "N", "frames per second of the animation (default 25)"},
        {"duration", "S", "the animation lasts S seconds: its frames resampled over t0 to t1 (default: every frame of the scene)"},
        {"camera", "YAW,PITCH[,DIST]", "the 3-D view's camera in degrees (and box half-diagonals), over the scene's view.3d"},
        {"help", "", "this help"},
    };
    // -o is the one short option: the command line of every image tool has it.
    std::vector<std::string> words = argList;
    for (std::string &w : words)
        if (w == "-o")
            w = "--output";
    const Arguments args("render", specs, words);
    if (args.has("help")) {
        out << "usage: fieldlab-cli render SCENE -o OUT.png|OUT.svg|OUT.pdf [--size WxH] [--time T | --frame K]\n"
               "                           [--scale S | --presentation] [--aspect equal|free] [--camera YAW,PITCH[,DIST]]\n"
               "       fieldlab-cli render SCENE --animate OUT.gif|OUT.webm|OUT.mp4 [--fps N] [--duration S] [--size WxH] ...\n\n"
               "Solves the scene and draws it as the window does; --animate draws its frames from t0 to t1,\n"
               "heads and trails as the window plays them (progress on stderr).\n\n"
            << optionsHelp(specs);
        return kExitOk;
    }
    if (args.positional().size() != 1)
        throw UsageError("render: expected one scene file");
    const bool animate = args.has("animate");
    if (animate && args.has("output"))
        throw UsageError("--animate: names the output itself; give it or -o, not both");
    if (!animate && (args.has("fps") || args.has("duration")))
        throw UsageError(std::string(args.has("fps") ? "--fps" : "--duration") + ": only with --animate");
    if (animate && (args.has("time") || args.has("frame")))
        throw UsageError(std::string(args.has("time") ? "--time" : "--frame") + ": an animation draws every time; not with --animate");
    if (!animate && !args.has("output"))
        throw UsageError("-o: the output file is needed (OUT.png, OUT.svg or OUT.pdf)");
    const std::string output = args.value(animate ? "animate" : "output");
    const QSize size = args.has("size") ? parseSize(args.value("size")) : QSize(1600, 1000);
    if (args.has("presentation") && args.has("scale"))
        throw UsageError("--presentation: sets the scale itself; give it or --scale, not both");
    const double scale = args.has("presentation") ? kPresentationScale : args.number("scale", 1.0);
    if (!(scale > 0.2 && scale < 10))
        throw UsageError("--scale: must be between 0.2 and 10");
    // Checked before the scene is solved, and against the scene itself: `-o` naming the input
    // (through a link, or a scene named .png) would replace the user's file with a picture.
    if (animate) {
        if (auto problem = checkOutputFile(output, {args.positional().front()}))
            throw UsageError("--animate " + output + ": " + *problem);
        if (!animationFormatOf(QString::fromStdString(output)))
            throw UsageError("--animate " + output + ": unknown animation format (OUT.gif, OUT.webm or OUT.mp4)");
    } else if (auto problem = checkPictureFile(QString::fromStdString(output), {args.positional().front()})) {
        throw UsageError("-o " + output + ": " + problem->toStdString());
    }
    Scene scene;
    try {
        scene = loadSceneNoting(args.positional().front(), err);
    } catch (const SceneError &e) {
        throw UsageError(args.positional().front() + ": " + e.what());
    }
    if (args.has("aspect")) {
        const std::string aspect = args.value("aspect");
        if (aspect != "equal" && aspect != "free")
            throw UsageError("--aspect: must be 'equal' or 'free', got '" + aspect + "'");
        const ViewAspect wanted = aspect == "equal" ? ViewAspect::Equal : ViewAspect::Free;
        if (auto problem = aspectProblem(scene, wanted))
            throw UsageError("--aspect " + aspect + ": " + *problem);
        scene.view.aspect = wanted;
    }
    if (args.has("camera")) {
        if (!view3dActive(scene))
            throw UsageError("--camera: the scene has no 3-D view (view.3d on a field of three or more components)");
        const std::vector<double> c = args.numbers("camera");
        if (c.size() != 2 && c.size() != 3)
            throw UsageError("--camera: expected YAW,PITCH or YAW,PITCH,DIST, got '" + args.value("camera") + "'");
        View3dDef &view = *scene.view.view3d;
        if (auto problem = cameraProblem(c[0], c[1], c.size() == 3 ? c[2] : view.distance))
            throw UsageError("--camera: " + *problem);
        view.yaw = c[0];
        view.pitch = c[1];
        if (c.size() == 3)
            view.distance = c[2];
    }
    double time = std::nan("");
    if (args.has("time") && args.has("frame"))
        throw UsageError("--frame: sets the time itself; give it or --time, not both");
    if (args.has("frame")) {
        const FrameTimes frames = animationFrames(scene.time);
        const double k = args.number("frame", 0);
        if (k != std::floor(k) || k < 0 || k >= double(frames.size()))
            throw UsageError("--frame: " + args.value("frame") + " is not a frame of the scene: from 0 to " +
                             std::to_string(frames.size() - 1));
        time = frames.at(std::int64_t(k));
    }
    if (args.has("time")) {
        time = args.number("time", 0);
        const double lo = std::min(scene.time.t0, scene.time.t1), hi = std::max(scene.time.t0, scene.time.t1);
        if (time < lo || time > hi)
            throw UsageError("--time: " + args.value("time") + " is outside the scene's time span");
    }
    const double fps = args.number("fps", 25);
    std::optional<double> duration;
    if (args.has("duration")) {
        duration = args.number("duration", 0);
        if (!(*duration > 0 && *duration <= 3600))
            throw UsageError("--duration: must be more than 0 and at most 3600 seconds, got " + args.value("duration"));
    }
    const FrameTimes frames = animationFrames(scene.time);
    if (animate) {
        // The budget before anything is solved or drawn: frames × size, fps, the encoder.
        const std::int64_t count = animationFrameCount(frames, fps, duration);
        if (auto problem = checkAnimation(QString::fromStdString(output), size, count, fps, {args.positional().front()}))
            throw UsageError("--animate " + output + ": " + problem->toStdString());
    }
    const auto app = makeOffscreenApplication();
    RenderStyle style;
    style.scale = scale * std::max(1.0, size.height() / 1000.0);
    // The region drawn at this size (grown on the short side at equal scales): the phase-plane
    // layers are searched over all of it, not only over the part the scene asks to see.
    scene.view = SceneRenderer(style).transform(scene, QRectF(QPointF(0, 0), QSizeF(size))).view();
    const SceneSolution solution = solveForDisplay(scene);
    RenderInput input = renderInput(solution, scene, time);
    // Flow mode: the tracers seeded over the region drawn and advanced to the frame's time (without
    // one, by one lifetime), deterministically: the same picture as the window's at that time.
    std::vector<TracerFlow> flows;
    try {
        flows = sceneFlows(scene);
    } catch (const std::invalid_argument &e) {
        throw UsageError(args.positional().front() + ": " + e.what());
    }
    // An animation takes the flows as seeded and steps them frame by frame (AnimationExport::frame).
    if (animate)
        return writeAnimation(input, style, size, animationTimes(frames, fps, duration), std::move(flows), fps, output,
                              args.positional().front(), out, err);
    for (TracerFlow &flow : flows) {
        flow.advanceTo(std::isnan(time) ? flowStillTime(scene) : time);
        input.flows.push_back(&flow);
    }
    QString error;
    if (!exportPicture(input, style, QString::fromStdString(output), size, &error)) {
        err << "fieldlab-cli render: " << error.toStdString() << "\n";
        return kExitFailure;
    }
    int stopped = 0;
    for (const SceneRun &run : solution.runs)
        stopped += run.result.status != RunStatus::Ok;
    out << output << ": " << size.width() << "x" << size.height() << ", " << solution.runs.size() << " runs";
    if (stopped > 0)
        out << " (" << stopped << " stopped early, as the legend says)";
    out << "\n";
    return kExitOk;
}

} // namespace fieldlab::cli
