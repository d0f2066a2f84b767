#pragma once
// What snapping and layer addition share to move a mesh's points: the point-edge neighbours, the
// way each boundary point may move (free, in a plane or along a line on symmetry-type patches,
// fixed elsewhere), and the move itself with meshQualityControls checked: the displacement is
// scaled down by errorReduction around faces that fail (nRelaxIter times, then to zero there), as
// OpenFOAM's motion smoother does; and the patch simplification after a move.
#include <array>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "froude/core/mesh/motion_quality.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::snappy {

/// Each point's neighbours along the mesh edges (CSR).
struct PointNeighbours {
    explicit PointNeighbours(const PolyMesh& mesh);
    std::span<const label> of(std::size_t p) const {
        return {labels.data() + offsets[p], static_cast<std::size_t>(offsets[p + 1] - offsets[p])};
    }
    std::vector<label> offsets, labels;
};

/// How a boundary point may move: freely, in a plane, along a line, or not at all.
struct Constraint {
    int n = 0;  ///< number of normals removed (3: fixed)
    std::array<Vec3, 2> normal{};
    Vec3 apply(const Vec3& d) const { return n == 0 ? d : project(d); }
    void add(const Vec3& nrm);  ///< a plane the point must stay in

private:
    Vec3 project(Vec3 d) const;
};

/// Patches whose points slide in them (symmetryPlane, symmetry, empty, wedge).
bool slides(const std::string& type);

/// Each point's constraint from the boundary faces of the patches not flagged in `free_patch`
/// (one flag per patch): sliding patches add their planes, other non-coupled patches fix the point.
std::vector<Constraint> boundary_constraints(const PolyMesh& mesh, const std::vector<char>& free_patch);

struct MoveResult {
    FacesInError errors;   ///< after the last move
    label n_new_errors = 0;  ///< of them, faces that were not in error before (cells left unmoved)
};

/// Moves `mesh` to `base` + `disp`, scaling the displacement down where faces fail `limits` and
/// were not among `initial_errors` (sorted), at most n_relax_iter times by errorReduction and
/// then to zero; the cells of faces that still fail keep their points at `base`. Logs each try
/// as snappyHexMesh does.
MoveResult move_with_quality(PolyMesh& mesh, std::span<const Vec3> base, std::span<const Vec3> disp, const PointNeighbours& nbrs,
                             const MotionQualityLimits& limits, int n_relax_iter, const std::vector<label>& initial_errors, std::ostream& log);

/// Merges each cell's faces on the flagged patches that are within `angle` degrees of each other
/// (the merged face not concave by more than `concave_angle`), then removes points on straight
/// edges (within `angle`), as snappyHexMesh does after snapping (planarAngle for both) and
/// before adding layers (featureAngle, 90); logs what it did.
void simplify_patches(PolyMesh& mesh, const std::vector<char>& patches, scalar angle, scalar concave_angle, const MotionQualityLimits& limits, std::ostream& log);

}  // namespace froude::snappy
