#pragma once
// pressureInletOutletVelocity, the velocity beside a pressure condition (totalPressure,
// fixedValue p): zero gradient where the flux leaves; where it enters, the normal component zero
// gradient and the tangential components fixed (`tangentialVelocity`, default zero). OpenFOAM's
// directionMixed form with valueFraction = neg(phi) (I - n n); implicit in the diagonal of that
// tensor, explicit in the rest, as OpenFOAM's transform conditions.
#include "froude/core/bc/boundary_condition.hpp"

namespace froude {

class PressureInletOutletVelocity : public BoundaryCondition<Vec3> {
public:
    PressureInletOutletVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
    void evaluate(std::span<const Vec3> cells, const BcContext& ctx) override;
    BcCoeffs<Vec3> value_coeffs() const override;
    BcCoeffs<Vec3> gradient_coeffs() const override;
    /// As OpenFOAM's directionMixed: fixes the level, yet assignable.
    bool fixes_value() const override { return true; }
    bool assignable() const override { return true; }

private:
    std::vector<Vec3> tangential_;
    std::vector<scalar> inflow_;   ///< 1 where the flux enters
    std::vector<Vec3> internal_;   ///< owner values at the last evaluate
};

}  // namespace froude
