#pragma once
// The absolute-stability region of one method in the complex hλ plane (|R(hλ)| ≤ 1 shaded, its
// boundary drawn) and h times the eigenvalues of the Jacobian placed on it, each marked inside,
// outside (the method's instability) or outside where the problem itself grows; the run's other
// steps as a faint trail: the picture that says why Euler flies off.

#include "widgets/plots/analysis_plot.h"

#include "fieldlab/stability_check.h"

#include <QRectF>

namespace fieldlab {

class StabilityRegionPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit StabilityRegionPlot(QWidget *parent = nullptr);

    /// The region of method, as stabilityRegion() sampled it; the view is its window.
    void setRegion(const QString &method, const StabilityRegion &region);
    /// h·λ for each eigenvalue λ at the animation time, each with its verdict (classifyStep); without
    /// verdicts each is judged by isStable() of the region's method (outside: the method's).
    void setPoints(const std::vector<Complex> &hLambda, const std::vector<StepStability> &verdicts = {});
    /// hλ of the run's earlier and later steps, drawn faint under the points (empty: none).
    void setTrail(const std::vector<Complex> &hLambda);
    /// A line under the title: when, with which h and λ (empty: none).
    void setNote(const QString &note);

    const QString &method() const { return m_method; }
    const StabilityRegion &region() const { return m_region; }
    const std::vector<Complex> &points() const { return m_points; }
    const std::vector<Complex> &trail() const { return m_trail; }
    /// Whether points()[i] lies inside the region.
    const std::vector<bool> &inside() const { return m_inside; }
    const std::vector<StepStability> &verdicts() const { return m_verdicts; }
    /// z as a student reads it, four digits: "-1000", "0.5 + 2i", "-3i".
    static QString complexText(Complex z);
    /// Some point is outside by the method's fault (StepStability::MethodUnstable).
    bool anyOutside() const;

private:
    void rebuild();
    void fitEqualAspect();

    QString m_method;
    StabilityRegion m_region;
    std::vector<Complex> m_points;
    std::vector<bool> m_inside;
    std::vector<StepStability> m_verdicts;
    std::vector<Complex> m_trail;
    QString m_note;
    QRectF m_window; ///< what must be visible: the region's window and every hλ
};

} // namespace fieldlab
