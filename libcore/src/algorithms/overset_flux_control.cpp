#include "froude/core/algorithms/overset_flux_control.hpp"

#include "froude/core/algorithms/overset_mass.hpp"
#include "froude/core/algorithms/pressure_velocity.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

OversetFluxControl::OversetFluxControl(const FvContext& fv, const PimpleControl& control, const Dict& solvers, std::string p_name, Log& log)
    : fv_(fv), solvers_(solvers), p_name_(std::move(p_name)), log_(log) {
    if (!fv.cell_coupling()) return;
    mass_correction_ = control.dict().get_or<bool>("oversetAdjustPhi", true);
    log_.line(mass_correction_ ? "Overset: fringe mass correction on (oversetAdjustPhi: Froude's conservative potential correction, not OpenFOAM's flux scaling)"
                               : "Overset: fringe mass correction off (oversetAdjustPhi no)");
}

SolverControls OversetFluxControl::controls(bool final) const {
    // fvSolution's pcorr if it has one (OpenFOAM's flux-correction potential), else GAMG to the
    // pressure's final tolerance or a hundredth of the start: the fringe's net flux is exact whatever
    // the potential's accuracy, which sets only how well each cell keeps its balance.
    if (solvers_.find("pcorr")) return SolverControls::from_dict(solvers_, "pcorr", final);
    SolverControls c;
    c.field = "pcorr";
    c.solver = "GAMG";
    c.smoother = "GaussSeidel";
    c.tolerance = SolverControls::from_dict(solvers_, p_name_, final).tolerance;
    c.rel_tol = 0.01;
    return c;
}

void OversetFluxControl::declare_inputs(bool transient) const {
    if (!mass_correction_) return;
    controls(false);
    if (transient) controls(true);
}

void OversetFluxControl::correct(std::span<scalar> phi, std::span<const scalar> gamma_faces, const VolField<scalar>& p, label reference_cell,
                                 bool final) const {
    if (!mass_correction_) return;
    const auto mass = conserve_overset_mass(fv_, phi, gamma_faces, p, reference_cell, controls(final), [this](const SolveReport& r) { log_.solve(r); });
    if (!mass.corrected) return;
    std::string line = "overset fringe mass correction :";
    for (std::size_t z = 0; z < mass.imbalance.size(); ++z) {
        if (mass.imbalance[z] != 0) line += " zone " + std::to_string(z) + " imbalance " + format_scalar(mass.imbalance[z], log_.precision());
    }
    log_.line(line);
}

void OversetFluxControl::report_interface_flux(std::span<const scalar> phi) const {
    const auto fluxes = overset_interface_flux(fv_, phi);
    if (fluxes.empty()) return;
    std::string line = "overset interface flux imbalance :";
    for (std::size_t z = 0; z < fluxes.size(); ++z) {
        line += (z ? ", zone " : " zone ") + std::to_string(z) + " = " + format_scalar(fluxes[z].net, log_.precision()) + " (" +
                format_scalar(fluxes[z].magnitude > 0 ? fluxes[z].net / fluxes[z].magnitude : 0.0, 3) + " of its |phi|)";
    }
    log_.line(line);
}

}  // namespace froude
