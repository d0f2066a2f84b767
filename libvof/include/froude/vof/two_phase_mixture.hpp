#pragma once
// Two immiscible, incompressible Newtonian phases (OpenFOAM's incompressibleTwoPhaseMixture), read
// from constant/transportProperties:
//     phases (water air);
//     water { transportModel Newtonian; nu 1e-06; rho 1000; }
//     air   { transportModel Newtonian; nu 1.48e-05; rho 1; }
//     sigma 0.07;
// Phase 1 (the first named) is the one whose fraction alpha.<phase1> is transported. The mixture
// density is alpha rho1 + (1 - alpha) rho2 (alpha as it is); its viscosity takes alpha clipped to
// [0, 1]: mu = a rho1 nu1 + (1 - a) rho2 nu2, nu = mu / (a rho1 + (1 - a) rho2).
#include <string>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/types.hpp"

namespace froude {

struct Phase {
    std::string name;
    scalar nu = 0;   ///< kinematic viscosity, m^2/s
    scalar rho = 0;  ///< density, kg/m^3
};

class TwoPhaseMixture {
public:
    /// InputError naming the key for a missing phase, a non-Newtonian model, nu or rho <= 0, sigma < 0.
    explicit TwoPhaseMixture(const Dict& transport_properties);

    const Phase& phase1() const { return phase1_; }
    const Phase& phase2() const { return phase2_; }
    scalar sigma() const { return sigma_; }
    /// "alpha.water"
    std::string alpha1_name() const { return "alpha." + phase1_.name; }

    scalar rho(scalar alpha1) const { return alpha1 * phase1_.rho + (1 - alpha1) * phase2_.rho; }
    /// Mixture kinematic viscosity (alpha clipped).
    scalar nu(scalar alpha1) const;
    /// rho nu with the unclipped density, as interFoam's (rho*nuEff) for laminar flow.
    scalar rho_nu(scalar alpha1) const { return rho(alpha1) * nu(alpha1); }

private:
    Phase phase1_, phase2_;
    scalar sigma_ = 0;
};

}  // namespace froude
