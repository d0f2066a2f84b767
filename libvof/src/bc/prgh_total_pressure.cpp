#include "froude/vof/bc/prgh_total_pressure.hpp"

#include "context_fields.hpp"
#include "froude/core/field/field_values.hpp"
#include "froude/core/field/vol_field.hpp"

namespace froude {

PrghTotalPressure::PrghTotalPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedValue<scalar>(mesh, patch, params, cells) {
    p0_ = read_field_values<scalar>(params.at("p0"), size());
    for (const char* key : {"U", "phi", "rho"}) params.get_or<std::string>(key, "");
    if (!params.find("value")) values_ = p0_;
}

void PrghTotalPressure::evaluate(std::span<const scalar>, const BcContext& ctx) {
    const auto [rho, gh] = vof_bc::rho_and_gh(ctx, *this, params_);
    const auto phi = ctx.patch_flux(patch());
    const std::span<const Vec3> U = ctx.U ? ctx.U->boundary(static_cast<std::size_t>(patch_)).values() : std::span<const Vec3>();
    for (std::size_t i = 0; i < size(); ++i) {
        const bool inflow = phi.size() == size() && phi[i] < 0;
        const scalar head = inflow && U.size() == size() ? 0.5 * rho[i] * mag_sqr(U[i]) : 0.0;
        values_[i] = p0_[i] - head - rho[i] * gh[i];
    }
}

}  // namespace froude
