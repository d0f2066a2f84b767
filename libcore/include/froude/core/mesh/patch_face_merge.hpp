#pragma once
// Simplifying a boundary after snapping, as snappyHexMesh does before it adds layers: the faces a
// cell has on one patch that are nearly coplanar become one face, and points left in the middle
// of a straight boundary edge (on two edges only) are taken out of the faces that use them. Each
// change is undone where it makes faces fail the mesh-quality limits.
#include <vector>

#include "froude/core/mesh/motion_quality.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct PatchFaceMergeReport {
    label merged_sets = 0;      ///< groups of faces merged into one
    label faces_removed = 0;
    label points_removed = 0;   ///< straight-edge points and points left inside merged faces
    label undone = 0;           ///< changes taken back for the quality limits
};

/// Merges, cell by cell, the faces of the patches flagged in `patches` (one flag per patch) that
/// share edges and whose normals are within `feature_cos` (cosine of the angle), as long as the
/// merged face is one loop and nowhere concave by more than the angle of `concave_cos`.
PolyMesh merge_patch_faces(const PolyMesh& mesh, const std::vector<char>& patches, scalar feature_cos, scalar concave_cos,
                           const MotionQualityLimits& limits, PatchFaceMergeReport& report);

/// Removes the boundary points that are on exactly two mesh edges turning by less than the angle
/// of `min_cos` (the middle of a straight edge), from every face that uses them.
PolyMesh remove_straight_edge_points(const PolyMesh& mesh, scalar min_cos, const MotionQualityLimits& limits, PatchFaceMergeReport& report);

}  // namespace froude
