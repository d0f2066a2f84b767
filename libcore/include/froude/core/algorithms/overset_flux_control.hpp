#pragma once
// What a pressure-based solver does with its face flux on an overset mesh after every pressure
// corrector, shared by `flow` (p) and `vof` (p_rgh): the fringe mass correction of overset_mass.hpp,
// switched by OpenFOAM's key `oversetAdjustPhi` in the PIMPLE/SIMPLE dictionary (on by default) and
// solved with fvSolution's pcorr (else GAMG to the pressure's tolerance, relTol 0.01), and the log
// lines OpenFOAM users look for: the correction's per-zone imbalance and the flux each grid's
// calculated cells send into its fringe. On an ordinary mesh it does nothing.
#include <span>
#include <string>

#include "froude/core/algorithms/pimple_control.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/dictionary.hpp"
#include "froude/core/linear/solver_controls.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude {

class OversetFluxControl {
public:
    /// `solvers` is fvSolution's solvers dictionary, `p_name` the pressure the solver solves for
    /// (its tolerance sets the default correction's); logs whether the correction is on.
    OversetFluxControl(const FvContext& fv, const PimpleControl& control, const Dict& solvers, std::string p_name, Log& log);

    bool mass_correction() const { return mass_correction_; }
    /// The correction's solver controls (read now, so that the unused-key check sees them).
    void declare_inputs(bool transient) const;
    /// After a pressure corrector: the mass correction on `phi` (absolute fluxes, `gamma_faces` the
    /// pressure equation's diffusivity), logged.
    void correct(std::span<scalar> phi, std::span<const scalar> gamma_faces, const VolField<scalar>& p, label reference_cell,
                 bool final) const;
    /// The log line of every grid's net flux into its fringe (after the continuity errors).
    void report_interface_flux(std::span<const scalar> phi) const;

private:
    SolverControls controls(bool final) const;
    const FvContext& fv_;
    const Dict& solvers_;
    std::string p_name_;
    Log& log_;
    bool mass_correction_ = false;
};

}  // namespace froude
