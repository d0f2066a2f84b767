#pragma once
// Menter's SST k-omega model in the 2003 form (Menter, Kuntz & Langtry 2003), as OpenFOAM's kOmegaSST:
//     ddt(k) + div(phi, k) - laplacian(nu + alphaK nut, k) = min(G, c1 betaStar k omega) - (2/3) div(U) k - betaStar omega k
//     ddt(omega) + div(phi, omega) - laplacian(nu + alphaOmega nut, omega)
//         = gamma min(G/nu_t, (c1/a1) betaStar omega max(a1 omega, b1 F23 S)) - (2/3) gamma div(U) omega
//           - beta omega^2 - (F1 - 1) CDkOmega
//     nut = a1 k / max(a1 omega, b1 F23 S),   S = sqrt(2 symm(grad U) && symm(grad U))
// with CDkOmega = 2 alphaOmega2 grad k . grad omega / omega and the blending functions
//     F1 = tanh(min(min(max(sqrt(k)/(betaStar omega y), 500 nu/(y^2 omega)), 4 alphaOmega2 k/(max(CDkOmega, 1e-10) y^2)), 10)^4)
//     F2 = tanh(min(max(2 sqrt(k)/(betaStar omega y), 500 nu/(y^2 omega)), 100)^2)
//     F3 = 1 - tanh(min(150 nu/(omega y^2), 10)^4)   (only with F3 on; F23 = F2 F3, else F2)
// Each of alphaK, alphaOmega, gamma, beta blends its inner (1) and outer (2) value by F1. y is the
// exact wall distance (wall_distance.hpp). Coefficients as OpenFOAM's defaults.
#include "froude/core/turbulence/eddy_viscosity.hpp"

namespace froude {

class KOmegaSST : public EddyViscosityModel {
public:
    KOmegaSST(const TurbulenceContext& ctx, const Dict& ras);
    std::string type() const override { return "kOmegaSST"; }
    void start_step() override { store_old_times({&k_, &omega_}); }
    /// Also the cells' wall distance (F1, F2, F3 use it), exact again for the walls' new places.
    void mesh_moved() override;
    void correct(const SolveRecorder& record, bool final) override;
    std::vector<VolField<scalar>*> fields() override { return {&k_, &omega_, &nut_}; }
    /// Wall distance of the cell centres.
    const std::vector<scalar>& y() const { return y_; }

private:
    std::vector<scalar> F1(std::span<const scalar> CDkOmega) const;
    std::vector<scalar> F23() const;
    /// 2 |symm(grad U)|^2 per cell.
    static std::vector<scalar> S2(std::span<const Tensor> gradU);
    void correct_nut(std::span<const scalar> S2, std::span<const scalar> F23);
    static scalar blend(scalar F1, scalar inner, scalar outer) { return F1 * (inner - outer) + outer; }
    /// The coefficients, looked up once (the loops over cells use them).
    struct Coeffs {
        scalar alphaK1, alphaK2, alphaOmega1, alphaOmega2, gamma1, gamma2, beta1, beta2, betaStar, a1, b1, c1;
    };
    Coeffs c_{};
    VolField<scalar> k_, omega_;
    std::vector<scalar> y_;
    bool F3_ = false;
};

}  // namespace froude
