#pragma once
// Fifth-order Stokes waves (Fenton 1985, "A fifth-order Stokes theory for steady waves", J. Waterway, Port,
// Coastal and Ocean Eng. 111; the coefficients of its Table 1 with the corrections of Fenton 1990), in the
// frame with no mean Eulerian current (Fenton's first definition of the wave speed), plus the uniform current.
// With eps = k H / 2, theta = k x' - omega t + phase, S = sech(2 k h) and y = z + h the height above the bed:
//   k eta = eps cos(theta) + eps^2 B22 cos(2 theta) + eps^3 B31 (cos(theta) - cos(3 theta))
//         + eps^4 (B42 cos(2 theta) + B44 cos(4 theta)) + eps^5 (-(B53 + B55) cos(theta) + B53 cos(3 theta) + B55 cos(5 theta)),
//   u = U_c + C0 sqrt(g/k) sum_i eps^i sum_j j A_ij cosh(j k y) cos(j theta),   w likewise with sinh and sin,
//   omega = k U_c + sqrt(g k) (C0 + eps^2 C2 + eps^4 C4)     (solved for k by Newton's method).
// OpenFOAM v1912's StokesV is Skjelbreia & Hendrickson's (1960) fifth-order theory; the two agree to fifth order
// in eps. Stokes theory suits depths where the Ursell number H L^2 / h^3 stays below about 40.
#include <array>

#include "froude/vof/waves/wave_theory.hpp"

namespace froude::vof {

class StokesFifth : public WaveTheory {
public:
    explicit StokesFifth(const WaveParameters& p);
    std::string type() const override { return "StokesV"; }
    scalar elevation(scalar x, scalar y, scalar t) const override;
    Vec3 velocity(const Vec3& p, scalar t) const override;

    scalar k() const { return k_; }
    scalar wavelength() const;
    /// The wave speed relative to the current, sqrt(g/k) (C0 + eps^2 C2 + eps^4 C4).
    scalar celerity() const;
    /// Amplitudes of cos(j theta), j = 1..5, in k eta (Fenton's E_j).
    const std::array<scalar, 5>& elevation_harmonics() const { return e_; }

private:
    scalar k_ = 0, omega_ = 0, eps_ = 0, c0_ = 0;
    std::array<scalar, 5> e_{};   ///< k eta harmonics
    std::array<scalar, 5> a_{};   ///< velocity harmonics: u = C0 sqrt(g/k) sum_j a_j cosh(j k y) cos(j theta)
};

/// Fenton's dispersion relation solved for k: omega = k U + sqrt(g k) (C0 + eps^2 C2 + eps^4 C4), eps = k H / 2.
scalar stokes_fifth_wave_number(scalar omega, scalar H, scalar h, scalar g, scalar current = 0);

}  // namespace froude::vof
