#include "froude/vof/bc/variable_height_flow_rate_inlet_velocity.hpp"

#include "context_fields.hpp"

namespace froude {

VariableHeightFlowRateInletVelocity::VariableHeightFlowRateInletVelocity(const PolyMesh& mesh, label patch, const Dict& params,
                                                                         std::span<const Vec3> cells)
    : FixedValue<Vec3>(mesh, patch, params, cells) {
    flow_rate_ = read_function1<scalar>(params, "flowRate");
    params.get<std::string>("alpha");
}

void VariableHeightFlowRateInletVelocity::evaluate(std::span<const Vec3>, const BcContext& ctx) {
    if (!ctx.scalar_field) return;  // without the solver's fields (construction): the values as read
    const auto [alpha, wetted] = vof_bc::wetted_part(ctx, *this, mesh_, params_, "to carry flowRate");
    const scalar Un = -flow_rate_->value(ctx.time) / wetted;
    const auto& n = unit_normals();
    for (std::size_t i = 0; i < size(); ++i) values_[i] = n[i] * (Un * alpha[i]);
}

}  // namespace froude
