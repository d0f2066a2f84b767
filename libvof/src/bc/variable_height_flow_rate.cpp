#include "froude/vof/bc/variable_height_flow_rate.hpp"

namespace froude {

VariableHeightFlowRate::VariableHeightFlowRate(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : Mixed<scalar>(mesh, patch, params) {
    lower_ = params.get<scalar>("lowerBound");
    upper_ = params.get<scalar>("upperBound");
    if (!(lower_ <= upper_)) params.at("upperBound").fail("upperBound is below lowerBound", "lowerBound <= upperBound (usually 0 and 1)");
    params.get_or<std::string>("phi", "phi");
    init_values(params, cells, false);
}

void VariableHeightFlowRate::evaluate(std::span<const scalar> cells, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(patch());
    if (phi.size() == size()) {
        const auto inside = patch_internal(cells);
        for (std::size_t i = 0; i < size(); ++i) {
            if (phi[i] < -1e-15) {
                ref_value_[i] = inside[i] < lower_ ? 0.0 : inside[i] > upper_ ? 1.0 : inside[i];
                fraction_[i] = 1;
            } else {
                ref_value_[i] = 0;
                fraction_[i] = 0;
            }
        }
    }
    Mixed<scalar>::evaluate(cells, ctx);
}

}  // namespace froude
