#pragma once
// A field painted by hand: strokes say "the flow goes this way here".

#include "fieldlab/field_def.h"
#include "fieldlab/system.h"

#include <memory>

namespace fieldlab {

/// The field of a set of strokes, precomputed on a grid and sampled bilinearly.
///
/// Each stroke segment s with unit tangent tₛ weighs wₛ(p) = exp(−(dₛ(p)/r)²), dₛ the distance from
/// p to the segment and r the radius. With W = Σ wₛ and V = Σ wₛ tₛ, the field is
/// f(p) = speed · V / max(W, 1): the normalised blend of the nearby tangents where strokes are
/// (W ≥ 1 on a stroke), fading like the Gaussian far from them (zero beyond 3r plus one grid cell,
/// where the grid ends). Grid spacing r/8, at most 512 nodes a side. Deterministic; autonomous (no t).
class DrawnField final : public System {
public:
    explicit DrawnField(const DrawnFieldDef &def);

    int dimension() const override { return 2; }
    void evaluate(double t, const Vector &x, Vector &dxdt) const override;
    bool hasJacobian() const override { return true; }
    /// A drawing does not change with t.
    bool isAutonomous() const override { return true; }
    /// The Jacobian of the bilinear interpolant (piecewise smooth, defined everywhere).
    void jacobian(double t, const Vector &x, Matrix &J) const override;
    std::unique_ptr<System> clone() const override { return std::make_unique<DrawnField>(*this); }

    /// The exact blend at p, without the grid (what the grid samples).
    void blend(double px, double py, double &fx, double &fy) const;

private:
    struct Grid;
    DrawnFieldDef m_def;
    std::shared_ptr<const Grid> m_grid; // immutable, shared by clones
};

} // namespace fieldlab
