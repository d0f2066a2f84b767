#pragma once
// Implicit finite-volume operators: each returns the FvMatrix of one term, discretised with the
// scheme its fvSchemes key names (the key is spelled as OpenFOAM spells it for the same term, so
// OpenFOAM's fvSchemes files work unmodified).
//   ddt(psi)              V (c0 psi - c1 psi^n + c2 psi^{n-1}) / dt       (ddt_scheme.hpp)
//   ddt(rho, psi)         V (c0 rho psi - c1 rho^n psi^n + c2 rho^{n-1} psi^{n-1}) / dt
//   div(phi, psi)         sum_f phi_f psi_f, psi_f from the convection scheme; `bounded Gauss`
//                         subtracts psi div(phi) (for steady or non-conservative transport)
//   laplacian(gamma, psi) sum_f gamma_f |S_f| snGrad(psi)_f, with the snGrad scheme's explicit
//                         non-orthogonal correction in the source
//   Sp(rho, psi)          V rho psi (implicit);  Su(s, psi): the explicit source V s
//   SuSp(rho, psi)        V rho psi, implicit where rho > 0, explicit where rho < 0
#include <string>

#include "froude/core/fvm/fv_matrix.hpp"

namespace froude::fvm {

template <class T>
FvMatrix<T> ddt(const FvContext& fv, VolField<T>& psi, const std::string& key);
/// With a given scheme instead of fvSchemes' (interFoam's implicit alpha predictor is Euler
/// whatever ddt(alpha) says).
template <class T>
FvMatrix<T> ddt(const FvContext& fv, VolField<T>& psi, const DdtScheme& scheme);

/// Variable density (rho keeps its old-time levels as psi does); Euler and backward.
template <class T>
FvMatrix<T> ddt(const FvContext& fv, const VolField<scalar>& rho, VolField<T>& psi, const std::string& key);

template <class T>
FvMatrix<T> div(const FvContext& fv, const SurfaceField<scalar>& phi, VolField<T>& psi, const std::string& key);
/// With a scheme the code chooses (MULES' implicit upwind predictor), not one from fvSchemes.
template <class T>
FvMatrix<T> div(const FvContext& fv, std::span<const scalar> flux, VolField<T>& psi, const InterpolationScheme<T>& scheme);

/// Constant diffusivity.
template <class T>
FvMatrix<T> laplacian(const FvContext& fv, scalar gamma, VolField<T>& psi, const std::string& key);
/// Diffusivity per cell, interpolated to faces by the laplacian scheme's interpolation.
template <class T>
FvMatrix<T> laplacian(const FvContext& fv, const VolField<scalar>& gamma, VolField<T>& psi, const std::string& key);
/// Diffusivity per face (all faces).
template <class T>
FvMatrix<T> laplacian(const FvContext& fv, std::span<const scalar> gamma_faces, VolField<T>& psi, const std::string& key);

template <class T>
FvMatrix<T> Sp(const FvContext& fv, std::span<const scalar> rho, VolField<T>& psi);
template <class T>
FvMatrix<T> Su(const FvContext& fv, std::span<const T> s, VolField<T>& psi);
template <class T>
FvMatrix<T> SuSp(const FvContext& fv, std::span<const scalar> rho, VolField<T>& psi);

}  // namespace froude::fvm
