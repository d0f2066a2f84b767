#pragma once
// Cell-centred field: one value per cell, one boundary condition per patch, a dimension set, and
// old-time levels kept on request (for ddt schemes). Holds its mesh by reference: the mesh must
// outlive the field. Movable, not copyable.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "froude/core/bc/boundary_condition.hpp"
#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

template <class T>
class VolField {
public:
    using Boundary = std::vector<std::unique_ptr<BoundaryCondition<T>>>;

    VolField(std::string name, const PolyMesh& mesh, DimensionSet dims, std::vector<T> cells, Boundary boundary);
    VolField(VolField&&) noexcept = default;
    VolField(const VolField&) = delete;
    VolField& operator=(const VolField&) = delete;

    const std::string& name() const { return name_; }
    const PolyMesh& mesh() const { return *mesh_; }
    const DimensionSet& dimensions() const { return dims_; }
    std::span<const T> cells() const { return cells_; }
    std::span<T> cells() { return cells_; }
    std::size_t n_patches() const { return boundary_.size(); }
    const BoundaryCondition<T>& boundary(std::size_t patch) const { return *boundary_[patch]; }
    BoundaryCondition<T>& boundary(std::size_t patch) { return *boundary_[patch]; }

    /// True if some boundary condition fixes the value, so the field's level is set (a pressure
    /// needs no reference then).
    bool has_fixed_level() const;

    /// True if some patch is coupled (processor): its faces are internal faces of the whole problem.
    bool has_coupled_patches() const;

    /// The mesh moved: the boundary conditions drop what they computed from its geometry.
    void geometry_changed() {
        for (auto& bc : boundary_) bc->geometry_changed();
    }
    /// Re-evaluates every boundary condition from the cell values.
    void correct_boundary(const BcContext& ctx = {});

    /// Keeps the current values (cells and boundary) as the old-time level, shifting older levels
    /// back; at most `levels` old levels are kept (1 for Euler, 2 for backward).
    void store_old_time(int levels = 1);
    /// Cell values `level` steps back (1 = the start of the current step).
    std::span<const T> old_time(int level = 1) const;
    /// Boundary values of patch `patch`, `level` steps back.
    std::span<const T> old_boundary(int level, std::size_t patch) const;
    int n_old_times() const { return static_cast<int>(old_.size()); }

    /// One stored time level: cell values and each patch's face values.
    struct TimeLevel {
        std::vector<T> cells;
        std::vector<std::vector<T>> boundary;
    };
    /// The level `level` steps back, whole, and its replacement: a sub-cycle advances the old
    /// level with its sub-steps and puts the step's start back afterwards.
    const TimeLevel& old_level(int level) const;
    void set_old_level(int level, TimeLevel values);

private:
    std::string name_;
    const PolyMesh* mesh_;
    DimensionSet dims_;
    std::vector<T> cells_;
    Boundary boundary_;
    std::vector<TimeLevel> old_;  ///< old_[0] is one step back
};

/// Face field (one value per mesh face, internal faces first), e.g. the flux phi.
template <class T>
class SurfaceField {
public:
    SurfaceField(std::string name, const PolyMesh& mesh, DimensionSet dims, std::vector<T> faces);
    const std::string& name() const { return name_; }
    const PolyMesh& mesh() const { return *mesh_; }
    const DimensionSet& dimensions() const { return dims_; }
    std::span<const T> faces() const { return faces_; }
    std::span<T> faces() { return faces_; }
    /// Values on one patch's faces.
    std::span<const T> patch(std::size_t p) const;

    /// Keeps the current values as the old-time level (at most `levels` kept), as VolField.
    void store_old_time(int levels = 1);
    std::span<const T> old_time(int level = 1) const;
    int n_old_times() const { return static_cast<int>(old_.size()); }

private:
    std::string name_;
    const PolyMesh* mesh_;
    DimensionSet dims_;
    std::vector<T> faces_;
    std::vector<std::vector<T>> old_;
};

using VolScalarField = VolField<scalar>;
using VolVectorField = VolField<Vec3>;
using SurfaceScalarField = SurfaceField<scalar>;

extern template class VolField<scalar>;
extern template class VolField<Vec3>;
extern template class VolField<SymmTensor>;
extern template class VolField<Tensor>;
extern template class SurfaceField<scalar>;
extern template class SurfaceField<Vec3>;

}  // namespace froude
