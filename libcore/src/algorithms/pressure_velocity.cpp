#include "froude/core/algorithms/pressure_velocity.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/bc/fixed_flux_pressure.hpp"
#include "froude/core/bc/inlet_outlet.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

void constrain_hbya(VolField<Vec3>& HbyA, const VolField<Vec3>& U) {
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        if (!U.boundary(p).assignable()) HbyA.boundary(p).restore_values(U.boundary(p).values());
    }
}

void constrain_pressure(VolField<scalar>& p, const VolField<Vec3>& U, std::span<const scalar> phiHbyA, std::span<const scalar> rAUf) {
    const PolyMesh& mesh = p.mesh();
    for (std::size_t b = 0; b < p.n_patches(); ++b) {
        auto* ffp = dynamic_cast<FixedFluxPressure*>(&p.boundary(b));
        if (!ffp) continue;
        const Patch& patch = mesh.patches()[b];
        const auto Ub = U.boundary(b).values();
        std::vector<scalar> g(Ub.size());
        for (std::size_t i = 0; i < g.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            g[i] = (phiHbyA[f] - dot(mesh.face_areas()[f], Ub[i])) / (mesh.face_mag_areas()[f] * rAUf[f]);
        }
        ffp->set_gradient(std::move(g));
    }
}

namespace {
/// inletOutlet fixes a value but its outflow is adjustable (as OpenFOAM's adjustPhi).
bool adjustable(const BoundaryCondition<Vec3>& bc) {
    return !bc.coupled() && (!bc.fixes_value() || dynamic_cast<const InletOutlet<Vec3>*>(&bc));
}
}  // namespace

void adjust_phi(std::vector<scalar>& phi, const VolField<Vec3>& U, const Communicator& comm) {
    const PolyMesh& mesh = U.mesh();
    scalar mass_in = 0, fixed_out = 0, adjustable_out = 0;
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch) || U.boundary(p).coupled()) continue;
        const bool fixed = !adjustable(U.boundary(p));
        for (label f = patch.start; f < patch.start + patch.size; ++f) {
            const scalar v = phi[static_cast<std::size_t>(f)];
            if (v < 0) mass_in -= v;
            else (fixed ? fixed_out : adjustable_out) += v;
        }
    }
    mass_in = comm.sum(mass_in);
    fixed_out = comm.sum(fixed_out);
    adjustable_out = comm.sum(adjustable_out);
    // The scale of the flow, as OpenFOAM's totalFlux: the summed |phi| of the internal faces.
    scalar internal = 0;
    for (label f = 0; f < mesh.n_internal_faces(); ++f) internal += std::abs(phi[static_cast<std::size_t>(f)]);
    const scalar total = 1e-300 + comm.sum(internal);
    if (adjustable_out > 1e-300 && adjustable_out / total > 1e-15) {
        const scalar factor = (mass_in - fixed_out) / adjustable_out;
        for (std::size_t p = 0; p < U.n_patches(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (FvContext::is_empty(patch) || !adjustable(U.boundary(p))) continue;
            for (label f = patch.start; f < patch.start + patch.size; ++f) {
                if (phi[static_cast<std::size_t>(f)] > 0) phi[static_cast<std::size_t>(f)] *= factor;
            }
        }
    } else if (std::abs(fixed_out - mass_in) / total > 1e-8) {
        throw NumericalError("continuity error cannot be removed by adjusting the outflow: inflow " + format_scalar(mass_in, 6) +
                             ", fixed outflow " + format_scalar(fixed_out, 6) +
                             "; give p a fixed level on an outlet or let U float there (zeroGradient, inletOutlet)");
    }
}

ContinuityErrors continuity_errors(const FvContext& fv, std::span<const scalar> phi) {
    const auto contErr = fvc::div(fv, phi);
    const auto V = fv.mesh().cell_volumes();
    const CellCoupling* overset = fv.cell_coupling();
    scalar sum_local = 0, global = 0, total_volume = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
        if (overset && !overset->calculated(static_cast<label>(i))) continue;
        sum_local += std::abs(contErr[i]) * V[i];
        global += contErr[i] * V[i];
        total_volume += V[i];
    }
    const Communicator& comm = fv.comm();
    const scalar dt = fv.time().delta_t();
    total_volume = comm.sum(total_volume);
    return {comm.sum(sum_local) * dt / total_volume, comm.sum(global) * dt / total_volume};
}

template <class T>
void interpolate_overset(const FvContext& fv, std::span<T> values) {
    if (const CellCoupling* c = fv.cell_coupling()) interpolate_receptors(*c, values);
}
template void interpolate_overset<scalar>(const FvContext&, std::span<scalar>);
template void interpolate_overset<Vec3>(const FvContext&, std::span<Vec3>);

void mask_overset_faces(const FvContext& fv, std::span<scalar> phi) {
    const CellCoupling* c = fv.cell_coupling();
    if (!c) return;
    const auto own = fv.mesh().owner();
    const auto nei = fv.mesh().neighbour();
    for (std::size_t f = 0; f < phi.size(); ++f) {
        if (!c->carries_flux(own[f], f < nei.size() ? nei[f] : -1)) phi[f] = 0;
    }
}

std::vector<InterfaceFlux> overset_interface_flux(const FvContext& fv, std::span<const scalar> phi) {
    const CellCoupling* c = fv.cell_coupling();
    if (!c) return {};
    const auto own = fv.mesh().owner();
    const auto nei = fv.mesh().neighbour();
    label nz = 1;
    for (const label z : c->zones) nz = std::max(nz, z + 1);
    std::vector<InterfaceFlux> out(static_cast<std::size_t>(nz));
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const bool co = c->calculated(own[f]), cn = c->calculated(nei[f]);
        if (co == cn) continue;
        const label cell = co ? own[f] : nei[f];
        const scalar out_flux = co ? phi[f] : -phi[f];
        auto& z = out[c->zones.empty() ? 0 : static_cast<std::size_t>(c->zones[static_cast<std::size_t>(cell)])];
        z.net += out_flux;
        z.magnitude += std::abs(out_flux);
    }
    for (auto& z : out) {
        z.net = fv.comm().sum(z.net);
        z.magnitude = fv.comm().sum(z.magnitude);
    }
    return out;
}

CourantNumber courant_number(const FvContext& fv, std::span<const scalar> phi, std::span<const scalar> mask) {
    const auto sum_phi = fvc::surface_sum_mag(fv, phi);
    const auto V = fv.mesh().cell_volumes();
    CourantNumber co;
    scalar total_phi = 0, total_v = 0;
    for (std::size_t i = 0; i < V.size(); ++i) {
        const scalar s = mask.empty() ? sum_phi[i] : mask[i] * sum_phi[i];
        co.max = std::max(co.max, s / V[i]);
        total_phi += s;
        total_v += V[i];
    }
    const Communicator& comm = fv.comm();
    const scalar dt = fv.time().delta_t();
    co.max = 0.5 * dt * comm.max(co.max);
    co.mean = 0.5 * dt * comm.sum(total_phi) / comm.sum(total_v);
    return co;
}

}  // namespace froude
