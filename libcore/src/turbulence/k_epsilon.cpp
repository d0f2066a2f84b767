#include "froude/core/turbulence/k_epsilon.hpp"

#include "froude/core/fvc/fvc.hpp"
#include "froude/core/fvm/fvm.hpp"

namespace froude {

KEpsilon::KEpsilon(const TurbulenceContext& ctx, const Dict& ras)
    : EddyViscosityModel(ctx, ras, "kEpsilon", {{"Cmu", 0.09}, {"C1", 1.44}, {"C2", 1.92}, {"C3", 0.0}, {"sigmak", 1.0}, {"sigmaEps", 1.3}}),
      k_(read_field("k", "[0 2 -2 0 0 0 0]", "0.375")),
      epsilon_(read_field("epsilon", "[0 2 -3 0 0 0 0]", "14.855")) {
    lookup_ = {&k_, &epsilon_, &nut_};
    print_coeffs();
    bound(k_, k_min_);
    bound(epsilon_, epsilon_min_);
    correct_nut();
    declare_transport({&k_, &epsilon_}, false);
}

void KEpsilon::correct_nut() {
    const scalar Cmu = coeff("Cmu");
    auto nut = nut_.cells();
    const auto k = k_.cells(), eps = epsilon_.cells();
    for (std::size_t i = 0; i < nut.size(); ++i) nut[i] = Cmu * k[i] * k[i] / eps[i];
    // Patches without a wall function: the formula with the boundary k and epsilon (calculated).
    finish_nut(k_, epsilon_, [Cmu](scalar kb, scalar eb, std::size_t) { return Cmu * kb * kb / eb; });
}

void KEpsilon::correct(const SolveRecorder& record, bool final) {
    final_ = final;
    const FvContext& fv = ctx_.fv;
    const auto n = k_.cells().size();
    const BcContext bc = bc_context();
    const std::vector<scalar> divU = fvc::div(fv, ctx_.phi.faces());
    const auto gradU = fvc::grad(fv, ctx_.U, "grad(U)");
    std::vector<scalar> G(n);
    for (std::size_t i = 0; i < n; ++i) G[i] = nut_.cells()[i] * double_dot(dev(two_symm(gradU[i])), gradU[i]);

    // Wall functions set epsilon and G in the wall cells.
    const auto fixed = apply_cell_wall_functions(epsilon_, k_.cells(), G);
    k_.correct_boundary(bc);
    epsilon_.correct_boundary(bc);

    const scalar C1 = coeff("C1"), C2 = coeff("C2"), C3 = coeff("C3");
    {
        const scalar inv = 1.0 / coeff("sigmaEps");
        const std::vector<scalar> inv_sigma(n, inv);
        const auto D = diffusivity("DepsilonEff", inv_sigma, [inv](std::size_t, std::size_t) { return inv; });
        std::vector<scalar> susp(n), sp(n), su(n);
        const auto k = k_.cells(), eps = epsilon_.cells();
        for (std::size_t i = 0; i < n; ++i) {
            susp[i] = (2.0 / 3.0 * C1 - C3) * divU[i];
            sp[i] = C2 * eps[i] / k[i];
            su[i] = C1 * G[i] * eps[i] / k[i];
        }
        auto eqn = fvm::ddt(fv, epsilon_, "ddt(epsilon)") + fvm::div(fv, ctx_.phi, epsilon_, "div(phi,epsilon)") -
                   fvm::laplacian(fv, D, epsilon_, "laplacian(DepsilonEff,epsilon)") + fvm::SuSp(fv, susp, epsilon_) +
                   fvm::Sp(fv, sp, epsilon_) == su;
        solve(eqn, fixed, record);
        bound(epsilon_, epsilon_min_);
    }
    {
        const scalar inv = 1.0 / coeff("sigmak");
        const std::vector<scalar> inv_sigma(n, inv);
        const auto D = diffusivity("DkEff", inv_sigma, [inv](std::size_t, std::size_t) { return inv; });
        std::vector<scalar> susp(n), sp(n);
        const auto k = k_.cells(), eps = epsilon_.cells();
        for (std::size_t i = 0; i < n; ++i) {
            susp[i] = 2.0 / 3.0 * divU[i];
            sp[i] = eps[i] / k[i];
        }
        auto eqn = fvm::ddt(fv, k_, "ddt(k)") + fvm::div(fv, ctx_.phi, k_, "div(phi,k)") - fvm::laplacian(fv, D, k_, "laplacian(DkEff,k)") +
                   fvm::SuSp(fv, susp, k_) + fvm::Sp(fv, sp, k_) == G;
        solve(eqn, {}, record);
        bound(k_, k_min_);
    }
    correct_nut();
}

}  // namespace froude
