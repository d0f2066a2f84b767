#pragma once
// Laminar incompressible flow of a Newtonian fluid (OpenFOAM's icoFoam, pimpleFoam, simpleFoam
// without turbulence):
//     ddt(U) + div(phi, U) - laplacian(nu, U) = -grad(p),   div(U) = 0
// Pressure-velocity coupling by PISO/PIMPLE (transient) or SIMPLE (steady): the momentum matrix
// gives A (diagonal per volume) and H; the face flux is Rhie-Chow's
//     phiHbyA = S_f . (H/A)_f + (1/A)_f ddtCorr(U, phi),
// the pressure equation  laplacian(1/A, p) = div(phiHbyA),  then
//     phi = phiHbyA - pEqn.flux(),  U = H/A - (1/A) grad(p).
// Owns U, p and phi and the turbulence model (turbulence_model.hpp: laminar unless
// constant/turbulenceProperties selects RAS; the stress term - laplacian(nuEff, U) -
// div(nuEff dev2(T(grad U))) in PIMPLE and SIMPLE, - laplacian(nu, U) in icoFoam's PISO); reads
// constant/transportProperties (nu). The solver main drives the loops.
// On a moving mesh (FvContext::moving(), laminar) phi is the flux relative to the mesh, as
// OpenFOAM keeps it: convection takes it as it is, the pressure equation works on the absolute
// flux (phiHbyA, continuity errors) and phi = phi_absolute - phi_mesh after each corrector. The
// face velocity Uf (OpenFOAM's) carries the old fluxes to the moved faces for the ddt correction,
// ddtCorr(U, Uf); it is S_f-normal-consistent with the absolute flux on faces that carry flux.
#include <map>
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

namespace froude {

class IncompressibleFlow {
public:
    /// Reads U, p (and phi if present, else S_f . U_f) from `time_name`, nu from transportProperties.
    /// `sources` (constant/fvOptions) enter the momentum equation in kinematic units and adjust U after
    /// each pressure correction.
    IncompressibleFlow(Case& cs, const FvContext& fv, const PimpleControl& control, const BcRegistries& bcs,
                       FvSources& sources, const std::string& time_name, Log& log);

    /// Keeps the old-time levels the ddt scheme needs; call at the start of every time step.
    void start_step();
    /// Assembles (and, with momentumPredictor, solves) the momentum equation.
    void predict_momentum(bool final_outer);
    /// One pressure corrector (with its non-orthogonal correctors); the last corrector of each
    /// outer iteration solves with pFinal, as OpenFOAM v1912 does (not in SIMPLE); p is relaxed
    /// with the factor of the outer iteration (pFinal's on the final one).
    void correct_pressure(bool final_corrector);
    /// Solves the turbulence model's equations after the pressure correctors of an outer iteration
    /// (pimpleFoam: only the final one unless turbOnFinalIterOnly is off; simpleFoam: every one).
    void correct_turbulence(bool final_outer);
    /// Initial residual of each field's first solve in the current step (U: largest component).
    std::map<std::string, scalar> initial_residuals() const;
    /// First and latest initial residual of each field in the current step (PIMPLE's residualControl).
    const StepResidualHistory& step_residuals() const { return step_residuals_; }
    /// Courant numbers of the current flux (OpenFOAM's: 0.5 sum|phi| dt / V).
    CourantNumber courant() const;
    /// Throws NumericalError naming the field, cell and time when U or p is not finite.
    void check_finite() const;
    /// Writes U, p and phi into the time directory `time_name` (OpenFOAM format), and the same
    /// time to froude/<time>.h5 at full precision with what an exact restart needs.
    void write(const Time& time, int precision, bool binary) const;
    /// Continues from froude/<time>.h5 if it holds restart data (exactly as if never stopped):
    /// U, p, phi, their old-time levels and the step sizes. False if there is none.
    bool restore(const std::string& time_name, Time& time);
    /// The mesh has moved (MeshMotion::move, FvContext::set_mesh_motion) and, on an overset mesh, the
    /// cells' coupling was updated from `previous` (null: static overset or none): the patches'
    /// geometry is refreshed, cells a grid uncovered take their values (and old levels) from donors,
    /// and faces that carry flux again get S_f . Uf - phi_mesh. Call after start_step().
    void mesh_moved(const CellCoupling* previous);
    /// A field written with the solution at every write time (e.g. overset's cellTypes); kept by
    /// reference, it must outlive this object.
    void add_output(const VolField<scalar>& field) { outputs_.push_back(&field); }

    VolField<Vec3>& U() { return U_; }
    VolField<scalar>& p() { return p_; }
    SurfaceField<scalar>& phi() { return phi_; }
    scalar nu() const { return nu_; }
    TurbulenceModel& turbulence() { return *turbulence_; }

private:
    SolverControls controls(const std::string& field, bool final) const;
    void declare_inputs();
    void record(const std::vector<SolveReport>& reports, const std::string& field);
    /// Time, face flux and velocity for the boundary conditions.
    BcContext bc_context() const;
    Case& case_;
    const FvContext& fv_;
    const PimpleControl& control_;
    Log& log_;
    FvSources& sources_;
    VolField<Vec3> U_;
    VolField<scalar> p_;
    SurfaceField<scalar> phi_;
    std::optional<FaceVelocity> Uf_;  ///< moving mesh only: the face velocity with its old levels
    scalar nu_ = 0;
    bool p_fixed_level_ = false;  ///< some condition on some process fixes p's level
    std::optional<OversetFluxControl> overset_flux_;  ///< overset meshes: the fringe mass correction and its log lines
    label p_ref_cell_ = -1;       ///< this process's cell holding pRefValue, or -1
    scalar p_ref_value_ = 0;
    scalar cumulative_cont_err_ = 0;
    StepResidualHistory step_residuals_;
    std::vector<scalar> p_prev_iter_;
    std::vector<std::vector<scalar>> p_prev_iter_boundary_;
    bool final_outer_ = false;
    std::vector<FvMatrix<Vec3>> UEqn_;  ///< the current momentum matrix (0 or 1 element)
    std::unique_ptr<TurbulenceModel> turbulence_;
    std::vector<const VolField<scalar>*> outputs_;
};

}  // namespace froude
