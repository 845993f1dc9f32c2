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
    /// Marks row's status when h times the Jacobian's eigenvalues at the animation point lies
    /// outside the method's region of absolute stability (the analysis dock finds it).
    void showStabilityWarning(int row, bool outside);
    bool hasStabilityWarning(int row) const;

signals:
    void integratorEdited(int row, const fieldlab::IntegratorDef &integrator);
    void integratorAddRequested();
    void integratorRemoveRequested(int row);
    /// The row the user selected (its stability is what the analysis dock shows).
    void integratorSelected(int row);

private:
    void buildRow(int row, const IntegratorDef &integrator);
    void emitRow(int row);

    QTableWidget *m_table;
    QPushButton *m_add, *m_remove;
    std::vector<IntegratorDef> m_integrators;
    bool m_building = false;
    std::vector<bool> m_unstable; ///< per row: hλ outside the stability region
};

} // namespace fieldlab
