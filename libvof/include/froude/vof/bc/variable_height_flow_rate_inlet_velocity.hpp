#pragma once
// variableHeightFlowRateInletVelocity: an inflow of prescribed volume flow rate Q(t) (`flowRate`,
// a Function1, m^3/s) carried by the water part of the patch only (OpenFOAM's condition of that
// name): per face U = -n alpha Q / sum(alpha |S_f|), alpha the phase fraction `alpha` on the
// faces clipped to [0, 1], the sum over the whole patch (all processes).
#include <memory>

#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/field/function1.hpp"

namespace froude {

class VariableHeightFlowRateInletVelocity : public FixedValue<Vec3> {
public:
    VariableHeightFlowRateInletVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
    void evaluate(std::span<const Vec3> cells, const BcContext& ctx) override;

private:
    std::unique_ptr<Function1<scalar>> flow_rate_;
};

}  // namespace froude
