#pragma once
// snappyHexMesh's snapping, first version: the points of the meshed surfaces' patches move to the
// nearest surface point (within tolerance x their longest patch edge), points on symmetry planes
// slide in them, other boundary points stay; the displacement spreads into the mesh by Laplacian
// smoothing (nSolveIter sweeps over the edges); the mesh moves with the meshQualityControls
// checked, the displacement scaled by errorReduction where faces fail (nRelaxIter times, then to
// zero there), as OpenFOAM's motion smoother does. Repeated nFeatureSnapIter times when features
// are given (once otherwise), after nSmoothPatch patch smoothing sweeps and with explicit
// attraction to feature edges and points; at the end a cell's faces on a surface patch within
// planarAngle are merged and points left on straight edges removed (mesh_motion.hpp).
#include <ostream>

#include "froude/core/mesh/motion_quality.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "snappy_settings.hpp"

namespace froude::snappy {

struct SnapReport {
    label patch_points = 0;
    double max_wanted = 0, max_remaining = 0;  ///< distance of the patch points from the surfaces, before and after
    label faces_in_error = 0;                  ///< after the last move (0 unless the castellated mesh had some)
};

/// Snaps `mesh` (castellated: its patches named in `surface_patches` are the meshed surfaces'),
/// moving its points in place.
void snap(PolyMesh& mesh, const Settings& settings, const std::vector<label>& surface_patches, std::ostream& log, SnapReport& report);

}  // namespace froude::snappy
