#pragma once
// Transport of the phase fraction alpha1 with interface compression (OpenFOAM v1912's alphaEqn.H
// for interFoam):
//     ddt(alpha) + div(phi alpha) + div(phir alpha (1 - alpha)) = 0,   phir = cAlpha |phi/|S_f|| nHatf,
// the compression flux phir zero on non-coupled boundary faces. The high-order flux is
//     F = flux(phi, alpha, div(phi,alpha)) + flux(-flux(-phir, 1 - alpha, div(phirb,alpha)), alpha, div(phirb,alpha)),
// bounded by MULES: explicitly (MULES::explicitSolve, nAlphaCorr passes from alpha^n), or with
// MULESCorr a bounded implicit Euler-upwind predictor corrected by the limited difference
// (CMULES, nAlphaCorr passes, the second and later under-relaxed by 1/2). Afterwards the mass flux
// of the momentum equation is rhoPhi = F (rho1 - rho2) + phi rho2.
// Keys of the `"alpha.water.*"` solver dictionary: nAlphaCorr, nAlphaSubCycles (the sub-cycling
// itself is TwoPhaseFlow::solve_alpha's), cAlpha, MULESCorr, nLimiterIter and the limiter's keys
// (mules.hpp), and the linear solver's for the predictor. ddt(alpha) Euler or CrankNicolson psi
// (interFoam's off-centred flux phiCN = cn phi + (1 - cn) phi^n, cn = 1/(1 + psi); the momentum
// equation's mass flux then takes phiCN, as interFoam's with Euler ddt(rho,U)). On overset meshes,
// `receptorFractions plane | weights` (Froude's key, default plane) chooses how receptors take
// their fractions after each MULES pass.
#include <vector>

#include "froude/core/output/log.hpp"
#include "froude/vof/interface_properties.hpp"
#include "froude/vof/mules.hpp"
#include "froude/vof/two_phase_mixture.hpp"

namespace froude {

/// How an overset receptor takes its fraction: from the plane its donors' interface defines
/// (receptor_fraction.hpp; the default), or as the weighted mean of the donors' fractions.
enum class ReceptorFractions { plane, weights };

struct AlphaControls {
    int n_alpha_corr = 1;
    int n_alpha_subcycles = 1;
    scalar c_alpha = 0;
    bool mules_corr = false;
    mules::Controls limiter;
    ReceptorFractions receptor_fractions = ReceptorFractions::plane;  ///< `receptorFractions plane | weights;` (overset)
    /// Reads the keys of the phase fraction's solver dictionary (InputError naming the key).
    static AlphaControls from_dict(const Dict& d);
};

class AlphaEquation {
public:
    /// `solvers`: fvSolution's solvers dictionary. Checks the ddt(alpha) scheme.
    AlphaEquation(const FvContext& fv, const Dict& solvers, const TwoPhaseMixture& mixture, Log& log);

    const AlphaControls& controls() const { return controls_; }

    /// Advances alpha1 over the current step with the volumetric flux phi (phi_old: the step's
    /// start, for CrankNicolson), updating the interface (nHatf, K) as it goes; `final` selects
    /// the Final solver of the predictor.
    void solve(VolField<scalar>& alpha1, std::span<const scalar> phi, std::span<const scalar> phi_old, InterfaceProperties& interface,
               bool final, const BcContext& ctx);
    /// A run continued from a restart: CrankNicolson is off-centred from its first step (interFoam's alphaRestart).
    void set_continuing(bool c) { continuing_ = c; }

    /// The limited flux of alpha1 of the last solve (all faces).
    std::span<const scalar> alpha_phi() const { return alpha_phi_; }
    /// rhoPhi = alphaPhi (rho1 - rho2) + phi rho2 of the last solve (all faces).
    std::span<const scalar> rho_phi() const { return rho_phi_; }
    /// Sets rhoPhi = interpolate(rho) phi before the first step (interFoam's createFields).
    void set_rho_phi(std::vector<scalar> rho_phi) { rho_phi_ = std::move(rho_phi); }

    /// "Phase-1 volume fraction = 0.130194  Min(alpha.water) = 0  Max(alpha.water) = 1"
    std::string summary(const VolField<scalar>& alpha1) const;

private:
    /// Overset meshes: the receptors' fractions from their donors, in [0, 1]; boundary re-evaluated.
    void interpolate_receptors(VolField<scalar>& alpha1, const BcContext& ctx) const;
    const FvContext& fv_;
    const Dict& solvers_;
    const TwoPhaseMixture& mixture_;
    Log& log_;
    AlphaControls controls_;
    std::vector<scalar> alpha_phi_, rho_phi_;
    scalar oc_coeff_ = 0;  ///< CrankNicolson's psi for ddt(alpha); 0 for Euler
    bool continuing_ = false;
};

}  // namespace froude
