#include "froude/core/bc/total_pressure.hpp"

#include "froude/core/field/field_values.hpp"
#include "froude/core/field/vol_field.hpp"

namespace froude {

TotalPressure::TotalPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedValue<scalar>(mesh, patch, params, cells) {
    p0_ = read_field_values<scalar>(params.at("p0"), size());
    for (const char* key : {"U", "phi"}) params.get_or<std::string>(key, "");
    for (const char* key : {"rho", "psi"}) {
        if (const Entry* e = params.find(key)) {
            if (e->get<std::string>() != "none") e->fail(std::string(key) + " is for compressible flow, not available here", "none");
        }
    }
    if (const Entry* g = params.find("gamma")) g->get<scalar>();
    if (!params.find("value")) values_ = p0_;
}

void TotalPressure::evaluate(std::span<const scalar>, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(patch());
    const auto b = static_cast<std::size_t>(patch_);
    const std::span<const Vec3> U = ctx.U ? ctx.U->boundary(b).values() : std::span<const Vec3>();
    // A pressure in Pa (two-phase solvers give the density): the dynamic head takes rho.
    const std::span<const scalar> rho = ctx.rho ? ctx.rho->boundary(b).values() : std::span<const scalar>();
    for (std::size_t i = 0; i < size(); ++i) {
        const bool inflow = phi.size() == size() && phi[i] < 0;
        const scalar r = rho.size() == size() ? rho[i] : 1.0;
        values_[i] = p0_[i] - (inflow && U.size() == size() ? 0.5 * r * mag_sqr(U[i]) : 0.0);
    }
}

}  // namespace froude
