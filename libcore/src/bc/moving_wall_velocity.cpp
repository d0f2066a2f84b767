#include "froude/core/bc/moving_wall_velocity.hpp"

namespace froude {

MovingWallVelocity::MovingWallVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells)
    : FixedValue<Vec3>(mesh, patch, params, cells) {}

void MovingWallVelocity::evaluate(std::span<const Vec3>, const BcContext& ctx) {
    if (ctx.mesh_velocity.empty()) return;
    const auto start = static_cast<std::size_t>(this->patch().start);
    const auto& n = this->unit_normals();
    for (std::size_t i = 0; i < this->size(); ++i) {
        const std::size_t f = start + i;
        const Vec3& v = ctx.mesh_velocity[f];
        const scalar un = ctx.mesh_flux[f] / std::max(this->mesh_.face_mag_areas()[f], 1e-300);
        this->values_[i] = v + (un - dot(n[i], v)) * n[i];
    }
}

}  // namespace froude
