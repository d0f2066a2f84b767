#include "froude/core/turbulence/k_omega_sst.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"
#include "froude/core/turbulence/wall_distance.hpp"

namespace froude {

KOmegaSST::KOmegaSST(const TurbulenceContext& ctx, const Dict& ras)
    : EddyViscosityModel(ctx, ras, "kOmegaSST",
                         {{"alphaK1", 0.85}, {"alphaK2", 1.0}, {"alphaOmega1", 0.5}, {"alphaOmega2", 0.856}, {"gamma1", 5.0 / 9.0},
                          {"gamma2", 0.44}, {"beta1", 0.075}, {"beta2", 0.0828}, {"betaStar", 0.09}, {"a1", 0.31}, {"b1", 1.0}, {"c1", 10.0}}),
      k_(read_field("k", "[0 2 -2 0 0 0 0]", "0.375")),
      omega_(read_field("omega", "[0 0 -1 0 0 0 0]", "440.15")),
      y_(wall_distance(ctx.fv.mesh(), ctx.fv.comm())) {
    F3_ = coeff_switch("F3", false);
    c_ = {coeff("alphaK1"), coeff("alphaK2"), coeff("alphaOmega1"), coeff("alphaOmega2"), coeff("gamma1"), coeff("gamma2"),
          coeff("beta1"),   coeff("beta2"),   coeff("betaStar"),    coeff("a1"),          coeff("b1"),     coeff("c1")};
    lookup_ = {&k_, &omega_, &nut_};
    print_coeffs();
    ctx_.log.line("Calculating wall distance: exact distance to the wall faces (AABB tree)");
    bound(k_, k_min_);
    bound(omega_, omega_min_);
    const auto gradU = fvc::grad(ctx_.fv, ctx_.U, "grad(U)");
    correct_nut(S2(gradU), F23());
    declare_transport({&k_, &omega_}, true);
}

std::vector<scalar> KOmegaSST::S2(std::span<const Tensor> gradU) {
    std::vector<scalar> s(gradU.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = 2 * mag_sqr(symm(gradU[i]));
    return s;
}

std::vector<scalar> KOmegaSST::F1(std::span<const scalar> CDkOmega) const {
    const auto k = k_.cells(), w = omega_.cells();
    const scalar betaStar = c_.betaStar, alphaOmega2 = c_.alphaOmega2;
    std::vector<scalar> f(k.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const scalar y = y_[i], nu = nu_cell(i);
        const scalar cd = std::max(CDkOmega[i], 1e-10);
        const scalar arg = std::min(std::min(std::max(std::sqrt(k[i]) / (betaStar * w[i] * y), 500 * nu / (y * y * w[i])),
                                             4 * alphaOmega2 * k[i] / (cd * y * y)),
                                    10.0);
        f[i] = std::tanh(arg * arg * arg * arg);
    }
    return f;
}

std::vector<scalar> KOmegaSST::F23() const {
    const auto k = k_.cells(), w = omega_.cells();
    const scalar betaStar = c_.betaStar;
    std::vector<scalar> f(k.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const scalar y = y_[i], nu = nu_cell(i);
        const scalar arg2 = std::min(std::max(2 * std::sqrt(k[i]) / (betaStar * w[i] * y), 500 * nu / (y * y * w[i])), 100.0);
        f[i] = std::tanh(arg2 * arg2);
        if (F3_) {
            const scalar arg3 = std::min(150 * nu / (w[i] * y * y), 10.0);
            f[i] *= 1 - std::tanh(arg3 * arg3 * arg3 * arg3);
        }
    }
    return f;
}

void KOmegaSST::correct_nut(std::span<const scalar> S2, std::span<const scalar> F23) {
    const scalar a1 = c_.a1, b1 = c_.b1;
    auto nut = nut_.cells();
    const auto k = k_.cells(), w = omega_.cells();
    for (std::size_t i = 0; i < nut.size(); ++i) nut[i] = a1 * k[i] / std::max(a1 * w[i], b1 * F23[i] * std::sqrt(S2[i]));
    // Patches without a wall function: the formula with the boundary k and omega, F23 and S of the cell.
    finish_nut(k_, omega_, [&](scalar kb, scalar wb, std::size_t c) { return a1 * kb / std::max(a1 * wb, b1 * F23[c] * std::sqrt(S2[c])); });
}

void KOmegaSST::mesh_moved() {
    y_ = wall_distance(ctx_.fv.mesh(), ctx_.fv.comm());
    EddyViscosityModel::mesh_moved();
}

void KOmegaSST::correct(const SolveRecorder& record, bool final) {
    final_ = final;
    const FvContext& fv = ctx_.fv;
    const auto n = k_.cells().size();
    const BcContext bc = bc_context();
    const std::vector<scalar> divU = fvc::div(fv, ctx_.phi.faces());
    const auto gradU = fvc::grad(fv, ctx_.U, "grad(U)");
    const std::vector<scalar> s2 = S2(gradU);
    std::vector<scalar> GbyNu0(n), G(n);
    for (std::size_t i = 0; i < n; ++i) {
        GbyNu0[i] = double_dot(gradU[i], dev(two_symm(gradU[i])));
        G[i] = nut_.cells()[i] * GbyNu0[i];
    }
    // Wall functions set omega and G in the wall cells.
    const auto fixed = apply_cell_wall_functions(omega_, k_.cells(), G);
    k_.correct_boundary(bc);
    omega_.correct_boundary(bc);

    const auto grad_k = fvc::grad(fv, k_, "grad(k)");
    const auto grad_w = fvc::grad(fv, omega_, "grad(omega)");
    std::vector<scalar> CDkOmega(n);
    for (std::size_t i = 0; i < n; ++i) CDkOmega[i] = 2 * c_.alphaOmega2 * dot(grad_k[i], grad_w[i]) / omega_.cells()[i];
    const std::vector<scalar> f1 = F1(CDkOmega), f23 = F23();
    const scalar betaStar = c_.betaStar, a1 = c_.a1, b1 = c_.b1, c1 = c_.c1;
    const auto own = fv.mesh().owner();
    auto face_F1 = [&](std::size_t p, std::size_t i) {
        return f1[static_cast<std::size_t>(own[static_cast<std::size_t>(fv.mesh().patches()[p].start) + i])];
    };
    {
        std::vector<scalar> inv_sigma(n), susp_div(n), susp_cd(n), sp(n), su(n);
        const auto w = omega_.cells();
        for (std::size_t i = 0; i < n; ++i) {
            inv_sigma[i] = blend(f1[i], c_.alphaOmega1, c_.alphaOmega2);
            const scalar gamma = blend(f1[i], c_.gamma1, c_.gamma2), beta = blend(f1[i], c_.beta1, c_.beta2);
            const scalar GbyNu = std::min(GbyNu0[i], c1 / a1 * betaStar * w[i] * std::max(a1 * w[i], b1 * f23[i] * std::sqrt(s2[i])));
            su[i] = gamma * GbyNu;
            susp_div[i] = 2.0 / 3.0 * gamma * divU[i];
            susp_cd[i] = (f1[i] - 1) * CDkOmega[i] / w[i];
            sp[i] = beta * w[i];
        }
        const auto D = diffusivity("DomegaEff", inv_sigma, [&](std::size_t p, std::size_t i) { return blend(face_F1(p, i), c_.alphaOmega1, c_.alphaOmega2); });
        // Two SuSp terms, each implicit where its own coefficient is positive (as OpenFOAM's).
        auto eqn = fvm::ddt(fv, omega_, "ddt(omega)") + fvm::div(fv, ctx_.phi, omega_, "div(phi,omega)") -
                   fvm::laplacian(fv, D, omega_, "laplacian(DomegaEff,omega)") + fvm::SuSp(fv, susp_div, omega_) +
                   fvm::Sp(fv, sp, omega_) + fvm::SuSp(fv, susp_cd, omega_) == su;
        solve(eqn, fixed, record);
        bound(omega_, omega_min_);
    }
    {
        std::vector<scalar> inv_sigma(n), susp(n), sp(n), Pk(n);
        const auto k = k_.cells(), w = omega_.cells();
        for (std::size_t i = 0; i < n; ++i) {
            inv_sigma[i] = blend(f1[i], c_.alphaK1, c_.alphaK2);
            Pk[i] = std::min(G[i], c1 * betaStar * k[i] * w[i]);
            susp[i] = 2.0 / 3.0 * divU[i];
            sp[i] = betaStar * w[i];
        }
        const auto D = diffusivity("DkEff", inv_sigma, [&](std::size_t p, std::size_t i) { return blend(face_F1(p, i), c_.alphaK1, c_.alphaK2); });
        auto eqn = fvm::ddt(fv, k_, "ddt(k)") + fvm::div(fv, ctx_.phi, k_, "div(phi,k)") - fvm::laplacian(fv, D, k_, "laplacian(DkEff,k)") +
                   fvm::SuSp(fv, susp, k_) + fvm::Sp(fv, sp, k_) == Pk;
        solve(eqn, {}, record);
        bound(k_, k_min_);
    }
    correct_nut(s2, f23);
}

}  // namespace froude
