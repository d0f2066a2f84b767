#include "froude/core/bc/flow_rate_inlet_velocity.hpp"

namespace froude {

FlowRateInletVelocity::FlowRateInletVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells)
    : FixedValue<Vec3>(mesh, patch, params, cells) {
    if (const Entry* m = params.find("massFlowRate")) {
        m->fail("massFlowRate is not available in incompressible single-phase solvers", "volumetricFlowRate (m^3/s)");
    }
    flow_rate_ = read_function1<scalar>(params, "volumetricFlowRate");
    if (const Entry* e = params.find("extrapolateProfile")) {
        if (e->get<bool>()) e->fail("extrapolateProfile is not available yet", "no (a uniform profile)");
    }
    evaluate(cells, {});
}

void FlowRateInletVelocity::evaluate(std::span<const Vec3>, const BcContext& ctx) {
    const auto start = static_cast<std::size_t>(patch().start);
    scalar area = 0;
    for (std::size_t i = 0; i < size(); ++i) area += mesh_.face_mag_areas()[start + i];
    area = ctx.sum(area);  // the whole patch's, over all processes
    const scalar Un = area > 0 ? flow_rate_->value(ctx.time) / area : 0;
    const auto& n = unit_normals();
    for (std::size_t i = 0; i < size(); ++i) values_[i] = n[i] * -Un;
}

}  // namespace froude
