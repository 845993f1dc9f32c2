#include "widgets/scene_document.h"

#include "widgets/scene_commands.h"
#include "widgets/scene_recovery.h"

#include "fieldlab/expression_names.h"
#include "fieldlab/scene_file.h"

#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace fieldlab {

namespace {

constexpr std::uint64_t kNoRevision = std::numeric_limits<std::uint64_t>::max();

/// What the runs depend on: the scene without its texts and its sliders' ranges (a title typed,
/// a slider's range chosen, recomputes nothing).
std::string runsKey(Scene scene)
{
    scene.title.clear();
    scene.description.clear();
    scene.whatToDo.clear();
    scene.whatToLookFor.clear();
    if (auto *expression = std::get_if<ExpressionDef>(&scene.field))
        expression->ranges.clear();
    return serializeScene(scene);
}

/// Inserts item at index (at the end if past it); returns where it went.
template <class T>
std::size_t insertAt(std::vector<T> &list, std::size_t index, const T &item)
{
    index = std::min(index, list.size());
    list.insert(list.begin() + std::ptrdiff_t(index), item);
    return index;
}

/// Erases the item at index; false if there is none.
template <class T>
bool eraseAt(std::vector<T> &list, std::size_t index)
{
    if (index >= list.size())
        return false;
    list.erase(list.begin() + std::ptrdiff_t(index));
    return true;
}

} // namespace

SceneDocument::SceneDocument(const QString &recoveryPath, QObject *parent)
    : QObject(parent), m_undo(new QUndoStack(this)), m_recovery(new SceneRecovery(recoveryPath, this))
{
    watchRecovery();
    // Every 30 s the scene is written to the recovery file if it changed (and only then).
    m_autosave = new QTimer(this);
    m_autosave->setInterval(30000);
    connect(m_autosave, &QTimer::timeout, this, [this] {
        QString error;
        if (!autosave(&error))
            emit autosaveFailed(error);
    });
    m_autosave->start();
    m_modifiedCheck = new QTimer(this);
    m_modifiedCheck->setSingleShot(true);
    m_modifiedCheck->setInterval(100);
    connect(m_modifiedCheck, &QTimer::timeout, this, &SceneDocument::reportModified);
}

SceneDocument::~SceneDocument()
{
    // The stack is a child: its clear() at destruction must not reach whoever listens to the document.
    disconnect(m_undo, nullptr, nullptr, nullptr);
}

void SceneDocument::watchRecovery()
{
    // Whoever sets the recovery's baseline (a save, a test "as if just saved") sets the document's.
    connect(m_recovery, &SceneRecovery::baselineChanged, this, [this] {
        m_savedRevision = m_revision;
        m_comparedRevision = kNoRevision;
        reportModified();
    });
}

void SceneDocument::setScene(const Scene &scene)
{
    m_scene = scene;
    touch();
    emit sceneReplaced();
    m_undo->clear(); // another scene: the steps of this one no longer apply
}

void SceneDocument::adopt(const Scene &scene, const QString &filePath)
{
    setScene(scene);
    markSaved(filePath);
}

void SceneDocument::markSaved(const QString &filePath)
{
    m_filePath = filePath;
    m_baseline = m_scene;
    m_recovery->setBaseline(m_scene); // the saved revision, through baselineChanged
    m_undo->setClean();
    emit pathChanged();
}

void SceneDocument::restore(const Scene &scene)
{
    setScene(scene);
    m_filePath.clear();
    emit pathChanged();
}

void SceneDocument::touch()
{
    m_revision = ++m_lastRevision;
    scheduleModifiedCheck();
}

void SceneDocument::setRevision(std::uint64_t revision)
{
    m_revision = revision;
    scheduleModifiedCheck();
}

void SceneDocument::scheduleModifiedCheck()
{
    if (m_revision == m_savedRevision)
        reportModified(); // costs nothing: no comparison
    else if (!m_modifiedCheck->isActive())
        m_modifiedCheck->start();
}

void SceneDocument::reportModified()
{
    const bool modified = isModified();
    if (modified == m_reportedModified)
        return;
    m_reportedModified = modified;
    emit modifiedChanged(modified);
}

bool SceneDocument::isModified() const
{
    if (m_revision == m_savedRevision)
        return false;
    if (m_comparedRevision != m_revision) {
        m_comparedModified = m_recovery->isModified(m_scene);
        m_comparedRevision = m_revision;
    }
    return m_comparedModified;
}

void SceneDocument::insertSeed(std::size_t seed, const std::vector<double> &x)
{
    seed = insertAt(m_scene.seeds, seed, x);
    touch();
    emit seedInserted(seed);
}

void SceneDocument::moveSeed(std::size_t seed, const std::vector<double> &x)
{
    if (seed >= m_scene.seeds.size())
        return;
    m_scene.seeds[seed] = x;
    touch();
    emit seedMoved(seed);
}

void SceneDocument::removeSeed(std::size_t seed)
{
    if (!eraseAt(m_scene.seeds, seed))
        return;
    touch();
    emit seedRemoved(seed);
}

void SceneDocument::setView(const ViewDef &view)
{
    m_scene.view = view;
    touch();
    emit viewChanged();
}

void SceneDocument::setField(const FieldDef &field, bool showInPanel)
{
    m_scene.field = field;
    touch();
    emit fieldChanged(showInPanel);
}

void SceneDocument::insertIntegrator(std::size_t row, const IntegratorDef &integrator)
{
    row = insertAt(m_scene.integrators, row, integrator);
    touch();
    emit integratorInserted(row);
}

void SceneDocument::removeIntegrator(std::size_t row)
{
    if (!eraseAt(m_scene.integrators, row))
        return;
    touch();
    emit integratorRemoved(row);
}

void SceneDocument::setIntegrator(std::size_t row, const IntegratorDef &integrator, bool showInPanel)
{
    if (row >= m_scene.integrators.size())
        return;
    m_scene.integrators[row] = integrator;
    touch();
    emit integratorChanged(row, showInPanel);
}

void SceneDocument::setShowFlag(ShowFlag flag, bool on)
{
    m_scene.show.*flag = on;
    emit showFlagChanged(flag);
}

void SceneDocument::setFlow(const std::optional<FlowDef> &flow)
{
    m_scene.show.flow = flow;
    emit flowChanged();
}

void SceneDocument::setTimeDirection(TimeDirection direction)
{
    m_scene.time.direction = direction;
    touch();
    emit timeDirectionChanged();
}

void SceneDocument::setEditedScene(const Scene &scene, bool showInPanel)
{
    const bool runsChanged = runsKey(scene) != runsKey(m_scene);
    const bool spanChanged = scene.time.t0 != m_scene.time.t0 || scene.time.t1 != m_scene.time.t1;
    const ShowDef layers = m_scene.show;
    m_scene = scene;
    m_scene.show = layers;
    touch();
    emit sceneEdited(runsChanged, spanChanged, showInPanel);
}

bool SceneDocument::pushSceneEdit(const Scene &after, const QString &text, int gesture, bool mergeable,
                                  bool panelShowsIt, QString *error)
{
    try {
        // The loader's own checks: what the document accepts, the file accepts when read back.
        parseScene(serializeScene(after));
        buildSystem(after.field);
    } catch (const std::exception &e) {
        if (error != nullptr)
            *error = tr("%1 refused: %2").arg(text, QString::fromUtf8(e.what()));
        return false;
    }
    m_undo->push(new SceneEditCommand(this, gesture, text, m_scene, after, mergeable, panelShowsIt));
    return true;
}

bool SceneDocument::editTitle(const QString &title, int gesture, QString *error)
{
    Scene after = m_scene;
    after.title = title.toStdString();
    return pushSceneEdit(after, tr("Edit Title"), gesture, true, true, error);
}


bool SceneDocument::editDescription(const QString &description, int gesture, QString *error)
{
    Scene after = m_scene;
    after.description = description.toStdString();
    return pushSceneEdit(after, tr("Edit Description"), gesture, true, true, error);
}


bool SceneDocument::editTimeSpan(double t0, double t1, int gesture, QString *error)
{
    if (t0 == m_scene.time.t0 && t1 == m_scene.time.t1)
        return true;
    Scene after = m_scene;
    after.time.t0 = t0;
    after.time.t1 = t1;
    return pushSceneEdit(after, tr("Change Time Span"), gesture, true, true, error);
}


bool SceneDocument::addVariable(int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    if (expression == nullptr)
        return true;
    ExpressionDef field = *expression;
    auto taken = [&field](const std::string &name) {
        return name == "t" || std::find(field.variables.begin(), field.variables.end(), name) != field.variables.end() ||
               field.parameters.count(name) > 0;
    };
    std::string name;
    for (const char *candidate : {"z", "w", "u", "v"})
        if (!taken(candidate)) {
            name = candidate;
            break;
        }
    for (std::size_t k = field.variables.size() + 1; name.empty(); ++k)
        if (!taken("x" + std::to_string(k)))
            name = "x" + std::to_string(k);
    field.variables.push_back(name);
    field.rhs.push_back("0"); // at rest until its line is typed
    field.exact.clear();      // the closed form was of the smaller system
    Scene after = m_scene;
    after.field = field;
    for (std::vector<double> &seed : after.seeds)
        seed.push_back(0.0);
    return pushSceneEdit(after, tr("Add Variable %1").arg(QString::fromStdString(name)), gesture, false, false, error);
}


bool SceneDocument::removeVariable(int component, int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    if (expression == nullptr || component < 0 || component >= int(expression->variables.size()) ||
        expression->variables.size() <= 2)
        return true;
    const auto k = std::size_t(component);
    ExpressionDef field = *expression;
    const QString name = QString::fromStdString(field.variables[k]);
    field.variables.erase(field.variables.begin() + std::ptrdiff_t(k));
    field.rhs.erase(field.rhs.begin() + std::ptrdiff_t(k));
    field.exact.clear();
    Scene after = m_scene;
    after.field = field;
    for (std::vector<double> &seed : after.seeds)
        if (seed.size() > k)
            seed.erase(seed.begin() + std::ptrdiff_t(k));
    // The drawn components follow the renumbering; one that was removed becomes the first free one.
    std::array<int, 2> &axes = after.view.axes;
    for (int &axis : axes)
        if (axis > component)
            --axis;
        else if (axis == component)
            axis = -1;
    for (int a = 0; a < 2; ++a)
        if (axes[std::size_t(a)] < 0)
            for (int c = 0; c < int(field.variables.size()); ++c)
                if (c != axes[std::size_t(1 - a)]) {
                    axes[std::size_t(a)] = c;
                    break;
                }
    return pushSceneEdit(after, tr("Remove Variable %1").arg(name), gesture, false, false, error);
}


bool SceneDocument::addParameter(const QString &name, double value, int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    if (expression == nullptr)
        return true;
    const std::string key = name.toStdString();
    const QString text = tr("Add Parameter %1").arg(name);
    QString problem;
    if (!isExpressionName(key))
        problem = tr("'%1' is not a name: a letter, then letters, digits or _").arg(name);
    else if (key == "t" || expression->parameters.count(key) > 0 ||
             std::find(expression->variables.begin(), expression->variables.end(), key) != expression->variables.end())
        problem = tr("'%1' is taken already").arg(name);
    if (!problem.isEmpty()) {
        if (error != nullptr)
            *error = tr("%1 refused: %2").arg(text, problem);
        return false;
    }
    ExpressionDef field = *expression;
    field.parameters[key] = value;
    Scene after = m_scene;
    after.field = field;
    return pushSceneEdit(after, text, gesture, false, false, error);
}


bool SceneDocument::removeParameter(const QString &name, int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    if (expression == nullptr || expression->parameters.count(name.toStdString()) == 0)
        return true;
    ExpressionDef field = *expression;
    field.parameters.erase(name.toStdString());
    field.ranges.erase(name.toStdString()); // its slider goes with it (and comes back with an undo)
    Scene after = m_scene;
    after.field = field;
    // A parameter still used by a formula is refused with the formula's error.
    return pushSceneEdit(after, tr("Remove Parameter %1").arg(name), gesture, false, false, error);
}

bool SceneDocument::editParameterRange(const QString &name, double min, double max, int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    const std::string key = name.toStdString();
    if (expression == nullptr || expression->parameters.count(key) == 0)
        return true;
    const std::array<double, 2> range{min, max};
    if (const auto it = expression->ranges.find(key); it != expression->ranges.end() && it->second == range)
        return true;
    ExpressionDef field = *expression;
    field.ranges[key] = range;
    // A value outside the new range moves to its nearer end, in the same step (the file would refuse
    // it outside). A range that is no range is left for the file's check to refuse and name.
    if (min < max) {
        double &value = field.parameters[key];
        value = std::clamp(value, min, max);
    }
    Scene after = m_scene;
    after.field = field;
    return pushSceneEdit(after, tr("Change Slider Range %1").arg(name), gesture, true, true, error);
}

bool SceneDocument::renameVariable(int component, const QString &name, int gesture, QString *error)
{
    const auto *expression = std::get_if<ExpressionDef>(&m_scene.field);
    if (expression == nullptr || component < 0 || component >= int(expression->variables.size()))
        return true;
    const std::string from = expression->variables[std::size_t(component)];
    const std::string to = name.trimmed().toStdString();
    if (to == from)
        return true;
    const QString text = tr("Rename Variable %1 to %2").arg(QString::fromStdString(from), name.trimmed());
    Scene after = m_scene;
    try {
        after.field = fieldlab::renameVariable(*expression, from, to);
    } catch (const std::invalid_argument &e) {
        if (error != nullptr)
            *error = tr("%1 refused: %2").arg(text, QString::fromUtf8(e.what()));
        return false;
    }
    // The invariant reads the state too; the seeds and the view are by component, not by name.
    after.invariant = renameTokens(after.invariant, {{from, to}});
    return pushSceneEdit(after, text, gesture, false, false, error);
}

void SceneDocument::setRecoveryFile(const QString &path)
{
    delete m_recovery;
    m_recovery = new SceneRecovery(path, this);
    watchRecovery();
    m_recovery->setBaseline(m_scene);
}

void SceneDocument::setAutosaveInterval(int milliseconds) { m_autosave->setInterval(milliseconds); }

bool SceneDocument::autosave(QString *error) { return m_recovery->autosave(m_scene, error); }

} // namespace fieldlab
