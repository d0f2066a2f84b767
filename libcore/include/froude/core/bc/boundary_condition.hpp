#pragma once
// The boundary-condition contract (OpenFOAM's four coefficients). A BC holds its face values and,
// for implicit assembly, gives per face
//     face value  = value_internal * (owner cell value) + value_boundary
//     face snGrad = gradient_internal * (owner cell value) + gradient_boundary
// component by component. It gets time and fluxes through its update context, never from a
// global registry. Coupled patches (processor; later cyclic, overset) derive from CoupledBoundary
// (coupled.hpp), where the boundary coefficients multiply the cell value on the other side.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/util/registry.hpp"

namespace froude {

template <class T>
class VolField;
template <class T>
class CoupledBoundary;
class Communicator;

/// What a boundary condition may look at when it updates.
struct BcContext {
    double time = 0;
    double delta_t = 0;
    std::span<const scalar> flux;  ///< volumetric flux phi on every mesh face (outward on boundary faces); empty if none
    const VolField<Vec3>* U = nullptr;  ///< the velocity, for pressure conditions that need it (totalPressure); may be null
    const VolField<scalar>* rho = nullptr;  ///< the density where pressures are in Pa (two-phase); null for kinematic pressure
    /// The run's processes: a patch of a decomposed case is spread over them, so sums over a
    /// patch (its area, a flow rate) reduce over all; null = this process alone.
    const Communicator* comm = nullptr;
    /// gh = g . Cf - ghRef on every mesh face (two-phase solvers: the p_rgh conditions); empty without gravity.
    std::span<const scalar> ghf{};
    /// The solver's cell-centred scalar field of that name (e.g. the phase fraction a velocity
    /// condition weighs by), or null if it has none; unset = no fields to look up.
    std::function<const VolField<scalar>*(const std::string&)> scalar_field{};
    /// A case dictionary by its path relative to the case (constant/waveProperties), read once by
    /// the case so its unused keys are reported; unset = the solver offers none.
    std::function<const Dict&(const std::string&)> case_dict{};
    /// Gravity (m/s^2), for conditions that need the vertical (waves); null without gravity.
    const Vec3* g = nullptr;
    /// A moving mesh: per mesh face the volume flux its motion sweeps and its velocity; empty on a static mesh.
    std::span<const scalar> mesh_flux{};
    std::span<const Vec3> mesh_velocity{};

    /// phi on the faces of patch `p` (empty if no flux was given).
    std::span<const scalar> patch_flux(const Patch& p) const { return on_patch(flux, p); }
    /// gh on the faces of patch `p` (empty without gravity).
    std::span<const scalar> patch_ghf(const Patch& p) const { return on_patch(ghf, p); }
    /// `v` summed over all processes (OpenFOAM's gSum of a patch quantity).
    scalar sum(scalar v) const;

private:
    static std::span<const scalar> on_patch(std::span<const scalar> all, const Patch& p) {
        return all.empty() ? all : all.subspan(static_cast<std::size_t>(p.start), static_cast<std::size_t>(p.size));
    }
};

template <class T>
struct BcCoeffs {
    std::vector<T> internal;  ///< multiplies the owner cell value
    std::vector<T> boundary;  ///< constant part
};

template <class T>
class BoundaryCondition {
public:
    /// `params` is the patch's entry in boundaryField; it is kept to write the BC back.
    BoundaryCondition(const PolyMesh& mesh, label patch, const Dict& params);
    virtual ~BoundaryCondition() = default;
    BoundaryCondition(const BoundaryCondition&) = delete;
    BoundaryCondition& operator=(const BoundaryCondition&) = delete;

    /// The type named in the dictionary (one class may serve several names: symmetry, slip).
    const std::string& type() const { return type_; }
    const Patch& patch() const { return mesh_.patches()[static_cast<std::size_t>(patch_)]; }
    label patch_index() const { return patch_; }
    std::size_t size() const { return values_.size(); }
    std::span<const T> values() const { return values_; }

    /// Sets the face values from the owner cells' values (and time, fluxes).
    virtual void evaluate(std::span<const T> cells, const BcContext& ctx) = 0;
    virtual BcCoeffs<T> value_coeffs() const = 0;
    virtual BcCoeffs<T> gradient_coeffs() const = 0;
    /// The normal gradient on the faces from the owner cells' values (OpenFOAM's snGrad()): the
    /// gradient coefficients applied; for conditions without them (calculated) the difference of
    /// the face and cell values times the patch deltaCoeffs.
    virtual std::vector<T> sn_grad(std::span<const T> cells) const;

    /// True if the condition fixes the face value (fixedValue and its kin, and as in OpenFOAM the
    /// mixed conditions inletOutlet, pressureInletOutletVelocity): the pressure level is then set,
    /// the ddt flux correction vanishes on the patch.
    virtual bool fixes_value() const { return false; }
    /// False if the face values must not be overwritten by a derived field (OpenFOAM's
    /// assignable(): fixed-value and mixed conditions); HbyA takes U's values there.
    virtual bool assignable() const { return !fixes_value(); }

    /// The coupled view of this condition (processor patches), or null for an ordinary boundary.
    virtual const CoupledBoundary<T>* coupled() const { return nullptr; }

    /// Drops the cached patch geometry (normals, deltaCoeffs); call after the mesh has moved.
    void geometry_changed();

    /// Sets the face values saved by an earlier run (restart); sizes must match.
    void restore_values(std::span<const T> values);
    /// What else an exact restart needs of this condition beyond its face values (a gradient the
    /// solver computed: fixedFluxPressure, contact angles), flattened; empty for most.
    virtual std::vector<double> restart_state() const { return {}; }
    /// Takes back restart_state() of an earlier run.
    virtual void restore_restart_state(std::span<const double> /*state*/) {}

    /// The boundaryField entries of this patch, values included, in OpenFOAM syntax.
    virtual std::string write(int precision, bool binary) const;

protected:
    /// Owner-cell values of the patch faces.
    std::vector<T> patch_internal(std::span<const T> cells) const;
    /// 1 / (n . (Cf - C)): OpenFOAM's patch deltaCoeffs (cached).
    const std::vector<scalar>& delta_coeffs() const;
    /// Outward unit normals of the patch faces (cached).
    const std::vector<Vec3>& unit_normals() const;
    /// `value` read from the dictionary if present, else the owner-cell values.
    void init_values(const Dict& params, std::span<const T> cells, bool required);

    const PolyMesh& mesh_;
    label patch_;
    std::string type_;
    std::vector<T> values_;
    Dict params_;  ///< the input entries except `value`

private:
    mutable std::vector<scalar> delta_coeffs_;
    mutable std::vector<Vec3> normals_;
};

/// Factory arguments: mesh, patch index, the patch's dictionary, the internal field values.
template <class T>
using BcRegistry = Registry<BoundaryCondition<T>, const PolyMesh&, label, const Dict&, std::span<const T>>;

extern template class BoundaryCondition<scalar>;
extern template class BoundaryCondition<Vec3>;
extern template class BoundaryCondition<SymmTensor>;
extern template class BoundaryCondition<Tensor>;

}  // namespace froude
