#pragma once
// A source term in the equations a solver builds (OpenFOAM's fvOption / fvModel): a momentum sink of a
// sponge layer, a body force of a propeller disk, a relaxation towards a target solution. Each source
// acts on some fields (by name) and some cells (its CellSelection); a solver asks every source for its
// contribution to an equation before solving it (add), shows it the relaxed equation just before the
// solve (constrain, OpenFOAM's fvOptions.constrain) and lets it adjust the field after the solve
// (correct, OpenFOAM's fvOptions.correct). A source that does not touch a field inherits the no-op.
// A source with a state of its own (meanVelocityForce's pressure gradient) writes it with the
// solution (state, restored by restore_state) so that a restart continues exactly.
// The two-phase solver passes the mixture density: a source defined per unit mass (a sponge's
// rho a (U_ref - U)) multiplies by it; a source given in the equation's own units (semiImplicitSource)
// ignores it, as in OpenFOAM, where interFoam's fvOptions(rho, U) and pimpleFoam's fvOptions(U) differ
// only for such sources.
// Sources are selected by name from a registry (register_sources for libcore's, libvof adds its own);
// fv_sources.hpp reads the case's list of them.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/fvm/fv_matrix.hpp"
#include "froude/core/io/case.hpp"
#include "froude/core/output/field_data.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/sources/cell_selection.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

/// What a source sees when it is built.
struct SourceContext {
    Case& cs;
    const FvContext& fv;
    Log& log;
};

class FvSource {
public:
    /// `dict` is the source's entry (its coefficients either in it or in <type>Coeffs, as OpenFOAM
    /// v1912 reads them); reads `fields` when `default_fields` is empty (the fields are then required)
    /// and the activity window timeStart / duration.
    FvSource(const std::string& name, const Dict& dict, std::vector<std::string> default_fields = {});
    virtual ~FvSource() = default;
    FvSource(const FvSource&) = delete;
    FvSource& operator=(const FvSource&) = delete;

    const std::string& name() const { return name_; }
    virtual std::string type() const = 0;
    /// True if the source acts on the named field at time t.
    bool applies_to(const std::string& field, scalar t) const;
    const std::vector<std::string>& fields() const { return fields_; }

    /// Adds the source to the equation of its field; `rho` is the density the two-phase solver
    /// passes (nullptr in a kinematic equation).
    virtual void add(FvMatrix<scalar>& eqn, const VolField<scalar>* rho) const;
    virtual void add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const;
    /// Sees the momentum equation after its relaxation, before its solve.
    virtual void constrain(const FvMatrix<Vec3>& eqn);
    /// Adjusts the field after its equation is solved.
    virtual void correct(VolField<scalar>& field);
    virtual void correct(VolField<Vec3>& field);
    /// The source's own state at a write time (none by default), as named arrays for the restart file.
    virtual std::vector<NamedArray> state() const { return {}; }
    /// Restores the state from a restart file's arrays (which hold what state() wrote).
    virtual void restore_state(const TimeData& data);
    /// Files of the state for people and OpenFOAM (e.g. <time>/uniform/<name>Properties), at a write time.
    virtual void write_state(const std::filesystem::path& time_dir) const;
    /// Lines for the log when the run starts (the selected cells and volume at least).
    virtual std::vector<std::string> summary() const = 0;

    /// The coefficients of a source entry: the entry itself, or its <type>Coeffs sub-dictionary when it has one.
    static const Dict& coeffs(const Dict& dict, const std::string& type);

protected:
    /// Adds the implicit relaxation -c_i (psi - target_i) per unit volume in `cells` (c_i >= 0): the
    /// diagonal grows by c_i V_i and the source by c_i V_i target_i.
    template <class T>
    static void add_relaxation(FvMatrix<T>& eqn, std::span<const label> cells, std::span<const scalar> c,
                               std::span<const T> target);

private:
    std::string name_;
    std::vector<std::string> fields_;
    scalar time_start_ = -1;  ///< < 0: always active
    scalar duration_ = 0;
};

/// Factory arguments: the build context, the entry's name and its dictionary.
using SourceRegistry = Registry<FvSource, const SourceContext&, const std::string&, const Dict&>;

/// Registers libcore's sources: semiImplicitSource (and its typed names), meanVelocityForce.
void register_sources(SourceRegistry& r);

}  // namespace froude
