#pragma once
// Interface geometry from the phase fraction (OpenFOAM's interfaceProperties):
//     n_f = (grad alpha)_f / (|(grad alpha)_f| + deltaN),   nHatf = n_f . S_f,
//     K = -div(nHatf)                      (curvature, per cell),
//     f_sigma = (sigma K)_f snGrad(alpha)  (surface tension per face, CSF),
// deltaN = 1e-8 / (mean cell volume)^(1/3). grad alpha by gradSchemes' `nHat`; on boundary faces
// (grad alpha)_b is the owner cell's gradient with its normal part taken from the boundary
// condition. cAlpha (the compression coefficient) is read from the phase fraction's solver
// dictionary, as OpenFOAM does. On walls with constantAlphaContactAngle the face normal is turned
// to the contact angle (it then bends K in the wall cells) and the wall's alpha gradient follows
// it (OpenFOAM's correctContactAngle).
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

class InterfaceProperties {
public:
    InterfaceProperties(const FvContext& fv, scalar sigma, scalar c_alpha);

    /// Recomputes nHatf and K from alpha (OpenFOAM's correct()); sets the gradient of alpha's
    /// contact-angle walls.
    void correct(VolField<scalar>& alpha1);

    /// Takes back nHatf and K saved by an earlier run (exact restart).
    void restore(std::span<const double> nHatf, std::span<const double> K);

    scalar c_alpha() const { return c_alpha_; }
    scalar sigma() const { return sigma_; }
    /// n_f . S_f on every face (zero on empty patches).
    std::span<const scalar> nHatf() const { return nHatf_; }
    /// Curvature per cell.
    std::span<const scalar> K() const { return K_; }
    /// (sigma K)_f snGrad(alpha) on every face (zero when sigma is zero).
    std::vector<scalar> surface_tension_force(const VolField<scalar>& alpha1) const;
    /// 1 in cells with 0.01 <= alpha <= 0.99, else 0 (OpenFOAM's nearInterface).
    static std::vector<scalar> near_interface(const VolField<scalar>& alpha1);

private:
    /// Turns the face normals nHatfv on contact-angle walls and gives those walls their gradient.
    void correct_contact_angles(VolField<scalar>& alpha1, std::span<const Vec3> gradf, std::span<Vec3> nHatfv) const;

    const FvContext& fv_;
    scalar sigma_, c_alpha_, delta_n_;
    std::vector<scalar> nHatf_, K_;
};

}  // namespace froude
