#pragma once
// J = ∂f/∂X of the scene's field: its entries as formulas (the typed field differentiated
// symbolically, or a preset's typed twin), and at a chosen seed or equilibrium its numbers,
// trace, determinant and eigenvalues — what the stability lessons read off.

#include "fieldlab/equilibria.h"
#include "fieldlab/scene.h"

#include <QGroupBox>

#include <complex>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;

namespace fieldlab {

class JacobianView : public QGroupBox {
    Q_OBJECT

public:
    explicit JacobianView(QWidget *parent = nullptr);
    ~JacobianView() override;

    /// The field in use (system: built from field, null when it failed) and the time J is taken at.
    void setField(const FieldDef &field, const System *system, double t);
    /// The seeds offered as points (after one was added, moved or removed).
    void setSeeds(const std::vector<std::vector<double>> &seeds);
    /// The equilibria found in the view, offered after the seeds.
    void setEquilibria(const std::vector<Equilibrium> &equilibria);
    /// Makes seed j the point (the canvas selected it).
    void selectSeed(int seed);
    /// Makes equilibrium k (of the list setEquilibria gave) the point (hovered on the canvas).
    void selectEquilibrium(int equilibrium);
    /// Makes entry i of the point list the point: the seeds first, then the equilibria.
    void selectPoint(int index);

    /// ∂fᵢ/∂xⱼ at [i·n + j] as formulas; empty when there are none (see problem()).
    const std::vector<std::string> &symbolicEntries() const { return m_entries; }
    /// Why J has no formulas ("finite differences: …"), "" when it has.
    QString problem() const;
    /// Where the formulas come from when the field is a compiled preset: its typed twin.
    bool fromPresetFormula() const { return m_fromPreset; }
    /// Entries of the point list (seeds then equilibria).
    int pointCount() const;
    /// The point list entry selected, −1 for none.
    int currentPoint() const;
    /// J at the selected point, row-major; empty without one.
    const std::vector<double> &numericEntries() const { return m_numeric; }
    double trace() const { return m_trace; }
    double determinant() const { return m_determinant; }
    const std::vector<std::complex<double>> &eigenvalues() const { return m_eigenvalues; }
    /// The line under the numbers: "tr J = −2, det J = 2, λ = −1 ± 1i".
    QString summary() const;

private:
    void rebuildPoints();
    void evaluatePoint();
    void showSymbolic();

    QLabel *m_symbolic;
    QComboBox *m_point;
    QLabel *m_numbersLabel;
    QLabel *m_summary;
    std::unique_ptr<System> m_system;
    double m_t = 0;
    std::vector<std::string> m_variables;
    std::vector<std::string> m_entries;
    QString m_problem;
    bool m_fromPreset = false;
    std::vector<std::vector<double>> m_seeds;
    std::vector<Vector> m_equilibria;
    std::vector<double> m_numeric;
    double m_trace = 0, m_determinant = 0;
    std::vector<std::complex<double>> m_eigenvalues;
};

} // namespace fieldlab
