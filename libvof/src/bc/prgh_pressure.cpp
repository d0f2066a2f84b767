#include "froude/vof/bc/prgh_pressure.hpp"

#include "context_fields.hpp"
#include "froude/core/field/field_values.hpp"

namespace froude {

PrghPressure::PrghPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedValue<scalar>(mesh, patch, params, cells) {
    p_ = read_field_values<scalar>(params.at("p"), size());
    params.get_or<std::string>("rho", "rho");
    if (!params.find("value")) values_ = p_;
}

void PrghPressure::evaluate(std::span<const scalar>, const BcContext& ctx) {
    const auto [rho, gh] = vof_bc::rho_and_gh(ctx, *this, params_);
    for (std::size_t i = 0; i < size(); ++i) values_[i] = p_[i] - rho[i] * gh[i];
}

}  // namespace froude
