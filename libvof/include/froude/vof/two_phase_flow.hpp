#pragma once
// Two incompressible, immiscible phases with a sharp interface (OpenFOAM v1912's interFoam):
// the phase fraction alpha of phase 1 (alpha_equation.hpp), the mixture density
// rho = alpha rho1 + (1 - alpha) rho2, and in PIMPLE loops
//     ddt(rho U) + div(rhoPhi U) - div(rho nuEff (grad U + T(grad U))) = -grad(p_rgh) - (g . x) grad(rho) + f_sigma
// (rho nuEff = mu + rho nut: the mixture viscosity mu = alpha rho1 nu1 + (1 - alpha) rho2 nu2 and the
// eddy viscosity of the turbulence model constant/turbulenceProperties selects, as interFoam's
// mixture-kinematic model: k, epsilon or omega transported with phi and the mixture's nu = mu/rho)
//     p = p_rgh + rho g . x     (gh = g . x - ghRef, ghRef = -|g| hRef)
// with the pressure equation on p_rgh:
//     laplacian(rAUf, p_rgh) = div(phiHbyA),
//     phiHbyA = S_f . (H/A)_f + (rho/A)_f ddtCorr + phig,  phig = (f_sigma - ghf snGrad(rho)) rAUf |S_f|,
// then phi = phiHbyA - pEqn.flux(), U = H/A + (1/A) reconstruct((phig - pEqn.flux())/rAUf).
// Reads alpha.<phase1>, U, p_rgh (and phi if present) from the start time, constant/g,
// constant/hRef (optional) and constant/transportProperties; writes U, p_rgh, p, alpha, phi.
#include <optional>
#include <string>
#include <vector>

#include "froude/core/algorithms/face_velocity.hpp"
#include "froude/core/algorithms/overset_flux_control.hpp"
#include "froude/core/algorithms/pimple_control.hpp"
#include "froude/core/algorithms/pressure_velocity.hpp"
#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/fvm/fv_matrix.hpp"
#include "froude/core/io/case.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/sources/fv_sources.hpp"
#include "froude/core/turbulence/turbulence_model.hpp"
#include "froude/vof/alpha_equation.hpp"

namespace froude {

class TwoPhaseFlow {
public:
    /// `sources` (constant/fvOptions) enter the momentum equation with the mixture density and adjust
    /// alpha after its solve and U after the pressure correction.
    TwoPhaseFlow(Case& cs, const FvContext& fv, const PimpleControl& control, const BcRegistries& bcs, FvSources& sources,
                 const std::string& time_name, Log& log);

    /// Keeps the old-time levels (U, phi, alpha, rho); call at the start of every time step.
    void start_step();
    /// Advances alpha over the step and updates rho, rhoPhi and the interface (every outer
    /// iteration). `time` is the clock of the FvContext: nAlphaSubCycles > 1 splits its step.
    void solve_alpha(Time& time, bool final_outer);
    /// Assembles (and with momentumPredictor solves) the momentum equation.
    void predict_momentum(bool final_outer);
    /// One pressure corrector on p_rgh (pFinal on the last of the final outer iteration).
    void correct_pressure(bool final_corrector);
    /// The mesh has moved (MeshMotion::move, FvContext::set_mesh_motion) and, on an overset mesh, the
    /// cells' coupling was updated from `previous` (null: none before): gh and ghf from the new
    /// centres, cells a grid uncovered take their values and old levels from donors, the interface,
    /// density and face forces are recomputed, and faces that carry flux again get S_f . Uf - phi_mesh.
    /// Call after start_step(). Rigid motion only (the phase fraction's update assumes fixed volumes).
    void mesh_moved(const CellCoupling* previous);
    /// Solves the turbulence model after the pressure correctors (the final outer iteration only
    /// unless turbOnFinalIterOnly is off, as interFoam's pimple.turbCorr()).
    void correct_turbulence(bool final_outer);

    CourantNumber courant() const { return courant_number(fv_, phi_.faces()); }
    /// The Courant number in cells near the interface (0.01 <= alpha <= 0.99).
    CourantNumber interface_courant() const;
    void check_finite() const;
    /// The phase-1 volume over the whole mesh (all processes), m^3; on an overset mesh over the
    /// calculated cells only (where grids overlap, both grids' calculated cells count).
    scalar phase_volume() const;

    void write(const Time& time, int precision, bool binary) const;
    /// Continues exactly from froude/<time>.h5 if it holds restart data; false if there is none.
    bool restore(const std::string& time_name, Time& time);

    /// A field written with the solution at every write time (e.g. overset's cellTypes); kept by
    /// reference, it must outlive this object.
    void add_output(const VolField<scalar>& field) { outputs_.push_back(&field); }

    VolField<Vec3>& U() { return U_; }
    VolField<scalar>& p_rgh() { return p_rgh_; }
    VolField<scalar>& p() { return p_; }
    VolField<scalar>& alpha() { return alpha1_; }
    /// The mixture's density (cells and boundary faces).
    const VolField<scalar>& rho() const { return rho_; }
    /// Gravity from constant/g.
    const Vec3& gravity() const { return g_; }
    const TwoPhaseMixture& mixture() const { return mixture_; }
    const AlphaEquation& alpha_equation() const { return alpha_eqn_; }
    TurbulenceModel& turbulence() { return *turbulence_; }

private:
    SolverControls controls(const std::string& field, bool final) const;
    BcContext bc_context() const;
    void update_rho();
    /// viscosity_alpha_b_ from alpha's current face values, and the mixture's nu from alpha.
    void keep_viscosity_alpha();
    /// The mixture's nu from alpha's cells and viscosity_alpha_b_.
    void update_viscosity();
    /// face_forces_ from the current alpha and rho.
    void update_face_forces();
    /// p = p_rgh + rho gh; with `hold_reference` and no fixed level, both shifted so that p takes pRefValue in the reference cell.
    void update_p(bool hold_reference = true);
    /// gh and ghf from the cell and face centres.
    void update_gravity_potential();
    void declare_inputs();
    /// Old-time levels the momentum equation's ddt schemes use (2 for backward).
    int momentum_time_levels() const;
    Case& case_;
    const FvContext& fv_;
    const PimpleControl& control_;
    Log& log_;
    FvSources& sources_;
    TwoPhaseMixture mixture_;
    VolField<Vec3> U_;
    VolField<scalar> p_rgh_;
    VolField<scalar> alpha1_;
    SurfaceField<scalar> phi_;
    SurfaceField<scalar> rho_phi_;
    VolField<scalar> rho_;
    VolField<scalar> gh_;
    VolField<scalar> p_;
    VolField<scalar> nu_;  ///< the mixture's kinematic viscosity mu / rho (for the turbulence model)
    std::vector<scalar> ghf_;
    std::vector<scalar> face_forces_;  ///< f_sigma - ghf snGrad(rho) per face (surface tension and gravity)
    std::vector<std::vector<scalar>> viscosity_alpha_b_;  ///< alpha's face values the viscosity takes (per patch)
    AlphaEquation alpha_eqn_;
    InterfaceProperties interface_;
    Vec3 g_{};
    scalar gh_ref_ = 0;  ///< -|g| hRef
    std::optional<FaceVelocity> Uf_;  ///< moving mesh only: the face velocity with its old levels
    bool p_fixed_level_ = false;
    label p_ref_cell_ = -1;
    scalar p_ref_value_ = 0;
    scalar cumulative_cont_err_ = 0;
    std::vector<FvMatrix<Vec3>> UEqn_;  ///< the current momentum matrix (0 or 1 element)
    std::unique_ptr<TurbulenceModel> turbulence_;
    std::optional<OversetFluxControl> overset_flux_;  ///< overset meshes: the fringe mass correction and its log lines
    std::vector<const VolField<scalar>*> outputs_;
};

}  // namespace froude
