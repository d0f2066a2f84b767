#pragma once
// Helpers for exact restarts from froude/<time>.h5: a field's cell and patch values set from its
// stored FieldData (arrays of any value type flatten to doubles with types.hpp's flatten()).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "froude/core/io/time.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/output/field_data.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

/// Cell values `cells` and each patch's values from `patch(p)` into f (sizes checked).
template <class T>
void assign_values(VolField<T>& f, std::span<const T> cells, const std::function<std::vector<T>(std::size_t)>& patch) {
    FROUDE_REQUIRE(cells.size() == f.cells().size(), f.name() + ": restart data of another mesh");
    std::copy(cells.begin(), cells.end(), f.cells().begin());
    for (std::size_t p = 0; p < f.n_patches(); ++p) f.boundary(p).restore_values(patch(p));
    // Coupled patches also hold the cells across (processor, cyclic): from the restored cells, not
    // the ones the field was read with (collective, as every evaluation of a coupled patch).
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        if (f.boundary(p).coupled()) f.boundary(p).evaluate(f.cells(), {});
    }
}

/// The values of stored field data (to_field_data) into f.
template <class T>
void assign_values(VolField<T>& f, const FieldData& d) {
    assign_values<T>(f, unflatten<T>(d.values), [&](std::size_t p) { return unflatten<T>(d.patches[p].values); });
}

/// Adds the restart_state() of each of f's boundary conditions that has one, as "bc:<field>:<patch>".
template <class T>
void add_bc_states(TimeData& d, const VolField<T>& f) {
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        std::vector<double> s = f.boundary(p).restart_state();
        if (!s.empty()) d.restart.push_back({"bc:" + f.name() + ":" + f.boundary(p).patch().name, std::move(s)});
    }
}

/// Gives f's boundary conditions back the states add_bc_states() stored (those present).
template <class T>
void restore_bc_states(const TimeData& d, VolField<T>& f) {
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        if (const NamedArray* a = d.find_restart("bc:" + f.name() + ":" + f.boundary(p).patch().name)) {
            f.boundary(p).restore_restart_state(a->values);
        }
    }
}

/// Adds U's and phi's old-time level (the start of the step just written) as "U_0", "U_0:<patch>" and "phi_0":
/// what a two-level ddt scheme (backward, CrankNicolson's derivative) needs one step further back after a restart.
void add_old_level(TimeData& d, const VolField<Vec3>& U, const SurfaceField<scalar>& phi);

/// Makes the level add_old_level() stored U's and phi's old-time level again (their current values kept);
/// false when d holds none. `file` names the restart file in errors.
bool restore_old_level(const TimeData& d, VolField<Vec3>& U, SurfaceField<scalar>& phi, const std::string& file);

/// Adds the arrays every solver's restart carries: the time's state ("time"), the cumulative
/// continuity error ("state") and the face flux ("phi").
void add_restart_state(TimeData& d, const Time& time, scalar cumulative_cont_err, std::span<const scalar> phi);

/// The linear solvers' kept set-ups (FvContext::solver_states) as "solver:<key>", and back.
void add_solver_states(TimeData& d, std::vector<std::pair<std::string, std::vector<scalar>>> states);
std::vector<std::pair<std::string, std::vector<scalar>>> solver_states(const TimeData& d);

/// froude/<time_name>.h5 below `time_root`, when it holds the arrays add_restart_state wrote: the
/// time, the cumulative continuity error and phi restored from it, its fields returned for the
/// solver to take. nullopt when there is no such file (a run from OpenFOAM time directories).
std::optional<TimeData> read_restart_state(const std::filesystem::path& time_root, const std::string& time_name, Time& time,
                                           scalar& cumulative_cont_err, std::span<scalar> phi);

}  // namespace froude
