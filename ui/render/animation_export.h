#pragma once
// A scene's animation in a file (animation_writer.h): its frames drawn by the same SceneRenderer,
// at the same animation times, as the canvas and `fieldlab-cli render --time t` draw them.

#include "render/animation_writer.h"
#include "render/scene_renderer.h"

#include "fieldlab/frame_sampler.h"

#include <QImage>

#include <memory>
#include <optional>
#include <vector>

namespace fieldlab {

/// The times of an animation's frames: every one of `frames` (the scene's, animationFrames), or,
/// with a duration of S seconds at fps, round(S·fps) frames spread evenly over the frames'
/// positions from t₀ to t₁ (FrameTimes::timeAt: in t for uniform frames, in log t for geometric
/// ones), t₀ and t₁ included, so that the file lasts S s. Call it once animationFrameCount has
/// passed checkAnimation.
std::vector<double> animationTimes(const FrameTimes &frames, double fps, std::optional<double> duration);
/// How many times animationTimes gives, without making them (checked against the budget first).
std::int64_t animationFrameCount(const FrameTimes &frames, double fps, std::optional<double> duration);

/// The colours a GIF keeps exactly: the background (white), each integrator row's colour
/// (integratorColor), and the ink of the axes, labels, legend and nullclines.
std::vector<QRgb> animationReservedColors(const Scene &scene);

/// One export: frames drawn one at a time (so that the window can keep its events going between
/// them, and the CLI can say its progress), each encoded at once.
class AnimationExport {
public:
    /// input: what a still picture would draw (its time and flows are replaced per frame); it must
    /// outlive this. flows: the scene's tracer flows as sceneFlows seeds them (show.flow; none
    /// without), which each frame advances to its time as `render --time t` does.
    AnimationExport(const RenderInput &input, const RenderStyle &style, const QSize &size, std::vector<double> times,
                    std::vector<TracerFlow> flows = {});
    ~AnimationExport();

    /// Frame k as the file gets it: drawn on white at input's time times[k], the flows stepped
    /// there on their grid (from where they are, or seeded again when times[k] is behind them:
    /// the still picture's positions either way, TracerFlow::advanceTo).
    QImage frame(std::size_t k);
    /// Opens the writer (AnimationWriter::open: every refusal before the first frame is drawn).
    bool start(const QString &fileName, double fps, const std::vector<std::string> &inputs, QString *error);
    /// Draws and encodes the next frame.
    bool writeNext(QString *error);
    std::size_t written() const { return m_next; }
    std::size_t total() const { return m_times.size(); }
    const std::vector<double> &times() const { return m_times; }
    /// Closes and renames the file once every frame is written.
    bool finish(QString *error);
    /// Stops: the temporary is removed, no file is written.
    void cancel();
    QString encoder() const;

private:
    RenderInput m_input;
    RenderStyle m_style;
    QSize m_size;
    std::vector<double> m_times;
    std::size_t m_next = 0;
    std::unique_ptr<AnimationWriter> m_writer;
    std::vector<TracerFlow> m_flows;
};

} // namespace fieldlab
