#pragma once
// The standard k-epsilon model (Launder & Spalding 1974) as OpenFOAM's kEpsilon:
//     ddt(k) + div(phi, k) - laplacian(nu + nut/sigmak, k) = G - (2/3) div(U) k - (epsilon/k) k
//     ddt(eps) + div(phi, eps) - laplacian(nu + nut/sigmaEps, eps)
//         = C1 G eps/k - ((2/3) C1 - C3) div(U) eps - C2 (eps/k) eps
//     nut = Cmu k^2 / eps,   G = nut (dev(twoSymm(grad U)) && grad U)
// Coefficients Cmu 0.09, C1 1.44, C2 1.92, C3 0, sigmak 1.0, sigmaEps 1.3. The epsilon equation is
// solved first, then k; epsilon and k are bounded below by epsilonMin and kMin.
#include "froude/core/turbulence/eddy_viscosity.hpp"

namespace froude {

class KEpsilon : public EddyViscosityModel {
public:
    KEpsilon(const TurbulenceContext& ctx, const Dict& ras);
    std::string type() const override { return "kEpsilon"; }
    void start_step() override { store_old_times({&k_, &epsilon_}); }
    void correct(const SolveRecorder& record, bool final) override;
    std::vector<VolField<scalar>*> fields() override { return {&k_, &epsilon_, &nut_}; }

private:
    void correct_nut();
    VolField<scalar> k_, epsilon_;
};

}  // namespace froude
