#pragma once
// Moving the mesh away from the wall before layers go in (layers.hpp has the rules): fronts
// along the mesh edges from the layer points give each point its nearest layer point and wall
// distance; the medial axis is where fronts from walls facing apart meet, or a fixed patch is
// reached; the displacement of a point is its nearest layer point's, weighted down to zero at the
// medial axis and beyond kShrinkReach layer thicknesses from the wall, then smoothed.
#include <ostream>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "layer_patch.hpp"
#include "mesh_motion.hpp"

namespace froude::snappy {

/// How far from the wall the shrinking moves the mesh, in layer thicknesses.
constexpr scalar kShrinkReach = 10;

struct WallFronts {
    PointNeighbours nbrs;
    std::vector<Constraint> constraint;  ///< per mesh point (layer patches free)
    std::vector<char> fixed;             ///< boundary points that cannot move (not on layer patches)
    std::vector<scalar> d_wall, d_medial;
    std::vector<label> nearest;          ///< nearest layer point (mesh label), -1 if none
};

/// The fronts; thicknesses in `total` above maxThicknessToMedialRatio times the distance to the
/// medial axis are reduced to it (logged).
WallFronts wall_fronts(const PolyMesh& mesh, const LayerPatch& lp, const std::vector<char>& layer_patch, const LayerControls& c, std::vector<scalar>& total,
                       std::ostream& log);

/// The displacement of every mesh point for wall displacement `wall_disp` (per layer point) of
/// thickness `t`, smoothed n_smooth times away from the wall.
std::vector<Vec3> shrink_displacement(const LayerPatch& lp, const WallFronts& w, const std::vector<Vec3>& wall_disp, const std::vector<scalar>& t, int n_smooth);

}  // namespace froude::snappy
