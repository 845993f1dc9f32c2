#pragma once
// The absolute-stability region of one method in the complex hλ plane (|R(hλ)| ≤ 1 shaded, its
// boundary drawn) and h times the eigenvalues of the Jacobian placed on it, each marked inside or
// outside: the picture that says why Euler flies off.

#include "widgets/plots/analysis_plot.h"

#include "fieldlab/stability_function.h"

#include <QRectF>

namespace fieldlab {

class StabilityRegionPlot : public AnalysisPlot {
    Q_OBJECT

public:
    explicit StabilityRegionPlot(QWidget *parent = nullptr);

    /// The region of method, as stabilityRegion() sampled it; the view is its window.
    void setRegion(const QString &method, const StabilityRegion &region);
    /// h·λ for each eigenvalue λ; each is classified with isStable() of the region's method.
    void setPoints(const std::vector<Complex> &hLambda);

    const QString &method() const { return m_method; }
    const StabilityRegion &region() const { return m_region; }
    const std::vector<Complex> &points() const { return m_points; }
    /// Whether points()[i] lies inside the region.
    const std::vector<bool> &inside() const { return m_inside; }
    bool anyOutside() const;

signals:
    /// Some hλ left the region (outside = true) or all came back in.
    void outsideChanged(bool outside);

private:
    void rebuild();
    void fitEqualAspect();

    QString m_method;
    StabilityRegion m_region;
    std::vector<Complex> m_points;
    std::vector<bool> m_inside;
    bool m_wasOutside = false;
    QRectF m_window; ///< what must be visible: the region's window and every hλ
};

} // namespace fieldlab
