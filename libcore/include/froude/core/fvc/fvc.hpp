#pragma once
// Explicit finite-volume operators: fields in, fields out (cell values or values on all faces,
// internal faces first). Scheme keys as OpenFOAM spells them.
//   interpolate(vf)   face values by the interpolationSchemes entry `key`
//   flux(U)           S_f . U_f (U_f by the interpolation scheme `key`)
//   div(phi)          sum_f phi_f / V (outward flux per unit volume)
//   grad(vf)          cell gradient by the gradSchemes entry `key`
//   sn_grad(vf)       face-normal gradient by the snGradSchemes entry `key`
//   ddt_corr(U, phi)  the ddt flux correction of Rhie-Chow interpolation (OpenFOAM's ddtCorr):
//                     beta (c1 phi^n - c2 phi^{n-1} - S_f . (c1 U^n - c2 U^{n-1})_f) / dt,
//                     beta = 1 - min(|phi^n - S_f . U^n_f| / |phi^n|, 1), zero where U is fixed
#include <string>
#include <vector>

#include "froude/core/schemes/fv_context.hpp"
#include "froude/core/schemes/sn_grad_scheme.hpp"

namespace froude::fvc {

template <class T>
std::vector<T> interpolate(const FvContext& fv, const VolField<T>& vf, const std::string& key);

std::vector<scalar> flux(const FvContext& fv, const VolField<Vec3>& U, const std::string& key);

std::vector<scalar> div(const FvContext& fv, std::span<const scalar> phi);

/// phi_f psi_f on every face (OpenFOAM's fvc::flux(phi, psi, name)): psi_f by the convection
/// scheme `key` of divSchemes (`Gauss vanLeer`) with the flux phi; the BC's values on boundary
/// faces, zero on empty patches.
std::vector<scalar> flux(const FvContext& fv, std::span<const scalar> phi, const VolField<scalar>& psi, const std::string& key);

/// Cell vectors from face fluxes (OpenFOAM's fvc::reconstruct):
///     U = (sum_f S_f S_f / |S_f|)^-1 . sum_f (S_f / |S_f|) phi_f
/// over every face of the cell but empty ones; components not solved (2-D, 1-D) are zero.
std::vector<Vec3> reconstruct(const FvContext& fv, std::span<const scalar> phi);

template <class T>
std::vector<grad_t<T>> grad(const FvContext& fv, const VolField<T>& vf, const std::string& key);

template <class T>
std::vector<T> sn_grad(const FvContext& fv, const VolField<T>& vf, const std::string& key);

/// The explicit non-orthogonal part of `scheme`'s snGrad on every internal face,
/// k . (grad vf)_f (gradient by gradSchemes' `grad(<name>)`, linearly interpolated), limited to
/// psi/(1-psi) of the uncorrected part for `limited psi`; `delta_coeffs` are the scheme's. When vf
/// has coupled (processor) patches the result covers every face: their faces get the same
/// correction with the gradient across them, other boundary faces zero.
template <class T>
std::vector<T> sn_grad_correction(const FvContext& fv, const VolField<T>& vf, const SnGradScheme& scheme,
                                  std::span<const scalar> delta_coeffs);

std::vector<scalar> ddt_corr(const FvContext& fv, const VolField<Vec3>& U, const SurfaceField<scalar>& phi, const std::string& key);
/// On a moving mesh (OpenFOAM's ddtCorr(U, Uf)): the old fluxes are S_f . Uf^old at the current
/// geometry, Uf the face velocity kept with its old levels. Euler and backward. The coupling
/// coefficient weighs the correction against the old flux relative to the moving faces (OpenFOAM
/// takes the absolute flux), which keeps the scheme Galilean invariant: a mesh translating with
/// the flow sees the flow of the mesh at rest.
std::vector<scalar> ddt_corr(const FvContext& fv, const VolField<Vec3>& U, const SurfaceField<Vec3>& Uf, const std::string& key);

/// div(nu dev2(T(grad U))) per cell: the explicit part of the Newtonian stress divergence of
/// pimpleFoam and simpleFoam (OpenFOAM's laminar divDevSigma; zero for exactly incompressible,
/// constant-nu flow, not numerically). grad U by `grad_key`, the divergence by `div_key`
/// (`Gauss linear`); on boundary faces the gradient is corrected to the BC's normal gradient,
/// grad_b = grad_P + n (snGrad_b - n . grad_P), as OpenFOAM's Gauss gradient does.
std::vector<Vec3> div_dev2_transpose(const FvContext& fv, scalar nu, const VolField<Vec3>& U, const std::string& grad_key,
                                     const std::string& div_key);
/// The same with a coefficient per cell and boundary face (interFoam's rho nuEff): the stress
/// mu dev2(T(grad U)) is formed in the cells and interpolated.
std::vector<Vec3> div_dev2_transpose(const FvContext& fv, const VolField<scalar>& mu, const VolField<Vec3>& U, const std::string& grad_key,
                                     const std::string& div_key);

/// sum over each cell's faces of |phi| (for the Courant number), per cell.
std::vector<scalar> surface_sum_mag(const FvContext& fv, std::span<const scalar> phi);

}  // namespace froude::fvc
