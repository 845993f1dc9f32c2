#pragma once
// One row per racing integrator: its settings, and the live statistics of its last runs.

#include "widgets/compute_engine.h"

#include "fieldlab/scene.h"

#include <QWidget>

class QTableWidget;
class QPushButton;

namespace fieldlab {

class IntegratorsPanel : public QWidget {
    Q_OBJECT

public:
    explicit IntegratorsPanel(QWidget *parent = nullptr);

    /// Rebuilds the rows from the scene's integrators.
    void setIntegrators(const std::vector<IntegratorDef> &integrators);
    /// Refreshes the statistics columns from the engine's outcomes (summed over seeds).
    void showStatistics(const Scene &scene, const ComputeEngine &engine);
    QTableWidget *table() const { return m_table; }
    /// Whether row's status carries the ⚠ of an unstable step (the runs' stability checks: the
    /// method's |R(hλ)| > 1 where the exact solution does not grow as fast).
    bool hasStabilityWarning(int row) const;
    /// What the checks of row's runs found, as its status tooltip says it ("" when nothing).
    QString stabilityNote(int row) const;
    /// One run's check in words: when and for which λ |R(hλ)| > 1 first held, or that the problem
    /// itself grows there, or that an adaptive run was held at its limit, or why it was not checked.
    static QString stabilityText(const StabilityReport &report);

signals:
    void integratorEdited(int row, const fieldlab::IntegratorDef &integrator);
    void integratorAddRequested();
    void integratorRemoveRequested(int row);
    /// The row the user selected (its stability is what the analysis dock shows).
    void integratorSelected(int row);

private:
    void buildRow(int row, const IntegratorDef &integrator);
    void emitRow(int row);
    void showStability(int row, const Scene &scene, const ComputeEngine &engine);

    QTableWidget *m_table;
    QPushButton *m_add, *m_remove;
    std::vector<IntegratorDef> m_integrators;
    bool m_building = false;
    std::vector<bool> m_unstable; ///< per row: a run's check found an unstable step
};

} // namespace fieldlab
