#pragma once
// The pieces every pressure-velocity algorithm shares (incompressible flow, VOF): OpenFOAM's
// constrainHbyA, constrainPressure, adjustPhi, continuityErrs and CourantNo, each a function of
// the fields it touches.
#include <span>
#include <string>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

struct CourantNumber {
    scalar mean = 0;
    scalar max = 0;
};

/// HbyA takes U's values on patches where U is not assignable (fixed values: walls, inlets).
void constrain_hbya(VolField<Vec3>& HbyA, const VolField<Vec3>& U);

/// fixedFluxPressure patches of p: the gradient that makes phi = phiHbyA - rAUf snGrad(p) |S_f|
/// equal the velocity condition's flux S_f . U_b (OpenFOAM's constrainPressure).
void constrain_pressure(VolField<scalar>& p, const VolField<Vec3>& U, std::span<const scalar> phiHbyA,
                        std::span<const scalar> rAUf);

/// OpenFOAM's adjustPhi: with the pressure level free, scales the adjustable outflow so that the
/// boundary fluxes balance (closed domains: nothing to do). NumericalError if that cannot work.
void adjust_phi(std::vector<scalar>& phi, const VolField<Vec3>& U, const Communicator& comm);

/// Continuity errors of the flux phi over one step (OpenFOAM's continuityErrs.H): sum local =
/// dt <|div phi|>_V, global = dt <div phi>_V, volume averages over the whole mesh (all processes);
/// on an overset mesh over the calculated cells only (receptors and holes have no continuity).
struct ContinuityErrors {
    scalar sum_local = 0;
    scalar global = 0;
};
ContinuityErrors continuity_errors(const FvContext& fv, std::span<const scalar> phi);

/// Overset meshes (fv.cell_coupling(); nothing to do otherwise): the receptors' values from their
/// donors, for a cell field set explicitly (U = HbyA - rAU grad p, HbyA, 1/A).
template <class T>
void interpolate_overset(const FvContext& fv, std::span<T> values);
/// Overset meshes: zero flux on faces that bound no calculated cell (OpenFOAM's faceMask).
void mask_overset_faces(const FvContext& fv, std::span<scalar> phi);

/// Overset meshes: per component grid, the net flux out of its calculated cells into its
/// receptors (the faces between the two) and the sum of those faces' |phi|. The background's net
/// is the run's mass imbalance (what enters the hole region its fringe encloses and does not come
/// back); a component's is its cells' summed continuity error. Empty on an ordinary mesh.
struct InterfaceFlux {
    scalar net = 0;
    scalar magnitude = 0;
};
std::vector<InterfaceFlux> overset_interface_flux(const FvContext& fv, std::span<const scalar> phi);

/// Courant numbers 0.5 sum_f |phi_f| dt / V (mean: volume-weighted, all processes). With `mask`
/// (one value per cell, 1 or 0) only masked cells count towards the maximum and the mean's sum
/// (OpenFOAM's interface Courant number weights by its nearInterface field this way).
CourantNumber courant_number(const FvContext& fv, std::span<const scalar> phi, std::span<const scalar> mask = {});

}  // namespace froude
