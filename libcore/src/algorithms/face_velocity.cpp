#include "froude/core/algorithms/face_velocity.hpp"

#include <algorithm>

#include "froude/core/algorithms/pressure_velocity.hpp"
#include "froude/core/fvc/fvc.hpp"

namespace froude {

void make_flux_relative(const FvContext& fv, std::span<scalar> phi, scalar sign) {
    const auto mesh_phi = fv.mesh_flux();
    if (mesh_phi.empty()) return;
    for (std::size_t f = 0; f < phi.size(); ++f) phi[f] -= sign * mesh_phi[f];
    mask_overset_faces(fv, phi);
}

FaceVelocity::FaceVelocity(const FvContext& fv, const VolField<Vec3>& U, std::span<const scalar> phi, bool phi_is_relative)
    : fv_(fv), Uf_("Uf", fv.mesh(), DimensionSet{{0, 1, -1, 0, 0, 0, 0}}, fvc::interpolate(fv, U, "interpolate(U)")) {
    std::vector<scalar> absolute(phi.begin(), phi.end());
    if (phi_is_relative) make_flux_relative(fv, absolute, -1.0);
    correct(U, absolute);
}

void FaceVelocity::correct(const VolField<Vec3>& U, std::span<const scalar> phi_absolute) {
    const PolyMesh& mesh = fv_.mesh();
    const auto Ui = fvc::interpolate(fv_, U, "interpolate(U)");
    const CellCoupling* c = fv_.cell_coupling();
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    auto out = Uf_.faces();
    for (std::size_t f = 0; f < out.size(); ++f) {
        out[f] = Ui[f];
        if (c && !c->carries_flux(own[f], f < nei.size() ? nei[f] : -1)) continue;
        const scalar mag_sf = mesh.face_mag_areas()[f];
        if (!(mag_sf > 0)) continue;
        const Vec3 n = mesh.face_areas()[f] / mag_sf;
        out[f] += (phi_absolute[f] / mag_sf - dot(n, Ui[f])) * n;
    }
}

void FaceVelocity::add_state(TimeData& d) const {
    d.restart.push_back({"Uf", flatten<Vec3>(Uf_.faces())});
    if (Uf_.n_old_times() >= 1) d.restart.push_back({"Uf_0", flatten<Vec3>(Uf_.old_time(1))});
}

void FaceVelocity::restore(const TimeData& d, const std::string& file) {
    const NamedArray* Uf = d.find_restart("Uf");
    const NamedArray* Uf0 = d.find_restart("Uf_0");
    auto faces = Uf_.faces();
    auto take = [&](const NamedArray& a) {
        const auto v = unflatten<Vec3>(a.values);
        FROUDE_REQUIRE(v.size() == faces.size(), file + ": Uf of another mesh");
        std::copy(v.begin(), v.end(), faces.begin());
    };
    FROUDE_REQUIRE(Uf != nullptr, file + ": no face velocity Uf (the file was not written by a moving-mesh run)");
    if (Uf0) {
        take(*Uf0);
        Uf_.store_old_time(1);
    }
    take(*Uf);
}

void restart_reactivated_faces(const FvContext& fv, const CellCoupling* previous, std::span<const Vec3> face_velocity, std::span<scalar> phi) {
    const CellCoupling* c = fv.cell_coupling();
    if (!c) return;
    const PolyMesh& mesh = fv.mesh();
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    auto active = [&](const CellCoupling& k, std::size_t f) { return k.carries_flux(own[f], f < nei.size() ? nei[f] : -1); };
    const auto mesh_phi = fv.mesh_flux();
    for (std::size_t f = 0; f < phi.size(); ++f) {
        if (!active(*c, f) || (previous && active(*previous, f))) continue;
        phi[f] = dot(mesh.face_areas()[f], face_velocity[f]) - (mesh_phi.empty() ? 0.0 : mesh_phi[f]);
    }
    mask_overset_faces(fv, phi);
}

}  // namespace froude
