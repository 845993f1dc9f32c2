#pragma once
// A scene: what a teacher opens in front of a class — a field, its seeds, the integrators to race,
// the time span and what to show. Plain data; scene_file.h reads and writes it.

#include "fieldlab/field_def.h"
#include "fieldlab/frame_sampler.h"
#include "fieldlab/particles.h"
#include "fieldlab/solver_def.h"
#include "fieldlab/system.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fieldlab {

/// One of the field kinds of a scene file.
using FieldDef = std::variant<PresetFieldDef, ExpressionDef, DrawnFieldDef, ParticlesDef>;

/// How the view's two axes are scaled against each other (file key "view.aspect").
enum class ViewAspect {
    Auto,  ///< not said: equal or free by the scene (equalScales), and not written back
    Equal, ///< "equal": 1 unit across is 1 unit up; the short side's range grows to fill the plot
    Free,  ///< "free": each range stretched over its side of the plot
};

/// The 3-D view of phase space (file key "view.3d"): three state components on the axes of a box
/// seen by an orbit camera (ui/render/camera3d.h). Angles in degrees, as everywhere in FieldLab.
struct View3dDef {
    std::array<int, 3> axes{0, 1, 2}; ///< the components drawn along the box's i, j and k (up) edges
    double yaw = -35;     ///< degrees about the k axis; 0 looks along +j (i to the right, k up)
    double pitch = 20;    ///< degrees above the i–j plane, in [−90, 90]; 90 looks down the k axis
    double distance = 3;  ///< eye to the box's centre in half-diagonals of the box, in (1, 100]
    /// "projection": "perspective" (the default) or "orthographic" (parallel rays, no foreshortening);
    /// written only when set, so a scene that never said it saves as before.
    enum class Projection { Perspective, Orthographic };
    std::optional<Projection> projection;
    bool orthographic() const { return projection == Projection::Orthographic; }
    bool operator==(const View3dDef &) const = default;
};

/// What part of the state space is drawn.
struct ViewDef {
    std::array<double, 2> x{-2.0, 2.0}; ///< with y, the region that must be visible
    std::array<double, 2> y{-2.0, 2.0};
    std::array<int, 2> axes{0, 1};     ///< state components drawn horizontally and vertically
    std::array<bool, 2> logScale{false, false};
    ViewAspect aspect = ViewAspect::Auto;
    /// The 3-D view, drawn instead of the plane when set and the field has three or more
    /// components or is a 3-D particle scene, whose axes are the positions' x, y, z (view3dActive);
    /// written only when set.
    std::optional<View3dDef> view3d;
};

/// Which way a seed is integrated: toward t1 only, the same span the other way, or both.
enum class TimeDirection {
    OneWay,   ///< t0 to t1 (backward in time when t1 < t0)
    Both,     ///< t0 to t0 − |t1 − t0| and t0 to t0 + |t1 − t0| (integrateBothDirections)
    Backward, ///< t0 to t0 − (t1 − t0): the span reversed, where the seed came from
};

struct TimeDef {
    double t0 = 0;
    double t1 = 10;
    double frame = 0.04; ///< uniform: animation frame interval Δf (25 frames per unit time)
    TimeDirection direction = TimeDirection::OneWay; ///< file key "direction": "one-way", "both" or "backward"
    /// File key "frames": "uniform" (every time.frame) or "geometric" (time.frame_count frames
    /// from time.first_frame to t1, equal steps in log t); written only when geometric.
    FrameSpacing frames = FrameSpacing::Uniform;
    double firstFrame = 0;        ///< geometric: t_first, the frame after t0 (file key "first_frame")
    std::int64_t frameCount = 0;  ///< geometric: frames from t_first to t1 (file key "frame_count")
};

/// One racing integrator: a method, its settings and its colour.
struct IntegratorDef {
    SolverDef solver;
    /// "#rrggbb" when the scene chose one; empty for the method's own colour (integratorStyle()).
    std::string color;
    bool enabled = true;
    /// How the lesson expects this integrator's runs to end: "ok", or the failure it demonstrates
    /// ("non-finite" for Euler past 2/k). The tests hold every gallery scene to it.
    std::string expect = "ok";
};

/// Flow mode (file key "show.flow"): tracer particles seeded over the view and advected by the
/// field with fixed-step methods (tracer_flow.h); several methods are overlaid, one colour each.
struct FlowDef {
    int tracers = 5000;                   ///< tracers per method, 1 … kMaxFlowTracers
    std::vector<std::string> methods{"rk4"}; ///< explicit one-step methods (flowMethodProblem)
    /// The step; 0 (key left out): each method takes the h of the scene's first integrator of
    /// that method, so the panel's step slider drives the flow live, else kDefaultFlowStep.
    double h = 0;
    double lifetime = 5;                  ///< time after which a tracer is seeded again
    std::uint64_t seed = 1;               ///< the seeding's generator: same seed, same picture
    bool methodList = false;              ///< "method" was an array: written back as one
};

struct ShowDef {
    bool arrows = true;
    bool streamlines = false;
    bool exact = true;  ///< the exact (or reference) solution, dashed
    bool steps = false; ///< step markers: accepted dots, rejected crosses
    bool error = false; ///< the error against the exact or reference solution
    bool nullclines = false; ///< f_i = 0 and f_j = 0 of the drawn components, dashed
    bool equilibria = false; ///< f = 0 in the view, a marker by linear kind
    bool manifolds = false;  ///< stable and unstable manifolds of the saddles in the view
    bool periods = false;    ///< "T = …" beside a seed whose trajectory settles on a closed orbit
    std::optional<FlowDef> flow = std::nullopt; ///< flow mode's tracers (file key "flow", written only when set)
};

/// A landmark of the lesson drawn on the plot: a small disc and its label at a point of the two
/// drawn axes (Arenstorf's Earth and Moon). File key "marks": [{"at": [x, y], "label": "Earth"}].
struct MarkDef {
    std::array<double, 2> at{0, 0}; ///< in the units of view.axes, as the seeds' drawn components
    std::string label;              ///< English, shown translated like the scene's texts ("": a disc alone)
};

/// The most marks a scene may have, and the longest label (characters).
constexpr std::size_t kMaxMarks = 64;
constexpr std::size_t kMaxMarkLabel = 80;

struct Scene {
    std::string title = "Untitled";
    std::string description;
    /// The lesson's instructions to a student: which seed to drag, which slider or h to change
    /// ("": none). File key "what_to_do", written only when set.
    std::string whatToDo;
    /// What the student should observe, with the course's numbers ("": none). File key
    /// "what_to_look_for", written only when set.
    std::string whatToLookFor;
    FieldDef field = PresetFieldDef{};
    ViewDef view;
    std::vector<std::vector<double>> seeds; ///< initial states, each of the field's dimension
    TimeDef time;
    std::vector<IntegratorDef> integrators;
    ShowDef show;
    std::vector<MarkDef> marks; ///< landmarks on the plot; file key "marks", written only when there are some
    /// A conserved I(X, t) to plot the drift of: muparser text in the field's variables and
    /// parameters ("": the preset's own, invariant.h, if it has one).
    std::string invariant;
};

/// A new scene: the rotation field, one seed at (1, 0), Euler and RK4 at h = 0.1.
Scene defaultScene();

/// The dimension of the field's state (2 for drawn fields, 2dN for N particles in d dimensions). Throws like buildSystem.
int fieldDimension(const FieldDef &field);

/// The system a field describes. Throws std::invalid_argument or ExpressionError when it cannot
/// be built (unknown preset or parameter, bad expression).
std::unique_ptr<System> buildSystem(const FieldDef &field);

/// The initial states to integrate: the seeds, or for a particle scene the one state its
/// particles give. Throws like buildSystem.
std::vector<std::vector<double>> initialStates(const Scene &scene);

/// How many initial states initialStates gives, without building them: the seeds, or 1 for a
/// particle scene (its particles start together, whatever seeds the file lists).
std::size_t initialStateCount(const Scene &scene);

/// Whether the scene is drawn at equal scales on both axes. A particle scene always is (its axes
/// are space). Otherwise view.aspect when set; when not, equal for two distinct linear axes of
/// which neither is a clock (a component whose rate is the constant 1, that is t), free otherwise.
bool equalScales(const Scene &scene);

/// The camera's limits: yaw in [−360, 360] degrees, pitch in [−90, 90] degrees, distance in
/// (1, 100] half-diagonals (the eye outside the box's sphere); why [yaw, pitch, distance] is not
/// a camera, or nothing. Names no key: the caller says where (view.3d.camera, --camera).
std::optional<std::string> cameraProblem(double yaw, double pitch, double distance);

/// Whether the scene is drawn in 3-D: view.3d set on a field (not particles) of dimension ≥ 3.
bool view3dActive(const Scene &scene);

/// Why the scene cannot be drawn at that aspect, or nothing: equal scales need two linear axes,
/// and a particle scene is never free. The problem names no key; the caller says where.
std::optional<std::string> aspectProblem(const Scene &scene, ViewAspect aspect);

} // namespace fieldlab
