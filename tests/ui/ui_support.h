#pragma once
// Shared by the window tests: waiting for the off-thread runs, and the canvas's plot rectangle.

#include "widgets/canvas_widget.h"
#include "widgets/compute_engine.h"
#include "widgets/main_window.h"

#include "fieldlab/scene_file.h"

#include <QFile>
#include <QString>
#include <QTableWidget>

#include <cmath>

namespace fieldlab::testing {

/// How long a test waits for the engine: generous, the runs share two cores with other builds.
constexpr int kComputeTimeoutMs = 120000;

inline std::size_t enabledIntegrators(const Scene &scene)
{
    std::size_t n = 0;
    for (const IntegratorDef &i : scene.integrators)
        n += i.enabled ? 1 : 0;
    return n;
}

/// Every enabled integrator has a delivered outcome for seed j.
inline bool seedComplete(const ComputeEngine &engine, const Scene &scene, std::size_t j)
{
    for (std::size_t i = 0; i < scene.integrators.size(); ++i)
        if (scene.integrators[i].enabled && engine.outcomes().count({i, j}) == 0)
            return false;
    return true;
}

/// Nothing in flight and an outcome for every (enabled integrator, seed).
inline bool allComplete(const ComputeEngine &engine, const Scene &scene)
{
    if (engine.pending() != 0)
        return false;
    for (std::size_t j = 0; j < scene.seeds.size(); ++j)
        if (!seedComplete(engine, scene, j))
            return false;
    return true;
}

/// The column of a table whose header reads name. A missing one stops the suite with its name
/// (qFatal): a renamed header must fail the test that reads it, not hand it a null cell widget.
inline int columnNamed(const QTableWidget &table, const QString &name)
{
    for (int c = 0; c < table.columnCount(); ++c)
        if (table.horizontalHeaderItem(c) != nullptr && table.horizontalHeaderItem(c)->text() == name)
            return c;
    qFatal("columnNamed: the table has no column headed \"%s\"", qPrintable(name));
}

/// The plot rectangle of the canvas, as its renderer lays it out.
inline QRectF canvasPlot(const CanvasWidget &canvas)
{
    return SceneRenderer(canvas.renderStyle()).plotRect(QRectF(canvas.rect()));
}

/// A gallery scene from the resources compiled into fieldlab_widgets.
inline Scene resourceScene(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw SceneError("", "cannot open " + path.toStdString());
    return parseScene(file.readAll().toStdString());
}

/// The distance between two world points.
inline double distance(const QPointF &a, double x, double y) { return std::hypot(a.x() - x, a.y() - y); }

} // namespace fieldlab::testing
