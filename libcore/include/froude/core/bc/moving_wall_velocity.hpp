#pragma once
// movingWallVelocity: a wall moving with the mesh. On a moving mesh the face value is the face's
// velocity with its normal part set to the mesh flux, U_b = v_f + n (phi_mesh/|S_f| - n . v_f),
// so the flux relative to the wall is zero (OpenFOAM's movingWallVelocity); on a static mesh it
// is the fixed value read from `value`.
#include "froude/core/bc/fixed_value.hpp"

namespace froude {

class MovingWallVelocity final : public FixedValue<Vec3> {
public:
    MovingWallVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells);
    void evaluate(std::span<const Vec3> cells, const BcContext& ctx) override;
};

}  // namespace froude
