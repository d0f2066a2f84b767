#include "froude/vof/bc/variable_height_flow_rate_inlet_velocity.hpp"

#include <algorithm>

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
    const auto alpha_b = vof_bc::named_field(ctx, params_, "alpha", "").boundary(static_cast<std::size_t>(patch_)).values();
    const auto start = static_cast<std::size_t>(patch().start);
    std::vector<scalar> alpha(size());
    scalar wetted = 0;
    for (std::size_t i = 0; i < size(); ++i) {
        alpha[i] = std::clamp(alpha_b[i], 0.0, 1.0);
        wetted += alpha[i] * mesh_.face_mag_areas()[start + i];
    }
    wetted = ctx.sum(wetted);
    if (!(wetted > 0)) {
        params_.at("type").fail("no water on patch '" + patch().name + "' to carry flowRate (the phase fraction is 0 on every face)",
                                "a patch that starts (partly) wetted, e.g. by setFields");
    }
    const scalar Un = -flow_rate_->value(ctx.time) / wetted;
    const auto& n = unit_normals();
    for (std::size_t i = 0; i < size(); ++i) values_[i] = n[i] * (Un * alpha[i]);
}

}  // namespace froude
