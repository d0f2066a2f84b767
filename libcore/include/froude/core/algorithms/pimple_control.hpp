#pragma once
// Pressure-velocity coupling controls from system/fvSolution, with OpenFOAM's keys and defaults:
// the PISO (icoFoam), PIMPLE (pimpleFoam) or SIMPLE (simpleFoam) dictionary; nOuterCorrectors (1),
// nCorrectors (1), nNonOrthogonalCorrectors (0), momentumPredictor (true), consistent (false),
// pRefCell / pRefPoint and pRefValue (0); relaxationFactors { fields {..} equations {..} } (or
// the older flat form), looked up by field name, `<name>Final` on the final outer corrector;
// residualControl (SIMPLE: `field tolerance;`, PIMPLE: `field { tolerance t; relTol r; }`).
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

enum class CouplingMode { piso, pimple, simple };

class PimpleControl {
public:
    /// Reads whichever of PIMPLE, PISO, SIMPLE is present (in that order of preference).
    PimpleControl(const Dict& fv_solution, const PolyMesh& mesh);

    CouplingMode mode() const { return mode_; }
    const std::string& dict_name() const { return name_; }
    const Dict& dict() const { return *dict_; }
    /// OpenFOAM's start-up lines for these controls ("PIMPLE: max iterations = 50" and the fields
    /// of residualControl, "SIMPLE: convergence criteria", "PISO: Operating solver in PISO mode").
    std::string banner() const;
    int n_outer() const { return n_outer_; }
    int n_correctors() const { return n_corr_; }
    int n_non_orth() const { return n_non_orth_; }
    bool momentum_predictor() const { return momentum_predictor_; }
    bool consistent() const { return consistent_; }

    /// The pressure reference cell (of this process's mesh; -1 on the processes without it) and
    /// value; InputError naming the dictionary when the pressure level is free (`needed`) and
    /// neither pRefCell nor pRefPoint is given. pRefCell numbers the cells of the whole mesh:
    /// `global_cells` maps this process's cells to them (decomposePar's cellProcAddressing; empty
    /// in a serial run, required in a parallel one), so a parallel run takes the same cell as a serial one (OpenFOAM takes the
    /// master's local cell). pRefPoint picks the nearest cell centre over all processes.
    std::pair<label, scalar> pressure_reference(bool needed, const Communicator& comm = Communicator::self(),
                                                std::span<const label> global_cells = {}) const;

    /// SIMPLE's residualControl: true when every field it lists (exact names or patterns) that
    /// was solved has an initial residual below its tolerance. False without residualControl.
    bool residuals_converged(const std::map<std::string, scalar>& initial) const;
    /// PIMPLE's residualControl dictionary (outer-corrector convergence), or null.
    const Dict* outer_residual_control() const;

    /// PIMPLE's turbOnFinalIterOnly (default yes): the turbulence model is solved in the final
    /// outer iteration only; otherwise in every one. SIMPLE solves it every iteration.
    bool turbulence_correction(bool final_outer) const {
        return mode_ != CouplingMode::pimple || final_outer || !turb_on_final_only_;
    }

    /// Equation / field relaxation factor for `field` (nullopt: not relaxed).
    std::optional<scalar> equation_relaxation(const std::string& field, bool final) const;
    std::optional<scalar> field_relaxation(const std::string& field, bool final) const;

private:
    std::optional<scalar> relaxation(const char* kind, const std::string& field, bool final) const;
    const Dict& fv_solution_;
    const PolyMesh& mesh_;
    CouplingMode mode_ = CouplingMode::piso;
    std::string name_;
    const Dict* dict_ = nullptr;
    int n_outer_ = 1, n_corr_ = 1, n_non_orth_ = 0;
    bool momentum_predictor_ = true, consistent_ = false, turb_on_final_only_ = true;
};

/// Per field, the initial residual of its first solve in the current time step and of its latest
/// (a vector's: its largest component's), as OpenFOAM's solverPerformanceDict gives them.
struct StepResiduals {
    scalar first = 0;
    scalar latest = 0;
};
using StepResidualHistory = std::map<std::string, StepResiduals>;

/// The outer-corrector loop of one transient time step, as OpenFOAM's pimpleControl::loop():
/// nOuterCorrectors iterations, or fewer with PIMPLE's residualControl. From the second iteration
/// on, a field listed there is converged when its latest initial residual is below `tolerance`,
/// or (from the third) below `relTol` times the first initial residual of the step; when every
/// listed field that was solved is, one more iteration runs as the final one (Final solvers and
/// relaxation) and the step ends ("PIMPLE: converged in N iterations").
class PimpleLoop {
public:
    explicit PimpleLoop(const PimpleControl& control) : control_(control) {}
    /// Starts the next outer iteration of the step; false when the step's loop is over. Log lines
    /// as OpenFOAM's ("PIMPLE: iteration k" when nOuterCorrectors > 1, convergence messages).
    bool next(const StepResidualHistory& residuals, const std::function<void(const std::string&)>& log);
    int iteration() const { return corr_; }
    /// The final outer iteration (pFinal, UFinal, Final relaxation factors).
    bool final() const { return converged_ || corr_ == control_.n_outer(); }

private:
    bool criteria_satisfied(const StepResidualHistory& residuals);
    const PimpleControl& control_;
    int corr_ = 0;
    bool converged_ = false;
    std::map<std::string, scalar> stored_initial_;  ///< per residualControl entry, from iteration 2
};

}  // namespace froude
