#pragma once
// flowRateInletVelocity: a uniform inflow velocity normal to the patch carrying the volumetric
// flow rate Q(t) (`volumetricFlowRate`, any Function1): U = -n Q / sum|S_f|. Mass flow rates
// (compressible or multiphase) arrive with the solvers that need them.
#include <memory>

#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/field/function1.hpp"

namespace froude {

class FlowRateInletVelocity : public FixedValue<Vec3> {
public:
    FlowRateInletVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
    void evaluate(std::span<const Vec3> cells, const BcContext& ctx) override;

private:
    std::unique_ptr<Function1<scalar>> flow_rate_;
};

}  // namespace froude
