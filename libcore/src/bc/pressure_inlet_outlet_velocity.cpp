#include "froude/core/bc/pressure_inlet_outlet_velocity.hpp"

#include "froude/core/field/field_values.hpp"

namespace froude {

PressureInletOutletVelocity::PressureInletOutletVelocity(const PolyMesh& mesh, label patch, const Dict& params,
                                                         std::span<const Vec3> cells)
    : BoundaryCondition<Vec3>(mesh, patch, params), tangential_(size()), inflow_(size(), 0.0) {
    if (const Entry* t = params.find("tangentialVelocity")) tangential_ = read_field_values<Vec3>(*t, size());
    init_values(params, cells, false);
    internal_ = patch_internal(cells);
}

void PressureInletOutletVelocity::evaluate(std::span<const Vec3> cells, const BcContext& ctx) {
    const auto phi = ctx.patch_flux(patch());
    if (phi.size() == size()) {
        for (std::size_t i = 0; i < size(); ++i) inflow_[i] = phi[i] < 0 ? 1.0 : 0.0;
    }
    internal_ = patch_internal(cells);
    const auto& n = unit_normals();
    for (std::size_t i = 0; i < size(); ++i) {
        const Vec3 normal_part = n[i] * dot(n[i], internal_[i]);
        const Vec3 tangential = tangential_[i] - n[i] * dot(n[i], tangential_[i]);
        values_[i] = inflow_[i] > 0 ? normal_part + tangential : internal_[i];
    }
}

BcCoeffs<Vec3> PressureInletOutletVelocity::value_coeffs() const {
    // Face value = (1 - diag(f)) cell + the rest, f = inflow (I - n n).
    const auto& n = unit_normals();
    BcCoeffs<Vec3> c{std::vector<Vec3>(size()), std::vector<Vec3>(size())};
    for (std::size_t i = 0; i < size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const scalar f = inflow_[i] * (1 - n[i][k] * n[i][k]);
            c.internal[i][k] = 1 - f;
            c.boundary[i][k] = values_[i][k] - (1 - f) * internal_[i][k];
        }
    }
    return c;
}

BcCoeffs<Vec3> PressureInletOutletVelocity::gradient_coeffs() const {
    const auto& n = unit_normals();
    const auto& dc = delta_coeffs();
    BcCoeffs<Vec3> c{std::vector<Vec3>(size()), std::vector<Vec3>(size())};
    for (std::size_t i = 0; i < size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const scalar f = inflow_[i] * (1 - n[i][k] * n[i][k]);
            c.internal[i][k] = -f * dc[i];
            c.boundary[i][k] = dc[i] * (values_[i][k] - internal_[i][k]) + f * dc[i] * internal_[i][k];
        }
    }
    return c;
}

}  // namespace froude
