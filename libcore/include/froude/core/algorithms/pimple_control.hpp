#pragma once
// Pressure-velocity coupling controls from system/fvSolution, with OpenFOAM's keys and defaults:
// the PISO (icoFoam), PIMPLE (pimpleFoam) or SIMPLE (simpleFoam) dictionary; nOuterCorrectors (1),
// nCorrectors (1), nNonOrthogonalCorrectors (0), momentumPredictor (true), consistent (false),
// pRefCell / pRefPoint and pRefValue (0); relaxationFactors { fields {..} equations {..} } (or
// the older flat form), looked up by field name, `<name>Final` on the final outer corrector.
#include <map>
#include <optional>
#include <string>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

enum class CouplingMode { piso, pimple, simple };

class PimpleControl {
public:
    /// Reads whichever of PIMPLE, PISO, SIMPLE is present (in that order of preference).
    PimpleControl(const Dict& fv_solution, const PolyMesh& mesh);

    CouplingMode mode() const { return mode_; }
    const std::string& dict_name() const { return name_; }
    const Dict& dict() const { return *dict_; }
    int n_outer() const { return n_outer_; }
    int n_correctors() const { return n_corr_; }
    int n_non_orth() const { return n_non_orth_; }
    bool momentum_predictor() const { return momentum_predictor_; }
    bool consistent() const { return consistent_; }

    /// The pressure reference cell and value; InputError naming the dictionary when the pressure
    /// level is free (`needed`) and neither pRefCell nor pRefPoint is given.
    std::pair<label, scalar> pressure_reference(bool needed) const;

    /// SIMPLE's residualControl: true when every field it lists (exact names or patterns) that
    /// was solved has an initial residual below its tolerance. False without residualControl.
    bool residuals_converged(const std::map<std::string, scalar>& initial) const;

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
    bool momentum_predictor_ = true, consistent_ = false;
};

}  // namespace froude
