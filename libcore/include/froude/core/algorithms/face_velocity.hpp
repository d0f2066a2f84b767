#pragma once
// A pressure-based solver's face flux on a moving mesh (OpenFOAM's Uf and makeRelative), shared by
// `flow` and `vof`. The solvers keep phi relative to the moving faces (what the transport equations
// convect with); the pressure equation balances absolute fluxes. FaceVelocity keeps OpenFOAM's Uf,
// the face velocity whose old levels the ddt flux correction takes on a moving mesh:
//     Uf = U_f + n (phi_abs / |S_f| - n . U_f)   on faces that carry flux, U_f elsewhere,
// and writes and restores it (restart arrays "Uf", "Uf_0").
#include <span>
#include <string>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/linear/cell_coupling.hpp"
#include "froude/core/output/restart_data.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

/// Moving mesh: phi -= phi_mesh (sign +1, absolute to relative) or phi += phi_mesh (sign -1); faces an
/// overset mesh masks stay zero. Nothing on a static mesh.
void make_flux_relative(const FvContext& fv, std::span<scalar> phi, scalar sign = 1.0);

class FaceVelocity {
public:
    /// From U and the flux at the start: `phi` relative if `phi_is_relative` (read from a file), else absolute.
    FaceVelocity(const FvContext& fv, const VolField<Vec3>& U, std::span<const scalar> phi, bool phi_is_relative);

    /// Uf from the current U and the absolute flux.
    void correct(const VolField<Vec3>& U, std::span<const scalar> phi_absolute);
    SurfaceField<Vec3>& field() { return Uf_; }
    const SurfaceField<Vec3>& field() const { return Uf_; }

    void add_state(TimeData& d) const;
    /// Uf and its old level from restart data (InputError-free: a file without them is not a moving run's).
    void restore(const TimeData& d, const std::string& file);

private:
    const FvContext& fv_;
    SurfaceField<Vec3> Uf_;
};

/// After an overset update that followed a move (`previous` the coupling before it; null: none): faces
/// that carry flux again get S_f . u_f - phi_mesh, u_f the face velocity (Uf, or U interpolated).
void restart_reactivated_faces(const FvContext& fv, const CellCoupling* previous, std::span<const Vec3> face_velocity, std::span<scalar> phi);

}  // namespace froude
