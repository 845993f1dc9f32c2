#include "widgets/scene_document.h"

#include "widgets/scene_commands.h"
#include "widgets/scene_recovery.h"

#include "fieldlab/scene_file.h"

#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <limits>

namespace fieldlab {

namespace {

constexpr std::uint64_t kNoRevision = std::numeric_limits<std::uint64_t>::max();

/// What the runs depend on: the scene without its texts (a title typed recomputes nothing).
std::string runsKey(Scene scene)
{
    scene.title.clear();
    scene.description.clear();
    scene.whatToDo.clear();
    scene.whatToLookFor.clear();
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
    touch();
    emit showFlagChanged(flag);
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
    m_scene = scene;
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
